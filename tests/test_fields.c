/* test_fields.c - the equations of motion against the raw-constraint oracle.
 *
 * The oracle (tests/oracle/raw_contact.c) solves the geometric constraints of
 * the raw surfaces by Newton's method and then the rolling and pulling
 * constraints (2.2.28)-(2.2.29) omega x (kappa - x) + xdot = 0, xdot_1 = v as
 * a 6x5 least-squares system for (ydot, zdot, phidot, psidot, thetadot); it
 * uses none of the closed forms of section 2.3.  Here:
 *   - wheelset_field_Y / _X / wheelset_speed_S against the oracle's rates;
 *   - the thesis' printed field (2.3.59)-(2.3.63) violates the rolling
 *     constraints, the library's (ERRATA E1) does not;
 *   - the reversing symmetries (3.1.30)-(3.1.34) of X and Z, bitwise or 1 ulp;
 *   - Z S = X;
 *   - the right-hand-side wrappers and the bad-input contract.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "assert_close.h"
#include "oracle/fixtures.h"
#include "oracle/raw_contact.h"
#include "wheelset.h"

/* ------------------------------------------------------------ parameter sets */

/* sets[2]'s model when wheelset_model_from_geometry fails: computed by hand
 * then; test_contact checks model_from_geometry */
static void real_set_by_hand(const wheelset_geometry *g, wheelset_model *m)
{
    m->h = tan(g->alpha);
    m->k = g->R / (g->d * m->h);
    m->l = g->r * m->h / (g->d * sqrt(1.0 + m->h * m->h));
    m->V = g->v * m->h / g->d;
}

static void init_sets(void)
{
    init_sets_with(real_set_by_hand);
}

static int setup(void **state)
{
    (void)state;
    init_sets();
    return 0;
}

/* |a - b| <= n ulp(max(|a|, |b|)) */
static int within_ulps(double a, double b, int n)
{
    double m, ulp;
    if (a == b)
        return 1;
    if (!isfinite(a) || !isfinite(b))
        return 0;
    m = fmax(fabs(a), fabs(b));
    ulp = nextafter(m, INFINITY) - m;
    return fabs(a - b) <= (double)n * ulp;
}

#define assert_ulps(a, b, n)                                                          \
    do {                                                                              \
        double au_a_ = (a), au_b_ = (b);                                              \
        if (!within_ulps(au_a_, au_b_, (n))) {                                        \
            print_error("%s:%d: %s = %.17g and %s = %.17g differ by more than %d ulp\n", \
                        __FILE__, __LINE__, #a, au_a_, #b, au_b_, (n));               \
            fail();                                                                   \
        }                                                                             \
    } while (0)

/* The thesis' PRINTED equations of motion (2.3.59)-(2.3.63) - the WRONG
 * version (ERRATA E1: (2.3.52) lost a factor cos^2 psi, (2.3.57) the factor
 * W/cos psi).  Kept here only to show that they violate the rolling
 * constraints. */
static void printed_field_WRONG(const wheelset_model *m, double psi, double theta,
                                double *phidot, double *psidot, double *thetadot)
{
    double h = m->h, k = m->k, l = m->l, V = m->V;
    double c = cos(psi), t = tan(psi);
    double G = (cos(theta) * c - l) / (c * c);
    double one_m = 1.0 - h * h * t * t;
    double S = V / (G * (k - G) * h * h + sin(theta) * sin(theta) * one_m); /* (2.3.63) */
    *phidot = G * S;                                                       /* (2.3.60) */
    *psidot = -sin(theta) * S;                                             /* (2.3.61) */
    *thetadot = h * h * sin(psi) / one_m * (k - G) * S;                    /* (2.3.62) */
}

/* ----------------------------------------------------------------- tests */

enum { R_XD, R_PHI, R_PSI, R_THETA, NR };
static const char *rname[NR] = {"x'/d", "phi'", "psi'", "theta'"};

static void test_field_Y_vs_oracle(void **state)
{
    double worst_all = 0.0, worst_res = 0.0, worst_lib_res = 0.0;
    int s;
    (void)state;
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        double psi[MAXSTATES], theta[MAXSTATES], dev[NR], devXS = 0.0;
        int n = make_states(&sets[s], psi, theta), i, r;
        for (r = 0; r < NR; r++)
            dev[r] = 0.0;
        assert_true(n >= 20);
        for (i = 0; i < n; i++) {
            raw_contact o;
            double q[4], dq[4], X[2], S, want[NR], atol[NR];
            double phidot, psidot, thetadot, ydot, zdot, res, lib_res;
            assert_int_equal(raw_contact_solve(m->h, m->k, m->l, psi[i], theta[i], &o), RAW_OK);
            assert_int_equal(raw_rates(m->h, m->k, m->l, m->V, psi[i], theta[i], &o, &phidot,
                                       &psidot, &thetadot, &ydot, &zdot, &res),
                             RAW_OK);
            /* the oracle's 6x5 rolling system is consistent to round-off */
            assert_true(res < 1e-15);
            if (res > worst_res)
                worst_res = res;

            q[0] = 0.75; /* x/d and phi are cyclic: arbitrary values */
            q[1] = -2.5;
            q[2] = psi[i];
            q[3] = theta[i];
            assert_int_equal(wheelset_field_Y(m, q, dq), WHEELSET_OK);
            want[R_XD] = m->V / m->h; /* pulling (2.2.29): x' = v, i.e. x'/d = V/h */
            want[R_PHI] = phidot;
            want[R_PSI] = psidot;
            want[R_THETA] = thetadot;
            /* atol only where the rate vanishes by symmetry (oracle ~1e-18,
             * library exact 0): psi' at theta = 0, theta' at psi = 0 */
            for (r = 0; r < NR; r++)
                atol[r] = 0.0;
            if (theta[i] == 0.0)
                atol[R_PSI] = 1e-12;
            if (psi[i] == 0.0)
                atol[R_THETA] = 1e-12;
            for (r = 0; r < NR; r++) {
                double d = atol[r] > 0.0 ? fabs(dq[r] - want[r]) : rel_dev(dq[r], want[r]);
                if (!close_enough(dq[r], want[r], 1e-10, atol[r]))
                    print_error("%s: %s at psi = %.17g theta = %.17g: library %.17g oracle "
                                "%.17g\n",
                                sets[s].name, rname[r], psi[i], theta[i], dq[r], want[r]);
                assert_close(dq[r], want[r], 1e-10, atol[r]);
                if (d > dev[r])
                    dev[r] = d;
            }
            /* the library's rates satisfy the raw rolling constraints */
            lib_res = raw_rolling_residual(m->h, m->k, m->l, m->V, psi[i], theta[i], &o, dq[1],
                                           dq[2], dq[3]);
            assert_true(lib_res < 1e-13);
            if (lib_res > worst_lib_res)
                worst_lib_res = lib_res;

            /* X = (Y[2], Y[3]) and X1 = -sin(theta) S */
            assert_int_equal(wheelset_field_X(m, psi[i], theta[i], X), WHEELSET_OK);
            assert_int_equal(wheelset_speed_S(m, psi[i], theta[i], &S), WHEELSET_OK);
            assert_ulps(X[0], dq[2], 1);
            assert_ulps(X[1], dq[3], 1);
            assert_close(X[0], -sin(theta[i]) * S, 1e-15, 0.0);
            assert_true(S > 0.0); /* D > 0 inside the physical region */
            if (rel_dev(X[0], -sin(theta[i]) * S) > devXS)
                devXS = rel_dev(X[0], -sin(theta[i]) * S);
        }
        print_message("%s, %d states: largest deviation library vs oracle (relative; "
                      "absolute where the rate is 0):\n",
                      sets[s].name, n);
        for (r = 0; r < NR; r++) {
            print_message("    %-7s %.3g\n", rname[r], dev[r]);
            if (dev[r] > worst_all)
                worst_all = dev[r];
        }
        print_message("    X1 vs -sin(theta) S: %.3g\n", devXS);
    }
    print_message("largest rate deviation over all sets: %.3g; oracle rolling residual <= %.3g; "
                  "library field's rolling residual <= %.3g\n",
                  worst_all, worst_res, worst_lib_res);
}

/* The natural motion (3.1.5): phi' = v/(d h (k - 1 + l)) = V/(h^2 (k - 1 + l)). */
static void test_natural_motion(void **state)
{
    int s;
    (void)state;
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        double q[4] = {0.0, 0.0, 0.0, 0.0}, dq[4], phidot, psidot, thetadot, res;
        raw_contact o;
        assert_int_equal(wheelset_field_Y(m, q, dq), WHEELSET_OK);
        assert_close(dq[1], m->V / (m->h * m->h * (m->k - 1.0 + m->l)), 1e-14, 0.0);
        assert_true(dq[2] == 0.0 && dq[3] == 0.0);
        assert_int_equal(raw_contact_solve(m->h, m->k, m->l, 0.0, 0.0, &o), RAW_OK);
        assert_int_equal(raw_rates(m->h, m->k, m->l, m->V, 0.0, 0.0, &o, &phidot, &psidot,
                                   &thetadot, NULL, NULL, &res),
                         RAW_OK);
        assert_close(phidot, m->V / (m->h * m->h * (m->k - 1.0 + m->l)), 1e-14, 0.0);
        assert_true(fabs(psidot) < 1e-15 && fabs(thetadot) < 1e-15 && res < 1e-16);
    }
    /* the oracle's angular velocity omega = thetadot e1 + psidot P e3 + phidot P Q e2
     * equals Omega = Rdot Rot^T and the printed tensor (2.3.43) */
    assert_true(raw_omega_selfcheck(0.3, 0.2, -0.4, 1.5, -0.7, 2.2) < 1e-15);
    assert_true(raw_omega_selfcheck(-2.0, 1.1, 2.9, -3.0, 5.0, 0.1) < 1e-15);
}

/* The printed field (2.3.59)-(2.3.63) against the corrected one.  Measured
 * (rolling residual min over (ydot, zdot) of ||A u - b|| / v):
 *   figure set, psi = 0.2:  printed 2.17e-2, library <= 5e-16 (13 orders);
 *   figure set, psi = 0.4:  printed 9.4e-2;   psi = 0.01: printed 5.3e-5;
 *   real wheelset psi = 0.05: printed 1.8e-3, psi = 0.00125: 1.1e-6;
 * the printed rates are off by ~0.54 psi^2 relative (theta' by ~1.3 psi^2).
 * At psi = 0 both fields coincide (W = cos psi = 1). */
static void test_printed_field_violates_rolling(void **state)
{
    static const double th[] = {-0.1, -0.05, 0.0, 0.05, 0.1};
    double min_ratio = INFINITY, min_printed = INFINITY, max_lib = 0.0;
    size_t j;
    int s;
    (void)state;
    /* the headline: figure set, psi = 0.2 */
    for (j = 0; j < sizeof th / sizeof th[0]; j++) {
        const wheelset_model *m = &sets[0].m;
        raw_contact o;
        double q[4], dq[4], fd, pd, td, lib, pr;
        q[0] = 0.0;
        q[1] = 0.0;
        q[2] = 0.2;
        q[3] = th[j];
        assert_int_equal(raw_contact_solve(m->h, m->k, m->l, q[2], q[3], &o), RAW_OK);
        assert_int_equal(wheelset_field_Y(m, q, dq), WHEELSET_OK);
        printed_field_WRONG(m, q[2], q[3], &fd, &pd, &td);
        lib = raw_rolling_residual(m->h, m->k, m->l, m->V, q[2], q[3], &o, dq[1], dq[2], dq[3]);
        pr = raw_rolling_residual(m->h, m->k, m->l, m->V, q[2], q[3], &o, fd, pd, td);
        print_message("figure set psi = 0.2 theta = %+.2f: rolling residual library %.3g, "
                      "printed %.3g; phi' printed/library - 1 = %.3g\n",
                      th[j], lib, pr, fd / dq[1] - 1.0);
        assert_true(lib < 1e-13);
        assert_true(pr > 2e-3); /* measured 2.17e-2 */
        assert_true(pr > 1e10 * lib);
    }
    /* every grid state of every set */
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        double psi[MAXSTATES], theta[MAXSTATES];
        int n = make_states(&sets[s], psi, theta), i;
        for (i = 0; i < n; i++) {
            raw_contact o;
            double q[4], dq[4], fd, pd, td, lib, pr;
            q[0] = 0.0;
            q[1] = 0.0;
            q[2] = psi[i];
            q[3] = theta[i];
            assert_int_equal(raw_contact_solve(m->h, m->k, m->l, psi[i], theta[i], &o), RAW_OK);
            assert_int_equal(wheelset_field_Y(m, q, dq), WHEELSET_OK);
            printed_field_WRONG(m, psi[i], theta[i], &fd, &pd, &td);
            lib = raw_rolling_residual(m->h, m->k, m->l, m->V, psi[i], theta[i], &o, dq[1],
                                       dq[2], dq[3]);
            pr = raw_rolling_residual(m->h, m->k, m->l, m->V, psi[i], theta[i], &o, fd, pd, td);
            assert_true(lib < 1e-13);
            if (lib > max_lib)
                max_lib = lib;
            if (psi[i] == 0.0) {
                assert_true(pr < 1e-13); /* the two fields agree at psi = 0 */
                continue;
            }
            /* smallest |psi| on the grids: 0.00625 (real wheelset), printed 2.8e-5 */
            assert_true(pr > 1e-6);
            if (pr < min_printed)
                min_printed = pr;
            if (pr / fmax(lib, 1e-300) < min_ratio)
                min_ratio = pr / fmax(lib, 1e-300);
        }
    }
    print_message("all grid states: library residual <= %.3g, printed residual >= %.3g "
                  "(psi != 0), smallest ratio printed/library %.3g\n",
                  max_lib, min_printed, min_ratio);
}

/* Reversing symmetries (3.1.30)-(3.1.34):
 *   G: (psi, theta) -> (psi, -theta):  X1 odd in theta, X2 even in theta;
 *   F: (psi, theta) -> (-psi, theta):  X1 even in psi,  X2 odd in psi;
 * the same for Z.  Asserted to 1 ulp; the number of bitwise-equal pairs is
 * reported. */
static void test_reversing_symmetries(void **state)
{
    int s, bitwise = 0, total = 0;
    (void)state;
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        double psi[MAXSTATES], theta[MAXSTATES];
        int n = make_states(&sets[s], psi, theta), i, f;
        for (i = 0; i < n; i++) {
            for (f = 0; f < 2; f++) {
                int (*field)(const wheelset_model *, double, double, double *) =
                    f == 0 ? wheelset_field_X : wheelset_field_Z;
                double a[2], b[2], c[2];
                assert_int_equal(field(m, psi[i], theta[i], a), WHEELSET_OK);
                assert_int_equal(field(m, psi[i], -theta[i], b), WHEELSET_OK);
                assert_int_equal(field(m, -psi[i], theta[i], c), WHEELSET_OK);
                assert_ulps(b[0], -a[0], 1);
                assert_ulps(b[1], a[1], 1);
                assert_ulps(c[0], a[0], 1);
                assert_ulps(c[1], -a[1], 1);
                bitwise += (b[0] == -a[0]) + (b[1] == a[1]) + (c[0] == a[0]) + (c[1] == -a[1]);
                total += 4;
            }
            {
                double S1, S2, S3;
                assert_int_equal(wheelset_speed_S(m, psi[i], theta[i], &S1), WHEELSET_OK);
                assert_int_equal(wheelset_speed_S(m, psi[i], -theta[i], &S2), WHEELSET_OK);
                assert_int_equal(wheelset_speed_S(m, -psi[i], theta[i], &S3), WHEELSET_OK);
                assert_ulps(S1, S2, 1); /* S is even in both */
                assert_ulps(S1, S3, 1);
            }
        }
    }
    print_message("reversing symmetries: %d of %d pairs bitwise equal, all within 1 ulp\n",
                  bitwise, total);
}

/* Z = X / S, i.e. field_Z * S == field_X (rtol 1e-14) */
static void test_Z_times_S_is_X(void **state)
{
    double worst = 0.0;
    int s;
    (void)state;
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        double psi[MAXSTATES], theta[MAXSTATES];
        int n = make_states(&sets[s], psi, theta), i, j;
        for (i = 0; i < n; i++) {
            double X[2], Z[2], S;
            assert_int_equal(wheelset_field_X(m, psi[i], theta[i], X), WHEELSET_OK);
            assert_int_equal(wheelset_field_Z(m, psi[i], theta[i], Z), WHEELSET_OK);
            assert_int_equal(wheelset_speed_S(m, psi[i], theta[i], &S), WHEELSET_OK);
            for (j = 0; j < 2; j++) {
                assert_close(Z[j] * S, X[j], 1e-14, 0.0);
                if (rel_dev(Z[j] * S, X[j]) > worst)
                    worst = rel_dev(Z[j] * S, X[j]);
            }
            /* Z1 = -sin(theta) (ERRATA E2) */
            assert_close(Z[0], -sin(theta[i]), 1e-15, 0.0);
        }
    }
    print_message("Z S vs X: largest relative deviation %.3g\n", worst);
}

/* The wheelset_rhs wrappers give the fields bitwise, +1 outside the domain,
 * a negative code for NULL / non-finite input. */
static void test_rhs_wrappers(void **state)
{
    wheelset_model m = sets[0].m;
    double y2[2] = {0.123, -0.045}, y4[4] = {1.0, 2.0, 0.123, -0.045};
    double d2[2], d4[4], f2[2], f4[4];
    (void)state;
    assert_int_equal(wheelset_rhs_X(0.0, y2, d2, &m), 0);
    assert_int_equal(wheelset_field_X(&m, y2[0], y2[1], f2), WHEELSET_OK);
    assert_memory_equal(d2, f2, sizeof d2);
    assert_int_equal(wheelset_rhs_Z(0.0, y2, d2, &m), 0);
    assert_int_equal(wheelset_field_Z(&m, y2[0], y2[1], f2), WHEELSET_OK);
    assert_memory_equal(d2, f2, sizeof d2);
    assert_int_equal(wheelset_rhs_Y(0.0, y4, d4, &m), 0);
    assert_int_equal(wheelset_field_Y(&m, y4, f4), WHEELSET_OK);
    assert_memory_equal(d4, f4, sizeof d4);

    y2[0] = 1.2; /* h tan psi > 1 */
    assert_true(wheelset_rhs_X(0.0, y2, d2, &m) > 0);
    assert_true(wheelset_rhs_Z(0.0, y2, d2, &m) > 0);
    y4[2] = 1.2;
    assert_true(wheelset_rhs_Y(0.0, y4, d4, &m) > 0);
    y2[0] = 0.123; /* back inside the domain: only the pointer is bad */
    y4[2] = 0.123;
    assert_true(wheelset_rhs_X(0.0, y2, d2, NULL) < 0);
    assert_true(wheelset_rhs_Z(0.0, y2, d2, NULL) < 0);
    assert_true(wheelset_rhs_Y(0.0, y4, d4, NULL) < 0);
    assert_true(wheelset_rhs_Y(0.0, NULL, d4, &m) < 0);
    assert_true(wheelset_rhs_Y(0.0, y4, NULL, &m) < 0);
    assert_true(wheelset_rhs_X(0.0, NULL, d2, &m) < 0);
    assert_true(wheelset_rhs_X(0.0, y2, NULL, &m) < 0);
    y2[0] = NAN;
    assert_true(wheelset_rhs_X(0.0, y2, d2, &m) < 0);
    assert_true(wheelset_rhs_Z(0.0, y2, d2, &m) < 0);
    y4[1] = INFINITY;
    assert_true(wheelset_rhs_Y(0.0, y4, d4, &m) < 0);
}

/* ------------------------------------------------------------ bad input */

static const double SENTINEL = -12345.678901234567;

/* calls all four functions at (m, psi, theta), expects want_code from each
 * and the output buffers untouched */
static void expect_bad(const wheelset_model *m, double psi, double theta, int want_code,
                       const char *what)
{
    double S = SENTINEL, X[2] = {SENTINEL, SENTINEL}, Z[2] = {SENTINEL, SENTINEL};
    double q[4], dq[4] = {SENTINEL, SENTINEL, SENTINEL, SENTINEL};
    int rS, rX, rZ, rY;
    q[0] = 0.0;
    q[1] = 0.0;
    q[2] = psi;
    q[3] = theta;
    rS = wheelset_speed_S(m, psi, theta, &S);
    rX = wheelset_field_X(m, psi, theta, X);
    rZ = wheelset_field_Z(m, psi, theta, Z);
    rY = wheelset_field_Y(m, q, dq);
    if (rS != want_code || rX != want_code || rZ != want_code || rY != want_code)
        print_error("%s (psi = %g, theta = %g): S %d, X %d, Z %d, Y %d, want %d\n", what, psi,
                    theta, rS, rX, rZ, rY, want_code);
    assert_true(rS < 0 && rX < 0 && rZ < 0 && rY < 0);
    assert_int_equal(rS, want_code);
    assert_int_equal(rX, want_code);
    assert_int_equal(rZ, want_code);
    assert_int_equal(rY, want_code);
    assert_true(S == SENTINEL);
    assert_true(X[0] == SENTINEL && X[1] == SENTINEL);
    assert_true(Z[0] == SENTINEL && Z[1] == SENTINEL);
    assert_true(dq[0] == SENTINEL && dq[1] == SENTINEL && dq[2] == SENTINEL &&
                dq[3] == SENTINEL);
}

static void test_fields_bad_input(void **state)
{
    const wheelset_model *fig = &sets[0].m;
    const wheelset_model *real = &sets[2].m;
    wheelset_model bad;
    const double inf = INFINITY, nan_ = NAN;
    double S = SENTINEL, X[2] = {SENTINEL, SENTINEL}, q[4] = {0.0, 0.0, 0.1, 0.1};
    double dq[4] = {SENTINEL, SENTINEL, SENTINEL, SENTINEL};
    int i;
    (void)state;

    /* NULL pointers */
    assert_int_equal(wheelset_speed_S(NULL, 0.1, 0.1, &S), WHEELSET_EINVAL);
    assert_int_equal(wheelset_field_X(NULL, 0.1, 0.1, X), WHEELSET_EINVAL);
    assert_int_equal(wheelset_field_Z(NULL, 0.1, 0.1, X), WHEELSET_EINVAL);
    assert_int_equal(wheelset_field_Y(NULL, q, dq), WHEELSET_EINVAL);
    assert_true(S == SENTINEL && X[0] == SENTINEL && X[1] == SENTINEL);
    assert_true(dq[0] == SENTINEL && dq[1] == SENTINEL && dq[2] == SENTINEL &&
                dq[3] == SENTINEL);
    assert_int_equal(wheelset_speed_S(fig, 0.1, 0.1, NULL), WHEELSET_EINVAL);
    assert_int_equal(wheelset_field_X(fig, 0.1, 0.1, NULL), WHEELSET_EINVAL);
    assert_int_equal(wheelset_field_Z(fig, 0.1, 0.1, NULL), WHEELSET_EINVAL);
    assert_int_equal(wheelset_field_Y(fig, NULL, dq), WHEELSET_EINVAL);
    assert_int_equal(wheelset_field_Y(fig, q, NULL), WHEELSET_EINVAL);
    assert_true(dq[0] == SENTINEL);

    /* NaN, +-Inf state */
    expect_bad(fig, nan_, 0.1, WHEELSET_EINVAL, "NaN psi");
    expect_bad(fig, 0.1, nan_, WHEELSET_EINVAL, "NaN theta");
    expect_bad(fig, inf, 0.1, WHEELSET_EINVAL, "+Inf psi");
    expect_bad(fig, -inf, 0.1, WHEELSET_EINVAL, "-Inf psi");
    expect_bad(fig, 0.1, inf, WHEELSET_EINVAL, "+Inf theta");
    expect_bad(fig, 0.1, -inf, WHEELSET_EINVAL, "-Inf theta");
    /* non-finite cyclic coordinates of Y */
    for (i = 0; i < 2; i++) {
        double qq[4] = {0.0, 0.0, 0.1, 0.1};
        double dd[4] = {SENTINEL, SENTINEL, SENTINEL, SENTINEL};
        qq[i] = nan_;
        assert_int_equal(wheelset_field_Y(fig, qq, dd), WHEELSET_EINVAL);
        qq[i] = inf;
        assert_int_equal(wheelset_field_Y(fig, qq, dd), WHEELSET_EINVAL);
        assert_true(dd[0] == SENTINEL && dd[1] == SENTINEL && dd[2] == SENTINEL &&
                    dd[3] == SENTINEL);
    }

    /* |psi| >= pi/2 (for the real wheelset |h tan 1.6| = 0.85 < 1, so only the
     * Euler-angle limit rejects it) */
    expect_bad(real, 1.6, 0.0, WHEELSET_EDOMAIN, "psi = 1.6");
    expect_bad(real, -1.6, 0.001, WHEELSET_EDOMAIN, "psi = -1.6");
    expect_bad(real, 3.0, 0.0, WHEELSET_EDOMAIN, "psi = 3");
    expect_bad(fig, 1.5707963267948966, 0.0, WHEELSET_EDOMAIN, "psi = pi/2");
    /* |h tan psi| >= 1: for h = 0.5 beyond atan(2) = 1.1071 */
    expect_bad(fig, 1.2, 0.0, WHEELSET_EDOMAIN, "h tan psi > 1");
    expect_bad(fig, -1.2, 0.05, WHEELSET_EDOMAIN, "h tan psi < -1");

    /* non-physical models */
    bad = *fig;
    bad.h = 0.0;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "h = 0");
    bad.h = -0.5;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "h < 0");
    bad = *fig;
    bad.l = 1.0;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "l = 1");
    bad.l = 1.5;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "l > 1");
    bad = *fig;
    bad.k = 0.5;
    bad.l = 0.5;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "k - 1 + l = 0");
    bad.k = 0.2;
    bad.l = 0.1;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "k - 1 + l < 0");
    bad = *fig;
    bad.h = nan_;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "h = NaN");
    bad = *fig;
    bad.k = inf;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "k = Inf");
    bad = *fig;
    bad.V = nan_;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "V = NaN");
    bad = *fig;
    bad.V = -inf;
    expect_bad(&bad, 0.1, 0.1, WHEELSET_EINVAL, "V = -Inf");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_field_Y_vs_oracle),
        cmocka_unit_test(test_natural_motion),
        cmocka_unit_test(test_printed_field_violates_rolling),
        cmocka_unit_test(test_reversing_symmetries),
        cmocka_unit_test(test_Z_times_S_is_X),
        cmocka_unit_test(test_rhs_wrappers),
        cmocka_unit_test(test_fields_bad_input),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}

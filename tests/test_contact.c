/* test_contact.c - wheelset_contact_solve against the raw-constraint oracle.
 *
 * The oracle (tests/oracle/raw_contact.c) solves the coincidence and tangency
 * constraints (2.2.26)-(2.2.27) of the raw surfaces (2.2.20)-(2.2.23) by
 * Newton's method in long double; it uses none of the closed forms of the
 * thesis' section 2.3 that the library implements.  Here we check that both
 * agree on every contact quantity, that the library's APEX/BASE flags agree
 * with the oracle's contact points, the left/right mirror symmetries, and
 * the bad-input contract.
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

/* sets[2]'s model when wheelset_model_from_geometry fails: NaN, so that
 * test_model_from_geometry reports it */
static void real_set_failed(const wheelset_geometry *g, wheelset_model *m)
{
    (void)g;
    m->h = NAN;
}

static void init_sets(void)
{
    init_sets_with(real_set_failed);
}

static int setup(void **state)
{
    (void)state;
    init_sets();
    return 0;
}

/* ----------------------------------------------------------------- tests */

static void test_model_from_geometry(void **state)
{
    /* (2.3.27), (2.3.64) computed here directly from the SI geometry */
    wheelset_geometry g = standard_geometry(); /* alpha = atan(1/40) */
    wheelset_model m;
    double h, k, l, V;
    (void)state;
    h = tan(g.alpha);
    k = g.R / (g.d * h);
    l = g.r * h / (g.d * sqrt(1.0 + h * h));
    V = g.v * h / g.d;
    assert_int_equal(wheelset_model_from_geometry(&g, &m), WHEELSET_OK);
    assert_close(m.h, h, 1e-15, 0.0);
    assert_close(m.k, k, 1e-15, 0.0);
    assert_close(m.l, l, 1e-15, 0.0);
    assert_close(m.V, V, 1e-15, 0.0);
    /* the real wheelset's physical band: |theta| < ~h (1 - l) */
    print_message("real wheelset: h = %.17g, k = %.17g, l = %.17g, V = %.17g\n", m.h, m.k,
                  m.l, m.V);
}

/* index of the quantities in the deviation table */
enum { Q_Y, Q_Z, Q_CHIL, Q_CHIR, Q_XIL, Q_XIR, Q_GAML, Q_GAMR, Q_PDL, Q_PDR, NQ };
static const char *qname[NQ] = {"y",     "z",       "chi_l",   "chi_r",      "xi_l",
                                "xi_r",  "gamma_l", "gamma_r", "phidelta_l", "phidelta_r"};

static void test_contact_vs_oracle(void **state)
{
    double worst_all = 0.0;
    int s;
    (void)state;
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        double psi[MAXSTATES], theta[MAXSTATES], dev[NQ];
        int n = make_states(&sets[s], psi, theta), i, q;
        for (q = 0; q < NQ; q++)
            dev[q] = 0.0;
        assert_true(n >= 20);
        for (i = 0; i < n; i++) {
            raw_contact o;
            wheelset_contact c;
            double got[NQ], want[NQ], atol[NQ];
            int rc = raw_contact_solve(m->h, m->k, m->l, psi[i], theta[i], &o);
            if (rc != RAW_OK)
                print_error("oracle failed (%d) at %s psi = %.17g theta = %.17g\n", rc,
                            sets[s].name, psi[i], theta[i]);
            assert_int_equal(rc, RAW_OK);
            /* the oracle solved its raw equations to round-off */
            assert_true(raw_contact_residual(m->h, m->k, m->l, psi[i], theta[i], &o) < 1e-15);
            /* the chosen states are physical (strictly inside apex and base limits) */
            assert_true(o.chi_l > 0.0 && o.chi_l < m->k);
            assert_true(o.chi_r < 0.0 && o.chi_r > -m->k);

            assert_int_equal(wheelset_contact_solve(m, psi[i], theta[i], &c), WHEELSET_OK);
            got[Q_Y] = c.y;            want[Q_Y] = o.y;
            got[Q_Z] = c.z;            want[Q_Z] = o.z;
            got[Q_CHIL] = c.chi_l;     want[Q_CHIL] = o.chi_l;
            got[Q_CHIR] = c.chi_r;     want[Q_CHIR] = o.chi_r;
            got[Q_XIL] = c.xi_l;       want[Q_XIL] = o.xi_l;
            got[Q_XIR] = c.xi_r;       want[Q_XIR] = o.xi_r;
            got[Q_GAML] = c.gamma_l;   want[Q_GAML] = o.gamma_l;
            got[Q_GAMR] = c.gamma_r;   want[Q_GAMR] = o.gamma_r;
            got[Q_PDL] = c.phidelta_l; want[Q_PDL] = o.delta_l;
            got[Q_PDR] = c.phidelta_r; want[Q_PDR] = o.delta_r;
            /* atol only for the quantities that vanish at this state by
             * symmetry (the oracle returns ~1e-18 there, the library exact 0):
             * y at theta = 0; xi and phi + delta at psi = 0.  All others are
             * compared purely relatively, rtol 1e-10. */
            for (q = 0; q < NQ; q++)
                atol[q] = 0.0;
            if (theta[i] == 0.0)
                atol[Q_Y] = 1e-12;
            if (psi[i] == 0.0) {
                atol[Q_XIL] = atol[Q_XIR] = 1e-12;
                atol[Q_PDL] = atol[Q_PDR] = 1e-12;
            }
            for (q = 0; q < NQ; q++) {
                double d = atol[q] > 0.0 ? fabs(got[q] - want[q]) : rel_dev(got[q], want[q]);
                if (!close_enough(got[q], want[q], 1e-10, atol[q]))
                    print_error("%s: %s at psi = %.17g theta = %.17g: library %.17g oracle "
                                "%.17g\n",
                                sets[s].name, qname[q], psi[i], theta[i], got[q], want[q]);
                assert_close(got[q], want[q], 1e-10, atol[q]);
                if (d > dev[q])
                    dev[q] = d;
            }
        }
        print_message("%s, %d states: largest deviation library vs oracle (relative; "
                      "absolute where the quantity is 0):\n",
                      sets[s].name, n);
        for (q = 0; q < NQ; q++) {
            print_message("    %-10s %.3g\n", qname[q], dev[q]);
            if (dev[q] > worst_all)
                worst_all = dev[q];
        }
    }
    print_message("largest deviation over all sets and quantities: %.3g\n", worst_all);
}

/* Flags against the oracle's contact points, with states on both sides of
 * the apex and base limits (found with the oracle: for the figure set at
 * psi = 0 the right contact passes the apex chi = -k near theta = 0.248 and
 * the left one the base circle chi = 0 near theta = 0.419; the real
 * wheelset's base limit is near theta = h (1 - l) = 0.0248, its apex limit
 * near theta = 0.6). */
static void test_contact_flags(void **state)
{
    static const double fig_psi[] = {0.0, 0.25, 0.5, -0.3};
    static const double fig_theta[] = {0.0, 0.1, 0.2, 0.24, 0.26, 0.3, 0.4, 0.41, 0.43, 0.5, 0.7,
                                       -0.1, -0.2, -0.24, -0.26, -0.3, -0.4, -0.41, -0.43, -0.5, -0.7};
    static const double real_psi[] = {0.0, 0.03, -0.05};
    static const double real_theta[] = {0.0, 0.01, 0.02, 0.024, 0.026, 0.03, 0.1, 0.5, 0.6, 0.65, 0.7,
                                        -0.01, -0.02, -0.024, -0.026, -0.03, -0.1, -0.6, -0.7};
    int count[4] = {0, 0, 0, 0}; /* apex ok, apex violated, base ok, base violated */
    int s;
    (void)state;
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        const double *ps = s == 2 ? real_psi : fig_psi;
        const double *th = s == 2 ? real_theta : fig_theta;
        size_t np = s == 2 ? sizeof real_psi / sizeof real_psi[0] : sizeof fig_psi / sizeof fig_psi[0];
        size_t nt = s == 2 ? sizeof real_theta / sizeof real_theta[0]
                           : sizeof fig_theta / sizeof fig_theta[0];
        size_t i, j;
        for (i = 0; i < np; i++)
            for (j = 0; j < nt; j++) {
                raw_contact o;
                wheelset_contact c;
                unsigned want = 0u;
                int apex_ok, base_ok;
                assert_int_equal(raw_contact_solve(m->h, m->k, m->l, ps[i], th[j], &o), RAW_OK);
                assert_int_equal(wheelset_contact_solve(m, ps[i], th[j], &c), WHEELSET_OK);
                /* too close to a limit for the flag to be well defined in double */
                if (fabs(o.chi_l - m->k) < 1e-9 || fabs(o.chi_r + m->k) < 1e-9 ||
                    fabs(o.chi_l) < 1e-9 || fabs(o.chi_r) < 1e-9)
                    continue;
                apex_ok = o.chi_l < m->k && o.chi_r > -m->k;
                base_ok = o.chi_l > 0.0 && o.chi_r < 0.0;
                if (apex_ok)
                    want |= WHEELSET_CONTACT_APEX_OK;
                if (base_ok)
                    want |= WHEELSET_CONTACT_BASE_OK;
                count[apex_ok ? 0 : 1]++;
                count[base_ok ? 2 : 3]++;
                if ((c.flags & (WHEELSET_CONTACT_APEX_OK | WHEELSET_CONTACT_BASE_OK)) != want)
                    print_error("%s psi = %g theta = %g: flags %u, oracle chi_l = %.17g "
                                "chi_r = %.17g (k = %.17g) wants %u\n",
                                sets[s].name, ps[i], th[j], c.flags, o.chi_l, o.chi_r, m->k,
                                want);
                assert_int_equal(c.flags & (WHEELSET_CONTACT_APEX_OK | WHEELSET_CONTACT_BASE_OK),
                                 want);
                /* away from the physical region the library still agrees
                 * with the oracle on the continued cones */
                assert_close(c.chi_l, o.chi_l, 1e-10, 1e-12);
                assert_close(c.chi_r, o.chi_r, 1e-10, 1e-12);
            }
    }
    print_message("flags checked: apex ok %d / violated %d, base ok %d / violated %d\n",
                  count[0], count[1], count[2], count[3]);
    assert_true(count[0] > 0 && count[1] > 0 && count[2] > 0 && count[3] > 0);
}

/* Mirror symmetries of the contact geometry (the geometric source of the
 * reversing symmetries (3.1.30)-(3.1.34)):
 *   theta -> -theta (mirror y -> -y combined with x -> -x): left <-> right,
 *     y -> -y, z -> z, chi_l <-> -chi_r, xi_l <-> -xi_r, gamma_l <-> -gamma_r,
 *     phidelta_l <-> -phidelta_r;
 *   psi -> -psi (mirror x -> -x): same sides, xi -> -xi, phidelta -> -phidelta,
 *     the rest unchanged.
 * The library is checked to 2 ulp-ish (rtol 5e-16, atol 1e-300); the oracle
 * (an independent Newton solve for each state) to 1e-14. */
static void check_mirror(const wheelset_contact *a, const wheelset_contact *b, int theta_flip,
                         double rtol, double atol)
{
    if (theta_flip) {
        assert_close(b->y, -a->y, rtol, atol);
        assert_close(b->z, a->z, rtol, atol);
        assert_close(b->chi_l, -a->chi_r, rtol, atol);
        assert_close(b->chi_r, -a->chi_l, rtol, atol);
        assert_close(b->xi_l, -a->xi_r, rtol, atol);
        assert_close(b->xi_r, -a->xi_l, rtol, atol);
        assert_close(b->gamma_l, -a->gamma_r, rtol, atol);
        assert_close(b->gamma_r, -a->gamma_l, rtol, atol);
        assert_close(b->phidelta_l, -a->phidelta_r, rtol, atol);
        assert_close(b->phidelta_r, -a->phidelta_l, rtol, atol);
    } else {
        assert_close(b->y, a->y, rtol, atol);
        assert_close(b->z, a->z, rtol, atol);
        assert_close(b->chi_l, a->chi_l, rtol, atol);
        assert_close(b->chi_r, a->chi_r, rtol, atol);
        assert_close(b->xi_l, -a->xi_l, rtol, atol);
        assert_close(b->xi_r, -a->xi_r, rtol, atol);
        assert_close(b->gamma_l, a->gamma_l, rtol, atol);
        assert_close(b->gamma_r, a->gamma_r, rtol, atol);
        assert_close(b->phidelta_l, -a->phidelta_l, rtol, atol);
        assert_close(b->phidelta_r, -a->phidelta_r, rtol, atol);
    }
}

static void from_raw(const raw_contact *o, wheelset_contact *c)
{
    c->y = o->y;
    c->z = o->z;
    c->chi_l = o->chi_l;
    c->chi_r = o->chi_r;
    c->xi_l = o->xi_l;
    c->xi_r = o->xi_r;
    c->gamma_l = o->gamma_l;
    c->gamma_r = o->gamma_r;
    c->phidelta_l = o->delta_l;
    c->phidelta_r = o->delta_r;
    c->flags = 0u;
}

static void test_contact_symmetry(void **state)
{
    int s;
    (void)state;
    for (s = 0; s < NSETS; s++) {
        const wheelset_model *m = &sets[s].m;
        double psi[MAXSTATES], theta[MAXSTATES];
        int n = make_states(&sets[s], psi, theta), i;
        for (i = 0; i < n; i++) {
            wheelset_contact a, b, c;
            raw_contact oa, ob, oc;
            wheelset_contact ra, rb, rcc;
            assert_int_equal(wheelset_contact_solve(m, psi[i], theta[i], &a), WHEELSET_OK);
            assert_int_equal(wheelset_contact_solve(m, psi[i], -theta[i], &b), WHEELSET_OK);
            assert_int_equal(wheelset_contact_solve(m, -psi[i], theta[i], &c), WHEELSET_OK);
            check_mirror(&a, &b, 1, 5e-16, 1e-300);
            check_mirror(&a, &c, 0, 5e-16, 1e-300);
            assert_int_equal(a.flags, b.flags);
            assert_int_equal(a.flags, c.flags);

            assert_int_equal(raw_contact_solve(m->h, m->k, m->l, psi[i], theta[i], &oa), RAW_OK);
            assert_int_equal(raw_contact_solve(m->h, m->k, m->l, psi[i], -theta[i], &ob), RAW_OK);
            assert_int_equal(raw_contact_solve(m->h, m->k, m->l, -psi[i], theta[i], &oc), RAW_OK);
            from_raw(&oa, &ra);
            from_raw(&ob, &rb);
            from_raw(&oc, &rcc);
            check_mirror(&ra, &rb, 1, 1e-14, 1e-15);
            check_mirror(&ra, &rcc, 0, 1e-14, 1e-15);
        }
    }
}

/* ------------------------------------------------------------ bad input */

static void fill_sentinel(wheelset_contact *c)
{
    memset(c, 0xA5, sizeof *c);
}

static void expect_untouched(const wheelset_model *m, double psi, double theta, int want_code)
{
    wheelset_contact c, ref;
    int rc;
    fill_sentinel(&c);
    fill_sentinel(&ref);
    rc = wheelset_contact_solve(m, psi, theta, &c);
    if (rc != want_code)
        print_error("contact_solve(psi = %g, theta = %g) returned %d, want %d\n", psi, theta, rc,
                    want_code);
    assert_true(rc < 0);
    assert_int_equal(rc, want_code);
    assert_memory_equal(&c, &ref, sizeof c);
}

static void test_contact_bad_input(void **state)
{
    const wheelset_model *fig = &sets[0].m;
    const wheelset_model *real = &sets[2].m;
    wheelset_model bad;
    wheelset_contact c, ref;
    const double inf = INFINITY, nan_ = NAN;
    (void)state;

    /* NULL pointers */
    assert_true(wheelset_contact_solve(NULL, 0.1, 0.1, &c) < 0);
    assert_int_equal(wheelset_contact_solve(NULL, 0.1, 0.1, &c), WHEELSET_EINVAL);
    assert_int_equal(wheelset_contact_solve(fig, 0.1, 0.1, NULL), WHEELSET_EINVAL);
    fill_sentinel(&c);
    fill_sentinel(&ref);
    assert_int_equal(wheelset_contact_solve(NULL, 0.1, 0.1, &c), WHEELSET_EINVAL);
    assert_memory_equal(&c, &ref, sizeof c);

    /* NaN, +-Inf state */
    expect_untouched(fig, nan_, 0.1, WHEELSET_EINVAL);
    expect_untouched(fig, 0.1, nan_, WHEELSET_EINVAL);
    expect_untouched(fig, inf, 0.1, WHEELSET_EINVAL);
    expect_untouched(fig, -inf, 0.1, WHEELSET_EINVAL);
    expect_untouched(fig, 0.1, inf, WHEELSET_EINVAL);
    expect_untouched(fig, 0.1, -inf, WHEELSET_EINVAL);

    /* |psi| >= pi/2: for the real wheelset |h tan psi| < 1 still holds at
     * psi = 1.6 (h tan 1.6 = -0.85), so only the Euler-angle limit rejects it */
    expect_untouched(real, 1.6, 0.0, WHEELSET_EDOMAIN);
    expect_untouched(real, -1.6, 0.0, WHEELSET_EDOMAIN);
    expect_untouched(real, 3.0, 0.0, WHEELSET_EDOMAIN);
    expect_untouched(fig, 1.5707963267948966, 0.0, WHEELSET_EDOMAIN);
    /* |h tan psi| >= 1: for h = 0.5 beyond atan(2) = 1.1071 */
    expect_untouched(fig, 1.2, 0.0, WHEELSET_EDOMAIN);
    expect_untouched(fig, -1.2, 0.05, WHEELSET_EDOMAIN);

    /* non-physical models */
    bad = *fig;
    bad.h = 0.0;
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad.h = -0.5;
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad = *fig;
    bad.l = 1.0;
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad.l = 1.5;
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad = *fig;
    bad.k = 0.5;
    bad.l = 0.5; /* k - 1 + l = 0 */
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad.k = 0.2;
    bad.l = 0.1; /* k - 1 + l < 0 */
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad = *fig;
    bad.h = nan_;
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad = *fig;
    bad.k = inf;
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
    bad = *fig;
    bad.V = nan_;
    expect_untouched(&bad, 0.1, 0.1, WHEELSET_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_model_from_geometry),
        cmocka_unit_test(test_contact_vs_oracle),
        cmocka_unit_test(test_contact_flags),
        cmocka_unit_test(test_contact_symmetry),
        cmocka_unit_test(test_contact_bad_input),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}

/* test_phase.c - the phase plane: saddles (3.1.14), the apex and base-circle
 * restriction curves (3.1.7), (3.1.9) and the domain classification, checked
 * against references the library does not share:
 *   - the fields themselves (wheelset_field_Z vanishes at a fixed point; its
 *     Jacobian by Ridders-extrapolated finite differences classifies it);
 *   - the contact solver (2.3.30)-(2.3.31): on a restriction curve the
 *     contact point is exactly at the apex or the base circle;
 *   - the error contract (negative code, outputs byte-for-byte untouched).
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <string.h>

#include "assert_close.h"
#include "wheelset.h"
#include "wheelset_fixtures.h"

#define SENTINEL 0xA5
#define HALF_PI 1.57079632679489661923

static wheelset_model mk(double h, double k, double l, double V)
{
    wheelset_model m;
    m.h = h;
    m.k = k;
    m.l = l;
    m.V = V;
    return m;
}

static int untouched(const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0; i < n; i++)
        if (b[i] != SENTINEL)
            return 0;
    return 1;
}

/* ------------------------------------------------ Jacobian of Z (Ridders) */

static double Zc(const wheelset_model *m, double psi, double theta, int comp)
{
    double z[2];
    assert_int_equal(wheelset_field_Z(m, psi, theta, z), WHEELSET_OK);
    return z[comp];
}

/* d Z_comp / d (psi if wrt == 0, else theta) at (psi, theta): central
 * differences with steps h0/2^i, Richardson-extrapolated in h^2, the entry
 * with the smallest error estimate (Ridders' method). */
#define RID_N 10
static double dZ(const wheelset_model *m, double psi, double theta, int comp, int wrt,
                 double h0)
{
    double t[RID_N][RID_N], best = 0.0, e = DBL_MAX, h = h0;
    int i, j;
    for (i = 0; i < RID_N; i++) {
        double fac = 4.0;
        double dp = wrt == 0 ? h : 0.0, dt = wrt == 0 ? 0.0 : h;
        t[i][0] = (Zc(m, psi + dp, theta + dt, comp) - Zc(m, psi - dp, theta - dt, comp))
                  / (2.0 * h);
        for (j = 1; j <= i; j++) {
            double et;
            t[i][j] = t[i][j - 1] + (t[i][j - 1] - t[i - 1][j - 1]) / (fac - 1.0);
            fac *= 4.0;
            et = fmax(fabs(t[i][j] - t[i][j - 1]), fabs(t[i][j] - t[i - 1][j - 1]));
            if (et <= e) {
                e = et;
                best = t[i][j];
            }
        }
        if (i > 0 && fabs(t[i][i] - t[i - 1][i - 1]) >= 2.0 * e)
            break;
        h *= 0.5;
    }
    if (e == DBL_MAX)
        best = t[0][0];
    return best;
}

static void jacobian_Z(const wheelset_model *m, double psi, double theta, double J[2][2])
{
    const double h0 = 0.05;
    J[0][0] = dZ(m, psi, theta, 0, 0, h0);
    J[0][1] = dZ(m, psi, theta, 0, 1, h0);
    J[1][0] = dZ(m, psi, theta, 1, 0, h0);
    J[1][1] = dZ(m, psi, theta, 1, 1, h0);
}

/* J21 = d Z2/d psi at a fixed point (psi, 0) derived here by hand from
 * ERRATA E1: Z2 = h^2 sin psi (k - G)/(cos^2 psi - h^2 sin^2 psi) with
 * k - G = 0 there, so only -dG/dpsi survives:
 *   G = (cos psi - l)/cos^2 psi,  dG/dpsi = sin psi (cos psi - 2 l)/cos^3 psi. */
static double J21_hand(const wheelset_model *m, double psi)
{
    double c = cos(psi), s = sin(psi), h2 = m->h * m->h;
    return -h2 * s * s * (c - 2.0 * m->l) / (c * c * c * (c * c - h2 * s * s));
}

/* ----------------------------------------------------------------- saddles */

static void test_saddles_thesis(void **state)
{
    const wheelset_model m = thesis_model(0.1);
    double psi[2], z[2], J[2][2], maxJ = 0.0;
    int count, i;
    (void)state;
    assert_int_equal(wheelset_saddles(&m, psi, &count), WHEELSET_OK);
    assert_int_equal(count, 2);
    /* psi_3,4 = -+0.9072... (4 digits, truncated) */
    assert_true(psi[1] >= 0.9072 && psi[1] < 0.9073);
    assert_true(psi[0] == -psi[1]);
    for (i = 0; i < 2; i++) {
        double det, tr, disc, lam1, lam2;
        assert_int_equal(wheelset_field_Z(&m, psi[i], 0.0, z), WHEELSET_OK);
        /* 1e-14 absolute: Z1 = -sin 0 = 0 exactly; Z2 ~ h^2 sin psi (k - G)
         * with k - G rounded at a few ulp of k */
        assert_close(z[0], 0.0, 0.0, 1e-14);
        assert_close(z[1], 0.0, 0.0, 1e-14);
        jacobian_Z(&m, psi[i], 0.0, J);
        det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        tr = J[0][0] + J[1][1];
        disc = tr * tr - 4.0 * det;
        assert_true(disc > 0.0); /* real eigenvalues */
        lam1 = 0.5 * (tr + sqrt(disc));
        lam2 = 0.5 * (tr - sqrt(disc));
        assert_true(lam1 > 0.0 && lam2 < 0.0); /* of opposite sign: a saddle */
        /* the FD Jacobian against the hand derivation [[0, -1], [J21, 0]];
         * 1e-9: Ridders FD of Z reach ~1e-12 */
        assert_close(J[0][0], 0.0, 0.0, 1e-9);
        assert_close(J[0][1], -1.0, 1e-9, 0.0);
        assert_close(J[1][1], 0.0, 0.0, 1e-9);
        assert_close(J[1][0], J21_hand(&m, psi[i]), 1e-9, 0.0);
        if (rel_dev(J[1][0], J21_hand(&m, psi[i])) > maxJ)
            maxJ = rel_dev(J[1][0], J21_hand(&m, psi[i]));
        print_message("saddle psi = %.15f: Z = (%.1e, %.1e), eigenvalues %.12f, %.12f\n",
                      psi[i], z[0], z[1], lam1, lam2);
    }
    print_message("saddle Jacobian: FD vs hand-derived J21: max rel dev %.2e\n", maxJ);
}

static void test_saddles_none(void **state)
{
    /* 1 - 4kl < 0; both roots of (3.1.14) with cos > 1; the saddle beyond
     * the tangency limit |h tan psi| = 1 */
    const wheelset_model ms[3] = { { 0.5, 3.0, 0.2, 1.0 }, { 0.5, 0.3, 0.75, 1.0 },
                                   { 10.0, 1.36, 0.1, 1.0 } };
    int i;
    (void)state;
    for (i = 0; i < 3; i++) {
        double psi[2];
        int count = 77;
        assert_int_equal(wheelset_model_check(&ms[i]), WHEELSET_OK);
        memset(psi, SENTINEL, sizeof psi);
        assert_int_equal(wheelset_saddles(&ms[i], psi, &count), WHEELSET_OK);
        assert_int_equal(count, 0);
        assert_true(untouched(psi, sizeof psi));
    }
    /* the third: the root exists but is outside the tangency domain */
    {
        double c = (1.0 + sqrt(1.0 - 4.0 * 1.36 * 0.1)) / (2.0 * 1.36);
        assert_true(10.0 * tan(acos(c)) >= 1.0);
    }
}

static void test_centre_not_reported(void **state)
{
    /* k c^2 - c + l = 0 with k = 0.8, l = 0.3: c = 0.75 (saddle, c > 2l) and
     * c = 0.5 (centre, c < 2l), both inside |h tan psi| < 1 for h = 0.2 */
    const wheelset_model m = mk(0.2, 0.8, 0.3, 1.0);
    const double psi_c = acos(0.5), psi_s = acos(0.75);
    double psi[2], z[2], J[2][2], det, tr;
    int count;
    (void)state;
    assert_int_equal(wheelset_model_check(&m), WHEELSET_OK);
    assert_true(0.2 * tan(psi_c) < 1.0);
    /* the centre is a fixed point */
    assert_int_equal(wheelset_field_Z(&m, psi_c, 0.0, z), WHEELSET_OK);
    assert_close(z[0], 0.0, 0.0, 1e-14);
    assert_close(z[1], 0.0, 0.0, 1e-14); /* k - G rounded: few ulp */
    jacobian_Z(&m, psi_c, 0.0, J);
    det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    tr = J[0][0] + J[1][1];
    assert_true(det > 0.0);                  /* complex pair ... */
    assert_close(tr, 0.0, 0.0, 1e-9);        /* ... on the imaginary axis (FD) */
    assert_true(tr * tr - 4.0 * det < 0.0);
    assert_close(J[1][0], J21_hand(&m, psi_c), 1e-9, 0.0); /* Ridders FD */
    /* the saddle of the same model is a saddle */
    jacobian_Z(&m, psi_s, 0.0, J);
    assert_true(J[0][0] * J[1][1] - J[0][1] * J[1][0] < 0.0);
    /* and only the saddle is reported */
    assert_int_equal(wheelset_saddles(&m, psi, &count), WHEELSET_OK);
    assert_int_equal(count, 2);
    assert_close(psi[1], psi_s, 1e-14, 0.0); /* acos of a few-ulp root */
    assert_close(psi[0], -psi_s, 1e-14, 0.0);
    assert_true(fabs(fabs(psi[0]) - psi_c) > 0.1 && fabs(fabs(psi[1]) - psi_c) > 0.1);
}

/* ---------------------------------------------------- restriction curves */

typedef int (*curve_fn)(const wheelset_model *, double, int, double *);

static void chi_at(const wheelset_model *m, double psi, double theta, double *chi_l,
                   double *chi_r)
{
    wheelset_contact c;
    assert_int_equal(wheelset_contact_solve(m, psi, theta, &c), WHEELSET_OK);
    *chi_l = c.chi_l;
    *chi_r = c.chi_r;
}

static unsigned domain_flags(const wheelset_model *m, double psi, double theta)
{
    unsigned f;
    assert_int_equal(wheelset_domain(m, psi, theta, &f), WHEELSET_OK);
    return f;
}

/* Checks the curve of `is_apex` for model m on a psi grid; returns the
 * largest boundary residual (units of d). */
static double check_curve(const wheelset_model *m, int is_apex, int *n_ok, int *n_band)
{
    static const int branches[4] = { 1, -1, 2, -2 };
    const curve_fn f = is_apex ? wheelset_apex_curve : wheelset_base_curve;
    const unsigned flag = is_apex ? WHEELSET_DOMAIN_APEX : WHEELSET_DOMAIN_BASE;
    const double psimax = fmin(atan(1.0 / m->h), HALF_PI) * 0.999;
    double maxres = 0.0;
    int i, b;
    for (i = -20; i <= 20; i++) {
        double psi = psimax * (double)i / 20.0;
        for (b = 0; b < 4; b++) {
            double th, th_neg, th_mirror, chi_l, chi_r, res;
            int rc = f(m, psi, branches[b], &th);
            if (rc == WHEELSET_EDOMAIN)
                continue; /* no curve at this psi (arccos argument > 1) */
            assert_int_equal(rc, WHEELSET_OK);
            (*n_ok)++;
            /* branches +-1 and +-2 are mirror images; the curves are even
             * in psi (both exactly: cos is even, the sign is applied last) */
            assert_int_equal(f(m, psi, -branches[b], &th_neg), WHEELSET_OK);
            assert_true(th_neg == -th);
            assert_int_equal(f(m, -psi, branches[b], &th_mirror), WHEELSET_OK);
            assert_true(th_mirror == th);
            if (fabs(th) >= HALF_PI)
                continue;
            chi_at(m, psi, th, &chi_l, &chi_r);
            /* on the boundary: chi_r = -k or chi_l = k (apex),
             * chi_l = 0 or chi_r = 0 (base) */
            if (is_apex)
                res = fmin(fabs(chi_r + m->k), fabs(chi_l - m->k));
            else
                res = fmin(fabs(chi_l), fabs(chi_r));
            /* 1e-12 (1 + k) absolute: chi = -sin theta/(h W) +- Delta of
             * size ~k; theta from arccos is good to a few ulp, amplified
             * by d chi/d theta ~ 1/h */
            if (res > 1e-12 * (1.0 + m->k))
                print_error("%s curve, model (%g,%g,%g), psi = %.17g, branch %d: "
                            "theta = %.17g, chi_l = %.17g, chi_r = %.17g\n",
                            is_apex ? "apex" : "base", m->h, m->k, m->l, psi, branches[b],
                            th, chi_l, chi_r);
            assert_true(res <= 1e-12 * (1.0 + m->k));
            if (res > maxres)
                maxres = res;
            /* the band branches: just inside the flag is set, just outside
             * not - where the band around theta = 0 exists at this psi
             * (near the tangency limit chi -> infinity at theta = 0 and the
             * curves no longer bound a band containing theta = 0) */
            if ((branches[b] == 1 || branches[b] == -1) && th != 0.0
                && (domain_flags(m, psi, 0.0) & flag)) {
                (*n_band)++;
                unsigned fin = domain_flags(m, psi, th * (1.0 - 1e-6));
                unsigned fout = domain_flags(m, psi, th * (1.0 + 1e-6));
                if (!(fin & flag) || (fout & flag))
                    print_error("%s curve, model (%g,%g,%g), psi = %.17g, branch %d, "
                                "theta = %.17g: flags inside 0x%x, outside 0x%x\n",
                                is_apex ? "apex" : "base", m->h, m->k, m->l, psi,
                                branches[b], th, fin, fout);
                assert_true(fin & flag);
                assert_false(fout & flag);
            }
        }
    }
    return maxres;
}

static void test_restriction_curves(void **state)
{
    wheelset_model ms[4];
    double maxres = 0.0;
    int i, n_ok = 0, n_band = 0;
    (void)state;
    ms[0] = thesis_model(0.1);
    ms[1] = standard_model();
    ms[2] = mk(0.2, 3.0, 0.3, 2.5);
    ms[3] = mk(0.5, 1.36, 0.2, -1.0);
    for (i = 0; i < 4; i++) {
        double ra = check_curve(&ms[i], 1, &n_ok, &n_band);
        double rb = check_curve(&ms[i], 0, &n_ok, &n_band);
        maxres = fmax(maxres, fmax(ra, rb));
    }
    assert_true(n_ok > 300 && n_band > 200);
    print_message("restriction curves: %d points (%d with inside/outside flag checks), "
                  "max |chi - boundary| = %.2e (units of d)\n", n_ok, n_band, maxres);
}

static void test_restriction_branch_sides(void **state)
{
    /* branch +1 (theta > 0, so Sigma = -sin theta/(h W) < 0): the right
     * contact reaches the apex (chi_r = -k) and the left one the base
     * circle (chi_l = 0); branch -1 the mirror image. */
    const wheelset_model m = thesis_model(0.1);
    double th, chi_l, chi_r;
    (void)state;
    assert_int_equal(wheelset_apex_curve(&m, 0.2, 1, &th), WHEELSET_OK);
    assert_true(th > 0.0);
    chi_at(&m, 0.2, th, &chi_l, &chi_r);
    assert_close(chi_r, -m.k, 1e-12, 0.0);
    assert_int_equal(wheelset_apex_curve(&m, 0.2, -1, &th), WHEELSET_OK);
    chi_at(&m, 0.2, th, &chi_l, &chi_r);
    assert_close(chi_l, m.k, 1e-12, 0.0);
    assert_int_equal(wheelset_base_curve(&m, 0.2, 1, &th), WHEELSET_OK);
    assert_true(th > 0.0);
    chi_at(&m, 0.2, th, &chi_l, &chi_r);
    assert_close(chi_l, 0.0, 0.0, 1e-13); /* absolute: a zero, chi ~ 1 */
    assert_int_equal(wheelset_base_curve(&m, 0.2, -1, &th), WHEELSET_OK);
    chi_at(&m, 0.2, th, &chi_l, &chi_r);
    assert_close(chi_r, 0.0, 0.0, 1e-13); /* as above */
}

static void test_restriction_errors(void **state)
{
    const wheelset_model m = thesis_model(0.1);
    static const int badb[5] = { 0, 3, -3, 100, -2147483647 };
    const curve_fn fs[2] = { wheelset_apex_curve, wheelset_base_curve };
    int i, j;
    (void)state;
    for (j = 0; j < 2; j++) {
        double th;
        for (i = 0; i < 5; i++) {
            memset(&th, SENTINEL, sizeof th);
            assert_int_equal(fs[j](&m, 0.1, badb[i], &th), WHEELSET_EINVAL);
            assert_true(untouched(&th, sizeof th));
        }
        /* |h tan psi| >= 1: atan(2) = 1.107 for h = 0.5 */
        memset(&th, SENTINEL, sizeof th);
        assert_int_equal(fs[j](&m, 1.2, 1, &th), WHEELSET_EDOMAIN);
        assert_int_equal(fs[j](&m, -1.2, 2, &th), WHEELSET_EDOMAIN);
        assert_int_equal(fs[j](&m, atan(2.0) + 1e-12, 1, &th), WHEELSET_EDOMAIN);
        assert_int_equal(fs[j](&m, HALF_PI, 1, &th), WHEELSET_EDOMAIN);
        assert_int_equal(fs[j](&m, 2.0, 1, &th), WHEELSET_EDOMAIN);
        assert_true(untouched(&th, sizeof th));
    }
}

/* ------------------------------------------------------------------ domain */

static void test_domain_grid(void **state)
{
    wheelset_model ms[6];
    int i, a, b, n = 0, n_phys = 0, n_tan0 = 0;
    (void)state;
    ms[0] = thesis_model(0.1);
    ms[1] = standard_model();
    ms[2] = mk(0.2, 3.0, 0.3, 2.5);
    ms[3] = mk(0.2, 0.8, 0.3, 1.0);
    ms[4] = mk(1.5, 0.9, 0.4, 1.0);
    ms[5] = mk(0.5, 1.36, 0.1, -2.0); /* running backwards */
    for (i = 0; i < 6; i++) {
        const wheelset_model *m = &ms[i];
        for (a = -60; a <= 60; a++) {
            double psi = 1.55 * (double)a / 60.0;
            for (b = -60; b <= 60; b++) {
                /* theta on a grid scaled to the band ~h (1 - l) and beyond */
                double theta = (double)b / 60.0 * (b % 2 ? 1.5 : 4.0 * m->h);
                unsigned f, want = 0u;
                wheelset_contact c;
                double S;
                int rc_c, rc_s;
                assert_int_equal(wheelset_domain(m, psi, theta, &f), WHEELSET_OK);
                rc_c = wheelset_contact_solve(m, psi, theta, &c);
                n++;
                if (m->h * tan(fabs(psi)) >= 1.0) {
                    /* no tangency: classified with flags 0, no error */
                    assert_int_equal(rc_c, WHEELSET_EDOMAIN);
                    assert_int_equal(f, 0u);
                    n_tan0++;
                    continue;
                }
                assert_int_equal(rc_c, WHEELSET_OK);
                want = WHEELSET_DOMAIN_TANGENT;
                if (c.chi_l < m->k && c.chi_r > -m->k)
                    want |= WHEELSET_DOMAIN_APEX;
                if (c.chi_l > 0.0 && c.chi_r < 0.0)
                    want |= WHEELSET_DOMAIN_BASE;
                rc_s = wheelset_speed_S(m, psi, theta, &S);
                /* REGULAR iff speed_S succeeds with S > 0 (V > 0).  For
                 * V < 0, S = V W/(cos psi D) is negative wherever D > 0, so
                 * the flag is compared with S/V > 0, i.e. D > 0, which is
                 * what the flag means (the header's "S finite and positive"
                 * holds only for V > 0). */
                if (rc_s == WHEELSET_OK && (m->V > 0.0 ? S > 0.0 : S < 0.0))
                    want |= WHEELSET_DOMAIN_REGULAR;
                if (f != want)
                    print_error("model (%g,%g,%g,%g) psi = %.17g theta = %.17g: flags 0x%x, "
                                "want 0x%x (chi_l %.17g chi_r %.17g, S rc %d)\n",
                                m->h, m->k, m->l, m->V, psi, theta, f, want, c.chi_l,
                                c.chi_r, rc_s);
                assert_int_equal(f, want);
                /* the contact solver's own flags say the same */
                assert_int_equal(c.flags & WHEELSET_CONTACT_APEX_OK,
                                 (want & WHEELSET_DOMAIN_APEX) ? WHEELSET_CONTACT_APEX_OK : 0u);
                assert_int_equal(c.flags & WHEELSET_CONTACT_BASE_OK,
                                 (want & WHEELSET_DOMAIN_BASE) ? WHEELSET_CONTACT_BASE_OK : 0u);
                /* the physical region lies inside REGULAR (header, ERRATA) */
                if ((f & WHEELSET_DOMAIN_PHYSICAL) == WHEELSET_DOMAIN_PHYSICAL) {
                    n_phys++;
                    assert_true(f & WHEELSET_DOMAIN_REGULAR);
                }
            }
        }
    }
    print_message("domain grid: %d states, %d physical, %d without tangency; all flags "
                  "agree with contact_solve/speed_S\n", n, n_phys, n_tan0);
    assert_true(n_phys > 100 && n_tan0 > 100);
}

static void test_domain_tangent_and_edomain(void **state)
{
    const wheelset_model m = thesis_model(0.1);
    static const double bad_psi[6] = { HALF_PI, -HALF_PI, 1.5707963267948968, 2.0, -3.0, 10.0 };
    unsigned f;
    int i;
    (void)state;
    /* |h tan psi| >= 1 but |psi| < pi/2: OK with flags 0 */
    f = 0xFFFFu;
    assert_int_equal(wheelset_domain(&m, 1.2, 0.0, &f), WHEELSET_OK);
    assert_int_equal(f, 0u);
    f = 0xFFFFu;
    assert_int_equal(wheelset_domain(&m, -1.5, 0.3, &f), WHEELSET_OK);
    assert_int_equal(f, 0u);
    /* just inside the tangency limit: TANGENT set */
    assert_int_equal(wheelset_domain(&m, atan(2.0) * (1.0 - 1e-9), 0.0, &f), WHEELSET_OK);
    assert_true(f & WHEELSET_DOMAIN_TANGENT);
    /* |psi| >= pi/2: EDOMAIN, untouched */
    for (i = 0; i < 6; i++) {
        memset(&f, SENTINEL, sizeof f);
        assert_int_equal(wheelset_domain(&m, bad_psi[i], 0.0, &f), WHEELSET_EDOMAIN);
        assert_true(untouched(&f, sizeof f));
    }
}

static void test_real_wheelset_band(void **state)
{
    const wheelset_model m = standard_model();
    const double band = m.h * (1.0 - m.l);
    double tb, ta;
    unsigned f;
    (void)state;
    assert_int_equal(wheelset_base_curve(&m, 0.0, 1, &tb), WHEELSET_OK);
    assert_int_equal(wheelset_apex_curve(&m, 0.0, 1, &ta), WHEELSET_OK);
    print_message("real wheelset at psi = 0: base curve theta = %.10g, h (1-l) = %.10g "
                  "(rel dev %.2e); apex curve theta = %.10g\n",
                  tb, band, rel_dev(tb, band), ta);
    /* 1%: |theta| < h (1 - l) is the small-h approximation (ERRATA, Domain) */
    assert_close(tb, band, 1e-2, 0.0);
    assert_true(ta > tb); /* the base circle binds */
    f = domain_flags(&m, 0.0, 0.99 * tb);
    assert_int_equal(f & WHEELSET_DOMAIN_PHYSICAL, WHEELSET_DOMAIN_PHYSICAL);
    assert_true(f & WHEELSET_DOMAIN_REGULAR);
    f = domain_flags(&m, 0.0, -0.99 * tb);
    assert_int_equal(f & WHEELSET_DOMAIN_PHYSICAL, WHEELSET_DOMAIN_PHYSICAL);
    f = domain_flags(&m, 0.0, 1.01 * tb);
    assert_true((f & WHEELSET_DOMAIN_PHYSICAL) != WHEELSET_DOMAIN_PHYSICAL);
    f = domain_flags(&m, 0.0, -1.01 * tb);
    assert_true((f & WHEELSET_DOMAIN_PHYSICAL) != WHEELSET_DOMAIN_PHYSICAL);
}

/* --------------------------------------------------------------- bad input */

#define N_BAD_MODELS 10
static void bad_models(wheelset_model bm[N_BAD_MODELS])
{
    const wheelset_model ok = WS_THESIS_MODEL(0.1);
    int i;
    for (i = 0; i < N_BAD_MODELS; i++)
        bm[i] = ok;
    bm[0].h = NAN;
    bm[1].k = INFINITY;
    bm[2].l = NAN;
    bm[3].V = -INFINITY;
    bm[4].h = 0.0;
    bm[5].h = -0.5;
    bm[6].l = 1.0;
    bm[7].k = 0.75, bm[7].l = 0.25; /* k - 1 + l = 0 exactly */
    bm[8].k = 0.5;                  /* k - 1 + l < 0 */
    bm[9].V = NAN;
}

static void test_bad_input(void **state)
{
    const wheelset_model ok = WS_THESIS_MODEL(0.1);
    const double nonfinite[3] = { NAN, INFINITY, -INFINITY };
    wheelset_model bm[N_BAD_MODELS];
    unsigned f;
    double th, psi2[2];
    int count, i;
    (void)state;
    bad_models(bm);
    for (i = 0; i < N_BAD_MODELS + 1; i++) {
        const wheelset_model *m = i < N_BAD_MODELS ? &bm[i] : NULL;
        memset(&f, SENTINEL, sizeof f);
        memset(&th, SENTINEL, sizeof th);
        memset(psi2, SENTINEL, sizeof psi2);
        memset(&count, SENTINEL, sizeof count);
        assert_true(wheelset_domain(m, 0.1, 0.01, &f) == WHEELSET_EINVAL);
        assert_true(wheelset_apex_curve(m, 0.1, 1, &th) == WHEELSET_EINVAL);
        assert_true(wheelset_base_curve(m, 0.1, -1, &th) == WHEELSET_EINVAL);
        assert_true(wheelset_saddles(m, psi2, &count) == WHEELSET_EINVAL);
        assert_true(untouched(&f, sizeof f));
        assert_true(untouched(&th, sizeof th));
        assert_true(untouched(psi2, sizeof psi2));
        assert_true(untouched(&count, sizeof count));
    }
    for (i = 0; i < 3; i++) {
        memset(&f, SENTINEL, sizeof f);
        memset(&th, SENTINEL, sizeof th);
        assert_int_equal(wheelset_domain(&ok, nonfinite[i], 0.0, &f), WHEELSET_EINVAL);
        assert_int_equal(wheelset_domain(&ok, 0.0, nonfinite[i], &f), WHEELSET_EINVAL);
        assert_int_equal(wheelset_apex_curve(&ok, nonfinite[i], 1, &th), WHEELSET_EINVAL);
        assert_int_equal(wheelset_base_curve(&ok, nonfinite[i], 1, &th), WHEELSET_EINVAL);
        assert_true(untouched(&f, sizeof f));
        assert_true(untouched(&th, sizeof th));
    }
    /* NULL outputs */
    assert_true(wheelset_domain(&ok, 0.1, 0.0, NULL) < 0);
    assert_true(wheelset_apex_curve(&ok, 0.1, 1, NULL) < 0);
    assert_true(wheelset_base_curve(&ok, 0.1, 1, NULL) < 0);
    memset(&count, SENTINEL, sizeof count);
    assert_true(wheelset_saddles(&ok, NULL, &count) < 0);
    assert_true(untouched(&count, sizeof count));
    memset(psi2, SENTINEL, sizeof psi2);
    assert_true(wheelset_saddles(&ok, psi2, NULL) < 0);
    assert_true(untouched(psi2, sizeof psi2));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_saddles_thesis),
        cmocka_unit_test(test_saddles_none),
        cmocka_unit_test(test_centre_not_reported),
        cmocka_unit_test(test_restriction_curves),
        cmocka_unit_test(test_restriction_branch_sides),
        cmocka_unit_test(test_restriction_errors),
        cmocka_unit_test(test_domain_grid),
        cmocka_unit_test(test_domain_tangent_and_edomain),
        cmocka_unit_test(test_real_wheelset_band),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

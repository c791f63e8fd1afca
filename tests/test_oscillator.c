/* test_oscillator.c - the reduced oscillator (3.3.1)
 *   psi'' + omega2 psi + mu psi^3 + nu psi psi'^2 = 0
 * checked against references the library does not share:
 *   - trajectories of (3.3.1) integrated by a classical RK4 written here
 *     (energy conservation, the numerically measured frequency, the
 *     perturbation solution);
 *   - central finite differences of the library's own functions (dE/dt = 0
 *     along the flow, Hamilton's equations, U' = the force);
 *   - composite Gauss-Legendre quadrature of the potential integral
 *     (3.3.12) with nodes computed here;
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
#define TWO_PI 6.28318530717958647692

static wheelset_cubic osc(double omega2, double mu, double nu)
{
    wheelset_cubic c;
    memset(&c, 0, sizeof c);
    c.omega2 = omega2;
    c.mu = mu;
    c.nu = nu;
    return c;
}

/* The corrected real-wheelset set (R = 0.46 m, alpha = atan(1/40), r = 0.3 m,
 * d = 0.75 m, v = 30 m/s) from wheelset_cubic_coeffs. */
static wheelset_cubic real_set(void)
{
    wheelset_model m = standard_model();
    wheelset_cubic c;
    assert_int_equal(wheelset_cubic_coeffs(&m, &c), WHEELSET_OK);
    return c;
}

/* ------------------------------------------------------------------ RK4 */

/* psi'' from (3.3.1), written here from the equation. */
static double psiddot(const wheelset_cubic *c, double psi, double psidot)
{
    return -(c->omega2 * psi + c->mu * psi * psi * psi + c->nu * psi * psidot * psidot);
}

static void rk4_step(const wheelset_cubic *c, double y[2], double dt)
{
    double k1[2], k2[2], k3[2], k4[2];
    k1[0] = y[1];
    k1[1] = psiddot(c, y[0], y[1]);
    k2[0] = y[1] + 0.5 * dt * k1[1];
    k2[1] = psiddot(c, y[0] + 0.5 * dt * k1[0], k2[0]);
    k3[0] = y[1] + 0.5 * dt * k2[1];
    k3[1] = psiddot(c, y[0] + 0.5 * dt * k2[0], k3[0]);
    k4[0] = y[1] + dt * k3[1];
    k4[1] = psiddot(c, y[0] + dt * k3[0], k4[0]);
    y[0] += dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]);
    y[1] += dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]);
}

static double energy(const wheelset_cubic *c, double psi, double psidot)
{
    double E;
    assert_int_equal(wheelset_energy(c, psi, psidot, &E), WHEELSET_OK);
    return E;
}

/* Max relative drift of E over `periods` periods, `nper` RK4 steps each. */
static double energy_drift(const wheelset_cubic *c, double A, int periods, int nper)
{
    double y[2] = { A, 0.0 };
    double dt = TWO_PI / sqrt(c->omega2) / (double)nper;
    double E0 = energy(c, A, 0.0), drift = 0.0;
    long i, n = (long)periods * nper;
    for (i = 0; i < n; i++) {
        double dev;
        rk4_step(c, y, dt);
        dev = fabs(energy(c, y[0], y[1]) - E0) / fabs(E0);
        if (dev > drift)
            drift = dev;
    }
    return drift;
}

static void test_energy_conserved(void **state)
{
    wheelset_cubic sets[3];
    const double amp[3] = { 0.5, 0.3, 1.0 };
    const char *names[3] = { "thesis (1,-7/6,-3)", "real wheelset", "Duffing (1,0.5,0)" };
    int i;
    (void)state;
    sets[0] = osc(1.0, -7.0 / 6.0, -3.0);
    sets[1] = real_set();
    sets[2] = osc(1.0, 0.5, 0.0);
    for (i = 0; i < 3; i++) {
        double drift = energy_drift(&sets[i], amp[i], 20, 20000);
        print_message("E drift along RK4 trajectory (%s, A = %g, 20 periods, 2e4 steps/period): "
                      "%.2e\n", names[i], amp[i], drift);
        /* 1e-12: RK4 truncation (omega dt)^4 ~ 1e-14 per period and the
         * rounding random walk over 4e5 steps (~1e-14) are both well below
         * it; an E that is not a first integral of (3.3.1) drifts at O(1)
         * of the nonlinear part (~1e-2 here). */
        assert_true(drift < 1e-12);
    }
}

/* ------------------------------------------------ finite-difference checks */

typedef double (*fn1)(const wheelset_cubic *c, double a, double b);

static double central(fn1 f, const wheelset_cubic *c, double a, double b, int wrt, double h)
{
    if (wrt == 0)
        return (f(c, a + h, b) - f(c, a - h, b)) / (2.0 * h);
    return (f(c, a, b + h) - f(c, a, b - h)) / (2.0 * h);
}

/* First derivative of f with respect to argument wrt by Ridders' method:
 * central differences with steps h0, h0/2, ..., Richardson-extrapolated
 * in h^2 (Neville table); returns the entry with the smallest error
 * estimate, which goes to *err.  Independent of the library's formulas. */
#define RID_N 10
static double d_first(fn1 f, const wheelset_cubic *c, double a, double b, int wrt, double h0,
                      double *err)
{
    double t[RID_N][RID_N], best = 0.0, e = DBL_MAX, h = h0;
    int i, j;
    t[0][0] = central(f, c, a, b, wrt, h);
    for (i = 1; i < RID_N; i++) {
        double fac = 4.0;
        h *= 0.5;
        t[i][0] = central(f, c, a, b, wrt, h);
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
        if (fabs(t[i][i] - t[i - 1][i - 1]) >= 2.0 * e)
            break;
    }
    if (err)
        *err = e;
    return best;
}

static double f_energy(const wheelset_cubic *c, double psi, double psidot)
{
    return energy(c, psi, psidot);
}

static double f_ham(const wheelset_cubic *c, double psi, double p)
{
    double H;
    assert_int_equal(wheelset_hamiltonian(c, psi, p, &H), WHEELSET_OK);
    return H;
}

static double f_pot(const wheelset_cubic *c, double psi, double unused)
{
    double U;
    (void)unused;
    assert_int_equal(wheelset_potential(c, psi, &U), WHEELSET_OK);
    return U;
}

#define N_STATES 6
static const double STATES[N_STATES][2] = {
    { 0.3, 0.2 }, { -0.5, 0.7 }, { 0.1, -1.3 }, { 0.7, 0.0 }, { -0.05, 0.01 }, { 0.8, -0.4 }
};

static void test_dEdt_fd(void **state)
{
    wheelset_cubic sets[4];
    double maxdev = 0.0;
    int i, j;
    (void)state;
    sets[0] = osc(1.0, -7.0 / 6.0, -3.0);
    sets[1] = real_set();
    sets[2] = osc(1.0, 0.5, 0.0);
    sets[3] = osc(2.0, 1.5, 0.7);
    for (i = 0; i < 4; i++) {
        for (j = 0; j < N_STATES; j++) {
            double psi = STATES[j][0], pd = STATES[j][1];
            double Ep = d_first(f_energy, &sets[i], psi, pd, 0, 0.1, NULL);
            double Ev = d_first(f_energy, &sets[i], psi, pd, 1, 0.1, NULL);
            double a = Ep * pd, b = Ev * psiddot(&sets[i], psi, pd);
            double scale = fabs(a) + fabs(b) + 1e-300;
            double dev = fabs(a + b) / scale;
            /* 1e-10 relative to the two terms that cancel: Ridders-extrapolated
             * central differences reach ~1e-12 (rounding eps |E|/h at the
             * chosen step h ~ 1e-2 dominates). */
            if (scale > 1e-12)
                assert_true(dev < 1e-10);
            if (dev > maxdev && scale > 1e-12)
                maxdev = dev;
        }
    }
    print_message("dE/dt along the flow by FD of wheelset_energy: max |dE/dt|/scale = %.2e\n",
                  maxdev);
}

static void test_hamiltonian(void **state)
{
    wheelset_cubic sets[4];
    double maxHE = 0.0, maxFD = 0.0, maxL = 0.0, maxflow = 0.0;
    int i, j;
    (void)state;
    sets[0] = osc(1.0, -7.0 / 6.0, -3.0);
    sets[1] = real_set();
    sets[2] = osc(1.0, 0.5, 0.0);
    sets[3] = osc(2.0, 1.5, 0.7);
    for (i = 0; i < 4; i++) {
        const wheelset_cubic *c = &sets[i];
        for (j = 0; j < N_STATES; j++) {
            double psi = STATES[j][0], pd = STATES[j][1];
            double p, H, E, T, U, L, eqs[2], dHdp, dHdpsi, pdot;
            double ex = exp(c->nu * psi * psi);
            assert_int_equal(wheelset_momentum(c, psi, pd, &p), WHEELSET_OK);
            /* p = psidot e^(nu psi^2) (3.3.63): 2 roundings */
            assert_close(p, pd * ex, 1e-15, 0.0);
            assert_int_equal(wheelset_hamiltonian(c, psi, p, &H), WHEELSET_OK);
            assert_int_equal(wheelset_energy(c, psi, pd, &E), WHEELSET_OK);
            /* 1e-13 (and 1e-15 absolute for E ~ 0): H and E are sums of
             * the same U and T computed through p and back */
            assert_close(H, E, 1e-13, 1e-15);
            if (rel_dev(H, E) > maxHE)
                maxHE = rel_dev(H, E);

            /* Hamilton's equations vs FD of H: dpsi/dt = dH/dp,
             * dp/dt = -dH/dpsi */
            assert_int_equal(wheelset_hamilton_eqs(c, psi, p, eqs), WHEELSET_OK);
            dHdp = d_first(f_ham, c, psi, p, 1, 0.1, NULL);
            dHdpsi = d_first(f_ham, c, psi, p, 0, 0.1, NULL);
            /* 1e-10 relative (+1e-12 absolute where a rate is ~0): FD of
             * H (Ridders) reach ~2e-13 here; see test_dEdt_fd */
            assert_close(eqs[0], dHdp, 1e-10, 1e-12);
            assert_close(eqs[1], -dHdpsi, 1e-10, 1e-12);
            if (rel_dev(eqs[0], dHdp) > maxFD && fabs(dHdp) > 1e-10)
                maxFD = rel_dev(eqs[0], dHdp);
            if (rel_dev(eqs[1], -dHdpsi) > maxFD && fabs(dHdpsi) > 1e-10)
                maxFD = rel_dev(eqs[1], -dHdpsi);

            /* ... and vs the flow of (3.3.1): dpsi/dt = psidot,
             * dp/dt = d/dt (psidot e^(nu psi^2)) = e^(nu psi^2) (psi'' + 2 nu psi psidot^2) */
            pdot = ex * (psiddot(c, psi, pd) + 2.0 * c->nu * psi * pd * pd);
            /* 1e-14 relative, 1e-14 absolute (cancellation inside pdot
             * when its two terms nearly cancel) */
            assert_close(eqs[0], pd, 1e-14, 1e-14);
            assert_close(eqs[1], pdot, 1e-13, 1e-14 * (fabs(ex * psiddot(c, psi, pd))
                                                       + fabs(2.0 * c->nu * psi * pd * pd * ex)));
            if (rel_dev(eqs[1], pdot) > maxflow)
                maxflow = rel_dev(eqs[1], pdot);

            /* L = T - U and L = p psidot - E */
            assert_int_equal(wheelset_kinetic(c, psi, pd, &T), WHEELSET_OK);
            assert_int_equal(wheelset_potential(c, psi, &U), WHEELSET_OK);
            assert_int_equal(wheelset_lagrangian(c, psi, pd, &L), WHEELSET_OK);
            /* T (3.3.14) from the test's own exp: 2 roundings + exp */
            assert_close(T, 0.5 * pd * pd * ex, 1e-15, 0.0);
            assert_close(L, T - U, 1e-15, 1e-300); /* same T, U: 1 rounding */
            /* p psidot - E = 2T - T - U: cancellation bounded by |T| + |U| */
            assert_close(L, p * pd - E, 0.0, 1e-15 * (fabs(T) + fabs(U) + fabs(E)));
            if (fabs(L - (p * pd - E)) / (fabs(T) + fabs(U) + 1e-300) > maxL)
                maxL = fabs(L - (p * pd - E)) / (fabs(T) + fabs(U) + 1e-300);
            /* E = T + U */
            assert_close(E, T + U, 1e-15, 1e-300);
        }
    }
    print_message("H(psi,p(psi,psidot)) vs E: max rel dev %.2e; Hamilton eqs vs FD of H: %.2e; "
                  "dp/dt vs flow of (3.3.1): %.2e; L vs p psidot - E: %.2e (rel. to |T|+|U|)\n",
                  maxHE, maxFD, maxflow, maxL);
}

/* ------------------------------------------------------------- potential */

/* Gauss-Legendre nodes/weights on [-1, 1] by Newton on P_n (computed here). */
#define GL_N 16
static void gauss_legendre(double x[GL_N], double w[GL_N])
{
    const double pi = 3.14159265358979323846;
    int i, j, it;
    for (i = 0; i < GL_N; i++) {
        double z = cos(pi * ((double)i + 0.75) / ((double)GL_N + 0.5)), pp = 1.0;
        for (it = 0; it < 100; it++) {
            double p1 = 1.0, p2 = 0.0, z1;
            for (j = 1; j <= GL_N; j++) {
                double p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / (double)j;
            }
            pp = GL_N * (z * p1 - p2) / (z * z - 1.0);
            z1 = z;
            z = z1 - p1 / pp;
            if (fabs(z - z1) < 1e-16)
                break;
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * pp * pp);
    }
}

/* int_0^psi (omega2 s + mu s^3) e^(nu s^2) ds by composite Gauss-Legendre,
 * `panels` equal panels of GL_N nodes, summed with Kahan compensation. */
static double U_quad(const wheelset_cubic *c, double psi, int panels)
{
    double x[GL_N], w[GL_N], sum = 0.0, comp = 0.0;
    double hw = psi / (double)panels;
    int i, j;
    gauss_legendre(x, w);
    for (i = 0; i < panels; i++) {
        double mid = ((double)i + 0.5) * hw;
        for (j = 0; j < GL_N; j++) {
            double s = mid + 0.5 * hw * x[j];
            double term = 0.5 * hw * w[j] * (c->omega2 * s + c->mu * s * s * s)
                          * exp(c->nu * s * s);
            double y = term - comp, t = sum + y;
            comp = (t - sum) - y;
            sum = t;
        }
    }
    return sum;
}

static void test_gauss_legendre_selfcheck(void **state)
{
    double x[GL_N], w[GL_N], s0 = 0.0, s30 = 0.0;
    int i;
    (void)state;
    gauss_legendre(x, w);
    for (i = 0; i < GL_N; i++) {
        s0 += w[i];
        s30 += w[i] * pow(x[i], 30.0);
    }
    /* the rule integrates 1 and x^30 exactly (degree <= 2n-1 = 31) */
    assert_close(s0, 2.0, 1e-15, 0.0);
    assert_close(s30, 2.0 / 31.0, 1e-14, 0.0); /* sum of 16 terms */
}

static void test_potential_quadrature(void **state)
{
    /* (omega2, mu, nu, psi): omega2, mu >= 0 or |psi| below the saddle so
     * that the integrand keeps one sign and relative accuracy is meaningful */
    static const double cases[][4] = {
        { 1.0, 0.5, 1e-13, 0.8 },
        { 1.0, 0.5, 1e-8, 0.8 },
        { 1.0, 0.5, -1e-8, 0.8 },
        { 1.0, 0.5, -30.0, 1.0 },      /* nu psi^2 = -30 */
        { 1.0, 0.5, 30.0, 1.0 },       /* +30 */
        { 2.0, 3.0, -30.0 / 9.0, 3.0 },/* -30 */
        { 1.0, 0.5, -0.5, 1.0 },       /* series side */
        { 1.0, 0.5, 0.5, 1.0 },
        { 1.0, 0.5, -1.0, 1.0 },       /* on the switch */
        { 1.0, 0.5, 1.0, 1.0 },
        { 1.0, 0.5, -1.0, 1.0 - 1e-12 },/* just below/above the switch */
        { 1.0, 0.5, -1.0, 1.0 + 1e-12 },
        { 1.0, 0.5, 1.0, 1.0 - 1e-12 },
        { 1.0, 0.5, 1.0, 1.0 + 1e-12 },
        { 1.0, 0.5, -1.5, 1.0 },       /* closed-form side */
        { 1.0, 0.5, 1.5, 1.0 },
        { 1.0, -7.0 / 6.0, -3.0, 0.5 },/* the thesis' set, below its saddle */
        { 1.0, -7.0 / 6.0, -3.0, -0.7 },
        { 69.3, 59.9, -4.07, 0.6 },    /* the real-wheelset set */
        { 1.0, 0.0, 2.0, 0.9 },        /* mu = 0 */
        { 0.0, 1.0, -2.0, 0.9 },       /* omega2 = 0 */
        { 1.0, 0.5, 0.0, 0.3 },        /* Duffing */
    };
    const int n = (int)(sizeof cases / sizeof cases[0]);
    double maxdev = 0.0, maxfd = 0.0;
    int i;
    (void)state;
    for (i = 0; i < n; i++) {
        wheelset_cubic c = osc(cases[i][0], cases[i][1], cases[i][2]);
        double psi = cases[i][3], U, Uq, Uq2, dU, force, h, err;
        assert_int_equal(wheelset_potential(&c, psi, &U), WHEELSET_OK);
        Uq = U_quad(&c, psi, 64);
        Uq2 = U_quad(&c, psi, 128);
        /* the quadrature itself converged (64 vs 128 panels) */
        assert_close(Uq, Uq2, 2e-15, 0.0); /* Kahan-summed, few ulp */
        /* 1e-13 relative: the library's expm1/series forms are a few ulp,
         * the quadrature ~1e-15; the closed form beyond |s| = 1 loses at
         * most a factor 4 (s = -1) */
        assert_close(U, Uq, 1e-13, 0.0);
        if (rel_dev(U, Uq) > maxdev)
            maxdev = rel_dev(U, Uq);
        print_message("U(omega2=%g, mu=%g, nu=%g, psi=%.13g) = %.17g, quadrature %.17g, "
                      "rel dev %.1e\n", c.omega2, c.mu, c.nu, psi, U, Uq, rel_dev(U, Uq));

        /* U' == (omega2 psi + mu psi^3) e^(nu psi^2) */
        h = 0.1 * fabs(psi) / (1.0 + sqrt(fabs(c.nu)) * fabs(psi));
        dU = d_first(f_pot, &c, psi, 0.0, 0, h, &err);
        force = (c.omega2 * psi + c.mu * psi * psi * psi) * exp(c.nu * psi * psi);
        /* 1e-9 relative: Ridders FD, step scaled to the width 1/sqrt|nu|
         * of the exponential; plus an absolute 10 times the Ridders error
         * estimate and 1e-13 |U/psi|: the rounding floor ~eps |U|/h of the
         * difference quotient (it matters at nu psi^2 = -30, where U' ~ 1e-13
         * but U ~ 1e-2) */
        assert_close(dU, force, 1e-9, 10.0 * err + 1e-13 * fabs(U / psi));
        if (rel_dev(dU, force) > maxfd && fabs(force) > 1e-3 * fabs(U / psi))
            maxfd = rel_dev(dU, force);
    }
    print_message("U vs Gauss-Legendre quadrature (%d cases): max rel dev %.2e; "
                  "U' (FD) vs force: %.2e (where resolved)\n", n, maxdev, maxfd);
}

static void test_potential_continuity_at_switch(void **state)
{
    /* U as a function of nu at fixed psi = 1 is smooth across |nu psi^2| = 1:
     * values just below and above differ by the derivative times the step. */
    const double s0[2] = { -1.0, 1.0 };
    int i;
    (void)state;
    for (i = 0; i < 2; i++) {
        wheelset_cubic lo = osc(1.0, 0.5, s0[i] * (1.0 - 1e-15));
        wheelset_cubic hi = osc(1.0, 0.5, s0[i] * (1.0 + 1e-15));
        double Ul, Uh;
        assert_int_equal(wheelset_potential(&lo, 1.0, &Ul), WHEELSET_OK);
        assert_int_equal(wheelset_potential(&hi, 1.0, &Uh), WHEELSET_OK);
        /* dU/dnu ~ U at psi = 1, so the true change is ~2e-15 relative;
         * 1e-14 allows a few ulp of each branch */
        assert_close(Uh, Ul, 1e-14, 0.0);
    }
}

static void test_duffing_limit(void **state)
{
    static const double psis[] = { 0.0, 1e-8, 0.3, -0.9, 1.7, -3.0 };
    int i;
    (void)state;
    for (i = 0; i < (int)(sizeof psis / sizeof psis[0]); i++) {
        double psi = psis[i], U0, U13, p2 = psi * psi;
        wheelset_cubic c0 = osc(1.3, -0.4, 0.0), c13 = osc(1.3, -0.4, 1e-13);
        double duff = c0.omega2 * p2 / 2.0 + c0.mu * p2 * p2 / 4.0;
        /* first-order term in nu of (3.3.12):
         * nu int (omega2 s^3 + mu s^5) = nu (omega2 psi^4/4 + mu psi^6/6) */
        double first = 1e-13 * (c0.omega2 * p2 * p2 / 4.0 + c0.mu * p2 * p2 * p2 / 6.0);
        assert_int_equal(wheelset_potential(&c0, psi, &U0), WHEELSET_OK);
        assert_int_equal(wheelset_potential(&c13, psi, &U13), WHEELSET_OK);
        /* nu = 0: (3.3.21) exactly up to the order of the operations
         * (<= 2 ulp; absolute part for the zero of U where omega2 psi^2/2 =
         * -mu psi^4/4 is not reached here) */
        assert_close(U0, duff, 1e-15, 1e-300);
        /* nu = 1e-13: Duffing + the O(nu) term; O(nu^2) ~ 1e-26 */
        assert_close(U13, duff + first, 1e-15, 1e-300);
        /* the O(nu) correction is really there (resolved) for |psi| >= 1 */
        if (fabs(psi) >= 1.0)
            assert_true(fabs(U13 - duff) > 0.5 * fabs(first));
    }
}

/* ------------------------------------------------------ beta, approx_psi */

/* Quarter period of the orbit from (A, 0): integrate (3.3.1) with RK4 until
 * psi changes sign, then solve psi(t_k + tau) = 0 for tau by Newton, each
 * iterate one RK4 step of size tau from the last grid point. */
static double quarter_period(const wheelset_cubic *c, double A, int nper)
{
    double y[2] = { A, 0.0 }, dt = TWO_PI / sqrt(c->omega2) / (double)nper, t = 0.0, tau;
    int it;
    for (;;) {
        double z[2] = { y[0], y[1] };
        rk4_step(c, z, dt);
        if (z[0] <= 0.0)
            break;
        y[0] = z[0];
        y[1] = z[1];
        t += dt;
        assert_true(t < 10.0 * TWO_PI / sqrt(c->omega2));
    }
    tau = 0.5 * dt;
    for (it = 0; it < 50; it++) {
        double z[2] = { y[0], y[1] }, step;
        rk4_step(c, z, tau);
        step = z[0] / z[1];
        tau -= step;
        if (fabs(step) < 1e-17 * (t + tau))
            break;
    }
    return t + tau;
}

static double omega_num2(const wheelset_cubic *c, double A)
{
    double T = 4.0 * quarter_period(c, A, 20000);
    return (TWO_PI / T) * (TWO_PI / T);
}

static void test_beta_frequency(void **state)
{
    wheelset_cubic sets[4];
    const char *names[4] = { "thesis (1,-7/6,-3)", "real wheelset", "Duffing (1,0.5,0)",
                             "(2,1.5,0.7)" };
    double maxdev = 0.0;
    int i;
    (void)state;
    sets[0] = osc(1.0, -7.0 / 6.0, -3.0);
    sets[1] = real_set();
    sets[2] = osc(1.0, 0.5, 0.0);
    sets[3] = osc(2.0, 1.5, 0.7);
    for (i = 0; i < 4; i++) {
        const wheelset_cubic *c = &sets[i];
        const double A = 0.02;
        double F1 = (omega_num2(c, A) - c->omega2) / (A * A);
        double F2 = (omega_num2(c, A / 2.0) - c->omega2) / (A * A / 4.0);
        double c2 = (4.0 * F2 - F1) / 3.0; /* Richardson: removes the A^2 term of F */
        double want = (3.0 * c->mu + c->nu * c->omega2) / 4.0;
        double b, bA;
        print_message("beta (%s): A^2 coefficient of (2 pi/T)^2 measured %.12g, "
                      "(3 mu + nu omega2)/4 = %.12g, rel dev %.2e\n",
                      names[i], c2, want, rel_dev(c2, want));
        /* 1e-6: Richardson leaves O(A^4) = 1.6e-7 times a coefficient ratio of
         * order 1; the period from RK4 (2e4 steps/period) and the Newton
         * crossing is accurate to ~1e-13, i.e. ~1e-9 on the coefficient
         * (divided by A^2 = 1e-4 times omega2). */
        assert_close(c2, want, 1e-6, 0.0);
        if (rel_dev(c2, want) > maxdev)
            maxdev = rel_dev(c2, want);
        /* wheelset_beta is that expansion */
        assert_int_equal(wheelset_beta(c, A, &b), WHEELSET_OK);
        assert_close(b * b, c->omega2 + A * A * want, 1e-14, 0.0); /* few roundings */
        assert_int_equal(wheelset_beta(c, 0.0, &b), WHEELSET_OK);
        assert_close(b, sqrt(c->omega2), 1e-15, 0.0);
        /* beta matches the measured frequency to O(A^4) */
        assert_int_equal(wheelset_beta(c, A, &bA), WHEELSET_OK);
        /* 1e-5 relative: the neglected O(A^4) term of beta^2 over omega2,
         * (A^4 = 1.6e-7) times coefficients up to ~10 in these sets */
        assert_close(bA * bA, omega_num2(c, A), 1e-5, 0.0);
    }
    print_message("beta: max rel dev of the measured A^2 coefficient: %.2e\n", maxdev);
}

static void test_approx_psi(void **state)
{
    wheelset_cubic sets[3];
    const char *names[3] = { "thesis (1,-7/6,-3)", "real wheelset", "(2,1.5,0.7)" };
    double worst = 0.0;
    int i;
    (void)state;
    sets[0] = osc(1.0, -7.0 / 6.0, -3.0);
    sets[1] = real_set();
    sets[2] = osc(2.0, 1.5, 0.7);
    for (i = 0; i < 3; i++) {
        const wheelset_cubic *c = &sets[i];
        double errA[2] = { 0.0, 0.0 }, cA[2] = { 0.0, 0.0 };
        int ia;
        for (ia = 0; ia < 2; ia++) {
            const double A = ia == 0 ? 0.1 : 0.05;
            const int nper = 20000;
            const double w = sqrt(c->omega2), dt = TWO_PI / w / (double)nper;
            double y[2] = { A, 0.0 }, p0;
            long k;
            assert_int_equal(wheelset_approx_psi(c, A, 0.0, &p0), WHEELSET_OK);
            assert_true(p0 == A); /* cos 0 = 1 exactly: psi(0) = A */
            /* two periods; compare every 1/8 period */
            for (k = 1; k <= 2L * nper; k++) {
                rk4_step(c, y, dt);
                if (k % (nper / 8) == 0) {
                    double pa, t = (double)k * dt, e;
                    assert_int_equal(wheelset_approx_psi(c, A, t, &pa), WHEELSET_OK);
                    e = fabs(pa - y[0]);
                    if (e > errA[ia])
                        errA[ia] = e;
                    /* error in units of A^5 (1 + omega t) */
                    e /= pow(A, 5.0) * (1.0 + w * t);
                    if (e > cA[ia])
                        cA[ia] = e;
                }
            }
            /* O(A^5) error: the next Lindstedt orders shift the phase by
             * O(A^4) omega t and add O(A^5) harmonics, so
             * |error| <= C A^5 (1 + omega t); C measured <= 0.6 in these
             * sets, asserted < 2. */
            assert_true(cA[ia] < 2.0);
            if (cA[ia] > worst)
                worst = cA[ia];
        }
        print_message("approx_psi (%s): max |psi_approx - psi_RK4| over 2 periods: "
                      "A = 0.1: %.2e, A = 0.05: %.2e, ratio %.1f (A^5: 32); "
                      "max error/(A^5 (1 + omega t)) = %.3f, %.3f\n", names[i], errA[0],
                      errA[1], errA[0] / errA[1], cA[0], cA[1]);
        /* halving A divides the error by ~2^5 (O(A^5)); 16 leaves room for
         * the O(A^7) terms at A = 0.1 */
        assert_true(errA[0] / errA[1] > 16.0);
    }
    print_message("approx_psi: max error/(A^5 (1 + omega t)) = %.3f\n", worst);
}

static void test_beta_edomain(void **state)
{
    wheelset_cubic c0 = osc(0.0, 1.0, 1.0), cn = osc(-1.0, 1.0, 1.0);
    wheelset_cubic cr = osc(1.0, -10.0, 0.0); /* 1 + A^2 (-30)/4 < 0 at A = 1 */
    double b, psi;
    (void)state;
    memset(&b, SENTINEL, sizeof b);
    memset(&psi, SENTINEL, sizeof psi);
    assert_int_equal(wheelset_beta(&c0, 0.1, &b), WHEELSET_EDOMAIN);
    assert_int_equal(wheelset_beta(&cn, 0.1, &b), WHEELSET_EDOMAIN);
    assert_int_equal(wheelset_beta(&cr, 1.0, &b), WHEELSET_EDOMAIN);
    assert_int_equal(wheelset_approx_psi(&c0, 0.1, 1.0, &psi), WHEELSET_EDOMAIN);
    assert_int_equal(wheelset_approx_psi(&cn, 0.1, 1.0, &psi), WHEELSET_EDOMAIN);
    assert_int_equal(wheelset_approx_psi(&cr, 1.0, 1.0, &psi), WHEELSET_EDOMAIN);
    {
        unsigned char s[sizeof(double)];
        memset(s, SENTINEL, sizeof s);
        assert_memory_equal(&b, s, sizeof b);
        assert_memory_equal(&psi, s, sizeof psi);
    }
    /* the radicand just non-negative is accepted (beta = 0 at 1 - 30/4 A^2 = 0
     * gives EDOMAIN for approx_psi only) */
    assert_int_equal(wheelset_beta(&cr, 0.3, &b), WHEELSET_OK);
    assert_close(b, sqrt(1.0 - 7.5 * 0.09), 1e-15, 0.0);
}

/* ------------------------------------------------------------ bad input */

enum { F_ENERGY, F_KINETIC, F_POTENTIAL, F_MOMENTUM, F_HAMILTONIAN, F_HAMEQS,
       F_LAGRANGIAN, F_BETA, F_APPROX, F_COUNT };
static const char *const FNAMES[F_COUNT] = {
    "energy", "kinetic", "potential", "momentum", "hamiltonian", "hamilton_eqs",
    "lagrangian", "beta", "approx_psi"
};

/* Calls function f with its two scalar arguments (psi, psidot/p) or (A, t). */
static int call(int f, const wheelset_cubic *c, double a, double b, double *out)
{
    switch (f) {
    case F_ENERGY: return wheelset_energy(c, a, b, out);
    case F_KINETIC: return wheelset_kinetic(c, a, b, out);
    case F_POTENTIAL: return wheelset_potential(c, a, out);
    case F_MOMENTUM: return wheelset_momentum(c, a, b, out);
    case F_HAMILTONIAN: return wheelset_hamiltonian(c, a, b, out);
    case F_HAMEQS: return wheelset_hamilton_eqs(c, a, b, out);
    case F_LAGRANGIAN: return wheelset_lagrangian(c, a, b, out);
    case F_BETA: return wheelset_beta(c, a, out);
    default: return wheelset_approx_psi(c, a, b, out);
    }
}

static int uses_second(int f)
{
    return f != F_POTENTIAL && f != F_BETA;
}

static int untouched(const double out[2])
{
    const unsigned char *b = (const unsigned char *)out;
    size_t i;
    for (i = 0; i < 2 * sizeof(double); i++)
        if (b[i] != SENTINEL)
            return 0;
    return 1;
}

static void expect_fail(int f, const wheelset_cubic *c, double a, double b)
{
    double out[2];
    int rc;
    memset(out, SENTINEL, sizeof out);
    rc = call(f, c, a, b, out);
    if (!(rc < 0) || !untouched(out))
        print_error("%s(c=%p {%g,%g,%g}, %g, %g) returned %d\n", FNAMES[f], (const void *)c,
                    c ? c->omega2 : 0.0, c ? c->mu : 0.0, c ? c->nu : 0.0, a, b, rc);
    assert_true(rc < 0);
    assert_true(untouched(out));
}

static void test_bad_input(void **state)
{
    const double bad[3] = { NAN, INFINITY, -INFINITY };
    const wheelset_cubic ok = osc(1.0, 0.5, -0.3);
    int f, i;
    (void)state;
    for (f = 0; f < F_COUNT; f++) {
        double out[2];
        /* the good call works */
        assert_int_equal(call(f, &ok, 0.3, 0.2, out), WHEELSET_OK);
        /* NULL c, NULL output */
        expect_fail(f, NULL, 0.3, 0.2);
        assert_true(call(f, &ok, 0.3, 0.2, NULL) < 0);
        for (i = 0; i < 3; i++) {
            wheelset_cubic c;
            c = ok; c.omega2 = bad[i];
            expect_fail(f, &c, 0.3, 0.2);
            c = ok; c.mu = bad[i];
            expect_fail(f, &c, 0.3, 0.2);
            c = ok; c.nu = bad[i];
            expect_fail(f, &c, 0.3, 0.2);
            expect_fail(f, &ok, bad[i], 0.2);     /* psi or A */
            if (uses_second(f))
                expect_fail(f, &ok, 0.3, bad[i]); /* psidot, p or t */
        }
    }
}

static void test_overflow(void **state)
{
    /* nu psi^2 = 800: e^(nu psi^2) overflows; nu psi^2 = -800: e^(-nu psi^2)
     * overflows (Hamiltonian side) */
    const wheelset_cubic big = osc(1.0, 1.0, 800.0), neg = osc(1.0, 1.0, -800.0);
    int f;
    (void)state;
    for (f = 0; f < F_BETA; f++) {
        double out[2];
        int rc;
        expect_fail(f, &big, 1.0, 0.5);
        /* the negative side: a negative code or a finite result, never OK
         * with Inf/NaN */
        memset(out, SENTINEL, sizeof out);
        rc = call(f, &neg, 1.0, 0.5, out);
        if (rc == WHEELSET_OK) {
            assert_true(isfinite(out[0]));
            if (f == F_HAMEQS)
                assert_true(isfinite(out[1]));
        } else {
            assert_true(rc < 0);
            assert_true(untouched(out));
        }
    }
    /* H with p != 0 at nu psi^2 = -800 needs e^800 */
    expect_fail(F_HAMILTONIAN, &neg, 1.0, 0.5);
    expect_fail(F_HAMEQS, &neg, 1.0, 0.5);
    /* huge amplitude: beta^2 overflows */
    expect_fail(F_BETA, &big, 1e200, 0.0);
    expect_fail(F_APPROX, &big, 1e200, 1.0);
    /* huge psi with nu = 0: U ~ mu psi^4 overflows */
    {
        const wheelset_cubic duff = osc(1.0, 1.0, 0.0);
        expect_fail(F_POTENTIAL, &duff, 1e100, 0.0);
        expect_fail(F_ENERGY, &duff, 1e100, 0.0);
        expect_fail(F_KINETIC, &duff, 0.0, 1e200);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_energy_conserved),
        cmocka_unit_test(test_dEdt_fd),
        cmocka_unit_test(test_hamiltonian),
        cmocka_unit_test(test_gauss_legendre_selfcheck),
        cmocka_unit_test(test_potential_quadrature),
        cmocka_unit_test(test_potential_continuity_at_switch),
        cmocka_unit_test(test_duffing_limit),
        cmocka_unit_test(test_beta_frequency),
        cmocka_unit_test(test_approx_psi),
        cmocka_unit_test(test_beta_edomain),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_overflow),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

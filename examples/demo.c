/* demo.c - a short tour of the libwheelset API (in the style of zlib's
 * zpipe.c): each step is one call, its error checked, its result printed.
 * The full hunting report of a wheelset is `wheelset analyze` (tools/), which
 * `make demo` runs; this file is what a program of one's own starts from.
 *
 *   cc demo.c $(pkg-config --cflags --libs wheelset) -lm -o demo
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "wheelset.h"

/* Every function returns WHEELSET_OK or a code; outputs are untouched on
 * failure, so one check per call is all the error handling needed. */
static void check(int rc, const char *what)
{
    if (rc != WHEELSET_OK) {
        fprintf(stderr, "demo: %s: %s\n", what, wheelset_strerror(rc));
        exit(1);
    }
}

/* Event function for wheelset_rk45_until: the yaw psi = y[0]. */
static int yaw(double t, const double *y, double *g, void *user)
{
    (void)t;
    (void)user;
    *g = y[0];
    return 0;
}

int main(void)
{
    /* 1. geometry [m, rad, m/s] -> dimensionless model (h, k, l, V) */
    wheelset_geometry g = { 0.46, 0.0, 0.3, 0.75, 30.0 };
    wheelset_model m;
    wheelset_contact c;
    double omega, lambda0, lambda, T, A_max, X[2], J[4], y[2], t = 0.0;
    double work[20 + 16 * 2]; /* wheelset_rk45_work_len(2) doubles, checked below */
    const double A = 0.01;                    /* yaw amplitude [rad] */
    const double psi = 0.005, theta = 2e-4;  /* a state: yaw, pitch [rad] */
    wheelset_rk45_opts opts = WHEELSET_RK45_OPTS_INIT;
    int rc;

    if (wheelset_rk45_work_len(2) > sizeof work / sizeof work[0])
        return 1;
    g.alpha = atan(1.0 / 40.0); /* conicity 1:40 */
    check(wheelset_model_from_geometry(&g, &m), "model");
    printf("model: h = %.6f, k = %.6f, l = %.6f, V = %.6f 1/s\n", m.h, m.k, m.l, m.V);

    /* 2. the constraint solver: where the wheelset is at yaw psi, pitch theta */
    check(wheelset_contact_solve(&m, psi, theta, &c), "contact");
    printf("at (psi, theta) = (%g, %g) rad: centre y = %.9f d, z = %.9f d; contacts chi = %.9f, %.9f d\n",
           psi, theta, c.y, c.z, c.chi_l, c.chi_r);

    /* 3. the equations of motion (the constraint-consistent field X) and its Jacobian */
    check(wheelset_field_X(&m, psi, theta, X), "field X");
    check(wheelset_jacobian_X(&m, psi, theta, J), "Jacobian of X");
    printf("(psi', theta') = (%.9f, %.9f) 1/s; Jacobian (%.6e, %.6e; %.6e, %.6e) 1/s\n", X[0], X[1],
           J[0], J[1], J[2], J[3]);

    /* 4. linear hunting, and the exact period at amplitude A */
    check(wheelset_omega(&m, &omega), "omega");
    check(wheelset_wavelength(&g, 0.0, &lambda0), "linear wavelength");
    check(wheelset_wavelength(&g, A, &lambda), "wavelength");
    check(wheelset_period(&m, A, &T), "period");
    check(wheelset_max_amplitude(&m, &A_max), "A_max");
    printf("omega = %.9f rad/s; wavelength %.6f m (linear), %.6f m at A = %g rad; T = %.9f s\n",
           omega, lambda0, lambda, A, T);
    printf("largest closed physical amplitude A_max = %.6f rad\n", A_max);

    /* 5. integrate the orbit from (A, 0) until the yaw first crosses zero:
     *    a quarter period, against the exact T */
    y[0] = A;
    y[1] = 0.0;
    opts.rtol = opts.atol = 1e-11;
    rc = wheelset_rk45_until(wheelset_rhs_X, &m, 2, &t, 10.0 * T, y, &opts, yaw, NULL, 0, work, NULL);
    if (rc != WHEELSET_EVENT) check(rc == WHEELSET_OK ? WHEELSET_ENOCONV : rc, "integration");
    printf("yaw crosses zero at t = %.9f s (T/4 = %.9f s)\n", t, T / 4.0);
    return fabs(t - T / 4.0) <= 1e-8 * T ? 0 : 1;
}

/* events.c - "integrate until yaw crosses zero" with libwheelset.
 *
 * The standard wheelset of demo.c (R = 0.46 m, conicity 1:40, rail-head
 * radius r = 0.3 m, d = 0.75 m, v = 30 m/s) starts at yaw amplitude A with
 * theta = 0.  wheelset_rk45_until integrates the field X until psi crosses
 * zero and returns there (WHEELSET_EVENT); called again from that point it
 * finds the next crossing.  Successive crossings are half a period apart;
 * the period comes independently from wheelset_period (a quadrature of the
 * exact first integral, relative error < 1e-13).
 *
 * Tolerance: rtol = 1e-10 and atol = 1e-10 A.  A root's time inherits the
 * error of psi (about 10 atol after a few periods) divided by the yaw rate
 * at the crossing (A omega): about 1e-9/omega s, i.e. 1e-9 relative to the
 * half-period at worst (measured: 3e-12, the errors of successive zeros
 * largely cancel in their difference); each half-period must agree with
 * T/2 to 1e-9 relative (exit status 1 otherwise).  Prints, per amplitude, the
 * half-periods, their largest relative deviation from T/2 and the calls of
 * the right-hand side of the last leg.
 */
#include <math.h>
#include <stdio.h>

#include "wheelset.h"

#define HALF_PERIODS 6
#define TOL_REL 1e-9

/* g = psi: the yaw angle crosses zero */
static int yaw(double t, const double *y, double *g, void *user)
{
    (void)t;
    (void)user;
    *g = y[0];
    return 0;
}

int main(void)
{
    static const double amps_mrad[] = { 1.0, 5.0, 20.0 };
    wheelset_geometry g;
    wheelset_model m;
    double work[20 + 16 * 2];
    size_t i;
    int bad = 0;

    if (wheelset_rk45_work_len(2) > sizeof work / sizeof work[0])
        return 1;
    g.R = 0.46;
    g.alpha = atan(1.0 / 40.0);
    g.r = 0.3;
    g.d = 0.75;
    g.v = 30.0;
    if (wheelset_model_from_geometry(&g, &m) != WHEELSET_OK)
        return 1;
    printf("standard wheelset (1:40, v = %.0f m/s): RK45 until psi crosses zero\n", g.v);
    for (i = 0; i < sizeof amps_mrad / sizeof amps_mrad[0]; i++) {
        const double A = 1e-3 * amps_mrad[i];
        wheelset_rk45_opts o = WHEELSET_RK45_OPTS_INIT;
        wheelset_rk45_stats st = WHEELSET_RK45_STATS_INIT;
        double T, t = 0.0, y[2], prev = 0.0, worst = 0.0;
        int k, rc;

        if (wheelset_period(&m, A, &T) != WHEELSET_OK)
            return 1;
        o.rtol = 1e-10;
        o.atol = 1e-10 * A;
        y[0] = A;
        y[1] = 0.0;
        printf("\nA = %4.1f mrad: T/2 = wheelset_period/2 = %.10f s\n", amps_mrad[i], 0.5 * T);
        for (k = 0; k <= HALF_PERIODS; k++) {
            rc = wheelset_rk45_until(wheelset_rhs_X, &m, 2, &t, 100.0 * T, y, &o, yaw, NULL, 0,
                                     work, &st);
            if (rc != WHEELSET_EVENT) {
                fprintf(stderr, "events: %s at t = %g\n", wheelset_strerror(rc), t);
                return 1;
            }
            if (k == 0) {
                printf("  first zero at t = %.10f s (T/4 = %.10f s)\n", t, 0.25 * T);
            } else {
                double dev = fabs((t - prev) / (0.5 * T) - 1.0);
                if (dev > worst)
                    worst = dev;
                printf("  half-period %d: %.10f s\n", k, t - prev);
            }
            prev = t;
        }
        printf("  largest relative deviation from T/2: %.1e (%zu calls of f in the last leg)\n",
               worst, st.nfev);
        if (worst > TOL_REL) {
            fprintf(stderr, "events: A = %g: half-periods deviate by %.3g > %.0e\n", A, worst,
                    TOL_REL);
            bad = 1;
        }
    }
    return bad;
}

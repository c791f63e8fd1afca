/* bench_common.h - pieces shared by the benchmark programs (bench only). */
#ifndef WHEELSET_BENCH_COMMON_H
#define WHEELSET_BENCH_COMMON_H

#include <math.h>
#include <stddef.h>

#include "wheelset.h"

/* The inlined limit: classic RK4 written out for n = 2 on the field X of m,
 * calling wheelset_field_X directly (no callback), nsteps steps of dt. */
static void rk4_inlined(const wheelset_model *m, double dt, size_t nsteps, double y[2])
{
    size_t i;
    for (i = 0; i < nsteps; i++) {
        double k1[2], k2[2], k3[2], k4[2], u[2];
        wheelset_field_X(m, y[0], y[1], k1);
        u[0] = y[0] + 0.5 * dt * k1[0]; u[1] = y[1] + 0.5 * dt * k1[1];
        wheelset_field_X(m, u[0], u[1], k2);
        u[0] = y[0] + 0.5 * dt * k2[0]; u[1] = y[1] + 0.5 * dt * k2[1];
        wheelset_field_X(m, u[0], u[1], k3);
        u[0] = y[0] + dt * k3[0]; u[1] = y[1] + dt * k3[1];
        wheelset_field_X(m, u[0], u[1], k4);
        y[0] += dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]);
        y[1] += dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]);
    }
}

/* RHS calls at which the error reaches target, interpolated log-log between
 * the bracketing tolerances of a work-precision table (NaN if not bracketed). */
static double calls_at(const double *err, const double *calls, int n, double target)
{
    int i;
    for (i = 0; i + 1 < n; i++)
        if (err[i] >= target && err[i + 1] <= target) {
            double f = (log(target) - log(err[i])) / (log(err[i + 1]) - log(err[i]));
            return exp(log(calls[i]) + f * (log(calls[i + 1]) - log(calls[i])));
        }
    return NAN;
}

#endif

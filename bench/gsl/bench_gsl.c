/* bench_gsl.c - the same field and orbit through GSL's integrators, for
 * comparison with bench_integrators (built only when pkg-config finds gsl;
 * GSL is a bench-only, optional dependency).
 *   1. RK4: gsl_odeiv2_step_apply(rk4) vs the inlined RK4 loop, ns per step,
 *      RHS calls per step;
 *   2. work-precision of rkf45, rkck, rk8pd (gsl_odeiv2_driver, epsabs =
 *      epsrel = tol) on 10 periods of the orbit through (0.2, 0); RHS calls
 *      for error 1e-9, interpolated log-log. */
#define _POSIX_C_SOURCE 200809L
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>

#include "bench_common.h"
#include "timing.h"
#include "wheelset.h"

static const wheelset_model model = { 0.5, 1.36, 0.1, 1.0 };
static volatile double sink;
static unsigned long ncalls;

static int gsl_rhs(double t, const double y[], double f[], void *params)
{
    (void)t;
    (void)params;
    ncalls++;
    return wheelset_field_X(&model, y[0], y[1], f) == WHEELSET_OK ? GSL_SUCCESS : GSL_EBADFUNC;
}

static void table_rk4(double T)
{
    enum { REPS = 15, NSTEPS = 20000 };
    gsl_odeiv2_system sys = { gsl_rhs, NULL, 2, NULL };
    gsl_odeiv2_step *st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk4, 2);
    double a[REPS], b[REPS], dt = 10.0 * T / NSTEPS;
    unsigned long calls = 0;
    int r;
    size_t i;
    for (r = 0; r < REPS; r++) {
        double y[2] = { 0.2, 0.0 }, yerr[2], t = 0.0, t0 = bench_now();
        rk4_inlined(&model, dt, NSTEPS, y);
        a[r] = (bench_now() - t0) / NSTEPS * 1e9;
        y[0] = 0.2; y[1] = 0.0;
        ncalls = 0;
        t0 = bench_now();
        for (i = 0; i < NSTEPS; i++, t += dt)
            gsl_odeiv2_step_apply(st, t, dt, y, yerr, NULL, NULL, &sys);
        b[r] = (bench_now() - t0) / NSTEPS * 1e9;
        calls = ncalls;
        sink = y[0];
    }
    gsl_odeiv2_step_free(st);
    {
        double ma = bench_median(a, REPS), mb = bench_median(b, REPS);
        printf("| RK4 step | ns per step | RHS calls per step | ratio |\n|---|---:|---:|---:|\n");
        printf("| inlined loop calling wheelset_field_X | %.1f | 4 | 1.00 |\n", ma);
        printf("| GSL gsl_odeiv2_step_apply(rk4) | %.1f | %.1f | %.2f |\n\n", mb,
               (double)calls / NSTEPS, mb / ma);
    }
}

static void table_work_precision(double T)
{
    static const double tols[] = { 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12 };
    enum { NT = sizeof tols / sizeof tols[0] };
    const struct { const char *name; const gsl_odeiv2_step_type *type; } methods[] = {
        { "GSL rkf45", gsl_odeiv2_step_rkf45 },
        { "GSL rkck", gsl_odeiv2_step_rkck },
        { "GSL rk8pd", gsl_odeiv2_step_rk8pd },
    };
    gsl_odeiv2_system sys = { gsl_rhs, NULL, 2, NULL };
    size_t mi;
    int i;
    for (mi = 0; mi < 3; mi++) {
        double err[NT], calls[NT];
        printf("| %s tol | RHS calls | error | us |\n|---:|---:|---:|---:|\n", methods[mi].name);
        for (i = 0; i < NT; i++) {
            enum { REPS = 7 };
            double s[REPS], y[2] = { 0, 0 };
            int r;
            for (r = 0; r < REPS; r++) {
                gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, methods[mi].type,
                                                                     1e-3, tols[i], tols[i]);
                double t = 0.0, t0;
                gsl_odeiv2_driver_set_nmax(d, 0);
                y[0] = 0.2; y[1] = 0.0;
                ncalls = 0;
                t0 = bench_now();
                gsl_odeiv2_driver_apply(d, &t, 10.0 * T, y);
                s[r] = (bench_now() - t0) * 1e6;
                gsl_odeiv2_driver_free(d);
            }
            err[i] = hypot(y[0] - 0.2, y[1]);
            calls[i] = (double)ncalls;
            printf("| %.0e | %lu | %.2e | %.1f |\n", tols[i], ncalls, err[i], bench_median(s, REPS));
        }
        printf("\nRHS calls for error 1e-9 (interpolated): %.0f\n\n", calls_at(err, calls, NT, 1e-9));
    }
}

int main(void)
{
    double T;
    gsl_set_error_handler_off();
    if (wheelset_period(&model, 0.2, &T) != WHEELSET_OK)
        return 1;
    table_rk4(T);
    table_work_precision(T);
    return 0;
}

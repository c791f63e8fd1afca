/* bench_integrators.c - integrator benchmarks on the field X of the thesis
 * set h = 0.5, k = 1.36, l = 0.1, V = 1, orbit through (psi, theta) = (0.2, 0).
 *
 * Tables (markdown):
 *   1. RK4: wheelset_rk4 through the wheelset_rhs callback vs an RK4 loop
 *      written out here for n = 2 calling wheelset_field_X directly (the
 *      inlined limit), ns per step and ratio, measured in the same run;
 *   2. work-precision of wheelset_rk45 and wheelset_dop853 over 10 periods,
 *      tolerances 1e-4 ... 1e-12: RHS calls, accepted/rejected steps, error
 *      at t_end (distance from the start: the orbit is closed), microseconds;
 *      RHS calls for error 1e-9, interpolated log-log;
 *   3. work per step beyond the RHS calls: (time - nfev * time of one RHS
 *      call)/(steps), the RHS call timed separately in the same run, and
 *      directly, as the time per step with a trivial RHS;
 *   4. wheelset_period vs integrating one orbit at tol 1e-12.
 * Medians over repetitions; the machine is shared, so read ratios. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench_common.h"
#include "timing.h"
#include "wheelset.h"

static const wheelset_model model = { 0.5, 1.36, 0.1, 1.0 };
static volatile double sink;

/* ---------------------------------------------------------------- RK4 */

/* RK4 of X over 10 periods, 20000 steps, five ways, interleaved in each of
 * REPS rounds; medians per way, ratios of the medians.  Noise: the spread
 * (max/min over the rounds of the ratio rk4_X / baseline) is printed too. */
static void table_rk4(double T)
{
    enum { REPS = 31, NSTEPS = 20000, NWAY = 6 };
    static const char *const names[NWAY] = {
        "baseline: RK4 loop with the field X written out (fully inlined, no checks)",
        "wheelset_rk4_X (no callback)",
        "wheelset_rk4 through wheelset_rhs_X",
        "RK4 loop calling wheelset_field_X (the old baseline)",
        "wheelset_rk4_Y (no callback; n = 4)",
        "wheelset_rk4 through wheelset_rhs_Y (n = 4)",
    };
    double ns[NWAY][REPS], rat[REPS], work[16], t1 = 10.0 * T, dev = 0.0;
    int r, w;
    for (r = 0; r < REPS; r++) {
        for (w = 0; w < NWAY; w++) {
            double y[4] = { 0.2, 0.0, 0.2, 0.0 }, t0 = bench_now();
            switch (w) {
            case 0: rk4_full_inline(&model, t1 / NSTEPS, NSTEPS, y); break;
            case 1: wheelset_rk4_X(&model, 0.0, t1, NSTEPS, y); break;
            case 2: wheelset_rk4(wheelset_rhs_X, (void *)(size_t)&model, 2, 0.0, t1, NSTEPS, y, work); break;
            case 3: rk4_inlined(&model, t1 / NSTEPS, NSTEPS, y); break;
            case 4: y[0] = y[1] = 0.0; wheelset_rk4_Y(&model, 0.0, t1, NSTEPS, y); break;
            default: y[0] = y[1] = 0.0; wheelset_rk4(wheelset_rhs_Y, (void *)(size_t)&model, 4, 0.0, t1, NSTEPS, y, work); break;
            }
            ns[w][r] = (bench_now() - t0) / NSTEPS * 1e9;
            sink = y[0];
            if (r == 0 && w == 1) {
                double yb[2] = { 0.2, 0.0 };
                rk4_full_inline(&model, t1 / NSTEPS, NSTEPS, yb);
                dev = hypot(y[0] - yb[0], y[1] - yb[1]);
            }
        }
        rat[r] = ns[1][r] / ns[0][r];
    }
    {
        double med[NWAY], lo = rat[0], hi = rat[0];
        for (r = 1; r < REPS; r++) {
            lo = rat[r] < lo ? rat[r] : lo;
            hi = rat[r] > hi ? rat[r] : hi;
        }
        for (w = 0; w < NWAY; w++)
            med[w] = bench_median(ns[w], REPS);
        printf("| RK4 of X, 10 periods, %d steps (4 evaluations each) | ns per step | ratio to baseline |\n"
               "|---|---:|---:|\n", NSTEPS);
        for (w = 0; w < NWAY; w++)
            printf("| %s | %.1f | %.3f |\n", names[w], med[w], med[w] / med[0]);
        printf("\nwheelset_rk4 through wheelset_rhs_X / wheelset_rk4_X: %.2fx; through wheelset_rhs_Y / "
               "wheelset_rk4_Y: %.2fx.  Ratio rk4_X/baseline per round: min %.3f, median %.3f, max %.3f "
               "(%d rounds).  |y_rk4_X - y_baseline| = %.1e (rounding).\n\n",
               med[2] / med[1], med[5] / med[4], lo, bench_median(rat, REPS), hi, REPS, dev);
    }
}

/* -------------------------------------------------------- work-precision */

typedef int (*driver)(wheelset_rhs, void *, size_t, double *, double, double *,
                      const wheelset_rk45_opts *, double *, wheelset_rk45_stats *);

typedef struct run_result {
    double err, us;
    wheelset_rk45_stats st;
} run_result;

static run_result run_orbit(driver drv, double tol, double t_end, int reps)
{
    static double work[256];
    double samples[64];
    run_result res;
    int r;
    memset(&res, 0, sizeof res);
    for (r = 0; r < reps; r++) {
        wheelset_rk45_opts o = WHEELSET_RK45_OPTS_INIT;
        double t = 0.0, y[2] = { 0.2, 0.0 }, t0;
        o.rtol = tol;
        o.atol = tol;
        res.st.size = sizeof res.st;
        t0 = bench_now();
        drv(wheelset_rhs_X, (void *)(size_t)&model, 2, &t, t_end, y, &o, work, &res.st);
        samples[r] = (bench_now() - t0) * 1e6;
        res.err = hypot(y[0] - 0.2, y[1]);
    }
    res.us = bench_median(samples, (size_t)reps);
    return res;
}

static double rhs_ns(void)
{
    enum { REPS = 21, INNER = 20000 };
    double s[REPS], d[2], y[2];
    int r, j;
    for (r = 0; r < REPS; r++) {
        double acc = 0.0, t0 = bench_now();
        for (j = 0; j < INNER; j++) {
            y[0] = 0.2 * cos(0.001 * j);
            y[1] = 0.02 * sin(0.001 * j);
            wheelset_rhs_X(0.0, y, d, (void *)(size_t)&model);
            acc += d[0];
        }
        s[r] = (bench_now() - t0) / INNER * 1e9;
        sink = acc;
    }
    /* subtract the cost of forming the arguments (cos, sin) */
    {
        double base[REPS];
        for (r = 0; r < REPS; r++) {
            double acc = 0.0, t0 = bench_now();
            for (j = 0; j < INNER; j++)
                acc += 0.2 * cos(0.001 * j) + 0.02 * sin(0.001 * j);
            base[r] = (bench_now() - t0) / INNER * 1e9;
            sink = acc;
        }
        return bench_median(s, REPS) - bench_median(base, REPS);
    }
}

static void table_work_precision(double T)
{
    static const double tols[] = { 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12 };
    enum { NT = sizeof tols / sizeof tols[0] };
    static const struct { const char *name; driver drv; } methods[] = {
        { "wheelset_rk45 (DP5)", wheelset_rk45 },
        { "wheelset_dop853", wheelset_dop853 },
    };
    double f_ns = rhs_ns();
    size_t mi;
    int i;
    printf("Orbit through (0.2, 0), 10 periods (T = %.16g s from wheelset_period); "
           "error = distance from the start at t_end.\n\n", T);
    for (mi = 0; mi < 2; mi++) {
        double err[NT], calls[NT], per_step[NT];
        printf("| %s tol | RHS calls | accepted | rejected | rejected/period | error | us |\n"
               "|---:|---:|---:|---:|---:|---:|---:|\n", methods[mi].name);
        for (i = 0; i < NT; i++) {
            run_result r = run_orbit(methods[mi].drv, tols[i], 10.0 * T, 9);
            size_t steps = r.st.naccept + r.st.nreject;
            err[i] = r.err;
            calls[i] = (double)r.st.nfev;
            per_step[i] = (r.us * 1e3 - (double)r.st.nfev * f_ns) / (double)steps;
            printf("| %.0e | %zu | %zu | %zu | %.2f | %.2e | %.1f |\n", tols[i], r.st.nfev,
                   r.st.naccept, r.st.nreject, (double)r.st.nreject / 10.0, r.err, r.us);
        }
        printf("\nRHS calls for error 1e-9 (interpolated): %.0f\n\n",
               calls_at(err, calls, NT, 1e-9));
        printf("| %s tol | work per step beyond the RHS [ns] |\n|---:|---:|\n", methods[mi].name);
        for (i = 0; i < NT; i += 2)
            printf("| %.0e | %.1f |\n", tols[i], per_step[i]);
        printf("\n(one call of wheelset_rhs_X: %.1f ns, measured in this run)\n\n", f_ns);
    }
}

/* Work per step beyond the RHS, measured directly: the harmonic oscillator
 * y'' = -y (bench_rhs_harmonic) costs ~1 ns per call, so the time per step is
 * the integrator's own. */
static void table_overhead(void)
{
    static const double tols[] = { 1e-6, 1e-9, 1e-12 };
    static const struct { const char *name; driver drv; } methods[] = {
        { "wheelset_rk45", wheelset_rk45 },
        { "wheelset_dop853", wheelset_dop853 },
    };
    static double work[256];
    size_t mi, i;
    printf("| integrator, trivial RHS y'' = -y over 100 periods | tol | steps | ns per step |\n"
           "|---|---:|---:|---:|\n");
    for (mi = 0; mi < 2; mi++)
        for (i = 0; i < 3; i++) {
            enum { REPS = 15 };
            double s[REPS];
            wheelset_rk45_stats st = WHEELSET_RK45_STATS_INIT;
            int r;
            for (r = 0; r < REPS; r++) {
                wheelset_rk45_opts o = WHEELSET_RK45_OPTS_INIT;
                double t = 0.0, y[2] = { 1.0, 0.0 }, t0;
                o.rtol = o.atol = tols[i];
                t0 = bench_now();
                methods[mi].drv(bench_rhs_harmonic, NULL, 2, &t, 200.0 * 3.141592653589793, y, &o, work, &st);
                s[r] = (bench_now() - t0) * 1e9 / (double)(st.naccept + st.nreject);
                sink = y[0];
            }
            printf("| %s | %.0e | %zu | %.1f |\n", methods[mi].name, tols[i],
                   st.naccept + st.nreject, bench_median(s, REPS));
        }
    printf("\n");
}

/* ------------------------------------------------------------- period */

static void table_period(double T)
{
    enum { REPS = 21, INNER = 200 };
    double s[REPS], Tp = 0.0;
    int r, j;
    run_result a, b;
    for (r = 0; r < REPS; r++) {
        double t0 = bench_now();
        for (j = 0; j < INNER; j++)
            wheelset_period(&model, 0.2 + 1e-9 * j, &Tp);
        s[r] = (bench_now() - t0) / INNER * 1e6;
        sink = Tp;
    }
    a = run_orbit(wheelset_rk45, 1e-12, T, 9);
    b = run_orbit(wheelset_dop853, 1e-12, T, 9);
    {
        double p = bench_median(s, REPS);
        printf("| one period of the orbit through (0.2, 0) | us | ratio to wheelset_period |\n"
               "|---|---:|---:|\n");
        printf("| wheelset_period (quadrature on the invariant) | %.2f | 1 |\n", p);
        printf("| wheelset_rk45, tol 1e-12 (%zu calls) | %.1f | %.0f |\n", a.st.nfev, a.us, a.us / p);
        printf("| wheelset_dop853, tol 1e-12 (%zu calls) | %.1f | %.0f |\n\n", b.st.nfev, b.us,
               b.us / p);
    }
}

/* Usage: bench_integrators [TABLE...]: rk4, wp (work-precision),
 * overhead, period; all by default. */
static int want(int argc, char **argv, const char *name)
{
    int i;
    if (argc < 2)
        return 1;
    for (i = 1; i < argc; i++)
        if (strcmp(argv[i], name) == 0)
            return 1;
    return 0;
}

int main(int argc, char **argv)
{
    double T;
    if (wheelset_period(&model, 0.2, &T) != WHEELSET_OK) {
        fprintf(stderr, "bench: wheelset_period failed\n");
        return 1;
    }
    if (want(argc, argv, "rk4"))
        table_rk4(T);
    if (want(argc, argv, "wp"))
        table_work_precision(T);
    if (want(argc, argv, "overhead"))
        table_overhead();
    if (want(argc, argv, "period"))
        table_period(T);
    return 0;
}

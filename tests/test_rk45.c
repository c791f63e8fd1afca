/* test_rk45.c - adaptive Dormand-Prince 5(4): order, tolerance
 * proportionality, Arenstorf's orbit, dense output, events, the wheelset's
 * closed orbit and period, failure behaviour, statistics (workspace bounds,
 * backward runs, stepping against the driver: tests/test_adaptive.c).
 * References are closed-form solutions, a published periodic orbit and the
 * wheelset period from the invariant's quadrature (not from an integrator). */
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

#define ODE_FIXTURES_ADAPTIVE
#include "ode_fixtures.h"

#define WORK 256 /* >= wheelset_rk45_work_len(4) */

/* Fixed step (h_init = h_min = h_max = h, huge tolerance): the oscillator's
 * global error over [0, 2 pi] falls by 2^5 = 32 on halving h (ratios in
 * [29, 35]); 6 calls per step (FSAL) plus the one at t0. */
static void test_order_fixed_step(void **state)
{
    double work[WORK], err[4];
    size_t N = 20, j;
    (void)state;
    for (j = 0; j < 4; j++) {
        counter c;
        double y[2] = { 1.0, 0.0 }, t = 0.0, h = 2.0 * PI / (double)(N << j);
        wheelset_rk45_opts o = opts_tol(1e10);
        wheelset_rk45_stats s = stats_new();
        o.h_init = o.h_min = o.h_max = h;
        counter_init(&c, 1);
        assert_int_equal(wheelset_rk45(rhs, &c, 2, &t, 2.0 * PI, y, &o, work, &s), WHEELSET_OK);
        assert_true(t == 2.0 * PI);
        err[j] = hypot(y[0] - 1.0, y[1]);
        assert_int_equal(s.naccept, N << j);
        assert_int_equal(s.nreject, 0);
        assert_int_equal(s.nfev, 1 + 6 * (N << j));
        assert_int_equal(c.calls, (long)s.nfev);
    }
    for (j = 0; j < 3; j++) {
        double ratio = err[j] / err[j + 1];
        print_message("dp5 fixed step: N = %zu err = %.3g ratio = %.2f\n", N << j, err[j], ratio);
        assert_true(ratio > 29.0 && ratio < 35.0);
    }
}

/* Adaptive: y' = -y over [0, 10] and the oscillator over 10 periods; the
 * global error stays within 20 tol for tol = 1e-4 ... 1e-12 and falls
 * with tol (log-log slope of error vs tol in [0.8, 1.2] over 8 decades). */
static void test_tolerance_proportionality(void **state)
{
    double work[WORK];
    int kind;
    (void)state;
    for (kind = 0; kind <= 1; kind++) {
        double e_hi = 0.0, e_lo = 0.0, slope;
        int k;
        for (k = 4; k <= 12; k++) {
            double tol = pow(10.0, -k), t = 0.0, y[2] = { 1.0, 0.0 }, err;
            double t_end = kind == 0 ? 10.0 : 20.0 * PI;
            wheelset_rk45_opts o = opts_tol(tol);
            counter c;
            counter_init(&c, kind);
            assert_int_equal(wheelset_rk45(rhs, &c, (size_t)kind + 1, &t, t_end, y, &o, work,
                                           NULL),
                             WHEELSET_OK);
            assert_true(t == t_end);
            err = kind == 0 ? fabs(y[0] - exp(-10.0)) : hypot(y[0] - 1.0, y[1]);
            print_message("kind %d tol %.0e: err %.3g, %ld calls\n", kind, tol, err, c.calls);
            assert_true(err <= 20.0 * tol);
            if (k == 4)
                e_hi = err;
            if (k == 12)
                e_lo = err;
        }
        slope = log10(e_hi / e_lo) / 8.0;
        print_message("kind %d: slope %.3f\n", kind, slope);
        assert_true(slope > 0.8 && slope < 1.2);
    }
}

/* Hairer's Arenstorf orbit (HNW I, II.0): back at its start after one
 * period 17.065216560157962...: at tol 1e-10 within 5e-6 (max norm over
 * position and velocity; measured 1.6e-6: the orbit amplifies local errors
 * by ~1e4 near the moon), and at tol 1e-12 within 1e-7 (measured 2.1e-8:
 * the error falls 10x per decade of tol). */
static void test_arenstorf(void **state)
{
    const double T = 17.0652165601579625588917206249;
    const double y0[4] = { 0.994, 0.0, 0.0, -2.00158510637908252240537862224 };
    const double tols[2] = { 1e-10, 1e-12 }, bounds[2] = { 5e-6, 1e-7 };
    int k;
    (void)state;
    for (k = 0; k < 2; k++) {
        double work[WORK], y[4], t = 0.0, err = 0.0;
        wheelset_rk45_opts o = opts_tol(tols[k]);
        wheelset_rk45_stats s = stats_new();
        counter c;
        int i;
        memcpy(y, y0, sizeof y);
        counter_init(&c, 3);
        assert_int_equal(wheelset_rk45(rhs, &c, 4, &t, T, y, &o, work, &s), WHEELSET_OK);
        assert_true(t == T);
        for (i = 0; i < 4; i++)
            err = fmax(err, fabs(y[i] - y0[i]));
        print_message("arenstorf tol %.0e: err %.3g, nfev %zu, accepted %zu, rejected %zu\n",
                      tols[k], err, s.nfev, s.naccept, s.nreject);
        assert_true(err < bounds[k]);
        assert_int_equal(c.calls, (long)s.nfev);
        assert_true(c.tmax <= T);
    }
}

/* f is never evaluated beyond t_end, also with a large h_init or when the
 * automatic first step would overshoot; *t == t_end exactly. */
static void test_no_overshoot(void **state)
{
    double work[WORK];
    const double ends[3] = { 1e-3, 0.1, 3.0 };
    int j;
    (void)state;
    for (j = 0; j < 3; j++) {
        double y[1] = { 1.0 }, t = 0.0;
        wheelset_rk45_opts o = opts_tol(1e-3);
        counter c;
        counter_init(&c, 0);
        o.h_init = j == 2 ? 100.0 : 0.0;
        assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, ends[j], y, &o, work, NULL),
                         WHEELSET_OK);
        assert_true(t == ends[j]);
        assert_true(c.tmax <= ends[j]);
        assert_close(y[0], exp(-ends[j]), 1e-2, 0.0);
    }
}

/* Dense output of the oscillator at tol 1e-10: at 7 interior points of every
 * step, |y - (cos t, -sin t)| <= 1e-8 (the interpolant is 4th order, so
 * its error is ~ tol^(4/5)); bitwise the step values at both ends; EINVAL
 * outside the last step. */
static void test_dense(void **state)
{
    double st[WORK], y[2] = { 1.0, 0.0 }, t = 0.0, t_prev = 0.0, yd[2], maxerr = 0.0;
    wheelset_rk45_opts o = opts_tol(1e-10);
    counter c;
    (void)state;
    counter_init(&c, 1);
    assert_int_equal(wheelset_rk45_init(rhs, &c, 2, 0.0, y, 10.0, &o, st, WORK), WHEELSET_OK);
    assert_int_equal(wheelset_rk45_dense(st, 0.0, yd), WHEELSET_OK); /* before any step */
    assert_true(yd[0] == 1.0 && yd[1] == 0.0);
    assert_int_equal(wheelset_rk45_dense(st, 0.1, yd), WHEELSET_EINVAL);
    while (t != 10.0) {
        double yprev[2] = { y[0], y[1] };
        int j;
        assert_int_equal(wheelset_rk45_step(rhs, &c, st, &t, y), WHEELSET_OK);
        for (j = 1; j < 8; j++) {
            double tj = t_prev + (t - t_prev) * j / 8.0;
            assert_int_equal(wheelset_rk45_dense(st, tj, yd), WHEELSET_OK);
            maxerr = fmax(maxerr, hypot(yd[0] - cos(tj), yd[1] + sin(tj)));
        }
        assert_int_equal(wheelset_rk45_dense(st, t, yd), WHEELSET_OK);
        assert_true(yd[0] == y[0] && yd[1] == y[1]);
        assert_int_equal(wheelset_rk45_dense(st, t_prev, yd), WHEELSET_OK);
        assert_true(yd[0] == yprev[0] && yd[1] == yprev[1]);
        assert_int_equal(wheelset_rk45_dense(st, t + 1e-3, yd), WHEELSET_EINVAL);
        assert_int_equal(wheelset_rk45_dense(st, t_prev - 1e-3, yd), WHEELSET_EINVAL);
        t_prev = t;
    }
    print_message("dense: max err %.3g\n", maxerr);
    assert_true(maxerr <= 1e-8);
    /* the stepping state at t_end: OK, no more work */
    {
        long calls = c.calls;
        assert_int_equal(wheelset_rk45_step(rhs, &c, st, &t, y), WHEELSET_OK);
        assert_int_equal(c.calls, calls);
    }
}

/* ------------------------------------------------------------------ events */

static int g_y0(double t, const double *y, double *g, void *user)
{
    (void)t;
    (void)user;
    *g = y[0];
    return 0;
}

static int g_t3(double t, const double *y, double *g, void *user)
{
    (void)y;
    (void)user;
    *g = t - 3.0;
    return 0;
}

static int g_bad(double t, const double *y, double *g, void *user)
{
    (void)t;
    (void)y;
    (void)user;
    *g = 0.0;
    return 1;
}

/* Runs the stepping interface over [t0, t_end] collecting all events. */
static int collect(counter *c, size_t n, const double *y0, double t_end,
                   const wheelset_rk45_opts *o, wheelset_event g, void *gu, int direction,
                   double *roots, int max_roots, double *y_roots)
{
    double st[WORK], t = 0.0, y[4];
    int count = 0;
    assert_int_equal(wheelset_rk45_init(rhs, c, n, 0.0, y0, t_end, o, st, WORK), WHEELSET_OK);
    while (t != t_end) {
        double t_after = -HUGE_VAL, tr, yr[4];
        int found = 1;
        assert_int_equal(wheelset_rk45_step(rhs, c, st, &t, y), WHEELSET_OK);
        t_after = -1e300; /* before the step: its start */
        while (found) {
            assert_int_equal(wheelset_rk45_event(st, g, gu, direction, t_after, &found, &tr, yr),
                             WHEELSET_OK);
            if (found) {
                if (count < max_roots) {
                    roots[count] = tr;
                    if (y_roots)
                        memcpy(y_roots + (size_t)count * n, yr, n * sizeof *yr);
                }
                count++;
                t_after = tr;
            }
        }
    }
    return count;
}

/* Oscillator y0 = cos t: roots pi/2 + j pi in [0, 10 pi]: 10 of them, each
 * within 1e-9 of the exact root at tol 1e-12 (limited by the solution's
 * accuracy); the root of the interpolant itself is resolved to 1e-12
 * relative (|g| at the root <= 1e-12 times the slope scale); direction
 * filters select the 5 falling / 5 rising ones. */
static void test_events_oscillator(void **state)
{
    double roots[16], yr[32];
    const double y0[2] = { 1.0, 0.0 };
    wheelset_rk45_opts o = opts_tol(1e-12);
    counter c;
    int j, count;
    (void)state;
    counter_init(&c, 1);
    count = collect(&c, 2, y0, 10.0 * PI, &o, g_y0, NULL, 0, roots, 16, yr);
    assert_int_equal(count, 10);
    for (j = 0; j < 10; j++) {
        assert_close(roots[j], PI / 2 + j * PI, 0.0, 1e-9);
        assert_true(fabs(yr[2 * j]) <= 1e-12); /* |g| on the interpolant, slope 1 */
    }
    counter_init(&c, 1);
    count = collect(&c, 2, y0, 10.0 * PI, &o, g_y0, NULL, -1, roots, 16, NULL);
    assert_int_equal(count, 5);
    for (j = 0; j < 5; j++)
        assert_close(roots[j], PI / 2 + 2 * j * PI, 0.0, 1e-9);
    counter_init(&c, 1);
    count = collect(&c, 2, y0, 10.0 * PI, &o, g_y0, NULL, +1, roots, 16, NULL);
    assert_int_equal(count, 5);
    for (j = 0; j < 5; j++)
        assert_close(roots[j], 3 * PI / 2 + 2 * j * PI, 0.0, 1e-9);
}

/* Two sign changes inside one step: y' = 1 over [0, 10] in a single step
 * (h_init = 10, exact for a linear solution), g = (t - 3)(t - 4.5): both
 * roots found, to 1e-12 relative. */
static void test_events_two_in_one_step(void **state)
{
    double roots[4], r[2] = { 3.0, 4.5 };
    const double y0[1] = { 0.0 };
    wheelset_rk45_opts o = opts_tol(1e-6);
    counter c;
    (void)state;
    o.h_init = 10.0;
    counter_init(&c, 2);
    assert_int_equal(collect(&c, 1, y0, 10.0, &o, g_quad, r, 0, roots, 4, NULL), 2);
    assert_int_equal(c.calls, 1 + 6); /* one step, no starting-step probe */
    assert_close(roots[0], 3.0, 1e-12, 0.0);
    assert_close(roots[1], 4.5, 1e-12, 0.0);
}

/* A root exactly on a step end (fixed steps of 1, g = t - 3) is reported
 * once, exactly. */
static void test_events_on_step_end(void **state)
{
    double roots[4];
    const double y0[1] = { 0.0 };
    wheelset_rk45_opts o = opts_tol(1e-6);
    counter c;
    (void)state;
    o.h_init = o.h_min = o.h_max = 1.0;
    counter_init(&c, 2);
    assert_int_equal(collect(&c, 1, y0, 10.0, &o, g_t3, NULL, 0, roots, 4, NULL), 1);
    assert_true(roots[0] == 3.0);
}

/* Event errors: g returning non-zero is ECALLBACK, bad arguments EINVAL. */
static void test_events_errors(void **state)
{
    double st[WORK], y[2] = { 1.0, 0.0 }, t, tr = -7.0, yr[2] = { -7.0, -7.0 };
    int found = -7;
    counter c;
    (void)state;
    counter_init(&c, 1);
    assert_int_equal(wheelset_rk45_init(rhs, &c, 2, 0.0, y, 1.0, NULL, st, WORK), WHEELSET_OK);
    assert_int_equal(wheelset_rk45_step(rhs, &c, st, &t, y), WHEELSET_OK);
    assert_int_equal(wheelset_rk45_event(st, g_bad, NULL, 0, 0.0, &found, &tr, yr),
                     WHEELSET_ECALLBACK);
    assert_int_equal(wheelset_rk45_event(st, NULL, NULL, 0, 0.0, &found, &tr, yr),
                     WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45_event(st, g_y0, NULL, 0, NAN, &found, &tr, yr),
                     WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45_event(st, g_y0, NULL, 0, 0.0, NULL, &tr, yr),
                     WHEELSET_EINVAL);
    assert_true(found == -7 && tr == -7.0 && yr[0] == -7.0 && yr[1] == -7.0);
}

/* ---------------------------------------------------------------- wheelset */

/* The hunting period measured with events (theta rising through 0, i.e.
 * back at psi = A) at tol 1e-12 agrees with wheelset_period's T to 1e-11
 * relative, every period of 10 (the events land on the orbit: psi = A to
 * 1e-10); the state after 10 T is back at the start within 5e-11. */
static void test_wheelset_period(void **state)
{
    double roots[16], yr[32], st[WORK], y[2] = { WS_A, 0.0 }, t = 0.0;
    const double y0[2] = { WS_A, 0.0 };
    wheelset_rk45_opts o = opts_tol(1e-12);
    wheelset_rk45_stats s = stats_new();
    counter c;
    int j, count;
    (void)state;
    counter_init(&c, 4);
    count = collect(&c, 2, y0, 10.0 * WS_T + 0.5, &o, g_theta, NULL, +1, roots, 16, yr);
    assert_int_equal(count, 10);
    for (j = 0; j < 10; j++) {
        assert_close(roots[j], (j + 1) * WS_T, 1e-11, 0.0);
        assert_close(yr[2 * j], WS_A, 0.0, 1e-10);
    }
    print_message("wheelset: T from events %.15g (10 T / 10: %.15g), exact %.15g\n", roots[0],
                  roots[9] / 10.0, WS_T);
    assert_int_equal(wheelset_rk45(rhs, &c, 2, &t, 10.0 * WS_T, y, &o, st, &s), WHEELSET_OK);
    assert_close(y[0], WS_A, 0.0, 5e-11);
    assert_close(y[1], 0.0, 0.0, 5e-11);
}

/* The wheelset orbit over 10 periods at tol 1e-6 ... 1e-12: closure error
 * (= error, the orbit is closed) within 30 tol; zero or few rejected steps
 * (< 0.1 per period at tol 1e-8); nfev == the RHS's own count.  The table
 * is printed for the benchmark notes. */
static void test_wheelset_tolerances(void **state)
{
    double work[WORK];
    int k;
    (void)state;
    for (k = 6; k <= 12; k++) {
        double tol = pow(10.0, -k), t = 0.0, y[2] = { WS_A, 0.0 }, err;
        wheelset_rk45_opts o = opts_tol(tol);
        wheelset_rk45_stats s = stats_new();
        counter c;
        counter_init(&c, 4);
        assert_int_equal(wheelset_rk45(rhs, &c, 2, &t, 10.0 * WS_T, y, &o, work, &s),
                         WHEELSET_OK);
        err = hypot(y[0] - WS_A, y[1]);
        print_message("wheelset 10 T tol %.0e: err %.3g nfev %zu accepted %zu rejected %zu\n",
                      tol, err, s.nfev, s.naccept, s.nreject);
        assert_int_equal(c.calls, (long)s.nfev);
        assert_true(err <= 30.0 * tol);
        if (k == 8)
            assert_true(s.nreject < 1);
    }
}

/* --------------------------------------------------------------- failures */

/* NaN from the RHS for t > 1: ESTEP with *t the last good point just below 1,
 * y = e^-t there (1e-8), bounded work (< 3000 calls), nfev exact. */
static void test_fail_nan(void **state)
{
    double work[WORK], y[1] = { 1.0 }, t = 0.0;
    wheelset_rk45_opts o = opts_tol(1e-10);
    wheelset_rk45_stats s = stats_new();
    counter c;
    (void)state;
    counter_init(&c, 0);
    c.fail_after = 1.0;
    c.fail_mode = 3;
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 2.0, y, &o, work, &s), WHEELSET_ESTEP);
    print_message("NaN after 1: t = %.17g, calls %ld\n", t, c.calls);
    assert_true(t <= 1.0 && t > 1.0 - 1e-6);
    assert_close(y[0], exp(-t), 1e-8, 0.0);
    assert_true(c.calls < 3000);
    assert_int_equal(c.calls, (long)s.nfev);
}

/* The RHS returns +1 (outside its domain) for t > 1: the same, ESTEP. */
static void test_fail_domain(void **state)
{
    double work[WORK], y[2] = { 1.0, 0.0 }, t = 0.0;
    wheelset_rk45_stats s = stats_new();
    counter c;
    (void)state;
    counter_init(&c, 1);
    c.fail_after = 1.0;
    c.fail_mode = 1;
    assert_int_equal(wheelset_rk45(rhs, &c, 2, &t, 5.0, y, NULL, work, &s), WHEELSET_ESTEP);
    assert_true(t <= 1.0 && t > 1.0 - 1e-6);
    assert_close(y[0], cos(t), 1e-5, 0.0);
    assert_true(c.calls < 3000);
    assert_int_equal(c.calls, (long)s.nfev);
}

/* The RHS returns -1 for t > 1: ECALLBACK at once, last good point kept. */
static void test_fail_callback(void **state)
{
    double work[WORK], y[1] = { 1.0 }, t = 0.0;
    wheelset_rk45_stats s = stats_new();
    counter c;
    (void)state;
    counter_init(&c, 0);
    c.fail_after = 1.0;
    c.fail_mode = 2;
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 2.0, y, NULL, work, &s), WHEELSET_ECALLBACK);
    assert_true(t <= 1.0 && t > 0.0);
    assert_close(y[0], exp(-t), 1e-5, 0.0);
    assert_int_equal(c.calls, (long)s.nfev);
    /* an RHS failing at the initial point cannot retry: ECALLBACK, 1 call */
    counter_init(&c, 0);
    c.fail_after = -1.0;
    c.fail_mode = 1;
    t = 0.0;
    y[0] = 1.0;
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 2.0, y, NULL, work, &s), WHEELSET_ECALLBACK);
    assert_true(t == 0.0 && y[0] == 1.0);
    assert_int_equal(c.calls, 1);
}

/* max_steps = 10: EMAXSTEPS after 10 step attempts, last good point kept. */
static void test_fail_maxsteps(void **state)
{
    double work[WORK], y[2] = { 1.0, 0.0 }, t = 0.0;
    wheelset_rk45_opts o = opts_tol(1e-10);
    wheelset_rk45_stats s = stats_new();
    counter c;
    (void)state;
    o.max_steps = 10;
    counter_init(&c, 1);
    assert_int_equal(wheelset_rk45(rhs, &c, 2, &t, 100.0, y, &o, work, &s), WHEELSET_EMAXSTEPS);
    assert_int_equal(s.naccept + s.nreject, 10);
    assert_true(t > 0.0 && t < 100.0);
    assert_close(y[0], cos(t), 1e-9, 1e-9);
    assert_close(y[1], -sin(t), 1e-9, 1e-9);
    assert_true(c.calls <= 2 + 60);
    assert_int_equal(c.calls, (long)s.nfev);
}

/* h_min = 0.5 at tol 1e-12: the first step is rejected at h_min: ESTEP,
 * *t and y still at the start. */
static void test_fail_hmin(void **state)
{
    double work[WORK], y[2] = { 1.0, 0.0 }, t = 0.0;
    wheelset_rk45_opts o = opts_tol(1e-12);
    counter c;
    (void)state;
    o.h_min = 0.5;
    counter_init(&c, 1);
    assert_int_equal(wheelset_rk45(rhs, &c, 2, &t, 10.0, y, &o, work, NULL), WHEELSET_ESTEP);
    assert_true(t == 0.0 && y[0] == 1.0 && y[1] == 0.0);
    assert_true(c.calls <= 8);
}

/* t_end == t0: OK, no call of f, nothing changes. */
static void test_empty_interval(void **state)
{
    double work[WORK], y[1] = { 1.0 }, t = 0.5;
    wheelset_rk45_stats s = stats_new();
    counter c;
    (void)state;
    counter_init(&c, 0);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 0.5, y, NULL, work, &s), WHEELSET_OK);
    assert_true(t == 0.5 && y[0] == 1.0);
    assert_int_equal(c.calls, 0);
    assert_int_equal(s.nfev, 0);
}

/* Bad input: EINVAL, nothing written (t, y, stats), f never called. */
static void test_einval(void **state)
{
    double work[WORK], y[1] = { 1.0 }, ybad[1] = { NAN }, t = 0.0, tnan = NAN;
    wheelset_rk45_stats s = stats_new();
    wheelset_rk45_opts o;
    counter c;
    int j;
    (void)state;
    counter_init(&c, 0);
    s.nfev = 777;
    assert_int_equal(wheelset_rk45(NULL, &c, 1, &t, 1.0, y, NULL, work, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, NULL, 1.0, y, NULL, work, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 1.0, NULL, NULL, work, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 1.0, y, NULL, NULL, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 0, &t, 1.0, y, NULL, work, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, NAN, y, NULL, work, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, INFINITY, y, NULL, work, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &tnan, 1.0, y, NULL, work, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 1.0, ybad, NULL, work, &s), WHEELSET_EINVAL);
    for (j = 0; j < 8; j++) {
        o = opts_tol(1e-6);
        switch (j) {
        case 0: o.rtol = NAN; break;
        case 1: o.rtol = 0.0; break;
        case 2: o.atol = -1e-6; break;
        case 3: o.atol = INFINITY; break;
        case 4: o.h_min = 2.0; o.h_max = 1.0; break;
        case 5: o.h_init = -1.0; break;
        case 6: o.h_max = NAN; break;
        default: o.h_min = -1.0; break;
        }
        assert_int_equal(wheelset_rk45(rhs, &c, 1, &t, 1.0, y, &o, work, &s), WHEELSET_EINVAL);
    }
    assert_int_equal(c.calls, 0);
    assert_true(t == 0.0 && y[0] == 1.0 && s.nfev == 777);
    /* stepping interface */
    assert_int_equal(wheelset_rk45_init(rhs, &c, 1, 0.0, y, 1.0, NULL, work,
                                        wheelset_rk45_work_len(1) - 1),
                     WHEELSET_EINVAL);
    memset(work, 0, sizeof work);
    assert_int_equal(wheelset_rk45_step(rhs, &c, work, &t, y), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45_get(work, &t, y, &s), WHEELSET_EINVAL);
    assert_int_equal(wheelset_rk45_dense(work, 0.0, y), WHEELSET_EINVAL);
    assert_int_equal(c.calls, 0);
}

/* Statistics and options honour size: a stats struct cut before h_last keeps
 * its h_last; opts cut after rtol uses the default atol (1e-6) and gives the
 * same result as the full struct with atol = 1e-6; size 0 is EINVAL. */
static void test_struct_sizes(void **state)
{
    double work[WORK], y1[1] = { 1.0 }, y2[1] = { 1.0 }, y3[1] = { 1.0 }, t1 = 0, t2 = 0, t3 = 0;
    wheelset_rk45_opts small = opts_tol(1e-9), full = opts_tol(1e-9), zero;
    wheelset_rk45_stats s = stats_new();
    counter c;
    (void)state;
    counter_init(&c, 0);
    small.size = offsetof(wheelset_rk45_opts, atol);
    small.atol = 123.0; /* not read */
    full.atol = 1e-6;
    memset(&zero, 0, sizeof zero);
    zero.rtol = 5.0; /* size 0: not read */
    s.size = offsetof(wheelset_rk45_stats, h_last);
    s.h_last = -7.0;
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t1, 1.0, y1, &small, work, &s), WHEELSET_OK);
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t2, 1.0, y2, &full, work, NULL), WHEELSET_OK);
    assert_true(y1[0] == y2[0]);
    assert_true(s.h_last == -7.0 && s.naccept > 0);
    /* size 0 (issue 11 item 9): EINVAL, nothing written, f not called */
    c.calls = 0;
    assert_int_equal(wheelset_rk45(rhs, &c, 1, &t3, 1.0, y3, &zero, work, NULL), WHEELSET_EINVAL);
    assert_true(t3 == 0.0 && y3[0] == 1.0);
    assert_int_equal(c.calls, 0);
}

/* The checks below concern the code that both adaptive methods share
 * (src/ode.c); they run for wheelset_rk45 and wheelset_dop853. */
typedef struct method {
    const char *name;
    size_t nvec; /* vectors of n after the header */
    size_t (*work_len)(size_t);
    int (*drive)(wheelset_rhs, void *, size_t, double *, double, double *,
                 const wheelset_rk45_opts *, double *, wheelset_rk45_stats *);
    int (*init)(wheelset_rhs, void *, size_t, double, const double *, double,
                const wheelset_rk45_opts *, double *, size_t);
    int (*step)(wheelset_rhs, void *, double *, double *, double *);
    int (*get)(const double *, double *, double *, wheelset_rk45_stats *);
    int (*dense)(const double *, double, double *);
    int (*event)(double *, wheelset_event, void *, int, double, int *, double *, double *);
} method;

static const method METHODS[2] = {
    { "rk45", 16, wheelset_rk45_work_len, wheelset_rk45, wheelset_rk45_init, wheelset_rk45_step,
      wheelset_rk45_get, wheelset_rk45_dense, wheelset_rk45_event },
    { "dop853", 27, wheelset_dop853_work_len, wheelset_dop853, wheelset_dop853_init,
      wheelset_dop853_step, wheelset_dop853_get, wheelset_dop853_dense, wheelset_dop853_event },
};

/* Non-finite or negative step options are EINVAL (FINDINGS.md F4: +Inf
 * h_max was accepted); h_max = 0 means none; f is never called. */
static void test_einval_step_options(void **state)
{
    static const double bad[] = { HUGE_VAL, -HUGE_VAL, NAN, -1e-3 };
    double work[WORK], y[2] = { WS_A, 0.0 }, t = 0.0;
    wheelset_rk45_opts o;
    counter c;
    size_t b, mi;
    int field;
    (void)state;
    counter_init(&c, 4);
    for (mi = 0; mi < 2; mi++) {
        const method *m = &METHODS[mi];
        for (field = 0; field < 3; field++)
            for (b = 0; b < sizeof bad / sizeof bad[0]; b++) {
                o = opts_tol(1e-8);
                if (field == 0)
                    o.h_init = bad[b];
                else if (field == 1)
                    o.h_min = bad[b];
                else
                    o.h_max = bad[b];
                assert_int_equal(m->drive(rhs, &c, 2, &t, 1.0, y, &o, work, NULL),
                                 WHEELSET_EINVAL);
                assert_int_equal(m->init(rhs, &c, 2, 0.0, y, 1.0, &o, work, WORK),
                                 WHEELSET_EINVAL);
            }
        assert_int_equal(c.calls, 0);
        assert_true(t == 0.0 && y[0] == WS_A && y[1] == 0.0);
        o = opts_tol(1e-8);
        o.h_max = 0.0;
        assert_int_equal(m->drive(rhs, &c, 2, &t, 1.0, y, &o, work, NULL), WHEELSET_OK);
        t = 0.0;
        y[0] = WS_A;
        y[1] = 0.0;
        c.calls = 0;
    }
}

/* After a failed init the state is unusable (FINDINGS.md F6). */
static void test_failed_init_invalidates(void **state)
{
    double st[WORK], y[2] = { WS_A, 0.0 }, t;
    wheelset_rk45_opts o = opts_tol(-1.0);
    counter c;
    size_t mi;
    (void)state;
    counter_init(&c, 4);
    for (mi = 0; mi < 2; mi++) {
        const method *m = &METHODS[mi];
        assert_int_equal(m->init(rhs, &c, 2, 0.0, y, 1.0, NULL, st, WORK), WHEELSET_OK);
        assert_int_equal(m->init(rhs, &c, 2, 0.0, y, 1.0, &o, st, WORK), WHEELSET_EINVAL);
        assert_int_equal(m->get(st, &t, NULL, NULL), WHEELSET_EINVAL);
        assert_int_equal(m->init(rhs, &c, 2, 0.0, y, 1.0, NULL, st, WORK), WHEELSET_OK);
        assert_int_equal(m->init(rhs, &c, 2, 0.0, y, 1.0, NULL, st, 1), WHEELSET_EINVAL);
        assert_int_equal(m->step(rhs, &c, st, &t, NULL), WHEELSET_EINVAL);
    }
}

static int g_first(double t, const double *y, double *g, void *user)
{
    (void)t;
    (void)user;
    *g = y[0];
    return 0;
}

/* A damaged state (caller memory; FINDINGS.md F5): with the magic number
 * intact, each other header double set in turn to a hostile value.  Every
 * call returns one of its documented codes, and OK only with finite
 * outputs; NaN and -Inf are outside every field's range, so all four calls
 * give EINVAL and leave their outputs alone.  Under UBSan: no undefined
 * behaviour (e.g. a negative counter converted to size_t). */
static void damaged_state(const method *m)
{
    static const double bad[] = { -7.0, NAN, 1e300, -1e300, HUGE_VAL, -HUGE_VAL, 0.0, 0.5,
                                  2.0, DBL_MIN, 4.9406564584124654e-324, 9007199254740994.0 };
    const size_t hdr = m->work_len(2) - 2 * m->nvec;
    size_t idx, b;
    counter c;
    assert_int_equal(hdr, 20); /* the header documents 20 + nvec n */
    for (idx = 2; idx < hdr; idx++)
        for (b = 0; b < sizeof bad / sizeof bad[0]; b++) {
            const double y0[2] = { WS_A, 0.0 };
            const int invalid = isnan(bad[b]) || bad[b] == -HUGE_VAL;
            double st[WORK], t = 0.0, y[2] = { 0.0, 0.0 }, tr = 7.0, yr[2] = { 7.0, 7.0 };
            wheelset_rk45_stats s = stats_new();
            int rc, found = 0, k;
            counter_init(&c, 4);
            assert_int_equal(m->init(rhs, &c, 2, 0.0, y0, 5.0, NULL, st, WORK), WHEELSET_OK);
            assert_int_equal(m->step(rhs, &c, st, &t, y), WHEELSET_OK);
            st[idx] = bad[b];
            for (k = 0; k < 3; k++) {
                rc = m->step(rhs, &c, st, &t, y);
                assert_true(rc == WHEELSET_OK || rc == WHEELSET_EINVAL || rc == WHEELSET_ESTEP
                            || rc == WHEELSET_EMAXSTEPS || rc == WHEELSET_ECALLBACK);
                if (invalid)
                    assert_int_equal(rc, WHEELSET_EINVAL);
                if (rc == WHEELSET_OK)
                    assert_true(isfinite(t) && isfinite(y[0]) && isfinite(y[1]));
            }
            rc = m->get(st, &t, y, &s);
            assert_true(rc == WHEELSET_OK || rc == WHEELSET_EINVAL);
            if (invalid)
                assert_int_equal(rc, WHEELSET_EINVAL);
            if (rc == WHEELSET_OK)
                assert_true(isfinite(t) && isfinite(y[0]) && isfinite(y[1]) && isfinite(s.h_last)
                            && s.naccept + s.nreject <= 10000000 && s.nfev >= s.naccept);
            rc = m->dense(st, t, yr);
            assert_true(rc == WHEELSET_OK || rc == WHEELSET_EINVAL || rc == WHEELSET_EDOMAIN);
            if (invalid)
                assert_true(rc == WHEELSET_EINVAL && yr[0] == 7.0);
            if (rc == WHEELSET_OK)
                assert_true(isfinite(yr[0]) && isfinite(yr[1]));
            rc = m->event(st, g_first, NULL, 0, -1e300, &found, &tr, yr);
            assert_true(rc == WHEELSET_OK || rc == WHEELSET_EINVAL || rc == WHEELSET_EDOMAIN
                        || rc == WHEELSET_ECALLBACK);
            if (invalid)
                assert_true(rc == WHEELSET_EINVAL && tr == 7.0);
            if (rc == WHEELSET_OK && found)
                assert_true(isfinite(tr) && isfinite(yr[0]) && isfinite(yr[1]));
        }
}

static void test_damaged_state(void **state)
{
    (void)state;
    damaged_state(&METHODS[0]);
    damaged_state(&METHODS[1]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order_fixed_step),
        cmocka_unit_test(test_tolerance_proportionality),
        cmocka_unit_test(test_arenstorf),
        cmocka_unit_test(test_no_overshoot),
        cmocka_unit_test(test_dense),
        cmocka_unit_test(test_events_oscillator),
        cmocka_unit_test(test_events_two_in_one_step),
        cmocka_unit_test(test_events_on_step_end),
        cmocka_unit_test(test_events_errors),
        cmocka_unit_test(test_wheelset_period),
        cmocka_unit_test(test_wheelset_tolerances),
        cmocka_unit_test(test_fail_nan),
        cmocka_unit_test(test_fail_domain),
        cmocka_unit_test(test_fail_callback),
        cmocka_unit_test(test_fail_maxsteps),
        cmocka_unit_test(test_fail_hmin),
        cmocka_unit_test(test_empty_interval),
        cmocka_unit_test(test_einval),
        cmocka_unit_test(test_struct_sizes),
        cmocka_unit_test(test_einval_step_options),
        cmocka_unit_test(test_failed_init_invalidates),
        cmocka_unit_test(test_damaged_state),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

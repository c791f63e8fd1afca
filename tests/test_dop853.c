/* test_dop853.c - the 8th-order pair DOP853: empirical order, Arenstorf,
 * dense output, events, the wheelset orbit and period, cost against RK45,
 * failure behaviour (workspace bounds, backward runs and the stepping
 * interface against the driver: tests/test_adaptive.c, for both methods).
 * References: closed-form solutions, a published periodic orbit, the wheelset period from wheelset_period's
 * quadrature (independent of the integrators). */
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

#define WORK 256 /* >= wheelset_dop853_work_len(4) */

/* Fixed step: the oscillator's error over [0, 2 pi] falls by 2^8 = 256 on
 * halving h (ratios in [200, 320], above rounding: N = 10, 20, 40); 12
 * calls per step plus the one at t0. */
static void test_order_fixed_step(void **state)
{
    double work[WORK], err[3];
    size_t N = 10, j;
    (void)state;
    for (j = 0; j < 3; j++) {
        counter c;
        double y[2] = { 1.0, 0.0 }, t = 0.0, h = 2.0 * PI / (double)(N << j);
        wheelset_rk45_opts o = opts_tol(1e10);
        wheelset_rk45_stats s = stats_new();
        o.h_init = o.h_min = o.h_max = h;
        counter_init(&c, 1);
        assert_int_equal(wheelset_dop853(rhs, &c, 2, &t, 2.0 * PI, y, &o, work, &s),
                         WHEELSET_OK);
        err[j] = hypot(y[0] - 1.0, y[1]);
        assert_int_equal(s.naccept, N << j);
        assert_int_equal(s.nfev, 1 + 12 * (N << j));
        assert_int_equal(c.calls, (long)s.nfev);
    }
    for (j = 0; j < 2; j++) {
        double ratio = err[j] / err[j + 1];
        print_message("dop853 fixed step: N = %zu err = %.3g ratio = %.1f\n", N << j, err[j],
                      ratio);
        assert_true(ratio > 200.0 && ratio < 320.0);
    }
}

/* Arenstorf's orbit after one period: within 1e-6 at tol 1e-10 and 1e-8 at
 * tol 1e-13 (max norm; measured values printed). */
static void test_arenstorf(void **state)
{
    const double T = 17.0652165601579625588917206249;
    const double y0[4] = { 0.994, 0.0, 0.0, -2.00158510637908252240537862224 };
    const double tols[2] = { 1e-10, 1e-13 }, bounds[2] = { 1e-6, 1e-8 };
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
        assert_int_equal(wheelset_dop853(rhs, &c, 4, &t, T, y, &o, work, &s), WHEELSET_OK);
        assert_true(t == T && c.tmax <= T);
        for (i = 0; i < 4; i++)
            err = fmax(err, fabs(y[i] - y0[i]));
        print_message("dop853 arenstorf tol %.0e: err %.3g nfev %zu rejected %zu\n", tols[k],
                      err, s.nfev, s.nreject);
        assert_true(err < bounds[k]);
        assert_int_equal(c.calls, (long)s.nfev);
    }
}

/* Dense output of the oscillator at tol 1e-10: within 1e-8 of (cos, -sin)
 * at 9 interior points of every step; exact at the step ends; 15 calls per
 * accepted step in the stepping interface. */
static void test_dense(void **state)
{
    double st[WORK], y[2] = { 1.0, 0.0 }, t = 0.0, t_prev = 0.0, yd[2], maxerr = 0.0;
    wheelset_rk45_opts o = opts_tol(1e-10);
    wheelset_rk45_stats s = stats_new();
    counter c;
    (void)state;
    counter_init(&c, 1);
    assert_int_equal(wheelset_dop853_init(rhs, &c, 2, 0.0, y, 20.0, &o, st, WORK),
                     WHEELSET_OK);
    while (t != 20.0) {
        double yprev[2] = { y[0], y[1] };
        int j;
        assert_int_equal(wheelset_dop853_step(rhs, &c, st, &t, y), WHEELSET_OK);
        for (j = 1; j < 10; j++) {
            double tj = t_prev + (t - t_prev) * j / 10.0;
            assert_int_equal(wheelset_dop853_dense(st, tj, yd), WHEELSET_OK);
            maxerr = fmax(maxerr, hypot(yd[0] - cos(tj), yd[1] + sin(tj)));
        }
        assert_int_equal(wheelset_dop853_dense(st, t, yd), WHEELSET_OK);
        assert_true(yd[0] == y[0] && yd[1] == y[1]);
        assert_int_equal(wheelset_dop853_dense(st, t_prev, yd), WHEELSET_OK);
        assert_true(yd[0] == yprev[0] && yd[1] == yprev[1]);
        assert_int_equal(wheelset_dop853_dense(st, t + 1e-3, yd), WHEELSET_EINVAL);
        t_prev = t;
    }
    assert_int_equal(wheelset_dop853_get(st, NULL, NULL, &s), WHEELSET_OK);
    print_message("dop853 dense: max err %.3g, %zu steps, %zu calls\n", maxerr, s.naccept,
                  s.nfev);
    assert_true(maxerr <= 1e-8);
    assert_int_equal(c.calls, (long)s.nfev);
    assert_true(s.nfev <= 2 + 15 * s.naccept + 11 * s.nreject + 3 * s.nreject);
}

/* The hunting period from events (theta rising through 0) at tol 1e-12:
 * every one of 10 periods within 1e-11 relative of wheelset_period's T. */
static void test_events_wheelset(void **state)
{
    double st[WORK], y[2] = { WS_A, 0.0 }, t = 0.0, roots[16];
    const double t_end = 10.0 * WS_T + 0.5;
    wheelset_rk45_opts o = opts_tol(1e-12);
    counter c;
    int count = 0, j;
    (void)state;
    counter_init(&c, 4);
    assert_int_equal(wheelset_dop853_init(rhs, &c, 2, 0.0, y, t_end, &o, st, WORK),
                     WHEELSET_OK);
    while (t != t_end) {
        double ta = -1e300, tr, yr[2];
        int found = 1;
        assert_int_equal(wheelset_dop853_step(rhs, &c, st, &t, y), WHEELSET_OK);
        while (found) {
            assert_int_equal(wheelset_dop853_event(st, g_theta, NULL, 1, ta, &found, &tr, yr),
                             WHEELSET_OK);
            if (found) {
                if (count < 16)
                    roots[count] = tr;
                count++;
                ta = tr;
                assert_close(yr[0], WS_A, 0.0, 1e-10);
            }
        }
    }
    assert_int_equal(count, 10);
    for (j = 0; j < 10; j++)
        assert_close(roots[j], (j + 1) * WS_T, 1e-11, 0.0);
}

/* Calls needed to reach error <= 1e-9 after 10 periods: the cheapest tol
 * of the grid 10^(-k/4) that achieves it. */
static size_t calls_for_1e9(int dop)
{
    double work[WORK];
    int k;
    for (k = 24; k <= 48; k++) {
        double t = 0.0, y[2] = { WS_A, 0.0 };
        wheelset_rk45_opts o = opts_tol(pow(10.0, -k / 4.0));
        wheelset_rk45_stats s = stats_new();
        int rc = dop ? wheelset_dop853(wheelset_rhs_X, (void *)&WS, 2, &t, 10.0 * WS_T, y, &o,
                                       work, &s)
                     : wheelset_rk45(wheelset_rhs_X, (void *)&WS, 2, &t, 10.0 * WS_T, y, &o,
                                     work, &s);
        assert_int_equal(rc, WHEELSET_OK);
        if (hypot(y[0] - WS_A, y[1]) <= 1e-9)
            return s.nfev;
    }
    return 0;
}

/* The wheelset orbit over 10 periods: error within 30 tol for tol 1e-6 ...
 * 1e-12; nfev == the RHS's count; to reach error 1e-9 DOP853 needs fewer
 * than a third of RK45's calls (measured ~1/4). */
static void test_wheelset_cost(void **state)
{
    double work[WORK];
    size_t dop_calls, rk_calls;
    int k;
    (void)state;
    for (k = 6; k <= 12; k++) {
        double tol = pow(10.0, -k), t = 0.0, y[2] = { WS_A, 0.0 }, err;
        wheelset_rk45_opts o = opts_tol(tol);
        wheelset_rk45_stats s = stats_new();
        counter c;
        counter_init(&c, 4);
        assert_int_equal(wheelset_dop853(rhs, &c, 2, &t, 10.0 * WS_T, y, &o, work, &s),
                         WHEELSET_OK);
        err = hypot(y[0] - WS_A, y[1]);
        print_message("dop853 wheelset 10 T tol %.0e: err %.3g nfev %zu accepted %zu "
                      "rejected %zu\n",
                      tol, err, s.nfev, s.naccept, s.nreject);
        assert_int_equal(c.calls, (long)s.nfev);
        assert_true(err <= 30.0 * tol);
    }
    dop_calls = calls_for_1e9(1);
    rk_calls = calls_for_1e9(0);
    print_message("error <= 1e-9 after 10 T: dop853 %zu calls, rk45 %zu calls\n", dop_calls,
                  rk_calls);
    assert_true(dop_calls > 0 && rk_calls > 0);
    assert_true(3 * dop_calls < rk_calls);
}

/* Failures: NaN after t = 1 and +1 after t = 1 give ESTEP with the last good
 * point just below 1 (bounded work); -1 gives ECALLBACK; max_steps = 10
 * EMAXSTEPS; a too large h_min ESTEP at the start; t_end == t0 no call. */
static void test_failures(void **state)
{
    double work[WORK], y[2], t;
    wheelset_rk45_stats s = stats_new();
    wheelset_rk45_opts o;
    counter c;
    int mode;
    (void)state;
    for (mode = 1; mode <= 3; mode++) {
        counter_init(&c, 1);
        c.fail_after = 1.0;
        c.fail_mode = mode;
        y[0] = 1.0;
        y[1] = 0.0;
        t = 0.0;
        o = opts_tol(1e-10);
        assert_int_equal(wheelset_dop853(rhs, &c, 2, &t, 3.0, y, &o, work, &s),
                         mode == 2 ? WHEELSET_ECALLBACK : WHEELSET_ESTEP);
        print_message("dop853 failure mode %d: t = %.17g, %ld calls\n", mode, t, c.calls);
        assert_true(t <= 1.0 && t > (mode == 2 ? 0.0 : 1.0 - 1e-6));
        assert_close(y[0], cos(t), 1e-8, 1e-8);
        assert_true(c.calls < 4000);
        assert_int_equal(c.calls, (long)s.nfev);
    }
    counter_init(&c, 1);
    y[0] = 1.0;
    y[1] = 0.0;
    t = 0.0;
    o = opts_tol(1e-10);
    o.max_steps = 10;
    assert_int_equal(wheelset_dop853(rhs, &c, 2, &t, 100.0, y, &o, work, &s),
                     WHEELSET_EMAXSTEPS);
    assert_int_equal(s.naccept + s.nreject, 10);
    assert_close(y[0], cos(t), 1e-9, 1e-9);
    counter_init(&c, 1);
    t = 0.0;
    y[0] = 1.0;
    y[1] = 0.0;
    o = opts_tol(1e-13);
    o.h_min = 3.0;
    assert_int_equal(wheelset_dop853(rhs, &c, 2, &t, 100.0, y, &o, work, NULL), WHEELSET_ESTEP);
    assert_true(t == 0.0 && y[0] == 1.0 && y[1] == 0.0);
    counter_init(&c, 1);
    assert_int_equal(wheelset_dop853(rhs, &c, 2, &t, 0.0, y, NULL, work, NULL), WHEELSET_OK);
    assert_int_equal(c.calls, 0);
}

static void test_einval(void **state)
{
    double work[WORK], y[1] = { 1.0 }, ybad[1] = { NAN }, t = 0.0;
    wheelset_rk45_opts o = opts_tol(1e-6);
    counter c;
    (void)state;
    counter_init(&c, 0);
    assert_int_equal(wheelset_dop853(NULL, &c, 1, &t, 1.0, y, NULL, work, NULL), WHEELSET_EINVAL);
    assert_int_equal(wheelset_dop853(rhs, &c, 0, &t, 1.0, y, NULL, work, NULL), WHEELSET_EINVAL);
    assert_int_equal(wheelset_dop853(rhs, &c, 1, &t, NAN, y, NULL, work, NULL), WHEELSET_EINVAL);
    assert_int_equal(wheelset_dop853(rhs, &c, 1, &t, 1.0, ybad, NULL, work, NULL),
                     WHEELSET_EINVAL);
    o.atol = -1.0;
    assert_int_equal(wheelset_dop853(rhs, &c, 1, &t, 1.0, y, &o, work, NULL), WHEELSET_EINVAL);
    o = opts_tol(1e-6);
    o.h_min = 2.0;
    o.h_max = 1.0;
    assert_int_equal(wheelset_dop853(rhs, &c, 1, &t, 1.0, y, &o, work, NULL), WHEELSET_EINVAL);
    assert_int_equal(wheelset_dop853_init(rhs, &c, 1, 0.0, y, 1.0, NULL, work,
                                          wheelset_dop853_work_len(1) - 1),
                     WHEELSET_EINVAL);
    memset(work, 0, sizeof work);
    assert_int_equal(wheelset_dop853_step(rhs, &c, work, &t, y), WHEELSET_EINVAL);
    assert_int_equal(wheelset_dop853_dense(work, 0.0, y), WHEELSET_EINVAL);
    assert_int_equal(c.calls, 0);
    assert_true(t == 0.0 && y[0] == 1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order_fixed_step),
        cmocka_unit_test(test_arenstorf),
        cmocka_unit_test(test_dense),
        cmocka_unit_test(test_events_wheelset),
        cmocka_unit_test(test_wheelset_cost),
        cmocka_unit_test(test_failures),
        cmocka_unit_test(test_einval),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

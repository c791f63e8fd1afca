/* test_adaptive.c - the scenarios RK45 and DOP853 share, run once per
 * method through the one table of the adaptive methods (tests/doc_codes.h,
 * also used by the contract tests and fuzz_integrate; every code a method
 * returns is checked against its documented list).  Method-specific
 * behaviour (order, cost, Arenstorf, the controller) stays in test_rk45.c
 * and test_dop853.c.  References: closed forms (e^t), the driver against
 * the stepping interface, sentinels after the documented work length. */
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

#define WS_DOC_WRAP
#define WS_DOC_METHOD_TABLE
#include "doc_codes.h"

#define WORK 256 /* >= wheelset_dop853_work_len(4) >= wheelset_rk45_work_len(4) */

/* What differs between the methods in these scenarios. */
typedef struct method_case {
    const ws_doc_method *m;
    double tol_backward, err_backward; /* y' = -y backwards from 1 to -1 */
    size_t dense_calls;                /* extra calls of f per accepted step for dense output */
} method_case;

static const method_case cases[2] = {
    { &ws_doc_methods[0], 1e-11, 1e-9, 0 },
    { &ws_doc_methods[1], 1e-12, 1e-10, 3 },
};

#define CASE(state) ((const method_case *)*(state))

/* work_len: 0 for n = 0 and on overflow, growing with n, inside WORK. */
static void test_work_len(void **state)
{
    const ws_doc_method *M = CASE(state)->m;
    assert_int_equal(M->work_len(0), 0);
    assert_true(M->work_len(1) > 0);
    assert_true(M->work_len(4) <= WORK);
    assert_true(M->work_len(8) > M->work_len(4));
    assert_int_equal(M->work_len(SIZE_MAX / 2), 0);
}

/* Backwards: y' = -y from t = 1 to -1, e^-1 -> e^1; f only inside [-1, 1]. */
static void test_backward(void **state)
{
    const method_case *mc = CASE(state);
    double work[WORK], y[1] = { exp(-1.0) }, t = 1.0;
    wheelset_rk45_opts o = opts_tol(mc->tol_backward);
    counter c;
    counter_init(&c, 0);
    assert_int_equal(mc->m->drive(rhs, &c, 1, &t, -1.0, y, &o, work, NULL), WHEELSET_OK);
    assert_true(t == -1.0);
    assert_close(y[0], exp(1.0), mc->err_backward, 0.0);
    assert_true(c.tmin >= -1.0 && c.tmax <= 1.0);
}

/* Nothing written after work_len(n) doubles: the driver, then the stepping
 * interface with dense output and event searches on every step. */
static void test_canaries(void **state)
{
    const ws_doc_method *M = CASE(state)->m;
    enum { N = 2, PAD = 32 };
    double buf[WORK + PAD], y[N] = { 1.0, 0.0 }, t = 0.0, tr, yr[N];
    size_t len = M->work_len(N), i;
    int found;
    counter c;
    for (i = 0; i < WORK + PAD; i++)
        buf[i] = 12345.25;
    counter_init(&c, 1);
    assert_int_equal(M->drive(rhs, &c, N, &t, 10.0, y, NULL, buf, NULL), WHEELSET_OK);
    for (i = len; i < WORK + PAD; i++)
        assert_true(buf[i] == 12345.25);
    assert_int_equal(M->init(rhs, &c, N, 0.0, y, 10.0, NULL, buf, len), WHEELSET_OK);
    t = 0.0;
    while (t != 10.0) {
        assert_int_equal(M->step(rhs, &c, buf, &t, y), WHEELSET_OK);
        assert_int_equal(M->dense(buf, t, yr), WHEELSET_OK);
        assert_int_equal(M->event(buf, g_theta, NULL, 0, -INFINITY, &found, &tr, yr), WHEELSET_OK);
    }
    for (i = len; i < WORK + PAD; i++)
        assert_true(buf[i] == 12345.25);
}

/* The driver is the stepping interface: the same t, y bit for bit, the same
 * accepted steps and h_last; the stepping state's dense output costs
 * dense_calls calls of f per accepted step more. */
static void test_stepping_matches_driver(void **state)
{
    const method_case *mc = CASE(state);
    double st[WORK], work[WORK], y[2] = { WS_A, 0.0 }, yd[2] = { WS_A, 0.0 }, t = 0, td = 0;
    wheelset_rk45_opts o = opts_tol(1e-9);
    wheelset_rk45_stats s1 = stats_new(), s2 = stats_new();
    counter c;
    counter_init(&c, 4);
    assert_int_equal(mc->m->init(rhs, &c, 2, 0.0, y, 5.0, &o, st, WORK), WHEELSET_OK);
    while (t != 5.0)
        assert_int_equal(mc->m->step(rhs, &c, st, &t, y), WHEELSET_OK);
    assert_int_equal(mc->m->get(st, NULL, NULL, &s1), WHEELSET_OK);
    assert_int_equal(mc->m->drive(rhs, &c, 2, &td, 5.0, yd, &o, work, &s2), WHEELSET_OK);
    assert_true(t == td && y[0] == yd[0] && y[1] == yd[1]);
    assert_int_equal(s1.naccept, s2.naccept);
    assert_int_equal(s1.nfev, s2.nfev + mc->dense_calls * s2.naccept);
    assert_true(s1.h_last == s2.h_last && s1.h_last != 0.0);
}

/* Two roots of g = (t - 3)(t - 4.5) in one step (h_init = 10 on y' = 1):
 * found one after the other to 1e-12, then no third. */
static void test_events_two_in_one_step(void **state)
{
    const ws_doc_method *M = CASE(state)->m;
    double st[WORK], y[1] = { 0.0 }, t = 0.0, r[2] = { 3.0, 4.5 }, tr, yr[1];
    wheelset_rk45_opts o = opts_tol(1e-6);
    counter c;
    int found;
    o.h_init = 10.0;
    counter_init(&c, 2);
    assert_int_equal(M->init(rhs, &c, 1, 0.0, y, 10.0, &o, st, WORK), WHEELSET_OK);
    assert_int_equal(M->step(rhs, &c, st, &t, y), WHEELSET_OK);
    assert_true(t == 10.0);
    assert_int_equal(M->event(st, g_quad, r, 0, -INFINITY, &found, &tr, yr), WHEELSET_OK);
    assert_true(found);
    assert_close(tr, 3.0, 1e-12, 0.0);
    assert_int_equal(M->event(st, g_quad, r, 0, tr, &found, &tr, yr), WHEELSET_OK);
    assert_true(found);
    assert_close(tr, 4.5, 1e-12, 0.0);
    assert_int_equal(M->event(st, g_quad, r, 0, tr, &found, &tr, yr), WHEELSET_OK);
    assert_false(found);
}

#define BOTH(test)                                                   \
    cmocka_unit_test_prestate(test, (void *)(uintptr_t)&cases[0]), \
    cmocka_unit_test_prestate(test, (void *)(uintptr_t)&cases[1])

int main(void)
{
    const struct CMUnitTest tests[] = {
        BOTH(test_work_len),
        BOTH(test_backward),
        BOTH(test_canaries),
        BOTH(test_stepping_matches_driver),
        BOTH(test_events_two_in_one_step),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

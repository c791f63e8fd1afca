/* test_contract.c - the bad-input contract, table-driven over every public
 * function of the core: NULL pointers, NaN, +-Inf, non-physical models and
 * geometries, out-of-domain angles.  Each call must return a negative code
 * and leave its outputs untouched (checked byte for byte against a sentinel
 * fill), and no call may return WHEELSET_OK with a non-finite output (checked
 * over a grid of hostile values: +-0, +-DBL_MAX, subnormals, huge angles). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <string.h>

#include "wheelset.h"

/* Every code a direct call below returns must be one the header's "Error
 * codes:" line lists for that function (tests/doc_codes.h), else the test
 * fails. */
#define WS_DOC_FAIL() fail()
#define WS_DOC_WRAP
#include "doc_codes.h"

/* The table of every core function behind one signature, shared with the
 * reliability tests: tests/calls_table.h. */
#include "calls_table.h"
#include "wheelset_fixtures.h"

/* Valid objects and arguments: every entry succeeds on them. */
static const wheelset_model good_model = WS_THESIS_MODEL(0.1);
static wheelset_cubic good_cubic(void)
{
    wheelset_cubic c;
    memset(&c, 0, sizeof c);
    c.omega2 = 2.0; c.mu = -1.5; c.nu = -3.0;
    return c;
}
static const double good_args[4] = { 0.1, 0.02, 0.3, 0.7 };

#define OUT_MAX 256
static unsigned char sentinel[OUT_MAX];

/* Calls e with obj/args; returns the code; *untouched says whether the
 * output buffer still holds the sentinel. */
static int run(const wc_row *e, const void *obj, const double *args, int null_out,
               unsigned char *buf, int *untouched)
{
    int rc;
    memcpy(buf, sentinel, OUT_MAX);
    rc = e->call(obj, args, null_out ? NULL : buf);
    *untouched = memcmp(buf, sentinel, OUT_MAX) == 0;
    return rc;
}

static void expect_refused(const wc_row *e, const void *obj, const double *args, int null_out,
                           const char *why)
{
    unsigned char buf[OUT_MAX];
    int untouched, rc = run(e, obj, args, null_out, buf, &untouched);
    if (rc == 0 || (e->state_fn != WC_RHS && rc > 0) || !untouched) {
        print_error("%s with %s: rc = %d (%s), output %s\n", e->name, why, rc,
                    wheelset_strerror(rc), untouched ? "untouched" : "WRITTEN");
        fail();
    }
}

static void test_valid_inputs_succeed(void **state)
{
    wheelset_geometry g = standard_geometry();
    wheelset_cubic c = good_cubic();
    size_t i;
    (void)state;
    for (i = 0; i < WC_NCORE; i++) {
        unsigned char buf[OUT_MAX];
        int untouched, rc = run(&wc_core[i], wc_object(&wc_core[i], &good_model, &g, &c), good_args,
                                0, buf, &untouched);
        if (rc != WHEELSET_OK || untouched) {
            print_error("%s on valid input: rc = %d\n", wc_core[i].name, rc);
            fail();
        }
    }
}

static void test_null_pointers(void **state)
{
    wheelset_geometry g = standard_geometry();
    wheelset_cubic c = good_cubic();
    size_t i;
    (void)state;
    for (i = 0; i < WC_NCORE; i++) {
        expect_refused(&wc_core[i], NULL, good_args, 0, "NULL object");
        expect_refused(&wc_core[i], wc_object(&wc_core[i], &good_model, &g, &c), good_args, 1,
                       "NULL output");
    }
    /* the remaining pointer arguments */
    {
        double out[4] = { 1, 2, 3, 4 };
        assert_int_equal(wheelset_field_Y(&good_model, NULL, out), WHEELSET_EINVAL);
        assert_true(wheelset_rhs_X(0.0, NULL, out, (void *)(uintptr_t)&good_model) < 0);
        assert_true(wheelset_rhs_Z(0.0, NULL, out, (void *)(uintptr_t)&good_model) < 0);
        assert_true(wheelset_rhs_Y(0.0, NULL, out, (void *)(uintptr_t)&good_model) < 0);
        assert_true(wheelset_rhs_XT(0.0, NULL, out, (void *)(uintptr_t)&good_model) < 0);
        assert_true(out[0] == 1 && out[1] == 2 && out[2] == 3 && out[3] == 4);
        assert_int_equal(wheelset_model_check(NULL), WHEELSET_EINVAL);
    }
    {
        double J[16] = { 1, 2, 3, 4 };
        assert_int_equal(wheelset_jacobian_Y(&good_model, NULL, J), WHEELSET_EINVAL);
        assert_true(J[0] == 1 && J[1] == 2 && J[2] == 3 && J[3] == 4 && J[15] == 0);
    }
    {
        double ps[2] = { 7.0, 7.0 };
        int n = 9;
        assert_int_equal(wheelset_saddles(&good_model, NULL, &n), WHEELSET_EINVAL);
        assert_int_equal(wheelset_saddles(&good_model, ps, NULL), WHEELSET_EINVAL);
        assert_true(ps[0] == 7.0 && ps[1] == 7.0 && n == 9);
    }
}

static const double nonfinite[3] = { NAN, INFINITY, -INFINITY };

static void test_nonfinite_arguments(void **state)
{
    wheelset_geometry g = standard_geometry();
    wheelset_cubic c = good_cubic();
    size_t i;
    int j, v;
    (void)state;
    for (i = 0; i < WC_NCORE; i++) {
        const void *obj = wc_object(&wc_core[i], &good_model, &g, &c);
        for (j = 0; j < wc_core[i].nargs; j++)
            for (v = 0; v < 3; v++) {
                double a[4];
                memcpy(a, good_args, sizeof a);
                a[j] = nonfinite[v];
                expect_refused(&wc_core[i], obj, a, 0, "a non-finite argument");
            }
    }
}

static void test_nonfinite_and_nonphysical_objects(void **state)
{
    size_t i;
    int f, v;
    (void)state;
    for (i = 0; i < WC_NCORE; i++) {
        const wc_row *e = &wc_core[i];
        if (e->on == WC_ON_MODEL) {
            size_t b;
            for (b = 0; b < WS_NBAD_MODELS; b++) {
                assert_int_equal(wheelset_model_check(&ws_bad_models[b]), WHEELSET_EINVAL);
                expect_refused(e, &ws_bad_models[b], good_args, 0, "a non-physical model");
            }
            for (f = 0; f < 4; f++)
                for (v = 0; v < 3; v++) {
                    wheelset_model m = good_model;
                    ((double *)&m)[f] = nonfinite[v];
                    assert_int_equal(wheelset_model_check(&m), WHEELSET_EINVAL);
                    expect_refused(e, &m, good_args, 0, "a non-finite model field");
                }
        } else if (e->on == WC_ON_GEOMETRY) {
            int b;
            for (b = 0; b < WS_NBAD_GEOMETRIES; b++) {
                wheelset_geometry bad = bad_geometry(b);
                expect_refused(e, &bad, good_args, 0, "a non-physical geometry");
            }
            for (f = 0; f < 5; f++)
                for (v = 0; v < 3; v++) {
                    wheelset_geometry g = standard_geometry();
                    ((double *)&g)[f] = nonfinite[v];
                    expect_refused(e, &g, good_args, 0, "a non-finite geometry field");
                }
        } else {
            for (f = 0; f < 3; f++)
                for (v = 0; v < 3; v++) {
                    wheelset_cubic c = good_cubic();
                    double *fld = f == 0 ? &c.omega2 : f == 1 ? &c.mu : &c.nu;
                    *fld = nonfinite[v];
                    expect_refused(e, &c, good_args, 0, "a non-finite omega2/mu/nu");
                }
        }
    }
}

/* |psi| >= pi/2 and |h tan psi| >= 1 (h = 0.5: |psi| >= atan 2 = 1.1071...). */
static void test_out_of_domain_angles(void **state)
{
    static const double bad_psi[] = { 1.5707963267948966, -1.5707963267948966, 2.0, -3.0, 100.0,
                                      1.1071487177940906, -1.1071487177940906, 1.2, -1.3 };
    size_t i, b;
    (void)state;
    for (i = 0; i < WC_NCORE; i++) {
        const wc_row *e = &wc_core[i];
        if (!e->state_fn)
            continue;
        for (b = 0; b < sizeof bad_psi / sizeof bad_psi[0]; b++) {
            double a[4];
            unsigned char buf[OUT_MAX];
            int untouched, rc;
            memcpy(a, good_args, sizeof a);
            a[0] = bad_psi[b];
            rc = run(e, &good_model, a, 0, buf, &untouched);
            if (e->call == wc_domain && fabs(bad_psi[b]) < 1.5707963267948966) {
                /* documented: classified with flags = 0, not refused */
                unsigned fl;
                memcpy(&fl, buf, sizeof fl);
                assert_int_equal(rc, WHEELSET_OK);
                assert_int_equal(fl, 0u);
                continue;
            }
            if (e->state_fn == WC_RHS) {
                if (rc <= 0 || !untouched) { /* +1: leave the domain, retry smaller */
                    print_error("%s at psi = %.17g: rc = %d\n", e->name, bad_psi[b], rc);
                    fail();
                }
            } else if (rc != WHEELSET_EDOMAIN || !untouched) {
                print_error("%s at psi = %.17g: rc = %d (%s), output %s\n", e->name, bad_psi[b], rc,
                            wheelset_strerror(rc), untouched ? "untouched" : "WRITTEN");
                fail();
            }
        }
    }
}

/* Hostile but finite values: whatever the code, OK means every output is finite. */
static void test_never_ok_with_nonfinite_output(void **state)
{
    static const double hostile[] = { 0.0, -0.0, DBL_MAX, -DBL_MAX, DBL_MIN, -DBL_MIN,
                                      4.9406564584124654e-324, 1e-300, 1e300, 1e154, -1e154,
                                      1.5707963267948963, 1.1071487177940904, 0.1, -0.7, 3.5 };
    const size_t nh = sizeof hostile / sizeof hostile[0];
    wheelset_geometry g = standard_geometry();
    wheelset_cubic c = good_cubic();
    size_t i, p, q, r, calls = 0, oks = 0;
    (void)state;
    for (i = 0; i < WC_NCORE; i++) {
        const wc_row *e = &wc_core[i];
        for (p = 0; p < nh; p++)
            for (q = 0; q < nh; q++)
                for (r = 0; r < 4; r++) {
                    double a[4];
                    unsigned char buf[OUT_MAX];
                    int untouched, rc, k;
                    wheelset_model m = good_model;
                    wheelset_geometry gg = g;
                    wheelset_cubic cc = c;
                    a[0] = hostile[p];
                    a[1] = hostile[q];
                    a[2] = hostile[(p + q) % nh];
                    a[3] = hostile[(p * 3 + q) % nh];
                    /* also hostile objects, one field at a time */
                    if (r == 1) { m.V = hostile[p]; gg.v = hostile[p]; cc.omega2 = hostile[p]; }
                    if (r == 2) { m.h = hostile[q]; gg.R = hostile[q]; cc.mu = hostile[q]; }
                    if (r == 3) { m.k = hostile[p]; m.l = hostile[q] * 1e-3; gg.d = hostile[q]; cc.nu = hostile[p]; }
                    rc = run(e, wc_object(e, &m, &gg, &cc), a, 0, buf, &untouched);
                    calls++;
                    if (rc == WHEELSET_OK) {
                        oks++;
                        for (k = 0; k < e->ndoubles; k++) {
                            double x;
                            memcpy(&x, buf + (size_t)k * sizeof(double), sizeof x);
                            if (!isfinite(x)) {
                                print_error("%s: OK with output[%d] = %g\n", e->name, k, x);
                                fail();
                            }
                        }
                    } else if (!untouched) {
                        print_error("%s: rc = %d but output written\n", e->name, rc);
                        fail();
                    }
                }
    }
    print_message("hostile grid: %zu calls, %zu returned OK with finite outputs\n", calls, oks);
}

static void test_strerror_and_version(void **state)
{
    static const int codes[] = { WHEELSET_OK, WHEELSET_EINVAL, WHEELSET_EDOMAIN, WHEELSET_ESINGULAR,
                                 WHEELSET_ESTEP, WHEELSET_EMAXSTEPS, WHEELSET_ECALLBACK,
                                 WHEELSET_ENOCONV, WHEELSET_EVENT };
    size_t i, j;
    (void)state;
    for (i = 0; i < sizeof codes / sizeof codes[0]; i++) {
        assert_non_null(wheelset_strerror(codes[i]));
        for (j = 0; j < i; j++)
            assert_string_not_equal(wheelset_strerror(codes[i]), wheelset_strerror(codes[j]));
        if (codes[i] != WHEELSET_OK && codes[i] != WHEELSET_EVENT)
            assert_true(codes[i] < 0);
    }
    assert_int_equal(WHEELSET_EVENT, 1);
    assert_string_not_equal(wheelset_strerror(WHEELSET_EVENT), "unknown error code");
    assert_string_equal(wheelset_strerror(2), "unknown error code");
    assert_string_equal(wheelset_strerror(12345), "unknown error code");
    assert_string_equal(wheelset_strerror(-12345), "unknown error code");
    assert_int_equal(wheelset_version(), WHEELSET_VERSION_NUMBER);
    assert_int_equal(WHEELSET_VERSION_NUMBER, 10000 * WHEELSET_VERSION_MAJOR
                                                  + 100 * WHEELSET_VERSION_MINOR
                                                  + WHEELSET_VERSION_PATCH);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_valid_inputs_succeed),
        cmocka_unit_test(test_null_pointers),
        cmocka_unit_test(test_nonfinite_arguments),
        cmocka_unit_test(test_nonfinite_and_nonphysical_objects),
        cmocka_unit_test(test_out_of_domain_angles),
        cmocka_unit_test(test_never_ok_with_nonfinite_output),
        cmocka_unit_test(test_strerror_and_version),
    };
    memset(sentinel, 0xA5, sizeof sentinel);
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* test_contract_beyond.c - the bad-input contract of the functions beyond
 * the thesis (wheelset_invariant, _period, _wavelength, _period_sens,
 * _wavelength_sens, _max_amplitude,
 * _equivalent_conicity, _kinematic_conicity), table-driven like
 * tests/test_contract.c: NULL pointers, NaN/+-Inf arguments and fields,
 * non-physical models and geometries, out-of-domain states and amplitudes
 * (|psi| >= pi/2, |h tan psi| >= 1, |A| > A_max, V = 0), and a grid of
 * hostile finite values (+-0, +-DBL_MAX, subnormals, huge angles).  Each
 * refusal must be a documented negative code with the output untouched
 * (byte for byte), and no call may return WHEELSET_OK with a non-finite
 * output. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wheelset.h"

/* Every code a direct call below returns must be one the header's "Error
 * codes:" line lists for that function (tests/doc_codes.h), else the test
 * fails. */
#define WS_DOC_FAIL() fail()
#define WS_DOC_WRAP
#include "doc_codes.h"

/* The table of these functions behind one signature, shared with the
 * reliability tests: wc_beyond of tests/calls_table.h. */
#include "calls_table.h"
#include "wheelset_fixtures.h"

static const wheelset_model good_model = WS_THESIS_MODEL(0.1);
static const double good_args[2] = { 0.1, 0.02 };

#define SENT 0xA5

static int run(const wc_row *e, const void *obj, const double *a, int null_out, int *untouched)
{
    double out[7]; /* the _sens functions write 6 or 7 */
    int rc;
    memset(out, SENT, sizeof out);
    rc = e->call(obj, a, null_out ? NULL : out);
    {
        unsigned char ref[sizeof out];
        memset(ref, SENT, sizeof ref);
        *untouched = memcmp(out, ref, sizeof out) == 0;
    }
    if (rc == WHEELSET_OK && !null_out) {
        unsigned char ref[sizeof out[0]];
        size_t i;
        memset(ref, SENT, sizeof ref);
        for (i = 0; i < sizeof out / sizeof out[0]; i++) /* every output written */
            if (memcmp(&out[i], ref, sizeof ref) != 0 && !isfinite(out[i])) {
                print_error("%s: OK with a non-finite output %g\n", e->name, out[i]);
                fail();
            }
    }
    return rc;
}

static void expect(const wc_row *e, const void *obj, const double *a, int null_out, int want,
                   const char *why)
{
    int untouched, rc = run(e, obj, a, null_out, &untouched);
    if ((want != 0 ? rc != want : rc >= 0) || !untouched) {
        print_error("%s with %s: rc = %d (%s), want %d; output %s\n", e->name, why, rc,
                    wheelset_strerror(rc), want, untouched ? "untouched" : "WRITTEN");
        fail();
    }
}

static void test_valid_inputs_succeed(void **state)
{
    wheelset_geometry g = standard_geometry();
    size_t i;
    (void)state;
    for (i = 0; i < WC_NBEYOND; i++) {
        int untouched, rc = run(&wc_beyond[i], wc_object(&wc_beyond[i], &good_model, &g, NULL),
                                good_args, 0, &untouched);
        if (rc != WHEELSET_OK || untouched) {
            print_error("%s on valid input: rc = %d\n", wc_beyond[i].name, rc);
            fail();
        }
    }
}

static void test_null_pointers(void **state)
{
    wheelset_geometry g = standard_geometry();
    size_t i;
    (void)state;
    for (i = 0; i < WC_NBEYOND; i++) {
        expect(&wc_beyond[i], NULL, good_args, 0, WHEELSET_EINVAL, "NULL object");
        expect(&wc_beyond[i], wc_object(&wc_beyond[i], &good_model, &g, NULL), good_args, 1,
               WHEELSET_EINVAL, "NULL output");
    }
}

static const double nonfinite[3] = { NAN, INFINITY, -INFINITY };

static void test_nonfinite_arguments(void **state)
{
    wheelset_geometry g = standard_geometry();
    size_t i;
    int j, v;
    (void)state;
    for (i = 0; i < WC_NBEYOND; i++)
        for (j = 0; j < wc_beyond[i].nargs; j++)
            for (v = 0; v < 3; v++) {
                double a[2];
                memcpy(a, good_args, sizeof a);
                a[j] = nonfinite[v];
                expect(&wc_beyond[i], wc_object(&wc_beyond[i], &good_model, &g, NULL), a, 0,
                       WHEELSET_EINVAL, "a non-finite argument");
            }
}

static void test_nonfinite_and_nonphysical_objects(void **state)
{
    size_t i, b;
    int f, v;
    (void)state;
    for (i = 0; i < WC_NBEYOND; i++) {
        const wc_row *e = &wc_beyond[i];
        if (e->on == WC_ON_MODEL) {
            for (b = 0; b < WS_NBAD_MODELS; b++)
                expect(e, &ws_bad_models[b], good_args, 0, WHEELSET_EINVAL, "a non-physical model");
            for (f = 0; f < 4; f++)
                for (v = 0; v < 3; v++) {
                    wheelset_model m = good_model;
                    ((double *)&m)[f] = nonfinite[v];
                    expect(e, &m, good_args, 0, WHEELSET_EINVAL, "a non-finite model field");
                }
        } else {
            int gb;
            for (gb = 0; gb < WS_NBAD_GEOMETRIES; gb++) {
                wheelset_geometry bad = bad_geometry(gb);
                expect(e, &bad, good_args, 0, WHEELSET_EINVAL, "a non-physical geometry");
            }
            for (f = 0; f < 5; f++)
                for (v = 0; v < 3; v++) {
                    wheelset_geometry g = standard_geometry();
                    ((double *)&g)[f] = nonfinite[v];
                    expect(e, &g, good_args, 0, WHEELSET_EINVAL, "a non-finite geometry field");
                }
        }
    }
}

static void test_out_of_domain(void **state)
{
    static const double bad_psi[] = { 1.5707963267948966, -1.5707963267948966, 2.0, -3.0, 100.0,
                                      1.1071487177940906, -1.1071487177940906, 1.2, -1.3, 1e300 };
    wheelset_geometry g = standard_geometry();
    wheelset_model mg, still = good_model;
    double amax, amax_g;
    size_t i, b;
    (void)state;
    still.V = 0.0;
    assert_int_equal(wheelset_model_from_geometry(&g, &mg), WHEELSET_OK);
    assert_int_equal(wheelset_max_amplitude(&good_model, &amax), WHEELSET_OK);
    assert_int_equal(wheelset_max_amplitude(&mg, &amax_g), WHEELSET_OK);
    assert_true(amax > 0.0 && amax < 1.5707963267948966 && amax_g > 0.0);
    for (i = 0; i < WC_NBEYOND; i++) {
        const wc_row *e = &wc_beyond[i];
        if (e->state_fn)
            for (b = 0; b < sizeof bad_psi / sizeof bad_psi[0]; b++) {
                double a[2];
                a[0] = bad_psi[b];
                a[1] = good_args[1];
                expect(e, &good_model, a, 0, WHEELSET_EDOMAIN, "psi outside the domain");
            }
        if (e->amp_fn) {
            const double am = e->on == WC_ON_MODEL ? amax : amax_g;
            const double over[] = { nextafter(am, HUGE_VAL), -nextafter(am, HUGE_VAL), 1.01 * am,
                                    2.0, -1.5707963267948966, 1e300, -DBL_MAX };
            size_t k;
            for (k = 0; k < sizeof over / sizeof over[0]; k++) {
                double a[2];
                a[0] = over[k];
                a[1] = 0.0;
                expect(e, wc_object(e, &good_model, &g, NULL), a, 0, WHEELSET_EDOMAIN, "|A| > A_max");
            }
            /* documented: the functions succeed at A_max */
            {
                double a[2] = { 0.0, 0.0 };
                int untouched, rc;
                a[0] = am;
                rc = run(e, wc_object(e, &good_model, &g, NULL), a, 0, &untouched);
                if (rc != WHEELSET_OK) {
                    print_error("%s at A = A_max = %.17g: rc = %d (%s)\n", e->name, am, rc,
                                wheelset_strerror(rc));
                    fail();
                }
                a[0] = -am;
                rc = run(e, wc_object(e, &good_model, &g, NULL), a, 0, &untouched);
                assert_int_equal(rc, WHEELSET_OK);
            }
        }
    }
    /* V = 0: no motion, no period; the wavelength does not depend on v */
    {
        double T = 7.0, lambda;
        wheelset_geometry g0 = standard_geometry();
        assert_int_equal(wheelset_period(&still, 0.1, &T), WHEELSET_EDOMAIN);
        assert_true(T == 7.0);
        g0.v = 0.0;
        assert_int_equal(wheelset_wavelength(&g0, 0.01, &lambda), WHEELSET_OK);
        assert_true(isfinite(lambda) && lambda > 0.0);
    }
}

/* Hostile but finite values in the arguments and one field of the object:
 * a documented code; OK only with a finite output; output untouched otherwise. */
static void test_hostile_grid(void **state)
{
    static const double hostile[] = { 0.0, -0.0, DBL_MAX, -DBL_MAX, DBL_MIN, -DBL_MIN,
                                      4.9406564584124654e-324, 1e-300, 1e300, 1e154, -1e154,
                                      1.5707963267948963, 1.1071487177940904, 0.1, -0.7, 3.5 };
    const size_t nh = sizeof hostile / sizeof hostile[0];
    /* under valgrind (50x slower) every third value of each argument */
    const size_t stride = getenv("WHEELSET_TEST_UNDER_VALGRIND") ? 3 : 1;
    size_t i, p, q, r, calls = 0, oks = 0;
    (void)state;
    for (i = 0; i < WC_NBEYOND; i++) {
        const wc_row *e = &wc_beyond[i];
        for (p = 0; p < nh; p += stride)
            for (q = 0; q < nh; q += stride)
                for (r = 0; r < 6; r++) {
                    double a[2];
                    int untouched, rc;
                    wheelset_model m = good_model;
                    wheelset_geometry g = standard_geometry();
                    /* with a hostile object field, a few arguments suffice */
                    if (r > 0 && p != 0 && p != 2 && p != 6 && p != 13)
                        continue;
                    a[0] = hostile[p];
                    a[1] = hostile[q];
                    if (r == 1) { m.V = hostile[q]; g.v = hostile[q]; }
                    if (r == 2) { m.h = hostile[q]; g.R = hostile[q]; }
                    if (r == 3) { m.k = hostile[q]; g.alpha = hostile[q]; }
                    if (r == 4) { m.l = hostile[q] * 1e-3; g.r = hostile[q]; }
                    if (r == 5) { m.k = hostile[p]; m.l = hostile[q] * 1e-3; g.d = hostile[q]; }
                    rc = run(e, wc_object(e, &m, &g, NULL), a, 0, &untouched);
                    calls++;
                    if (rc == WHEELSET_OK) {
                        oks++;
                    } else if (rc > 0 || !(e->errors & WC_BIT(rc)) || !untouched) {
                        print_error("%s (A or psi %g, %g, case %zu): rc = %d (%s), output %s\n",
                                    e->name, a[0], a[1], r, rc, wheelset_strerror(rc),
                                    untouched ? "untouched" : "WRITTEN");
                        fail();
                    }
                }
    }
    print_message("hostile grid: %zu calls, %zu returned OK with finite outputs\n", calls, oks);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_valid_inputs_succeed),
        cmocka_unit_test(test_null_pointers),
        cmocka_unit_test(test_nonfinite_arguments),
        cmocka_unit_test(test_nonfinite_and_nonphysical_objects),
        cmocka_unit_test(test_out_of_domain),
        cmocka_unit_test(test_hostile_grid),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* assert_close.h - floating-point comparison for cmocka tests.
 *
 * cmocka 1.1.5 (Debian 12) has no double comparison, so the tests use
 *   assert_close(got, want, rtol, atol)
 * which passes when |got - want| <= atol + rtol * |want| and both are finite
 * (or both are the same infinity).  On failure it prints both values with 17
 * significant digits, the deviation and the tolerance, then fails the test.
 *
 * rel_dev(got, want) returns |got - want| / |want| (or |got - want| when
 * want == 0): tests use it to report the largest deviation they saw.
 */
#ifndef WHEELSET_TEST_ASSERT_CLOSE_H
#define WHEELSET_TEST_ASSERT_CLOSE_H

#include <math.h>
#include <stdio.h>

static inline double rel_dev(double got, double want)
{
    double diff = fabs(got - want);
    return want != 0.0 ? diff / fabs(want) : diff;
}

static inline int close_enough(double got, double want, double rtol, double atol)
{
    if (isnan(got) || isnan(want))
        return 0;
    if (isinf(got) || isinf(want))
        return got == want;
    return fabs(got - want) <= atol + rtol * fabs(want);
}

#define assert_close(got, want, rtol, atol)                                   \
    do {                                                                      \
        double ac_got_ = (got), ac_want_ = (want);                            \
        double ac_rtol_ = (rtol), ac_atol_ = (atol);                          \
        if (!close_enough(ac_got_, ac_want_, ac_rtol_, ac_atol_)) {           \
            print_error("%s:%d: %s = %.17g, want %s = %.17g\n"                \
                        "  |diff| = %.3g > atol + rtol*|want| = %.3g\n",      \
                        __FILE__, __LINE__, #got, ac_got_, #want, ac_want_,   \
                        fabs(ac_got_ - ac_want_),                             \
                        ac_atol_ + ac_rtol_ * fabs(ac_want_));                \
            fail();                                                           \
        }                                                                     \
    } while (0)

#endif

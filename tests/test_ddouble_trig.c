/* test_ddouble_trig.c - the double-double sine and 1 - cosine of
 * src/ddouble.h (internal; the exact period's turning point and orbit
 * points use them): ws_dd_sin_omc (Taylor series at x/16 and four
 * double-angle steps) and ws_dd_sin_omc_tab (the table of sin, 1 - cos at
 * j/64 and Taylor series of the rest), against
 * tests/reference/dd_trig_ref.h (mpmath at 60 digits, three doubles per
 * value; written by tests/reference/gen_dd_trig_ref.py) at 487 doubles x in
 * [-pi/2, pi/2]: the ends of the table's intervals and one ulp either side,
 * tiny, uniform and log-uniform x.  Tolerance 2^-103 relative (2 units of
 * 2^-104: the format's resolution is 2^-106, a few operations' roundings
 * accumulate; the largest error is printed).  And x - atan x
 * (ws_dd_x_minus_atan, the margins' double-double q - atan q) against
 * tests/reference/dd_atan_ref.h (mpmath at 250 digits, gen_dd_atan_ref.py)
 * at 444 double-double x from 1e-40 to 1e6, both signs: tolerance 2^-96
 * relative (above 1/8 the halvings' atan is subtracted from x, which
 * cancels up to 4/x^2 = 256-fold there: 58 units of 2^-104 at x = 0.145).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "../src/ddouble.h"
#include "reference/dd_atan_ref.h"
#include "reference/dd_trig_ref.h"

#define NELEM(a) (sizeof(a) / sizeof((a)[0]))

/* |(v.hi + v.lo) - (r[0] + r[1] + r[2])| / |r[0]| */
static double dd_rel_err(ws_dd v, const double *r)
{
    return fabs(((v.hi - r[0]) + (v.lo - r[1])) - r[2]) / fabs(r[0]);
}

static void check(const char *name, void (*f)(double, ws_dd *, ws_dd *))
{
    double tol = ldexp(1.0, -103), worst_s = 0.0, worst_u = 0.0;
    size_t i, bad = 0;
    for (i = 0; i < NELEM(dd_trig_ref); i++) {
        const double *r = dd_trig_ref[i];
        ws_dd s, u;
        double es, eu;
        f(r[0], &s, &u);
        es = dd_rel_err(s, r + 1);
        eu = dd_rel_err(u, r + 4);
        if (es > worst_s)
            worst_s = es;
        if (eu > worst_u)
            worst_u = eu;
        if (!(es <= tol) || !(eu <= tol)) {
            if (bad++ < 5)
                print_error("%s(%.17g): sin rel err %.3g, 1 - cos rel err %.3g > %.3g\n", name,
                            r[0], es, eu, tol);
        }
    }
    print_message("%s: %u values, max rel err sin %.3g, 1 - cos %.3g (units of 2^-104: %.2f, "
                  "%.2f)\n",
                  name, (unsigned)NELEM(dd_trig_ref), worst_s, worst_u, ldexp(worst_s, 104),
                  ldexp(worst_u, 104));
    if (bad)
        fail_msg("%s: %u of %u values off by more than 2^-103", name, (unsigned)bad,
                 (unsigned)NELEM(dd_trig_ref));
}

static void test_sin_omc(void **state)
{
    (void)state;
    check("ws_dd_sin_omc", ws_dd_sin_omc);
}

static void test_sin_omc_tab(void **state)
{
    (void)state;
    check("ws_dd_sin_omc_tab", ws_dd_sin_omc_tab);
}

static void test_x_minus_atan(void **state)
{
    double tol = ldexp(1.0, -96), worst = 0.0;
    size_t i, bad = 0;
    (void)state;
    for (i = 0; i < NELEM(dd_atan_ref); i++) {
        const double *r = dd_atan_ref[i];
        double e = dd_rel_err(ws_dd_x_minus_atan(ws_dd_make(r[0], r[1])), r + 2);
        if (e > worst)
            worst = e;
        if (!(e <= tol) && bad++ < 5)
            print_error("x - atan x at %.17g + %.3g: rel err %.3g > %.3g\n", r[0], r[1], e, tol);
    }
    print_message("ws_dd_x_minus_atan: %u values, max rel err %.3g (units of 2^-104: %.2f)\n",
                  (unsigned)NELEM(dd_atan_ref), worst, ldexp(worst, 104));
    if (bad)
        fail_msg("x - atan x: %u of %u values off by more than 2^-96", (unsigned)bad,
                 (unsigned)NELEM(dd_atan_ref));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sin_omc),
        cmocka_unit_test(test_sin_omc_tab),
        cmocka_unit_test(test_x_minus_atan),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* test_period_slope.c - the second-order bound of the apex and base-circle
 * margins between two orbit points (src/period_slope.c, ws_margins_slope;
 * internal: wheelset_max_amplitude's minimiser ends early where it proves
 * its bracket), against dense evaluation of the margins.
 *
 * On random models of the box (bench_box_model) and of the family where the
 * saddle lies on the tangency limit (bench_tangency_model) and of
 * tests/reference/period_dip_ref.h (the margin binds at an interior dip), at A_max, just
 * below it, at a random A below it and just above it (where the margins are
 * negative somewhere on the orbit), intervals [a, b] of eps are taken with
 * one end at a sample of the first trapezoidal sum (pi/16, pi/8, ...), at a
 * random point, at the top or in the turning point's dip (pi/16 4^-j), and widths 0.15 (0.618^j), j = 0..35 (the
 * minimiser's golden-section brackets), on either side.  Where the margins
 * at both ends are >= 0 (as in the minimiser, which stops at a negative
 * one) and the bound proves a margin, that margin is evaluated at 96 points
 * inside (64 evenly spaced, 16 geometric towards each end):
 *   - where both margins are proven (all the minimiser uses), the smallest
 *     margin of ws_orbit_point (decided in double-double within rounding of
 *     zero) must be >= 0 at every point;
 *   - where one is, that margin in double from the point's values must not
 *     be below -1e-13 of its terms (there it is not decided more finely).
 * Every interval is evaluated so, and those with a negative margin inside
 * (above A_max, in the turning point's dip) are counted: there must be
 * some.
 * The bound must also prove something (it is not tested vacuously): at
 * least a quarter of the intervals beside a sample at A_max of the three
 * models of FINDINGS F14 where the box bound could not, and a count over the
 * draws is printed.
 */
/* Calls the library's internal functions (src/period_impl.h), which the
 * amalgamation makes static: tests/packaging/amalgamation.sh skips it. */
#define WS_WHITE_BOX 1

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "../bench/bench_common.h"
#include "../src/internal.h"
#include "../src/ddouble.h"
#include "../src/dual.h"
#include "../src/period_impl.h"
#include "reference/period_dip_ref.h"

#define NPTS 96

typedef struct slope_count {
    long intervals, proven, points, bad, negative;
} slope_count;

/* The apex and base margins at a node, in double (ws_orbit_point's terms). */
static void node_margins(const ws_orbit *o, const ws_node *nd, double *mA, double *mB, double *tA,
                         double *tB)
{
    double P2 = nd->P * nd->P, cF = nd->cp * nd->F, kh2s = o->k * o->h2 * nd->sp2;
    double Sig = nd->st * nd->cp / (o->h * nd->P);
    *mA = (nd->n + cF) / P2 - Sig;
    *tA = (ws_margins_terms(o) + cF) / P2 + Sig;
    *mB = ((((1.0 - o->l) - nd->up) - cF) - kh2s) / P2 - Sig;
    *tB = (fabs(1.0 - o->l) + nd->up + cF + kh2s) / P2 + Sig;
}

/* One interval [a, b] of the orbit o: the bound, then the dense check
 * (every interval is evaluated densely, so that those with a negative
 * margin inside are counted: the check has cases to fail on). */
static void check_interval(const ws_orbit *o, double a, double b, slope_count *c)
{
    ws_node na, nb, nd;
    ws_slope_consts sc;
    double f, ma, mb, mA, mB, tA, tB;
    int need = o->apex ? 3 : 1, bits, i, neg = 0;
    if (!(a >= 0.0 && b <= 0.5 * WS_PI && a < b))
        return;
    if (ws_orbit_integrand(o, a, &f, &ma, &na) != WHEELSET_OK
        || ws_orbit_integrand(o, b, &f, &mb, &nb) != WHEELSET_OK || !(ma >= 0.0) || !(mb >= 0.0))
        return;
    c->intervals++;
    sc.state = -1;
    bits = ws_margins_slope(o, &na, &nb, ws_margins_terms(o), need, &sc);
    c->proven += bits != 0;
    for (i = 0; i < NPTS; i++) {
        double e, m;
        int rc;
        if (i < 64)
            e = a + (b - a) * ((double)i + 0.5) / 64.0;
        else if (i < 80)
            e = a + (b - a) * ldexp(1.0, -2 * (i - 63));
        else
            e = b - (b - a) * ldexp(1.0, -2 * (i - 79));
        if (!(e > a && e < b))
            continue;
        rc = ws_orbit_integrand(o, e, &f, &m, &nd);
        neg |= rc != WHEELSET_OK || !(m >= 0.0);
        if (!bits)
            continue;
        c->points++;
        if (rc != WHEELSET_OK) { /* 1 - cos theta not in (0, 1) inside */
            c->bad++;
            continue;
        }
        if ((bits & need) == need) {
            if (!(m >= 0.0)) {
                c->bad++;
                printf("proven [%.17g, %.17g] bits %d, margin %.3e at %.17g (h %.17g k %.17g l %.17g "
                       "A %.17g)\n",
                       a, b, bits, m, e, o->h, o->k, o->l, o->A);
            }
            continue;
        }
        node_margins(o, &nd, &mA, &mB, &tA, &tB);
        if (((bits & 1) && mB < -1e-13 * tB) || ((bits & 2) && mA < -1e-13 * tA)) {
            c->bad++;
            printf("proven [%.17g, %.17g] bits %d, margins %.3e %.3e at %.17g (h %.17g k %.17g l "
                   "%.17g A %.17g)\n",
                   a, b, bits, mA, mB, e, o->h, o->k, o->l, o->A);
        }
    }
    c->negative += neg;
}

/* The intervals beside the anchors of one orbit. */
static void check_orbit(const wheelset_model *m, double A, uint64_t *rng, slope_count *c)
{
    ws_orbit o;
    ws_orbit_dd dd;
    double anchors[7];
    int i, j;
    if (ws_orbit_setup(m, A, &o, &dd) != WHEELSET_OK)
        return;
    anchors[0] = WS_PI / 16.0;
    anchors[1] = WS_PI / 8.0;
    anchors[2] = 3.0 * WS_PI / 16.0;
    anchors[3] = 0.5 * WS_PI * bench_urand(rng);
    anchors[4] = 0.5 * WS_PI;
    anchors[5] = WS_PI / 64.0;
    anchors[6] = WS_PI / 16.0 * ldexp(1.0, -2 * (int)(16.0 * bench_urand(rng))); /* the turning point's dip */
    for (i = 0; i < 7; i++)
        for (j = 0; j <= 35; j += 5) {
            double w = 0.15 * pow(0.6180339887498949, (double)j);
            check_interval(&o, anchors[i] - w, anchors[i], c);
            check_interval(&o, anchors[i], anchors[i] + w, c);
        }
    /* around the smallest margin on a grid (in a dip, negative above A_max) */
    {
        double e, f, mg, best = INFINITY, emin = 0.0;
        for (i = 1; i < 256; i++) {
            e = 0.5 * WS_PI * (double)i / 256.0;
            if (ws_orbit_integrand(&o, e, &f, &mg, NULL) == WHEELSET_OK && mg < best) {
                best = mg;
                emin = e;
            }
        }
        for (j = 0; j <= 30; j += 2) {
            double w = 0.1 * pow(0.6180339887498949, (double)j);
            check_interval(&o, emin - w, emin + 0.7 * w, c);
        }
    }
}

static void check_model(const wheelset_model *m, uint64_t *rng, slope_count *c)
{
    double Amax;
    if (wheelset_model_check(m) != WHEELSET_OK || wheelset_max_amplitude(m, &Amax) != WHEELSET_OK)
        return;
    check_orbit(m, Amax, rng, c);
    check_orbit(m, Amax * (1.0 - 1e-9), rng, c);
    check_orbit(m, Amax * bench_urand(rng), rng, c);
    check_orbit(m, nextafter(Amax, 1.0), rng, c);
    check_orbit(m, Amax * (1.0 + 1e-6), rng, c);
    check_orbit(m, Amax * (1.0 + 1e-3), rng, c);
}

static void test_dense(void **state)
{
    uint64_t rng = 0x5eed2600u;
    slope_count c = { 0, 0, 0, 0, 0 };
    int i;
    (void)state;
    for (i = 0; i < 300; i++) {
        wheelset_model m;
        if (i % 2)
            bench_tangency_model(&rng, &m);
        else
            bench_box_model(&rng, &m);
        check_model(&m, &rng, &c);
    }
    /* the models whose base-circle margin binds at an interior dip
     * (FINDINGS F21): above A_max the dip is negative between positive
     * ends */
    for (i = 0; i < (int)(sizeof period_dip_refs / sizeof period_dip_refs[0]); i++) {
        wheelset_model m;
        m.h = period_dip_refs[i].h;
        m.k = period_dip_refs[i].k;
        m.l = period_dip_refs[i].l;
        m.V = 1.0;
        check_model(&m, &rng, &c);
    }
    printf("dense: %ld intervals with margins >= 0 at both ends (%ld with a negative margin "
           "inside), %ld proven, %ld points checked in them, %ld negative\n",
           c.intervals, c.negative, c.proven, c.points, c.bad);
    assert_true(c.proven > c.intervals / 10);
    assert_true(c.negative > 100);
    assert_int_equal(c.bad, 0);
}

/* FINDINGS F14's models at A_max: beside the sample at pi/16, where the box
 * bound proves only intervals narrower than margin/slope, the bound proves
 * wide ones (and none with a negative margin inside). */
static void test_f14_models(void **state)
{
    static const double mods[3][3] = {
        { 1.0, 1.4142135623730951, 0.0 },
        { 13.372881602831573, 1.0027387322986259, 3.2423035836880967e-15 },
        { 66.409813273289046, 1.0001133654900713, 0.0 },
    };
    uint64_t rng = 14u;
    int i;
    (void)state;
    for (i = 0; i < 3; i++) {
        wheelset_model m;
        slope_count c = { 0, 0, 0, 0, 0 };
        double Amax;
        ws_orbit o;
        ws_orbit_dd dd;
        int j;
        m.h = mods[i][0];
        m.k = mods[i][1];
        m.l = mods[i][2];
        m.V = 1.0;
        assert_int_equal(wheelset_max_amplitude(&m, &Amax), WHEELSET_OK);
        assert_int_equal(ws_orbit_setup(&m, Amax, &o, &dd), WHEELSET_OK);
        for (j = 0; j <= 35; j++)
            check_interval(&o, WS_PI / 16.0 - 0.15 * pow(0.6180339887498949, (double)j), WS_PI / 16.0, &c);
        check_orbit(&m, Amax, &rng, &c);
        printf("(%.17g, %.17g, %.17g): %ld of %ld intervals proven, %ld points\n", m.h, m.k, m.l,
               c.proven, c.intervals, c.points);
        assert_true(4 * c.proven >= c.intervals);
        assert_int_equal(c.bad, 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dense),
        cmocka_unit_test(test_f14_models),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* wheelset_fixtures.h - the test suite's standard wheelset, once (header
 * only; every test file is its own program).  Include after <cmocka.h>.
 *
 *   standard_geometry()  R = 0.46 m, alpha = atan(1/40), r = 0.3 m,
 *                        d = 0.75 m, v = 30 m/s (the demo's wheelset);
 *   standard_model()     its model, by wheelset_model_from_geometry;
 *   thesis_model(l)      the thesis' parameter sets of Figs. 3.6-3.9:
 *                        h = 0.5, k = 1.36, V = 1, l = 0.1 or 0.2;
 *   WS_THESIS_MODEL(l)   the same as an initializer, for static const
 *                        objects ({ h, k, l, V } in the order of
 *                        wheelset_model). */
#ifndef WHEELSET_TEST_FIXTURES_H
#define WHEELSET_TEST_FIXTURES_H

#include <math.h>

#include "wheelset.h"

static inline wheelset_geometry standard_geometry(void)
{
    wheelset_geometry g;
    g.R = 0.46;
    g.alpha = atan(1.0 / 40.0);
    g.r = 0.3;
    g.d = 0.75;
    g.v = 30.0;
    return g;
}

static inline wheelset_model standard_model(void)
{
    wheelset_geometry g = standard_geometry();
    wheelset_model m;
    assert_int_equal(wheelset_model_from_geometry(&g, &m), WHEELSET_OK);
    return m;
}

#define WS_THESIS_MODEL(l) { 0.5, 1.36, (l), 1.0 }

static inline wheelset_model thesis_model(double l)
{
    wheelset_model m = WS_THESIS_MODEL(l);
    return m;
}

#endif

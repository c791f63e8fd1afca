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
 *                        wheelset_model);
 *   ws_bad_models[]      WS_NBAD_MODELS non-physical models (h <= 0,
 *                        l >= 1, k - 1 + l <= 0), each next to the thesis
 *                        model;
 *   bad_geometry(i, &g)  the standard geometry with one parameter made
 *                        non-physical, i < WS_NBAD_GEOMETRIES. */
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

#define WS_NBAD_MODELS 6
static const wheelset_model ws_bad_models[WS_NBAD_MODELS] = {
    { 0.0, 1.36, 0.1, 1.0 },  /* h = 0 */
    { -0.5, 1.36, 0.1, 1.0 }, /* h < 0 */
    { 0.5, 1.36, 1.0, 1.0 },  /* l = 1 */
    { 0.5, 1.36, 1.5, 1.0 },  /* l > 1 */
    { 0.5, 0.75, 0.25, 1.0 }, /* k - 1 + l = 0 exactly */
    { 0.5, 0.5, 0.1, 1.0 },   /* k - 1 + l < 0 */
};

#define WS_NBAD_GEOMETRIES 7
static inline wheelset_geometry bad_geometry(int i)
{
    wheelset_geometry g = standard_geometry();
    switch (i) {
    case 0: g.R = 0.0; break;
    case 1: g.alpha = 0.0; break;
    case 2: g.alpha = 1.5707963267948966; break; /* pi/2 rounded */
    case 3: g.r = -0.1; break;
    case 4: g.d = 0.0; break;
    case 5: g.R = 0.001; break; /* R-hat = R - h d-hat < 0: k - 1 + l < 0 */
    default: g.alpha = -0.1; break;
    }
    return g;
}

#endif

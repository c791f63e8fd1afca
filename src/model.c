/* model.c - the dimensionless model and its validity (2.3.27), (2.3.64). */
#include "internal.h"

/*
 * Method: finite h, k, l, V with h > 0, 1 - l > 0, k - 1 + l > 0 (Fig. 2.10:
 * d-hat/d = 1 - l and R-hat/d = h (k - 1 + l) must be positive).
 */
int wheelset_model_check(const wheelset_model *m)
{
    return ws_model_ok(m) ? WHEELSET_OK : WHEELSET_EINVAL; /* internal.h */
}

/*
 * Method: h = tan alpha, k = R/(d h), l = r h/(d sqrt(1+h^2)) = r sin(alpha)/d,
 * V = v h/d (2.3.27), (2.3.64).
 * Special cases: every geometry error and a non-physical result give EINVAL.
 */
int wheelset_model_from_geometry(const wheelset_geometry *g, wheelset_model *m)
{
    wheelset_model tmp;
    double h;
    if (!g || !m)
        return WHEELSET_EINVAL;
    if (!ws_finite(g->R) || !ws_finite(g->alpha) || !ws_finite(g->r) || !ws_finite(g->d)
        || !ws_finite(g->v))
        return WHEELSET_EINVAL;
    if (!(g->R > 0.0) || !(g->alpha > 0.0) || !(g->alpha < WS_PI_2) || !(g->r >= 0.0)
        || !(g->d > 0.0))
        return WHEELSET_EINVAL;
    h = tan(g->alpha);
    tmp.h = h;
    tmp.k = g->R / (g->d * h);
    tmp.l = g->r * sin(g->alpha) / g->d;
    tmp.V = g->v * h / g->d;
    if (wheelset_model_check(&tmp) != WHEELSET_OK)
        return WHEELSET_EINVAL;
    *m = tmp;
    return WHEELSET_OK;
}

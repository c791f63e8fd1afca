/* geometry.c - the trigonometric parts of a state, shared by contact, fields,
 * phase plane and invariant (one place for cos psi, W, G). */
#include "internal.h"

/*
 * Method: cos^2 psi W^2 = cos^2 psi - h^2 sin^2 psi is formed as the product
 * (cos psi - h |sin psi|)(cos psi + h |sin psi|), accurate up to the tangency
 * limit |h tan psi| = 1 (2.3.15), where it vanishes.
 * Special cases: |psi| >= pi/2 or cos^2 psi W^2 <= 0 give EDOMAIN.
 */
int ws_psi_check(const wheelset_model *m, double psi, double *cpsi, double *spsi, double *cW2)
{
    double c, s, as, p;
    if (wheelset_model_check(m) != WHEELSET_OK || !ws_finite(psi))
        return WHEELSET_EINVAL;
    if (!(fabs(psi) < WS_PI_2))
        return WHEELSET_EDOMAIN;
    c = cos(psi);
    s = sin(psi);
    as = m->h * fabs(s);
    p = (c - as) * (c + as);
    if (!(p > 0.0) || !(c > 0.0))
        return WHEELSET_EDOMAIN;
    *cpsi = c;
    *spsi = s;
    *cW2 = p;
    return WHEELSET_OK;
}

/*
 * Method: 1 - cos x = sin^2 x/(1 + cos x) for cos x > 0 (no cancellation,
 * no further trigonometry); then, with e = k - 1 + l and 1 - l of ws_kl,
 *   cos^2 psi G = (1 - l) - (1 - cos psi) - cos psi (1 - cos theta),
 *   cos^2 psi (k - G) = n(cos psi) + cos psi (1 - cos theta),
 *   n(cos psi) = e + (1 - cos psi)(1 - 2k + k (1 - cos psi))
 * (for cos psi >= 1/2; below, where these terms would cancel instead, the
 * plain forms: ws_gc2, ws_n_of_u),
 * so that a tiny k - 1 + l or 1 - l keeps its digits (the plain
 * k - (cos theta cos psi - l)/cos^2 psi loses the factor (k + l)/(k - G)).
 */
int ws_state_init(const wheelset_model *m, double psi, double theta, ws_state *s)
{
    double c2;
    int rc;
    if (!s || !ws_finite(theta))
        return WHEELSET_EINVAL;
    rc = ws_psi_check(m, psi, &s->cpsi, &s->spsi, &s->cW2);
    if (rc != WHEELSET_OK)
        return rc;
    c2 = s->cpsi * s->cpsi;
    s->cth = cos(theta);
    s->sth = sin(theta);
    s->W2 = s->cW2 / c2;
    s->W = sqrt(s->W2);
    s->upsi = s->spsi * s->spsi / (1.0 + s->cpsi);
    s->uth = s->cth > 0.0 ? s->sth * s->sth / (1.0 + s->cth) : 1.0 - s->cth;
    s->Gc2 = ws_gc2(m->l, s->upsi, s->cpsi, s->uth, s->cth);
    s->G = s->Gc2 / c2;
    s->kG = (ws_n_of_u(m->k, ws_kl(m), m->l, s->upsi, s->cpsi) + s->cpsi * s->uth) / c2;
    return WHEELSET_OK;
}

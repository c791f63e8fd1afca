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
    s->G = (s->cth * s->cpsi - m->l) / c2;
    s->kG = m->k - s->G;
    return WHEELSET_OK;
}

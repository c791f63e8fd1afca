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
    if (wheelset_model_check(m) != WHEELSET_OK)
        return WHEELSET_EINVAL;
    return ws_psi_part(m, psi, cpsi, spsi, cW2); /* internal.h */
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
    return ws_state_init_inline(m, psi, theta, s); /* internal.h */
}

/* phase.c - the phase plane of X: domain classification, the apex and
 * base-circle restriction curves and the saddles (sections 3.1.1-3.1.3). */
#include "internal.h"

/*
 * Method: TANGENT from |h tan psi| < 1 (2.3.15); APEX and BASE from the
 * contact points on the axis (ws_contact_chi, (2.3.30)-(2.3.31)):
 * apex chi_l < k, chi_r > -k (|chi| < R/h, (2.2.24), equivalent to (3.1.6));
 * base chi_l > 0 > chi_r ((2.3.13), equivalent to (3.1.8)); REGULAR from D > 0.
 */
int wheelset_domain(const wheelset_model *m, double psi, double theta, unsigned *flags)
{
    ws_state s;
    double chi_l, chi_r;
    unsigned f = WHEELSET_DOMAIN_TANGENT;
    int rc;
    if (!flags)
        return WHEELSET_EINVAL;
    rc = ws_state_init(m, psi, theta, &s);
    if (rc == WHEELSET_EDOMAIN && fabs(psi) < WS_PI_2) {
        *flags = 0u; /* cos psi > 0 but no tangency: classified, not an error */
        return WHEELSET_OK;
    }
    if (rc != WHEELSET_OK)
        return rc;
    ws_contact_chi(m, &s, &chi_l, &chi_r);
    if (chi_l < m->k && chi_r > -m->k)
        f |= WHEELSET_DOMAIN_APEX;
    if (chi_l > 0.0 && chi_r < 0.0)
        f |= WHEELSET_DOMAIN_BASE;
    if (ws_denominator(m, &s) > 0.0)
        f |= WHEELSET_DOMAIN_REGULAR;
    *flags = f;
    return WHEELSET_OK;
}

/* theta(psi) on a restriction curve with cos(theta +- b) = arg:
 * branch +-1 gives +-(b - a) (apex, sign = +1) or +-(a - b) (base, sign = -1),
 * branch +-2 gives +-(a + b), a = arccos(arg), b = arccos(h/(cos psi sqrt(1+h^2))). */
static int ws_restriction(const wheelset_model *m, double psi, int branch, double num,
                          double sign, double *theta)
{
    double cpsi, spsi, cW2, sB, argb, arga, a, b, t;
    int rc;
    if (!theta || (branch != 1 && branch != -1 && branch != 2 && branch != -2))
        return WHEELSET_EINVAL;
    rc = ws_psi_check(m, psi, &cpsi, &spsi, &cW2);
    if (rc != WHEELSET_OK)
        return rc;
    (void)spsi;
    (void)cW2;
    sB = sqrt(1.0 + m->h * m->h);
    argb = m->h / (cpsi * sB);
    arga = m->h * num / (cpsi * cpsi * sB);
    if (!(fabs(arga) <= 1.0) || !(fabs(argb) <= 1.0))
        return WHEELSET_EDOMAIN;
    a = acos(arga);
    b = acos(argb);
    if (branch == 1 || branch == -1)
        t = (double)branch * sign * (b - a);
    else
        t = (branch > 0 ? 1.0 : -1.0) * (a + b);
    *theta = t;
    return WHEELSET_OK;
}

/*
 * Method: (3.1.6) on its boundary is cos psi sqrt(1+h^2) cos(theta +- b) =
 * h (k cos^2 psi + l)/cos psi, hence (3.1.7).  Branch +-1: the curves
 * theta = +-(b - a) that bound the physical band around theta = 0.
 */
int wheelset_apex_curve(const wheelset_model *m, double psi, int branch, double *theta)
{
    double c2;
    if (wheelset_model_check(m) != WHEELSET_OK || !ws_finite(psi))
        return WHEELSET_EINVAL;
    c2 = cos(psi) * cos(psi);
    return ws_restriction(m, psi, branch, m->k * c2 + m->l, 1.0, theta);
}

/* Method: (3.1.8)-(3.1.9) likewise, with k h^2 sin^2 psi + l in place of
 * k cos^2 psi + l; branch +-1 bounds the band |theta| < a - b ~ h (1 - l). */
int wheelset_base_curve(const wheelset_model *m, double psi, int branch, double *theta)
{
    double sp;
    if (wheelset_model_check(m) != WHEELSET_OK || !ws_finite(psi))
        return WHEELSET_EINVAL;
    sp = sin(psi);
    return ws_restriction(m, psi, branch, m->k * m->h * m->h * sp * sp + m->l, -1.0, theta);
}

/*
 * Method: fixed points of Z on theta = 0 solve k = G, i.e.
 * k cos^2 psi - cos psi + l = 0 (3.1.14).  The larger root
 * c = (1 + sqrt(1 - 4kl))/(2k) is always < 1 for a physical model and is a
 * saddle (cos psi > 2l); the smaller one, 2l/(1 + sqrt(1 - 4kl)), is a centre.
 * The saddle is reported when it lies in the tangency domain.
 */
int wheelset_saddles(const wheelset_model *m, double psi[2], int *count)
{
    double disc, c, ps, h2;
    if (wheelset_model_check(m) != WHEELSET_OK || !psi || !count)
        return WHEELSET_EINVAL;
    disc = 1.0 - 4.0 * m->k * m->l;
    h2 = m->h * m->h;
    if (!(disc > 0.0)) {
        *count = 0;
        return WHEELSET_OK;
    }
    c = (1.0 + sqrt(disc)) / (2.0 * m->k);
    if (!(c > 0.0 && c < 1.0 && c > 2.0 * m->l && c * c * (1.0 + h2) > h2)) {
        *count = 0;
        return WHEELSET_OK;
    }
    ps = acos(c);
    {
        /* cos psi_s can be below cos(WS_PI_2) (k ~ 1e31): the rounded psi_s
         * is then not a state of the chart, so there is no saddle to report */
        double cp, sp, cW2;
        if (ws_psi_check(m, ps, &cp, &sp, &cW2) != WHEELSET_OK) {
            *count = 0;
            return WHEELSET_OK;
        }
    }
    psi[0] = -ps;
    psi[1] = ps;
    *count = 2;
    return WHEELSET_OK;
}

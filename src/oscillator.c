/* oscillator.c - the reduced oscillator psi'' + omega2 psi + mu psi^3 +
 * nu psi psi'^2 = 0 (3.3.1): energy, Hamiltonian, Lagrangian, perturbation
 * frequency and solution (section 3.3). */
#include "internal.h"

static int ws_cubic_ok(const wheelset_cubic *c)
{
    return c && ws_finite(c->omega2) && ws_finite(c->mu) && ws_finite(c->nu);
}

/* q(s) = (1 - e^s (1 - s))/s^2 = sum_{n>=2} (n-1)/n! s^(n-2)
 *      = 1/2 + s/3 + s^2/8 + s^3/30 + ...;  the series for |s| <= 1
 * (it converges like 1/n!, 24 terms reach 1e-24), the closed form beyond,
 * where it loses at most a factor 4 (s = -1) to cancellation. */
static double ws_q(double s)
{
    if (fabs(s) <= 1.0) {
        double sum = 0.0, pw = 1.0, fact = 2.0; /* s^(n-2) and n! at n = 2 */
        int n;
        for (n = 2; n <= 26; n++) {
            sum += (double)(n - 1) * pw / fact;
            pw *= s;
            fact *= (double)(n + 1);
        }
        return sum;
    }
    return (1.0 - ws_exp(s) * (1.0 - s)) / (s * s);
}

/*
 * Method: with s = nu psi^2, (3.3.13) is rewritten without the division by
 * nu^2 that cancels catastrophically as nu -> 0:
 *   U = (psi^2/2) (omega2 expm1(s)/s + mu psi^2 q(s)),
 * with expm1(s)/s = 1 at s = 0 and q of ws_q (q(0) = 1/2 gives the Duffing
 * limit (3.3.21) exactly at nu = 0).
 * Special cases: EDOMAIN when U overflows.
 * Accuracy: a few ulp away from cancellation between the two terms (beyond
 * the saddles of mu < 0, where U itself passes through zero).
 */
static int ws_potential(const wheelset_cubic *c, double psi, double *U)
{
    double p2 = psi * psi;
    double s = c->nu * p2;
    double e1, u;
    if (!ws_finite(p2) || s > WS_LOG_DBL_MAX)
        return WHEELSET_EDOMAIN; /* e^s overflows */
    e1 = s == 0.0 ? 1.0 : expm1(s) / s;
    u = 0.5 * p2 * (c->omega2 * e1 + c->mu * p2 * ws_q(s));
    if (!ws_finite(u))
        return WHEELSET_EDOMAIN;
    *U = u;
    return WHEELSET_OK;
}

/* e^(sign * nu psi^2), EDOMAIN on overflow (checked before exp is called,
 * so that libm never sets errno). */
static int ws_weight(const wheelset_cubic *c, double psi, double sign, double *w)
{
    double x = sign * c->nu * psi * psi;
    if (!(x <= WS_LOG_DBL_MAX))
        return WHEELSET_EDOMAIN;
    *w = ws_exp(x);
    return WHEELSET_OK;
}

int wheelset_potential(const wheelset_cubic *c, double psi, double *U)
{
    if (!ws_cubic_ok(c) || !ws_finite(psi) || !U)
        return WHEELSET_EINVAL;
    return ws_potential(c, psi, U);
}

/* Method: T = (1/2) psidot^2 e^(nu psi^2) (3.3.14). */
int wheelset_kinetic(const wheelset_cubic *c, double psi, double psidot, double *T)
{
    double w, t;
    if (!ws_cubic_ok(c) || !ws_finite(psi) || !ws_finite(psidot) || !T)
        return WHEELSET_EINVAL;
    if (ws_weight(c, psi, 1.0, &w) != WHEELSET_OK)
        return WHEELSET_EDOMAIN;
    t = 0.5 * psidot * psidot * w;
    if (!ws_finite(t))
        return WHEELSET_EDOMAIN;
    *T = t;
    return WHEELSET_OK;
}

/* T and U of one state, the common part of E and L. */
static int ws_T_U(const wheelset_cubic *c, double psi, double psidot, double *T, double *U)
{
    int rc = wheelset_kinetic(c, psi, psidot, T);
    if (rc != WHEELSET_OK)
        return rc;
    return ws_potential(c, psi, U);
}

/* Method: E = T + U (3.3.16), (3.3.18). */
int wheelset_energy(const wheelset_cubic *c, double psi, double psidot, double *E)
{
    double T, U;
    int rc;
    if (!E)
        return WHEELSET_EINVAL;
    rc = ws_T_U(c, psi, psidot, &T, &U);
    if (rc != WHEELSET_OK)
        return rc;
    if (!ws_finite(T + U))
        return WHEELSET_EDOMAIN;
    *E = T + U;
    return WHEELSET_OK;
}

/* Method: L = T - U ((3.3.70) corrected, (3.3.73)). */
int wheelset_lagrangian(const wheelset_cubic *c, double psi, double psidot, double *L)
{
    double T, U;
    int rc;
    if (!L)
        return WHEELSET_EINVAL;
    rc = ws_T_U(c, psi, psidot, &T, &U);
    if (rc != WHEELSET_OK)
        return rc;
    if (!ws_finite(T - U))
        return WHEELSET_EDOMAIN;
    *L = T - U;
    return WHEELSET_OK;
}

/* Method: p = psidot e^(nu psi^2) (3.3.63). */
int wheelset_momentum(const wheelset_cubic *c, double psi, double psidot, double *p)
{
    double w, v;
    if (!ws_cubic_ok(c) || !ws_finite(psi) || !ws_finite(psidot) || !p)
        return WHEELSET_EINVAL;
    if (ws_weight(c, psi, 1.0, &w) != WHEELSET_OK)
        return WHEELSET_EDOMAIN;
    v = psidot * w;
    if (!ws_finite(v))
        return WHEELSET_EDOMAIN;
    *p = v;
    return WHEELSET_OK;
}

/* Method: H = (1/2) p^2 e^(-nu psi^2) + U(psi), (3.3.66)-(3.3.67) with the
 * misprinted factor 1/2 in the last term removed. */
int wheelset_hamiltonian(const wheelset_cubic *c, double psi, double p, double *H)
{
    double w, U, v;
    if (!ws_cubic_ok(c) || !ws_finite(psi) || !ws_finite(p) || !H)
        return WHEELSET_EINVAL;
    if (ws_weight(c, psi, -1.0, &w) != WHEELSET_OK || ws_potential(c, psi, &U) != WHEELSET_OK)
        return WHEELSET_EDOMAIN;
    v = 0.5 * p * p * w + U;
    if (!ws_finite(v))
        return WHEELSET_EDOMAIN;
    *H = v;
    return WHEELSET_OK;
}

/* Method: (3.3.68): psidot = p e^(-s), pdot = nu psi p^2 e^(-s) - (omega2 psi +
 * mu psi^3) e^(s), s = nu psi^2. */
int wheelset_hamilton_eqs(const wheelset_cubic *c, double psi, double p, double out[2])
{
    double em, ep, d0, d1;
    if (!ws_cubic_ok(c) || !ws_finite(psi) || !ws_finite(p) || !out)
        return WHEELSET_EINVAL;
    if (ws_weight(c, psi, -1.0, &em) != WHEELSET_OK || ws_weight(c, psi, 1.0, &ep) != WHEELSET_OK)
        return WHEELSET_EDOMAIN;
    d0 = p * em;
    d1 = c->nu * psi * p * p * em - (c->omega2 + c->mu * psi * psi) * psi * ep;
    if (!ws_finite(d0) || !ws_finite(d1))
        return WHEELSET_EDOMAIN;
    out[0] = d0;
    out[1] = d1;
    return WHEELSET_OK;
}

/* beta^2 = omega2 + A^2 (3 mu + nu omega2)/4 (3.3.104). */
static int ws_beta(const wheelset_cubic *c, double A, double *beta)
{
    double b2;
    if (!ws_cubic_ok(c) || !ws_finite(A))
        return WHEELSET_EINVAL;
    if (!(c->omega2 > 0.0))
        return WHEELSET_EDOMAIN;
    b2 = c->omega2 + 0.25 * A * A * (3.0 * c->mu + c->nu * c->omega2);
    if (!(b2 >= 0.0) || !ws_finite(b2))
        return WHEELSET_EDOMAIN;
    *beta = sqrt(b2);
    return WHEELSET_OK;
}

/* Method: (3.3.105), beta = sqrt(beta^2) of (3.3.104).
 * Special cases: EDOMAIN for omega2 <= 0 or a negative radicand (amplitudes
 * beyond the validity of the first-order expansion). */
int wheelset_beta(const wheelset_cubic *c, double A, double *beta)
{
    double b;
    int rc;
    if (!beta)
        return WHEELSET_EINVAL;
    rc = ws_beta(c, A, &b);
    if (rc != WHEELSET_OK)
        return rc;
    *beta = b;
    return WHEELSET_OK;
}

/* Method: (3.3.106), psi = A cos(beta t) + A^3 (mu - nu omega2)/(32 beta^2)
 * (cos 3 beta t - cos beta t); EDOMAIN when beta = 0. */
int wheelset_approx_psi(const wheelset_cubic *c, double A, double t, double *psi)
{
    double b, cb, v;
    int rc;
    if (!psi || !ws_finite(t))
        return WHEELSET_EINVAL;
    rc = ws_beta(c, A, &b);
    if (rc != WHEELSET_OK)
        return rc;
    if (!(b > 0.0))
        return WHEELSET_EDOMAIN;
    cb = cos(b * t);
    v = A * cb + A * A * A * (c->mu - c->nu * c->omega2) / (32.0 * b * b) * (cos(3.0 * b * t) - cb);
    if (!ws_finite(v))
        return WHEELSET_EDOMAIN;
    *psi = v;
    return WHEELSET_OK;
}

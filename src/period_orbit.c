/* period_orbit.c - the orbit through (A, 0) on the first integral
 * (src/invariant.c): its turning point and closure (ws_orbit_setup),
 * 1 - cos theta at a point in closed form, where the closed form cancels
 * as an integral of positive terms in P (ws_orbit_F_tangency,
 * ws_orbit_F_turning), else in double-double (ws_orbit_beta_dd) or as an
 * integral of positive terms in log P (ws_orbit_F_integral), the period
 * integrand and the apex and
 * base-circle margins at a point (ws_orbit_point), and those margins in
 * double-double where they are within rounding of zero (ws_margins_dd).
 * Uses internal.h (the state's trigonometry), ddouble.h. */
#include "internal.h"
#include "ddouble.h"
#include "dual.h"
#include "period_impl.h"

/* Up to this cancellation factor the bracket is formed in double-double
 * (ws_orbit_beta_dd: error ~1e-31 of it, 1e-17 here); beyond, the
 * integral form (ws_orbit_F_integral). */
#define WS_BETA_DD_COND 1e14
/* ... and only where the integral's Gauss-Legendre rule has more nodes than
 * this (ws_orbit_beta_dd costs about as much as 40 of them). */
#define WS_BETA_DD_NODES 40

/* A margin below this fraction of its terms is recomputed in double-double
 * (ws_margins_dd): the double margin's error is below ~1e-14 of them
 * (1 - cos theta within WS_BETA_COND ulp).  The terms: k - Delta (a sum of
 * positive terms) and Sigma for the apex margin; for the base margin Sigma
 * and those of Delta, cos^2 psi G/P^2 and k h^2 sin^2 psi/P^2 (or k and
 * k - Delta near tangency), not Delta itself, which they can cancel to far
 * below them (a double Delta - Sigma of -1.3e-16 for a true +2.1e-16, with
 * Delta ~ 1e-5 from terms ~1, at h = 310). */
#define WS_MARGIN_DD 5e-13

/* Gauss-Legendre 4, 8 and 16 on [-1, 1]: nonnegative nodes and their weights
 * (30-digit mpmath, Legendre roots by Newton). */
static const double ws_x4[2] = { 0.86113631159405258, 0.33998104358485626 };

static const double ws_w4[2] = { 0.34785484513745386, 0.65214515486254614 };

static const double ws_x8[4] = { 0.96028985649753623, 0.79666647741362674, 0.52553240991632899,
                                 0.1834346424956498 };

static const double ws_w8[4] = { 0.10122853629037626, 0.22238103445337447, 0.31370664587788729,
                                 0.36268378337836198 };

static const double ws_x16[8] = { 0.98940093499164993, 0.94457502307323258, 0.86563120238783174,
                                  0.75540440835500303, 0.61787624440264375, 0.45801677765722739,
                                  0.28160355077925891, 0.09501250983763744 };

static const double ws_w16[8] = { 0.027152459411754095, 0.062253523938647893, 0.095158511682492785,
                                  0.12462897125553387,  0.14959598881657673,  0.16915651939500254,
                                  0.18260341504492359,  0.1894506104550685 };

/* 1/(2n + 1), n = 1..10, correctly rounded (the quotients themselves:
 * 1.0/(double)(2n + 1) rounds to these). */
static const double ws_inv_odd[10] = {
    1.0 / 3.0, 1.0 / 5.0, 1.0 / 7.0, 1.0 / 9.0, 1.0 / 11.0,
    1.0 / 13.0, 1.0 / 15.0, 1.0 / 17.0, 1.0 / 19.0, 1.0 / 21.0,
};

/* q - atan q, without cancellation for small |q|: for |q| < 1/8 the
 * series q^3 (1/3 - z/5 + z^2/7 - ... - z^9/21), z = q^2 < 1/64 (10 terms
 * reach 2^-120 relative), summed by Estrin's scheme (pairs c_2j - c_2j+1 z,
 * then z^2, z^4, z^8), whose chain of dependent operations is 4 deep
 * instead of Horner's 10 (measured once against 200-bit mpmath on 200,000
 * q: within 4.5 ulp of q - atan q, Horner's within 3.5).  Only the terms
 * above 2^-64 of the first are summed: all 10 for |q| >= 2^-8, 4 below
 * (z^4 < 2^-64), 2 below 2^-27 (z^2 < 2^-108), so that no power of z
 * underflows where q^3 does not (a subnormal operand or result costs a
 * hundred cycles on x86). */
WS_ALWAYS_INLINE double ws_q_minus_atan(double q)
{
    double aq = fabs(q), z, z2, z4, s;
    if (aq >= 0.125)
        return q - atan(q);
    z = q * q;
    if (aq >= 0x1p-8) {
        z2 = z * z;
        z4 = z2 * z2;
        s = ((ws_inv_odd[0] - ws_inv_odd[1] * z) + (ws_inv_odd[2] - ws_inv_odd[3] * z) * z2)
            + ((ws_inv_odd[4] - ws_inv_odd[5] * z) + (ws_inv_odd[6] - ws_inv_odd[7] * z) * z2) * z4
            + (ws_inv_odd[8] - ws_inv_odd[9] * z) * (z4 * z4);
    } else if (aq >= 0x1p-27) {
        s = (ws_inv_odd[0] - ws_inv_odd[1] * z) + (ws_inv_odd[2] - ws_inv_odd[3] * z) * (z * z);
    } else {
        s = ws_inv_odd[0] - ws_inv_odd[1] * z;
    }
    return q * z * s;
}

/* n(cos A) in double-double, rounded: the sign that decides closure within
 * a few ulp of the saddle (sin A and 1 - cos A by ws_dd_sin_omc, k - 1 + l
 * exactly). */
static double ws_n_dd(const ws_orbit *o)
{
    ws_dd s, u, n;
    ws_dd_sin_omc(o->A, &s, &u);
    if (u.hi <= 0.5) {
        ws_dd e = ws_dd_add(ws_two_sum(o->k, -1.0), ws_dd_make(o->l, 0.0));
        n = ws_dd_add(e, ws_dd_mul(u, ws_dd_add(ws_two_sum(1.0, -2.0 * o->k), ws_dd_mul_d(u, o->k))));
    } else {
        ws_dd c = ws_dd_sub(ws_dd_make(1.0, 0.0), u);
        n = ws_dd_add(ws_dd_mul(ws_dd_sub(ws_dd_mul_d(c, o->k), ws_dd_make(1.0, 0.0)), c),
                      ws_dd_make(o->l, 0.0));
    }
    return n.hi + n.lo;
}

/*
 * The orbit's turning point and closure.  EDOMAIN unless the level set
 * through (A, 0) is a closed curve around the origin inside the tangency
 * domain: P(A)^2 > 0 and n(c) = k c^2 - c + l > 0 for c in [cos A, 1], so
 * that 1 - cos theta = W(psi) int_{cos A}^{cos psi} h^2 n(c)/(c P(c)^3) dc
 * (the linear ODE d cos(theta)/d psi = Z2 solved with the integrating factor
 * 1/W) is positive for psi in [0, A).  n is convex with n(1) = k - 1 + l > 0
 * and its vertex at c* = 1/(2k), so n > 0 on [cos A, 1] iff n(cos A) > 0 and
 * (c* <= cos A, c* >= 1 or n(c*) = l - 1/(4k) > 0): the orbit stays inside
 * the separatrix through the saddles (psi_3,4, 0), where n(cos psi) = 0.
 */
int ws_orbit_setup(const wheelset_model *m, double A, ws_orbit *o, ws_orbit_dd *dd)
{
    double ahs;
    dd->ready = 0;
    dd->logs = 0;
    dd->c0s = 0;
    dd->eAs = 0;
    o->dd = dd;
    o->sens = NULL;
    o->P2A = o->nA = 0.0; /* until computed: ws_orbit_physical reads them on EDOMAIN */
    if (!(A > 0.0) || !(A < WS_PI_2))
        return WHEELSET_EDOMAIN;
    o->h = m->h;
    o->h2 = m->h * m->h;
    o->B = 1.0 + o->h2;
    o->k = m->k;
    o->l = m->l;
    o->kl = ws_kl(m);
    o->A = A;
    /* cos A, sin A and P(A)^2 = cos^2 A - h^2 sin^2 A > 0 (tangency) as
     * for every state of the chart */
    if (ws_psi_part(m, A, &o->cA, &o->sA, &o->P2A) != WHEELSET_OK)
        return WHEELSET_EDOMAIN;
    o->uA = ws_one_minus_cos(o->sA, o->cA);
    ahs = o->h * o->sA;
    o->tangent = o->cA - ahs < 1e-3 * o->cA;
    if (o->tangent) {
        /* near tangency cos A - h sin A cancels: the rounding of cos A and
         * sin A would be amplified, and the period depends on log W(A) */
        ws_dd s, u, c;
        ws_dd_sin_omc(A, &s, &u);
        c = ws_dd_sub(ws_dd_make(1.0, 0.0), u);
        s = ws_dd_mul_d(s, o->h);
        o->P2A = ws_dd_mul(ws_dd_sub(c, s), ws_dd_add(c, s)).hi;
    }
    if (!(o->P2A > 0.0))
        return WHEELSET_EDOMAIN;
    o->PA = sqrt(o->P2A);
    o->WA = o->PA / o->cA;
    o->sA2 = o->sA * o->sA;
    o->cAWA = o->cA * o->WA;
    o->cA2WA = o->cA * o->cA * o->WA;
    o->ih = 1.0 / o->h;
    o->nA = ws_n_of_u(o->k, o->kl, o->l, o->uA, o->cA);
    /* near the saddle n(cos A) is a difference of terms up to 1/rho times
     * larger (rho = n(cos A)/(k - 1 + l)); the double value then carries a
     * relative error ~1e-16/rho, and every node's n(cos psi) inherits it
     * (ws_orbit_n): below 1e-3 of the terms it is formed in double-double */
    if (fabs(o->nA) <= WS_N_DD * ws_orbit_n_terms(o))
        o->nA = ws_n_dd(o);
    if (!(o->nA > 0.0))
        return WHEELSET_EDOMAIN;
    if (!(2.0 * o->k * o->cA >= 1.0) && !(2.0 * o->k <= 1.0) && !(4.0 * o->k * o->l > 1.0))
        return WHEELSET_EDOMAIN;
    o->apex = m->l != 0.0;
    return WHEELSET_OK;
}

/* n(c) at c = 1 - u, with c - cos A = cc >= 0 given directly: from n(cos A)
 * when k (c + cos A) - 1 >= 0 (two positive terms near the saddle), else
 * from k - 1 + l (ws_n_of_u). */
WS_ALWAYS_INLINE double ws_orbit_n(const ws_orbit *o, double u, double cc)
{
    double w = o->k * ((1.0 - u) + o->cA) - 1.0;
    return w >= 0.0 ? o->nA + cc * w : ws_n_of_u(o->k, o->kl, o->l, u, 1.0 - u);
}

/* The Gauss-Legendre rule of ws_orbit_F_integral for the interval
 * [log P(A), log P(A) + L] in s = log P (see there): GL4 when L <= 0.01,
 * GL16 when L <= 1.2 d, else m panels of GL8 of length at most 0.4 d (at
 * most 64), d the distance of the interval from the nearest singularity
 * log h + i pi/2.  The partials' integral (period_sens.c) uses the same
 * rule. */
void ws_orbit_gl_panels(const ws_orbit *o, double L, ws_gl_rule *r)
{
    if (L <= 0.01) {
        r->m = 1;
        r->npt = 2;
        r->x = ws_x4;
        r->wt = ws_w4;
    } else {
        /* the nearest singularity, s = log h + i pi/2, seen from [log P(A),
         * log P(A) + L]: panels up to 0.4 times that distance */
        ws_orbit_dd *d = o->dd;
        double lo, hi, dre = 0.0, dist;
        if (!d->logs) { /* on first use: most orbits never need them */
            d->logPA = log(o->PA);
            d->logh = log(o->h);
            d->logs = 1;
        }
        lo = d->logPA;
        hi = d->logPA + L;
        if (d->logh > hi)
            dre = d->logh - hi;
        else if (d->logh < lo)
            dre = lo - d->logh;
        dist = sqrt(dre * dre + 0.25 * WS_PI * WS_PI);
        if (L <= 1.2 * dist) {
            r->m = 1; /* GL16, half-length/distance <= 0.6: error below 1e-17 */
            r->npt = 8;
            r->x = ws_x16;
            r->wt = ws_w16;
        } else {
            r->m = (int)ceil(L / (0.4 * dist));
            if (r->m > 64)
                r->m = 64; /* L > 40: P(A) < 4e-18, within an ulp of tangency */
            r->npt = 4;
            r->x = ws_x8;
            r->wt = ws_w8;
        }
    }
}

/* The offsets of the panels' Gauss-Legendre nodes in s for panels of
 * length pw: g[i] = expm1 of node i's offset in its panel (from its near
 * end), gm[i] the same from the far end (the mirror node's), and
 * E[j] = e^(j pw), M[j] = e^(j pw) - 1, so that
 * expm1(j pw + t) = M[j] + E[j] expm1(t), two positive terms. */
void ws_gl_offsets(const ws_gl_rule *rule, double pw, double g[16], double gm[16], double E[64],
                   double M[64])
{
    const int m = rule->m, npt = rule->npt;
    const double *x = rule->x;
    int i, j;
    for (i = 0; i < 2 * npt; i++) {
        double xi = i < npt ? -x[i] : x[i - npt];
        g[i] = expm1(0.5 * pw * (1.0 + xi));
    }
    for (i = 0; i < 2 * npt; i++)
        gm[i] = g[i < npt ? i + npt : i - npt];
    E[0] = 1.0;
    M[0] = 0.0;
    if (m > 1) {
        double step = expm1(pw);
        for (j = 1; j < m; j++) {
            M[j] = M[j - 1] + E[j - 1] * step;
            E[j] = 1.0 + M[j];
        }
    }
}

/*
 * 1 - cos theta on the orbit at psi from the linear ODE d cos(theta)/d psi
 * = Z2 integrated with the factor 1/W:
 *   1 - cos theta = W(psi) h^2 int_{cos A}^{cos psi} n(c)/(c P(c)^3) dc,
 * P(c)^2 = (1 + h^2) c^2 - h^2, written in s = log P (c dc = P dP/B):
 *   = W(psi) h^2 int_{log P(A)}^{log P(psi)} n(c)/((P^2 + h^2) P) ds,
 * whose integrand is analytic in the strip |Im s| < pi/2 (its only
 * singularities are P^2 = -h^2), however close P(A) comes to 0 (tangency).
 * Gauss-Legendre: GL4 when the length L = log(P(psi)/P(A)) <= 0.01, GL16
 * when L <= 1.2 d, else GL8 on panels of length at most 0.4 d, where d is
 * the distance of the interval from the nearest singularity log h + i pi/2
 * (d >= pi/2; half-length/distance <= 0.6 resp. 0.2: errors ~1e-18 resp.
 * 1e-16 of the integrand),
 * at most 64 panels (512 nodes; enough for L <= 40, P(A) >= 4e-18).  The
 * offsets take at most 16 expm1 per call, not per node.  Every node value is a
 * product of positive factors and n (from ws_orbit_n), with the differences
 * formed directly: P - P(A) = P(A) expm1(s - log P(A)), P(psi) - P =
 * P expm1(log P(psi) - s), c - cos A = (P^2 - P(A)^2)/(B (c + cos A)),
 * 1 - c = (1 - cos psi) + (P(psi)^2 - P^2)/(B (cos psi + c)).  dPp =
 * P(psi) - P(A), up = 1 - cos psi, L and its rule (ws_orbit_gl_panels) are given.
 */
WS_NOINLINE double ws_orbit_F_integral(const ws_orbit *o, double W, double cp, double up, double dPp,
                                  double L, const ws_gl_rule *rule)
{
    double Pp = o->PA + dPp, pw, sum = 0.0, g[16], gm[16], E[64], M[64];
    double invB = 1.0 / o->B;
    const int m = rule->m, npt = rule->npt;
    const double *wt = rule->wt;
    int j, i;
    pw = L / (double)m; /* panel length in s */
    ws_gl_offsets(rule, pw, g, gm, E, M);
    for (j = 0; j < m; j++) {
        for (i = 0; i < 2 * npt; i++) {
            double dA = o->PA * (M[j] + E[j] * g[i]);                 /* P - P(A) */
            double P = o->PA + dA;
            double dp = P * (M[m - 1 - j] + E[m - 1 - j] * gm[i]);    /* P(psi) - P */
            double Q = P * P + o->h2; /* B c^2 */
            double c = sqrt(Q * invB);
            double d1 = c + o->cA, d2 = cp + c, d3 = Q * P;
            double r = 1.0 / (d1 * d2 * d3); /* one division for three */
            double cc = dA * (P + o->PA) * invB * (r * d2 * d3); /* c - cos A */
            double u = up + dp * (Pp + P) * invB * (r * d1 * d3); /* 1 - c */
            sum += wt[i < npt ? i : i - npt] * ws_orbit_n(o, u, cc) * (r * d1 * d2);
        }
    }
    return W * o->h2 * (0.5 * pw) * sum;
}

/* The Gauss-Legendre rule (nodes x, weights wt, npt of each sign) for an
 * integrand analytic inside the ellipse rho (the sum of its semi-axes over
 * the half-length) about the interval: GL16 from rho = 3.6 (rho^-32 below
 * 2e-18), GL8 from 30, GL4 from 1000; 0 below 3.6.  The error is about
 * C rho^-2n, and C grows with the order of the pole: at rho^-2n = 1e-17
 * (GL8 from 11, GL4 from 150) GL4 was 1.4e-14 off next to the fourth-order
 * pole of ws_orbit_F_turning at P = 0 (h << P); from 30 and 1000 the
 * largest errors on tests/reference/orbit_F_ref.h are those of GL16 alone
 * (1.4e-15, tests/test_period_forms.c). */
static int ws_gl_for_rho(double rho, const double **x, const double **wt)
{
    if (rho >= 1000.0) {
        *x = ws_x4;
        *wt = ws_w4;
        return 2;
    }
    if (rho >= 30.0) {
        *x = ws_x8;
        *wt = ws_w8;
        return 4;
    }
    if (rho >= 3.6) {
        *x = ws_x16;
        *wt = ws_w16;
        return 8;
    }
    return 0;
}

/* rho of the ellipse about an interval of half-length hw that stays closer
 * to it than d (its semi-minor axis d/hw: the ellipse lies within that
 * distance of the interval). */
static double ws_rho_of_distance(double d, double hw)
{
    double b = d / hw;
    return b + sqrt(b * b + 1.0);
}

/*
 * 1 - cos theta at the orbit point from the tangency limit c0 =
 * h/sqrt(1 + h^2) (where P = 0), with no cancellation where the bracket of
 * the closed form cancels because the orbit runs close to tangency: with
 * n(c) = n(c0) + (P^2/B)(k - 1/(c + c0)) (c^2 - c0^2 = P^2/B) in
 *   1 - cos theta = W(psi) h^2 int_{P(A)}^{P(psi)} n(c) dP/((P^2 + h^2) P^2)
 * (c dc = P dP/B), the first part has the closed form
 *   n(c0) (q h/(P P(A)) + (q - atan q)/h),  q = h (P - P(A))/(h^2 + P P(A)),
 * (int dP/((P^2 + h^2) P^2) = (1/h^2)(1/P(A) - 1/P) - atan q/h^3), and the
 * second is an integral of positive terms, analytic but for poles at
 * P = +-i h:
 *   (h^2/B) int (e2 s + k P^2/B)/(s^2 (P^2 + h^2)) dP,
 * s = c + c0, e2 = 2 k c0 - 1 >= 0 (k (c + c0) - 1 = e2 + k P^2/(B s)),
 * summed by Gauss-Legendre on the whole interval, the rule from the
 * distance sqrt(P(A)^2 + h^2) of the poles from it (ws_gl_for_rho).
 * Returns 1 with *F set, or 0 (nothing set) where it does not apply:
 * e2 < 0, no rule (poles too close to the interval), or n(c0) < 0 with its
 * term more than half the other (then they would cancel).  Pp = P(psi), dPp = P(psi) - P(A),
 * q as above, W = W(psi).  Relative error a few ulp (positive terms).
 */
WS_NOINLINE_SHARED int ws_orbit_F_tangency(const ws_orbit *o, double W, double Pp, double dPp, double q,
                                    double *F)
{
    ws_orbit_dd *d = o->dd;
    double hw = 0.5 * dPp, mid, sum = 0.0, t1, t2, invB;
    const double *x, *wt;
    int npt, i;
    if (d->c0s == 0) {
        ws_dd h2 = ws_two_prod(o->h, o->h), B = ws_dd_add(ws_dd_make(1.0, 0.0), h2);
        ws_dd c0 = ws_dd_div(ws_dd_make(o->h, 0.0), ws_dd_sqrt(B)), c02 = ws_dd_div(h2, B);
        ws_dd n0 = ws_dd_add(ws_dd_sub(ws_dd_mul_d(c02, o->k), c0), ws_dd_make(o->l, 0.0));
        ws_dd e2 = ws_dd_sub(ws_dd_mul_d(c0, 2.0 * o->k), ws_dd_make(1.0, 0.0));
        d->c0 = c0.hi + c0.lo;
        d->n0 = n0.hi + n0.lo;
        d->e2 = e2.hi + e2.lo;
        d->c0s = d->e2 >= 0.0 ? 1 : 2;
    }
    if (d->c0s != 1)
        return 0;
    npt = hw > 0.0 ? ws_gl_for_rho(ws_rho_of_distance(sqrt(o->P2A + o->h2), hw), &x, &wt) : 0;
    if (npt == 0)
        return 0;
    mid = o->PA + hw;
    invB = 1.0 / o->B;
    for (i = 0; i < 2 * npt; i++) {
        double P = i < npt ? mid - hw * x[i] : mid + hw * x[i - npt];
        double Q = P * P + o->h2;
        double s = sqrt(Q * invB) + d->c0;
        sum += wt[i < npt ? i : i - npt] * (d->e2 * s + o->k * P * P * invB) / (s * s * Q);
    }
    t2 = o->h2 * invB * hw * sum;
    t1 = d->n0 * (q * o->h / (Pp * o->PA) + ws_q_minus_atan(q) * o->ih);
    if (t1 < 0.0 && -t1 > 0.5 * t2)
        return 0;
    *F = W * (t1 + t2);
    return 1;
}

/*
 * 1 - cos theta at the orbit point as the integral of positive terms in P
 * itself, with n(c) expanded about the turning point:
 *   W(psi) h^2 int_{P(A)}^{P(psi)} n(c) dP/((P^2 + h^2) P^2),
 * n(c) = n(cos A) + (c - cos A)(k (c + cos A) - 1), c - cos A =
 * (P - P(A))(P + P(A))/(B (c + cos A)), k (c + cos A) - 1 =
 * eA + k (c - cos A) with eA = 2 k cos A - 1 (once per orbit, from
 * double-double below 1/2), all terms positive when eA >= 0; the
 * integrand's poles are P = 0 (double) and P = +-i h (with the branch
 * points of c), so the rule follows from the
 * real-axis ellipse through 0, rho = (mid + sqrt(P(A) P))/hw, and the
 * distance sqrt(P(A)^2 + h^2) of +-i h.  No expm1 per call as in
 * ws_orbit_F_integral (in s = log P, which near tangency, P(A) -> 0,
 * it needs; this form then does not apply).  Returns 1 with *F set, or 0:
 * eA < 0, no double-double turning point (ws_orbit_dd_ready) or no rule
 * (ws_gl_for_rho).
 */
WS_NOINLINE_SHARED int ws_orbit_F_turning(const ws_orbit *o, double W, double Pp, double dPp, double *F)
{
    ws_orbit_dd *d = o->dd;
    double hw = 0.5 * dPp, mid = o->PA + hw, rho0, rhoh, sum = 0.0, invB = 1.0 / o->B;
    const double *x, *wt;
    int npt, i;
    if (d->eAs == 2 || !(hw > 0.0))
        return 0;
    rho0 = (mid + sqrt(o->PA * Pp)) / hw;
    rhoh = ws_rho_of_distance(sqrt(o->P2A + o->h2), hw);
    npt = ws_gl_for_rho(rho0 < rhoh ? rho0 : rhoh, &x, &wt);
    if (npt == 0)
        return 0;
    if (d->eAs == 0) { /* in double where that is within an ulp or two */
        double e = 2.0 * o->k * o->cA - 1.0;
        if (!(e >= 0.5)) {
            ws_dd ed;
            if (e < -1e-3 || !ws_orbit_dd_ready(o)) {
                d->eAs = 2;
                return 0;
            }
            ed = ws_dd_sub(ws_dd_mul_d(d->cA, 2.0 * o->k), ws_dd_make(1.0, 0.0));
            e = ed.hi + ed.lo;
        }
        d->eA = e;
        d->eAs = e >= 0.0 ? 1 : 2;
        if (d->eAs != 1)
            return 0;
    }
    for (i = 0; i < 2 * npt; i++) {
        double dA = hw * (i < npt ? 1.0 - x[i] : 1.0 + x[i - npt]); /* P - P(A) */
        double P = o->PA + dA;
        double Q = P * P + o->h2;
        double sc = sqrt(Q * invB) + o->cA; /* c + cos A */
        double cc = dA * (P + o->PA) * invB; /* (c - cos A)(c + cos A) */
        /* n(c) (c + cos A)^2 = n(cos A) sc^2 + cc (eA sc + k cc), with
         * k (c + cos A) - 1 = eA + k (c - cos A) */
        sum += wt[i < npt ? i : i - npt] * (o->nA * sc * sc + cc * (d->eA * sc + o->k * cc))
               / (sc * sc * Q * P * P);
    }
    *F = W * o->h2 * hw * sum;
    return 1;
}

/* The turning-point values in double-double (o->dd), computed on first
 * use: 0 when P(A)^2 is not positive there (then nothing is cached). */
int ws_orbit_dd_ready(const ws_orbit *o)
{
    ws_orbit_dd *d = o->dd;
    ws_dd one = ws_dd_make(1.0, 0.0), s, c;
    if (d->ready)
        return 1;
    ws_dd_sin_omc(o->A, &s, &c);
    d->h2 = ws_two_prod(o->h, o->h);
    d->B = ws_dd_add(one, d->h2);
    d->e = ws_dd_add(ws_two_sum(o->k, -1.0), ws_dd_make(o->l, 0.0));
    d->sA = s;
    d->uA = c;
    d->cA = ws_dd_sub(one, d->uA);
    d->sA2 = ws_dd_mul(d->sA, d->sA);
    d->PA2 = ws_dd_sub(ws_dd_mul(d->cA, d->cA), ws_dd_mul(d->h2, d->sA2));
    if (!(d->PA2.hi > 0.0))
        return 0;
    d->PA = ws_dd_sqrt(d->PA2);
    d->WA = ws_dd_div(d->PA, d->cA);
    d->cAWA = ws_dd_mul(d->cA, d->WA);
    d->cA2WA = ws_dd_mul(d->cA, d->cAWA);
    d->ready = 1;
    return 1;
}

/*
 * The bracket beta = (k - 1 + l) a + l (b - a) + (a - c) of ws_orbit_point in
 * double-double, from the point's sin psi, cos psi, 1 - cos psi, P,
 * Sp = P + P(A) and PP = P P(A): the formulas of ws_orbit_point with
 * W = P/cos psi substituted, a = P/(cos psi Sp PP),
 * b - a = a B (sin^2 psi P(A)^2 + sin^2 A)/((1 + PP)(h^2 + PP)),
 * a - c = -(P (1 - cos A) + cos A W(A) (1 - cos psi))
 *         /(cos psi cos^2 A W(A) Sp (P + cos psi W(A))),
 * so no W and no division by cos psi alone (cos A W(A), cos^2 A W(A) from
 * ws_orbit_dd_ready); shared by ws_orbit_beta_dd and ws_margins_dd.
 */
static ws_dd ws_orbit_bracket_dd(const ws_orbit *o, ws_dd sp, ws_dd cp, ws_dd up, ws_dd P, ws_dd Sp,
                                 ws_dd PP)
{
    const ws_orbit_dd *d = o->dd;
    ws_dd one = ws_dd_make(1.0, 0.0), a, bma, amc;
    a = ws_dd_div(P, ws_dd_mul(ws_dd_mul(cp, Sp), PP));
    bma = ws_dd_div(ws_dd_mul(a, ws_dd_mul(d->B, ws_dd_add_sloppy(ws_dd_mul(ws_dd_mul(sp, sp), d->PA2), d->sA2))),
                    ws_dd_mul(ws_dd_add_sloppy(one, PP), ws_dd_add_sloppy(d->h2, PP)));
    amc = ws_dd_neg(ws_dd_div(ws_dd_add_sloppy(ws_dd_mul(P, d->uA), ws_dd_mul(d->cAWA, up)),
                              ws_dd_mul(ws_dd_mul(cp, d->cA2WA),
                                        ws_dd_mul(Sp, ws_dd_add_sloppy(P, ws_dd_mul(cp, d->WA))))));
    return ws_dd_add(ws_dd_add(ws_dd_mul(d->e, a), ws_dd_mul_d(bma, o->l)), amc);
}

/*
 * The bracket beta of ws_orbit_point in double-double, at the orbit point
 * psi = A - 2x (x >= 0 a double, so psi is exact as a double-double): its
 * terms cancel to beta by the factor R = (terms)/beta, which double
 * precision resolves only to R ulp.  The terms are sensitive to any
 * inconsistency between cos psi and sigma = sin^2 A - sin^2 psi (a relative
 * change of cos psi alone by 1e-16 moves beta by up to 1e-16 R), so every
 * quantity of psi comes from the same exact node: sin 2x and 1 - cos 2x by
 * ws_dd_sin_omc_tab, then sin psi = sin A cos 2x - cos A sin 2x,
 * 1 - cos psi = (1 - cos A) + cos A (1 - cos 2x) - sin A sin 2x,
 * sigma = sin 2x sin(A + psi), P^2 = P(A)^2 + (1 + h^2) sigma; beta is
 * insensitive (condition ~1) to the rounding of P(A) itself.  Relative
 * error about 1e-31 R.  Requires ws_orbit_dd_ready.
 */
WS_NOINLINE double ws_orbit_beta_dd(const ws_orbit *o, double x)
{
    const ws_orbit_dd *d = o->dd;
    ws_dd one = ws_dd_make(1.0, 0.0), s2x, u2x, c2x, sp, cp, up, sig, P2, P, Sp, PP;
    ws_dd_sin_omc_tab(2.0 * x, &s2x, &u2x);
    c2x = ws_dd_sub(one, u2x);
    sp = ws_dd_sub(ws_dd_mul(d->sA, c2x), ws_dd_mul(d->cA, s2x));
    cp = ws_dd_add_sloppy(ws_dd_mul(d->cA, c2x), ws_dd_mul(d->sA, s2x));
    up = ws_dd_sub(ws_dd_add(d->uA, ws_dd_mul(d->cA, u2x)), ws_dd_mul(d->sA, s2x));
    sig = ws_dd_mul(s2x, ws_dd_add_sloppy(ws_dd_mul(d->sA, cp), ws_dd_mul(d->cA, sp)));
    P2 = ws_dd_add_sloppy(d->PA2, ws_dd_mul(d->B, sig));
    P = ws_dd_sqrt(P2);
    Sp = ws_dd_add_sloppy(P, d->PA);
    PP = ws_dd_mul(P, d->PA);
    return ws_orbit_bracket_dd(o, sp, cp, up, P, Sp, PP).hi;
}

/*
 * The apex and base margins (k - Delta - Sigma, Delta - Sigma) of the
 * orbit point at psi (a double in [0, A]) in double-double, for points on
 * the boundary of the physical region to more digits than double precision
 * resolves: at A_max the binding margin is zero, and a double margin within
 * a few ulp of its terms would misplace A_max by an ulp or two (base
 * condition), or by up to ~eps/sqrt(l) relative near the separatrix with
 * small l, where the whole orbit follows the apex curve to O(l) (for l = 0
 * the apex curve is the separatrix itself; tests/test_period_edges.c checks it).
 * Same formulas as ws_orbit_point, every quantity in double-double: sin and
 * 1 - cos of psi (ws_dd_sin_omc_tab) and A (ws_dd_sin_omc), k - 1 + l,
 * 1 - l, 1 - 2k and h^2 exactly, q - atan q by ws_dd_x_minus_atan.
 * Returns 0 (the double values stand) only outside tangency.
 */
WS_NOINLINE int ws_margins_dd(const ws_orbit *o, double psi, double *mA, double *mB)
{
    ws_orbit_dd *d = o->dd;
    ws_dd one = ws_dd_make(1.0, 0.0), sp, up, cp, sig, P2, P, W, Sp, PP;
    ws_dd beta, q, F, n, X, Y, Gc2;
    if (!ws_orbit_dd_ready(o))
        return 0;
    if (psi == 0.0) /* the top of the orbit (sin 0 = 1 - cos 0 = 0) */
        sp = up = ws_dd_make(0.0, 0.0);
    else
        ws_dd_sin_omc_tab(psi, &sp, &up);
    cp = ws_dd_sub(one, up);
    sig = ws_dd_sub(d->sA2, ws_dd_mul(sp, sp));
    P2 = ws_dd_sub(ws_dd_mul(cp, cp), ws_dd_mul(d->h2, ws_dd_mul(sp, sp)));
    if (!(P2.hi > 0.0) || !(sig.hi >= 0.0))
        return 0;
    P = ws_dd_sqrt(P2);
    W = ws_dd_div(P, cp);
    Sp = ws_dd_add_sloppy(P, d->PA);
    PP = ws_dd_mul(P, d->PA);
    beta = ws_orbit_bracket_dd(o, sp, cp, up, P, Sp, PP);
    q = ws_dd_div(ws_dd_mul_d(ws_dd_div(ws_dd_mul(d->B, sig), Sp), o->h), ws_dd_add_sloppy(d->h2, PP));
    F = ws_dd_add(ws_dd_mul(ws_dd_mul(sig, d->h2), beta),
                  ws_dd_mul(ws_dd_div_d(ws_dd_mul_d(W, o->l), o->h), ws_dd_x_minus_atan(q)));
    if (!(F.hi > 0.0) || !(F.hi < 1.0))
        return 0;
    /* n(cos psi) = e + (1 - cos psi)(1 - 2k + k (1 - cos psi)) */
    /* n(cos psi) and cos^2 psi G = cos theta cos psi - l as in ws_n_of_u,
     * ws_gc2 */
    if (up.hi <= 0.5) {
        n = ws_dd_add(d->e, ws_dd_mul(up, ws_dd_add(ws_two_sum(1.0, -2.0 * o->k), ws_dd_mul_d(up, o->k))));
        Gc2 = ws_dd_sub(ws_dd_sub(ws_two_sum(1.0, -o->l), up), ws_dd_mul(cp, F));
    } else {
        n = ws_dd_add(ws_dd_mul(ws_dd_sub(ws_dd_mul_d(cp, o->k), one), cp), ws_dd_make(o->l, 0.0));
        Gc2 = ws_dd_sub(ws_dd_mul(cp, ws_dd_sub(one, F)), ws_dd_make(o->l, 0.0));
    }
    X = ws_dd_div(ws_dd_add(n, ws_dd_mul(cp, F)), P2);
    Y = ws_dd_div(ws_dd_sqrt(ws_dd_mul(F, ws_dd_sub(ws_dd_make(2.0, 0.0), F))), ws_dd_mul_d(W, o->h));
    *mA = ws_dd_sub(X, Y).hi;
    /* Delta = (cos^2 psi G - k h^2 sin^2 psi)/P^2 */
    *mB = ws_dd_sub(ws_dd_div(ws_dd_sub(Gc2, ws_dd_mul(ws_dd_mul_d(ws_dd_mul(sp, sp), o->k), d->h2)), P2),
                    Y).hi;
    return 1;
}

/*
 * The point of the upper half (theta >= 0) of the orbit at psi in [0, A],
 * given psi and x = (A - psi)/2 >= 0 (formed by the caller from the node, not
 * as a difference).  With P = cos psi W = sqrt(1 - B sin^2 psi),
 * sigma = sin(A - psi) sin(A + psi) = sin^2 A - sin^2 psi, Sp = P + P(A),
 * PP = P P(A), Sw = W + W(A):
 *   1 - cos theta = sigma h^2 beta + (l W/h)(q - atan q),
 *   beta = (k - 1 + l) a + l (b - a) + (a - c),
 *   a = W/(Sp PP),  b - a = W (1 - PP)/(Sp PP (h^2 + PP)),
 *   1 - PP = B (sin^2 psi P(A)^2 + sin^2 A)/(1 + PP),
 *   a - c = -(cos psi W (1 - cos A) + cos A W(A) (1 - cos psi))
 *           /(cos^2 psi cos^2 A W(A) Sp Sw),
 *   q = h (P - P(A))/(h^2 + PP), P - P(A) = B sigma/Sp,
 * the invariant's level set with k = (k - 1 + l) + (1 - l) substituted, so
 * that no term is larger than the result by more than the orbit's own
 * geometry requires (the printed form loses the factor (k + l)/(k - 1 + l)).
 * Then cos^2 psi G = (1 - l) - (1 - cos psi) - cos psi (1 - cos theta),
 * cos^2 psi (k - G) = n(cos psi) + cos psi (1 - cos theta) with
 * n(cos psi) = n(cos A) + (cos psi - cos A)(k (cos psi + cos A) - 1) when the
 * last factor is >= 0 (two positive terms near the saddle), else from
 * ws_n_of_u; cos psi - cos A = sigma/(cos psi + cos A) (two positive terms).
 * On success: *g = A cos psi D/(sin theta W), the integrand of the period
 * divided by sin eps, and (unless margin is NULL: the quadrature needs no
 * margins) *margin = the smaller of the apex
 * (k - Delta - Sigma = cos^2 psi (k - G)/P^2 - Sigma, skipped when l = 0) and
 * base (Delta - Sigma) margins.  EDOMAIN: outside tangency, 1 - cos theta not
 * in (0, 1), D <= 0.
 */
int ws_orbit_point(const ws_orbit *o, double psi, double x, double *g, double *margin,
                   ws_node *nd)
{
    double cp, sp, up, sig, dc, P2, P, icp, W, Sp, PP, Sw, rS, rH, a, bma, amc, beta, q, F;
    double n, s2, st, kGc2, Gc2, D, Sig, mA, mB, v;
    cp = cos(psi);
    sp = sin(psi);
    up = ws_one_minus_cos(sp, cp); /* psi in [0, pi/2) */
    /* sigma = sin(A - psi) sin(A + psi), A - psi = 2x (from the node) */
    sig = sin(2.0 * x) * (o->sA * cp + o->cA * sp);
    dc = sig / (cp + o->cA); /* cos psi - cos A = sigma/(cos psi + cos A) */
    P2 = o->P2A + o->B * sig; /* P^2 = 1 - B sin^2 psi: P^2 - P(A)^2 = B sigma */
    if (!(P2 > 0.0) || !(cp > 0.0))
        return WHEELSET_EDOMAIN;
    P = sqrt(P2);
    icp = 1.0 / cp;
    W = P * icp;
    Sp = P + o->PA;
    PP = P * o->PA;
    Sw = W + o->WA;
    /* the divisions by Sp PP, h^2 + PP and cos^2 psi shared (reciprocals) */
    rS = 1.0 / (Sp * PP);
    rH = 1.0 / (o->h2 + PP);
    a = W * rS;
    bma = a * (o->B * (sp * sp * o->P2A + o->sA2) / (1.0 + PP)) * rH;
    amc = -(cp * W * o->uA + o->cAWA * up) * (icp * icp) / (o->cA2WA * Sp * Sw);
    a *= o->kl;
    bma *= o->l;
    beta = a + bma + amc;
    q = o->h * (o->B * sig / Sp) * rH;
    if (a + bma - amc <= WS_BETA_COND * beta) {
        F = sig * o->h2 * beta + (o->l * W * o->ih) * ws_q_minus_atan(q);
    } else {
        /* the bracket cancels: the integral of positive terms in P where
         * one of its two forms applies (a Gauss-Legendre sum without expm1:
         * ~550 instructions a point, against ~2,300 for the double-double
         * bracket and ~2,600 for the integral in log P), else in log P, or
         * where that rule needs many nodes and double-double resolves the
         * bracket, the bracket in double-double (cheaper from about
         * WS_BETA_DD_NODES) */
        double dPp = o->B * sig / Sp;
        if (!ws_orbit_F_tangency(o, W, P, dPp, q, &F) && !ws_orbit_F_turning(o, W, P, dPp, &F)) {
            double L = log1p(dPp / o->PA);
            ws_gl_rule r;
            ws_orbit_gl_panels(o, L, &r);
            if (2 * r.m * r.npt > WS_BETA_DD_NODES && a + bma - amc <= WS_BETA_DD_COND * beta
                && ws_orbit_dd_ready(o))
                F = sig * o->h2 * ws_orbit_beta_dd(o, x) + (o->l * W * o->ih) * ws_q_minus_atan(q);
            else
                F = ws_orbit_F_integral(o, W, cp, up, dPp, L, &r);
        }
    }
    if (!(F > 0.0) || !(F < 1.0))
        return WHEELSET_EDOMAIN;
    n = ws_orbit_n(o, up, dc);
    s2 = F * (2.0 - F);
    st = sqrt(s2);
    kGc2 = n + cp * F;
    Gc2 = ws_gc2(o->l, up, cp, F, 1.0 - F);
    D = Gc2 * kGc2 * o->h2 * ((icp * icp) * (icp * icp)) + s2 * W * W;
    if (!(D > 0.0))
        return WHEELSET_EDOMAIN;
    v = o->A * cp * D / (st * W);
    if (!ws_finite(v) || !(v > 0.0))
        return WHEELSET_EDOMAIN;
    *g = v;
    if (nd) {
        nd->cp = cp;
        nd->up = up;
        nd->sp2 = sp * sp;
        nd->P = P;
        nd->F = F;
        nd->st = st;
        nd->n = n;
    }
    if (!margin)
        return WHEELSET_OK;
    Sig = st / (o->h * W);
    mA = kGc2 / P2 - Sig;
    /* Delta = (cos^2 psi G - k h^2 sin^2 psi)/P^2 = k - cos^2 psi (k - G)/P^2:
     * near tangency the first form divides a difference of terms ~1 by a
     * small P^2, the second has the error of k and of the positive terms */
    mB = o->tangent ? (o->k - kGc2 / P2) - Sig : (Gc2 - o->k * o->h2 * sp * sp) / P2 - Sig;
    if ((o->apex && fabs(mA) <= WS_MARGIN_DD * (kGc2 / P2 + Sig))
        || fabs(mB) <= WS_MARGIN_DD * ((o->tangent ? o->k + kGc2 / P2
                                                   : (fabs(Gc2) + o->k * o->h2 * sp * sp) / P2)
                                       + Sig)) {
        double dA, dB; /* within rounding of zero: decide in double-double */
        if (ws_margins_dd(o, psi, &dA, &dB)) {
            mA = dA;
            mB = dB;
        }
    }
    *margin = o->apex && mA < mB ? mA : mB;
    return WHEELSET_OK;
}

/* The period integrand f = A sin(eps) cos psi D/(sin theta W) and the margin
 * at a node with ce = cos eps, se = sin eps, sh2 = sin^2(eps/2):
 * psi = A ce, x = (A - psi)/2 = A sh2. */
int ws_orbit_integrand_at(const ws_orbit *o, double ce, double se, double sh2, double *f,
                          double *margin, ws_node *nd)
{
    double g;
    int rc = ws_orbit_point(o, o->A * ce, o->A * sh2, &g, margin, nd);
    if (rc != WHEELSET_OK)
        return rc;
    *f = g * se;
    return WHEELSET_OK;
}

/* ws_orbit_integrand_at at any eps in [0, pi/2]. */
int ws_orbit_integrand(const ws_orbit *o, double eps, double *f, double *margin, ws_node *nd)
{
    double sh = sin(0.5 * eps);
    return ws_orbit_integrand_at(o, cos(eps), sin(eps), sh * sh, f, margin, nd);
}

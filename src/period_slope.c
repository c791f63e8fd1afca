/* period_slope.c - a bound of the second order for the apex and
 * base-circle margins between two points of an orbit (ws_margins_slope),
 * from the first integral: along the orbit the sign of each margin is a
 * closed-form function of P = cos psi W alone, whose slope at an evaluated
 * point and the variation of that slope over the interval decide it.  Used
 * by period_margins.c's minimiser where the first-order box bound cannot
 * prove a short interval beside a small margin. */
#include "internal.h"
#include "ddouble.h"
#include "dual.h"
#include "period_impl.h"

/* Relative errors taken for a node's values: F = 1 - cos theta and
 * sin theta are within 32 ulp (7.1e-15, WS_BETA_COND), taken as 1e-13 (14
 * times that); n(cos psi), cos psi, 1 - cos psi, sin^2 psi and P within a
 * few ulp of their terms (n: of ws_margins_terms), and the bound's own few
 * operations likewise, taken as 1e-14 (45 ulp). */
#define WS_SLOPE_SLACK_F 1e-13
#define WS_SLOPE_SLACK 1e-14

/* A node's values for one margin (apex = 1: k - Delta - Sigma, else
 * Delta - Sigma): X - Y = P^2 margin, X + Y, E = h^2 (X - Y)(X + Y)/P^2
 * and beta (see ws_margins_slope), each with a bound of its error. */
typedef struct ws_slope_node {
    double P, X, dX, Y, E, dE, beta, dbeta;
} ws_slope_node;

static void ws_slope_node_of(const ws_orbit *o, const ws_node *nd, int apex, double tn,
                             ws_slope_node *s)
{
    double cF = nd->cp * nd->F, Xa = nd->n + cF, P2 = nd->P * nd->P, dn, dnA, dXa, dX, dY;
    /* n(cos A): in double-double (rounded) where below 1e-3 of its terms
     * (ws_orbit_setup; its terms are at most tn + |l|, so below 5e-4 tn it
     * was), else within a few ulp of those terms; a node's n is n(cos A)
     * plus a product of positive factors where k (cos psi + cos A) >= 1,
     * else formed from its own terms (ws_orbit_n) */
    dnA = WS_SLOPE_SLACK * (fabs(o->nA) <= 5e-4 * tn ? fabs(o->nA) + 1e-15 * tn : tn + fabs(o->l));
    dn = o->k * ((1.0 - nd->up) + o->cA) - 1.0 >= 0.0 ? dnA + WS_SLOPE_SLACK * (fabs(nd->n) + fabs(o->nA))
                                                      : WS_SLOPE_SLACK * (tn + fabs(o->l));
    dXa = WS_SLOPE_SLACK_F * cF + dn;
    s->P = nd->P;
    s->Y = nd->P * nd->cp * nd->st / o->h;
    /* sin theta = sqrt(F (2 - F)): half of F's relative error */
    dY = (0.5 * WS_SLOPE_SLACK_F + 4.0 * WS_SLOPE_SLACK) * s->Y;
    if (apex) {
        s->X = Xa;
        dX = dXa;
    } else { /* cos^2 psi G - k h^2 sin^2 psi, as ws_margins_box forms it */
        double kh2s = o->k * o->h2 * nd->sp2;
        s->X = (((1.0 - o->l) - nd->up) - cF) - kh2s;
        dX = WS_SLOPE_SLACK_F * cF + WS_SLOPE_SLACK * (fabs(1.0 - o->l) + nd->up + kh2s);
    }
    s->dX = dX;
    s->E = o->h2 * (s->X - s->Y) * (s->X + s->Y) / P2;
    /* |d((X - Y)(X + Y))| <= 2 (|X| + Y)(dX + dY); P^2 and the products
     * within a few ulp */
    s->dE = 2.0 * o->h2 * (fabs(s->X) + s->Y) * (dX + dY) / P2 + 4.0 * WS_SLOPE_SLACK * fabs(s->E);
    /* X_apex = P (k P/B - beta) */
    s->beta = o->k * nd->P / o->B - Xa / nd->P;
    s->dbeta = WS_SLOPE_SLACK * o->k * nd->P / o->B + (dXa + WS_SLOPE_SLACK * Xa) / nd->P;
}

/* lo, hi of the product of the intervals [a0, a1] and [b0, b1]. */
static void ws_interval_mul(double a0, double a1, double b0, double b1, double *lo, double *hi)
{
    double p[4];
    int i;
    p[0] = a0 * b0;
    p[1] = a0 * b1;
    p[2] = a1 * b0;
    p[3] = a1 * b1;
    *lo = *hi = p[0];
    for (i = 1; i < 4; i++) {
        if (p[i] < *lo)
            *lo = p[i];
        if (p[i] > *hi)
            *hi = p[i];
    }
}

/*
 * True when E (below) is proven positive on the interval [Pa, Pb] from its
 * end r (sgn = 1: r = a, the smaller P; -1: r = b): when E increases,
 * beyond its error, from r over the whole interval (then E(P) > E(P_r), and
 * the margin at r was evaluated >= 0), or when E(P_r) exceeds its error by
 * more than E can fall over the interval.
 * E(P) - E_r = (P - P_r) (L(P) + rho M(P)) with
 *   L(P) = (P + P_r)(Q_r + C2) + C1 beta_r  (linear in P),
 *   M(P) = C1 P + (P^2 + h^2)(beta(P) + beta_r),
 *   rho = (beta(P) - beta_r)/(P - P_r) in [l/(h^2 + Pb^2), l/(h^2 + Pa^2)]
 * (the mean value of beta' = l/(h^2 + P^2) between P and P_r), and
 * Q_r = (E_r - C2 P_r^2 - C1 P_r beta_r - C0)/(P_r^2 + h^2).
 */
static int ws_slope_from(const ws_orbit *o, const ws_slope_node *a, const ws_slope_node *b,
                         const ws_slope_node *r, double sgn, double C2, double C1, double C0)
{
    double Pa = a->P, Pb = b->P, Pr = r->P, h2 = o->h2, Hr = Pr * Pr + h2;
    double Qr = (r->E - C2 * Pr * Pr - C1 * Pr * r->beta - C0) / Hr;
    double rlo = o->l / (h2 + Pb * Pb), rhi = o->l / (h2 + Pa * Pa);
    /* beta(P) + beta_r = 2 beta_r + (beta(P) - beta_r) on the interval,
     * widened by twice beta_r's error */
    double w0 = -(Pr - Pa) * rhi - 2.0 * r->dbeta, w1 = (Pb - Pr) * rhi + 2.0 * r->dbeta;
    double La = (Pa + Pr) * (Qr + C2) + C1 * r->beta, Lb = (Pb + Pr) * (Qr + C2) + C1 * r->beta;
    double Mlo, Mhi, Hlo = Pa * Pa + h2, Hhi = Pb * Pb + h2, Slo, Shi, RMlo, RMhi, Lmin, err, drop;
    ws_interval_mul(Hlo, Hhi, 2.0 * r->beta + w0, 2.0 * r->beta + w1, &Slo, &Shi);
    Mlo = C1 * Pa + Slo;
    Mhi = C1 * Pb + Shi;
    ws_interval_mul(rlo, rhi, Mlo, Mhi, &RMlo, &RMhi);
    /* the side of L + rho M that must be positive */
    if (sgn > 0.0)
        Lmin = (La < Lb ? La : Lb) + RMlo;
    else
        Lmin = -(La > Lb ? La : Lb) - RMhi;
    /* errors: beta_r (dL/dbeta_r = C1 - (P + P_r) C1 P_r/(P_r^2 + h^2)),
     * E_r (dL/dE_r = (P + P_r)/(P_r^2 + h^2)), and the rounding of the
     * bound's own terms */
    err = C1 * r->dbeta * (1.0 + (Pb + Pr) * Pr / Hr) + (Pb + Pr) * r->dE / Hr
          + WS_SLOPE_SLACK * ((Pb + Pr) * (fabs(Qr) + fabs(C2) + (fabs(r->E) + fabs(C2) * Pr * Pr
                                                                   + C1 * Pr * fabs(r->beta) + fabs(C0)) / Hr)
                              + C1 * fabs(r->beta) + fabs(RMlo) + fabs(RMhi));
    if (Lmin > err) /* E > E_r >= 0 (the margin at r was evaluated >= 0) */
        return 1;
    /* else E >= E_r + |P - P_r| (Lmin - err): E > 0 outright when E_r
     * exceeds its error by more than the interval can lose */
    drop = (Pb - Pa) * (Lmin - err);
    return r->E - r->dE + drop > WS_SLOPE_SLACK * (fabs(r->E) + r->dE - drop);
}

/*
 * Bits of the margins (1: base, 2: apex) proven positive on the orbit
 * between the nodes a and b (a the smaller eps, so the smaller P), given
 * that both margins are >= 0 at a and b (they were evaluated there), for
 * k > 0 and l >= 0; tn = ws_margins_terms(o), the terms of n(cos A).
 * Along the orbit, with c = cos psi, u = cos theta and
 * P^2 = B c^2 - h^2 (B = 1 + h^2), the first integral I(psi, theta) =
 * I(A, 0) (wheelset_invariant) is linear in u:
 *   c u = kap + P beta(P),  kap = l + k h^2/B,
 *   beta(P) = (cos A - kap)/P(A) + (l/h)(atan(P/h) - atan(P(A)/h)),
 * and the margins times P^2 are X - Y, with Y = P c sin theta/h >= 0 and
 *   apex: X = n(c) + c (1 - u) = P (k P/B - beta)          (> 0 on a closed orbit),
 *   base: X = c u - l - k h^2 sin^2 psi = P (k h^2 P/B + beta).
 * With sin^2 theta = 1 - u^2 and c^2 = (P^2 + h^2)/B, squaring gives
 *   h^2 (X^2 - Y^2)/P^2 = E(P) = (P^2 + h^2) Q(beta) + C2 P^2 + C1 P beta + C0,
 *   Q(beta) = beta^2 - (B - h^2 k^2)/B^2,  C0 = l (l + 2 k h^2/B),
 *   apex: C2 = 0, C1 = 2 l;  base: C2 = k^2 h^2 (h^2 - 1)/B, C1 = 2 (k h^2 + l)
 * (tests/derive/slope_identity.py checks it symbolically).  Where X > 0 the
 * margin has the sign of E, a function of P alone on the orbit, and P
 * increases with eps.  The base margin's X increases with P (beta does, for
 * l >= 0), so X > 0 between a and b when it is at a.  E_r and beta_r are
 * taken from the node r (beta_r = k P_r/B - X_apex/P_r), not from the
 * turning point: Q_r = (E_r - ...)/(P_r^2 + h^2) then carries no
 * cancellation of beta^2 against (B - h^2 k^2)/B^2, and the bound is as
 * accurate as the node.  If E increases away from an end r over the whole
 * interval (ws_slope_from: the slope of E at r plus the variation of the
 * slope over the interval, both bounded, i.e. a bound of the second order in
 * the interval's width, where ws_margins_box is of the first), then
 * E > E_r >= 0 there: the margin is positive.  Next to an end where the
 * margin is within rounding of zero but its slope is not, this proves an
 * interval as wide as the slope's own scale allows.
 */
int ws_margins_slope(const ws_orbit *o, const ws_node *a, const ws_node *b, double tn, int need)
{
    int bits = 0, which;
    if (!(o->k > 0.0) || !(o->l >= 0.0) || !(o->h > 0.0) || !(a->P > 0.0) || !(a->P < b->P))
        return 0;
    for (which = 1; which <= 2; which++) {
        ws_slope_node sa, sb;
        double C0 = o->l * (o->l + 2.0 * o->k * o->h2 / o->B), C1, C2;
        if (!(need & which))
            continue;
        ws_slope_node_of(o, a, which == 2, tn, &sa);
        ws_slope_node_of(o, b, which == 2, tn, &sb);
        if (which == 1) {
            if (!(sa.X > sa.dX)) /* X > 0 from a on */
                continue;
            C2 = o->k * o->k * o->h2 * ((o->h2 - 1.0) / o->B);
            C1 = 2.0 * (o->k * o->h2 + o->l);
        } else {
            C2 = 0.0;
            C1 = 2.0 * o->l;
        }
        if (ws_slope_from(o, &sa, &sb, &sa, 1.0, C2, C1, C0)
            || ws_slope_from(o, &sa, &sb, &sb, -1.0, C2, C1, C0))
            bits |= which;
    }
    return bits;
}

/* period_slope.c - a bound of the second order for the apex and
 * base-circle margins between two points of an orbit (ws_margins_slope),
 * from the first integral: along the orbit the sign of each margin is a
 * closed-form function of P = cos psi W alone, bounded from an evaluated
 * point by its value, slope and a lower bound of its curvature.  Used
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

/* Relative error of a double-double operation chain of the orbit's
 * constants (a few operations of 2^-104 each on the turning point's sine
 * and 1 - cosine, which are within 2^-103): 1e-30 of the terms. */
#define WS_SLOPE_DD 1e-30

/*
 * The orbit's constants of E in double-double, rounded, with bounds of
 * their errors: beta_A = (cos A - kap)/P(A) and Q_A = beta_A^2 -
 * (B - h^2 k^2)/B^2 (each a difference that cancels near the separatrix
 * and the tangency: cos A - kap ~ 1e-8 P(A), and B - h^2 k^2 ~ 0 on the
 * family where the saddle lies on the tangency limit).  The errors are
 * those of the double-double terms, not of the results: cos A - kap within
 * WS_SLOPE_DD (cos A + kap), P(A) within WS_SLOPE_DD (cos^2 A +
 * h^2 sin^2 A)/P(A)^2 relative (P(A)^2 = cos^2 A - h^2 sin^2 A cancels
 * near tangency), Q_A within WS_SLOPE_DD (beta_A^2 + (B + h^2 k^2)/B^2)
 * plus 2 beta_A times beta_A's error, and the roundings to double.  0
 * when the turning point's double-double values are not available.
 */
static int ws_slope_orbit(const ws_orbit *o, ws_slope_consts *sc)
{
    const ws_orbit_dd *d = o->dd;
    ws_dd kap, b, hk, q0, Q;
    double rP, db;
    if (!ws_orbit_dd_ready(o))
        return 0;
    kap = ws_dd_add(ws_dd_make(o->l, 0.0), ws_dd_div(ws_dd_mul_d(d->h2, o->k), d->B));
    b = ws_dd_div(ws_dd_sub(d->cA, kap), d->PA);
    hk = ws_two_prod(o->h, o->k);
    q0 = ws_dd_div(ws_dd_sub(d->B, ws_dd_mul(hk, hk)), ws_dd_mul(d->B, d->B));
    Q = ws_dd_sub(ws_dd_mul(b, b), q0);
    rP = WS_SLOPE_DD * (d->cA.hi * d->cA.hi + d->h2.hi * d->sA2.hi) / d->PA2.hi;
    db = WS_SLOPE_DD * (fabs(d->cA.hi) + fabs(kap.hi)) / d->PA.hi + rP * fabs(b.hi);
    sc->bA = b.hi + b.lo;
    sc->dbA = db + 2.3e-16 * fabs(sc->bA);
    sc->QA = Q.hi;
    sc->dQA = WS_SLOPE_DD * (b.hi * b.hi + (d->B.hi + hk.hi * hk.hi) / (d->B.hi * d->B.hi))
              + 2.0 * fabs(b.hi) * db + 2.3e-16 * fabs(Q.hi);
    return ws_finite(sc->dQA) && ws_finite(sc->dbA);
}

/* A node's E and beta from the orbit's constants instead of its own values
 * (where those do not resolve E: its error ~1e-16 of X^2, E can be far
 * smaller): beta_r = beta_A + (l/h) atan(h (P_r - P(A))/(h^2 + P_r P(A))),
 * Q_r = Q_A + (beta_r - beta_A)(beta_r + beta_A) and E_r =
 * (P_r^2 + h^2) Q_r + C2 P_r^2 + C1 P_r beta_r + C0, in double with an
 * error of a few ulp of those terms, and those of beta_A and Q_A (P_r and
 * P(A) within a few ulp). */
static void ws_slope_node_dd(const ws_orbit *o, const ws_node *nd, const ws_slope_consts *sc,
                             double C2, double C1, double C0, ws_slope_node *s)
{
    double P = nd->P, bA = sc->bA, db = o->l / o->h * atan(o->h * (P - o->PA) / (o->h2 + P * o->PA));
    double Q = sc->QA + db * (bA + db + bA), H = P * P + o->h2;
    s->P = P;
    s->beta = bA + db;
    /* beta_A's error, the atan term within a few ulp and through P(A)
     * (within a few ulp; d/dP(A) of it is -l/(h^2 + P(A)^2)) */
    s->dbeta = sc->dbA + WS_SLOPE_SLACK * (fabs(db) + o->l * o->PA / (o->h2 + o->PA * o->PA));
    s->E = H * Q + C2 * P * P + C1 * P * s->beta + C0;
    s->dE = H * (sc->dQA + 2.0 * fabs(db) * sc->dbA) + C1 * P * s->dbeta
            + WS_SLOPE_SLACK * (H * (fabs(sc->QA) + fabs(db) * (2.0 * fabs(bA) + fabs(db))) + fabs(C2) * P * P
                                + C1 * P * fabs(s->beta) + fabs(C0));
    s->X = s->dX = s->Y = 0.0; /* not used */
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
 * True when E (ws_margins_slope) is proven positive on the interval
 * [Pa, Pb] from its end r (sgn = 1: r = a, the smaller P; -1: r = b), by
 * Taylor's theorem at P_r: with tau = |P - P_r| in [0, Pb - Pa],
 *   E(P) >= E_r + s1 tau + c tau^2/2,  s1 = sgn E'(P_r) (less its error),
 *   c <= E'' on the interval,
 * where, from E = H Q(beta) + C2 P^2 + C1 P beta + C0 (H = P^2 + h^2,
 * beta' = l/H, Q' = 2 beta beta'),
 *   E'  = 2 P Q + 2 l beta + 2 C2 P + C1 beta + C1 l P/H,
 *   E'' = 2 Q + 4 l P beta/H + 2 l^2/H + 2 C2 + C1 l/H + C1 l (h^2 - P^2)/H^2,
 * Q_r = (E_r - C2 P_r^2 - C1 P_r beta_r - C0)/H_r and, on the interval,
 * beta - beta_r between 0 and (P - P_r) l/(h^2 + Pa^2) (the atan term of
 * beta, exactly: it does not carry beta_r's error), Q = Q_r +
 * (beta - beta_r)(beta + beta_r).  E is positive on the interval when the
 * smallest of E_r - dE_r + s1 tau + c tau^2/2 over tau is (beyond the
 * rounding of the bound itself).  The loss is that of c's interval over
 * the interval's width, times tau^2: of the third order.
 */
static int ws_slope_from(const ws_orbit *o, const ws_slope_node *a, const ws_slope_node *b,
                         const ws_slope_node *r, double sgn, double C2, double C1, double C0)
{
    double Pa = a->P, Pb = b->P, Pr = r->P, h2 = o->h2, l = o->l, Hr = Pr * Pr + h2;
    double Ha = Pa * Pa + h2, Hb = Pb * Pb + h2, dP = Pb - Pa, rhi = l / Ha;
    double Qr = (r->E - C2 * Pr * Pr - C1 * Pr * r->beta - C0) / Hr, dQ = r->dE / Hr;
    /* beta - beta_r on the interval (exact: the atan term), and beta_r's
     * error db */
    double w0 = -(Pr - Pa) * rhi, w1 = (Pb - Pr) * rhi, db = r->dbeta;
    double d1, dd1, s1, lo, t0, t1, u0, u1, c, cabs, tau, fmin, fend;
    /* E'(P_r), and its error from E_r (through Q_r) and beta_r */
    d1 = 2.0 * Pr * Qr + 2.0 * l * r->beta + 2.0 * C2 * Pr + C1 * r->beta + C1 * l * Pr / Hr;
    dd1 = 2.0 * Pr * dQ + fabs(2.0 * l + C1 - 2.0 * Pr * C1 * Pr / Hr) * db
          + WS_SLOPE_SLACK * (2.0 * Pr * fabs(Qr) + 2.0 * l * fabs(r->beta) + 2.0 * fabs(C2) * Pr
                              + C1 * fabs(r->beta) + C1 * l * Pr / Hr);
    s1 = sgn * d1 - dd1;
    /* c: the lower end of E'' on the interval, term by term (the
     * coefficients 4 l, 2 l^2 + C1 l, C1 l are >= 0) */
    ws_interval_mul(w0, w1, 2.0 * r->beta + w0 - 2.0 * db, 2.0 * r->beta + w1 + 2.0 * db, &t0, &t1); /* Q - Q_r */
    lo = 2.0 * (Qr + t0) - 2.0 * dQ;
    cabs = 2.0 * (fabs(Qr) + fabs(t0) + fabs(t1));
    ws_interval_mul(Pa / Hb, Pb / Ha, r->beta + w0 - db, r->beta + w1 + db, &u0, &u1); /* P beta/H */
    lo += 4.0 * l * u0;
    cabs += 4.0 * l * (fabs(u0) + fabs(u1));
    lo += (2.0 * l * l + C1 * l) / Hb;
    ws_interval_mul(h2 - Pb * Pb, h2 - Pa * Pa, 1.0 / (Hb * Hb), 1.0 / (Ha * Ha), &u0, &u1);
    lo += C1 * l * u0;
    cabs += (2.0 * l * l + C1 * l) / Ha + C1 * l * (fabs(u0) + fabs(u1)) + 2.0 * fabs(C2);
    c = lo + 2.0 * C2 - WS_SLOPE_SLACK * cabs;
    /* the smallest of E_r - dE_r + s1 tau + c tau^2/2 over [0, dP] */
    fend = r->E - r->dE + s1 * dP + 0.5 * c * dP * dP;
    fmin = r->E - r->dE < fend ? r->E - r->dE : fend;
    if (c > 0.0 && s1 < 0.0) {
        tau = -s1 / c;
        if (tau < dP)
            fmin = r->E - r->dE + 0.5 * s1 * tau;
    }
    return fmin > WS_SLOPE_SLACK * (fabs(r->E) + r->dE + fabs(s1) * dP + 0.5 * cabs * dP * dP);
}

/*
 * Bits of the margins (1: base, 2: apex) proven positive on the orbit
 * between the nodes a and b (a the smaller eps, so the smaller P), ends
 * included, for k > 0 and l >= 0; tn = ws_margins_terms(o), the terms of n(cos A); sc
 * caches the orbit's constants (state -1 on the first call for an orbit).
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
 * (tests/derive/slope_identity.py checks it symbolically and on orbits at
 * 50 digits).  Where X > 0 the
 * margin has the sign of E, a function of P alone on the orbit, and P
 * increases with eps.  The base margin's X increases with P (beta does, for
 * l >= 0), so X > 0 between a and b when it is at a.  E_r and beta_r are
 * taken from the node r (beta_r = k P_r/B - X_apex/P_r), not from the
 * turning point: Q_r = (E_r - ...)/(P_r^2 + h^2) then carries no
 * cancellation of beta^2 against (B - h^2 k^2)/B^2, and the bound is as
 * accurate as the node.  From an end r, E >= E_r + E'(P_r)(P - P_r) +
 * min E'' (P - P_r)^2/2 (ws_slope_from: Taylor's theorem, with E_r, E'(P_r)
 * and a lower bound of E'' over the interval, each less its error; the
 * bound loses at the third order in the interval's width, where
 * ws_margins_box loses at the first): where that is positive over the
 * interval, so is the margin.  Next to an end where the margin is small
 * (E_r resolved, but below what the box can see across the interval), this
 * proves an interval as wide as E's slope and curvature allow.  Where the
 * node's values do not resolve E (next to the separatrix with l ~ 1e-16,
 * E ~ 1e-17 of X^2), E and beta at the ends are taken from the orbit's
 * constants in double-double instead (ws_slope_node_dd).
 */
int ws_margins_slope(const ws_orbit *o, const ws_node *a, const ws_node *b, double tn, int need,
                     ws_slope_consts *sc)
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
            || ws_slope_from(o, &sa, &sb, &sb, -1.0, C2, C1, C0)) {
            bits |= which;
            continue;
        }
        /* E and beta at the ends from the orbit's constants */
        if (sc->state < 0)
            sc->state = ws_slope_orbit(o, sc);
        if (!sc->state)
            continue;
        ws_slope_node_dd(o, a, sc, C2, C1, C0, &sa);
        ws_slope_node_dd(o, b, sc, C2, C1, C0, &sb);
        if (ws_slope_from(o, &sa, &sb, &sa, 1.0, C2, C1, C0)
            || ws_slope_from(o, &sa, &sb, &sb, -1.0, C2, C1, C0))
            bits |= which;
    }
    return bits;
}

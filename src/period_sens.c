/* period_sens.c - the sensitivities of the exact period and wavelength:
 * the period integrand and its partials in (A, h, k, l) in dual arithmetic
 * (dual.h) at the quadrature's own nodes, and the entry points
 * wheelset_period_sens, wheelset_wavelength_sens.  Uses period_orbit.c's
 * primal orbit and period_quad.c's rules. */

/* ------------------------------------------------------------------------
 * Sensitivities (wheelset_period_sens): the integrand of the period in dual
 * arithmetic (dual.h), partials with respect to (A, h, k, l), at the nodes
 * the quadrature of the period chooses.  The same formulas as
 * ws_orbit_point, with the orbit's powers of A taken out where a derivative
 * would cancel: sigma = A^2 sigma-hat, sigma-hat = 2 (sin(A x/A)/A) cos x
 * (sin(A (1 + cos eps))/A) with x/A = sin^2(eps/2), 1 - cos theta = A^2 F-hat
 * and sin theta = A sqrt(F-hat (2 - F)), so that the integrand A cos psi
 * D/(sin theta W) is cos psi D/(sqrt(F-hat (2 - F)) W) (in the plain form
 * d/dA of A/sin theta is a difference of two terms ~1/A that agree to
 * O(A^2)); q - atan q = A^6 q-hat^3 phi(q), log1p(z) = A^2 z-hat ell(z).
 * The turning-point values come from the primal ws_orbit (computed there
 * without cancellation, in double-double where needed), their partials
 * from closed forms: d P(A)^2 = -2 sin A cos A (1 + h^2) dA - 2 h sin^2 A dh,
 * d n(cos A) = sin A ((1 - 2k) + 2k (1 - cos A)) dA + cos^2 A dk + dl.
 * ------------------------------------------------------------------------ */
#include "internal.h"
#include "ddouble.h"
#include "dual.h"
#include "period_impl.h"

static void ws_sens_setup(const ws_orbit *o, ws_orbit_sens *s)
{
    s->A = ws_du_make(o->A, 1.0, 0.0, 0.0, 0.0);
    s->A2 = ws_du_mul(s->A, s->A);
    s->h = ws_du_make(o->h, 0.0, 1.0, 0.0, 0.0);
    s->h2 = ws_du_mul(s->h, s->h);
    s->B = ws_du_addc(s->h2, 1.0);
    s->invB = ws_du_div(ws_du_c(1.0), s->B);
    s->k = ws_du_make(o->k, 0.0, 0.0, 1.0, 0.0);
    s->l = ws_du_make(o->l, 0.0, 0.0, 0.0, 1.0);
    s->kl = ws_du_make(o->kl, 0.0, 0.0, 1.0, 1.0);
    s->oml = ws_du_make(1.0 - o->l, 0.0, 0.0, 0.0, -1.0);
    s->omk2 = ws_du_make(1.0 - 2.0 * o->k, 0.0, 0.0, -2.0, 0.0);
    s->cA = ws_du_make(o->cA, -o->sA, 0.0, 0.0, 0.0);
    s->sA = ws_du_make(o->sA, o->cA, 0.0, 0.0, 0.0);
    s->uA = ws_du_make(o->uA, o->sA, 0.0, 0.0, 0.0);
    s->P2A = ws_du_make(o->P2A, -2.0 * o->sA * o->cA * o->B, -2.0 * o->h * o->sA * o->sA, 0.0,
                        0.0);
    s->PA = ws_du_sqrt(s->P2A);
    s->WA = ws_du_div(s->PA, s->cA);
    s->nA = ws_du_make(o->nA, o->sA * ((1.0 - 2.0 * o->k) + 2.0 * o->k * o->uA), 0.0,
                       o->cA * o->cA, 1.0);
    s->A_2 = ws_d2_make(o->A, 1.0, 0.0);
    s->A2_2 = ws_d2_mul(s->A_2, s->A_2);
    s->h_2 = ws_d2_make(o->h, 0.0, 1.0);
    s->h2_2 = ws_d2_mul(s->h_2, s->h_2);
    s->B_2 = ws_d2_addc(s->h2_2, 1.0);
    s->invB_2 = ws_d2_div(ws_d2_make(1.0, 0.0, 0.0), s->B_2);
    s->cA_2 = ws_d2_make(o->cA, -o->sA, 0.0);
    s->sA_2 = ws_d2_make(o->sA, o->cA, 0.0);
    s->uA_2 = ws_d2_make(o->uA, o->sA, 0.0);
    s->P2A_2 = ws_d2_make(s->P2A.v, s->P2A.d[0], s->P2A.d[1]);
    s->PA_2 = ws_d2_sqrt(s->P2A_2);
    s->WA_2 = ws_d2_div(s->PA_2, s->cA_2);
}

/* ws_orbit_n in dual arithmetic (u = 1 - c, cc = c - cos A). */
WS_ALWAYS_INLINE ws_dual ws_sens_n(const ws_orbit_sens *s, ws_dual u, ws_dual cc)
{
    ws_dual c = ws_du_csub(1.0, u);
    ws_dual w = ws_du_addc(ws_du_mul(s->k, ws_du_add(c, s->cA)), -1.0);
    if (w.v >= 0.0)
        return ws_du_add(s->nA, ws_du_mul(cc, w));
    if (u.v <= 0.5)
        return ws_du_add(s->kl, ws_du_mul(u, ws_du_add(s->omk2, ws_du_mul(s->k, u))));
    return ws_du_add(ws_du_mul(ws_du_addc(ws_du_mul(s->k, c), -1.0), c), s->l);
}

/* ws_gc2 in dual arithmetic. */
WS_ALWAYS_INLINE ws_dual ws_sens_gc2(const ws_orbit_sens *s, ws_dual u, ws_dual c, ws_dual F)
{
    if (u.v <= 0.5)
        return ws_du_sub(ws_du_sub(s->oml, u), ws_du_mul(c, F));
    return ws_du_sub(ws_du_mul(c, ws_du_csub(1.0, F)), s->l);
}

/* F-hat = (1 - cos theta)/A^2 by the integral form (ws_orbit_F_integral, the
 * same panels and Gauss-Legendre rule, every node in dual arithmetic: the
 * nodes' geometry depends on A and h only, n(c) on all four), the nodes
 * moving with the end points: away from tangency (ws_sens_F_integral);
 * sig_h = sigma-hat, Sp = P + P(A). */
static ws_dual ws_sens_F_moving(const ws_orbit *o, const ws_orbit_sens *s, ws_dual2 W, ws_dual2 cp,
                                 ws_dual2 up, ws_dual2 sig_h, ws_dual2 Sp)
{
    ws_dual2 zh = ws_d2_div(ws_d2_mul(s->B_2, sig_h), ws_d2_mul(Sp, s->PA_2)); /* dPp/(A^2 P(A)) */
    ws_dual2 z = ws_d2_mul(s->A2_2, zh);
    ws_dual2 Lh = ws_d2_mul(zh, ws_d2_log1p_over(z)); /* L/A^2 */
    ws_dual2 L = ws_d2_mul(s->A2_2, Lh), pw, Pp, g[16], gm[16], E[64], M[64];
    ws_dual sum = ws_du_c(0.0);
    ws_gl_rule r;
    int m, j, i, npt;
    const double *x, *wt;
    Pp = ws_d2_add(s->PA_2, ws_d2_mul(s->PA_2, z));
    ws_orbit_gl_panels(o, L.v, &r);
    m = r.m;
    npt = r.npt;
    x = r.x;
    wt = r.wt;
    pw = ws_d2_scale(L, 1.0 / (double)m);
    for (i = 0; i < 2 * npt; i++) {
        double xi = i < npt ? -x[i] : x[i - npt];
        g[i] = ws_d2_expm1(ws_d2_scale(pw, 0.5 * (1.0 + xi)));
    }
    for (i = 0; i < 2 * npt; i++)
        gm[i] = g[i < npt ? i + npt : i - npt];
    E[0] = ws_d2_make(1.0, 0.0, 0.0);
    M[0] = ws_d2_make(0.0, 0.0, 0.0);
    if (m > 1) {
        ws_dual2 step = ws_d2_expm1(pw);
        for (j = 1; j < m; j++) {
            M[j] = ws_d2_add(M[j - 1], ws_d2_mul(E[j - 1], step));
            E[j] = ws_d2_addc(M[j], 1.0);
        }
    }
    for (j = 0; j < m; j++) {
        for (i = 0; i < 2 * npt; i++) {
            ws_dual2 dA = ws_d2_mul(s->PA_2, ws_d2_add(M[j], ws_d2_mul(E[j], g[i])));
            ws_dual2 P = ws_d2_add(s->PA_2, dA);
            ws_dual2 dp = ws_d2_mul(P, ws_d2_add(M[m - 1 - j], ws_d2_mul(E[m - 1 - j], gm[i])));
            /* the primal's quotients with r = 1/(d1 d2 d3) written as the
             * single divisions they stand for */
            ws_dual2 Q = ws_d2_add(ws_d2_mul(P, P), s->h2_2);
            ws_dual2 c = ws_d2_sqrt(ws_d2_mul(Q, s->invB_2));
            ws_dual2 d1 = ws_d2_add(c, s->cA_2), d2 = ws_d2_add(cp, c), d3 = ws_d2_mul(Q, P);
            ws_dual2 cc = ws_d2_div(ws_d2_mul(ws_d2_mul(dA, ws_d2_add(P, s->PA_2)), s->invB_2), d1);
            ws_dual2 u = ws_d2_add(up, ws_d2_div(ws_d2_mul(ws_d2_mul(dp, ws_d2_add(Pp, P)), s->invB_2),
                                                 d2));
            ws_dual t = ws_du_div2(ws_sens_n(s, ws_du_of2(u), ws_du_of2(cc)), d3);
            sum = ws_du_add(sum, ws_du_scale(t, wt[i < npt ? i : i - npt]));
        }
    }
    return ws_du_mul2(sum, ws_d2_mul(ws_d2_mul(W, s->h2_2), ws_d2_scale(Lh, 0.5 / (double)m)));
}

/*
 * F-hat = (1 - cos theta)/A^2 by the integral form of ws_orbit_F_integral,
 *   1 - cos theta = W h^2 I,  I = int_a^b f ds,  f = n(c)/(Q P),
 * s = log P, a = log P(A), b = log P(psi), Q = P^2 + h^2 = B c^2, on the
 * same rule (ws_orbit_gl_panels) with the nodes as there, in double.  The
 * partials of I by Leibniz's rule with the end points analytic:
 *   dI = f(b) db - f(a) da + int (df at fixed s) ds,
 * da = dP(A)^2/(2 P(A)^2), db = dP(psi)/P(psi).  At fixed s (P fixed) f
 * depends on h, k, l only (n(c) = k c^2 - c + l, no A): dc/dh =
 * h (1 - c^2)/(B c) = h u (1 + c)/(B c) with u = 1 - c, dn = (2kc - 1) dc
 * + c^2 dk + dl, dQ = 2h dh, so the integral of the partials is the rule
 * applied to df = dn/(Q P) - n dQ/(Q^2 P).  The end points' terms are taken
 * either so or as f(b) dL + (f(b) - f(a)) da, L = b - a = log1p(z) in dual
 * (z = (P(psi) - P(A))/P(A)), f(b) - f(a) = int f' ds by the rule (f' =
 * ((2kc - 1) P^2/(B c) - n (1 + 2 P^2/Q))/(Q P)), whichever has the smaller
 * terms: the first near tangency (da ~ 1/P(A)^2, f(a) << f(b)), the second
 * on a short interval (b -> a: the first's terms cancel to O(L)).
 * (Differentiating the rule with its nodes moving with A and h instead
 * gives terms f(s_i) da that cancel in the sum to f(a) da: near tangency
 * their rounding leaves an error ~eps f(b)/P(A)^2, up to 1e-7 of the
 * partials at A_max next to the saddle on the tangency limit.)
 * W and P = P(psi) are given as duals, cp = cos psi, up = 1 - cos psi,
 * nb = n(cos psi), sig_h = sigma-hat, Sp = P + P(A).
 */
static ws_dual ws_sens_F_leibniz(const ws_orbit *o, const ws_orbit_sens *s, ws_dual2 W, ws_dual2 P,
                                 double cp, double up, double nb, ws_dual2 sig_h, ws_dual2 Sp)
{
    ws_dual2 zh = ws_d2_div(ws_d2_mul(s->B_2, sig_h), ws_d2_mul(Sp, s->PA_2)); /* z/A^2 */
    ws_dual2 z = ws_d2_mul(s->A2_2, zh);
    ws_dual2 L = ws_d2_mul(s->A2_2, ws_d2_mul(zh, ws_d2_log1p_over(z)));
    const double PA = o->PA, Pp = P.v, invB = 1.0 / o->B;
    double pw, g[16], gm[16], E[64], M[64], sum[WS_NV] = { 0.0, 0.0, 0.0, 0.0, 0.0 }, sumJ = 0.0;
    double fa, fb, J, da[2], db[2], dL[2], e[2];
    ws_gl_rule r;
    int m, j, i, npt;
    const double *wt;
    ws_orbit_gl_panels(o, L.v, &r);
    m = r.m;
    npt = r.npt;
    wt = r.wt;
    pw = L.v / (double)m;
    ws_gl_offsets(&r, pw, g, gm, E, M);
    for (j = 0; j < m; j++) {
        for (i = 0; i < 2 * npt; i++) {
            double dA = PA * (M[j] + E[j] * g[i]);                        /* P - P(A) */
            double Pn = PA + dA;
            double dp = Pn * (M[m - 1 - j] + E[m - 1 - j] * gm[i]);       /* P(psi) - P */
            double Q = Pn * Pn + o->h2, c = sqrt(Q * invB);
            double cc = dA * (Pn + PA) * invB / (c + o->cA);              /* c - cos A */
            double u = up + dp * (Pp + Pn) * invB / (cp + c);             /* 1 - c */
            double n = ws_sens_n(s, ws_du_c(u), ws_du_c(cc)).v;
            double w = wt[i < npt ? i : i - npt] / (Q * Pn), kc = 2.0 * o->k * c - 1.0;
            sum[0] += w * n;
            sum[2] += w * (kc * (o->h * u * (1.0 + c) * invB / c) - 2.0 * o->h * n / Q);
            sum[3] += w * c * c;
            sum[4] += w;
            sumJ += w * (kc * (Pn * Pn * invB / c) - n * (1.0 + 2.0 * Pn * Pn / Q));
        }
    }
    pw *= 0.5;
    fa = o->nA / ((o->P2A + o->h2) * PA);
    fb = nb / ((Pp * Pp + o->h2) * Pp);
    J = pw * sumJ;
    da[0] = 0.5 * s->P2A.d[0] / o->P2A;
    da[1] = 0.5 * s->P2A.d[1] / o->P2A;
    db[0] = P.a / Pp;
    db[1] = P.h / Pp;
    dL[0] = L.a;
    dL[1] = L.h;
    for (i = 0; i < 2; i++)
        e[i] = fabs(fb * db[i]) + fabs(fa * da[i]) <= fabs(fb * dL[i]) + fabs(J * da[i])
                   ? fb * db[i] - fa * da[i]
                   : fb * dL[i] + J * da[i];
    return ws_du_mul2(ws_du_make(pw * sum[0], e[0], pw * sum[2] + e[1], pw * sum[3], pw * sum[4]),
                      ws_d2_div(ws_d2_mul(W, s->h2_2), s->A2_2));
}

/* Above this |d log P(A)^2| (in A or h) the integral form's partials are
 * taken by Leibniz's rule (ws_sens_F_leibniz): the moving nodes' rounding
 * error, about 5e-22 |d log P(A)^2| of the largest partial integrand
 * (measured on FINDINGS F20's model), stays below 1e-15 up to here. */
#define WS_SENS_LEIBNIZ 1e6

/* F-hat by the integral form with its partials: by Leibniz's rule near
 * tangency, where P(A) moves fast, else with the nodes moving with the end
 * points (on a short interval next to a zero of n, the fixed nodes'
 * partials would be a difference of terms each as large as the result's
 * scale). */
WS_NOINLINE ws_dual ws_sens_F_integral(const ws_orbit *o, const ws_orbit_sens *s, ws_dual2 W, ws_dual2 P,
                                 ws_dual2 cp, ws_dual2 up, double nb, ws_dual2 sig_h, ws_dual2 Sp)
{
    if (fabs(s->P2A.d[0]) > WS_SENS_LEIBNIZ * o->P2A || fabs(s->P2A.d[1]) > WS_SENS_LEIBNIZ * o->P2A)
        return ws_sens_F_leibniz(o, s, W, P, cp.v, up.v, nb, sig_h, Sp);
    return ws_sens_F_moving(o, s, W, cp, up, sig_h, Sp);
}

/* The partials of the period integrand f at the node ce = cos eps, se =
 * sin eps, sh2 = sin^2(eps/2) (psi = A ce); WHEELSET_OK, or EDOMAIN where
 * the dual values leave the orbit's domain (the primal decides the domain:
 * not seen). */
static int ws_sens_integrand_at(const ws_orbit *o, const ws_orbit_sens *s, double ce, double se, double sh2,
                     double df[WS_NP], double amp[WS_NP])
{
    ws_dual2 psi = ws_d2_scale(s->A_2, ce), x = ws_d2_scale(s->A_2, sh2), cp, sp, up, sx, cx, sig_h;
    ws_dual2 sig, P2, P, W, Sp, PP, Sw, a2, bma2, amc2;
    ws_dual cpd, a, bma, amc, beta, Fh, F, n, s2h, sth, kGc2, Gc2, D, g;
    double sv, cv;
    int i;
    sv = sin(psi.v);
    cv = cos(psi.v);
    sp = ws_d2_chain(psi, sv, cv);
    cp = ws_d2_chain(psi, cv, -sv);
    up = ws_d2_div(ws_d2_mul(sp, sp), ws_d2_addc(cp, 1.0));
    sv = sin(x.v);
    cv = cos(x.v);
    sx = ws_d2_chain(x, sv, cv);
    cx = ws_d2_chain(x, cv, -sv);
    /* sin(A (1 + ce)) = sin(A + psi) = sin A cos psi + cos A sin psi */
    sig_h = ws_d2_scale(ws_d2_mul(ws_d2_mul(ws_d2_sin_over(s->A_2, sh2, sx.v, cx.v), cx),
                                  ws_d2_sin_over(s->A_2, 1.0 + ce, s->sA.v * cp.v + s->cA.v * sp.v,
                                                 s->cA.v * cp.v - s->sA.v * sp.v)),
                        2.0);
    sig = ws_d2_mul(s->A2_2, sig_h);
    P2 = ws_d2_add(s->P2A_2, ws_d2_mul(s->B_2, sig));
    if (!(P2.v > 0.0) || !(cp.v > 0.0))
        return WHEELSET_EDOMAIN;
    P = ws_d2_sqrt(P2);
    W = ws_d2_div(P, cp);
    Sp = ws_d2_add(P, s->PA_2);
    PP = ws_d2_mul(P, s->PA_2);
    Sw = ws_d2_add(W, s->WA_2);
    a2 = ws_d2_div(W, ws_d2_mul(Sp, PP));
    bma2 = ws_d2_div(ws_d2_mul(W, ws_d2_div(ws_d2_mul(s->B_2, ws_d2_add(ws_d2_mul(ws_d2_mul(sp, sp), s->P2A_2),
                                                                        ws_d2_mul(s->sA_2, s->sA_2))),
                                            ws_d2_addc(PP, 1.0))),
                     ws_d2_mul(ws_d2_mul(Sp, PP), ws_d2_add(s->h2_2, PP)));
    amc2 = ws_d2_neg(ws_d2_div(
        ws_d2_add(ws_d2_mul(ws_d2_mul(cp, W), s->uA_2), ws_d2_mul(ws_d2_mul(s->cA_2, s->WA_2), up)),
        ws_d2_mul(ws_d2_mul(ws_d2_mul(ws_d2_mul(cp, cp), ws_d2_mul(s->cA_2, s->cA_2)), s->WA_2),
                  ws_d2_mul(Sp, Sw))));
    {
        /* sin(A - x) = sin A cos x - cos A sin x (x <= A/2: no cancellation) */
        ws_dual2 dc = ws_d2_scale(ws_d2_mul(ws_d2_sub(ws_d2_mul(s->sA_2, cx), ws_d2_mul(s->cA_2, sx)), sx),
                                  2.0);
        n = ws_sens_n(s, ws_du_of2(up), ws_du_of2(dc));
    }
    a = ws_du_mul2(s->kl, a2);
    bma = ws_du_mul2(s->l, bma2);
    amc = ws_du_of2(amc2);
    beta = ws_du_add(ws_du_add(a, bma), amc);
    if (a.v + bma.v - amc.v <= WS_BETA_COND * beta.v) {
        ws_dual2 qh = ws_d2_div(ws_d2_mul(s->h_2, ws_d2_div(ws_d2_mul(s->B_2, sig_h), Sp)),
                                ws_d2_add(s->h2_2, PP));
        ws_dual2 q = ws_d2_mul(s->A2_2, qh);
        ws_dual2 t = ws_d2_mul(ws_d2_mul(ws_d2_mul(s->A2_2, s->A2_2), ws_d2_mul(ws_d2_mul(qh, qh), qh)),
                               ws_d2_phi(q));
        Fh = ws_du_add(ws_du_mul2(beta, ws_d2_mul(sig_h, s->h2_2)),
                       ws_du_mul2(s->l, ws_d2_mul(ws_d2_div(W, s->h_2), t)));
    } else {
        Fh = ws_sens_F_integral(o, s, W, P, cp, up, n.v, sig_h, Sp);
    }
    cpd = ws_du_of2(cp);
    F = ws_du_mul2(Fh, s->A2_2);
    if (!(F.v > 0.0) || !(F.v < 1.0))
        return WHEELSET_EDOMAIN;
    s2h = ws_du_mul(Fh, ws_du_csub(2.0, F));
    sth = ws_du_sqrt(s2h);
    kGc2 = ws_du_add(n, ws_du_mul2(F, cp));
    Gc2 = ws_sens_gc2(s, ws_du_of2(up), cpd, F);
    {
        ws_dual2 cp2 = ws_d2_mul(cp, cp);
        D = ws_du_add(ws_du_mul2(ws_du_mul(Gc2, kGc2), ws_d2_div(s->h2_2, ws_d2_mul(cp2, cp2))),
                      ws_du_mul2(s2h, ws_d2_mul(s->A2_2, ws_d2_mul(W, W))));
    }
    g = ws_du_div2(ws_du_mul2(D, cp), W);
    g = ws_du_div(g, sth);
    for (i = 0; i < WS_NP; i++)
        df[i] = g.d[i] * se;
    if (amp) {
        /* |d log D/dF| + |d log sin theta/dF| (D = Gc2 kGc2 h^2/cos^4 psi +
         * sin^2 theta W^2, kGc2 = n + cos psi F, Gc2 = .. - cos psi F): g's
         * partials carry F's partials times each, and cancel to their
         * difference (see ws_sens_noise) */
        double aF = (cpd.v * (fabs(kGc2.v) + fabs(Gc2.v)) * o->h2 / (cpd.v * cpd.v * cpd.v * cpd.v)
                     + 2.0 * fabs(1.0 - F.v) * W.v * W.v) * F.v / D.v
                    + fabs(1.0 - F.v) / (2.0 - F.v);
        for (i = 0; i < WS_NP; i++)
            amp[i] = fabs(g.v * se) * fabs(Fh.d[i] / Fh.v) * aF;
    }
    return WHEELSET_OK;
}

/* The partials of the integrand's limit at eps = 0,
 * f(0) = h cos A G(A) sqrt(n(cos A) A/sin A) (ws_orbit_physical). */
static void ws_sens_integrand0(const ws_orbit_sens *s, double df[WS_NP])
{
    ws_dual GA = ws_du_div(s->uA.v <= 0.5 ? ws_du_sub(s->oml, s->uA) : ws_du_sub(s->cA, s->l),
                           ws_du_mul(s->cA, s->cA));
    ws_dual f = ws_du_mul(ws_du_mul(ws_du_mul(s->h, s->cA), GA),
                          ws_du_sqrt(ws_du_mul(s->nA, ws_du_x_over_sin(s->A, s->sA.v, s->cA.v))));
    int i;
    for (i = 0; i < WS_NP; i++)
        df[i] = f.d[i];
}

/* The period integrand at a node (ws_orbit_integrand_at) and, when o->sens is set,
 * its partials in f[1..4]. */
int ws_quad_integrand_at(const ws_orbit *o, double ce, double se, double sh2, double f[WS_NV])
{
    int rc = ws_orbit_integrand_at(o, ce, se, sh2, &f[0], NULL, NULL);
    if (rc != WHEELSET_OK || !o->sens)
        return rc;
    return ws_sens_integrand_at(o, o->sens, ce, se, sh2, &f[1], NULL);
}

/* ws_quad_integrand_at at any eps in [0, pi/2] (the trigonometry of ws_orbit_integrand). */
int ws_quad_integrand(const ws_orbit *o, double eps, double f[WS_NV])
{
    double sh = sin(0.5 * eps);
    return ws_quad_integrand_at(o, cos(eps), sin(eps), sh * sh, f);
}

/* The partials' sums have settled when every error estimate err[1..4]
 * (difference of successive sums, or |Kronrod - Gauss|) is at most tol of
 * the largest |val[1..4]| (geometric convergence, as for the period). */
int ws_sens_small(const double val[WS_NV], const double err[WS_NV], double tol)
{
    double big = 0.0, e = 0.0;
    int i;
    for (i = 1; i < WS_NV; i++) {
        if (!ws_finite(val[i]) || !ws_finite(err[i]))
            return 0;
        if (fabs(val[i]) > big)
            big = fabs(val[i]);
        if (err[i] > e)
            e = err[i];
    }
    return e <= tol * big;
}

/* The partials at the predicate's samples (ws_orbit_physical): the end
 * value at eps = 0, the top and the 7 interior nodes; sets up *os. */
int ws_sens_samples(const ws_orbit *o, ws_orbit_sens *os, ws_samples *smp)
{
    long j;
    int rc;
    ws_sens_setup(o, os);
    ws_sens_integrand0(os, smp->d0);
    rc = ws_sens_integrand_at(o, os, 0.0, 1.0, 0.5, smp->dtop, NULL); /* psi = 0, x = A/2 */
    for (j = 1; j < WS_NSAMPLE && rc == WHEELSET_OK; j++) {
        const double *t = ws_trap_node(j - 1);
        rc = ws_sens_integrand_at(o, os, t[0], t[1], t[2], smp->df[j - 1], NULL);
    }
    return rc;
}

/* ------------------------------------------------------------------------
 * Sensitivities of the period and the wavelength.
 * ------------------------------------------------------------------------ */

/* The partials' promised accuracy (the header's), relative to the largest;
 * the relative rounding error u of the dual evaluation at a node assumed by
 * ws_sens_noise; the intervals of its trapezoidal sum. */
#define WS_SENS_ACCURACY 1e-11
#define WS_SENS_ROUND (2.0 * DBL_EPSILON)
#define WS_SENS_NOISE_NODES 16

/*
 * An estimate of the rounding error of the partials (A, h, k, l) of |V| T.
 * The integrand g = cos psi D/(sin theta W) depends on F = 1 - cos theta
 * through D = Gc2 kGc2 h^2/cos^4 psi + sin^2 theta W^2 (kGc2 = n + cos psi F,
 * Gc2 = .. - cos psi F) and sin theta = sqrt(F (2 - F)), so its partial in p
 * carries F_p (d log D/dF - d log sin theta/dF): the two terms, each
 * ~1/(2F), cancel to ~1e-8 of themselves where the orbit runs along the
 * saddle on the tangency limit (cos psi F - n (1 - F) ~ 1e-6 cos psi F at
 * A_max there), while F_p/F, ~c^2/n(c) with n(c) ~ 1e-16 at the
 * tangency's c = h/sqrt(1 + h^2), reaches 1e9.  Formed in double, the
 * partial at a node then carries an error of about u |g| |F-hat_p/F-hat|
 * (|F d log D/dF| + |F d log sin theta/dF|) (ws_sens_integrand_at's amp,
 * F-hat = F/A^2 so that the orbit's own A^2 does not count): measured as the
 * jitter of the partial integrand between nodes 1e-8 apart, 1 eps amp.  The
 * estimate is the sum of u amp (u = 2 eps), not assuming any averaging
 * between nodes, over eps in [0, pi/2] by the trapezoidal rule on
 * WS_SENS_NOISE_NODES intervals, in t with eps = lam sinh t across the
 * turning point's boundary layer of width lam (ws_orbit_layer) as the
 * quadrature does, times 4 as the period.  Against 132 mpmath references at
 * and next to A_max on that family (dT/dA, dT/dk) the actual error was at
 * most 0.45 of it.  Only for turning points within 1e-3 of tangency
 * (o->tangent: F_p/F large needs F dominated by the integral's 1/P(A)
 * end); elsewhere noise[] = 0 (on 3,000 random box models and 1,000 of the
 * family at four amplitudes the estimate stayed below 5e-14 of the largest
 * partial there); nodes outside the dual domain are left out.  Cost:
 * 16 nodes of the sensitivities.
 */
static void ws_sens_noise(const ws_orbit *o, const ws_orbit_sens *os, double noise[WS_NP])
{
    double lam, top, step, df[WS_NP], amp[WS_NP];
    int j, i;
    for (i = 0; i < WS_NP; i++)
        noise[i] = 0.0;
    if (!o->tangent)
        return;
    lam = ws_orbit_layer(o);
    if (!(lam < WS_SINH_LAMBDA))
        lam = 0.0;
    top = lam > 0.0 ? asinh(0.5 * WS_PI / lam) : 0.5 * WS_PI;
    step = top / (double)WS_SENS_NOISE_NODES;
    for (j = 1; j <= WS_SENS_NOISE_NODES; j++) {
        double t = step * (double)j, eps = lam > 0.0 ? lam * sinh(t) : t, sh, w;
        if (j == WS_SENS_NOISE_NODES)
            eps = 0.5 * WS_PI;
        w = step * (lam > 0.0 ? lam * cosh(t) : 1.0) * (j == WS_SENS_NOISE_NODES ? 0.5 : 1.0);
        sh = sin(0.5 * eps);
        if (ws_sens_integrand_at(o, os, cos(eps), sin(eps), sh * sh, df, amp) == WHEELSET_OK)
            for (i = 0; i < WS_NP; i++)
                noise[i] += 4.0 * WS_SENS_ROUND * w * amp[i];
    }
}

/* Whether the partials X[1..4] of the orbit o (its sensitivities os, set up
 * by ws_sens_samples) are within their promised accuracy by ws_sens_noise's
 * estimate of their rounding error: the quadrature's last step. */
int ws_sens_accurate(const ws_orbit *o, const ws_orbit_sens *os, const double X[WS_NV])
{
    double noise[WS_NP], big = 0.0, e = 0.0;
    int i;
    ws_sens_noise(o, os, noise);
    for (i = 0; i < WS_NP; i++) {
        if (fabs(X[i + 1]) > big)
            big = fabs(X[i + 1]);
        if (noise[i] > e)
            e = noise[i];
    }
    return e <= WS_SENS_ACCURACY * big;
}

/* |V| T and its partials in (A, h, k, l) for any finite A, the case split of
 * ws_period_any (T even in A: the A partial is odd). */
static int ws_period_any_sens(const wheelset_model *m, double A, double X[WS_NV])
{
    double a = fabs(A), X0 = ws_period_scaled0(m), kl = ws_kl(m), one_l = 1.0 - m->l;
    int rc;
    if (a != 0.0 && !ws_amplitude_negligible(m, a)) {
        rc = ws_period_quad(m, a, X, 1);
    } else if (a >= WS_UNSEEN_AMPLITUDE) {
        /* T(A) = T(0) to rounding, but dT/dA = -T(0) (3 mu/omega^2 + nu) A/4
         * need not be negligible against the other partials: the quadrature's
         * partials (the period keeps its shortcut value) */
        rc = ws_period_quad(m, a, X, 1);
        X[0] = X0;
    } else {
        /* A = 0 or below the evaluated range: Lorant's 2 pi h (1 - l)
         * sqrt(k - 1 + l) and its partials; dT/dA = -T(0) (3 mu/omega^2 + nu)
         * A/4 to O(A^3) (0 at A = 0; below 1e-120 T(0) here in the box) */
        double muw, nu;
        ws_mu_nu(m->l, one_l, kl, m->h * m->h, &muw, &nu);
        X[0] = X0;
        X[1] = a == 0.0 ? 0.0 : -0.25 * X0 * (3.0 * muw + nu) * a;
        X[2] = X0 / m->h;
        X[3] = 0.5 * X0 / kl;
        X[4] = X0 * (0.5 / kl - 1.0 / one_l);
        rc = WHEELSET_OK;
    }
    if (rc == WHEELSET_OK && A < 0.0)
        X[1] = -X[1];
    return rc;
}

/* Where the partials have not settled (ENOCONV): the value's own refusal,
 * if it refuses (EDOMAIN for a T that overflows), else ENOCONV. */
static int ws_partials_refusal(int rc_value)
{
    return rc_value != WHEELSET_OK ? rc_value : WHEELSET_ENOCONV;
}

/*
 * Method: |V| T depends on (A, h, k, l) only, so dT/dV = -T/V exactly; the
 * other partials are differentiated under the integral sign: the integrand
 * of wheelset_period in forward-mode dual arithmetic (src/dual.h) at the
 * same nodes, summed with the same weights (ws_period_quad; the sinh-map
 * parameter held fixed), written with the orbit's powers of A taken out so
 * that no derivative cancels (see ws_sens_integrand_at).  The domain decision is
 * wheelset_period's own (same EDOMAIN), and T is bit-identical to it.  The
 * partials' sums must settle too: after the period has, the trapezoidal rule
 * halves on (at most 128 intervals) and Gauss-Kronrod bisects on (at most
 * 32 panels) until their error estimates are below 1e-9 of the largest
 * partial, else ENOCONV; ENOCONV too where ws_sens_noise's estimate of
 * their rounding error exceeds 1e-11 of the largest (the saddle on the
 * tangency limit at A_max).  |A| below the period's shortcut (T = T(0)): T(0),
 * partials from the quadrature (A >= 1e-150) or Lorant's closed form
 * (A = 0: dT/dA = 0).
 * Errors: EINVAL for NULL, non-finite A or a non-physical model; EDOMAIN as
 * wheelset_period (V = 0, |A| above A_max, overflow of T or a partial);
 * ENOCONV as wheelset_period, or when the partials do not settle (where
 * they do not, wheelset_period's own code is returned if it refuses: its
 * EDOMAIN for a T that overflows wins over the partials' ENOCONV).
 * Work: that of wheelset_period plus one dual evaluation per quadrature
 * node (and per partial-only halving/panel), and 16 for the estimate.
 */
int wheelset_period_sens(const wheelset_model *m, double A, double *T, double dT[5])
{
    double X[WS_NV], aV, v, d[5], t;
    int rc, i;
    if (wheelset_model_check(m) != WHEELSET_OK || !T || !dT || !ws_finite(A))
        return WHEELSET_EINVAL;
    if (m->V == 0.0)
        return WHEELSET_EDOMAIN;
    rc = ws_period_any_sens(m, A, X);
    if (rc == WHEELSET_ENOCONV) /* the period's own refusal comes first */
        rc = ws_partials_refusal(wheelset_period(m, A, &t));
    if (rc != WHEELSET_OK)
        return rc;
    aV = fabs(m->V);
    v = X[0] / aV;
    for (i = 0; i < 4; i++)
        d[i] = X[i + 1] / aV;
    d[4] = -v / m->V;
    if (!ws_normal(v) || !ws_all_finite(d, 5))
        return WHEELSET_EDOMAIN;
    *T = v;
    for (i = 0; i < 5; i++)
        dT[i] = d[i];
    return WHEELSET_OK;
}

/*
 * Method: lambda = (d/h) X(A, h, k, l), X = |V| T of wheelset_period_sens,
 * with h = tan alpha, k = R/(d h), l = r sin alpha/d
 * (wheelset_model_from_geometry), by the chain rule:
 *   dl/dA = (d/h) X_A,   dl/dR = X_k/h^2,   dl/dr = cos alpha X_l,
 *   dl/dd = (X - k X_k - l X_l)/h,
 *   dl/dalpha = (d/h^2) ((1 + h^2)(h X_h - X - k X_k) + l X_l),
 *   dl/dv = 0 (lambda does not depend on v; v = 0 allowed).
 * Special cases and errors as wheelset_wavelength (EINVAL as
 * wheelset_model_from_geometry), and ENOCONV as wheelset_period_sens.
 */
int wheelset_wavelength_sens(const wheelset_geometry *g, double A, double *lambda, double dl[6])
{
    wheelset_model m;
    double X[WS_NV], h, d, v, r[6], t;
    int rc;
    if (!lambda || !dl || !ws_finite(A) || wheelset_model_from_geometry(g, &m) != WHEELSET_OK)
        return WHEELSET_EINVAL;
    rc = ws_period_any_sens(&m, A, X);
    if (rc == WHEELSET_ENOCONV) /* the wavelength's own refusal comes first */
        rc = ws_partials_refusal(wheelset_wavelength(g, A, &t));
    if (rc != WHEELSET_OK)
        return rc;
    h = m.h;
    d = g->d;
    v = d / h * X[0];
    r[0] = d / h * X[1];
    r[1] = X[3] / (h * h);
    r[2] = d / (h * h) * ((1.0 + h * h) * ((h * X[2] - X[0]) - m.k * X[3]) + m.l * X[4]);
    r[3] = cos(g->alpha) * X[4];
    r[4] = ((X[0] - m.k * X[3]) - m.l * X[4]) / h;
    r[5] = 0.0;
    if (!ws_normal(v) || !ws_all_finite(r, 6))
        return WHEELSET_EDOMAIN;
    *lambda = v;
    for (rc = 0; rc < 6; rc++)
        dl[rc] = r[rc];
    return WHEELSET_OK;
}

/* period.c - exact hunting period, kinematic wavelength, largest closed
 * amplitude and the two conicities (ERRATA, "Exact period"; API.md, "Beyond
 * the thesis").  The period is a quadrature on the first integral
 * (src/invariant.c), independent of the integrators. */
#include "internal.h"

#define WS_PI 3.14159265358979323846

/* Below this |A| the period is 2 pi/omega to rounding (A^2 < 1e-40). */
#define WS_TINY_AMPLITUDE 1e-20
/* Relative agreement of two successive trapezoidal sums (N and 2N
 * intervals).  The convergence is geometric in N, so the error of the 2N sum
 * is about the square of this difference: see WS_QUAD_TOL in the Accuracy
 * note of wheelset_period for the validation. */
#define WS_QUAD_TOL 1e-9
/* Interval limit of the trapezoidal rule on [0, pi/2] (2^16). */
#define WS_QUAD_NMAX 65536L
/* Intervals of the first trapezoidal sum, whose margins are kept. */
#define WS_NSAMPLE 8
/* Nodes with tabulated trigonometry: those of the sums with 8 ... 64
 * intervals. */
#define WS_NTABLE 63
/* Golden-section steps of the margin refinement: the bracket of width
 * pi/8 shrinks to 1e-9 rad. */
#define WS_GOLDEN_STEPS 42

/* cos eps, sin eps, sin^2(eps/2) of the interior trapezoidal nodes eps on
 * [0, pi/2], in the order they are used: k pi/16 (k = 1..7), then the new
 * nodes k pi/32, k pi/64, k pi/128 (k odd); correctly rounded (40-digit
 * mpmath). */
static const double ws_nodes[WS_NTABLE][3] = {
    { 0.9807852804032304, 0.19509032201612828, 0.009607359798384776 },
    { 0.9238795325112867, 0.3826834323650898, 0.038060233744356624 },
    { 0.8314696123025452, 0.5555702330196022, 0.08426519384872738 },
    { 0.7071067811865476, 0.7071067811865476, 0.14644660940672624 },
    { 0.5555702330196022, 0.8314696123025452, 0.22221488349019888 },
    { 0.3826834323650898, 0.9238795325112867, 0.30865828381745514 },
    { 0.19509032201612828, 0.9807852804032304, 0.40245483899193585 },
    { 0.9951847266721969, 0.0980171403295606, 0.002407636663901557 },
    { 0.9569403357322088, 0.2902846772544624, 0.021529832133895567 },
    { 0.881921264348355, 0.47139673682599764, 0.05903936782582248 },
    { 0.773010453362737, 0.6343932841636455, 0.11349477331863152 },
    { 0.6343932841636455, 0.773010453362737, 0.18280335791817726 },
    { 0.47139673682599764, 0.881921264348355, 0.26430163158700115 },
    { 0.2902846772544624, 0.9569403357322088, 0.3548576613727688 },
    { 0.0980171403295606, 0.9951847266721969, 0.4509914298352197 },
    { 0.9987954562051724, 0.049067674327418015, 0.0006022718974138037 },
    { 0.989176509964781, 0.14673047445536175, 0.005411745017609514 },
    { 0.970031253194544, 0.2429801799032639, 0.014984373402728004 },
    { 0.9415440651830208, 0.33688985339222005, 0.02922796740848961 },
    { 0.9039892931234433, 0.4275550934302821, 0.04800535343827833 },
    { 0.8577286100002721, 0.5141027441932218, 0.07113569499986397 },
    { 0.8032075314806449, 0.5956993044924334, 0.09839623425967754 },
    { 0.7409511253549591, 0.6715589548470184, 0.12952443732252045 },
    { 0.6715589548470184, 0.7409511253549591, 0.1642205225764908 },
    { 0.5956993044924334, 0.8032075314806449, 0.20215034775378332 },
    { 0.5141027441932218, 0.8577286100002721, 0.24294862790338914 },
    { 0.4275550934302821, 0.9039892931234433, 0.28622245328485896 },
    { 0.33688985339222005, 0.9415440651830208, 0.33155507330389 },
    { 0.2429801799032639, 0.970031253194544, 0.37850991004836804 },
    { 0.14673047445536175, 0.989176509964781, 0.4266347627723191 },
    { 0.049067674327418015, 0.9987954562051724, 0.475466162836291 },
    { 0.9996988186962042, 0.024541228522912288, 0.00015059065189788995 },
    { 0.9972904566786902, 0.07356456359966743, 0.001354771660654892 },
    { 0.99247953459871, 0.1224106751992162, 0.003760232700645001 },
    { 0.9852776423889412, 0.17096188876030122, 0.007361178805529378 },
    { 0.9757021300385286, 0.2191012401568698, 0.012148934980735727 },
    { 0.9637760657954398, 0.26671275747489837, 0.018111967102280066 },
    { 0.9495281805930367, 0.31368174039889146, 0.025235909703481666 },
    { 0.9329927988347388, 0.35989503653498817, 0.033503600582630556 },
    { 0.9142097557035307, 0.40524131400498986, 0.042895122148234675 },
    { 0.8932243011955153, 0.4496113296546066, 0.05338784940224234 },
    { 0.8700869911087115, 0.49289819222978404, 0.0649565044456443 },
    { 0.8448535652497071, 0.5349976198870973, 0.07757321737514647 },
    { 0.8175848131515837, 0.5758081914178453, 0.09120759342420816 },
    { 0.7883464276266062, 0.6152315905806268, 0.10582678618669687 },
    { 0.7572088465064846, 0.6531728429537768, 0.12139557674675773 },
    { 0.7242470829514669, 0.6895405447370669, 0.13787645852426653 },
    { 0.6895405447370669, 0.7242470829514669, 0.15522972763146653 },
    { 0.6531728429537768, 0.7572088465064846, 0.17341357852311162 },
    { 0.6152315905806268, 0.7883464276266062, 0.1923842047096866 },
    { 0.5758081914178453, 0.8175848131515837, 0.21209590429107736 },
    { 0.5349976198870973, 0.8448535652497071, 0.2325011900564514 },
    { 0.49289819222978404, 0.8700869911087115, 0.253550903885108 },
    { 0.4496113296546066, 0.8932243011955153, 0.2751943351726967 },
    { 0.40524131400498986, 0.9142097557035307, 0.29737934299750507 },
    { 0.35989503653498817, 0.9329927988347388, 0.32005248173250594 },
    { 0.31368174039889146, 0.9495281805930367, 0.34315912980055424 },
    { 0.26671275747489837, 0.9637760657954398, 0.3666436212625508 },
    { 0.2191012401568698, 0.9757021300385286, 0.3904493799215651 },
    { 0.17096188876030122, 0.9852776423889412, 0.41451905561984936 },
    { 0.1224106751992162, 0.99247953459871, 0.4387946624003919 },
    { 0.07356456359966743, 0.9972904566786902, 0.4632177182001663 },
    { 0.024541228522912288, 0.9996988186962042, 0.48772938573854385 },
};

/* The orbit through (A, 0), 0 < A, and the values at its turning point. */
typedef struct ws_orbit {
    double h, k, l, h2, B;
    double A;
    double cA, sA, PA, WA; /* cos A, sin A, P(A) = cos A W(A), W(A) */
} ws_orbit;

/* q - atan q, without cancellation for small |q|. */
static double ws_q_minus_atan(double q)
{
    double q2, t, s;
    int n;
    if (fabs(q) >= 0.125)
        return q - atan(q);
    /* q^3/3 - q^5/5 + ...: |q|^2 < 1/64, 10 terms reach 2^-120 relative. */
    q2 = q * q;
    s = 0.0;
    for (n = 10; n >= 1; n--) {
        t = 1.0 / (double)(2 * n + 1);
        s = t - q2 * s;
    }
    return q * q2 * s;
}

/*
 * The point of the upper half (theta >= 0) of the orbit at psi in [0, A],
 * given cos psi, sin psi and ss = sin(A - psi) sin(A + psi) = sin^2 A -
 * sin^2 psi, formed by the caller without cancellation.  F = 1 - cos theta
 * is formed from the invariant as a sum of differences between psi and A,
 * see wheelset_period.  On success: *rate = sin(theta) W/(cos psi D)
 * (= sin(theta) S/|V|) and *margin = the smaller of the apex
 * (k - Delta - |Sigma|) and base (Delta - |Sigma|) margins, > 0 inside the
 * physical region.  EDOMAIN: outside the tangency domain, F not in (0, 1),
 * D <= 0.
 */
static int ws_orbit_point(const ws_orbit *o, double cp, double sp, double ss, double *rate,
                          double *margin)
{
    double ahs, P2, P, W, sumP, PP, sumW, dP, q, brk, F, s2, st, ct, G, D, Sig, Del, mA, mB;
    ahs = o->h * fabs(sp);
    P2 = (cp - ahs) * (cp + ahs);
    if (!(P2 > 0.0) || !(cp > 0.0))
        return WHEELSET_EDOMAIN;
    P = sqrt(P2);
    W = P / cp;
    sumP = P + o->PA;
    PP = P * o->PA;
    sumW = W + o->WA;
    dP = o->B * ss / sumP; /* P(psi) - P(A) */
    q = o->h * dP / (o->h2 + PP);
    brk = o->k * W / (sumP * PP) + o->l * o->B * W / ((o->h2 + PP) * sumP * PP)
          - 1.0 / (o->cA * o->cA * cp * cp * sumW * o->WA);
    F = ss * o->h2 * brk + (o->l * W / o->h) * ws_q_minus_atan(q);
    if (!(F > 0.0) || !(F < 1.0))
        return WHEELSET_EDOMAIN;
    s2 = F * (2.0 - F);
    st = sqrt(s2);
    ct = 1.0 - F;
    G = (ct * cp - o->l) / (cp * cp);
    D = G * (o->k - G) * o->h2 + s2 * W * W;
    if (!(D > 0.0))
        return WHEELSET_EDOMAIN;
    Sig = st / (o->h * W);
    Del = (ct * cp - o->l - o->k * o->h2 * sp * sp) / P2;
    mA = o->k - Del - Sig;
    mB = Del - Sig;
    *margin = mA < mB ? mA : mB;
    *rate = st * W / (cp * D);
    if (!(*rate > 0.0))
        return WHEELSET_EDOMAIN;
    return WHEELSET_OK;
}

/* The integrand A sin(eps)/(sin theta S/|V|) at the node eps with
 * ce = cos eps, se = sin eps, sh2 = sin^2(eps/2), and the margin there:
 * psi = A ce, A - psi = 2 A sh2, sin(A + psi) = sin A cos psi + cos A sin psi
 * (two positive terms). */
static int ws_orbit_node3(const ws_orbit *o, double ce, double se, double sh2, double *f,
                          double *margin)
{
    double psi = o->A * ce, cp = cos(psi), sp = sin(psi), rate, v;
    double ss = sin(2.0 * o->A * sh2) * (o->sA * cp + o->cA * sp);
    int rc = ws_orbit_point(o, cp, sp, ss, &rate, margin);
    if (rc != WHEELSET_OK)
        return rc;
    v = o->A * se / rate;
    if (!ws_finite(v))
        return WHEELSET_EDOMAIN;
    *f = v;
    return WHEELSET_OK;
}

/* ws_orbit_node3 at any eps in [0, pi/2]. */
static int ws_orbit_node(const ws_orbit *o, double eps, double *f, double *margin)
{
    double sh = sin(0.5 * eps);
    return ws_orbit_node3(o, cos(eps), sin(eps), sh * sh, f, margin);
}

/* Golden-section search for the smallest apex/base margin of the orbit for
 * eps in [a, b]: EDOMAIN as soon as a margin is negative. */
static int ws_golden_margin(const ws_orbit *o, double a, double b)
{
    const double g = 0.38196601125010515; /* (3 - sqrt 5)/2 */
    double x1, x2, f1, f2, dummy;
    int it, rc;
    x1 = a + g * (b - a);
    x2 = b - g * (b - a);
    rc = ws_orbit_node(o, x1, &dummy, &f1);
    if (rc == WHEELSET_OK)
        rc = ws_orbit_node(o, x2, &dummy, &f2);
    for (it = 0; rc == WHEELSET_OK && it < WS_GOLDEN_STEPS; it++) {
        if (!(f1 >= 0.0) || !(f2 >= 0.0))
            return WHEELSET_EDOMAIN;
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = a + g * (b - a);
            rc = ws_orbit_node(o, x1, &dummy, &f1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = b - g * (b - a);
            rc = ws_orbit_node(o, x2, &dummy, &f2);
        }
    }
    if (rc != WHEELSET_OK)
        return rc;
    if (!(f1 >= 0.0) || !(f2 >= 0.0))
        return WHEELSET_EDOMAIN;
    return WHEELSET_OK;
}

/*
 * The apex/base margins along the orbit between the samples marg[s] at
 * eps = s step, s = 0..8 (s = 0: the turning point (A, 0), s = 8: the top
 * (0, theta_top)).  Around the smallest sample the minimum is located by
 * golden-section search between its neighbours.  The ends are critical
 * points of the margin as a function of eps (it is even about eps = 0 and
 * eps = pi/2): when an end is the smallest sample, one probe at step/8 from
 * it tells a local minimum (done, the common case: one extra evaluation)
 * from a local maximum with a dip beside it (searched).
 */
static int ws_refine_margin(const ws_orbit *o, const double marg[WS_NSAMPLE + 1], double step)
{
    double probe, dummy, e;
    int s, smin = 0, rc;
    for (s = 1; s <= WS_NSAMPLE; s++)
        if (marg[s] < marg[smin])
            smin = s;
    if (smin == 0 || smin == WS_NSAMPLE) {
        e = smin == 0 ? 0.125 * step : 0.5 * WS_PI - 0.125 * step;
        rc = ws_orbit_node(o, e, &dummy, &probe);
        if (rc != WHEELSET_OK)
            return rc;
        if (!(probe >= 0.0))
            return WHEELSET_EDOMAIN;
        if (probe >= marg[smin])
            return WHEELSET_OK;
        if (smin == 0)
            return ws_golden_margin(o, 0.0, step);
        return ws_golden_margin(o, 0.5 * WS_PI - step, 0.5 * WS_PI);
    }
    return ws_golden_margin(o, (double)(smin - 1) * step,
                            smin + 1 == WS_NSAMPLE ? 0.5 * WS_PI : (double)(smin + 1) * step);
}

/*
 * |V| T of the orbit through (A, 0), A > 0 (a function of h, k, l only), and
 * the number of integrand nodes used.  EDOMAIN when the orbit is not closed
 * inside the physical region (see wheelset_max_amplitude), ENOCONV when the
 * midpoint sums do not settle within WS_QUAD_NMAX nodes.
 */
static int ws_period_scaled(const wheelset_model *m, double A, double *VT, long *nodes)
{
    ws_orbit o;
    double ahs, P2, rate, margin, G, DA, DelA, sum, sum4, Mold, Mnew, step, f, disc, cs;
    double Q, f0, ftop, ends, marg[WS_NSAMPLE + 1];
    long N, j, t;
    int rc;
    o.h = m->h;
    o.k = m->k;
    o.l = m->l;
    o.h2 = m->h * m->h;
    o.B = 1.0 + o.h2;
    o.A = A;
    if (!(A < WS_PI_2))
        return WHEELSET_EDOMAIN;
    o.cA = cos(A);
    o.sA = sin(A);
    /* closed: below the saddles (psi_s, 0) of wheelset_saddles, where they
     * exist (the separatrix), cos psi_s = (1 + sqrt(1 - 4kl))/(2k) */
    disc = 1.0 - 4.0 * o.k * o.l;
    if (disc > 0.0) {
        cs = (1.0 + sqrt(disc)) / (2.0 * o.k);
        if (cs > 0.0 && cs < 1.0 && cs > 2.0 * o.l && cs * cs * o.B > o.h2 && !(o.cA > cs))
            return WHEELSET_EDOMAIN;
    }
    /* and inside tangency */
    ahs = o.h * o.sA;
    P2 = (o.cA - ahs) * (o.cA + ahs);
    if (!(P2 > 0.0) || !(o.cA > 0.0))
        return WHEELSET_EDOMAIN;
    o.PA = sqrt(P2);
    o.WA = o.PA / o.cA;
    /* turning point (A, 0): Sigma = 0, D = G (k - G) h^2 */
    G = (o.cA - o.l) / (o.cA * o.cA);
    DA = G * (o.k - G) * o.h2;
    DelA = (o.cA - o.l - o.k * o.h2 * o.sA * o.sA) / P2;
    if (!(DA > 0.0) || !(DelA >= 0.0) || !(o.k - DelA >= 0.0))
        return WHEELSET_EDOMAIN;
    marg[0] = DelA < o.k - DelA ? DelA : o.k - DelA;
    /* the integrand at eps = 0, its limit: with F = 1 - cos theta ~
     * sin(A - psi) sin(A + psi) Q, A - psi ~ A eps^2/2 and
     * Q = h^2 bracket(psi = A) (see wheelset_period),
     * f(0) = A cos A D_A/(W_A sqrt(A sin 2A Q)) */
    Q = o.h2 * (o.k * o.WA / (2.0 * P2 * o.PA)
                + o.l * o.B * o.WA / ((o.h2 + P2) * 2.0 * P2 * o.PA)
                - 1.0 / (o.cA * o.cA * o.cA * o.cA * 2.0 * o.WA * o.WA));
    f0 = A * o.cA * DA / (o.WA * sqrt(2.0 * A * o.sA * o.cA * Q));
    if (!(Q > 0.0) || !ws_finite(f0) || !(f0 > 0.0))
        return WHEELSET_EDOMAIN;
    /* top point (0, theta_top): where the apex/base conditions bind */
    rc = ws_orbit_point(&o, 1.0, 0.0, o.sA * o.sA, &rate, &margin);
    if (rc != WHEELSET_OK)
        return rc;
    if (!(margin >= 0.0))
        return WHEELSET_EDOMAIN;
    marg[WS_NSAMPLE] = margin;
    ftop = A / rate;
    if (!ws_finite(ftop))
        return WHEELSET_EDOMAIN;
    ends = 0.5 * (f0 + ftop);
    /* trapezoidal rule on [0, pi/2] with 8 intervals, and its 4-interval
     * subset */
    N = WS_NSAMPLE;
    step = 0.5 * WS_PI / (double)N;
    sum = 0.0;
    sum4 = 0.0;
    for (j = 1; j < N; j++) {
        rc = ws_orbit_node3(&o, ws_nodes[j - 1][0], ws_nodes[j - 1][1], ws_nodes[j - 1][2], &f,
                            &margin);
        if (rc != WHEELSET_OK)
            return rc;
        if (!(margin >= 0.0))
            return WHEELSET_EDOMAIN;
        marg[j] = margin;
        sum += f;
        if (j % 2 == 0)
            sum4 += f;
    }
    /* the margins between the samples */
    rc = ws_refine_margin(&o, marg, step);
    if (rc != WHEELSET_OK)
        return rc;
    Mold = 2.0 * step * (ends + sum4);
    Mnew = step * (ends + sum);
    /* halve the intervals (the old nodes are reused) until two sums agree */
    t = N - 1; /* next row of ws_nodes */
    while (!(fabs(Mnew - Mold) <= WS_QUAD_TOL * Mnew)) {
        long N2 = 2 * N;
        double step2 = 0.5 * WS_PI / (double)N2;
        if (N2 > WS_QUAD_NMAX)
            return WHEELSET_ENOCONV;
        for (j = 1; j < N2; j += 2) {
            if (t < WS_NTABLE) {
                rc = ws_orbit_node3(&o, ws_nodes[t][0], ws_nodes[t][1], ws_nodes[t][2], &f,
                                    &margin);
                t++;
            } else {
                rc = ws_orbit_node(&o, (double)j * step2, &f, &margin);
            }
            if (rc != WHEELSET_OK)
                return rc;
            if (!(margin >= 0.0))
                return WHEELSET_EDOMAIN;
            sum += f;
        }
        Mold = Mnew;
        Mnew = step2 * (ends + sum);
        N = N2;
    }
    *VT = 4.0 * Mnew;
    if (nodes)
        *nodes = N;
    return WHEELSET_OK;
}

/* |V| T at A = 0: 2 pi h (1 - l) sqrt(k - 1 + l) (= |V| 2 pi/omega). */
static double ws_period_scaled0(const wheelset_model *m)
{
    return 2.0 * WS_PI * m->h * (1.0 - m->l) * sqrt(m->k - 1.0 + m->l);
}

/* |V| T for any finite A (negative A: the orbit of |A|). */
static int ws_period_any(const wheelset_model *m, double A, double *VT)
{
    double a = fabs(A);
    if (a < WS_TINY_AMPLITUDE) {
        *VT = ws_period_scaled0(m);
        return WHEELSET_OK;
    }
    return ws_period_scaled(m, a, VT, NULL);
}

/*
 * Method: by both reversing symmetries T = 4 x (time from (A, 0) to the theta
 * axis).  With psi = A cos(eps),
 *   T = 4 int_0^{pi/2} A sin(eps)/(sin theta(psi) S(psi, theta(psi))) d eps,
 * theta(psi) in (0, pi/2) on the level set I(psi, theta) = I(A, 0).  From the
 * invariant, with P = cos psi W = sqrt(1 - B sin^2 psi), sigma = sin(A - psi)
 * sin(A + psi) = sin^2 A - sin^2 psi, A - psi = 2 A sin^2(eps/2),
 * A + psi = 2 A cos^2(eps/2), P(psi) - P(A) = B sigma/(P(psi) + P(A)),
 * W(psi) - W(A) = h^2 sigma/(cos^2 A cos^2 psi (W(psi) + W(A))),
 * q = h (P(psi) - P(A))/(h^2 + P(psi) P(A)) (atan of a difference):
 *   1 - cos theta = sigma h^2 [k W/(Sp PP) + l B W/((h^2 + PP) Sp PP)
 *                   - 1/(cos^2 A cos^2 psi Sw W(A))] + (l W/h)(q - atan q),
 * Sp = P(psi) + P(A), PP = P(psi) P(A), Sw = W(psi) + W(A), W = W(psi); the
 * bracket tends to (k - 1 + l)/2 as A -> 0, so there is no cancellation
 * beyond the factor (k + l)/(k - 1 + l); q - atan q by its series for small q.
 * sin theta = sqrt((1 - cos theta)(1 + cos theta)), S = |V| W/(cos psi D).
 * Every sine and cosine difference is formed directly (sin(A + psi) =
 * sin A cos psi + cos A sin psi, A - psi from sin^2(eps/2)); the node
 * trigonometry of the first 64 intervals is tabulated.
 * Quadrature: the integrand is an analytic, even, pi-periodic function of
 * eps (a function of cos eps), so the trapezoidal rule on [0, pi/2] (the
 * rule of the periodic continuation) converges geometrically.  The end
 * values are the top point psi = 0 and the limit at eps = 0,
 * f(0) = A cos A D(A, 0)/(W(A) sqrt(A sin 2A Q)), Q = h^2 x bracket at
 * psi = A.  N = 8 intervals first, then N doubles (old nodes reused) until
 * the sums for N/2 and N agree to 1e-9 relative; the error of the finer sum
 * is then about the square of that difference.  On 3000 random models
 * (h in [0.01, 2], l in [0, 0.95], k - 1 + l in [0.01, 10], 25 amplitudes
 * each up to A_max) N = 8 (9 integrand values) sufficed in 95% of the
 * cases, N = 16 in 4.7%, never more than 64; the test sets need 8 for
 * A <= 0.9 A_max and at most 16 up to A_max.
 * Domain: the apex and base-circle margins (k - Delta - |Sigma|,
 * Delta - |Sigma|, chi of wheelset_contact_solve) are checked at the
 * turning point (A, 0), the top (0, theta_top), every node, and, by
 * golden-section search, around the smallest of the first nine samples
 * (see ws_refine_margin); closure by A < psi_s (the saddles) and
 * |h tan A| < 1.  This predicate defines wheelset_max_amplitude.
 * Special cases: A < 0 gives the same orbit as |A| (T even in A); |A| < 1e-20
 * gives 2 pi/omega; V < 0 runs the orbit backwards (same T, |V| is used);
 * V = 0: EDOMAIN (no motion, infinite period).  EDOMAIN also when |A| exceeds
 * wheelset_max_amplitude or T overflows; EINVAL for NULL, non-finite A or a
 * non-physical model; ENOCONV if more than 65536 intervals would be needed
 * (not seen).
 * Accuracy: against 40-digit mpmath quadrature of the ERRATA integral
 * (naive formula), <= 5e-16 relative on the three test sets for A from
 * 2e-7 to A_max, <= 1.5e-14 on 40 random models (the worst where
 * (k + l)/(k - 1 + l) is large); against the return time of a test-local
 * RK4 integration of X (20000 steps per period), <= 5e-13 (RK4's error).
 * Cost: about 0.55 us per call (9 integrand values), 110-250 times less than
 * one orbit of wheelset_rk45 at rtol = atol = 1e-12 on the test sets.
 */
int wheelset_period(const wheelset_model *m, double A, double *T)
{
    double VT, v;
    int rc;
    if (wheelset_model_check(m) != WHEELSET_OK || !T || !ws_finite(A))
        return WHEELSET_EINVAL;
    if (m->V == 0.0)
        return WHEELSET_EDOMAIN;
    rc = ws_period_any(m, A, &VT);
    if (rc != WHEELSET_OK)
        return rc;
    v = VT / fabs(m->V);
    if (!ws_finite(v))
        return WHEELSET_EDOMAIN;
    *T = v;
    return WHEELSET_OK;
}

/*
 * Method: lambda = v T(A) = (d/h) |V| T(A) with V = v h/d, so lambda does not
 * depend on v (v = 0 is allowed) and is computed from the model's h, k, l
 * alone (the quadrature of wheelset_period).  A = 0 gives Lorant's linear
 * wavelength 2 pi d-hat sqrt(R-hat/(h d)) = 2 pi d (1 - l) sqrt(k - 1 + l).
 * Special cases and errors as wheelset_period (EINVAL as
 * wheelset_model_from_geometry).  Accuracy: that of wheelset_period.
 */
int wheelset_wavelength(const wheelset_geometry *g, double A, double *lambda)
{
    wheelset_model m;
    double VT, v;
    int rc;
    if (!lambda || !ws_finite(A) || wheelset_model_from_geometry(g, &m) != WHEELSET_OK)
        return WHEELSET_EINVAL;
    rc = ws_period_any(&m, A, &VT);
    if (rc != WHEELSET_OK)
        return rc;
    v = g->d / m.h * VT;
    if (!ws_finite(v))
        return WHEELSET_EDOMAIN;
    *lambda = v;
    return WHEELSET_OK;
}

/*
 * Method: the orbit through (A, 0) is closed inside the domain for
 * A < psi_s (the saddles (psi_3,4, 0), when they exist: on theta = 0 the
 * invariant decreases strictly from the origin to the saddle, so the level
 * set reaches psi = 0 and stays inside the separatrix) and |h tan A| < 1;
 * it is physical when the apex and base-circle margins are >= 0 along it.
 * The predicate of wheelset_period (margins at (A, 0), (0, theta_top), the
 * quadrature nodes and a golden-section search around the smallest sample)
 * is bisected on [0, min(psi_s, atan(1/h))] down to adjacent doubles, so
 * wheelset_period(A_max) succeeds and the next double above fails.  The
 * result depends on h, k, l only (not on V).
 * On the test sets the binding point is the top of the orbit (0, theta_top):
 * the apex condition for (h, k, l) = (0.5, 1.36, 0.1) (A_max = 0.71228 rad,
 * below psi_s = 0.90725) and (0.5, 1.36, 0.2) (A_max = 0.73706), the
 * base-circle condition for the real wheelset (R, alpha, r, d) = (0.46 m,
 * atan(1/40), 0.3 m, 0.75 m) (A_max = 0.20228 rad).  For steep cones
 * (h > ~1) the margin can dip between the ends; the search finds it.
 * Accuracy: the three A_max agree with a 40-digit bisection (400 points per
 * orbit) to 3e-16; on 3000 random models the orbit at A_max (1 - 1e-7) is
 * physical at 400 points checked with wheelset_domain.  Cost: about 55
 * bisection steps, most rejected at the top point.
 * Special cases: EDOMAIN if no positive amplitude qualifies (not seen for a
 * physical model: the origin is inside the physical region).
 * Errors: EINVAL for NULL or a non-physical model.
 */
int wheelset_max_amplitude(const wheelset_model *m, double *A_max)
{
    double ps[2], lo, hi, mid, VT;
    int cnt = 0, it;
    if (wheelset_model_check(m) != WHEELSET_OK || !A_max)
        return WHEELSET_EINVAL;
    if (wheelset_saddles(m, ps, &cnt) != WHEELSET_OK)
        return WHEELSET_EINVAL;
    hi = cnt == 2 ? ps[1] : WS_PI_2;
    if (hi > atan2(1.0, m->h))
        hi = atan2(1.0, m->h); /* tangency |h tan A| < 1, no overflow of 1/h */
    lo = 0.0;
    if (ws_period_scaled(m, hi, &VT, NULL) == WHEELSET_OK) {
        lo = hi; /* not reached for a physical model: kept for safety */
    } else {
        for (it = 0; it < 2000; it++) {
            mid = lo + 0.5 * (hi - lo);
            if (!(mid > lo) || !(mid < hi))
                break;
            if (mid < WS_TINY_AMPLITUDE || ws_period_scaled(m, mid, &VT, NULL) == WHEELSET_OK)
                lo = mid;
            else
                hi = mid;
        }
    }
    if (!(lo > 0.0))
        return WHEELSET_EDOMAIN;
    *A_max = lo;
    return WHEELSET_OK;
}

/*
 * Method: at zero yaw the rolling radii are the distances of the contact
 * points from the axis, r_l = R - h d chi_l, r_r = R + h d chi_r (chi of
 * wheelset_contact_solve, units of d), so r_l - r_r = -2 h d Sigma =
 * 2 d sin theta, and the centre moves by y = d sin theta N/h with
 * N = (1 + h^2)(cos theta - l) - k h^2 ((2.3.38) at psi = 0).  Hence
 * (r_l - r_r)/(2 y) = h/N(theta) exactly, and as y -> 0
 *   gamma_e = h/((1 + h^2)(1 - l) - k h^2) = h d/((1 + h^2) d-hat - R h).
 * Special cases: negative when R h > (1 + h^2) d-hat (the centre moves
 * against the radius difference); EDOMAIN when the denominator vanishes.
 * Errors: EINVAL as wheelset_model_from_geometry.
 * Accuracy: a few ulp; checked against a central difference of the contact
 * solver (tests/test_period.c).
 */
int wheelset_equivalent_conicity(const wheelset_geometry *g, double *gamma_e)
{
    wheelset_model m;
    double den, v;
    if (!gamma_e || wheelset_model_from_geometry(g, &m) != WHEELSET_OK)
        return WHEELSET_EINVAL;
    den = (1.0 + m.h * m.h) * (1.0 - m.l) - m.k * m.h * m.h;
    if (den == 0.0)
        return WHEELSET_EDOMAIN;
    v = m.h / den;
    if (!ws_finite(v))
        return WHEELSET_EDOMAIN;
    *gamma_e = v;
    return WHEELSET_OK;
}

/*
 * Method: the conicity that makes Klingel's formula lambda = 2 pi
 * sqrt(R-hat d-hat/gamma) exact at amplitude A:
 *   gamma_kin(A) = 4 pi^2 R-hat d-hat/lambda(A)^2
 *               = h (1 - l)(k - 1 + l) (2 pi h/(|V| T(A)))^2,
 * with R-hat = d h (k - 1 + l), d-hat = d (1 - l) and lambda of
 * wheelset_wavelength.  gamma_kin(0) = h/(1 - l) = h d/d-hat (Lorant).
 * Special cases and errors as wheelset_wavelength.
 * Accuracy: that of wheelset_period (twice its relative error).
 */
int wheelset_kinematic_conicity(const wheelset_geometry *g, double A, double *gamma_kin)
{
    wheelset_model m;
    double VT, r, v;
    int rc;
    if (!gamma_kin || !ws_finite(A) || wheelset_model_from_geometry(g, &m) != WHEELSET_OK)
        return WHEELSET_EINVAL;
    rc = ws_period_any(&m, A, &VT);
    if (rc != WHEELSET_OK)
        return rc;
    r = 2.0 * WS_PI * m.h / VT;
    v = m.h * (1.0 - m.l) * (m.k - 1.0 + m.l) * r * r;
    if (!ws_finite(v) || !(v > 0.0))
        return WHEELSET_EDOMAIN;
    *gamma_kin = v;
    return WHEELSET_OK;
}

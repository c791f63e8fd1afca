/* period_margins.c - the physical-orbit predicate that defines
 * wheelset_max_amplitude (ws_orbit_physical): closure, the apex and
 * base-circle margins at the first trapezoidal samples, and their minimum
 * along the orbit (geometric probes through the turning point's boundary
 * layer, Brent's minimisation).  Uses period_orbit.c's points. */
#include "internal.h"
#include "ddouble.h"
#include "dual.h"
#include "period_impl.h"

/* Brent's minimisation of the margins: relative location tolerance
 * (about sqrt(DBL_EPSILON)) and the bound on its evaluations. */
#define WS_MIN_TOL 1.5e-8

#define WS_MIN_ITER 60

/* Probes of the dip beside the turning point: eps = step 4^-j, j <= 15
 * (down to 1e-9 step). */
#define WS_CUSP_PROBES 15

/* With a boundary layer at the turning point (ws_orbit_layer below
 * WS_SINH_LAMBDA) the probes go on, past any minimum, down to 1/64 of the
 * layer's width, at most this many (step 4^-40 ~ 1e-25). */
#define WS_CUSP_PROBES_MAX 40

/*
 * The width lam of the boundary layer of the orbit at its turning point
 * (eps = 0), where the period integrand and the margins have near
 * singularities at eps ~ +-i lam: near the saddle n(cos psi) falls from
 * k - 1 + l at the top to n(cos A) at the turning point, roughly like
 * rho + (1 - rho) sin^2 eps (rho = n(cos A)/(k - 1 + l)), so
 * lam = sqrt(rho/(1 - rho)); near tangency W^2 ~ W(A)^2 + h^2 A tan A
 * eps^2/cos^2 A, so lam = W(A) cos A/(h sqrt(A tan A)) (the period grows
 * like log(1/W(A))).  The smaller of the two, at most 1.
 */
double ws_orbit_layer(const ws_orbit *o)
{
    double rho = o->nA < o->kl ? o->nA / o->kl : 1.0;
    double lam = rho < 1.0 ? sqrt(rho / (1.0 - rho)) : 1.0;
    double lamt = o->WA * o->cA / (o->h * sqrt(o->A * (o->sA / o->cA)));
    return lamt < lam ? lamt : lam;
}

/* The orbit's margin at eps, for the minimiser, and its node (nd may be
 * NULL): EDOMAIN propagates. */
static int ws_margin_at(const ws_orbit *o, double eps, double *m, ws_node *nd)
{
    double dummy;
    return ws_orbit_integrand(o, eps, &dummy, m, nd);
}

/* Relative slack of ws_margins_box: F and sin theta of a node are taken
 * 1e-12 wider than computed (their error is below ~32 ulp: WS_BETA_COND),
 * and a bound counts only when it exceeds 1e-12 of its terms' magnitudes
 * (the rounding of its own few operations is below 1e-15 of them).  Near
 * tangency too: the box's terms are those of the node (cos psi, 1 - cos psi,
 * sin^2 psi, F, sin theta, n, and P only in h P^2 Sigma, with P^2 = P(A)^2 +
 * B sigma, P(A)^2 from double-double there and B sigma > 0, so P is as
 * accurate as away from it), not the margin's form k - cos^2 psi (k - G)/P^2;
 * where that form is within WS_MARGIN_DD of its terms it is decided in
 * double-double (ws_orbit_point), so an evaluation inside a proven box is
 * positive there as elsewhere. */
#define WS_BOX_SLACK 1e-12

/*
 * True when the apex and base margins are provably positive on the orbit
 * between the nodes a (the larger psi) and b: along the upper half of the
 * orbit psi decreases and theta increases monotonically from the turning
 * point to the top (d theta/dt has the sign of psi S, d psi/dt that of
 * -sin theta S), so there the orbit lies in the box [psi_b, psi_a] x
 * [theta_a, theta_b].  With F = 1 - cos theta and P^2 Sigma =
 * P cos psi sin theta/h, the margins times P^2 > 0 are
 *   base: (1 - l) - (1 - cos psi) - cos psi F - k h^2 sin^2 psi
 *         - P cos psi sin theta/h,
 *   apex: n(cos psi) + cos psi F - P cos psi sin theta/h,
 * each bounded below on the box term by term (cos psi, P decrease and
 * 1 - cos psi, sin^2 psi increase with psi;
 * F, sin theta increase with theta; k > 0) and n(c) = k c^2 - c + l (convex)
 * by its smallest value on [cos psi_a, cos psi_b].  Bits of the margins
 * proven: 1 the base margin, 2 the apex margin (set when l = 0: no apex
 * margin).
 */
static int ws_margins_box_bits(const ws_orbit *o, const ws_node *a, const ws_node *b, double tn)
{
    /* every term times h > 0 (no division on the common path) */
    double Fhi = b->F * (1.0 + WS_BOX_SLACK), Flo = a->F * (1.0 - WS_BOX_SLACK);
    double sig = b->P * b->cp * (b->st * (1.0 + WS_BOX_SLACK)); /* h P^2 Sigma */
    double kh2s = o->k * o->h2 * a->sp2;
    /* (1 - F) cos psi - l = (1 - l) - (1 - cos psi) - cos psi F: no
     * cancellation of l against 1 */
    double nb = o->h * ((((1.0 - o->l) - a->up) - b->cp * Fhi) - kh2s) - sig;
    double tb = o->h * (fabs(1.0 - o->l) + a->up + b->cp * Fhi + kh2s) + sig;
    double nmin, na, ta;
    int bits = nb > WS_BOX_SLACK * tb ? 1 : 0;
    if (!o->apex)
        return bits | 2;
    nmin = a->n < b->n ? a->n : b->n;
    if (o->k * a->cp < 0.5 && o->k * b->cp > 0.5) { /* the vertex c = 1/(2k) of n inside */
        nmin = o->l - 0.25 / o->k;
        tn = o->k + 1.0 + fabs(o->l);
    }
    na = o->h * (nmin + a->cp * Flo) - sig;
    ta = o->h * (tn + a->cp * a->F) + sig;
    return na > WS_BOX_SLACK * ta ? bits | 2 : bits;
}

/* True when ws_margins_box_bits proves both margins. */
static int ws_margins_box(const ws_orbit *o, const ws_node *a, const ws_node *b, double tn)
{
    return ws_margins_box_bits(o, a, b, tn) == 3;
}

/* The terms of n(cos psi) at psi = A, the largest on the orbit (as
 * ws_n_of_u forms it; every node's n is n(cos A) plus a product, or formed
 * the same way): its rounding is below a few ulp of them (ws_margins_box, ws_margins_slope). */
double ws_margins_terms(const ws_orbit *o)
{
    return o->uA <= 0.5 ? o->kl + o->uA * (fabs(1.0 - 2.0 * o->k) + o->k * o->uA)
                        : o->k + 1.0 + fabs(o->l);
}

/*
 * True when ws_margins_box proves the margins positive between every two
 * neighbouring nodes nd[0..n] (increasing eps from the turning point nd[0]
 * to the top nd[n]), so along the whole orbit: then the search of
 * ws_refine_margin, whose evaluations all lie within their rounding of
 * those positive bounds, cannot fail and is skipped (the predicate's value
 * is the same).  proven[s] = 1 where the box between nd[s] and nd[s + 1]
 * proves it (all n boxes are tried).  False (nothing decided) for k <= 0,
 * or when a box does not prove it.
 */
static int ws_margins_bounded(const ws_orbit *o, const ws_node *nd, int n, int *proven)
{
    int s, all = 1;
    double tn = ws_margins_terms(o);
    for (s = 0; s < n; s++)
        proven[s] = 0;
    if (!(o->k > 0.0))
        return 0;
    for (s = 0; s < n; s++) {
        proven[s] = ws_margins_box(o, &nd[s], &nd[s + 1], tn);
        all &= proven[s];
    }
    return all;
}

/* True when the margins are proven positive between samples s and s + 1:
 * by their box (proven[s] = 1), else, when the 17 nodes nd2 of the
 * 16-interval sum are at hand, by the boxes of both halves (tried once:
 * proven[s] = -1 when they fail). */
static int ws_interval_proven(const ws_orbit *o, int proven[WS_NSAMPLE], const ws_node *nd2, int s)
{
    if (proven[s] == 0 && nd2) {
        double tn = ws_margins_terms(o);
        const ws_node *h = nd2 + (size_t)2 * (size_t)s; /* the interval's first node */
        proven[s] = ws_margins_box(o, &h[0], &h[1], tn) && ws_margins_box(o, &h[1], &h[2], tn) ? 1 : -1;
    }
    return proven[s] > 0;
}

/*
 * ws_margins_bounded on the 9 samples nd (proven[s] for each interval
 * between them); when that does not prove them all and quad is set (the
 * trapezoidal rule follows: no boundary layer), the WS_NSAMPLE new nodes of
 * the 16-interval sum in nd2 (the 9 samples between them), their integrand
 * values kept in smp->f2 (smp->n2 = 1) for the quadrature: only when the
 * 8-interval sum has not settled (ws_trap_needs16), so that the quadrature
 * needs them anyway; ws_interval_proven bounds the halves of an interval
 * between them where the search needs it (as near A_max, where the 9
 * samples' boxes are too coarse).
 */
static int ws_margins_sampled(const ws_orbit *o, const ws_node nd[WS_NSAMPLE + 1],
                              ws_node nd2[2 * WS_NSAMPLE + 1], ws_samples *smp, int quad,
                              int proven[WS_NSAMPLE])
{
    int j;
    smp->n2 = 0;
    if (ws_margins_bounded(o, nd, WS_NSAMPLE, proven))
        return 1;
    if (!quad || o->tangent || !(o->k > 0.0) || ws_orbit_layer(o) < WS_SINH_LAMBDA
        || !ws_trap_needs16(smp))
        return 0;
    for (j = 0; j < WS_NSAMPLE; j++) {
        const double *t = ws_trap_node(WS_NSAMPLE - 1 + j); /* eps = (2j + 1) pi/32 */
        if (ws_orbit_integrand_at(o, t[0], t[1], t[2], &smp->f2[j], NULL, &nd2[(size_t)2 * (size_t)j + 1])
            != WHEELSET_OK)
            return 0; /* the quadrature meets it again, in order */
        nd2[(size_t)2 * (size_t)j] = nd[j];
    }
    nd2[(size_t)2 * WS_NSAMPLE] = nd[WS_NSAMPLE];
    smp->n2 = 1;
    return 0;
}

/* Points of ws_min_margin's cover: enough for the searches that end early
 * (typically 4-12 evaluations); a longer search goes on with the cover it
 * has. */
#define WS_COVER_MAX 24

/* The points evaluated by ws_min_margin (and the ends of its interval), in
 * increasing eps, with their nodes; between each point and the next, the
 * margins proven positive (bits[i]: 1 base, 2 apex, by ws_margins_box, and
 * where the bracket needs it by ws_margins_slope, tried once: slope[i]);
 * boxok = 0: no bound is valid (k <= 0).  sc: the orbit's constants of
 * ws_margins_slope, computed once. */
typedef struct ws_cover {
    double eps[WS_COVER_MAX];
    ws_node nd[WS_COVER_MAX];
    int bits[WS_COVER_MAX], slope[WS_COVER_MAX];
    int n, boxok;
    double tn;
    ws_slope_consts sc;
} ws_cover;

/* The box between points i and i + 1 of the cover. */
static void ws_cover_box(const ws_orbit *o, ws_cover *c, int i)
{
    c->bits[i] = c->boxok ? ws_margins_box_bits(o, &c->nd[i], &c->nd[i + 1], c->tn) : 0;
    c->slope[i] = 0;
}

/* The cover of [a, b] by the ends' nodes na, nb. */
static void ws_cover_init(const ws_orbit *o, ws_cover *c, double a, const ws_node *na, double b,
                          const ws_node *nb)
{
    c->boxok = o->k > 0.0;
    c->tn = ws_margins_terms(o);
    c->sc.state = -1;
    c->n = 2;
    c->eps[0] = a;
    c->nd[0] = *na;
    c->eps[1] = b;
    c->nd[1] = *nb;
    ws_cover_box(o, c, 0);
}

/* Adds the point eps inside the cover's interval with its node: the
 * interval it falls in is replaced by its two parts, each proven by its own
 * box or not.  A full cover stays as it is. */
static void ws_cover_add(const ws_orbit *o, ws_cover *c, double eps, const ws_node *nd)
{
    int i, t;
    if (c->n >= WS_COVER_MAX || !c->boxok)
        return;
    for (i = 1; i < c->n - 1 && c->eps[i] < eps; i++)
        ;
    if (!(eps > c->eps[i - 1] && eps < c->eps[i]))
        return;
    for (t = c->n; t > i; t--) {
        c->eps[t] = c->eps[t - 1];
        c->nd[t] = c->nd[t - 1];
        c->bits[t] = c->bits[t - 1];
        c->slope[t] = c->slope[t - 1];
    }
    c->n++;
    c->eps[i] = eps;
    c->nd[i] = *nd;
    ws_cover_box(o, c, i - 1);
    ws_cover_box(o, c, i);
}

/* True when the cover proves the margins positive on [a, b]: both margins
 * on every interval of the cover that meets it, by its box or, where that
 * is too coarse (next to a small margin), by the bound of the second order
 * along the orbit (ws_margins_slope). */
static int ws_cover_proves(const ws_orbit *o, ws_cover *c, double a, double b)
{
    int i;
    if (!c->boxok)
        return 0;
    for (i = 0; i + 1 < c->n; i++) {
        if (!(c->eps[i + 1] >= a && c->eps[i] <= b) || c->bits[i] == 3)
            continue;
        if (!c->slope[i]) {
            c->bits[i] |= ws_margins_slope(o, &c->nd[i], &c->nd[i + 1], c->tn, 3 & ~c->bits[i], &c->sc);
            c->slope[i] = 1;
        }
        if (c->bits[i] != 3)
            return 0;
    }
    return 1;
}

/*
 * Brent's minimisation (golden section with parabolic steps; Brent 1973,
 * "Algorithms for minimization without derivatives", ch. 5) of the smallest
 * apex/base margin of the orbit for eps in [a, b] (na, nb: the nodes at the
 * ends): EDOMAIN as soon as a margin is negative, OK when the minimum is
 * located to WS_MIN_TOL relative (the margin is then known to ~WS_MIN_TOL^2
 * of its curvature) and is >= 0, or earlier when the bounds between the
 * points evaluated so far (ws_cover: ws_margins_box, and ws_margins_slope
 * where the box is too coarse) prove the margins positive on the current
 * bracket: the rest of the search evaluates only
 * inside it, within their rounding of those positive bounds, so it could
 * not fail (the predicate's value is that of the full search).  At most
 * WS_MIN_ITER evaluations; near A_max, where the binding minimum is within
 * rounding of zero, the full location tolerance.
 */
static int ws_min_margin(const ws_orbit *o, double a, const ws_node *na, double b, const ws_node *nb)
{
    const double cg = 0.38196601125010515; /* (3 - sqrt 5)/2 */
    double x, w, v, fx, fw, fv, d = 0.0, e = 0.0, u, fu, xm, tol1, tol2, r, q, p, etemp;
    ws_cover cov;
    ws_node nu;
    int it, rc;
    ws_cover_init(o, &cov, a, na, b, nb);
    x = w = v = a + cg * (b - a);
    rc = ws_margin_at(o, x, &fx, &nu);
    if (rc != WHEELSET_OK)
        return rc;
    if (!(fx >= 0.0))
        return WHEELSET_EDOMAIN;
    ws_cover_add(o, &cov, x, &nu);
    fw = fv = fx;
    for (it = 0; it < WS_MIN_ITER; it++) {
        xm = 0.5 * (a + b);
        tol1 = WS_MIN_TOL * fabs(x) + 1e-300;
        tol2 = 2.0 * tol1;
        if (fabs(x - xm) <= tol2 - 0.5 * (b - a))
            break;
        if (fabs(e) > tol1) { /* try a parabola through x, w, v */
            r = (x - w) * (fx - fv);
            q = (x - v) * (fx - fw);
            p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if (q > 0.0)
                p = -p;
            q = fabs(q);
            etemp = e;
            e = d;
            if (fabs(p) >= fabs(0.5 * q * etemp) || p <= q * (a - x) || p >= q * (b - x)) {
                e = x >= xm ? a - x : b - x;
                d = cg * e;
            } else {
                d = p / q;
                u = x + d;
                if (u - a < tol2 || b - u < tol2)
                    d = xm - x >= 0.0 ? tol1 : -tol1;
            }
        } else {
            e = x >= xm ? a - x : b - x;
            d = cg * e;
        }
        u = fabs(d) >= tol1 ? x + d : x + (d >= 0.0 ? tol1 : -tol1);
        rc = ws_margin_at(o, u, &fu, &nu);
        if (rc != WHEELSET_OK)
            return rc;
        if (!(fu >= 0.0))
            return WHEELSET_EDOMAIN;
        ws_cover_add(o, &cov, u, &nu);
        if (fu <= fx) {
            if (u >= x)
                a = x;
            else
                b = x;
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            if (u < x)
                a = u;
            else
                b = u;
            if (fu <= fw || w == x) {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = u;
                fv = fu;
            }
        }
        if (ws_cover_proves(o, &cov, a, b))
            return WHEELSET_OK;
    }
    return WHEELSET_OK;
}

/*
 * The dip of the margins beside the turning point, eps in (0, step]: near
 * the turning point theta changes sign with eps, so |Sigma| grows like |eps|
 * and every margin falls linearly from its value at (A, 0) into a dip, whose
 * width can be anything below step: its location ~ (slope of |Sigma|)/
 * (2 x curvature of the margin) can be at any scale, so probe eps =
 * step 4^-j, j = 0..WS_CUSP_PROBES, and minimise around the smallest.
 * Inside a boundary layer (near the saddle or the tangency) the margin
 * changes on the layer's scale too, so the probes pass through it.
 */
static int ws_refine_turning(const ws_orbit *o, const double marg[WS_NSAMPLE + 1],
                             const ws_node nd[WS_NSAMPLE + 1], double step)
{
    double e, pm[WS_CUSP_PROBES_MAX + 1], pe[WS_CUSP_PROBES_MAX + 1];
    ws_node pn[WS_CUSP_PROBES_MAX + 1];
    double layer = ws_orbit_layer(o);
    int rc, j, jmin = 0, nprobe = WS_CUSP_PROBES, one_dip = 1;
    if (layer < WS_SINH_LAMBDA) {
        one_dip = 0;
        e = step * ldexp(1.0, -2 * WS_CUSP_PROBES);
        while (nprobe < WS_CUSP_PROBES_MAX && e > layer / 64.0) {
            e *= 0.25;
            nprobe++;
        }
    }
    pe[0] = step;
    pm[0] = marg[1];
    pn[0] = nd[1];
    for (j = 1; j <= nprobe; j++) {
        pe[j] = 0.25 * pe[j - 1];
        rc = ws_margin_at(o, pe[j], &pm[j], &pn[j]);
        if (rc != WHEELSET_OK)
            return rc;
        if (!(pm[j] >= 0.0))
            return WHEELSET_EDOMAIN;
        if (pm[j] < pm[jmin])
            jmin = j;
        /* outside a layer the margin is ~ M - s eps + c eps^2 there: one
         * minimum, passed once two probes in a row rise towards eps = 0 */
        if (one_dip && j >= jmin + 2)
            break;
    }
    /* between the neighbouring probes (0 below the last one, step above
     * the first: [step, 2 step] is searched by the caller when sample 1 is
     * the smallest) */
    return ws_min_margin(o, jmin < nprobe ? pe[jmin + 1] : 0.0, jmin < nprobe ? &pn[jmin + 1] : &nd[0],
                         pe[jmin == 0 ? 0 : jmin - 1], &pn[jmin == 0 ? 0 : jmin - 1]);
}

/*
 * The apex/base margins along the orbit between the samples marg[s] at
 * eps = s step, s = 0..8 (s = 0: the turning point (A, 0), s = 8: the top
 * (0, theta_top)): the dip beside the turning point (ws_refine_turning),
 * and around the smallest of the other samples the minimum located between
 * its neighbours; the top is a critical point of the margin (even about
 * eps = pi/2), so when it is the smallest sample one probe at step/8 from it
 * tells a local minimum (done) from a local maximum with a dip beside it
 * (searched).  A search is skipped where every interval between samples it
 * would look in is proven positive (proven[s]: between samples s and s + 1,
 * ws_margins_sampled): its evaluations lie within their rounding of those
 * positive bounds, so it could not fail (the predicate's value is the same).
 */
static int ws_refine_margin(const ws_orbit *o, const double marg[WS_NSAMPLE + 1],
                            const ws_node nd[WS_NSAMPLE + 1], double step, int proven[WS_NSAMPLE],
                            const ws_node *nd2)
{
    double probe;
    int s, smin = 1, rc;
    if (!ws_interval_proven(o, proven, nd2, 0)) {
        rc = ws_refine_turning(o, marg, nd, step);
        if (rc != WHEELSET_OK)
            return rc;
    }
    for (s = 2; s <= WS_NSAMPLE; s++)
        if (marg[s] < marg[smin])
            smin = s;
    if (smin == 1) /* [0, step] is done */
        return ws_interval_proven(o, proven, nd2, 1) ? WHEELSET_OK
                                                      : ws_min_margin(o, step, &nd[1], 2.0 * step, &nd[2]);
    if (smin == WS_NSAMPLE) {
        if (ws_interval_proven(o, proven, nd2, WS_NSAMPLE - 1))
            return WHEELSET_OK;
        /* eps = pi/2 - step/8 = 63 pi/128, the last node of the 64-interval
         * sum: its trigonometry from the table */
        const double *t = ws_trap_node(WS_NTABLE - 1);
        double f;
        rc = ws_orbit_integrand_at(o, t[0], t[1], t[2], &f, &probe, NULL);
        if (rc != WHEELSET_OK)
            return rc;
        if (!(probe >= 0.0))
            return WHEELSET_EDOMAIN;
        if (probe >= marg[smin])
            return WHEELSET_OK;
        return ws_min_margin(o, 0.5 * WS_PI - step, &nd[WS_NSAMPLE - 1], 0.5 * WS_PI, &nd[WS_NSAMPLE]);
    }
    if (ws_interval_proven(o, proven, nd2, smin - 1) && ws_interval_proven(o, proven, nd2, smin))
        return WHEELSET_OK;
    return ws_min_margin(o, (double)(smin - 1) * step, &nd[smin - 1],
                         smin + 1 == WS_NSAMPLE ? 0.5 * WS_PI : (double)(smin + 1) * step, &nd[smin + 1]);
}

/*
 * The physical-orbit predicate that defines wheelset_max_amplitude: the
 * orbit through (A, 0) is closed (ws_orbit_setup), and the apex and base
 * margins are >= 0 at the turning point, the top, the 7 interior nodes of the
 * 8-interval trapezoidal rule and, by Brent's minimisation, near the
 * turning point and around the
 * smallest of these 9 samples (ws_refine_margin).  At the turning point
 * (A, 0): Sigma = 0, k - Delta = n(cos A)/P(A)^2 > 0 (closure), and
 * Delta = ((1 - l) - (1 - cos A) - k h^2 sin^2 A)/P(A)^2.  Fills *smp for the
 * quadrature.  When the samples (the 9, or 17 with the next trapezoidal
 * sum's nodes: ws_margins_sampled) already bound the margins above zero
 * between them (every random model of the box up to 0.7 A_max, 63% at
 * 0.99 A_max) the search is skipped: 8 orbit points.
 * Else at most WS_NSAMPLE + 1 + WS_CUSP_PROBES_MAX + 3 (WS_MIN_ITER + 1) =
 * 233 orbit points (the probes pass through a boundary layer only where
 * there is one; a search ends early only where the boxes between its points
 * prove the margins positive, so next to A_max, where the binding minimum
 * is within rounding of zero, it runs to its location tolerance, about 35
 * evaluations).
 */
int ws_orbit_physical(const wheelset_model *m, double A, ws_orbit *o, ws_orbit_dd *dd,
                      ws_samples *smp, int quad)
{
    double marg[WS_NSAMPLE + 1], GA, DelA, f0, g, margin;
    ws_node nd[WS_NSAMPLE + 1], nd2[2 * WS_NSAMPLE + 1];
    long j;
    int proven[WS_NSAMPLE];
    int rc = ws_orbit_setup(m, A, o, dd);
    smp->nmargin = 0;
    if (rc != WHEELSET_OK) {
        /* beyond the separatrix (n(cos A) < 0 inside tangency) the apex
         * margin at the turning point, n(cos A)/P(A)^2, continues the
         * margins below it */
        if (o->P2A > 0.0 && o->nA < 0.0) {
            smp->mmin = o->nA / o->P2A;
            smp->nmargin = 1;
        }
        return rc;
    }
    GA = ws_gc2(o->l, o->uA, o->cA, 0.0, 1.0); /* cos^2 A G(A, 0) = cos A - l */
    /* Delta(A, 0) = k - n(cos A)/P(A)^2 near tangency (as ws_orbit_point) */
    DelA = o->tangent ? o->k - o->nA / o->P2A : (GA - o->k * o->h2 * o->sA * o->sA) / o->P2A;
    GA /= o->cA * o->cA;
    if (!(GA > 0.0))
        return WHEELSET_EDOMAIN;
    marg[0] = o->apex && o->nA / o->P2A < DelA ? o->nA / o->P2A : DelA;
    smp->mmin = marg[0];
    smp->nmargin = 1;
    if (!(DelA >= 0.0))
        return WHEELSET_EDOMAIN;
    /* the integrand's limit at eps = 0: with 1 - cos theta ~ sigma Q,
     * Q = h^2 n(cos A)/(2 cos^3 A P(A)^2) (d cos theta/d psi = Z2 at (A, 0)),
     * sigma ~ A sin(2A) eps^2/2 and D(A, 0) = G(A) n(cos A) h^2/cos^2 A:
     * f(0) = h cos A G(A) sqrt(n(cos A) A/sin A) */
    f0 = o->h * o->cA * GA * sqrt(o->nA * (A / o->sA));
    if (!ws_finite(f0) || !(f0 > 0.0))
        return WHEELSET_EDOMAIN;
    smp->f0 = f0;
    /* top point (0, theta_top): psi = 0, x = A/2 */
    rc = ws_orbit_point(o, 0.0, 0.5 * A, &g, &margin, &nd[WS_NSAMPLE]);
    if (rc != WHEELSET_OK)
        return rc;
    if (margin < smp->mmin)
        smp->mmin = margin;
    if (!(margin >= 0.0))
        return WHEELSET_EDOMAIN;
    marg[WS_NSAMPLE] = margin;
    smp->ftop = g;
    for (j = 1; j < WS_NSAMPLE; j++) {
        const double *t = ws_trap_node(j - 1);
        rc = ws_orbit_integrand_at(o, t[0], t[1], t[2], &smp->f[j - 1], &margin, &nd[j]);
        if (rc != WHEELSET_OK)
            return rc;
        if (margin < smp->mmin)
            smp->mmin = margin;
        if (!(margin >= 0.0))
            return WHEELSET_EDOMAIN;
        marg[j] = margin;
    }
    /* the turning point (A, 0) */
    nd[0].cp = o->cA;
    nd[0].up = o->uA;
    nd[0].sp2 = o->sA2;
    nd[0].P = o->PA;
    nd[0].F = 0.0;
    nd[0].st = 0.0;
    nd[0].n = o->nA;
    if (ws_margins_sampled(o, nd, nd2, smp, quad, proven))
        return WHEELSET_OK;
    return ws_refine_margin(o, marg, nd, 0.5 * WS_PI / (double)WS_NSAMPLE, proven, smp->n2 ? nd2 : NULL);
}

/* period.c - the exact hunting period, the kinematic wavelength, the
 * largest closed amplitude and the kinematic conicity (ERRATA, "Exact
 * period"): the entry points of the exact analysis, their special cases
 * (tiny amplitudes, the sign of V, overflow and underflow) and the bisection
 * of wheelset_max_amplitude.  The files sharing period_impl.h hold the
 * orbit, the predicate, the quadrature and the sensitivities. */
#include "internal.h"
#include "ddouble.h"
#include "dual.h"
#include "period_impl.h"

/* Below this |A| the period may be 2 pi/omega to rounding (A^2 < 1e-40;
 * see ws_amplitude_negligible). */
#define WS_TINY_AMPLITUDE 1e-20

/*
 * |V| T of the orbit through (A, 0), A > 0 (a function of h, k, l only).
 * EDOMAIN when the orbit is not closed inside the physical region
 * (ws_orbit_physical, the predicate of wheelset_max_amplitude), ENOCONV
 * when the adaptive rule does not settle (not seen below A_max; see
 * wheelset_period).
 */
static int ws_period_scaled(const wheelset_model *m, double A, double *VT)
{
    double out[WS_NV];
    int rc = ws_period_quad(m, A, out, 0);
    if (rc != WHEELSET_OK)
        return rc;
    *VT = out[0];
    return WHEELSET_OK;
}

/* |V| T at A = 0: 2 pi h (1 - l) sqrt(k - 1 + l) (= |V| 2 pi/omega). */
double ws_period_scaled0(const wheelset_model *m)
{
    return 2.0 * WS_PI * ws_linear_scale(m);
}

/* |V| T for any finite A (negative A: the orbit of |A|). */
/*
 * True when |V| T(A) equals the linear |V| T(0) to rounding: A below
 * WS_TINY_AMPLITUDE and c A^2 < 1e-17, c = |3 mu/omega^2 + nu|/8 the
 * relative A^2 coefficient of T(A)/T(0) ((3.3.105): (2 pi/T)^2 =
 * omega^2 + (3 mu + nu omega^2) A^2/4 + ...), with mu/omega^2 and nu the
 * closed forms of wheelset_cubic_coeffs.  An absolute threshold alone is
 * not enough: with 1 - l = 1e-15 and h = 1e3, c reaches 1e27.
 */
int ws_amplitude_negligible(const wheelset_model *m, double a)
{
    double muw, nu, c;
    if (a == 0.0)
        return 1;
    if (!(a < WS_TINY_AMPLITUDE))
        return 0;
    ws_mu_nu(m->l, 1.0 - m->l, ws_kl(m), m->h * m->h, &muw, &nu);
    c = 0.125 * fabs(3.0 * muw + nu);
    return c * a * a < 1e-17; /* false for a non-finite c */
}

static int ws_period_any(const wheelset_model *m, double A, double *VT)
{
    double a = fabs(A);
    if (ws_amplitude_negligible(m, a)) {
        /* the orbit must still be physical where that can be evaluated (so
         * that EDOMAIN above A_max holds for a tiny A_max too) */
        if (a >= WS_UNSEEN_AMPLITUDE) {
            ws_orbit o;
            ws_orbit_dd dd;
            ws_samples smp;
            int rc = ws_orbit_physical(m, a, &o, &dd, &smp, 0);
            if (rc != WHEELSET_OK)
                return rc;
        }
        *VT = ws_period_scaled0(m);
        return WHEELSET_OK;
    }
    return ws_period_scaled(m, a, VT);
}

/*
 * Method: by both reversing symmetries T = 4 x (time from (A, 0) to the theta
 * axis).  With psi = A cos(eps),
 *   T = 4 int_0^{pi/2} A sin(eps)/(sin theta(psi) S(psi, theta(psi))) d eps,
 * theta(psi) in (0, pi/2) on the level set I(psi, theta) = I(A, 0).
 * The orbit (ws_orbit_point): 1 - cos theta from the invariant as a sum of
 * directly formed differences between psi and A, with k = (k - 1 + l) +
 * (1 - l) substituted so that the bracket has no term larger than the
 * geometry makes it; where its terms still cancel by more than 32 ulp (near
 * the saddle, k and l near 1/2, near tangency) from the integral of the
 * linear ODE d cos(theta)/d psi = Z2 instead, positive terms only: in P
 * with n(c) expanded about the tangency limit (ws_orbit_F_tangency) or the
 * turning point (ws_orbit_F_turning), else the bracket in double-double or
 * the integral in log P (ws_orbit_F_integral).  G and k - G from n(c) = k c^2 - c + l formed directly (from
 * n(cos A) near the saddle).  Every sine and cosine difference is formed
 * directly (sin(A + psi) = sin A cos psi + cos A sin psi, A - psi from
 * sin^2(eps/2), 1 - cos x = sin^2 x/(1 + cos x)); the node trigonometry of the
 * first 64 intervals is tabulated.
 * Quadrature: the integrand is an analytic, even, pi-periodic function of
 * eps, so the trapezoidal rule on [0, pi/2] converges geometrically: N = 8
 * intervals first (the predicate's samples, reused), then N doubles until
 * the sums for N/2 and N agree to 1e-9 relative (the error of the finer sum
 * is then about the square of that), at most 128 intervals.  The end value
 * at eps = 0 is the limit h cos A G(A) sqrt(n(cos A) A/sin A).  Near the
 * separatrix (n(cos A) << k - 1 + l) and near tangency (W(A) small) the
 * integrand has a near singularity at eps ~ +-i lam (see ws_period_scaled):
 * for lam < 0.25 the sinh transformation eps = lam sinh t and adaptive
 * Gauss-Kronrod 7-15 in t (at most 32 panels) take over; so do they, in eps,
 * when the trapezoidal sums have not settled by 128 intervals.
 * Domain: ws_orbit_physical, the predicate that defines
 * wheelset_max_amplitude (closure by n(c) > 0 on [cos A, 1], tangency, the
 * apex and base-circle margins at the turning point, the top, 7 nodes and by
 * Brent's minimisation near the turning point and around the smallest;
 * apex margins within 5e-13 of
 * their terms are recomputed in double-double).
 * Work: at most 233 orbit points for the predicate, 120 more for the
 * trapezoidal rule and 480 for Gauss-Kronrod: 833; each point is one closed
 * form or one Gauss-Legendre sum of at most 64 x 8 terms.
 * Special cases: A < 0 gives the same orbit as |A| (T even in A); |A| < 1e-20
 * gives 2 pi/omega; V < 0 runs the orbit backwards (same T, |V| is used);
 * V = 0: EDOMAIN (no motion, infinite period).  EDOMAIN also when |A| exceeds
 * wheelset_max_amplitude or T overflows or is below DBL_MIN (ws_normal);
 * EINVAL for NULL, non-finite A or a non-physical model; ENOCONV if the
 * Gauss-Kronrod rule needs more than 32 panels (not seen).
 * Accuracy: see the header and docs/PERFORMANCE.md (tests/test_period_ref.c:
 * an independent mpmath reference at 100 and 200 digits on random models of
 * the whole box; tests/test_period_edges.c: failures reproduced at the
 * edges of the box).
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
    if (!ws_normal(v))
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
    if (!ws_normal(v))
        return WHEELSET_EDOMAIN;
    *lambda = v;
    return WHEELSET_OK;
}

/* Steps of Brent's root finder in wheelset_max_amplitude's search, before
 * its bisection. */
#define WS_AMAX_ZEROIN 24

/* One step of wheelset_max_amplitude's search: ws_orbit_physical at A
 * (taken as holding below WS_UNSEEN_AMPLITUDE, with the margins v0 of the
 * origin) and the margin it is located by: the smallest at the samples
 * where it holds, the failing sample's where one fails; where none failed
 * (the orbit left the closure or tangency, or the search between the
 * samples failed) the line through the last two holding points (pl, fpl)
 * and (pv, fpv), when it is negative at A, else -v0. */
static int ws_amax_eval(const wheelset_model *m, double A, double v0, const double line[4],
                        double *f, int *pseudo)
{
    ws_orbit o;
    ws_orbit_dd dd;
    ws_samples smp;
    double fl = 0.0;
    *pseudo = 0;
    if (A < WS_UNSEEN_AMPLITUDE) {
        *f = v0;
        return 1;
    }
    if (ws_orbit_physical(m, A, &o, &dd, &smp, 0) == WHEELSET_OK) {
        *f = smp.mmin;
        return 1;
    }
    if (smp.nmargin && smp.mmin < 0.0 && ws_finite(smp.mmin)) {
        *f = smp.mmin;
        return 0;
    }
    if (line[0] < line[2] && line[1] > line[3]) /* both operands safe either way */
        fl = line[3] + (line[3] - line[1]) / (line[2] - line[0]) * (A - line[2]);
    *f = fl < 0.0 && ws_finite(fl) ? fl : -v0;
    *pseudo = 1;
    return 0;
}

/*
 * The largest double in [0, hi0) at which ws_orbit_physical holds, hi0
 * failing: the bracket [lo, hi] (lo holding, from lo = 0; hi failing) is
 * narrowed first by at most WS_AMAX_ZEROIN steps of Brent's root finder
 * (Brent 1973, "Algorithms for minimization without derivatives", ch. 4:
 * inverse quadratic and linear interpolation, bisection where they do not
 * shrink the bracket fast enough) on the margin of ws_amax_eval, whose sign
 * is taken from the predicate, down to about 4 ulp; then by bisection on
 * the bit patterns (positive doubles are ordered as their representations,
 * so at most 63 steps reach adjacent doubles).  Every step keeps lo holding
 * and hi failing, so the result is a boundary of the predicate, the
 * bisection's wherever the predicate changes once in the bracket (near
 * A_max the binding margin is a smooth function of A, decided in
 * double-double within rounding of zero); the root finder only saves
 * steps.
 */
static double ws_amax_search(const wheelset_model *m, double hi0)
{
    union { double d; uint64_t u; } lo, hi, mid;
    double kl = ws_kl(m), v0, a, b, c, fa, fb, fc, f, d, e, line[4];
    int pa, pb, pc, sa, sb, sc, it;
    /* the margins at the origin: 1 - l (base), k - 1 + l (apex, l != 0) */
    v0 = m->l != 0.0 && kl < 1.0 - m->l ? kl : 1.0 - m->l;
    line[0] = line[2] = 0.0;
    line[1] = line[3] = v0;
    /* b: the latest point, a: the previous one, c: the latest on the other
     * side of b (p*: whether the predicate holds there); hi0 has no margin */
    a = 0.0;
    fa = v0;
    pa = 1;
    sa = 0;
    c = hi0;
    fc = -v0;
    pc = 0;
    sc = 1;
    b = 0.5 * hi0;
    pb = ws_amax_eval(m, b, v0, line, &fb, &sb);
    d = e = b - a;
    for (it = 0; it < WS_AMAX_ZEROIN; it++) {
        double tol, xm, p, q, r, sr, num, den;
        int iqi;
        if (pb) { /* the line through the last two holding points */
            line[0] = line[2];
            line[1] = line[3];
            line[2] = b;
            line[3] = fb;
        }
        if (pb == pc) { /* a lies on the other side of b */
            c = a;
            fc = fa;
            pc = pa;
            sc = sa;
            d = e = b - a;
        }
        if (sc && line[0] < line[2] && line[1] > line[3]) {
            /* no margin at c: the latest line, where it is negative */
            f = line[3] + (line[3] - line[1]) / (line[2] - line[0]) * (c - line[2]);
            if (f < 0.0 && ws_finite(f))
                fc = f;
        }
        if (fabs(fc) < fabs(fb)) { /* b: the point of the smaller margin */
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
            pa = pb;
            pb = pc;
            pc = pa;
            sa = sb;
            sb = sc;
            sc = sa;
        }
        tol = 2.0 * DBL_EPSILON * fabs(b);
        xm = 0.5 * (c - b);
        if (!(fabs(xm) > tol))
            break;
        if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
            /* every quotient below has a nonzero denominator and a
             * magnitude below 1e100, on whichever branch it is evaluated */
            num = fabs(fa) > fabs(fb) ? fb : 0.0;
            den = fabs(fa) > fabs(fb) ? fa : 1.0;
            sr = num / den;
            iqi = a != c && fabs(fa) < 1e100 * fabs(fc);
            den = iqi ? fc : 1.0;
            if (iqi) { /* inverse quadratic interpolation */
                q = fa / den;
                r = fb / den;
                p = sr * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0));
                q = (q - 1.0) * (r - 1.0) * (sr - 1.0);
            } else { /* linear */
                p = 2.0 * xm * sr;
                q = 1.0 - sr;
            }
            if (p > 0.0)
                q = -q;
            else
                p = -p;
            if (2.0 * p < 3.0 * xm * q - fabs(tol * q) && p < fabs(0.5 * e * q)) {
                e = d;
                d = p / (q != 0.0 ? q : 1.0); /* q != 0 there */
            } else {
                d = e = xm; /* bisection */
            }
        } else {
            d = e = xm;
        }
        a = b;
        fa = fb;
        pa = pb;
        sa = sb;
        b += fabs(d) > tol ? d : (xm > 0.0 ? tol : -tol);
        pb = ws_amax_eval(m, b, v0, line, &fb, &sb);
    }
    if (pb == pc) /* the step limit ended the loop after a step to c's side */
        c = a;
    lo.d = pb ? b : c;
    hi.d = pb ? c : b;
    /* every step lies inside the bracket, so the holding end stays below
     * the failing one; kept for safety: */
    if (!(lo.d >= 0.0 && lo.d < hi.d && hi.d <= hi0)) {
        lo.d = 0.0;
        hi.d = hi0;
    }
    while (hi.u - lo.u > 1u) {
        mid.u = lo.u + (hi.u - lo.u) / 2u;
        if (ws_amax_eval(m, mid.d, v0, line, &f, &sa))
            lo.u = mid.u;
        else
            hi.u = mid.u;
    }
    return lo.d;
}

/*
 * Method: the largest A for which ws_orbit_physical holds (the orbit through
 * (A, 0) closed inside the separatrix and tangency, apex and base-circle
 * margins >= 0 along it) on [0, atan(1/h)]: Brent's root finder on the
 * smallest sample margin narrows the bracket to a few ulp, then bisection
 * over the bit patterns of the doubles (positive doubles are ordered as
 * their bits) reaches adjacent doubles (ws_amax_search):
 * wheelset_period(A_max) succeeds and the next double above fails.  The
 * result depends on h, k, l only.
 * Where the binding margin is within rounding of zero along the whole orbit
 * (near the separatrix with small l: for l = 0 the apex curve is the
 * separatrix, so then A_max is the saddle psi_s = acos((1 + sqrt(1 - 4kl))/(2k))
 * itself, and the apex check is implied by closure), the apex margins are
 * recomputed in double-double (ws_margins_dd), which keeps A_max within a
 * few ulp of the boundary instead of ~eps/sqrt(l) relative.
 * On the test sets the binding point is the top of the orbit (0, theta_top):
 * the apex condition for (h, k, l) = (0.5, 1.36, 0.1) (A_max = 0.71228 rad,
 * below psi_s = 0.90725) and (0.5, 1.36, 0.2) (A_max = 0.73706), the
 * base-circle condition for the real wheelset (R, alpha, r, d) = (0.46 m,
 * atan(1/40), 0.3 m, 0.75 m) (A_max = 0.20228 rad).  For steep cones
 * (h > ~1) the margin can dip between the ends; the search finds it.
 * Elsewhere the base-circle condition can bind at the turning point close
 * to tangency, where the period grows like log(1/W(A)).
 * Accuracy: tests/test_period_edges.c and tests/test_period_ref.c (independent
 * high-precision boundaries).  Work: at most 1 + 1 + WS_AMAX_ZEROIN + 63 =
 * 89 predicate evaluations (typically 10-12) of at most 233 orbit points.
 * Special cases: EDOMAIN if no positive amplitude can be verified: only far
 * outside the documented box (e.g. h > 1e20, where h^2 overflows and the
 * result would lie below WS_UNSEEN_AMPLITUDE, where the bisection does not
 * evaluate the predicate).  The period's shortcut T(A) = T(0) applies only
 * where the A^2 term is below 1e-17 relative (ws_amplitude_negligible).
 * Errors: EINVAL for NULL or a non-physical model.
 */
int wheelset_max_amplitude(const wheelset_model *m, double *A_max)
{
    double a;
    ws_orbit o;
    ws_orbit_dd dd;
    ws_samples smp;
    if (wheelset_model_check(m) != WHEELSET_OK || !A_max)
        return WHEELSET_EINVAL;
    /* tangency |h tan A| < 1 bounds A (no overflow of 1/h) */
    a = atan2(1.0, m->h);
    if (ws_orbit_physical(m, a, &o, &dd, &smp, 0) != WHEELSET_OK)
        a = ws_amax_search(m, a);
    /* else: not reached for a physical model, kept for safety */
    if (!(a > 0.0))
        return WHEELSET_EDOMAIN;
    /* below WS_UNSEEN_AMPLITUDE the bisection took the orbit as physical
     * unseen (its predicate could underflow): a result there (only far
     * outside the documented box, e.g. h > 1e20) cannot be verified */
    if (a < WS_UNSEEN_AMPLITUDE)
        return WHEELSET_EDOMAIN;
    /* wheelset_period must succeed at A_max: far outside the box its
     * quadrature can fail where the predicate holds (fuzz_beyond: h = 1e-8,
     * k = 2e301, l = -8, A_max = 2e-150), and then no amplitude is verified */
    {
        double VT;
        if (ws_period_any(m, a, &VT) != WHEELSET_OK)
            return WHEELSET_EDOMAIN;
    }
    *A_max = a;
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
    v = m.h * (1.0 - m.l) * ws_kl(&m) * r * r;
    if (!ws_normal(v) || !(v > 0.0)) /* overflowing or subnormal, as lambda */
        return WHEELSET_EDOMAIN;
    *gamma_kin = v;
    return WHEELSET_OK;
}

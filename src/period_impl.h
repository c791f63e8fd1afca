/*
 * period_impl.h - what the files of the exact analysis share; never
 * installed.  Include it after internal.h, ddouble.h and dual.h (it
 * includes nothing, so that scripts/amalgamate.sh can inline it once).
 *
 * The exact period is a quadrature on the first integral, independent of
 * the integrators (ERRATA, "Exact period"):
 *   period.c          entry points: wheelset_period, wheelset_wavelength,
 *                     wheelset_max_amplitude, wheelset_kinematic_conicity
 *   period_orbit.c    the orbit through (A, 0) on the invariant: turning
 *                     point, 1 - cos theta(psi), the integrand and the
 *                     apex/base margins at a point, in double and, where
 *                     double cannot decide, double-double
 *   period_margins.c  the physical-orbit predicate (the margins' minimum
 *                     along the orbit) that defines A_max
 *   period_slope.c    a bound of the second order for the margins between
 *                     two orbit points (the minimiser's early exit)
 *   period_quad.c     the quadrature rules: trapezoidal, sinh-mapped
 *                     adaptive Gauss-Kronrod
 *   period_sens.c     the partials of the integrand in dual arithmetic and
 *                     wheelset_period_sens, wheelset_wavelength_sens
 * Data flow: period.c -> period_quad.c (ws_period_quad) -> period_margins.c
 * (ws_orbit_physical) -> period_orbit.c (ws_orbit_setup, ws_orbit_point);
 * with partials, period_quad.c calls period_sens.c's node functions.
 */
#ifndef WHEELSET_PERIOD_IMPL_H
#define WHEELSET_PERIOD_IMPL_H

/* Below this A the bisection of wheelset_max_amplitude takes an orbit as
 * physical without evaluating it (sin^2 A would underflow); above, every
 * bisection step evaluates the predicate, so A_max can be tiny (k - 1 + l
 * = 1e59: A_max ~ 1e-33). */
#define WS_UNSEEN_AMPLITUDE 1e-150

/* Intervals of the first trapezoidal sum, whose margins are kept. */
#define WS_NSAMPLE 8

/* Nodes with tabulated trigonometry: those of the sums with 8 ... 64
 * intervals. */
#define WS_NTABLE 63

/* Below this lam (the distance of the integrand's near singularity from
 * eps = 0) the period uses the sinh-transformed Gauss-Kronrod rule: the
 * trapezoidal rule would need about 9/lam intervals. */
#define WS_SINH_LAMBDA 0.25

/* The closed form of 1 - cos theta on the orbit is used while the sum of
 * the magnitudes of its bracket's terms is at most this many times the
 * bracket (its rounding error, in ulp); beyond, the integral form. */
#define WS_BETA_COND 32.0

/* The orbit through (A, 0), 0 < A < pi/2, and the values at its turning
 * point, every difference formed directly (see wheelset_period). */
typedef struct ws_orbit {
    double h, h2, B, k, l;
    double kl;            /* k - 1 + l (ws_kl) */
    double A, cA, sA, uA; /* cos A, sin A, 1 - cos A */
    double P2A, PA, WA;   /* P(A)^2 = cos^2 A - h^2 sin^2 A, P(A) = cos A W(A), W(A) */
    double sA2, cAWA, cA2WA, ih; /* sin^2 A, cos A W(A), cos^2 A W(A), 1/h: the
                                  * orbit points' constant factors */
    double nA;            /* n(cos A) = cos^2 A (k - G(A, 0)), > 0 below the saddle */
    int apex;             /* 0 when l = 0: the apex curve is the separatrix */
    int tangent;          /* h tan A > 0.999: P(A)^2 from double-double, base
                           * margin as k - (k - Delta) (ws_orbit_point) */
    struct ws_orbit_dd *dd; /* the turning point in double-double, on demand */
    const struct ws_orbit_sens *sens; /* non-NULL: the quadrature also sums partials */
} ws_orbit;

/* The orbit's turning-point values in double-double (ws_margins_dd),
 * filled on first use; and (logs = 1) log P(A), log h, which only the
 * integral form of 1 - cos theta needs (ws_orbit_gl_panels), likewise. */
typedef struct ws_orbit_dd {
    int ready;
    ws_dd h2, B, e, sA, uA, cA, sA2, PA2, PA, WA;
    ws_dd cAWA, cA2WA; /* cos A W(A), cos^2 A W(A) */
    int logs;
    double logPA, logh;
    /* (c0s = 1: computed, 2: the tangency form does not apply) cos psi at
     * the tangency limit c0 = h/sqrt(1 + h^2), n(c0) and 2 k c0 - 1, each
     * from double-double (ws_orbit_F_tangency) */
    int c0s;
    double c0, n0, e2;
    /* (eAs = 1: computed, 2: the turning-point form does not apply)
     * 2 k cos A - 1, from double-double below 1/2 (ws_orbit_F_turning) */
    int eAs;
    double eA;
} ws_orbit_dd;

/* The orbit's parameters and turning point as duals. */
typedef struct ws_orbit_sens {
    ws_dual A, A2, h, h2, B, invB, k, l, kl, oml, omk2;
    ws_dual cA, sA, uA, P2A, PA, WA, nA;
    /* the same, where they depend on A and h only */
    ws_dual2 A_2, A2_2, h_2, h2_2, B_2, invB_2, cA_2, sA_2, uA_2, P2A_2, PA_2, WA_2;
} ws_orbit_sens;

/* An orbit point's values that bound the margins between points
 * (ws_orbit_point, period_margins.c's ws_margins_bounded): cos psi,
 * 1 - cos psi, sin^2 psi, P(psi), F = 1 - cos theta, sin theta, n(cos psi). */
typedef struct ws_node {
    double cp, up, sp2, P, F, st, n;
} ws_node;

/* Number of sums the quadrature keeps: the period alone, or the period and
 * its four partials. */
#define WS_NV (1 + WS_NP)

/* The first trapezoidal sum's samples of an orbit: the ends f0 (the limit
 * at eps = 0), ftop (eps = pi/2) and the 7 interior values, with the margins
 * at all 9. */
typedef struct ws_samples {
    double f0, ftop, f[WS_NSAMPLE - 1];
    /* nmargin = 1: mmin is the smallest apex/base margin at the samples
     * computed (the turning point first, then the top and the interior
     * nodes; negative: the one that failed), which wheelset_max_amplitude's
     * search interpolates; 0: none was computed */
    int nmargin;
    double mmin;
    /* n2 = 1: the integrand at the WS_NSAMPLE new nodes of the next
     * trapezoidal sum (rows WS_NSAMPLE - 1 ... of ws_trap_node), f2, which
     * ws_orbit_physical computed for its margins' bound (quad = 1) */
    int n2;
    double f2[WS_NSAMPLE];
    /* their partials (wheelset_period_sens only: ws_sens_samples) */
    double d0[WS_NP], dtop[WS_NP], df[WS_NSAMPLE - 1][WS_NP];
} ws_samples;

/* period_quad.c: the trapezoidal nodes k pi/16 .. k pi/128 (cos, sin, sin^2/2) */
const double *ws_trap_node(long t);
int ws_period_quad(const wheelset_model *m, double A, double out[WS_NV], int sens);
int ws_trap_needs16(const ws_samples *smp);

/* period_orbit.c */
int ws_orbit_setup(const wheelset_model *m, double A, ws_orbit *o, ws_orbit_dd *dd);
int ws_orbit_point(const ws_orbit *o, double psi, double x, double *g, double *margin,
                   ws_node *nd);
int ws_orbit_dd_ready(const ws_orbit *o);

/* n(cos A) below this fraction of its terms (ws_orbit_n_terms) is formed in
 * double-double (ws_orbit_setup): its double value would lose more than 3
 * digits. */
#define WS_N_DD 1e-3

/* The terms of n(cos A) = (k - 1 + l) + (1 - cos A)(1 - 2k + k (1 - cos A))
 * as ws_n_of_u sums them: its double value is within a few ulp of them. */
static inline double ws_orbit_n_terms(const ws_orbit *o)
{
    return o->kl + o->uA * fabs(1.0 - 2.0 * o->k) + o->k * o->uA * o->uA + o->l;
}

/* 1 - cos theta at an orbit point where the closed form's bracket cancels,
 * as sums of positive terms in P (period_orbit.c): 1 with *F set, 0 where
 * the form does not apply.  W = W(psi), Pp = P(psi), dPp = P(psi) - P(A),
 * q = h dPp/(h^2 + P(psi) P(A)). */
int ws_orbit_F_tangency(const ws_orbit *o, double W, double Pp, double dPp, double q, double *F);
int ws_orbit_F_turning(const ws_orbit *o, double W, double Pp, double dPp, double *F);
/* The Gauss-Legendre rule of the integral form of 1 - cos theta: m panels
 * of 2 npt nodes, the npt nonnegative nodes x and their weights wt. */
typedef struct ws_gl_rule {
    int m, npt;
    const double *x, *wt;
} ws_gl_rule;
void ws_orbit_gl_panels(const ws_orbit *o, double L, ws_gl_rule *r);
void ws_gl_offsets(const ws_gl_rule *rule, double pw, double g[16], double gm[16], double E[64],
                   double M[64]);
int ws_orbit_integrand_at(const ws_orbit *o, double ce, double se, double sh2, double *f,
                          double *margin, ws_node *nd);
int ws_orbit_integrand(const ws_orbit *o, double eps, double *f, double *margin, ws_node *nd);

/* period_margins.c */
double ws_orbit_layer(const ws_orbit *o);
double ws_margins_terms(const ws_orbit *o);
int ws_orbit_physical(const wheelset_model *m, double A, ws_orbit *o, ws_orbit_dd *dd,
                      ws_samples *smp, int quad);

/* period_slope.c: the orbit's constants beta_A, Q_A of the bound (state
 * -1: not yet computed, 0: not available, 1: computed) */
typedef struct ws_slope_consts {
    int state;
    double bA, dbA, QA, dQA; /* with bounds of their errors */
} ws_slope_consts;
int ws_margins_slope(const ws_orbit *o, const ws_node *a, const ws_node *b, double tn, int need,
                     ws_slope_consts *sc);

/* period_sens.c */
int ws_quad_integrand_at(const ws_orbit *o, double ce, double se, double sh2, double f[WS_NV]);
int ws_quad_integrand(const ws_orbit *o, double eps, double f[WS_NV]);
int ws_sens_small(const double val[WS_NV], const double err[WS_NV], double tol);
int ws_sens_samples(const ws_orbit *o, ws_orbit_sens *os, ws_samples *smp);
int ws_sens_accurate(const ws_orbit *o, const ws_orbit_sens *os, const double X[WS_NV]);

/* period.c */
double ws_period_scaled0(const wheelset_model *m);
int ws_amplitude_negligible(const wheelset_model *m, double a);

#endif

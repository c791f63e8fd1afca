/*
 * internal.h - pieces shared by the library's source files; never installed.
 *
 * The trigonometric parts of a state (cos psi, W, G, ...) are needed by the
 * contact solver, the fields, the phase-plane functions and the invariant:
 * they are computed here, once, by ws_state_init.
 */
#ifndef WHEELSET_INTERNAL_H
#define WHEELSET_INTERNAL_H

#include "wheelset.h"

#include <float.h>
#include <math.h>
#include <stdint.h>

/* For the few helpers that must be expanded where they are called (the
 * field's code in the integrators' inner loops and the fields' entry
 * points), whatever the compiler's size heuristics say. */
#if defined(__GNUC__)
#define WS_ALWAYS_INLINE static inline __attribute__((always_inline))
#else
#define WS_ALWAYS_INLINE static inline
#endif

/* For the rare paths of a hot function (the double-double fallbacks of the
 * period's orbit point), kept out of line so that the common path's values
 * stay in registers.  gcc inlines a static function called once whatever
 * its size, and a call left inside the common path then spills its live
 * doubles (no xmm register survives a call): each such change has cost the
 * exact period 10-20% (docs/PERFORMANCE.md, "The orbit point in
 * registers"); `objdump -d` of period_orbit.o shows what ws_orbit_point
 * calls. */
#if defined(__GNUC__)
#define WS_NOINLINE static __attribute__((noinline))
#define WS_NOINLINE_SHARED __attribute__((noinline))
#else
#define WS_NOINLINE static
#define WS_NOINLINE_SHARED
#endif
/* WS_NOINLINE_SHARED: the same for such a path that a white-box test calls
 * too (declared in an internal header; the amalgamation makes it static). */

/* pi, for the formulas that need it (one definition for the amalgamation). */
#define WS_PI 3.14159265358979323846

/* pi/2 rounded down to a double: |psi| >= WS_PI_2 is outside the Euler chart. */
#define WS_PI_2 1.57079632679489661923

/* 1 when x is neither NaN nor infinite.  Tested on the exponent bits: it
 * raises no floating-point exception (x - x would raise invalid for Inf,
 * an ordered comparison for NaN) and survives -ffinite-math-only. */
static inline int ws_finite(double x)
{
    union { double d; uint64_t u; } v;
    v.d = x;
    return ((v.u >> 52) & 0x7ffu) != 0x7ffu;
}

/* log(DBL_MAX) and log(DBL_MIN): exp beyond them overflows or underflows,
 * and libm would set errno (ERANGE), which the library promises not to. */
#define WS_LOG_DBL_MAX 709.782712893384
#define WS_LOG_DBL_MIN (-708.3964185322641)

/* e^x for x <= WS_LOG_DBL_MAX (the caller checks), 0 below DBL_MIN: the
 * same value up to the subnormal range, without touching errno. */
static inline double ws_exp(double x)
{
    return x < WS_LOG_DBL_MIN ? 0.0 : exp(x);
}

/* 1 when x is finite and |x| >= DBL_MIN: a period or wavelength below DBL_MIN
 * would be subnormal (fewer than 53 bits: 1.2e-4 off at 2e-320) or 0, so
 * such a result is refused as an overflowing one is. */
static inline int ws_normal(double x)
{
    return ws_finite(x) && fabs(x) >= DBL_MIN;
}

/* 1 when x[0 .. n) are all finite (the one all-finite loop of the library). */
static inline int ws_all_finite(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (!ws_finite(x[i]))
            return 0;
    return 1;
}

/* k - 1 + l (R-hat/(d h)) and 1 - l (d-hat/d) of the model's doubles, each
 * with a single rounding, so that a tiny k - 1 + l keeps its digits: 1 - l
 * is exact for l >= 1/2 (Sterbenz), and so is k - 1 for 1/2 <= k <= 2; for
 * k > 2 the result exceeds 1, for k, l < 1/2 it is negative. */
static inline double ws_kl(const wheelset_model *m)
{
    return m->l >= 0.5 ? m->k - (1.0 - m->l) : (m->k - 1.0) + m->l;
}

/* |V|/omega = h (1 - l) sqrt(k - 1 + l) ((3.1.16), (3.1.19)): the linear
 * time scale, shared by wheelset_omega and the period's T(0) = 2 pi of it
 * over |V|. */
static inline double ws_linear_scale(const wheelset_model *m)
{
    return m->h * (1.0 - m->l) * sqrt(ws_kl(m));
}

/* mu/omega^2 and nu of the corrected field (3.2.16), closed forms derived
 * with sympy (tests/derive/cubic_coeffs.py); one_l = 1 - l, kl = k - 1 + l
 * (ws_kl), h2 = h^2.  Shared by wheelset_cubic_coeffs and the period's
 * small-amplitude test. */
static inline void ws_mu_nu(double l, double one_l, double kl, double h2, double *mu_over_omega2,
                            double *nu)
{
    *mu_over_omega2 = 1.0 / one_l - 1.0 / 6.0 + (1.0 - 2.0 * l) / (2.0 * kl);
    *nu = 1.0 - 0.5 * h2 * (kl + 1.0) + (2.0 * h2 * kl - 5.0) / one_l - (1.0 - 2.0 * l) / kl;
}

/* 1 - cos x = sin^2 x/(1 + cos x), without the cancellation of 1 - cos x,
 * from s = sin x and c = cos x > 0 (the fields' state and the period's
 * orbit). */
static inline double ws_one_minus_cos(double s, double c)
{
    return s * s / (1.0 + c);
}

/* n(c) = k c^2 - c + l at c = cos psi, given u = 1 - cos psi as well:
 * for c >= 1/2 as n = (k - 1 + l) + u (1 - 2k + k u), for c < 1/2 as
 * (k c - 1) c + l (there the first form's terms, ~k, cancel to ~l).
 * cos^2 psi (k - G) = n + cos psi (1 - cos theta): the numerator of k - G,
 * which vanishes at the saddles (psi_3,4, 0) and tends to k - 1 + l at the
 * origin. */
static inline double ws_n_of_u(double k, double kl, double l, double u, double c)
{
    return u <= 0.5 ? kl + u * ((1.0 - 2.0 * k) + k * u) : (k * c - 1.0) * c + l;
}

/* cos^2 psi G = cos theta cos psi - l, given u = 1 - cos psi, c = cos psi,
 * F = 1 - cos theta and cos theta: as (1 - l) - u - c F for c >= 1/2 (a
 * small 1 - l keeps its digits), as c cos theta - l below. */
static inline double ws_gc2(double l, double u, double c, double F, double cth)
{
    return u <= 0.5 ? ((1.0 - l) - u) - c * F : c * cth - l;
}

/* The parts of a state (psi, theta) that every formula of section 2.3 uses. */
typedef struct ws_state {
    double cpsi, spsi;   /* cos psi > 0, sin psi */
    double cth, sth;     /* cos theta, sin theta */
    double cW2;          /* cos^2 psi W^2 = cos^2 psi - h^2 sin^2 psi > 0 */
    double W2, W;        /* W^2 = 1 - h^2 tan^2 psi (2.3.16), W */
    double upsi;         /* 1 - cos psi */
    double uth;          /* 1 - cos theta */
    double Gc2;          /* cos^2 psi G = cos theta cos psi - l */
    double G;            /* (cos theta cos psi - l)/cos^2 psi, ERRATA notation */
    double kG;           /* k - G */
} ws_state;

/* WHEELSET_OK, or EINVAL (NULL m, non-physical m, non-finite angle) or
 * EDOMAIN (|psi| >= pi/2 or |h tan psi| >= 1).  Defined in geometry.c. */
int ws_state_init(const wheelset_model *m, double psi, double theta, ws_state *s);

/* The psi/theta check of ws_state_init without the trigonometry of theta:
 * EINVAL/EDOMAIN as ws_state_init; on success *cpsi, *spsi, *cW2. */
int ws_psi_check(const wheelset_model *m, double psi, double *cpsi, double *spsi, double *cW2);

/* Complete elliptic integrals by the AGM (elliptic.c), for m + m1 = 1 given
 * both, 0 <= m < 1, m1 >= 1e-300: ws_agm_kt gives K(m) and
 * T = ((K - E)/m)/K - 1/2; ws_ellip_qd gives K, Q = (K - E)/m and
 * D = (E - m1 K)/(m m1), each without cancellation (pi/4 both at m = 0). */
void ws_agm_kt(double m, double m1, double *K, double *T);
void ws_ellip_qd(double m, double m1, double *K, double *Q, double *D);

/* Eigenvalues wr + i wi of the real n x n matrix a (row-major, n <= 4)
 * by balancing, Hessenberg reduction and Francis' double-shift QR
 * (eigen4.c); complex ones as conjugate pairs with identical real parts.
 * WHEELSET_OK or WHEELSET_ENOCONV. */
int ws_eigen4(const double a[16], int n, double wr[4], double wi[4]);

/* Roots wr + i wi of the monic quartic s^4 + c[3] s^3 + ... + c[0] by the
 * Aberth-Ehrlich iteration (quartic.c), as exact conjugate pairs or real.
 * WHEELSET_OK, WHEELSET_EDOMAIN (scaling overflows) or WHEELSET_ENOCONV. */
int ws_quartic_roots(const double c[4], double wr[4], double wi[4]);

/* p(z) = pr + i pi and p'(z) = dr + i di of the monic quartic
 * z^4 + d[3] z^3 + ... + d[0] at z = x + i y, by Horner's rule (quartic.c). */
void ws_quartic_eval(const double d[4], double x, double y, double *pr, double *pi, double *dr,
                     double *di);

/* The bodies of ws_psi_check and ws_state_init for a model already checked
 * (wheelset_model_check once per call: the integrators of the field,
 * rk4_field.c); geometry.c documents the method.  ws_psi_part: EINVAL for a
 * non-finite psi, EDOMAIN as ws_psi_check.  ws_state_theta: the rest of the
 * state for a finite theta, given s->cpsi, s->spsi, s->cW2. */
WS_ALWAYS_INLINE int ws_psi_part(const wheelset_model *m, double psi, double *cpsi, double *spsi,
                                 double *cW2)
{
    double c, s, as, p;
    if (!ws_finite(psi))
        return WHEELSET_EINVAL;
    if (!(fabs(psi) < WS_PI_2))
        return WHEELSET_EDOMAIN;
    c = cos(psi);
    s = sin(psi);
    as = m->h * fabs(s);
    p = (c - as) * (c + as);
    if (!(p > 0.0) || !(c > 0.0))
        return WHEELSET_EDOMAIN;
    *cpsi = c;
    *spsi = s;
    *cW2 = p;
    return WHEELSET_OK;
}

WS_ALWAYS_INLINE void ws_state_theta(const wheelset_model *m, double theta, ws_state *s)
{
    const double c2 = s->cpsi * s->cpsi;
    s->cth = cos(theta);
    s->sth = sin(theta);
    s->W2 = s->cW2 / c2;
    s->W = sqrt(s->W2);
    s->upsi = ws_one_minus_cos(s->spsi, s->cpsi);
    s->uth = s->cth > 0.0 ? ws_one_minus_cos(s->sth, s->cth) : 1.0 - s->cth;
    s->Gc2 = ws_gc2(m->l, s->upsi, s->cpsi, s->uth, s->cth);
    s->G = s->Gc2 / c2;
    s->kG = (ws_n_of_u(m->k, ws_kl(m), m->l, s->upsi, s->cpsi) + s->cpsi * s->uth) / c2;
}

/* The rules of a physical model (model.c documents them), in the order they
 * are checked: the first that fails, or WS_MODEL_VALID.  The one
 * implementation of the rules: wheelset_model_check, every function taking
 * a model (through ws_model_ok) and wheelset_model_problem's sentences
 * (problem.c) all read it, so they cannot disagree. */
enum ws_model_fault {
    WS_MODEL_VALID = 0,
    WS_MODEL_NULL,
    WS_MODEL_H_NONFINITE,
    WS_MODEL_K_NONFINITE,
    WS_MODEL_L_NONFINITE,
    WS_MODEL_V_NONFINITE,
    WS_MODEL_H_NONPOSITIVE,   /* h > 0 */
    WS_MODEL_L_NOT_BELOW_ONE, /* 1 - l > 0: d-hat > 0 */
    WS_MODEL_KL_NONPOSITIVE,  /* k - 1 + l > 0: R-hat > 0 */
    WS_MODEL_FAULTS
};

static inline int ws_model_fault(const wheelset_model *m)
{
    if (!m)
        return WS_MODEL_NULL;
    if (!ws_finite(m->h))
        return WS_MODEL_H_NONFINITE;
    if (!ws_finite(m->k))
        return WS_MODEL_K_NONFINITE;
    if (!ws_finite(m->l))
        return WS_MODEL_L_NONFINITE;
    if (!ws_finite(m->V))
        return WS_MODEL_V_NONFINITE;
    if (!(m->h > 0.0))
        return WS_MODEL_H_NONPOSITIVE;
    if (!(1.0 - m->l > 0.0))
        return WS_MODEL_L_NOT_BELOW_ONE;
    if (!(ws_kl(m) > 0.0))
        return WS_MODEL_KL_NONPOSITIVE;
    return WS_MODEL_VALID;
}

/* wheelset_model_check's test, for inlining. */
static inline int ws_model_ok(const wheelset_model *m)
{
    return ws_model_fault(m) == WS_MODEL_VALID;
}

/* The rules of a geometry (wheelset_model_from_geometry, model.c), in the
 * order they are checked: the first that fails, WS_GEOMETRY_MODEL +
 * ws_model_fault when the geometry's own rules hold but the model it gives
 * does not, or WS_GEOMETRY_VALID with the model in *m (written only then).
 * Read by wheelset_model_from_geometry and wheelset_geometry_problem. */
enum ws_geometry_fault {
    WS_GEOMETRY_VALID = 0,
    WS_GEOMETRY_NULL,
    WS_GEOMETRY_R_NONFINITE,
    WS_GEOMETRY_R_NONPOSITIVE,
    WS_GEOMETRY_ALPHA_NONFINITE,
    WS_GEOMETRY_ALPHA_NONPOSITIVE,
    WS_GEOMETRY_ALPHA_NOT_BELOW_PI_2,
    WS_GEOMETRY_RAIL_NONFINITE,
    WS_GEOMETRY_RAIL_NEGATIVE,
    WS_GEOMETRY_D_NONFINITE,
    WS_GEOMETRY_D_NONPOSITIVE,
    WS_GEOMETRY_V_NONFINITE,
    WS_GEOMETRY_MODEL /* + a ws_model_fault other than WS_MODEL_VALID */
};

int ws_geometry_fault(const wheelset_geometry *g, wheelset_model *m);

/* ws_state_init, for inlining into the fields' entry points (fields.c):
 * the same checks in the same order, the same formulas. */
WS_ALWAYS_INLINE int ws_state_init_inline(const wheelset_model *m, double psi, double theta,
                                          ws_state *s)
{
    int rc;
    if (!s || !ws_finite(theta) || !ws_model_ok(m))
        return WHEELSET_EINVAL;
    rc = ws_psi_part(m, psi, &s->cpsi, &s->spsi, &s->cW2);
    if (rc != WHEELSET_OK)
        return rc;
    ws_state_theta(m, theta, s);
    return WHEELSET_OK;
}

/* The state of Y's q = (x/d, phi, psi, theta): x/d and phi are cyclic but
 * must be finite (EINVAL), then ws_state_init_inline of (psi, theta). */
WS_ALWAYS_INLINE int ws_state_init_q(const wheelset_model *m, const double q[4], ws_state *s)
{
    if (!ws_finite(q[0]) || !ws_finite(q[1]))
        return WHEELSET_EINVAL;
    return ws_state_init_inline(m, q[2], q[3], s);
}

/* Contact points on the axis, units of d, (2.3.30)-(2.3.31):
 * chi_l = Sigma + Delta, chi_r = Sigma - Delta. */
void ws_contact_chi(const wheelset_model *m, const ws_state *s, double *chi_l, double *chi_r);

/* D = G (k - G) h^2 + sin^2 theta W^2, the denominator of S (ERRATA). */
static inline double ws_denominator(const wheelset_model *m, const ws_state *s)
{
    return s->G * s->kG * (m->h * m->h) + s->sth * s->sth * s->W2;
}

/* Z2 = h^2 sin psi (k - G)/(cos^2 psi - h^2 sin^2 psi), ERRATA E1. */
static inline double ws_z2(const wheelset_model *m, const ws_state *s)
{
    return (m->h * m->h) * s->spsi * s->kG / s->cW2;
}

/* S = V W/(cos psi D); ESINGULAR when D = 0 or S overflows.
 * Method: S = V W/(cos psi D), D = G (k - G) h^2 + sin^2 theta W^2 (ERRATA E1;
 * the printed (2.3.63) lacks the factor W/cos psi).
 * Special cases: D = 0 (the singular curves (3.1.11)) or an overflowing S
 * give ESINGULAR. */
static inline int ws_speed(const wheelset_model *m, const ws_state *s, double *S)
{
    double den = ws_denominator(m, s);
    double v;
    if (den == 0.0)
        return WHEELSET_ESINGULAR;
    v = m->V * s->W / (s->cpsi * den);
    if (!ws_finite(v))
        return WHEELSET_ESINGULAR;
    *S = v;
    return WHEELSET_OK;
}

/* X = S Z (3.1.1)-(3.1.2) corrected: the single evaluation behind
 * wheelset_field_X, _Y, the wheelset_rhs_* and wheelset_rk4_X, _Y; *S and
 * out written on success, ESINGULAR as ws_speed or when a rate overflows. */
static inline int ws_field_X(const wheelset_model *m, const ws_state *s, double *S, double out[2])
{
    double x1, x2;
    int rc = ws_speed(m, s, S);
    if (rc != WHEELSET_OK)
        return rc;
    x1 = -s->sth * *S;
    x2 = ws_z2(m, s) * *S;
    if (!ws_finite(x1) || !ws_finite(x2))
        return WHEELSET_ESINGULAR;
    out[0] = x1;
    out[1] = x2;
    return WHEELSET_OK;
}

#endif

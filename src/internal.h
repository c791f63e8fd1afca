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

#include <math.h>
#include <stdint.h>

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

static inline int ws_all_finite(const double *x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!ws_finite(x[i]))
            return 0;
    return 1;
}

/* The parts of a state (psi, theta) that every formula of section 2.3 uses. */
typedef struct ws_state {
    double cpsi, spsi;   /* cos psi > 0, sin psi */
    double cth, sth;     /* cos theta, sin theta */
    double cW2;          /* cos^2 psi W^2 = cos^2 psi - h^2 sin^2 psi > 0 */
    double W2, W;        /* W^2 = 1 - h^2 tan^2 psi (2.3.16), W */
    double G;            /* (cos theta cos psi - l)/cos^2 psi, ERRATA notation */
    double kG;           /* k - G */
} ws_state;

/* WHEELSET_OK, or EINVAL (NULL m, non-physical m, non-finite angle) or
 * EDOMAIN (|psi| >= pi/2 or |h tan psi| >= 1).  Defined in geometry.c. */
int ws_state_init(const wheelset_model *m, double psi, double theta, ws_state *s);

/* The psi/theta check of ws_state_init without the trigonometry of theta:
 * EINVAL/EDOMAIN as ws_state_init; on success *cpsi, *spsi, *cW2. */
int ws_psi_check(const wheelset_model *m, double psi, double *cpsi, double *spsi, double *cW2);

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

/* S = V W/(cos psi D); ESINGULAR when D = 0 or S overflows. */
int ws_speed(const wheelset_model *m, const ws_state *s, double *S);

#endif

/*
 * dual.h - forward-mode differentiation: a value and its four partial
 * derivatives with respect to (A, h, k, l), for the sensitivities of the
 * period (period.c, wheelset_period_sens).  Internal, never installed;
 * static inline, no state.
 *
 * Method: every operation applies the chain rule to the partials next to the
 * value (dual numbers); the value part is rounded as the plain operation.
 * The few special functions whose derivative cancels for small arguments
 * (sin y - y cos y, (q - atan q)/q^3, log1p(z)/z) are series there.
 */
#ifndef WHEELSET_DUAL_H
#define WHEELSET_DUAL_H

#include <math.h>

#define WS_NP 4 /* partials: A, h, k, l */

typedef struct ws_dual {
    double v, d[WS_NP];
} ws_dual;

/* A constant. */
static inline ws_dual ws_du_c(double v)
{
    ws_dual r;
    int i;
    r.v = v;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = 0.0;
    return r;
}

/* v with the partials d0 (A), d1 (h), d2 (k), d3 (l). */
static inline ws_dual ws_du_make(double v, double d0, double d1, double d2, double d3)
{
    ws_dual r;
    r.v = v;
    r.d[0] = d0;
    r.d[1] = d1;
    r.d[2] = d2;
    r.d[3] = d3;
    return r;
}

/* f(a) given f = f(a.v) and f' = f'(a.v). */
static inline ws_dual ws_du_chain(ws_dual a, double f, double fp)
{
    ws_dual r;
    int i;
    r.v = f;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = fp * a.d[i];
    return r;
}

static inline ws_dual ws_du_add(ws_dual a, ws_dual b)
{
    ws_dual r;
    int i;
    r.v = a.v + b.v;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = a.d[i] + b.d[i];
    return r;
}

static inline ws_dual ws_du_sub(ws_dual a, ws_dual b)
{
    ws_dual r;
    int i;
    r.v = a.v - b.v;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = a.d[i] - b.d[i];
    return r;
}

static inline ws_dual ws_du_neg(ws_dual a)
{
    ws_dual r;
    int i;
    r.v = -a.v;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = -a.d[i];
    return r;
}

/* a + c, c a constant. */
static inline ws_dual ws_du_addc(ws_dual a, double c)
{
    a.v += c;
    return a;
}

/* c - a, c a constant. */
static inline ws_dual ws_du_csub(double c, ws_dual a)
{
    ws_dual r = ws_du_neg(a);
    r.v = c - a.v;
    return r;
}

static inline ws_dual ws_du_mul(ws_dual a, ws_dual b)
{
    ws_dual r;
    int i;
    r.v = a.v * b.v;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = a.d[i] * b.v + a.v * b.d[i];
    return r;
}

/* a c, c a constant. */
static inline ws_dual ws_du_scale(ws_dual a, double c)
{
    ws_dual r;
    int i;
    r.v = a.v * c;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = a.d[i] * c;
    return r;
}

static inline ws_dual ws_du_div(ws_dual a, ws_dual b)
{
    ws_dual r;
    double ib = 1.0 / b.v, q = a.v * ib;
    int i;
    r.v = q;
    for (i = 0; i < WS_NP; i++)
        r.d[i] = (a.d[i] - q * b.d[i]) * ib;
    return r;
}

static inline ws_dual ws_du_sqrt(ws_dual a)
{
    double s = sqrt(a.v);
    return ws_du_chain(a, s, 0.5 / s);
}

/* (sin y - y cos y)/y^2 = y/3 - y^3/30 + ..., without cancellation: for
 * |y| < 1 the series y sum_n (-1)^(n+1) 2n y^(2n-2)/(2n+1)! (10 terms: the
 * next is below 1e-20 relative), else from sy = sin y, cy = cos y. */
static inline double ws_smxc_y2(double y, double sy, double cy)
{
    static const double c[10] = { 2.0 / 6.0, -4.0 / 120.0, 6.0 / 5040.0, -8.0 / 362880.0,
                                  10.0 / 39916800.0, -12.0 / 6227020800.0,
                                  14.0 / 1307674368000.0, -16.0 / 355687428096000.0,
                                  18.0 / 121645100408832000.0, -20.0 / 51090942171709440000.0 };
    double y2, s;
    int n;
    if (!(fabs(y) < 1.0))
        return (sy - y * cy) / (y * y);
    y2 = y * y;
    s = c[9];
    for (n = 8; n >= 0; n--)
        s = c[n] + y2 * s;
    return y * s;
}

/* a/sin a, 0 < a < pi/2, given sin a and cos a: derivative
 * (sin a - a cos a)/sin^2 a = (a/sin a)^2 (sin a - a cos a)/a^2. */
static inline ws_dual ws_du_x_over_sin(ws_dual a, double sa, double ca)
{
    double r = a.v / sa;
    return ws_du_chain(a, r, r * r * ws_smxc_y2(a.v, sa, ca));
}

/* phi(q) = (q - atan q)/q^3 = sum_n (-1)^n q^(2n)/(2n + 3) and its
 * derivative (series for |q| < 1/4, 14 terms: below 1e-17 relative). */
static inline void ws_phi_fd(double x, double *f, double *fp)
{
    static const double c[14] = { 1.0 / 3.0,   -1.0 / 5.0,  1.0 / 7.0,   -1.0 / 9.0,  1.0 / 11.0,
                                  -1.0 / 13.0, 1.0 / 15.0,  -1.0 / 17.0, 1.0 / 19.0,  -1.0 / 21.0,
                                  1.0 / 23.0,  -1.0 / 25.0, 1.0 / 27.0,  -1.0 / 29.0 };
    if (fabs(x) < 0.25) {
        double x2 = x * x, g = c[13], gp = 26.0 * c[13];
        int n;
        for (n = 12; n >= 1; n--) {
            g = c[n] + x2 * g;
            gp = 2.0 * (double)n * c[n] + x2 * gp;
        }
        *f = c[0] + x2 * g;
        *fp = gp * x;
    } else {
        *f = (x - atan(x)) / (x * x * x);
        *fp = 1.0 / (x * (1.0 + x * x)) - 3.0 * *f / x;
    }
}

/* ell(z) = log1p(z)/z = sum_n (-1)^n z^n/(n + 1) and its derivative
 * (series for |z| < 0.1, 17 terms: below 1e-17), z > -1. */
static inline void ws_ell_fd(double x, double *f, double *fp)
{
    static const double c[17] = { 1.0,        -1.0 / 2.0,  1.0 / 3.0,  -1.0 / 4.0,  1.0 / 5.0,
                                  -1.0 / 6.0,  1.0 / 7.0,  -1.0 / 8.0, 1.0 / 9.0,   -1.0 / 10.0,
                                  1.0 / 11.0, -1.0 / 12.0, 1.0 / 13.0, -1.0 / 14.0, 1.0 / 15.0,
                                  -1.0 / 16.0, 1.0 / 17.0 };
    if (fabs(x) < 0.1) {
        double g = c[16], gp = 16.0 * c[16];
        int n;
        for (n = 15; n >= 1; n--) {
            g = c[n] + x * g;
            gp = (double)n * c[n] + x * gp;
        }
        *f = c[0] + x * g;
        *fp = gp;
    } else {
        *f = log1p(x) / x;
        *fp = (1.0 / (1.0 + x) - *f) / x;
    }
}

/*
 * ws_dual2: a value and its partials with respect to A and h only, for the
 * parts of the orbit that do not depend on k and l (the geometry of psi,
 * P, W, the integral form's nodes): half the work of a ws_dual.  ws_du_of2
 * promotes one to a ws_dual (k and l partials 0).
 */
typedef struct ws_dual2 {
    double v, a, h;
} ws_dual2;

static inline ws_dual2 ws_d2_make(double v, double a, double h)
{
    ws_dual2 r;
    r.v = v;
    r.a = a;
    r.h = h;
    return r;
}

static inline ws_dual ws_du_of2(ws_dual2 x)
{
    return ws_du_make(x.v, x.a, x.h, 0.0, 0.0);
}

static inline ws_dual2 ws_d2_chain(ws_dual2 x, double f, double fp)
{
    return ws_d2_make(f, fp * x.a, fp * x.h);
}

static inline ws_dual2 ws_d2_add(ws_dual2 x, ws_dual2 y)
{
    return ws_d2_make(x.v + y.v, x.a + y.a, x.h + y.h);
}

static inline ws_dual2 ws_d2_sub(ws_dual2 x, ws_dual2 y)
{
    return ws_d2_make(x.v - y.v, x.a - y.a, x.h - y.h);
}

static inline ws_dual2 ws_d2_addc(ws_dual2 x, double c)
{
    x.v += c;
    return x;
}

static inline ws_dual2 ws_d2_mul(ws_dual2 x, ws_dual2 y)
{
    return ws_d2_make(x.v * y.v, x.a * y.v + x.v * y.a, x.h * y.v + x.v * y.h);
}

static inline ws_dual2 ws_d2_scale(ws_dual2 x, double c)
{
    return ws_d2_make(x.v * c, x.a * c, x.h * c);
}

static inline ws_dual2 ws_d2_div(ws_dual2 x, ws_dual2 y)
{
    double ib = 1.0 / y.v, q = x.v * ib;
    return ws_d2_make(q, (x.a - q * y.a) * ib, (x.h - q * y.h) * ib);
}

static inline ws_dual2 ws_d2_neg(ws_dual2 x)
{
    return ws_d2_make(-x.v, -x.a, -x.h);
}

static inline ws_dual2 ws_d2_sqrt(ws_dual2 x)
{
    double r = sqrt(x.v);
    return ws_d2_chain(x, r, 0.5 / r);
}

static inline ws_dual2 ws_d2_expm1(ws_dual2 x)
{
    double e = expm1(x.v);
    return ws_d2_chain(x, e, 1.0 + e);
}

static inline ws_dual2 ws_d2_phi(ws_dual2 q)
{
    double f, fp;
    ws_phi_fd(q.v, &f, &fp);
    return ws_d2_chain(q, f, fp);
}

static inline ws_dual2 ws_d2_log1p_over(ws_dual2 z)
{
    double f, fp;
    ws_ell_fd(z.v, &f, &fp);
    return ws_d2_chain(z, f, fp);
}

/* sin(c a)/a for a constant c >= 0 and a > 0 (a ws_dual2), given
 * sy = sin(c a) and cy = cos(c a): c sinc(c a), whose derivative
 * -c^2 (sin y - y cos y)/y^2 (y = c a) is formed without cancellation. */
static inline ws_dual2 ws_d2_sin_over(ws_dual2 a, double c, double sy, double cy)
{
    if (c == 0.0)
        return ws_d2_make(0.0, 0.0, 0.0);
    return ws_d2_chain(a, sy / a.v, -c * c * ws_smxc_y2(c * a.v, sy, cy));
}

/* a ws_dual times a ws_dual2 */
static inline ws_dual ws_du_mul2(ws_dual x, ws_dual2 y)
{
    ws_dual r;
    r.v = x.v * y.v;
    r.d[0] = x.d[0] * y.v + x.v * y.a;
    r.d[1] = x.d[1] * y.v + x.v * y.h;
    r.d[2] = x.d[2] * y.v;
    r.d[3] = x.d[3] * y.v;
    return r;
}

/* a ws_dual over a ws_dual2 */
static inline ws_dual ws_du_div2(ws_dual x, ws_dual2 y)
{
    ws_dual r;
    double ib = 1.0 / y.v, q = x.v * ib;
    r.v = q;
    r.d[0] = (x.d[0] - q * y.a) * ib;
    r.d[1] = (x.d[1] - q * y.h) * ib;
    r.d[2] = x.d[2] * ib;
    r.d[3] = x.d[3] * ib;
    return r;
}

#endif

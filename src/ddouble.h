/*
 * ddouble.h - double-double arithmetic (about 106 bits) for the few
 * decisions that double precision cannot make (period.c: whether the orbit
 * at the largest closed amplitude touches the apex at its top).  Internal,
 * never installed; static inline, no state.
 *
 * Method: the error-free transformations of Knuth (two-sum) and Dekker
 * (two-product with the 2^27 + 1 splitting, so no fma is needed and
 * -ffp-contract=off keeps every rounding as written); a value is hi + lo
 * with |lo| <= ulp(hi)/2.  Valid for |x| below ~1e290 (the splitting
 * overflows beyond) and above the subnormal range; the callers stay far
 * inside.  Accuracy: a few units of 2^-104 per operation.
 */
#ifndef WHEELSET_DDOUBLE_H
#define WHEELSET_DDOUBLE_H

typedef struct ws_dd {
    double hi, lo;
} ws_dd;

static inline ws_dd ws_dd_make(double hi, double lo)
{
    ws_dd r;
    r.hi = hi;
    r.lo = lo;
    return r;
}

/* a + b exactly as hi + lo (Knuth's two-sum). */
static inline ws_dd ws_two_sum(double a, double b)
{
    double s = a + b, bb = s - a;
    return ws_dd_make(s, (a - (s - bb)) + (b - bb));
}

/* a + b exactly when |a| >= |b| (Dekker's fast two-sum). */
static inline ws_dd ws_fast_two_sum(double a, double b)
{
    double s = a + b;
    return ws_dd_make(s, b - (s - a));
}

/* a * b exactly as hi + lo (Dekker's two-product). */
static inline ws_dd ws_two_prod(double a, double b)
{
    const double split = 134217729.0; /* 2^27 + 1 */
    double p = a * b, ca = split * a, cb = split * b;
    double ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    return ws_dd_make(p, ((ah * bh - p) + ah * bl + al * bh) + al * bl);
}

static inline ws_dd ws_dd_add(ws_dd a, ws_dd b)
{
    ws_dd s = ws_two_sum(a.hi, b.hi), t = ws_two_sum(a.lo, b.lo);
    s = ws_fast_two_sum(s.hi, s.lo + t.hi);
    return ws_fast_two_sum(s.hi, s.lo + t.lo);
}

static inline ws_dd ws_dd_neg(ws_dd a)
{
    return ws_dd_make(-a.hi, -a.lo);
}

static inline ws_dd ws_dd_sub(ws_dd a, ws_dd b)
{
    return ws_dd_add(a, ws_dd_neg(b));
}

static inline ws_dd ws_dd_mul(ws_dd a, ws_dd b)
{
    ws_dd p = ws_two_prod(a.hi, b.hi);
    return ws_fast_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

static inline ws_dd ws_dd_mul_d(ws_dd a, double b)
{
    ws_dd p = ws_two_prod(a.hi, b);
    return ws_fast_two_sum(p.hi, p.lo + a.lo * b);
}

/* a/b: a quotient estimate and one correction with the exact residual
 * (about 2^-104 relative). */
static inline ws_dd ws_dd_div(ws_dd a, ws_dd b)
{
    double q1 = a.hi / b.hi;
    ws_dd r = ws_dd_sub(a, ws_dd_mul_d(b, q1));
    return ws_fast_two_sum(q1, r.hi / b.hi);
}

static inline ws_dd ws_dd_div_d(ws_dd a, double b)
{
    return ws_dd_div(a, ws_dd_make(b, 0.0));
}

/* sqrt(a), a > 0: one Newton step from the double root (Karp-Markstein). */
static inline ws_dd ws_dd_sqrt(ws_dd a)
{
    double x = sqrt(a.hi);
    ws_dd r = ws_dd_sub(a, ws_two_prod(x, x));
    return ws_fast_two_sum(x, r.hi / (2.0 * x));
}

/* sin x and 1 - cos x for a double |x| <= pi/2: Taylor series of both at
 * y = x/16 (terms to y^18/18!, below 2^-110 relative for |y| <= 0.1), then four
 * double-angle steps sin 2y = 2 sin y (1 - u), u(2y) = 2 sin^2 y with
 * u = 1 - cos y (no cancellation in either). */
static inline void ws_dd_sin_omc(double x, ws_dd *s, ws_dd *u)
{
    /* 1/((2n)(2n+1)) and 1/((2n+1)(2n+2)), n = 1..8, as double-doubles
     * (50-digit mpmath) */
    static const double rs[8][2] = {
        { 0.16666666666666666, 9.25185853854297e-18 },
        { 0.05, -2.7755575615628915e-18 },
        { 0.023809523809523808, 1.32169407693471e-18 },
        { 0.013888888888888888, 7.709882115452476e-19 },
        { 0.00909090909090909, 4.415659757031872e-19 },
        { 0.00641025641025641, 2.2240044563805217e-19 },
        { 0.004761904761904762, -4.295505750037808e-19 },
        { 0.003676470588235294, 5.102127870520021e-20 },
    };
    static const double ru[8][2] = {
        { 0.08333333333333333, 4.625929269271485e-18 },
        { 0.03333333333333333, 4.625929269271486e-19 },
        { 0.017857142857142856, 9.912705577010326e-19 },
        { 0.011111111111111112, -4.2404351634988616e-19 },
        { 0.007575757575757576, -2.1026951223961299e-19 },
        { 0.005494505494505495, -4.2891514515910067e-19 },
        { 0.004166666666666667, 5.782411586589357e-20 },
        { 0.0032679738562091504, -9.920804192677818e-20 },
    };
    double y = x * 0.0625; /* exact */
    ws_dd y2 = ws_two_prod(y, y), ts = ws_dd_make(y, 0.0), tu, ss, uu, one = ws_dd_make(1.0, 0.0);
    int n;
    tu = ws_dd_mul_d(y2, 0.5); /* y^2/2 */
    ss = ts;
    uu = tu;
    for (n = 0; n < 8; n++) {
        /* ts = (-1)^n y^(2n+3)/(2n+3)!, tu = (-1)^n y^(2n+4)/(2n+4)! */
        ts = ws_dd_neg(ws_dd_mul(ws_dd_mul(ts, y2), ws_dd_make(rs[n][0], rs[n][1])));
        tu = ws_dd_neg(ws_dd_mul(ws_dd_mul(tu, y2), ws_dd_make(ru[n][0], ru[n][1])));
        ss = ws_dd_add(ss, ts);
        uu = ws_dd_add(uu, tu);
    }
    for (n = 0; n < 4; n++) {
        ws_dd s2 = ws_dd_mul_d(ws_dd_mul(ss, ws_dd_sub(one, uu)), 2.0);
        uu = ws_dd_mul_d(ws_dd_mul(ss, ss), 2.0);
        ss = s2;
    }
    *s = ss;
    *u = uu;
}

/* x - atan x for a double-double x: for |x| < 1/8 as x^3 (1/3 - x^2/5 +
 * ...) (20 terms, no cancellation); above, atan x from the halving
 * atan x = 2 atan(x/(1 + sqrt(1 + x^2))) down to |x| < 1/8 and the same
 * series, then subtracted (x - atan x >= x^3/4 there: no cancellation
 * beyond a factor ~40).  Finite |x| below ~1e150. */
static inline ws_dd ws_dd_x_minus_atan(ws_dd x)
{
    ws_dd one = ws_dd_make(1.0, 0.0), y = x, y2, ser = ws_dd_make(0.0, 0.0), at;
    double scale = 1.0;
    int n;
    while (!(fabs(y.hi) < 0.125)) {
        y = ws_dd_div(y, ws_dd_add(one, ws_dd_sqrt(ws_dd_add(one, ws_dd_mul(y, y)))));
        scale *= 2.0;
    }
    y2 = ws_dd_mul(y, y);
    for (n = 20; n >= 1; n--)
        ser = ws_dd_sub(ws_dd_div_d(one, (double)(2 * n + 1)), ws_dd_mul(y2, ser));
    ser = ws_dd_mul(ws_dd_mul(y2, y), ser); /* y - atan y */
    if (scale == 1.0)
        return ser;
    at = ws_dd_mul_d(ws_dd_sub(y, ser), scale); /* atan x */
    return ws_dd_sub(x, at);
}

#endif

/*
 * rk45.c - adaptive Dormand-Prince 5(4) with FSAL, PI step-size control,
 * dense output and event location, all in caller memory.
 *
 * Sources of the coefficients and algorithms:
 *   - tableau and error weights: J. R. Dormand, P. J. Prince, "A family of
 *     embedded Runge-Kutta formulae", J. Comput. Appl. Math. 6 (1980) 19-26;
 *     Hairer, Norsett, Wanner, Solving ODE I, 2nd ed. (1993), Table II.5.2;
 *   - dense output (continuous extension of order 4): Shampine, "Some
 *     practical Runge-Kutta formulas", Math. Comp. 46 (1986) 135-150, in the
 *     form of Hairer's DOPRI5 (contd5), HNW I, Section II.6;
 *   - starting step size: HNW I, Section II.4, "Starting step size";
 *   - PI controller: HNW I, Section IV.2 and DOPRI5 (beta = 0.04,
 *     safe = 0.9, 0.2 <= h_new/h <= 10), plus a dead band in which h is kept.
 *
 * The state is an array of doubles only (no pointers, no structs: a caller's
 * `double buf[N]` keeps its declared type, so there is no aliasing issue);
 * counters are stored as doubles, exact below 2^53.  f and user are passed
 * on every call.  Layout: a header of HDR doubles, then 16 vectors of n.
 */
#include "internal.h"

#include <float.h>
#include <stdint.h>

/* ------------------------------------------------------------ tableau */

#define C2 (1.0 / 5.0)
#define C3 (3.0 / 10.0)
#define C4 (4.0 / 5.0)
#define C5 (8.0 / 9.0)
#define A21 (1.0 / 5.0)
#define A31 (3.0 / 40.0)
#define A32 (9.0 / 40.0)
#define A41 (44.0 / 45.0)
#define A42 (-56.0 / 15.0)
#define A43 (32.0 / 9.0)
#define A51 (19372.0 / 6561.0)
#define A52 (-25360.0 / 2187.0)
#define A53 (64448.0 / 6561.0)
#define A54 (-212.0 / 729.0)
#define A61 (9017.0 / 3168.0)
#define A62 (-355.0 / 33.0)
#define A63 (46732.0 / 5247.0)
#define A64 (49.0 / 176.0)
#define A65 (-5103.0 / 18656.0)
#define A71 (35.0 / 384.0)
#define A73 (500.0 / 1113.0)
#define A74 (125.0 / 192.0)
#define A75 (-2187.0 / 6784.0)
#define A76 (11.0 / 84.0)
/* e = b(5th order) - b(4th order) */
#define E1 (71.0 / 57600.0)
#define E3 (-71.0 / 16695.0)
#define E4 (71.0 / 1920.0)
#define E5 (-17253.0 / 339200.0)
#define E6 (22.0 / 525.0)
#define E7 (-1.0 / 40.0)
/* Shampine's dense output */
#define D1 (-12715105075.0 / 11282082432.0)
#define D3 (87487479700.0 / 32700410799.0)
#define D4 (-10690763975.0 / 1880347072.0)
#define D5 (701980252875.0 / 199316789632.0)
#define D6 (-1453857185.0 / 822651844.0)
#define D7 (69997945.0 / 29380423.0)

/* ------------------------------------------------------- controller */

#ifndef PI_BETA
#define PI_BETA 0.04
#endif
#define PI_EXPO1 (0.2 - 0.75 * PI_BETA) /* exponent of err */
#ifndef SAFE
#define SAFE 0.9
#endif
#define FAC_MIN 0.2   /* h_new/h >= 0.2 */
#define FAC_MAX 10.0  /* h_new/h <= 10 */
/* Dead band: an accepted step with err in [DB_LO, DB_HI] keeps h (no pow).
 * With err = err_old the PI factor 0.9 err^-0.13 is 1 at err = 0.445 and
 * 1.2 at err = 0.11. Squared, since the code works with err^2. */
#ifndef DB_LO2
#define DB_LO2 (0.11 * 0.11)
#define DB_HI2 (0.445 * 0.445)
#endif
#define ERR_OLD_MIN2 1e-8      /* (1e-4)^2, as DOPRI5 */
#define MAX_CONSEC_REJECT 150  /* <= 6 * 150 = 900 RHS calls in one step */
#define DEFAULT_MAX_STEPS 10000000.0
#define DEFAULT_TOL 1e-6
#define EVENT_SAMPLES 8

/* --------------------------------------------------------- layout */

#define MAGIC 1234567.890625 /* exact in binary */
enum {
    H_MAGIC, H_N, H_T, H_TPREV, H_H, H_HLAST, H_TEND, H_RTOL, H_ATOL, H_HMIN, H_HMAX,
    H_MAXSTEPS, H_NFEV, H_NACC, H_NREJ, H_ERROLD, H_REJECTED, H_DENSE, H_HAVESTEP,
    HDR
};
#define NVEC 16u
#define V_Y 0u
#define V_K1 1u /* f(t, y): FSAL */
#define V_K2 2u
#define V_K3 3u
#define V_K4 4u
#define V_K5 5u
#define V_K6 6u
#define V_K7 7u
#define V_YS 8u  /* stage state, then y_new */
#define V_R1 9u  /* dense output coefficients rcont1..5 */
#define V_R2 10u
#define V_R3 11u
#define V_R4 12u
#define V_R5 13u
#define V_SCR 14u /* scratch of the event search */
#define V_KE 15u  /* error sum of a step */

#define N_MAX_EXACT 4503599627370496.0 /* 2^52 */

size_t wheelset_rk45_work_len(size_t n)
{
    if (n == 0 || n > (SIZE_MAX - (size_t)HDR) / NVEC || (double)n > N_MAX_EXACT)
        return 0;
    return (size_t)HDR + NVEC * n;
}

static double *vec(double *s, size_t n, unsigned which)
{
    return s + HDR + (size_t)which * n;
}

static const double *cvec(const double *s, size_t n, unsigned which)
{
    return s + HDR + (size_t)which * n;
}

/* n of a state written by ws_rk45_init, or 0 when s is not such a state. */
static size_t state_n(const double *s)
{
    double dn;
    if (!s || s[H_MAGIC] != MAGIC)
        return 0;
    dn = s[H_N];
    if (!(dn >= 1.0 && dn <= N_MAX_EXACT) || dn != floor(dn))
        return 0;
    return (size_t)dn;
}

/* ---------------------------------------------------------- options */

typedef struct rk45_cfg {
    double rtol, atol, h_init, h_min, h_max, max_steps;
} rk45_cfg;

#define FITS(p, type, field) \
    ((p)->size >= offsetof(type, field) + sizeof((p)->field))

static int read_opts(const wheelset_rk45_opts *o, rk45_cfg *c)
{
    c->rtol = DEFAULT_TOL;
    c->atol = DEFAULT_TOL;
    c->h_init = 0.0;
    c->h_min = 0.0;
    c->h_max = HUGE_VAL; /* none */
    c->max_steps = DEFAULT_MAX_STEPS;
    if (!o)
        return WHEELSET_OK;
    if (FITS(o, wheelset_rk45_opts, rtol))
        c->rtol = o->rtol;
    if (FITS(o, wheelset_rk45_opts, atol))
        c->atol = o->atol;
    if (FITS(o, wheelset_rk45_opts, h_init))
        c->h_init = o->h_init;
    if (FITS(o, wheelset_rk45_opts, h_min))
        c->h_min = o->h_min;
    if (FITS(o, wheelset_rk45_opts, h_max) && o->h_max != 0.0)
        c->h_max = o->h_max;
    if (FITS(o, wheelset_rk45_opts, max_steps) && o->max_steps != 0)
        c->max_steps = (double)o->max_steps;
    if (!(ws_finite(c->rtol) && c->rtol > 0.0) || !(ws_finite(c->atol) && c->atol > 0.0)
        || !(ws_finite(c->h_init) && c->h_init >= 0.0)
        || !(ws_finite(c->h_min) && c->h_min >= 0.0)
        || !(c->h_max == HUGE_VAL || (ws_finite(c->h_max) && c->h_max > 0.0))
        || c->h_min > c->h_max)
        return WHEELSET_EINVAL;
    return WHEELSET_OK;
}

static void write_stats(const double *s, wheelset_rk45_stats *st)
{
    if (!st)
        return;
    if (FITS(st, wheelset_rk45_stats, nfev))
        st->nfev = (size_t)s[H_NFEV];
    if (FITS(st, wheelset_rk45_stats, naccept))
        st->naccept = (size_t)s[H_NACC];
    if (FITS(st, wheelset_rk45_stats, nreject))
        st->nreject = (size_t)s[H_NREJ];
    if (FITS(st, wheelset_rk45_stats, h_last))
        st->h_last = s[H_HLAST];
}

/* -------------------------------------------------------------- init */

/* The time t + c h of a stage, never beyond t_new (rounding). */
static double stage_t(double t, double c, double h, double t_new)
{
    double ts = t + c * h;
    if (h > 0.0 ? ts > t_new : ts < t_new)
        ts = t_new;
    return ts;
}

/* Hairer's starting step (HNW I, II.4) with RMS norms; uses K2, YS.
 * Returns the signed step or 0.0 with *rc set on a callback stop. */
static double initial_step(wheelset_rhs f, void *user, size_t n, double *s, int *rc)
{
    const double *y = vec(s, n, V_Y), *f0 = vec(s, n, V_K1);
    double *y1 = vec(s, n, V_YS), *f1 = vec(s, n, V_K2);
    const double t0 = s[H_T], t_end = s[H_TEND], rtol = s[H_RTOL], atol = s[H_ATOL];
    const double dir = t_end > t0 ? 1.0 : -1.0;
    double hmax = fmin(s[H_HMAX], fabs(t_end - t0));
    double dnf = 0.0, dny = 0.0, der2 = 0.0, der12, h, h1, t1;
    double dn = (double)n;
    size_t i;
    int r;

    *rc = WHEELSET_OK;
    for (i = 0; i < n; i++) {
        double sk = atol + rtol * fabs(y[i]);
        dnf += (f0[i] / sk) * (f0[i] / sk);
        dny += (y[i] / sk) * (y[i] / sk);
    }
    dnf /= dn;
    dny /= dn;
    if (dnf <= 1e-10 || dny <= 1e-10 || !ws_finite(dnf) || !ws_finite(dny))
        h = 1e-6;
    else
        h = 0.01 * sqrt(dny / dnf);
    if (!(h > 0.0) || !ws_finite(h))
        h = 1e-6;
    h = fmin(h, hmax);
    for (i = 0; i < n; i++)
        y1[i] = y[i] + dir * h * f0[i];
    t1 = stage_t(t0, 1.0, dir * h, t_end);
    r = f(t1, y1, f1, user);
    s[H_NFEV] += 1.0;
    if (r < 0) {
        *rc = WHEELSET_ECALLBACK;
        return 0.0;
    }
    if (r > 0)
        return dir * h; /* keep the small first guess */
    for (i = 0; i < n; i++) {
        double sk = atol + rtol * fabs(y[i]);
        double d = (f1[i] - f0[i]) / sk;
        der2 += d * d;
    }
    der2 = sqrt(der2 / dn) / h;
    der12 = fmax(der2, sqrt(dnf));
    if (!ws_finite(der12))
        return dir * h;
    if (der12 <= 1e-15)
        h1 = fmax(1e-6, h * 1e-3);
    else
        h1 = pow(0.01 / der12, 0.2);
    h = fmin(fmin(100.0 * h, h1), hmax);
    return dir * h;
}

static int ws_rk45_init(wheelset_rhs f, void *user, size_t n, double t0, const double *y0,
                        double t_end, const wheelset_rk45_opts *opts, double *s, int dense)
{
    rk45_cfg c;
    double *y, *k1, h;
    size_t i;
    int rc;

    if (!f || !y0 || !s || n == 0 || wheelset_rk45_work_len(n) == 0 || !ws_finite(t0)
        || !ws_finite(t_end))
        return WHEELSET_EINVAL;
    for (i = 0; i < n; i++)
        if (!ws_finite(y0[i]))
            return WHEELSET_EINVAL;
    if (read_opts(opts, &c) != WHEELSET_OK)
        return WHEELSET_EINVAL;

    s[H_MAGIC] = 0.0; /* not usable until the end */
    s[H_N] = (double)n;
    s[H_T] = t0;
    s[H_TPREV] = t0;
    s[H_H] = 0.0;
    s[H_HLAST] = 0.0;
    s[H_TEND] = t_end;
    s[H_RTOL] = c.rtol;
    s[H_ATOL] = c.atol;
    s[H_HMIN] = c.h_min;
    s[H_HMAX] = c.h_max;
    s[H_MAXSTEPS] = c.max_steps;
    s[H_NFEV] = 0.0;
    s[H_NACC] = 0.0;
    s[H_NREJ] = 0.0;
    s[H_ERROLD] = ERR_OLD_MIN2;
    s[H_REJECTED] = 0.0;
    s[H_DENSE] = dense ? 1.0 : 0.0;
    s[H_HAVESTEP] = 0.0;
    y = vec(s, n, V_Y);
    k1 = vec(s, n, V_K1);
    for (i = 0; i < n; i++)
        y[i] = y0[i];
    if (t_end != t0) {
        rc = f(t0, y, k1, user);
        s[H_NFEV] = 1.0;
        if (rc != 0)
            return WHEELSET_ECALLBACK;
        for (i = 0; i < n; i++)
            if (!ws_finite(k1[i]))
                return WHEELSET_ECALLBACK;
        if (c.h_init > 0.0) {
            h = fmin(fmin(c.h_init, c.h_max), fabs(t_end - t0));
            h = t_end > t0 ? h : -h;
        } else {
            h = initial_step(f, user, n, s, &rc);
            if (rc != WHEELSET_OK)
                return rc;
        }
        s[H_H] = h;
    }
    s[H_MAGIC] = MAGIC;
    return WHEELSET_OK;
}

int wheelset_rk45_init(wheelset_rhs f, void *user, size_t n, double t0, const double *y0,
                       double t_end, const wheelset_rk45_opts *opts, double *state,
                       size_t state_len)
{
    size_t need = wheelset_rk45_work_len(n);
    if (need == 0 || state_len < need)
        return WHEELSET_EINVAL;
    return ws_rk45_init(f, user, n, t0, y0, t_end, opts, state, 1);
}

/* -------------------------------------------------------------- step */

/* One accepted step; WHEELSET_OK, ECALLBACK, ESTEP or EMAXSTEPS.  The state
 * keeps the last accepted point on failure. */
static int ws_rk45_step(wheelset_rhs f, void *user, size_t n, double *s)
{
    double *y = vec(s, n, V_Y), *k1 = vec(s, n, V_K1), *k2 = vec(s, n, V_K2);
    double *k3 = vec(s, n, V_K3), *k4 = vec(s, n, V_K4), *k5 = vec(s, n, V_K5);
    double *k6 = vec(s, n, V_K6), *k7 = vec(s, n, V_K7), *ys = vec(s, n, V_YS);
    double *ke = vec(s, n, V_KE);
    const double t = s[H_T], t_end = s[H_TEND], rtol = s[H_RTOL], atol = s[H_ATOL];
    const double h_min = s[H_HMIN], h_max = s[H_HMAX], max_steps = s[H_MAXSTEPS];
    const double dir = t_end > t ? 1.0 : -1.0;
    const double inv_n = 1.0 / (double)n;
    double h = s[H_H];
    int rejected = s[H_REJECTED] != 0.0;
    int consec = 0;
    size_t i;

    if (t == t_end)
        return WHEELSET_OK;
    for (;;) {
        double t_new, ah, err2, hnew, ah_new;
        int last = 0, rc = 0, bad = 0, calls = 0;

        if (s[H_NACC] + s[H_NREJ] >= max_steps)
            return WHEELSET_EMAXSTEPS;
        ah = fabs(h);
        if (ah > h_max)
            ah = h_max;
        if (ah < h_min)
            ah = h_min;
        h = dir * ah;
        /* land on t_end; stretch by up to 1% instead of leaving a sliver */
        if (dir * (t + 1.01 * h - t_end) >= 0.0) {
            h = t_end - t;
            ah = fabs(h);
            last = 1;
        }
        if (!(ah > 8.0 * DBL_EPSILON * fabs(t)) || ah == 0.0)
            return WHEELSET_ESTEP;
        t_new = last ? t_end : t + h;

        /* The stage sums are accumulated as soon as each k_j is known, so
         * that only one multiply-add separates f's return from the next
         * stage state.  The partial sum of stage j waits in k_j's slot
         * (f overwrites it with k_j after it is used); E holds the error
         * sum. */
        for (i = 0; i < n; i++) {
            const double a = k1[i];
            ys[i] = y[i] + h * (A21 * a);
            k3[i] = A31 * a;
            k4[i] = A41 * a;
            k5[i] = A51 * a;
            k6[i] = A61 * a;
            k7[i] = A71 * a;
            ke[i] = E1 * a;
        }
        calls++;
        rc = f(stage_t(t, C2, h, t_new), ys, k2, user);
        if (rc == 0) {
            for (i = 0; i < n; i++) {
                const double a = k2[i];
                ys[i] = y[i] + h * (k3[i] + A32 * a);
                k4[i] += A42 * a;
                k5[i] += A52 * a;
                k6[i] += A62 * a;
            }
            calls++;
            rc = f(stage_t(t, C3, h, t_new), ys, k3, user);
        }
        if (rc == 0) {
            for (i = 0; i < n; i++) {
                const double a = k3[i];
                ys[i] = y[i] + h * (k4[i] + A43 * a);
                k5[i] += A53 * a;
                k6[i] += A63 * a;
                k7[i] += A73 * a;
                ke[i] += E3 * a;
            }
            calls++;
            rc = f(stage_t(t, C4, h, t_new), ys, k4, user);
        }
        if (rc == 0) {
            for (i = 0; i < n; i++) {
                const double a = k4[i];
                ys[i] = y[i] + h * (k5[i] + A54 * a);
                k6[i] += A64 * a;
                k7[i] += A74 * a;
                ke[i] += E4 * a;
            }
            calls++;
            rc = f(stage_t(t, C5, h, t_new), ys, k5, user);
        }
        if (rc == 0) {
            for (i = 0; i < n; i++) {
                const double a = k5[i];
                ys[i] = y[i] + h * (k6[i] + A65 * a);
                k7[i] += A75 * a;
                ke[i] += E5 * a;
            }
            calls++;
            rc = f(t_new, ys, k6, user);
        }
        if (rc == 0) {
            for (i = 0; i < n; i++) {
                const double a = k6[i];
                ys[i] = y[i] + h * (k7[i] + A76 * a);
                ke[i] += E6 * a;
                if (!ws_finite(ys[i]))
                    bad = 1;
            }
            if (!bad) {
                calls++;
                rc = f(t_new, ys, k7, user);
            }
        }
        s[H_NFEV] += (double)calls;
        err2 = 0.0;
        if (rc == 0 && !bad) {
            for (i = 0; i < n; i++) {
                const double ay = fabs(y[i]), an = fabs(ys[i]);
                const double sc = atol + rtol * (ay > an ? ay : an);
                const double e = h * (ke[i] + E7 * k7[i]) / sc;
                err2 += e * e;
            }
            err2 *= inv_n;
            if (!ws_finite(err2))
                bad = 1;
        }
        if (rc < 0)
            return WHEELSET_ECALLBACK;

        if (rc == 0 && !bad && err2 <= 1.0) {
            /* accepted */
            if (err2 >= DB_LO2 && err2 <= DB_HI2) {
                hnew = h;
            } else {
                double fac = pow(err2, 0.5 * PI_EXPO1) / pow(s[H_ERROLD], 0.5 * PI_BETA) / SAFE;
                if (fac < 1.0 / FAC_MAX)
                    fac = 1.0 / FAC_MAX;
                if (fac > 1.0 / FAC_MIN)
                    fac = 1.0 / FAC_MIN;
                hnew = h / fac;
            }
            ah_new = fabs(hnew);
            if (rejected && ah_new > ah)
                ah_new = ah;
            s[H_ERROLD] = err2 > ERR_OLD_MIN2 ? err2 : ERR_OLD_MIN2;
            if (s[H_DENSE] != 0.0) {
                double *r1 = vec(s, n, V_R1), *r2 = vec(s, n, V_R2), *r3 = vec(s, n, V_R3);
                double *r4 = vec(s, n, V_R4), *r5 = vec(s, n, V_R5);
                for (i = 0; i < n; i++) {
                    double ydiff = ys[i] - y[i], bspl = h * k1[i] - ydiff;
                    r1[i] = y[i];
                    r2[i] = ydiff;
                    r3[i] = bspl;
                    r4[i] = ydiff - h * k7[i] - bspl;
                    r5[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i]
                                 + D6 * k6[i] + D7 * k7[i]);
                }
            }
            for (i = 0; i < n; i++) {
                y[i] = ys[i];
                k1[i] = k7[i];
            }
            s[H_NACC] += 1.0;
            s[H_TPREV] = t;
            s[H_T] = t_new;
            s[H_HLAST] = h;
            s[H_H] = dir * ah_new;
            s[H_REJECTED] = 0.0;
            s[H_HAVESTEP] = 1.0;
            return WHEELSET_OK;
        }

        /* rejected: error too large, non-finite, or the RHS asked for it */
        s[H_NREJ] += 1.0;
        if (rc == 0 && !bad) {
            double fac11 = pow(err2, 0.5 * PI_EXPO1);
            double fac = fac11 / SAFE;
            if (fac > 1.0 / FAC_MIN)
                fac = 1.0 / FAC_MIN;
            h = h / fac;
        } else {
            h = h * FAC_MIN;
        }
        rejected = 1;
        s[H_REJECTED] = 1.0;
        s[H_H] = h;
        if (ah <= h_min)
            return WHEELSET_ESTEP;
        if (++consec >= MAX_CONSEC_REJECT)
            return WHEELSET_ESTEP;
    }
}

int wheelset_rk45_step(wheelset_rhs f, void *user, double *state, double *t, double *y)
{
    size_t n = state_n(state), i;
    int rc;
    if (n == 0 || !f)
        return WHEELSET_EINVAL;
    rc = ws_rk45_step(f, user, n, state);
    if (rc != WHEELSET_OK)
        return rc;
    if (t)
        *t = state[H_T];
    if (y) {
        const double *ys = cvec(state, n, V_Y);
        for (i = 0; i < n; i++)
            y[i] = ys[i];
    }
    return WHEELSET_OK;
}

/* ------------------------------------------------------------ access */

int wheelset_rk45_get(const double *state, double *t, double *y, wheelset_rk45_stats *stats)
{
    size_t n = state_n(state), i;
    if (n == 0)
        return WHEELSET_EINVAL;
    if (t)
        *t = state[H_T];
    if (y) {
        const double *ys = cvec(state, n, V_Y);
        for (i = 0; i < n; i++)
            y[i] = ys[i];
    }
    write_stats(state, stats);
    return WHEELSET_OK;
}

/* Interpolant of the last step at t (inside it; the end points exactly). */
static void dense_eval(const double *s, size_t n, double t, double *out)
{
    const double tp = s[H_TPREV], tc = s[H_T];
    size_t i;
    if (t == tc || s[H_HAVESTEP] == 0.0) {
        const double *y = cvec(s, n, V_Y);
        for (i = 0; i < n; i++)
            out[i] = y[i];
    } else if (t == tp) {
        const double *r1 = cvec(s, n, V_R1);
        for (i = 0; i < n; i++)
            out[i] = r1[i];
    } else {
        const double *r1 = cvec(s, n, V_R1), *r2 = cvec(s, n, V_R2), *r3 = cvec(s, n, V_R3);
        const double *r4 = cvec(s, n, V_R4), *r5 = cvec(s, n, V_R5);
        const double th = (t - tp) / (tc - tp), th1 = 1.0 - th;
        for (i = 0; i < n; i++)
            out[i] = r1[i] + th * (r2[i] + th1 * (r3[i] + th * (r4[i] + th1 * r5[i])));
    }
}

/* 1 when t lies in the closed last step (or equals t when there is none). */
static int in_last_step(const double *s, double t)
{
    const double tp = s[H_TPREV], tc = s[H_T];
    if (s[H_HAVESTEP] == 0.0 || s[H_DENSE] == 0.0)
        return t == tc;
    return tc > tp ? (t >= tp && t <= tc) : (t <= tp && t >= tc);
}

int wheelset_rk45_dense(const double *state, double t, double *y)
{
    size_t n = state_n(state), i;
    double tmp;
    if (n == 0 || !y || !ws_finite(t) || !in_last_step(state, t))
        return WHEELSET_EINVAL;
    /* first pass: check, so that y stays untouched on failure */
    if (t != state[H_T] && t != state[H_TPREV]) {
        const double *r1 = cvec(state, n, V_R1), *r2 = cvec(state, n, V_R2);
        const double *r3 = cvec(state, n, V_R3), *r4 = cvec(state, n, V_R4);
        const double *r5 = cvec(state, n, V_R5);
        const double th = (t - state[H_TPREV]) / (state[H_T] - state[H_TPREV]), th1 = 1.0 - th;
        for (i = 0; i < n; i++) {
            tmp = r1[i] + th * (r2[i] + th1 * (r3[i] + th * (r4[i] + th1 * r5[i])));
            if (!ws_finite(tmp))
                return WHEELSET_EDOMAIN;
        }
    }
    dense_eval(state, n, t, y);
    return WHEELSET_OK;
}

/* ------------------------------------------------------------ events */

static int sgn(double g)
{
    return (g > 0.0) - (g < 0.0);
}

/* g on the interpolant at t; ECALLBACK for a non-zero return or a
 * non-finite value. */
static int event_g(double *s, size_t n, wheelset_event g, void *user, double t, double *val)
{
    double *scr = vec(s, n, V_SCR);
    double v = 0.0;
    size_t i;
    dense_eval(s, n, t, scr);
    for (i = 0; i < n; i++)
        if (!ws_finite(scr[i]))
            return WHEELSET_EDOMAIN;
    if (g(t, scr, &v, user) != 0 || !ws_finite(v))
        return WHEELSET_ECALLBACK;
    *val = v;
    return WHEELSET_OK;
}

/* Root of g in (lo, hi], g(lo) of sign slo != 0, g(hi) of the other sign or
 * 0: Illinois (modified regula falsi) with a bisection safeguard.  Returns
 * the end of the final bracket on the far side of the sign change. */
static int event_refine(double *s, size_t n, wheelset_event g, void *user, double lo,
                        double glo, double hi, double ghi, double *root)
{
    const double scale = fabs(s[H_T] - s[H_TPREV]);
    const int slo = sgn(glo);
    int side = 0, it;
    double width_old = fabs(hi - lo);
    for (it = 0; it < 200 && ghi != 0.0; it++) {
        double tol = 1e-13 * scale + 4.0 * DBL_EPSILON * fmax(fabs(lo), fabs(hi));
        double m, gm, w = fabs(hi - lo);
        int rc;
        if (w <= tol)
            break;
        if (it % 4 == 3 && w > 0.5 * width_old)
            m = lo + 0.5 * (hi - lo); /* slow: bisect */
        else
            m = hi - ghi * (hi - lo) / (ghi - glo);
        if (it % 4 == 3)
            width_old = w;
        if (!((lo < m && m < hi) || (hi < m && m < lo)))
            m = lo + 0.5 * (hi - lo);
        if (m == lo || m == hi)
            break; /* adjacent doubles */
        rc = event_g(s, n, g, user, m, &gm);
        if (rc != WHEELSET_OK)
            return rc;
        if (sgn(gm) == slo) {
            lo = m;
            glo = gm;
            if (side == -1)
                ghi *= 0.5;
            side = -1;
        } else {
            hi = m;
            ghi = gm;
            if (side == 1)
                glo *= 0.5;
            side = 1;
        }
    }
    *root = hi;
    return WHEELSET_OK;
}

int wheelset_rk45_event(double *state, wheelset_event g, void *user, int direction,
                        double t_after, int *found, double *t_root, double *y_root)
{
    size_t n = state_n(state), i, j;
    double tp, tc, dir, ta, ga, root;
    int sa, rc;

    if (n == 0 || !g || !found || !t_root || !y_root || !ws_finite(t_after))
        return WHEELSET_EINVAL;
    tp = state[H_TPREV];
    tc = state[H_T];
    if (state[H_HAVESTEP] == 0.0 || state[H_DENSE] == 0.0 || tp == tc) {
        *found = 0;
        return WHEELSET_OK;
    }
    dir = tc > tp ? 1.0 : -1.0;
    ta = dir * (t_after - tp) < 0.0 ? tp : t_after;
    if (dir * (ta - tc) >= 0.0) {
        *found = 0;
        return WHEELSET_OK;
    }
    rc = event_g(state, n, g, user, ta, &ga);
    if (rc != WHEELSET_OK)
        return rc;
    sa = sgn(ga);
    for (j = 1; j <= EVENT_SAMPLES; j++) {
        double tb = j == EVENT_SAMPLES ? tc
                                       : tp + (tc - tp) * ((double)j / (double)EVENT_SAMPLES);
        double gb;
        int sb;
        if (dir * (tb - ta) <= 0.0)
            continue;
        rc = event_g(state, n, g, user, tb, &gb);
        if (rc != WHEELSET_OK)
            return rc;
        sb = sgn(gb);
        if (sa != 0 && sb != sa) {
            int crossing = sa < 0 ? 1 : -1;
            if (direction == 0 || (direction > 0) == (crossing > 0)) {
                rc = event_refine(state, n, g, user, ta, ga, tb, gb, &root);
                if (rc != WHEELSET_OK)
                    return rc;
                dense_eval(state, n, root, vec(state, n, V_SCR));
                {
                    const double *scr = cvec(state, n, V_SCR);
                    for (i = 0; i < n; i++)
                        y_root[i] = scr[i];
                }
                *t_root = root;
                *found = 1;
                return WHEELSET_OK;
            }
        }
        ta = tb;
        ga = gb;
        sa = sb;
    }
    *found = 0;
    return WHEELSET_OK;
}

/* ------------------------------------------------------------ driver */

int wheelset_rk45(wheelset_rhs f, void *user, size_t n, double *t, double t_end, double *y,
                  const wheelset_rk45_opts *opts, double *work, wheelset_rk45_stats *stats)
{
    const double *ys;
    size_t i;
    int rc;

    if (!t || !y || !work)
        return WHEELSET_EINVAL;
    rc = ws_rk45_init(f, user, n, *t, y, t_end, opts, work, 0);
    if (rc == WHEELSET_EINVAL)
        return rc;
    if (rc == WHEELSET_OK) {
        while (work[H_T] != t_end) {
            rc = ws_rk45_step(f, user, n, work);
            if (rc != WHEELSET_OK)
                break;
        }
    }
    /* the last accepted point, also on failure */
    ys = cvec(work, n, V_Y);
    *t = work[H_T];
    for (i = 0; i < n; i++)
        y[i] = ys[i];
    write_stats(work, stats);
    return rc;
}

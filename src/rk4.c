/*
 * rk4.c - the classic fixed-step fourth-order Runge-Kutta method.
 *
 * Method: Kutta (1901), the tableau c = (0, 1/2, 1/2, 1),
 * a21 = a32 = 1/2, a43 = 1, b = (1, 2, 2, 1)/6 (Hairer, Norsett, Wanner,
 * Solving ODE I, 2nd ed., Table II.1.2, left).  Exactly four calls of f per
 * step, none beyond the step end, no step doubling.
 *
 * Workspace (doubles): [0, n) accumulator, [n, 2n) stage state,
 * [2n, 3n) stage derivative, [3n, 4n) the running state of wheelset_rk4.
 */
#include "internal.h"
#include "ode.h"

#include <float.h>
#include <stdint.h>

/* Largest n whose workspace length 4 n fits in a size_t. */
#define RK4_N_MAX (SIZE_MAX / 4u)

size_t wheelset_rk4_work_len(size_t n)
{
    if (n == 0 || n > RK4_N_MAX)
        return 0;
    return 4u * n;
}

static int rk4_rhs_code(int rc)
{
    return rc == 0 ? WHEELSET_OK : WHEELSET_ECALLBACK;
}

/* One step from (t, y) of size dt; the last stage is evaluated at t_end
 * (t + dt, or the exact end point of wheelset_rk4).  half = dt/2; dt may be
 * infinite when only half is representable (a span wider than DBL_MAX).
 * The new state goes to ynew (may alias y: y is read only before ynew is
 * written) and only when it is finite.  work holds 3 n doubles. */
static int rk4_core(wheelset_rhs f, void *user, size_t n, double t, double dt, double half,
                    double t_end, const double *y, double *ynew, double *work)
{
    double *acc = work, *ys = work + n, *k = work + 2 * n;
    const int wide = !ws_finite(dt);
    const double sixth = wide ? half / 3.0 : dt / 6.0, tm = t + half;
    /* a subnormal dt: dt/6 would lose the increment; form dt (sum/6) */
    const int tiny = !wide && fabs(dt) < 8.0 * DBL_MIN;
    size_t i;
    int rc;

    rc = f(t, y, k, user);
    if (rc != 0)
        return rk4_rhs_code(rc);
    for (i = 0; i < n; i++) {
        acc[i] = k[i];
        ys[i] = y[i] + half * k[i];
    }
    rc = f(tm, ys, k, user);
    if (rc != 0)
        return rk4_rhs_code(rc);
    for (i = 0; i < n; i++) {
        acc[i] += 2.0 * k[i];
        ys[i] = y[i] + half * k[i];
    }
    rc = f(tm, ys, k, user);
    if (rc != 0)
        return rk4_rhs_code(rc);
    for (i = 0; i < n; i++) {
        acc[i] += 2.0 * k[i];
        ys[i] = y[i] + (wide ? 2.0 * (half * k[i]) : dt * k[i]);
    }
    rc = f(t_end, ys, k, user);
    if (rc != 0)
        return rk4_rhs_code(rc);
    for (i = 0; i < n; i++) {
        ys[i] = y[i] + (tiny ? dt * ((acc[i] + k[i]) / 6.0) : sixth * (acc[i] + k[i]));
        if (!ws_finite(ys[i]))
            return WHEELSET_EDOMAIN;
    }
    for (i = 0; i < n; i++)
        ynew[i] = ys[i];
    return WHEELSET_OK;
}

static int rk4_args_ok(wheelset_rhs f, size_t n, const double *y, const double *work)
{
    return f && y && work && n > 0 && n <= RK4_N_MAX && ws_rhs_len_ok(f, n) && ws_all_finite(y, n);
}

int wheelset_rk4_step(wheelset_rhs f, void *user, size_t n, double t, double dt, double *y,
                      double *work)
{
    double t_end;
    if (!rk4_args_ok(f, n, y, work) || !ws_finite(t) || !ws_finite(dt))
        return WHEELSET_EINVAL;
    t_end = t + dt;
    if (!ws_finite(t_end))
        return WHEELSET_EINVAL;
    return rk4_core(f, user, n, t, dt, 0.5 * dt, t_end, y, y, work);
}

int wheelset_rk4(wheelset_rhs f, void *user, size_t n, double t0, double t1, size_t nsteps,
                 double *y, double *work)
{
    double dt, half, *cur;
    size_t i;
    int rc, wide;

    if (!rk4_args_ok(f, n, y, work) || nsteps == 0 || !ws_finite(t0) || !ws_finite(t1))
        return WHEELSET_EINVAL;
    if (t0 == t1)
        return WHEELSET_OK;
    wide = !(ws_ode_absdiff(t1, t0) <= DBL_MAX);
    if (!wide) {
        dt = (t1 - t0) / (double)nsteps;
        half = 0.5 * dt;
    } else {
        /* t1 - t0 overflows (a span wider than DBL_MAX): the half step is
         * representable, and so is the step itself unless nsteps == 1 */
        half = (0.5 * t1 - 0.5 * t0) / (double)nsteps;
        dt = fabs(half) <= 0.5 * DBL_MAX ? 2.0 * half : HUGE_VAL;
    }
    cur = work + 3 * n;
    for (i = 0; i < n; i++)
        cur[i] = y[i];
    for (i = 0; i < nsteps; i++) {
        double ta, tb;
        if (!wide) {
            ta = t0 + (double)i * dt;
            tb = (i + 1 == nsteps) ? t1 : t0 + (double)(i + 1) * dt;
        } else {
            ta = (t0 + (double)i * half) + (double)i * half;
            tb = (i + 1 == nsteps) ? t1 : (t0 + (double)(i + 1) * half) + (double)(i + 1) * half;
        }
        rc = rk4_core(f, user, n, ta, dt, half, tb, cur, cur, work);
        if (rc != WHEELSET_OK)
            return rc;
    }
    for (i = 0; i < n; i++)
        y[i] = cur[i];
    return WHEELSET_OK;
}

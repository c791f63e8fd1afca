/* embedded.c - a fixed-step monitoring loop as firmware would run it.
 *
 * A 1 kHz loop advances the wheelset's yaw and pitch (psi, theta) by one
 * wheelset_rk4_X step per tick (callback-free RK4 of the field X, no
 * workspace), detects the zero crossings of the yaw (linear interpolation
 * between ticks) and tracks the peak yaw, and from them estimates the
 * hunting period and amplitude online.  At the end it compares the estimate
 * with the exact period T(A) (wheelset_period) and checks that the exact
 * first integral (wheelset_invariant) is conserved.  Exit status: 0 when
 * both agree (period to 1e-8, measured 1.5e-10; invariant to 1e-12, measured
 * 1e-16), 1 otherwise.
 *
 * No libc beyond libm: everything but the REPORTING block (the loop, the
 * estimator, the checks, main) calls only libwheelset and libm and uses no
 * static or heap memory.  The reporting function in that block is the only
 * user of stdio, the host's stand-in for a serial line; build
 * with -DEMBEDDED_NO_STDIO and it is gone (exit status only).  make
 * check-examples compiles this file so and checks with nm that the object's
 * undefined symbols are wheelset_* and functions of libm, nothing else (and,
 * with arm-none-eabi-gcc installed, the same of a Cortex-M4 object, where
 * libgcc's soft-double helpers __aeabi_* are added).
 */
#include <math.h>

#include "wheelset.h"

typedef struct monitor {
    double t_first, t_last;  /* first and last yaw zero crossing [s] */
    unsigned crossings;
    double peak;             /* largest |psi| seen [rad] */
    double T_exact;          /* wheelset_period at the initial amplitude [s] */
    double dI;               /* change of the first integral over the run */
    int rc;                  /* first library error, WHEELSET_OK if none */
} monitor;

static void run(monitor *mon)
{
    wheelset_geometry g = { 0.46, 0.0, 0.3, 0.75, 30.0 };  /* demo.c's wheelset, 1:40 */
    wheelset_model m;
    const double dt = 1e-3, t_end = 10.0, A = 0.01;         /* 1 kHz, 10 s, 10 mrad */
    double y[2] = { 0.01, 0.0 }, I0, I1, t = 0.0, psi_prev;
    unsigned long tick, nticks = (unsigned long)(t_end / dt + 0.5);

    mon->crossings = 0;
    mon->t_first = mon->t_last = 0.0;
    mon->peak = 0.0;
    mon->dI = 0.0;
    g.alpha = atan(1.0 / 40.0);
    mon->rc = wheelset_model_from_geometry(&g, &m);
    if (mon->rc == WHEELSET_OK)
        mon->rc = wheelset_period(&m, A, &mon->T_exact);
    if (mon->rc == WHEELSET_OK)
        mon->rc = wheelset_invariant(&m, y[0], y[1], &I0);
    if (mon->rc != WHEELSET_OK)
        return;
    psi_prev = y[0];
    for (tick = 1; tick <= nticks; tick++) {
        double t_next = (double)tick * dt;
        int rc = wheelset_rk4_X(&m, t, t_next, 1, y);
        if (rc != WHEELSET_OK) {
            mon->rc = rc;
            return;
        }
        if ((psi_prev < 0.0) != (y[0] < 0.0)) {  /* a yaw zero crossing in (t, t_next] */
            double tc = t + dt * psi_prev / (psi_prev - y[0]);
            if (mon->crossings == 0)
                mon->t_first = tc;
            mon->t_last = tc;
            mon->crossings++;
        }
        if (fabs(y[0]) > mon->peak)
            mon->peak = fabs(y[0]);
        psi_prev = y[0];
        t = t_next;
    }
    mon->rc = wheelset_invariant(&m, y[0], y[1], &I1);
    mon->dI = I1 - I0;
}

static double estimated_period(const monitor *mon)
{
    return mon->crossings > 1 ? 2.0 * (mon->t_last - mon->t_first) / (mon->crossings - 1) : 0.0;
}

static int verdict(const monitor *mon)
{
    double T = estimated_period(mon);
    return mon->rc == WHEELSET_OK && fabs(T - mon->T_exact) <= 1e-8 * mon->T_exact &&
           fabs(mon->dI) <= 1e-12 ? 0 : 1;
}

/* ----------------------------------------------- REPORTING (host only, stdio) */
#ifndef EMBEDDED_NO_STDIO
#include <stdio.h>
static void report(const monitor *mon)
{
    if (mon->rc != WHEELSET_OK) {
        printf("embedded: %s\n", wheelset_strerror(mon->rc));
        return;
    }
    printf("ticks of 1 ms: 10000, yaw zero crossings: %u\n", mon->crossings);
    printf("peak yaw            %.9f mrad\n", mon->peak * 1e3);
    printf("period (crossings)  %.9f s\n", estimated_period(mon));
    printf("period (exact T(A)) %.9f s\n", mon->T_exact);
    printf("relative difference %.1e (the loop's interpolation of the crossings)\n",
           (estimated_period(mon) - mon->T_exact) / mon->T_exact);
    printf("invariant drift     %.1e (RK4 at 1 ms)\n", mon->dI);
}
#else
#define report(mon) ((void)(mon))
#endif

int main(void)
{
    monitor mon;
    run(&mon);
    report(&mon);
    return verdict(&mon);
}

/* implicit.c - backward Euler with Newton's method and the exact Jacobian.
 *
 * The standard wheelset of demo.c (R = 0.46 m, taper 1:40, r = 0.3 m,
 * d = 0.75 m, v = 30 m/s) hunting from (psi, theta) = (5 mrad, 0) for a
 * quarter of the exact period T(A).  Each step y1 = y0 + dt X(y1) is solved
 * by Newton's method with wheelset_jacobian_X.  Self-checks (exit status 1 on
 * failure): Newton converges quadratically (at most 3 iterations to a
 * correction below 1e-12 of the amplitude), and the error against
 * wheelset_rk4_X (4000 steps) halves with the step (first order).
 * Build: cc implicit.c $(pkg-config --cflags --libs wheelset) -lm */
#include <math.h>
#include <stdio.h>

#include "wheelset.h"

#define CHECK(call) do { int rc_ = (call); if (rc_ != WHEELSET_OK) { \
    fprintf(stderr, "implicit: %s: %s\n", #call, wheelset_strerror(rc_)); return 1; } } while (0)

int main(void)
{
    wheelset_geometry g = { 0.46, 0.0, 0.3, 0.75, 30.0 };
    wheelset_model m;
    const double A = 0.005;
    double T, ref[2] = { 0.005, 0.0 }, err[3];
    int n, i, it, maxit = 0, bad = 0;

    g.alpha = atan(1.0 / 40.0);
    CHECK(wheelset_model_from_geometry(&g, &m));
    CHECK(wheelset_period(&m, A, &T));
    CHECK(wheelset_rk4_X(&m, 0.0, T / 4, 4000, ref));
    printf("quarter period T/4 = %.9f s, RK4: psi/A = %.6f, theta = %.9e\n", T / 4, ref[0] / A,
           ref[1]);
    for (i = 0, n = 100; i < 3; i++, n *= 2) {
        double y[2] = { 0.005, 0.0 }, dt = T / 4 / n;
        int s;
        for (s = 0; s < n; s++) {
            const double y0 = y[0], y1 = y[1];
            for (it = 1;; it++) { /* r = y - y_old - dt X(y), r' = I - dt J */
                double f[2], J[4], r0, r1, a, b, c, d, det, d0, d1;
                CHECK(wheelset_field_X(&m, y[0], y[1], f));
                CHECK(wheelset_jacobian_X(&m, y[0], y[1], J));
                r0 = y[0] - y0 - dt * f[0];
                r1 = y[1] - y1 - dt * f[1];
                a = 1.0 - dt * J[0], b = -dt * J[1], c = -dt * J[2], d = 1.0 - dt * J[3];
                det = a * d - b * c;
                d0 = (d * r0 - b * r1) / det;
                d1 = (a * r1 - c * r0) / det;
                y[0] -= d0;
                y[1] -= d1;
                if (fabs(d0) + fabs(d1) <= 1e-12 * A || it == 10)
                    break;
            }
            maxit = it > maxit ? it : maxit;
        }
        err[i] = hypot(y[0] - ref[0], y[1] - ref[1]);
        printf("%4d steps: psi = %.9e, theta = %.9e, |error| = %.6e\n", n, y[0], y[1], err[i]);
    }
    printf("Newton iterations per step: at most %d\n", maxit);
    for (i = 1; i < 3; i++) {
        printf("error ratio %d/%d steps: %.4f\n", 100 << (i - 1), 100 << i, err[i - 1] / err[i]);
        bad |= !(fabs(err[i - 1] / err[i] - 2.0) < 0.1);
    }
    if (bad || maxit > 3) {
        fprintf(stderr, "implicit: self-check failed\n");
        return 1;
    }
    return 0;
}

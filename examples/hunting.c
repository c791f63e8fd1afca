/* hunting.c - from geometry to hunting wavelength.
 *
 * The standard wheelset of demo.c (R = 0.46 m, r = 0.3 m, d = 0.75 m,
 * v = 30 m/s) with three tapers: Lorant's linear wavelength, the exact
 * wavelength lambda(A) at a few yaw amplitudes and the largest amplitude
 * A_max of a closed physical orbit.  Self-checks (exit status 1 on failure):
 * lambda(0) is Lorant's 2 pi v/omega_L and the closed form
 * 2 pi d-hat sqrt(R-hat/(h d)) to 1e-12, and above A_max there is no orbit.
 * Build: cc hunting.c $(pkg-config --cflags --libs wheelset) -lm */
#include <math.h>
#include <stdio.h>

#include "wheelset.h"

#define CHECK(call) do { int rc_ = (call); if (rc_ != WHEELSET_OK) { \
    fprintf(stderr, "hunting: %s: %s\n", #call, wheelset_strerror(rc_)); return 1; } } while (0)

int main(void)
{
    static const double tapers[] = { 20.0, 40.0, 80.0 };     /* 1:N */
    static const double amps_mrad[] = { 1.0, 5.0, 10.0 };
    const double two_pi = 6.283185307179586;
    size_t i, j;

    printf("%-7s %14s %14s", "taper", "Lorant [m]", "A_max [mrad]");
    for (j = 0; j < sizeof amps_mrad / sizeof amps_mrad[0]; j++)
        printf("  lambda(%2.0f mrad)", amps_mrad[j]);
    printf("  lambda(A_max)\n");
    for (i = 0; i < sizeof tapers / sizeof tapers[0]; i++) {
        wheelset_geometry g = { 0.46, 0.0, 0.3, 0.75, 30.0 };
        wheelset_model m;
        double omega_l, lambda0, A_max, lambda, h, dhat, Rhat, closed;
        g.alpha = atan(1.0 / tapers[i]);
        CHECK(wheelset_model_from_geometry(&g, &m));
        CHECK(wheelset_omega_lorant(&g, &omega_l));
        CHECK(wheelset_max_amplitude(&m, &A_max));
        CHECK(wheelset_wavelength(&g, 0.0, &lambda0));
        h = tan(g.alpha);
        dhat = g.d - g.r * sin(g.alpha);
        Rhat = g.R - h * dhat;
        closed = two_pi * dhat * sqrt(Rhat / (h * g.d));
        if (fabs(lambda0 - two_pi * g.v / omega_l) > 1e-12 * lambda0 ||
            fabs(lambda0 - closed) > 1e-12 * lambda0 ||
            wheelset_wavelength(&g, A_max * 1.001, &lambda) != WHEELSET_EDOMAIN) {
            fprintf(stderr, "hunting: self-check failed for 1:%.0f\n", tapers[i]);
            return 1;
        }
        printf("1:%-5.0f %14.9f %14.9f", tapers[i], lambda0, A_max * 1e3);
        for (j = 0; j < sizeof amps_mrad / sizeof amps_mrad[0]; j++) {
            CHECK(wheelset_wavelength(&g, amps_mrad[j] * 1e-3, &lambda));
            printf("  %15.9f", lambda);
        }
        CHECK(wheelset_wavelength(&g, A_max, &lambda));
        printf("  %13.9f\n", lambda);
    }
    return 0;
}

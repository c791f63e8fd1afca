/* demo.c - hunting analysis of a standard wheelset with libwheelset.
 *
 * A wheelset with base radius R = 0.46 m and conicity 1:40 rolls on rails of
 * head radius r = 0.3 m, d = 0.75 m (half distance of the rail axes), towed
 * at v = 30 m/s.  Prints the model, the linear hunting frequency and
 * wavelength (the model's, Lorant's, Klingel's), the third-order constants,
 * the first-order amplitude-dependent frequency beta, the physical region, and
 * the exact amplitude-dependent period and wavelength from the first integral.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "wheelset.h"

static void check(int rc, const char *what)
{
    if (rc != WHEELSET_OK) {
        fprintf(stderr, "demo: %s: %s\n", what, wheelset_strerror(rc));
        exit(1);
    }
}

int main(void)
{
    const double two_pi = 6.283185307179586;
    wheelset_geometry g;
    wheelset_model m;
    wheelset_cubic c;
    double omega, omega_k, omega_l;
    static const double amps_mrad[] = { 1.0, 2.0, 5.0, 10.0 };
    static const double yaws_mrad[] = { 0.0, 5.0, 10.0, 20.0, 50.0, 100.0 };
    size_t i;

    g.R = 0.46;
    g.alpha = atan(1.0 / 40.0);
    g.r = 0.3;
    g.d = 0.75;
    g.v = 30.0;
    check(wheelset_model_from_geometry(&g, &m), "model");
    check(wheelset_omega(&m, &omega), "omega");
    check(wheelset_omega_klingel(&g, &omega_k), "Klingel");
    check(wheelset_omega_lorant(&g, &omega_l), "Lorant");
    check(wheelset_cubic_coeffs(&m, &c), "cubic coefficients");

    printf("libwheelset %d.%d.%d - hunting of a rigid wheelset rolling without slip\n\n",
           wheelset_version() / 10000, wheelset_version() / 100 % 100, wheelset_version() % 100);
    printf("Geometry\n");
    printf("  wheel base radius      R     = %.4f m\n", g.R);
    printf("  conicity               h     = tan(alpha) = %.6f (1:%.0f)\n", m.h, 1.0 / m.h);
    printf("  rail-head radius       r     = %.4f m\n", g.r);
    printf("  half rail distance     d     = %.4f m\n", g.d);
    printf("  speed                  v     = %.2f m/s (%.1f km/h)\n\n", g.v, g.v * 3.6);
    printf("Dimensionless model (2.3.27), (2.3.64)\n");
    printf("  k = R/(d h)                  = %.10f\n", m.k);
    printf("  l = r h/(d sqrt(1+h^2))      = %.10f\n", m.l);
    printf("  V = v h/d                    = %.10f 1/s\n\n", m.V);
    printf("Linear hunting (3.1.19)\n");
    printf("  omega                        = %.10f rad/s = %.10f Hz\n", omega, omega / two_pi);
    printf("  kinematic wavelength 2 pi v/omega = %.6f m\n", two_pi * g.v / omega);
    printf("  Lorant (1.2.3)               = %.10f rad/s (model - Lorant: %.2e %%)\n", omega_l,
           100.0 * (omega - omega_l) / omega_l);
    printf("  Klingel (1.2.2)              = %.10f rad/s, wavelength %.6f m\n", omega_k,
           two_pi * g.v / omega_k);
    printf("  Klingel vs model             = %+.4f %% (Klingel ignores d/d-hat)\n\n",
           100.0 * (omega_k - omega) / omega);
    printf("Third-order oscillator psi'' + omega^2 psi + mu psi^3 + nu psi psi'^2 = 0 (3.2.17)\n");
    printf("  omega^2                      = %.10f 1/s^2\n", c.omega2);
    printf("  mu                           = %.10f 1/s^2 (mu/omega^2 = %.10f; thesis' printed field: -7/6 for small h)\n",
           c.mu, c.mu / c.omega2);
    printf("  nu                           = %.10f (thesis' printed field: -3 for small h)\n\n", c.nu);
    printf("Amplitude-dependent frequency, first-order perturbation (3.3.105)\n");
    printf("  %10s  %16s  %12s  %14s\n", "A [mrad]", "beta [rad/s]", "beta [Hz]", "beta/omega - 1");
    for (i = 0; i < sizeof amps_mrad / sizeof amps_mrad[0]; i++) {
        double beta, A = amps_mrad[i] * 1e-3;
        check(wheelset_beta(&c, A, &beta), "beta");
        printf("  %10.1f  %16.10f  %12.8f  %+14.6e\n", amps_mrad[i], beta, beta / two_pi,
               beta / omega - 1.0);
    }
    printf("\nPhysical region (apex (3.1.6) and base-circle (3.1.8) conditions)\n");
    printf("  %10s  %18s  %18s  %18s\n", "yaw [mrad]", "apex |theta| <", "base |theta| <",
           "largest pitch");
    for (i = 0; i < sizeof yaws_mrad / sizeof yaws_mrad[0]; i++) {
        double psi = yaws_mrad[i] * 1e-3, ta = HUGE_VAL, tb = HUGE_VAL, tmax;
        int ra = wheelset_apex_curve(&m, psi, 1, &ta);
        int rb = wheelset_base_curve(&m, psi, 1, &tb);
        tmax = ta < tb ? ta : tb;
        printf("  %10.1f  ", yaws_mrad[i]);
        if (ra == WHEELSET_OK) printf("%13.6f mrad  ", ta * 1e3); else printf("%18s  ", "(no limit)");
        if (rb == WHEELSET_OK) printf("%13.6f mrad  ", tb * 1e3); else printf("%18s  ", "(no limit)");
        if (tmax < HUGE_VAL) printf("%13.6f mrad\n", tmax * 1e3); else printf("%18s\n", "-");
    }
    printf("  (for small h the pitch is limited to about h (1 - l) = %.6f mrad)\n",
           m.h * (1.0 - m.l) * 1e3);

    {
        static const double exact_mrad[] = { 1.0, 2.0, 5.0, 10.0, 20.0 };
        double A_max, gamma_e, gamma_kin0;
        check(wheelset_max_amplitude(&m, &A_max), "largest amplitude");
        check(wheelset_equivalent_conicity(&g, &gamma_e), "equivalent conicity");
        check(wheelset_kinematic_conicity(&g, 0.0, &gamma_kin0), "kinematic conicity");
        printf("\nExact hunting (beyond the thesis: the first integral of docs/ERRATA.md)\n");
        printf("  largest closed physical amplitude A_max = %.6f mrad\n", A_max * 1e3);
        printf("  equivalent conicity (rolling-radius difference / 2y at zero yaw) = %.8f\n", gamma_e);
        printf("  kinematic conicity at A -> 0 (4 pi^2 R-hat d-hat / lambda^2)     = %.8f\n",
               gamma_kin0);
        printf("  %10s  %14s  %14s  %14s  %12s  %12s  %12s\n", "A [mrad]", "lambda [m]",
               "2pi/T [rad/s]", "beta [rad/s]", "beta err [%]", "omega err [%]", "gamma_kin");
        for (i = 0; i <= sizeof exact_mrad / sizeof exact_mrad[0]; i++) {
            double A = i < sizeof exact_mrad / sizeof exact_mrad[0] ? exact_mrad[i] * 1e-3 : A_max;
            double T, lambda, beta, w, gk;
            check(wheelset_period(&m, A, &T), "period");
            check(wheelset_wavelength(&g, A, &lambda), "wavelength");
            check(wheelset_kinematic_conicity(&g, A, &gk), "kinematic conicity");
            w = two_pi / T;
            printf("  %10.4f  %14.8f  %14.10f  ", A * 1e3, lambda, w);
            if (wheelset_beta(&c, A, &beta) == WHEELSET_OK)
                printf("%14.10f  %+12.3e  ", beta, 100.0 * (beta - w) / w);
            else
                printf("%14s  %12s  ", "(undefined)", "-");
            printf("%+12.3e  %12.8f%s\n", 100.0 * (omega - w) / w, gk,
                   i < sizeof exact_mrad / sizeof exact_mrad[0] ? "" : "  (A_max)");
        }
    }
    return 0;
}

/* report.c - the hunting analysis of a wheelset: the report of
 * `wheelset analyze` and of `make demo` (one copy; see report.h). */
#include <math.h>
#include <stdio.h>

#include "report.h"

#define REPORT_TWO_PI 6.283185307179586

static int fail(const char **what, const char *step, int rc)
{
    if (what != NULL)
        *what = step;
    return rc;
}

int ws_report_analyze(FILE *f, const wheelset_geometry *g_in, const char **what)
{
    wheelset_geometry g = *g_in;
    wheelset_model m;
    wheelset_cubic c;
    double omega, omega_k, omega_l, A_max;
    static const double amps_mrad[] = { 1.0, 2.0, 5.0, 10.0 };
    static const double yaws_mrad[] = { 0.0, 5.0, 10.0, 20.0, 50.0, 100.0 };
    static const double exact_mrad[] = { 1.0, 2.0, 5.0, 10.0, 20.0 };
    size_t i;
    int rc;

    if ((rc = wheelset_model_from_geometry(&g, &m)) != WHEELSET_OK) return fail(what, "geometry (R, alpha, r, d, v)", rc);
    if ((rc = wheelset_omega(&m, &omega)) != WHEELSET_OK) return fail(what, "omega", rc);
    if ((rc = wheelset_omega_klingel(&g, &omega_k)) != WHEELSET_OK) return fail(what, "Klingel", rc);
    if ((rc = wheelset_omega_lorant(&g, &omega_l)) != WHEELSET_OK) return fail(what, "Lorant", rc);
    if ((rc = wheelset_cubic_coeffs(&m, &c)) != WHEELSET_OK) return fail(what, "cubic coefficients", rc);
    if ((rc = wheelset_max_amplitude(&m, &A_max)) != WHEELSET_OK) return fail(what, "largest amplitude", rc);

    fprintf(f, "libwheelset %d.%d.%d - hunting of a rigid wheelset rolling without slip\n\n",
           wheelset_version() / 10000, wheelset_version() / 100 % 100, wheelset_version() % 100);
    fprintf(f, "Geometry\n");
    fprintf(f, "  wheel base radius      R     = %.4f m\n", g.R);
    fprintf(f, "  conicity               h     = tan(alpha) = %.6f (1:%.2f)\n", m.h, 1.0 / m.h);
    fprintf(f, "  rail-head radius       r     = %.4f m\n", g.r);
    fprintf(f, "  half rail distance     d     = %.4f m\n", g.d);
    fprintf(f, "  speed                  v     = %.2f m/s (%.1f km/h)\n\n", g.v, g.v * 3.6);
    fprintf(f, "Dimensionless model (2.3.27), (2.3.64)\n");
    fprintf(f, "  k = R/(d h)                  = %.10f\n", m.k);
    fprintf(f, "  l = r h/(d sqrt(1+h^2))      = %.10f\n", m.l);
    fprintf(f, "  V = v h/d                    = %.10f 1/s\n\n", m.V);
    fprintf(f, "Linear hunting (3.1.19)\n");
    fprintf(f, "  omega                        = %.10f rad/s = %.10f Hz\n", omega, omega / REPORT_TWO_PI);
    if (omega > 0.0) {
        fprintf(f, "  kinematic wavelength 2 pi v/omega = %.6f m\n", REPORT_TWO_PI * fabs(g.v) / omega);
        fprintf(f, "  Lorant (1.2.3)               = %.10f rad/s (model - Lorant: %.2e %%)\n", omega_l,
               100.0 * (omega - omega_l) / omega_l);
        fprintf(f, "  Klingel (1.2.2)              = %.10f rad/s, wavelength %.6f m\n", omega_k,
               REPORT_TWO_PI * fabs(g.v) / omega_k);
        fprintf(f, "  Klingel vs model             = %+.4f %% (Klingel ignores d/d-hat)\n\n",
               100.0 * (omega_k - omega) / omega);
    } else {
        fprintf(f, "  (v = 0: no motion, no frequency)\n\n");
    }
    fprintf(f, "Third-order oscillator psi'' + omega^2 psi + mu psi^3 + nu psi psi'^2 = 0 (3.2.17)\n");
    fprintf(f, "  omega^2                      = %.10f 1/s^2\n", c.omega2);
    if (c.omega2 > 0.0)
        fprintf(f, "  mu                           = %.10f 1/s^2 (mu/omega^2 = %.10f; thesis' printed field: -7/6 for small h)\n",
               c.mu, c.mu / c.omega2);
    else
        fprintf(f, "  mu                           = %.10f 1/s^2\n", c.mu);
    fprintf(f, "  nu                           = %.10f (thesis' printed field: -3 for small h)\n\n", c.nu);
    fprintf(f, "Amplitude-dependent frequency, first-order perturbation (3.3.105)\n");
    fprintf(f, "  %10s  %16s  %12s  %14s\n", "A [mrad]", "beta [rad/s]", "beta [Hz]", "beta/omega - 1");
    for (i = 0; i < sizeof amps_mrad / sizeof amps_mrad[0]; i++) {
        double beta, A = amps_mrad[i] * 1e-3;
        fprintf(f, "  %10.1f  ", amps_mrad[i]);
        if (wheelset_beta(&c, A, &beta) == WHEELSET_OK)
            fprintf(f, "%16.10f  %12.8f  %+14.6e\n", beta, beta / REPORT_TWO_PI, beta / omega - 1.0);
        else
            fprintf(f, "%16s  %12s  %14s\n", "(undefined)", "-", "-");
    }
    fprintf(f, "\nPhysical region (apex (3.1.6) and base-circle (3.1.8) conditions)\n");
    fprintf(f, "  %10s  %18s  %18s  %18s\n", "yaw [mrad]", "apex |theta| <", "base |theta| <", "largest pitch");
    for (i = 0; i < sizeof yaws_mrad / sizeof yaws_mrad[0]; i++) {
        double psi = yaws_mrad[i] * 1e-3, ta = HUGE_VAL, tb = HUGE_VAL, tmax;
        int ra = wheelset_apex_curve(&m, psi, 1, &ta);
        int rb = wheelset_base_curve(&m, psi, 1, &tb);
        tmax = ta < tb ? ta : tb;
        fprintf(f, "  %10.1f  ", yaws_mrad[i]);
        if (ra == WHEELSET_OK) fprintf(f, "%13.6f mrad  ", ta * 1e3); else fprintf(f, "%18s  ", "(no limit)");
        if (rb == WHEELSET_OK) fprintf(f, "%13.6f mrad  ", tb * 1e3); else fprintf(f, "%18s  ", "(no limit)");
        if (tmax < HUGE_VAL) fprintf(f, "%13.6f mrad\n", tmax * 1e3); else fprintf(f, "%18s\n", "-");
    }
    fprintf(f, "  (for small h the pitch is limited to about h (1 - l) = %.6f mrad)\n", m.h * (1.0 - m.l) * 1e3);

    fprintf(f, "\nExact hunting (beyond the thesis: the first integral of docs/ERRATA.md)\n");
    fprintf(f, "  largest closed physical amplitude A_max = %.6f mrad\n", A_max * 1e3);
    {
        double ge, gk0;
        if (wheelset_equivalent_conicity(&g, &ge) == WHEELSET_OK)
            fprintf(f, "  equivalent conicity (rolling-radius difference / 2y at zero yaw) = %.8f\n", ge);
        if (wheelset_kinematic_conicity(&g, 0.0, &gk0) == WHEELSET_OK)
            fprintf(f, "  kinematic conicity at A -> 0 (4 pi^2 R-hat d-hat / lambda^2)     = %.8f\n", gk0);
    }
    {
        /* wheelset_wavelength_sens: d lambda/d alpha and d lambda/d R; a 1 %
         * change of the conicity h = tan alpha is d alpha = 0.01 h/(1 + h^2) */
        static const double sens_mrad[] = { 0.0, 10.0 };
        size_t j;
        for (j = 0; j < sizeof sens_mrad / sizeof sens_mrad[0]; j++) {
            double A = sens_mrad[j] * 1e-3, lam, dl[6];
            if (A > A_max || wheelset_wavelength_sens(&g, A, &lam, dl) != WHEELSET_OK)
                continue;
            fprintf(f, "  at A = %4.1f mrad: lambda changes by %+.6f m per 1%% of conicity, %+.6f m per 1%% of R\n",
                   sens_mrad[j], 0.01 * m.h / (1.0 + m.h * m.h) * dl[2], 0.01 * g.R * dl[1]);
        }
    }
    fprintf(f, "  %10s  %14s  %14s  %14s  %12s  %12s  %12s\n", "A [mrad]", "lambda [m]", "2pi/T [rad/s]",
           "beta [rad/s]", "beta err [%]", "omega err [%]", "gamma_kin");
    for (i = 0; i <= sizeof exact_mrad / sizeof exact_mrad[0]; i++) {
        int last = i == sizeof exact_mrad / sizeof exact_mrad[0];
        double A = last ? A_max : exact_mrad[i] * 1e-3, T, lambda, beta, w, gk;
        if (!last && A > A_max) continue;
        fprintf(f, "  %10.4f  ", A * 1e3);
        if (wheelset_wavelength(&g, A, &lambda) == WHEELSET_OK) fprintf(f, "%14.8f  ", lambda);
        else fprintf(f, "%14s  ", "-");
        if (wheelset_period(&m, A, &T) != WHEELSET_OK) {
            fprintf(f, "%14s  %14s  %12s  %12s  ", "-", "-", "-", "-");
        } else {
            w = REPORT_TWO_PI / T;
            fprintf(f, "%14.10f  ", w);
            if (wheelset_beta(&c, A, &beta) == WHEELSET_OK) fprintf(f, "%14.10f  %+12.3e  ", beta, 100.0 * (beta - w) / w);
            else fprintf(f, "%14s  %12s  ", "(undefined)", "-");
            fprintf(f, "%+12.3e  ", 100.0 * (omega - w) / w);
        }
        if (wheelset_kinematic_conicity(&g, A, &gk) == WHEELSET_OK) fprintf(f, "%12.8f", gk);
        else fprintf(f, "%12s", "-");
        fprintf(f, "%s\n", last ? "  (A_max)" : "");
    }
    return WHEELSET_OK;
}

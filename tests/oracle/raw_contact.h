/* raw_contact.h - test-only oracle: the wheelset's contact geometry and rates
 * solved numerically from the thesis' RAW surfaces and constraints.
 *
 * Independent of libwheelset and of every closed form of the thesis' section
 * 2.3 (no (2.3.14)-(2.3.39), no (2.3.59)-(2.3.63), no ERRATA field): it builds
 *   rails     (2.2.20)  rho^{l,r}(xi, gamma) = (xi, r sin gamma +- d, r cos gamma)
 *   rotation  (2.2.13)-(2.2.16)  Rot = P(theta) Q(psi) Rphi(phi), phi = 0
 *   bicone    (2.2.22)-(2.2.23)  kappa(chi, delta) = x + Rot (c sin delta, chi, c cos delta),
 *             c = -R + h chi on the left cone, -R - h chi on the right cone
 *             (each side keeps its own cone's formula also beyond chi = 0,
 *             i.e. the analytic continuation the closed forms also give),
 * and solves
 *   coincidence (2.2.26)  kappa(chi, delta) - rho(xi, gamma) = 0            (3 eqs/side)
 *   tangency    (2.2.27)  det[d_chi kappa, d_delta kappa / c, e1]        = 0
 *                         det[d_chi kappa, d_delta kappa / c, d_gamma rho / r] = 0
 *                                                                        (2 eqs/side)
 * (the triple products of the raw partial derivatives, divided by the nonzero
 * factors c(chi) and r: this spans the same tangent plane and keeps the
 * equations regular when a contact point crosses the apex c = 0)
 * for (y, z, xi_l, gamma_l, chi_l, delta_l, xi_r, gamma_r, chi_r, delta_r) by
 * Newton's method in long double (central-difference Jacobian, dense
 * Gaussian elimination with partial pivoting), continued from the natural
 * position psi = theta = 0 along the straight line to the target.
 *
 * Units: lengths in units of d (d = 1): R = k h, r = l sqrt(1 + h^2) / h,
 * v = V / h (V = v h / d is the model's dimensionless speed), time physical.
 * The wheelset centre is x = (0, y, z); phi = 0, so delta is phi + delta.
 *
 * Rates: omega = thetadot e1 + psidot (P e3) + phidot (P Q e2) in the track
 * basis (checked against Omega = Rdot Rot^T by raw_omega_selfcheck); rolling
 * (2.2.28) omega x (kappa - x) + xdot = 0 at both contact points (6 eqs),
 * pulling (2.2.29) xdot_1 = v; the 6x5 system for (ydot, zdot, phidot, psidot,
 * thetadot) is solved by Householder least squares in long double.
 */
#ifndef WHEELSET_TEST_RAW_CONTACT_H
#define WHEELSET_TEST_RAW_CONTACT_H

/* Return codes (0 = ok). */
#define RAW_OK        0
#define RAW_EINVAL  (-1)  /* NULL, non-finite, h <= 0, k <= 0, l < 0, |psi| >= pi/2, |h tan psi| >= 1 */
#define RAW_ENOCONV (-2)  /* Newton did not converge even with fine continuation */
#define RAW_EBRANCH (-3)  /* converged, but not on the physical branch |delta| < pi/2, |theta + gamma| < pi/2 */

typedef struct raw_contact {
    double y, z;              /* wheelset centre (x = 0), units of d */
    double xi_l, gamma_l;     /* left rail surface parameters (rail at y = +d) */
    double chi_l, delta_l;    /* left wheel surface parameters; delta_l = phi + delta (phi = 0) */
    double xi_r, gamma_r;     /* right rail */
    double chi_r, delta_r;    /* right wheel */
} raw_contact;

/* Solve the 10 geometric constraints at (psi, theta) for the model (h, k, l).
 * Returns RAW_OK and fills *out, or a negative code (then *out is untouched). */
int raw_contact_solve(double h, double k, double l, double psi, double theta,
                      raw_contact *out);

/* Max-norm of the 10 constraint residuals (units of d) at the given contact
 * (evaluated in long double); NAN on bad input. */
double raw_contact_residual(double h, double k, double l, double psi, double theta,
                            const raw_contact *c);

/* Rates from the rolling and pulling constraints at the contact c (which is
 * first polished by a few long double Newton steps).  Outputs: phidot,
 * psidot, thetadot in 1/s, ydot, zdot in d/s, residual = ||A u - b||_2 / |v| of
 * the 6 rolling equations (dimensionless; measured <= 5e-19 for the consistent system).
 * Any output pointer may be NULL.  Returns RAW_OK or a negative code. */
int raw_rates(double h, double k, double l, double V, double psi, double theta,
              const raw_contact *c, double *phidot, double *psidot, double *thetadot,
              double *ydot, double *zdot, double *residual);

/* Smallest rolling-constraint residual over (ydot, zdot) for the given rates
 * (phidot, psidot, thetadot), i.e. min ||A u - b||_2 / |v| over the two free
 * unknowns (dimensionless).  Use it to show that a field violates (2.2.28).
 * NAN on bad input. */
double raw_rolling_residual(double h, double k, double l, double V, double psi, double theta,
                            const raw_contact *c, double phidot, double psidot,
                            double thetadot);

/* Self-check of the angular velocity: max |omega_formula - axial(Rdot Rot^T)|
 * (and of the skew part) where Rdot is formed by the product rule from the
 * derivative matrices of P, Q, Rphi (2.2.14)-(2.2.16), and also max deviation
 * from the thesis' printed tensor (2.3.43).  Returns the larger of the two. */
double raw_omega_selfcheck(double phi, double psi, double theta,
                           double phidot, double psidot, double thetadot);

#endif

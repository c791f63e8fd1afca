/* calls.h - every public function of wheelset.h behind one signature, and
 * the valid input vectors, for tests/test_threads.c and tests/test_fpe.c.
 *
 * rel_calls[i].fn(in, out) calls one public function (or one use of the
 * integrators) on the input in and writes everything it produced as doubles
 * to out[0 .. REL_OUT) (the caller fills out with a pattern first, so that
 * untouched doubles compare equal too); it returns the library's code.
 *
 * Inputs (rel_inputs_init): the contract test's valid states for the thesis
 * model (h, k, l, V) = (0.5, 1.36, 0.1, 1), a few physical states of the real
 * wheelset (R = 0.46 m, alpha = atan(1/40), r = 0.3 m, d = 0.75 m,
 * v = 30 m/s), and states at fractions of each model's largest amplitude,
 * all inside the physical region; the oscillator constants are the model's
 * wheelset_cubic_coeffs and the contract test's (2, -1.5, -3).
 * Everything here is reentrant: no static mutable data. */
#ifndef WHEELSET_TEST_REL_CALLS_H
#define WHEELSET_TEST_REL_CALLS_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "wheelset.h"

#define REL_OUT 64

typedef struct rel_input {
    wheelset_model m;
    wheelset_geometry g;
    wheelset_cubic c;
    double psi, theta; /* a state in the physical region */
    double psidot;     /* for the oscillator */
    double A, t;       /* an amplitude below the largest one, a time */
} rel_input;

typedef int (*rel_fn)(const rel_input *in, double *out);

typedef struct rel_call {
    const char *name;
    rel_fn fn;
} rel_call;

static inline double rel_u2d(unsigned u) { return (double)u; }
static inline double rel_z2d(size_t z) { return (double)z; }

static int rel_from_geometry(const rel_input *in, double *o) { return wheelset_model_from_geometry(&in->g, (wheelset_model *)(void *)o); }
static int rel_model_check(const rel_input *in, double *o) { (void)o; return wheelset_model_check(&in->m); }
static int rel_contact(const rel_input *in, double *o)
{
    wheelset_contact c;
    int rc = wheelset_contact_solve(&in->m, in->psi, in->theta, &c);
    if (rc == WHEELSET_OK) {
        memcpy(o, &c, 10 * sizeof(double));
        o[10] = rel_u2d(c.flags);
    }
    return rc;
}
static int rel_speed(const rel_input *in, double *o) { return wheelset_speed_S(&in->m, in->psi, in->theta, o); }
static int rel_X(const rel_input *in, double *o) { return wheelset_field_X(&in->m, in->psi, in->theta, o); }
static int rel_Z(const rel_input *in, double *o) { return wheelset_field_Z(&in->m, in->psi, in->theta, o); }
static int rel_Y(const rel_input *in, double *o)
{
    double q[4];
    q[0] = 0.3; q[1] = 0.7; q[2] = in->psi; q[3] = in->theta;
    return wheelset_field_Y(&in->m, q, o);
}
static int rel_jac_X(const rel_input *in, double *o) { return wheelset_jacobian_X(&in->m, in->psi, in->theta, o); }
static int rel_jac_Z(const rel_input *in, double *o) { return wheelset_jacobian_Z(&in->m, in->psi, in->theta, o); }
static int rel_jac_Y(const rel_input *in, double *o)
{
    double q[4];
    q[0] = 0.3; q[1] = 0.7; q[2] = in->psi; q[3] = in->theta;
    return wheelset_jacobian_Y(&in->m, q, o);
}
static int rel_rhs_X(const rel_input *in, double *o)
{
    double y[2];
    y[0] = in->psi; y[1] = in->theta;
    return wheelset_rhs_X(in->t, y, o, (void *)(uintptr_t)&in->m);
}
static int rel_rhs_Z(const rel_input *in, double *o)
{
    double y[2];
    y[0] = in->psi; y[1] = in->theta;
    return wheelset_rhs_Z(in->t, y, o, (void *)(uintptr_t)&in->m);
}
static int rel_rhs_Y(const rel_input *in, double *o)
{
    double y[4];
    y[0] = -0.5; y[1] = 2.0; y[2] = in->psi; y[3] = in->theta;
    return wheelset_rhs_Y(in->t, y, o, (void *)(uintptr_t)&in->m);
}
static int rel_rhs_XT(const rel_input *in, double *o)
{
    double y[3];
    y[0] = in->psi; y[1] = in->theta; y[2] = in->t;
    return wheelset_rhs_XT(in->t, y, o, (void *)(uintptr_t)&in->m);
}
static int rel_omega(const rel_input *in, double *o) { return wheelset_omega(&in->m, o); }
static int rel_klingel(const rel_input *in, double *o) { return wheelset_omega_klingel(&in->g, o); }
static int rel_lorant(const rel_input *in, double *o) { return wheelset_omega_lorant(&in->g, o); }
static int rel_cubic(const rel_input *in, double *o) { return wheelset_cubic_coeffs(&in->m, (wheelset_cubic *)(void *)o); }
static int rel_energy(const rel_input *in, double *o) { return wheelset_energy(&in->c, in->A, in->psidot, o); }
static int rel_kinetic(const rel_input *in, double *o) { return wheelset_kinetic(&in->c, in->A, in->psidot, o); }
static int rel_potential(const rel_input *in, double *o) { return wheelset_potential(&in->c, in->A, o); }
static int rel_momentum(const rel_input *in, double *o) { return wheelset_momentum(&in->c, in->A, in->psidot, o); }
static int rel_hamiltonian(const rel_input *in, double *o) { return wheelset_hamiltonian(&in->c, in->A, in->psidot, o); }
static int rel_hamilton_eqs(const rel_input *in, double *o) { return wheelset_hamilton_eqs(&in->c, in->A, in->psidot, o); }
static int rel_lagrangian(const rel_input *in, double *o) { return wheelset_lagrangian(&in->c, in->A, in->psidot, o); }
static int rel_beta(const rel_input *in, double *o) { return wheelset_beta(&in->c, in->A, o); }
static int rel_approx_psi(const rel_input *in, double *o) { return wheelset_approx_psi(&in->c, in->A, in->t, o); }
static int rel_domain(const rel_input *in, double *o)
{
    unsigned f;
    int rc = wheelset_domain(&in->m, in->psi, in->theta, &f);
    if (rc == WHEELSET_OK)
        o[0] = rel_u2d(f);
    return rc;
}
static int rel_curves(const rel_input *in, double *o)
{
    static const int br[4] = { 1, -1, 2, -2 };
    int i, rc = WHEELSET_OK;
    for (i = 0; i < 4 && rc == WHEELSET_OK; i++)
        rc = wheelset_apex_curve(&in->m, in->psi, br[i], o + i);
    for (i = 0; i < 4 && rc == WHEELSET_OK; i++)
        rc = wheelset_base_curve(&in->m, in->psi, br[i], o + 4 + i);
    return rc;
}
static int rel_saddles(const rel_input *in, double *o)
{
    int n = -1, rc = wheelset_saddles(&in->m, o, &n);
    o[2] = (double)n;
    return rc;
}
static int rel_status(const rel_input *in, double *o)
{
    int code;
    (void)in;
    for (code = -8; code <= 1; code++)
        o[code + 8] = (double)strlen(wheelset_strerror(code));
    o[10] = (double)wheelset_version();
    return WHEELSET_OK;
}
static int rel_rk4_step(const rel_input *in, double *o)
{
    double y[2], work[8];
    if (wheelset_rk4_work_len(2) > 8)
        return -100;
    y[0] = in->psi; y[1] = in->theta;
    o[0] = rel_z2d(wheelset_rk4_work_len(2));
    {
        int rc = wheelset_rk4_step(wheelset_rhs_X, (void *)(uintptr_t)&in->m, 2, 0.0, 0.01, y, work);
        o[1] = y[0]; o[2] = y[1];
        return rc;
    }
}
static int rel_rk4(const rel_input *in, double *o)
{
    double y[4], work[16];
    int rc;
    if (wheelset_rk4_work_len(4) > 16)
        return -100;
    y[0] = 0.0; y[1] = 0.0; y[2] = in->A; y[3] = 0.0; /* on a closed orbit */
    rc = wheelset_rk4(wheelset_rhs_Y, (void *)(uintptr_t)&in->m, 4, 0.0, 0.5, 50, y, work);
    memcpy(o, y, sizeof y);
    return rc;
}
typedef int (*rel_drive_fn)(wheelset_rhs, void *, size_t, double *, double, double *,
                            const wheelset_rk45_opts *, double *, wheelset_rk45_stats *);
static int rel_adaptive(const rel_input *in, double *o, rel_drive_fn drive, size_t wlen)
{
    double y[3], work[128], t = 0.0;
    wheelset_rk45_opts op;
    wheelset_rk45_stats st;
    int rc;
    if (wlen > 128)
        return -100;
    memset(&op, 0, sizeof op);
    op.size = sizeof op;
    op.rtol = 1e-9;
    op.atol = 1e-12;
    st.size = sizeof st;
    y[0] = in->A; y[1] = 0.0; y[2] = 0.0;
    rc = drive(wheelset_rhs_XT, (void *)(uintptr_t)&in->m, 3, &t, 1.5, y, &op, work, &st);
    o[0] = t; o[1] = y[0]; o[2] = y[1]; o[3] = y[2];
    o[4] = rel_z2d(st.nfev); o[5] = rel_z2d(st.naccept); o[6] = rel_z2d(st.nreject); o[7] = st.h_last;
    o[8] = rel_z2d(wlen);
    return rc;
}
static int rel_rk45(const rel_input *in, double *o) { return rel_adaptive(in, o, wheelset_rk45, wheelset_rk45_work_len(3)); }
static int rel_dop853(const rel_input *in, double *o) { return rel_adaptive(in, o, wheelset_dop853, wheelset_dop853_work_len(3)); }
static int rel_g_psi(double t, const double *y, double *g, void *user)
{
    (void)t;
    (void)user;
    *g = y[0];
    return 0;
}
/* the _until drivers: from (A, 0) until psi crosses zero (T/4), 4 times */
typedef int (*rel_until_fn)(wheelset_rhs, void *, size_t, double *, double, double *,
                            const wheelset_rk45_opts *, wheelset_event, void *, int, double *,
                            wheelset_rk45_stats *);
static int rel_until(const rel_input *in, double *o, rel_until_fn until, size_t wlen)
{
    double y[2], work[128], t = 0.0;
    wheelset_rk45_opts op;
    wheelset_rk45_stats st;
    int rc = WHEELSET_EVENT;
    size_t k;
    if (wlen > 128)
        return -100;
    memset(&op, 0, sizeof op);
    op.size = sizeof op;
    op.rtol = 1e-9;
    op.atol = 1e-12;
    st.size = sizeof st;
    y[0] = in->A; y[1] = 0.0;
    for (k = 0; k < 4 && rc == WHEELSET_EVENT; k++) {
        rc = until(wheelset_rhs_X, (void *)(uintptr_t)&in->m, 2, &t, 50.0, y, &op, rel_g_psi,
                   NULL, 0, work, &st);
        o[3 * k] = t; o[3 * k + 1] = y[0]; o[3 * k + 2] = y[1];
    }
    o[12] = rel_z2d(st.nfev); o[13] = rel_z2d(st.naccept); o[14] = st.h_last;
    return rc == WHEELSET_EVENT ? WHEELSET_OK : rc; /* stopping at the roots is success */
}
static int rel_rk45_until(const rel_input *in, double *o) { return rel_until(in, o, wheelset_rk45_until, wheelset_rk45_work_len(2)); }
static int rel_dop853_until(const rel_input *in, double *o) { return rel_until(in, o, wheelset_dop853_until, wheelset_dop853_work_len(2)); }
/* init, 40 steps with dense output at the midpoint and events psi = 0, get,
 * the last step's interval */
typedef struct rel_stepper {
    size_t (*work_len)(size_t);
    int (*init)(wheelset_rhs, void *, size_t, double, const double *, double,
                const wheelset_rk45_opts *, double *, size_t);
    int (*step)(wheelset_rhs, void *, double *, double *, double *);
    int (*get)(const double *, double *, double *, wheelset_rk45_stats *);
    int (*dense)(const double *, double, double *);
    int (*event)(double *, wheelset_event, void *, int, double, int *, double *, double *);
    int (*interval)(const double *, double *, double *);
} rel_stepper;
static const rel_stepper rel_rk45_stepper = { wheelset_rk45_work_len, wheelset_rk45_init,
                                              wheelset_rk45_step, wheelset_rk45_get,
                                              wheelset_rk45_dense, wheelset_rk45_event,
                                              wheelset_rk45_interval };
static const rel_stepper rel_dop853_stepper = { wheelset_dop853_work_len, wheelset_dop853_init,
                                                wheelset_dop853_step, wheelset_dop853_get,
                                                wheelset_dop853_dense, wheelset_dop853_event,
                                                wheelset_dop853_interval };
static int rel_stepping(const rel_input *in, double *o, const rel_stepper *M)
{
    double y[2], state[128], t;
    wheelset_rk45_opts op;
    wheelset_rk45_stats st;
    int rc, i, k = 0;
    if (M->work_len(2) > 128)
        return -100;
    memset(&op, 0, sizeof op);
    op.size = sizeof op;
    op.rtol = 1e-8;
    op.atol = 1e-10;
    y[0] = in->A; y[1] = 0.0;
    rc = M->init(wheelset_rhs_Z, (void *)(uintptr_t)&in->m, 2, 0.0, y, 20.0, &op,
                            state, 128);
    for (i = 0; i < 40 && rc == WHEELSET_OK; i++) {
        double t0, tr, yr[2], ym[2];
        int found = 0;
        rc = M->get(state, &t0, NULL, NULL);
        if (rc == WHEELSET_OK)
            rc = M->step(wheelset_rhs_Z, (void *)(uintptr_t)&in->m, state, &t, y);
        if (rc == WHEELSET_OK)
            rc = M->dense(state, 0.5 * (t0 + t), ym);
        if (rc == WHEELSET_OK)
            rc = M->event(state, rel_g_psi, NULL, 0, t0, &found, &tr, yr);
        if (rc == WHEELSET_OK && found && k < 6) {
            o[10 + 3 * k] = tr; o[11 + 3 * k] = yr[0]; o[12 + 3 * k] = yr[1];
            k++;
        }
        if (rc == WHEELSET_OK && i == 20) {
            o[6] = ym[0]; o[7] = ym[1];
        }
    }
    if (rc == WHEELSET_OK) {
        st.size = sizeof st;
        rc = M->get(state, &t, y, &st);
        o[0] = t; o[1] = y[0]; o[2] = y[1];
        o[3] = rel_z2d(st.nfev); o[4] = rel_z2d(st.naccept); o[5] = st.h_last;
        o[8] = (double)k;
    }
    if (rc == WHEELSET_OK)
        rc = M->interval(state, &o[9], &o[28]);
    return rc;
}
static int rel_rk45_stepping(const rel_input *in, double *o) { return rel_stepping(in, o, &rel_rk45_stepper); }
static int rel_dop853_stepping(const rel_input *in, double *o) { return rel_stepping(in, o, &rel_dop853_stepper); }
static int rel_invariant(const rel_input *in, double *o) { return wheelset_invariant(&in->m, in->psi, in->theta, o); }
static int rel_period(const rel_input *in, double *o) { return wheelset_period(&in->m, in->A, o); }
static int rel_wavelength(const rel_input *in, double *o) { return wheelset_wavelength(&in->g, in->A, o); }
static int rel_period_sens(const rel_input *in, double *o) { return wheelset_period_sens(&in->m, in->A, o, o + 1); }
static int rel_wavelength_sens(const rel_input *in, double *o) { return wheelset_wavelength_sens(&in->g, in->A, o, o + 1); }
static int rel_max_amplitude(const rel_input *in, double *o) { return wheelset_max_amplitude(&in->m, o); }
static int rel_eq_conicity(const rel_input *in, double *o) { return wheelset_equivalent_conicity(&in->g, o); }
static int rel_kin_conicity(const rel_input *in, double *o) { return wheelset_kinematic_conicity(&in->g, in->A, o); }

static const rel_call rel_calls[] = {
    { "wheelset_model_from_geometry", rel_from_geometry },
    { "wheelset_model_check", rel_model_check },
    { "wheelset_contact_solve", rel_contact },
    { "wheelset_speed_S", rel_speed },
    { "wheelset_field_X", rel_X },
    { "wheelset_field_Z", rel_Z },
    { "wheelset_field_Y", rel_Y },
    { "wheelset_jacobian_X", rel_jac_X },
    { "wheelset_jacobian_Z", rel_jac_Z },
    { "wheelset_jacobian_Y", rel_jac_Y },
    { "wheelset_rhs_X", rel_rhs_X },
    { "wheelset_rhs_Z", rel_rhs_Z },
    { "wheelset_rhs_Y", rel_rhs_Y },
    { "wheelset_rhs_XT", rel_rhs_XT },
    { "wheelset_omega", rel_omega },
    { "wheelset_omega_klingel", rel_klingel },
    { "wheelset_omega_lorant", rel_lorant },
    { "wheelset_cubic_coeffs", rel_cubic },
    { "wheelset_energy", rel_energy },
    { "wheelset_kinetic", rel_kinetic },
    { "wheelset_potential", rel_potential },
    { "wheelset_momentum", rel_momentum },
    { "wheelset_hamiltonian", rel_hamiltonian },
    { "wheelset_hamilton_eqs", rel_hamilton_eqs },
    { "wheelset_lagrangian", rel_lagrangian },
    { "wheelset_beta", rel_beta },
    { "wheelset_approx_psi", rel_approx_psi },
    { "wheelset_domain", rel_domain },
    { "wheelset_apex_curve/base_curve", rel_curves },
    { "wheelset_saddles", rel_saddles },
    { "wheelset_strerror/version", rel_status },
    { "wheelset_rk4_step", rel_rk4_step },
    { "wheelset_rk4", rel_rk4 },
    { "wheelset_rk45", rel_rk45 },
    { "wheelset_rk45_init/step/dense/event/get/interval", rel_rk45_stepping },
    { "wheelset_dop853", rel_dop853 },
    { "wheelset_dop853_init/step/dense/event/get/interval", rel_dop853_stepping },
    { "wheelset_rk45_until", rel_rk45_until },
    { "wheelset_dop853_until", rel_dop853_until },
    { "wheelset_invariant", rel_invariant },
    { "wheelset_period", rel_period },
    { "wheelset_wavelength", rel_wavelength },
    { "wheelset_period_sens", rel_period_sens },
    { "wheelset_wavelength_sens", rel_wavelength_sens },
    { "wheelset_max_amplitude", rel_max_amplitude },
    { "wheelset_equivalent_conicity", rel_eq_conicity },
    { "wheelset_kinematic_conicity", rel_kin_conicity },
};
#define REL_NCALLS (sizeof rel_calls / sizeof rel_calls[0])

#define REL_MAX_INPUTS 16

/* Fills in[] with the valid vectors; returns how many (0 on a setup failure). */
static int rel_inputs_init(rel_input *in)
{
    static const wheelset_model thesis = { 0.5, 1.36, 0.1, 1.0 };
    /* (psi, theta) of the contract test, then fractions of A_max with theta
     * a fraction of the base-circle curve's band at that psi */
    static const double frac[5][2] = { { 0.1, 0.2 }, { 0.5, -0.5 }, { -0.3, 0.9 }, { 0.9, 0.0 },
                                       { -0.7, -0.3 } };
    wheelset_geometry real, thesis_g;
    wheelset_model mreal;
    int n = 0, which, j;
    real.R = 0.46; real.alpha = atan(1.0 / 40.0); real.r = 0.3; real.d = 0.75; real.v = 30.0;
    /* a geometry whose model is the thesis set up to rounding (d = 1, v = 2 V) */
    thesis_g.d = 1.0; thesis_g.alpha = atan(0.5); thesis_g.R = 1.36 * 0.5;
    thesis_g.r = 0.1 * sqrt(1.25) / 0.5; thesis_g.v = 2.0;
    if (wheelset_model_from_geometry(&real, &mreal) != WHEELSET_OK)
        return 0;
    for (which = 0; which < 2; which++) {
        const wheelset_model *m = which == 0 ? &thesis : &mreal;
        wheelset_cubic c;
        double amax;
        if (wheelset_cubic_coeffs(m, &c) != WHEELSET_OK || wheelset_max_amplitude(m, &amax) != WHEELSET_OK)
            return 0;
        if (which == 0) {
            /* the contract test's valid arguments and oscillator */
            rel_input *p = &in[n++];
            memset(p, 0, sizeof *p);
            p->m = *m; p->g = thesis_g;
            p->c.omega2 = 2.0; p->c.mu = -1.5; p->c.nu = -3.0;
            p->psi = 0.1; p->theta = 0.02; p->psidot = 0.02; p->A = 0.1; p->t = 0.3;
        }
        for (j = 0; j < 5; j++) {
            rel_input *p = &in[n++];
            double band;
            memset(p, 0, sizeof *p);
            p->m = *m;
            p->g = which == 0 ? thesis_g : real;
            p->c = c;
            p->psi = frac[j][0] * amax;
            if (wheelset_base_curve(m, p->psi, 1, &band) != WHEELSET_OK)
                return 0;
            p->theta = frac[j][1] * fabs(band);
            p->A = fabs(frac[j][0]) * amax;
            p->psidot = 0.5 * p->A * sqrt(c.omega2);
            p->t = 0.1 + 0.7 * (double)j;
        }
    }
    return n;
}

#endif

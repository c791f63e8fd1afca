/* fuzz_state.c - libFuzzer harness: a model and a state (psi, theta) from the
 * input; calls every state function of the core (contact solver, S, X, Z, Y,
 * their Jacobians, the four wheelset_rhs callbacks, the domain classification, the apex and
 * base-circle curves on every branch including invalid ones) and checks the
 * contract of wheelset.h (see fuzz_common.h). */
#include "fuzz_common.h"

typedef struct ctx {
    wheelset_model m;
    const wheelset_model *mp; /* &m or NULL */
    double psi, theta, x, phi, tau;
    int branch;
} ctx;

#define CX(c) ((const ctx *)(c))
#define OD(o) ((double *)(void *)(o))

static int f_contact(const void *c, unsigned char *o) { return wheelset_contact_solve(CX(c)->mp, CX(c)->psi, CX(c)->theta, (wheelset_contact *)(void *)o); }
static int f_speed(const void *c, unsigned char *o) { return wheelset_speed_S(CX(c)->mp, CX(c)->psi, CX(c)->theta, OD(o)); }
static int f_X(const void *c, unsigned char *o) { return wheelset_field_X(CX(c)->mp, CX(c)->psi, CX(c)->theta, OD(o)); }
static int f_Z(const void *c, unsigned char *o) { return wheelset_field_Z(CX(c)->mp, CX(c)->psi, CX(c)->theta, OD(o)); }
static int f_Y(const void *c, unsigned char *o)
{
    double q[4];
    q[0] = CX(c)->x; q[1] = CX(c)->phi; q[2] = CX(c)->psi; q[3] = CX(c)->theta;
    return wheelset_field_Y(CX(c)->mp, q, OD(o));
}
static int f_jX(const void *c, unsigned char *o) { return wheelset_jacobian_X(CX(c)->mp, CX(c)->psi, CX(c)->theta, OD(o)); }
static int f_jZ(const void *c, unsigned char *o) { return wheelset_jacobian_Z(CX(c)->mp, CX(c)->psi, CX(c)->theta, OD(o)); }
static int f_jY(const void *c, unsigned char *o)
{
    double q[4];
    q[0] = CX(c)->x; q[1] = CX(c)->phi; q[2] = CX(c)->psi; q[3] = CX(c)->theta;
    return wheelset_jacobian_Y(CX(c)->mp, q, OD(o));
}
/* A Jacobian returns its field's code, or (field OK) its own overflow code. */
static void same_code(const char *fn, int rc_jac, int rc_field, int overflow_code)
{
    if (rc_field != WHEELSET_OK ? rc_jac != rc_field
                                : rc_jac != WHEELSET_OK && rc_jac != overflow_code)
        fz_fail(fn, "code differs from the field's", rc_jac);
}
static int f_rhsX(const void *c, unsigned char *o)
{
    double y[2];
    y[0] = CX(c)->psi; y[1] = CX(c)->theta;
    return wheelset_rhs_X(CX(c)->tau, y, OD(o), (void *)(uintptr_t)CX(c)->mp);
}
static int f_rhsZ(const void *c, unsigned char *o)
{
    double y[2];
    y[0] = CX(c)->psi; y[1] = CX(c)->theta;
    return wheelset_rhs_Z(CX(c)->tau, y, OD(o), (void *)(uintptr_t)CX(c)->mp);
}
static int f_rhsY(const void *c, unsigned char *o)
{
    double q[4];
    q[0] = CX(c)->x; q[1] = CX(c)->phi; q[2] = CX(c)->psi; q[3] = CX(c)->theta;
    return wheelset_rhs_Y(CX(c)->tau, q, OD(o), (void *)(uintptr_t)CX(c)->mp);
}
static int f_rhsXT(const void *c, unsigned char *o)
{
    double y[3];
    y[0] = CX(c)->psi; y[1] = CX(c)->theta; y[2] = CX(c)->tau;
    return wheelset_rhs_XT(0.0, y, OD(o), (void *)(uintptr_t)CX(c)->mp);
}
static int f_domain(const void *c, unsigned char *o) { return wheelset_domain(CX(c)->mp, CX(c)->psi, CX(c)->theta, (unsigned *)(void *)o); }
static int f_apex(const void *c, unsigned char *o) { return wheelset_apex_curve(CX(c)->mp, CX(c)->psi, CX(c)->branch, OD(o)); }
static int f_base(const void *c, unsigned char *o) { return wheelset_base_curve(CX(c)->mp, CX(c)->psi, CX(c)->branch, OD(o)); }

/* Input-class rules: NULL/invalid model or non-finite argument -> EINVAL
 * (rhs: negative); a psi clearly outside the chart -> EDOMAIN (rhs: +1);
 * valid finite input never EINVAL. */
static void classes(const char *fn, int rc, const ctx *c, int finite_args, int rhs, int is_domain)
{
    int bad = !c->mp || !fz_model_valid(&c->m) || !finite_args;
    if (bad) {
        if (rhs ? rc >= 0 : rc != WHEELSET_EINVAL)
            fz_fail(fn, "invalid input (NULL, non-finite or non-physical) not refused with EINVAL", rc);
        return;
    }
    if (rc == WHEELSET_EINVAL)
        fz_fail(fn, "EINVAL for a physical model and finite arguments", rc);
    if (fz_psi_outside(&c->m, c->psi)) {
        if (is_domain && fabs(c->psi) < FZ_PI_2) {
            if (rc != WHEELSET_OK)
                fz_fail(fn, "must classify |h tan psi| >= 1 with flags 0", rc);
            return;
        }
        if (rhs ? rc != 1 : rc != WHEELSET_EDOMAIN)
            fz_fail(fn, "state outside the domain not refused with EDOMAIN", rc);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r;
    ctx c;
    unsigned sel;
    int rc, rc_f, fps, fall, rc_branch;
    static const int branches[] = { 1, -1, 2, -2, 0, 3, -3, 1000 };
    memset(&c, 0, sizeof c);
    r.p = data;
    r.n = size;
    fz_model(&r, &c.m);
    sel = fz_byte(&r);
    c.mp = (sel & 15u) == 15u ? NULL : &c.m;
    fz_state(&r, &c.m, &c.psi, &c.theta);
    c.x = (sel & 16u) ? fz_double(&r) : 0.25;
    c.phi = (sel & 32u) ? fz_double(&r) : -1.0;
    c.tau = (sel & 64u) ? fz_double(&r) : 0.5;
    c.branch = branches[fz_byte(&r) & 7u];

    fps = isfinite(c.psi) && isfinite(c.theta);
    fall = fps && isfinite(c.x) && isfinite(c.phi);

    rc = fz_run("wheelset_contact_solve", f_contact, &c, 10, 0);
    classes("wheelset_contact_solve", rc, &c, fps, 0, 0);
    rc = fz_run("wheelset_speed_S", f_speed, &c, 1, 0);
    classes("wheelset_speed_S", rc, &c, fps, 0, 0);
    rc = rc_f = fz_run("wheelset_field_X", f_X, &c, 2, 0);
    classes("wheelset_field_X", rc, &c, fps, 0, 0);
    rc = fz_run("wheelset_jacobian_X", f_jX, &c, 4, 0);
    classes("wheelset_jacobian_X", rc, &c, fps, 0, 0);
    same_code("wheelset_jacobian_X", rc, rc_f, WHEELSET_ESINGULAR);
    rc = rc_f = fz_run("wheelset_field_Z", f_Z, &c, 2, 0);
    classes("wheelset_field_Z", rc, &c, fps, 0, 0);
    if (rc == WHEELSET_ESINGULAR)
        fz_fail("wheelset_field_Z", "documented as regular (no ESINGULAR)", rc);
    rc = fz_run("wheelset_jacobian_Z", f_jZ, &c, 4, 0);
    classes("wheelset_jacobian_Z", rc, &c, fps, 0, 0);
    same_code("wheelset_jacobian_Z", rc, rc_f, WHEELSET_EDOMAIN);
    rc = rc_f = fz_run("wheelset_field_Y", f_Y, &c, 4, 0);
    classes("wheelset_field_Y", rc, &c, fall, 0, 0);
    rc = fz_run("wheelset_jacobian_Y", f_jY, &c, 16, 0);
    classes("wheelset_jacobian_Y", rc, &c, fall, 0, 0);
    same_code("wheelset_jacobian_Y", rc, rc_f, WHEELSET_ESINGULAR);
    rc = fz_run("wheelset_rhs_X", f_rhsX, &c, 2, 1);
    classes("wheelset_rhs_X", rc, &c, fps, 1, 0);
    rc = fz_run("wheelset_rhs_Z", f_rhsZ, &c, 2, 1);
    classes("wheelset_rhs_Z", rc, &c, fps, 1, 0);
    rc = fz_run("wheelset_rhs_Y", f_rhsY, &c, 4, 1);
    classes("wheelset_rhs_Y", rc, &c, fall, 1, 0);
    rc = fz_run("wheelset_rhs_XT", f_rhsXT, &c, 3, 1);
    classes("wheelset_rhs_XT", rc, &c, fps && isfinite(c.tau), 1, 0);
    rc = fz_run("wheelset_domain", f_domain, &c, 0, 0);
    classes("wheelset_domain", rc, &c, fps, 0, 1);

    rc_branch = c.branch == 1 || c.branch == -1 || c.branch == 2 || c.branch == -2;
    rc = fz_run("wheelset_apex_curve", f_apex, &c, 1, 0);
    classes("wheelset_apex_curve", rc, &c, isfinite(c.psi) && rc_branch, 0, 0);
    rc = fz_run("wheelset_base_curve", f_base, &c, 1, 0);
    classes("wheelset_base_curve", rc, &c, isfinite(c.psi) && rc_branch, 0, 0);
    return 0;
}

/* fields.c - the constraint-consistent vector fields S, X, Z, Y (ERRATA E1, E2)
 * and their wheelset_rhs wrappers. */
#include "internal.h"

/*
 * Method: S = V W/(cos psi D), D = G (k - G) h^2 + sin^2 theta W^2 (ERRATA E1;
 * the printed (2.3.63) lacks the factor W/cos psi).
 * Special cases: D = 0 (the singular curves (3.1.11)) or an overflowing S
 * give ESINGULAR.
 */
int ws_speed(const wheelset_model *m, const ws_state *s, double *S)
{
    double D = ws_denominator(m, s);
    double v;
    if (D == 0.0)
        return WHEELSET_ESINGULAR;
    v = m->V * s->W / (s->cpsi * D);
    if (!ws_finite(v))
        return WHEELSET_ESINGULAR;
    *S = v;
    return WHEELSET_OK;
}

int wheelset_speed_S(const wheelset_model *m, double psi, double theta, double *S)
{
    ws_state s;
    int rc = ws_state_init(m, psi, theta, &s);
    if (rc != WHEELSET_OK)
        return rc;
    if (!S)
        return WHEELSET_EINVAL;
    return ws_speed(m, &s, S);
}

/* X = S Z (3.1.1)-(3.1.2) corrected: the single evaluation behind X and Y. */
static int ws_field_X(const wheelset_model *m, const ws_state *s, double *S, double out[2])
{
    double x1, x2;
    int rc = ws_speed(m, s, S);
    if (rc != WHEELSET_OK)
        return rc;
    x1 = -s->sth * *S;
    x2 = ws_z2(m, s) * *S;
    if (!ws_finite(x1) || !ws_finite(x2))
        return WHEELSET_ESINGULAR;
    out[0] = x1;
    out[1] = x2;
    return WHEELSET_OK;
}

int wheelset_field_X(const wheelset_model *m, double psi, double theta, double out[2])
{
    ws_state s;
    double S;
    int rc = ws_state_init(m, psi, theta, &s);
    if (rc != WHEELSET_OK)
        return rc;
    if (!out)
        return WHEELSET_EINVAL;
    return ws_field_X(m, &s, &S, out);
}

/*
 * Method: Z = (-sin theta, h^2 sin psi (k - G)/(cos^2 psi - h^2 sin^2 psi))
 * (3.2.5)-(3.2.6) with the factor 1/cos^2 psi the print drops (ERRATA).
 */
int wheelset_field_Z(const wheelset_model *m, double psi, double theta, double out[2])
{
    ws_state s;
    double z2;
    int rc = ws_state_init(m, psi, theta, &s);
    if (rc != WHEELSET_OK)
        return rc;
    if (!out)
        return WHEELSET_EINVAL;
    z2 = ws_z2(m, &s);
    if (!ws_finite(z2))
        return WHEELSET_EDOMAIN;
    out[0] = -s.sth;
    out[1] = z2;
    return WHEELSET_OK;
}

/*
 * Method: Y = (V/h, G S, X1, X2) (2.3.59)-(2.3.62) corrected; x/d and phi
 * are cyclic.
 */
int wheelset_field_Y(const wheelset_model *m, const double q[4], double dq[4])
{
    ws_state s;
    double S, x[2], xdot, phidot;
    int rc;
    if (!q || !dq)
        return WHEELSET_EINVAL;
    if (!ws_finite(q[0]) || !ws_finite(q[1]))
        return WHEELSET_EINVAL;
    rc = ws_state_init(m, q[2], q[3], &s);
    if (rc != WHEELSET_OK)
        return rc;
    rc = ws_field_X(m, &s, &S, x);
    if (rc != WHEELSET_OK)
        return rc;
    xdot = m->V / m->h;
    phidot = s.G * S;
    if (!ws_finite(xdot) || !ws_finite(phidot))
        return WHEELSET_ESINGULAR;
    dq[0] = xdot;
    dq[1] = phidot;
    dq[2] = x[0];
    dq[3] = x[1];
    return WHEELSET_OK;
}

/* Maps a field's code to the wheelset_rhs convention: 0 ok, +1 retry with a
 * smaller step (state outside the domain or singular), < 0 stop. */
static int ws_rhs_code(int rc)
{
    if (rc == WHEELSET_EDOMAIN || rc == WHEELSET_ESINGULAR)
        return 1;
    return rc;
}

int wheelset_rhs_X(double t, const double *y, double *dydt, void *user)
{
    (void)t;
    if (!y || !dydt)
        return WHEELSET_EINVAL;
    return ws_rhs_code(wheelset_field_X((const wheelset_model *)user, y[0], y[1], dydt));
}

int wheelset_rhs_Z(double t, const double *y, double *dydt, void *user)
{
    (void)t;
    if (!y || !dydt)
        return WHEELSET_EINVAL;
    return ws_rhs_code(wheelset_field_Z((const wheelset_model *)user, y[0], y[1], dydt));
}

int wheelset_rhs_Y(double t, const double *y, double *dydt, void *user)
{
    (void)t;
    if (!y || !dydt)
        return WHEELSET_EINVAL;
    return ws_rhs_code(wheelset_field_Y((const wheelset_model *)user, y, dydt));
}

int wheelset_rhs_XT(double t, const double *y, double *dydt, void *user)
{
    const wheelset_model *m = (const wheelset_model *)user;
    ws_state s;
    double S, x[2];
    int rc;
    (void)t;
    if (!y || !dydt || !ws_finite(y[2]))
        return WHEELSET_EINVAL;
    rc = ws_state_init(m, y[0], y[1], &s);
    if (rc == WHEELSET_OK)
        rc = ws_field_X(m, &s, &S, x);
    if (rc != WHEELSET_OK)
        return ws_rhs_code(rc);
    dydt[0] = x[0];
    dydt[1] = x[1];
    dydt[2] = S;
    return WHEELSET_OK;
}

/* raw_contact.c - test-only oracle, see raw_contact.h.
 *
 * Everything here is built from the raw definitions (2.2.13)-(2.2.29) of the
 * thesis; nothing is taken from the closed forms of its section 2.3.  All
 * internal arithmetic is long double (64-bit mantissa on x86-64), so the
 * oracle is a few bits more accurate than the double library it checks.
 */
#include "raw_contact.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

typedef long double ld;

#define NU 10 /* unknowns / equations of the geometric problem */

typedef struct prm {
    ld h, R, r; /* lengths in units of d */
} prm;

/* ------------------------------------------------------------------ */
/* small linear algebra                                                */

static void mat_mul(ld A[3][3], ld B[3][3], ld C[3][3])
{
    int i, j, m;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            ld s = 0.0L;
            for (m = 0; m < 3; m++)
                s += A[i][m] * B[m][j];
            C[i][j] = s;
        }
}

static void mat_vec(ld A[3][3], const ld x[3], ld y[3])
{
    int i;
    for (i = 0; i < 3; i++)
        y[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2];
}

static void cross(const ld a[3], const ld b[3], ld c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* det[a b c] with a, b, c the columns */
static ld det3(const ld a[3], const ld b[3], const ld c[3])
{
    ld bc[3];
    cross(b, c, bc);
    return a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
}

/* (2.2.14) about e1 */
static void mat_P(ld t, ld M[3][3])
{
    ld c = cosl(t), s = sinl(t);
    M[0][0] = 1; M[0][1] = 0; M[0][2] = 0;
    M[1][0] = 0; M[1][1] = c; M[1][2] = -s;
    M[2][0] = 0; M[2][1] = s; M[2][2] = c;
}

/* (2.2.15) about e3 */
static void mat_Q(ld p, ld M[3][3])
{
    ld c = cosl(p), s = sinl(p);
    M[0][0] = c; M[0][1] = -s; M[0][2] = 0;
    M[1][0] = s; M[1][1] = c;  M[1][2] = 0;
    M[2][0] = 0; M[2][1] = 0;  M[2][2] = 1;
}

/* (2.2.16) about e2 */
static void mat_Rphi(ld f, ld M[3][3])
{
    ld c = cosl(f), s = sinl(f);
    M[0][0] = c;  M[0][1] = 0; M[0][2] = s;
    M[1][0] = 0;  M[1][1] = 1; M[1][2] = 0;
    M[2][0] = -s; M[2][1] = 0; M[2][2] = c;
}

/* d/dangle of the three matrices (elementwise derivative of the printed ones) */
static void mat_dP(ld t, ld M[3][3])
{
    ld c = cosl(t), s = sinl(t);
    M[0][0] = 0; M[0][1] = 0;  M[0][2] = 0;
    M[1][0] = 0; M[1][1] = -s; M[1][2] = -c;
    M[2][0] = 0; M[2][1] = c;  M[2][2] = -s;
}

static void mat_dQ(ld p, ld M[3][3])
{
    ld c = cosl(p), s = sinl(p);
    M[0][0] = -s; M[0][1] = -c; M[0][2] = 0;
    M[1][0] = c;  M[1][1] = -s; M[1][2] = 0;
    M[2][0] = 0;  M[2][1] = 0;  M[2][2] = 0;
}

static void mat_dRphi(ld f, ld M[3][3])
{
    ld c = cosl(f), s = sinl(f);
    M[0][0] = -s; M[0][1] = 0; M[0][2] = c;
    M[1][0] = 0;  M[1][1] = 0; M[1][2] = 0;
    M[2][0] = -c; M[2][1] = 0; M[2][2] = -s;
}

/* Rot = P(theta) Q(psi) Rphi(phi) (2.2.13) */
static void rotation(ld phi, ld psi, ld theta, ld Rot[3][3])
{
    ld P[3][3], Q[3][3], F[3][3], PQ[3][3];
    mat_P(theta, P);
    mat_Q(psi, Q);
    mat_Rphi(phi, F);
    mat_mul(P, Q, PQ);
    mat_mul(PQ, F, Rot);
}

/* Solve A x = b (n x n, row-major in A[n*n]) by Gaussian elimination with
 * partial pivoting; A and b are destroyed.  Returns 0, or -1 if singular. */
static int gauss_solve(int n, ld *A, ld *b, ld *x)
{
    int i, j, m;
    for (j = 0; j < n; j++) {
        int p = j;
        ld best = fabsl(A[j * n + j]);
        for (i = j + 1; i < n; i++)
            if (fabsl(A[i * n + j]) > best) {
                best = fabsl(A[i * n + j]);
                p = i;
            }
        if (!(best > 0.0L))
            return -1;
        if (p != j) {
            for (m = 0; m < n; m++) {
                ld t = A[j * n + m];
                A[j * n + m] = A[p * n + m];
                A[p * n + m] = t;
            }
            {
                ld t = b[j];
                b[j] = b[p];
                b[p] = t;
            }
        }
        for (i = j + 1; i < n; i++) {
            ld f = A[i * n + j] / A[j * n + j];
            if (f == 0.0L)
                continue;
            for (m = j; m < n; m++)
                A[i * n + m] -= f * A[j * n + m];
            b[i] -= f * b[j];
        }
    }
    for (i = n - 1; i >= 0; i--) {
        ld s = b[i];
        for (m = i + 1; m < n; m++)
            s -= A[i * n + m] * x[m];
        x[i] = s / A[i * n + i];
    }
    return 0;
}

/* Least squares min ||A x - b||_2 by Householder QR; A is m x n (row-major,
 * A[m*n]), m >= n, destroyed, as is b.  Returns ||A x - b||_2 (>= 0) or -1
 * if A is rank deficient. */
static ld lsq_solve(int m, int n, ld *A, ld *b, ld *x)
{
    int i, j, c;
    for (j = 0; j < n; j++) {
        ld norm = 0.0L, alpha, vtv;
        ld v[8];
        for (i = j; i < m; i++)
            norm += A[i * n + j] * A[i * n + j];
        norm = sqrtl(norm);
        if (!(norm > 0.0L))
            return -1.0L;
        alpha = A[j * n + j] > 0.0L ? -norm : norm;
        for (i = 0; i < m; i++)
            v[i] = 0.0L;
        for (i = j; i < m; i++)
            v[i] = A[i * n + j];
        v[j] -= alpha;
        vtv = 0.0L;
        for (i = j; i < m; i++)
            vtv += v[i] * v[i];
        if (vtv > 0.0L) {
            for (c = j; c < n; c++) {
                ld s = 0.0L;
                for (i = j; i < m; i++)
                    s += v[i] * A[i * n + c];
                s = 2.0L * s / vtv;
                for (i = j; i < m; i++)
                    A[i * n + c] -= s * v[i];
            }
            {
                ld s = 0.0L;
                for (i = j; i < m; i++)
                    s += v[i] * b[i];
                s = 2.0L * s / vtv;
                for (i = j; i < m; i++)
                    b[i] -= s * v[i];
            }
        }
    }
    for (i = n - 1; i >= 0; i--) {
        ld s = b[i];
        if (!(fabsl(A[i * n + i]) > 0.0L))
            return -1.0L;
        for (c = i + 1; c < n; c++)
            s -= A[i * n + c] * x[c];
        x[i] = s / A[i * n + i];
    }
    {
        ld r = 0.0L;
        for (i = n; i < m; i++)
            r += b[i] * b[i];
        return sqrtl(r);
    }
}

/* ------------------------------------------------------------------ */
/* geometry                                                            */

static int make_prm(double h, double k, double l, prm *p)
{
    if (!isfinite(h) || !isfinite(k) || !isfinite(l) || !(h > 0.0) || !(k > 0.0) ||
        !(l >= 0.0))
        return RAW_EINVAL;
    p->h = h;
    p->R = (ld)k * (ld)h;
    p->r = (ld)l * sqrtl(1.0L + (ld)h * (ld)h) / (ld)h;
    return RAW_OK;
}

static int check_state(const prm *p, double psi, double theta)
{
    if (!isfinite(psi) || !isfinite(theta))
        return RAW_EINVAL;
    if (!(fabs(psi) < 1.5707963267948966))
        return RAW_EINVAL;
    if (!(fabsl(p->h * tanl(psi)) < 1.0L))
        return RAW_EINVAL;
    return RAW_OK;
}

/* wheel point relative to the centre, kappa - x = Rot (c sin delta, chi, c cos delta),
 * s = +1 left cone (c = -R + h chi), s = -1 right cone (c = -R - h chi) */
static void wheel_arm(const prm *p, ld Rot[3][3], int s, ld chi, ld de, ld a[3])
{
    ld c = -p->R + (ld)s * p->h * chi;
    ld w[3];
    w[0] = c * sinl(de);
    w[1] = chi;
    w[2] = c * cosl(de);
    mat_vec(Rot, w, a);
}

/* the five constraints of one side: coincidence (3) and tangency (2) */
static void side_eqs(const prm *p, ld Rot[3][3], ld y, ld z, int s, ld xi, ld ga,
                     ld chi, ld de, ld f[5])
{
    ld cprime = (ld)s * p->h;
    ld arm[3], rho[3], wc[3], wd[3], tchi[3], tdel[3], rxi[3], rga[3];

    wheel_arm(p, Rot, s, chi, de, arm);
    /* rail (2.2.20), d = 1 */
    rho[0] = xi;
    rho[1] = p->r * sinl(ga) + (ld)s;
    rho[2] = p->r * cosl(ga);
    f[0] = arm[0] - rho[0];
    f[1] = y + arm[1] - rho[1];
    f[2] = z + arm[2] - rho[2];

    /* d kappa / d chi = Rot (c' sin delta, 1, c' cos delta) */
    wc[0] = cprime * sinl(de);
    wc[1] = 1.0L;
    wc[2] = cprime * cosl(de);
    mat_vec(Rot, wc, tchi);
    /* d kappa / d delta = c Rot (cos delta, 0, -sin delta); the factor c dropped */
    wd[0] = cosl(de);
    wd[1] = 0.0L;
    wd[2] = -sinl(de);
    mat_vec(Rot, wd, tdel);
    /* d rho / d xi = e1, d rho / d gamma = r (0, cos gamma, -sin gamma); r dropped */
    rxi[0] = 1.0L;
    rxi[1] = 0.0L;
    rxi[2] = 0.0L;
    rga[0] = 0.0L;
    rga[1] = cosl(ga);
    rga[2] = -sinl(ga);
    f[3] = det3(tchi, tdel, rxi);
    f[4] = det3(tchi, tdel, rga);
}

/* u = (y, z, xi_l, gamma_l, chi_l, delta_l, xi_r, gamma_r, chi_r, delta_r) */
static void residual(const prm *p, ld psi, ld theta, const ld u[NU], ld f[NU])
{
    ld Rot[3][3];
    rotation(0.0L, psi, theta, Rot);
    side_eqs(p, Rot, u[0], u[1], +1, u[2], u[3], u[4], u[5], f);
    side_eqs(p, Rot, u[0], u[1], -1, u[6], u[7], u[8], u[9], f + 5);
}

static ld norm_inf(int n, const ld *v)
{
    ld m = 0.0L;
    int i;
    for (i = 0; i < n; i++)
        if (fabsl(v[i]) > m || v[i] != v[i])
            m = v[i] != v[i] ? (ld)INFINITY : fabsl(v[i]);
    return m;
}

/* Newton's method at fixed (psi, theta) from u; central-difference Jacobian
 * (relative error ~1e-12, so each step contracts the error by ~1e-12).
 * Once the update is below 1e-15 relative it does two extra iterations, which
 * take the error to the long double round-off floor (~1e-19 times the
 * condition number; a stricter update test can cycle at that floor).
 * Returns 0 when converged with a residual below 1e-16. */
static int newton(const prm *p, ld psi, ld theta, ld u[NU], int maxit)
{
    int it, extra = -1;
    for (it = 0; it < maxit; it++) {
        ld f[NU], J[NU * NU], du[NU], fp[NU], fm[NU];
        int i, j;
        residual(p, psi, theta, u, f);
        if (!(norm_inf(NU, f) < 1e3L))
            return -1;
        for (j = 0; j < NU; j++) {
            ld save = u[j];
            ld step = 1e-6L * (1.0L + fabsl(save));
            u[j] = save + step;
            residual(p, psi, theta, u, fp);
            u[j] = save - step;
            residual(p, psi, theta, u, fm);
            u[j] = save;
            for (i = 0; i < NU; i++)
                J[i * NU + j] = (fp[i] - fm[i]) / (2.0L * step);
        }
        if (gauss_solve(NU, J, f, du) != 0)
            return -1;
        for (i = 0; i < NU; i++)
            u[i] -= du[i];
        if (extra >= 0) {
            if (++extra >= 2)
                break;
        } else if (norm_inf(NU, du) <= 1e-15L * (1.0L + norm_inf(NU, u))) {
            extra = 0;
        }
    }
    {
        ld f[NU];
        residual(p, psi, theta, u, f);
        if (extra < 0 || !(norm_inf(NU, f) < 1e-16L))
            return -1;
    }
    return 0;
}

static int solve_ld(const prm *p, double psi, double theta, ld u[NU])
{
    int nsteps, attempt;
    ld dist = sqrtl((ld)psi * (ld)psi + (ld)theta * (ld)theta);

    nsteps = 16;
    while (nsteps < 4096 && dist / (ld)nsteps > 0.02L)
        nsteps *= 2;

    for (attempt = 0; attempt < 4; attempt++, nsteps *= 4) {
        int s, ok = 1;
        /* natural position psi = theta = 0: contact near the cones' mid
         * generators, rail angles facing the cones; z deliberately crude
         * (wheel base radius + rail radius), Newton finds the exact value */
        u[0] = 0.0L;
        u[1] = p->R + p->r;
        u[2] = 0.0L;
        u[3] = -atanl(p->h);
        u[4] = 1.0L - (ld)(p->r * p->h / sqrtl(1.0L + p->h * p->h));
        u[5] = 0.0L;
        u[6] = 0.0L;
        u[7] = atanl(p->h);
        u[8] = -u[4];
        u[9] = 0.0L;
        if (newton(p, 0.0L, 0.0L, u, 60) != 0)
            return RAW_ENOCONV;
        for (s = 1; s <= nsteps; s++) {
            ld t = (ld)s / (ld)nsteps;
            if (newton(p, t * (ld)psi, t * (ld)theta, u, 60) != 0) {
                ok = 0;
                break;
            }
        }
        if (ok)
            return RAW_OK;
    }
    return RAW_ENOCONV;
}

static void to_ld(const raw_contact *c, ld u[NU])
{
    u[0] = c->y;
    u[1] = c->z;
    u[2] = c->xi_l;
    u[3] = c->gamma_l;
    u[4] = c->chi_l;
    u[5] = c->delta_l;
    u[6] = c->xi_r;
    u[7] = c->gamma_r;
    u[8] = c->chi_r;
    u[9] = c->delta_r;
}

int raw_contact_solve(double h, double k, double l, double psi, double theta, raw_contact *out)
{
    prm p;
    ld u[NU];
    int rc;
    const ld half_pi = 1.57079632679489661923132169163975144L;

    if (out == NULL || make_prm(h, k, l, &p) != RAW_OK || check_state(&p, psi, theta) != RAW_OK)
        return RAW_EINVAL;
    rc = solve_ld(&p, psi, theta, u);
    if (rc != RAW_OK)
        return rc;
    /* physical branch: |phi + delta| < pi/2, |theta + gamma| < pi/2 */
    if (!(fabsl(u[5]) < half_pi) || !(fabsl(u[9]) < half_pi) ||
        !(fabsl((ld)theta + u[3]) < half_pi) || !(fabsl((ld)theta + u[7]) < half_pi))
        return RAW_EBRANCH;
    out->y = (double)u[0];
    out->z = (double)u[1];
    out->xi_l = (double)u[2];
    out->gamma_l = (double)u[3];
    out->chi_l = (double)u[4];
    out->delta_l = (double)u[5];
    out->xi_r = (double)u[6];
    out->gamma_r = (double)u[7];
    out->chi_r = (double)u[8];
    out->delta_r = (double)u[9];
    return RAW_OK;
}

double raw_contact_residual(double h, double k, double l, double psi, double theta,
                            const raw_contact *c)
{
    prm p;
    ld u[NU], f[NU];
    if (c == NULL || make_prm(h, k, l, &p) != RAW_OK || check_state(&p, psi, theta) != RAW_OK)
        return NAN;
    to_ld(c, u);
    residual(&p, psi, theta, u, f);
    return (double)norm_inf(NU, f);
}

/* ------------------------------------------------------------------ */
/* kinematics                                                          */

/* Columns of the rolling system at one contact point with arm a = kappa - x:
 * omega x a + xdot = 0, omega = thetadot E1 + psidot E2 + phidot E3,
 * E1 = e1, E2 = P e3, E3 = P Q e2; unknowns (ydot, zdot, phidot, psidot, thetadot),
 * xdot_1 = v moved to the right-hand side. */
static void rolling_rows(ld psi, ld theta, const ld a[3], ld A[3][5])
{
    ld P[3][3], Q[3][3], PQ[3][3];
    ld e1[3] = {1.0L, 0.0L, 0.0L}, e2[3] = {0.0L, 1.0L, 0.0L}, e3[3] = {0.0L, 0.0L, 1.0L};
    ld E2[3], E3[3], c1[3], c2[3], c3[3];
    int i;
    mat_P(theta, P);
    mat_Q(psi, Q);
    mat_mul(P, Q, PQ);
    mat_vec(P, e3, E2);
    mat_vec(PQ, e2, E3);
    cross(E3, a, c3); /* phidot */
    cross(E2, a, c2); /* psidot */
    cross(e1, a, c1); /* thetadot */
    for (i = 0; i < 3; i++) {
        A[i][0] = e2[i];
        A[i][1] = e3[i];
        A[i][2] = c3[i];
        A[i][3] = c2[i];
        A[i][4] = c1[i];
    }
}

/* Assemble the 6x5 system A u = b at the (polished) contact. */
static int rolling_system(double h, double k, double l, double V, double psi, double theta,
                          const raw_contact *c, ld A[6][5], ld b[6], ld *v)
{
    prm p;
    ld u[NU], Rot[3][3], a[3], Ai[3][5];
    int i, j;

    if (c == NULL || !isfinite(V) || !(V != 0.0) || make_prm(h, k, l, &p) != RAW_OK ||
        check_state(&p, psi, theta) != RAW_OK)
        return RAW_EINVAL;
    to_ld(c, u);
    {
        /* polish the double contact in long double (a few Newton steps);
         * if that fails keep the given contact as it is */
        ld w[NU];
        for (i = 0; i < NU; i++)
            w[i] = u[i];
        if (newton(&p, psi, theta, w, 10) == 0)
            for (i = 0; i < NU; i++)
                u[i] = w[i];
    }
    *v = (ld)V / (ld)h; /* v = V d / h with d = 1 */
    rotation(0.0L, psi, theta, Rot);
    wheel_arm(&p, Rot, +1, u[4], u[5], a);
    rolling_rows(psi, theta, a, Ai);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 5; j++)
            A[i][j] = Ai[i][j];
    wheel_arm(&p, Rot, -1, u[8], u[9], a);
    rolling_rows(psi, theta, a, Ai);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 5; j++)
            A[3 + i][j] = Ai[i][j];
    for (i = 0; i < 6; i++)
        b[i] = 0.0L;
    b[0] = -*v; /* e1 component of xdot = v at the left contact */
    b[3] = -*v; /* and at the right contact */
    return RAW_OK;
}

int raw_rates(double h, double k, double l, double V, double psi, double theta,
              const raw_contact *c, double *phidot, double *psidot, double *thetadot,
              double *ydot, double *zdot, double *residual_out)
{
    ld A[6][5], b[6], M[30], x[5], v, res;
    int i, j, rc;

    rc = rolling_system(h, k, l, V, psi, theta, c, A, b, &v);
    if (rc != RAW_OK)
        return rc;
    for (i = 0; i < 6; i++)
        for (j = 0; j < 5; j++)
            M[i * 5 + j] = A[i][j];
    res = lsq_solve(6, 5, M, b, x);
    if (res < 0.0L)
        return RAW_ENOCONV;
    if (ydot)
        *ydot = (double)x[0];
    if (zdot)
        *zdot = (double)x[1];
    if (phidot)
        *phidot = (double)x[2];
    if (psidot)
        *psidot = (double)x[3];
    if (thetadot)
        *thetadot = (double)x[4];
    if (residual_out) {
        /* recompute the residual directly (not from the QR tail) */
        ld r2 = 0.0L;
        ld b0[6];
        rolling_system(h, k, l, V, psi, theta, c, A, b0, &v);
        for (i = 0; i < 6; i++) {
            ld s = -b0[i];
            for (j = 0; j < 5; j++)
                s += A[i][j] * x[j];
            r2 += s * s;
        }
        (void)res;
        *residual_out = (double)(sqrtl(r2) / fabsl(v));
    }
    return RAW_OK;
}

double raw_rolling_residual(double h, double k, double l, double V, double psi, double theta,
                            const raw_contact *c, double phidot, double psidot,
                            double thetadot)
{
    ld A[6][5], b[6], M[12], x[2], v, r2 = 0.0L;
    int i;

    if (!isfinite(phidot) || !isfinite(psidot) || !isfinite(thetadot))
        return NAN;
    if (rolling_system(h, k, l, V, psi, theta, c, A, b, &v) != RAW_OK)
        return NAN;
    for (i = 0; i < 6; i++) {
        M[i * 2 + 0] = A[i][0];
        M[i * 2 + 1] = A[i][1];
        b[i] -= A[i][2] * (ld)phidot + A[i][3] * (ld)psidot + A[i][4] * (ld)thetadot;
    }
    {
        ld bb[6];
        for (i = 0; i < 6; i++)
            bb[i] = b[i];
        if (lsq_solve(6, 2, M, bb, x) < 0.0L)
            return NAN;
    }
    for (i = 0; i < 6; i++) {
        ld s = A[i][0] * x[0] + A[i][1] * x[1] - b[i];
        r2 += s * s;
    }
    return (double)(sqrtl(r2) / fabsl(v));
}

double raw_omega_selfcheck(double phi, double psi, double theta, double phidot, double psidot,
                           double thetadot)
{
    ld P[3][3], Q[3][3], F[3][3], dP[3][3], dQ[3][3], dF[3][3];
    ld T1[3][3], T2[3][3], Rot[3][3], Rd[3][3], Om[3][3];
    ld e2[3] = {0.0L, 1.0L, 0.0L}, e3[3] = {0.0L, 0.0L, 1.0L}, E2[3], E3[3], PQ[3][3], w[3];
    ld dev = 0.0L, dev2 = 0.0L;
    ld sp = sinl(psi), cp = cosl(psi), st = sinl(theta), ct = cosl(theta);
    ld fd = phidot, pd = psidot, td = thetadot;
    ld printed[3][3];
    int i, j;

    mat_P(theta, P);
    mat_Q(psi, Q);
    mat_Rphi(phi, F);
    mat_dP(theta, dP);
    mat_dQ(psi, dQ);
    mat_dRphi(phi, dF);
    rotation(phi, psi, theta, Rot);
    /* Rdot = thetadot P' Q F + psidot P Q' F + phidot P Q F' */
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            Rd[i][j] = 0.0L;
    mat_mul(dP, Q, T1);
    mat_mul(T1, F, T2);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            Rd[i][j] += td * T2[i][j];
    mat_mul(P, dQ, T1);
    mat_mul(T1, F, T2);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            Rd[i][j] += pd * T2[i][j];
    mat_mul(P, Q, T1);
    mat_mul(T1, dF, T2);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            Rd[i][j] += fd * T2[i][j];
    /* Omega = Rdot Rot^T */
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            ld s = 0.0L;
            int m;
            for (m = 0; m < 3; m++)
                s += Rd[i][m] * Rot[j][m];
            Om[i][j] = s;
        }
    /* omega = thetadot e1 + psidot P e3 + phidot P Q e2 */
    mat_mul(P, Q, PQ);
    mat_vec(P, e3, E2);
    mat_vec(PQ, e2, E3);
    for (i = 0; i < 3; i++)
        w[i] = pd * E2[i] + fd * E3[i];
    w[0] += td;
    /* Omega must be [w]_x: skew with axial vector w */
    {
        ld wx[3][3];
        wx[0][0] = 0;     wx[0][1] = -w[2]; wx[0][2] = w[1];
        wx[1][0] = w[2];  wx[1][1] = 0;     wx[1][2] = -w[0];
        wx[2][0] = -w[1]; wx[2][1] = w[0];  wx[2][2] = 0;
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++)
                if (fabsl(Om[i][j] - wx[i][j]) > dev)
                    dev = fabsl(Om[i][j] - wx[i][j]);
    }
    /* the thesis' printed tensor (2.3.43) */
    printed[0][0] = 0;
    printed[0][1] = -fd * cp * st - pd * ct;
    printed[0][2] = fd * cp * ct - pd * st;
    printed[1][0] = fd * cp * st + pd * ct;
    printed[1][1] = 0;
    printed[1][2] = -td + fd * sp;
    printed[2][0] = -fd * cp * ct + pd * st;
    printed[2][1] = td - fd * sp;
    printed[2][2] = 0;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            if (fabsl(Om[i][j] - printed[i][j]) > dev2)
                dev2 = fabsl(Om[i][j] - printed[i][j]);
    return (double)(dev > dev2 ? dev : dev2);
}

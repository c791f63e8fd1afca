/* fuzz_oscillator.c - libFuzzer harness: the reduced oscillator (3.3).  The
 * constants omega2, mu, nu come from the input (raw or from
 * wheelset_cubic_coeffs of a fuzzed model), with (psi, psidot) or (psi, p)
 * and (A, t); calls wheelset_energy, _kinetic, _potential, _momentum,
 * _hamiltonian, _hamilton_eqs, _lagrangian, _beta, _approx_psi and checks the
 * contract of wheelset.h (fuzz_common.h), plus: they read only omega2, mu
 * and nu (NaN in the other fields changes nothing). */
#include "fuzz_common.h"

typedef struct ctx {
    wheelset_cubic c;
    const wheelset_cubic *cp;
    double a, b; /* (psi, psidot), (psi, p) or (A, t) */
} ctx;

#define CX(c) ((const ctx *)(c))
#define OD(o) ((double *)(void *)(o))

static int f_energy(const void *c, unsigned char *o) { return wheelset_energy(CX(c)->cp, CX(c)->a, CX(c)->b, OD(o)); }
static int f_kinetic(const void *c, unsigned char *o) { return wheelset_kinetic(CX(c)->cp, CX(c)->a, CX(c)->b, OD(o)); }
static int f_potential(const void *c, unsigned char *o) { return wheelset_potential(CX(c)->cp, CX(c)->a, OD(o)); }
static int f_momentum(const void *c, unsigned char *o) { return wheelset_momentum(CX(c)->cp, CX(c)->a, CX(c)->b, OD(o)); }
static int f_hamiltonian(const void *c, unsigned char *o) { return wheelset_hamiltonian(CX(c)->cp, CX(c)->a, CX(c)->b, OD(o)); }
static int f_hamilton_eqs(const void *c, unsigned char *o) { return wheelset_hamilton_eqs(CX(c)->cp, CX(c)->a, CX(c)->b, OD(o)); }
static int f_lagrangian(const void *c, unsigned char *o) { return wheelset_lagrangian(CX(c)->cp, CX(c)->a, CX(c)->b, OD(o)); }
static int f_beta(const void *c, unsigned char *o) { return wheelset_beta(CX(c)->cp, CX(c)->a, OD(o)); }
static int f_approx(const void *c, unsigned char *o) { return wheelset_approx_psi(CX(c)->cp, CX(c)->a, CX(c)->b, OD(o)); }

static const struct fn {
    const char *name;
    fz_fn f;
    int nargs, nout, needs_omega2;
} fns[] = {
    { "wheelset_energy", f_energy, 2, 1, 0 },
    { "wheelset_kinetic", f_kinetic, 2, 1, 0 },
    { "wheelset_potential", f_potential, 1, 1, 0 },
    { "wheelset_momentum", f_momentum, 2, 1, 0 },
    { "wheelset_hamiltonian", f_hamiltonian, 2, 1, 0 },
    { "wheelset_hamilton_eqs", f_hamilton_eqs, 2, 2, 0 },
    { "wheelset_lagrangian", f_lagrangian, 2, 1, 0 },
    { "wheelset_beta", f_beta, 1, 1, 1 },
    { "wheelset_approx_psi", f_approx, 2, 1, 1 },
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r;
    ctx c, z;
    unsigned sel;
    size_t i;
    memset(&c, 0, sizeof c);
    r.p = data;
    r.n = size;
    sel = fz_byte(&r);
    memset(&c.c, 0, sizeof c.c);
    if (sel & 1u) {
        wheelset_model m;
        fz_model(&r, &m);
        if (wheelset_cubic_coeffs(&m, &c.c) != WHEELSET_OK)
            memset(&c.c, 0, sizeof c.c);
    } else {
        c.c.omega2 = fz_double(&r);
        c.c.mu = fz_double(&r);
        c.c.nu = fz_double(&r);
    }
    if (sel & 2u)
        c.c.mu = fz_double(&r);
    if (sel & 4u)
        c.c.nu = fz_double(&r);
    c.cp = (sel & 0x78u) == 0x78u ? NULL : &c.c;
    c.a = fz_double(&r);
    c.b = fz_double(&r);

    /* the same constants with every other field zero, and with NaN */
    z = c;
    if (c.cp) {
        wheelset_cubic *zc = &z.c;
        zc->a01 = zc->b10 = zc->a03 = zc->a21 = zc->b30 = zc->b12 = NAN;
        z.cp = zc;
    }

    for (i = 0; i < sizeof fns / sizeof fns[0]; i++) {
        const struct fn *e = &fns[i];
        unsigned char b1[FZ_OUT_MAX], b2[FZ_OUT_MAX];
        int rc, rc2;
        int finite = c.cp && isfinite(c.c.omega2) && isfinite(c.c.mu) && isfinite(c.c.nu)
                     && isfinite(c.a) && (e->nargs < 2 || isfinite(c.b));
        rc = fz_run(e->name, e->f, &c, e->nout, 0);
        if (!finite && rc != WHEELSET_EINVAL)
            fz_fail(e->name, "NULL or non-finite input not refused with EINVAL", rc);
        if (finite && rc != WHEELSET_OK && rc != WHEELSET_EDOMAIN)
            fz_fail(e->name, "documented errors are EINVAL and EDOMAIN only", rc);
        if (finite && e->needs_omega2 && !(c.c.omega2 > 0.0) && rc != WHEELSET_EDOMAIN)
            fz_fail(e->name, "omega2 <= 0 not refused with EDOMAIN", rc);
        memset(b1, FZ_SENTINEL, sizeof b1);
        memset(b2, FZ_SENTINEL, sizeof b2);
        rc = e->f(&c, b1);
        rc2 = e->f(&z, b2);
        if (rc != rc2 || memcmp(b1, b2, sizeof b1) != 0)
            fz_fail(e->name, "depends on fields other than omega2, mu, nu", rc2);
    }
    return 0;
}

/* fuzz_beyond.c - libFuzzer harness: the functions beyond the thesis.  A
 * model, a geometry, a state and an amplitude A (arbitrary, or a fraction
 * 0 .. 1.05 of the model's A_max, or A_max itself) from the input; calls
 * wheelset_invariant, _period, _wavelength, _period_sens, _wavelength_sens,
 * _max_amplitude,
 * _equivalent_conicity, _kinematic_conicity and checks the contract of
 * wheelset.h (fuzz_common.h) and the documented rules: EINVAL for NULL,
 * non-finite or non-physical input (the geometry functions exactly when
 * wheelset_model_from_geometry refuses), EDOMAIN for a psi outside the chart,
 * for |A| clearly above A_max and for V = 0; wheelset_period succeeds at
 * A_max; wheelset_max_amplitude fails with EINVAL, or EDOMAIN only for a
 * model far outside the documented box (no verifiable positive amplitude,
 * e.g. h > 1e20 where h^2 overflows). */
#include "fuzz_common.h"

typedef struct ctx {
    wheelset_model m;
    wheelset_geometry g;
    const wheelset_model *mp;
    const wheelset_geometry *gp;
    double psi, theta, A;
} ctx;

#define CX(c) ((const ctx *)(c))
#define OD(o) ((double *)(void *)(o))

static int f_invariant(const void *c, unsigned char *o) { return wheelset_invariant(CX(c)->mp, CX(c)->psi, CX(c)->theta, OD(o)); }
static int f_period(const void *c, unsigned char *o) { return wheelset_period(CX(c)->mp, CX(c)->A, OD(o)); }
static int f_wavelength(const void *c, unsigned char *o) { return wheelset_wavelength(CX(c)->gp, CX(c)->A, OD(o)); }
static int f_period_sens(const void *c, unsigned char *o) { return wheelset_period_sens(CX(c)->mp, CX(c)->A, OD(o), OD(o) + 1); }
static int f_wavelength_sens(const void *c, unsigned char *o) { return wheelset_wavelength_sens(CX(c)->gp, CX(c)->A, OD(o), OD(o) + 1); }
static int f_max_amplitude(const void *c, unsigned char *o) { return wheelset_max_amplitude(CX(c)->mp, OD(o)); }
static int f_eq(const void *c, unsigned char *o) { return wheelset_equivalent_conicity(CX(c)->gp, OD(o)); }
static int f_kin(const void *c, unsigned char *o) { return wheelset_kinematic_conicity(CX(c)->gp, CX(c)->A, OD(o)); }

static void need(int ok, const char *fn, const char *what, int rc)
{
    if (!ok)
        fz_fail(fn, what, rc);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r;
    ctx c;
    unsigned sel, amode;
    int rc, rc_amax, rc_geo, mvalid;
    double amax = 0.0;
    wheelset_model mg;
    memset(&c, 0, sizeof c);
    r.p = data;
    r.n = size;
    sel = fz_byte(&r);
    fz_geometry(&r, &c.g);
    rc_geo = wheelset_model_from_geometry(&c.g, &mg);
    if ((sel & 1u) && rc_geo == WHEELSET_OK)
        c.m = mg; /* the geometry's own model */
    else
        fz_model(&r, &c.m);
    c.mp = (sel & 6u) == 6u ? NULL : &c.m;
    c.gp = (sel & 24u) == 24u ? NULL : &c.g;
    if (!c.gp)
        rc_geo = WHEELSET_EINVAL;
    mvalid = c.mp && fz_model_valid(&c.m);
    fz_state(&r, &c.m, &c.psi, &c.theta);

    if (getenv("FZ_VERBOSE"))
        fprintf(stderr, "model (%.17g, %.17g, %.17g, %.17g)%s, geometry (%.17g, %.17g, %.17g, %.17g, %.17g)\n",
                c.m.h, c.m.k, c.m.l, c.m.V, c.mp ? "" : " (NULL)", c.g.R, c.g.alpha, c.g.r, c.g.d, c.g.v);
    {
        /* one call only: up to ~1 ms (FINDINGS.md F7, fixed) */
        unsigned char out[FZ_OUT_MAX];
        rc_amax = fz_run_out("wheelset_max_amplitude", f_max_amplitude, &c, 1, 0, 0, out);
        if (rc_amax == WHEELSET_OK)
            memcpy(&amax, out, sizeof amax);
    }
    need(rc_amax == WHEELSET_OK || rc_amax == WHEELSET_EINVAL || rc_amax == WHEELSET_EDOMAIN,
         "wheelset_max_amplitude", "documented to fail with EINVAL or EDOMAIN", rc_amax);
    if (rc_amax == WHEELSET_EDOMAIN) { /* never inside the box of wheelset_period */
        double kl = c.m.k - 1.0 + c.m.l;
        need(!(c.m.h >= 1e-8 && c.m.h <= 1e3 && c.m.l >= 0.0 && c.m.l <= 1.0 - 1e-15
               && kl >= 1e-15 && kl <= 1e6),
             "wheelset_max_amplitude", "EDOMAIN for a model inside the documented box", rc_amax);
    }
    need(mvalid == (rc_amax != WHEELSET_EINVAL), "wheelset_max_amplitude",
         "EINVAL exactly for a NULL or non-physical model", rc_amax);
    if (rc_amax == WHEELSET_OK) {
        need(amax > 0.0 && amax < FZ_PI_2, "wheelset_max_amplitude", "A_max outside (0, pi/2)", rc_amax);
    }
    amode = fz_byte(&r) & 3u;
    if (amode == 0u || rc_amax != WHEELSET_OK)
        c.A = fz_double(&r);
    else if (amode == 1u)
        c.A = 1.05 * fz_frac(&r) * amax * ((sel & 32u) ? -1.0 : 1.0);
    else if (amode == 2u)
        c.A = (sel & 32u) ? -amax : amax;
    else
        c.A = nextafter(amax, HUGE_VAL) * (1.0 + 1e-9 * fz_frac(&r));

    rc = fz_run("wheelset_invariant", f_invariant, &c, 1, 0);
    if (!mvalid || !isfinite(c.psi) || !isfinite(c.theta))
        need(rc == WHEELSET_EINVAL, "wheelset_invariant", "invalid input not refused with EINVAL", rc);
    else {
        need(rc == WHEELSET_OK || rc == WHEELSET_EDOMAIN, "wheelset_invariant",
             "documented errors are EINVAL and EDOMAIN", rc);
        if (fz_psi_outside(&c.m, c.psi))
            need(rc == WHEELSET_EDOMAIN, "wheelset_invariant", "psi outside the domain accepted", rc);
    }

    rc = fz_run("wheelset_period", f_period, &c, 1, 0);
    if (!mvalid || !isfinite(c.A)) {
        need(rc == WHEELSET_EINVAL, "wheelset_period", "invalid input not refused with EINVAL", rc);
    } else {
        need(rc == WHEELSET_OK || rc == WHEELSET_EDOMAIN || rc == WHEELSET_ENOCONV, "wheelset_period",
             "documented errors are EINVAL, EDOMAIN, ENOCONV", rc);
        if (c.m.V == 0.0)
            need(rc == WHEELSET_EDOMAIN, "wheelset_period", "V = 0 not refused with EDOMAIN", rc);
        if (rc_amax == WHEELSET_OK && fabs(c.A) > amax * (1.0 + 1e-12))
            need(rc == WHEELSET_EDOMAIN, "wheelset_period", "|A| > A_max accepted", rc);
        /* documented: succeeds at A_max (for a moderate V: T does not overflow) */
        if (rc_amax == WHEELSET_OK && fabs(c.A) == amax && fabs(c.m.V) >= 1e-6 && fabs(c.m.V) <= 1e6
            && rc != WHEELSET_OK) {
            fprintf(stderr, "model (%.17g, %.17g, %.17g, %.17g), A_max %.17g\n", c.m.h, c.m.k,
                    c.m.l, c.m.V, amax);
            fz_fail("wheelset_period", "fails at A = A_max", rc);
        }
    }

    {
        /* the sensitivities: the same code as the period (T bit-identical),
         * as the wavelength for the geometry (lambda bit-identical) */
        unsigned char a[FZ_OUT_MAX], b[FZ_OUT_MAX];
        int rs = fz_run_out("wheelset_period_sens", f_period_sens, &c, 6, 0, 1, a);
        int rp = f_period(&c, b);
        /* documented differences: a partial overflows (EDOMAIN) or the
         * partials' sums do not settle (ENOCONV) where T is fine */
        int same = rs == rp || (rp == WHEELSET_OK && (rs == WHEELSET_EDOMAIN || rs == WHEELSET_ENOCONV));
        if (!same)
            fprintf(stderr, "model (%.17g, %.17g, %.17g, %.17g), A %.17g: period %d\n", c.m.h,
                    c.m.k, c.m.l, c.m.V, c.A, rp); /* mp may be NULL */
        need(same, "wheelset_period_sens", "code differs from wheelset_period", rs);
        if (rs == WHEELSET_OK && rp == WHEELSET_OK && memcmp(a, b, sizeof(double)) != 0)
            fz_fail("wheelset_period_sens", "T differs from wheelset_period", rs);
        rs = fz_run_out("wheelset_wavelength_sens", f_wavelength_sens, &c, 7, 0, 1, a);
        rp = f_wavelength(&c, b);
        same = rs == rp || (rp == WHEELSET_OK && (rs == WHEELSET_EDOMAIN || rs == WHEELSET_ENOCONV));
        need(same, "wheelset_wavelength_sens", "code differs from wheelset_wavelength", rs);
        if (rs == WHEELSET_OK && rp == WHEELSET_OK
            && (memcmp(a, b, sizeof(double)) != 0 || OD(a)[6] != 0.0))
            fz_fail("wheelset_wavelength_sens", "lambda differs or dlambda/dv != 0", rs);
    }

    rc = fz_run("wheelset_wavelength", f_wavelength, &c, 1, 0);
    need((rc == WHEELSET_EINVAL) == (rc_geo != WHEELSET_OK || !isfinite(c.A)), "wheelset_wavelength",
         "EINVAL differs from wheelset_model_from_geometry / finite A", rc);
    need(rc == WHEELSET_OK || rc == WHEELSET_EINVAL || rc == WHEELSET_EDOMAIN || rc == WHEELSET_ENOCONV,
         "wheelset_wavelength", "undocumented code", rc);
    rc = fz_run("wheelset_kinematic_conicity", f_kin, &c, 1, 0);
    need((rc == WHEELSET_EINVAL) == (rc_geo != WHEELSET_OK || !isfinite(c.A)),
         "wheelset_kinematic_conicity", "EINVAL differs from wheelset_model_from_geometry / finite A", rc);
    need(rc == WHEELSET_OK || rc == WHEELSET_EINVAL || rc == WHEELSET_EDOMAIN || rc == WHEELSET_ENOCONV,
         "wheelset_kinematic_conicity", "undocumented code", rc);
    rc = fz_run("wheelset_equivalent_conicity", f_eq, &c, 1, 0);
    need((rc == WHEELSET_EINVAL) == (rc_geo != WHEELSET_OK), "wheelset_equivalent_conicity",
         "EINVAL differs from wheelset_model_from_geometry", rc);
    need(rc == WHEELSET_OK || rc == WHEELSET_EINVAL || rc == WHEELSET_EDOMAIN,
         "wheelset_equivalent_conicity", "undocumented code", rc);
    return 0;
}

/* fuzz_model.c - libFuzzer harness: a geometry and a model from the input;
 * calls every function of a geometry or a model alone
 * (wheelset_model_from_geometry, wheelset_model_check, wheelset_omega,
 * wheelset_omega_klingel, wheelset_omega_lorant, wheelset_cubic_coeffs,
 * wheelset_saddles) and checks the contract of wheelset.h (fuzz_common.h). */
#include "fuzz_common.h"

typedef struct ctx {
    wheelset_geometry g;
    wheelset_model m;
    const wheelset_geometry *gp;
    const wheelset_model *mp;
} ctx;

#define CX(c) ((const ctx *)(c))
#define OD(o) ((double *)(void *)(o))

static int f_from_geometry(const void *c, unsigned char *o) { return wheelset_model_from_geometry(CX(c)->gp, (wheelset_model *)(void *)o); }
static int f_klingel(const void *c, unsigned char *o) { return wheelset_omega_klingel(CX(c)->gp, OD(o)); }
static int f_lorant(const void *c, unsigned char *o) { return wheelset_omega_lorant(CX(c)->gp, OD(o)); }
static int f_omega(const void *c, unsigned char *o) { return wheelset_omega(CX(c)->mp, OD(o)); }
static int f_cubic(const void *c, unsigned char *o) { return wheelset_cubic_coeffs(CX(c)->mp, (wheelset_cubic *)(void *)o); }
static int f_saddles(const void *c, unsigned char *o) { return wheelset_saddles(CX(c)->mp, OD(o), (int *)(void *)(o + 2 * sizeof(double))); }

static void model_classes(const char *fn, int rc, const ctx *c)
{
    int valid = c->mp && fz_model_valid(&c->m);
    if (!valid && rc != WHEELSET_EINVAL)
        fz_fail(fn, "a NULL, non-finite or non-physical model not refused with EINVAL", rc);
    if (valid && rc == WHEELSET_EINVAL)
        fz_fail(fn, "EINVAL for a physical model", rc);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r;
    ctx c;
    unsigned sel;
    int rc, rc_geo, rc_chk;
    memset(&c, 0, sizeof c);
    r.p = data;
    r.n = size;
    fz_geometry(&r, &c.g);
    sel = fz_byte(&r);
    c.gp = (sel & 15u) == 15u ? NULL : &c.g;
    if ((sel & 16u) || wheelset_model_from_geometry(&c.g, &c.m) != WHEELSET_OK)
        fz_model(&r, &c.m);
    c.mp = (sel & 0xF0u) == 0xF0u ? NULL : &c.m;
    if (getenv("FZ_VERBOSE"))
        fprintf(stderr, "geometry (%.17g, %.17g, %.17g, %.17g, %.17g)%s, model (%.17g, %.17g, %.17g, %.17g)%s\n",
                c.g.R, c.g.alpha, c.g.r, c.g.d, c.g.v, c.gp ? "" : " (NULL)", c.m.h, c.m.k, c.m.l,
                c.m.V, c.mp ? "" : " (NULL)");

    /* geometry functions: one verdict on the geometry for all three */
    rc_geo = fz_run("wheelset_model_from_geometry", f_from_geometry, &c, 4, 0);
    if (rc_geo == WHEELSET_OK) {
        wheelset_model mm;
        if (wheelset_model_from_geometry(c.gp, &mm) != WHEELSET_OK || wheelset_model_check(&mm) != WHEELSET_OK)
            fz_fail("wheelset_model_from_geometry", "OK with a model that fails wheelset_model_check", rc_geo);
    } else if (rc_geo != WHEELSET_EINVAL) {
        fz_fail("wheelset_model_from_geometry", "documented to fail with EINVAL only", rc_geo);
    }
    if (c.gp && (!isfinite(c.g.R) || !isfinite(c.g.alpha) || !isfinite(c.g.r) || !isfinite(c.g.d)
                 || !isfinite(c.g.v) || !(c.g.R > 0.0) || !(c.g.alpha > 0.0)
                 || !(c.g.alpha < FZ_PI_2) || !(c.g.r >= 0.0) || !(c.g.d > 0.0))
        && rc_geo != WHEELSET_EINVAL)
        fz_fail("wheelset_model_from_geometry", "a non-physical geometry accepted", rc_geo);

    rc = fz_run("wheelset_omega_klingel", f_klingel, &c, 1, 0);
    if ((rc_geo == WHEELSET_EINVAL) != (rc == WHEELSET_EINVAL))
        fz_fail("wheelset_omega_klingel", "EINVAL differs from wheelset_model_from_geometry", rc);
    rc = fz_run("wheelset_omega_lorant", f_lorant, &c, 1, 0);
    if ((rc_geo == WHEELSET_EINVAL) != (rc == WHEELSET_EINVAL))
        fz_fail("wheelset_omega_lorant", "EINVAL differs from wheelset_model_from_geometry", rc);

    rc_chk = wheelset_model_check(c.mp);
    if (rc_chk != WHEELSET_OK && rc_chk != WHEELSET_EINVAL)
        fz_fail("wheelset_model_check", "undocumented return code", rc_chk);
    if ((rc_chk == WHEELSET_OK) != (c.mp && fz_model_valid(&c.m)))
        fz_fail("wheelset_model_check", "verdict differs from the documented conditions", rc_chk);

    rc = fz_run("wheelset_omega", f_omega, &c, 1, 0);
    model_classes("wheelset_omega", rc, &c);
    rc = fz_run("wheelset_cubic_coeffs", f_cubic, &c, 9, 0);
    model_classes("wheelset_cubic_coeffs", rc, &c);

    {
        unsigned char buf[FZ_OUT_MAX];
        int count;
        double ps[2];
        rc = fz_run("wheelset_saddles", f_saddles, &c, 0, 0);
        model_classes("wheelset_saddles", rc, &c);
        if (rc == WHEELSET_OK) {
            memset(buf, FZ_SENTINEL, sizeof buf);
            (void)f_saddles(&c, buf);
            memcpy(ps, buf, sizeof ps);
            memcpy(&count, buf + sizeof ps, sizeof count);
            if (count == 0) {
                if (!fz_is_sentinel(buf, sizeof ps))
                    fz_fail("wheelset_saddles", "count 0 but psi written", rc);
            } else if (count == 2) {
                if (!isfinite(ps[0]) || !isfinite(ps[1]) || ps[0] != -ps[1] || !(ps[1] > 0.0)
                    || !(ps[1] < FZ_PI_2 || (FZ_KNOWN(F1) && ps[1] == FZ_PI_2))) {
                    fprintf(stderr, "model (h, k, l, V) = (%.17g, %.17g, %.17g, %.17g): psi = (%.17g, %.17g)\n",
                            c.m.h, c.m.k, c.m.l, c.m.V, ps[0], ps[1]);
                    fz_fail("wheelset_saddles", "count 2 but psi not (-psi_s, psi_s), 0 < psi_s < pi/2", rc);
                }
            } else {
                fz_fail("wheelset_saddles", "count neither 0 nor 2", rc);
            }
        }
    }
    return 0;
}

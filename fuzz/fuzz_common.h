/* fuzz_common.h - shared by the libFuzzer harnesses in fuzz/.
 *
 * Decoding: a harness reads its input as a stream of small records.  Every
 * double is one mode byte followed by its payload:
 *   mode & 7 == 0, 1: raw IEEE bits (8 bytes, little-endian): NaN payloads,
 *                     infinities, subnormals, anything;
 *   mode & 7 == 2:    one of the special values below (1 byte index);
 *   mode & 7 == 3:    a special value moved by -64..63 ulps (2 bytes);
 *   otherwise:        a signed 16-bit fixed-point number / 4096 in [-8, 8).
 * A model, a geometry or a state is either decoded field by field that way
 * or (the "physical" modes) built inside the physical region, optionally
 * with one field replaced by an arbitrary double, so that the fuzzer
 * spends most of its time on inputs the library must accept.  Past the end
 * of the input every byte reads as 0.
 *
 * Contract checks (abort() with a message on violation, so that libFuzzer
 * and the replay driver report it):
 *   - the code is WHEELSET_OK or one of the codes the header documents for
 *     that function (its "Error codes:" line; +1 for the wheelset_rhs
 *     functions): every direct call of a public function in a harness goes
 *     through tests/doc_codes.h (WS_DOC_WRAP), and fz_check checks the code
 *     again by the function's name;
 *   - on failure the output buffer still holds the sentinel byte for byte;
 *   - on success the output doubles are finite;
 *   - every call is repeated and must give the same code and the same bits
 *     (catches reads of uninitialised memory and hidden state).
 * The harnesses add the input-class rules of the header (EINVAL for a NULL,
 * non-finite or non-physical input, EDOMAIN for |psi| >= pi/2 and for
 * |h tan psi| clearly >= 1).
 */
#ifndef WHEELSET_FUZZ_COMMON_H
#define WHEELSET_FUZZ_COMMON_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "wheelset.h"

/* every direct call of a public function below and in the harnesses is
 * checked against the header's "Error codes:" lists (abort() otherwise) */
#define WS_DOC_WRAP
#include "doc_codes.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct fz_reader {
    const uint8_t *p;
    size_t n;
} fz_reader;

static inline unsigned fz_byte(fz_reader *r)
{
    if (r->n == 0)
        return 0u;
    r->n--;
    return *r->p++;
}

static inline unsigned fz_u16(fz_reader *r)
{
    unsigned lo = fz_byte(r);
    return lo | (fz_byte(r) << 8);
}

/* A fraction in [0, 1] from 2 bytes. */
static inline double fz_frac(fz_reader *r)
{
    return (double)fz_u16(r) / 65535.0;
}

static const double fz_specials[] = {
    0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1.5707963267948966, -1.5707963267948966,
    3.141592653589793, DBL_MAX, -DBL_MAX, DBL_MIN, -DBL_MIN, 4.9406564584124654e-324,
    -4.9406564584124654e-324, HUGE_VAL, -HUGE_VAL, 0.0 /* NaN, set below */, 1e-300, 1e300,
    1e154, -1e154, 1e-154, DBL_EPSILON, 0.1, -0.1, 1.36, 0.46, 0.024994793618920156, 0.3,
    0.75, 30.0, 1e-8, 1e8, 1.1071487177940906, -1.1071487177940906, 0.9, 0.999999, 1e16,
    -1e16, 7.0, 0.25
};
#define FZ_NSPECIAL (sizeof fz_specials / sizeof fz_specials[0])

static inline double fz_special(unsigned i)
{
    i %= (unsigned)FZ_NSPECIAL;
    if (i == 17u)
        return NAN;
    return fz_specials[i];
}

static inline double fz_double(fz_reader *r)
{
    unsigned mode = fz_byte(r) & 7u;
    if (mode <= 1u) {
        uint64_t bits = 0;
        double x;
        int i;
        for (i = 0; i < 8; i++)
            bits |= (uint64_t)fz_byte(r) << (8 * i);
        memcpy(&x, &bits, sizeof x);
        return x;
    }
    if (mode == 2u)
        return fz_special(fz_byte(r));
    if (mode == 3u) {
        double x = fz_special(fz_byte(r));
        int steps = (int)(fz_byte(r) & 127u) - 64, i;
        for (i = 0; i < steps; i++)
            x = nextafter(x, HUGE_VAL);
        for (i = 0; i > steps; i--)
            x = nextafter(x, -HUGE_VAL);
        return x;
    }
    return ((double)fz_u16(r) - 32768.0) / 4096.0;
}

/* A model: raw fields, or physical (h in (0, 3], l in [0, 1), k - 1 + l in
 * (0, 20], V in [-50, 50]) with maybe one field replaced. */
static inline void fz_model(fz_reader *r, wheelset_model *m)
{
    unsigned mode = fz_byte(r);
    if ((mode & 3u) == 0u) {
        m->h = fz_double(r);
        m->k = fz_double(r);
        m->l = fz_double(r);
        m->V = fz_double(r);
        return;
    }
    m->h = 1e-4 + 3.0 * fz_frac(r);
    m->l = 0.9999 * fz_frac(r);
    m->k = 1.0 - m->l + 1e-9 + 20.0 * fz_frac(r) * fz_frac(r);
    m->V = 100.0 * (fz_frac(r) - 0.5);
    if ((mode & 3u) == 3u) {
        double *f = (double *)(void *)m;
        f[(mode >> 2) & 3u] = fz_double(r);
    }
}

/* A geometry: raw, or near the real wheelset, with maybe one field replaced. */
static inline void fz_geometry(fz_reader *r, wheelset_geometry *g)
{
    unsigned mode = fz_byte(r);
    if ((mode & 3u) == 0u) {
        g->R = fz_double(r);
        g->alpha = fz_double(r);
        g->r = fz_double(r);
        g->d = fz_double(r);
        g->v = fz_double(r);
        return;
    }
    g->R = 0.05 + 2.0 * fz_frac(r);
    g->alpha = 1e-4 + 1.5 * fz_frac(r);
    g->r = 0.8 * fz_frac(r);
    g->d = 0.1 + 2.0 * fz_frac(r);
    g->v = 200.0 * (fz_frac(r) - 0.5);
    if ((mode & 3u) == 3u) {
        double *f = (double *)(void *)g;
        f[((mode >> 2) & 7u) % 5u] = fz_double(r);
    }
}

/* A state (psi, theta) for model m: arbitrary doubles, or psi as a fraction
 * (-1.1 .. 1.1) of the tangency limit atan(1/h) and theta in [-2, 2]. */
static inline void fz_state(fz_reader *r, const wheelset_model *m, double *psi, double *theta)
{
    unsigned mode = fz_byte(r);
    if ((mode & 1u) == 0u || !(m->h > 0.0) || !(m->h < 1e300)) {
        *psi = fz_double(r);
        *theta = fz_double(r);
        return;
    }
    *psi = (2.2 * fz_frac(r) - 1.1) * atan(1.0 / m->h);
    *theta = (mode & 2u) ? fz_double(r) : 4.0 * fz_frac(r) - 2.0;
}

/* ------------------------------------------------------------ checking */

#define FZ_OUT_MAX 256
#define FZ_SENTINEL 0xA5

static inline void fz_fail(const char *fn, const char *what, int rc)
{
    fprintf(stderr, "CONTRACT VIOLATION: %s: %s (rc = %d, %s)\n", fn, what, rc,
            wheelset_strerror(rc));
    abort();
}

/* rc is a code of the library at all (any function) */
static inline int fz_documented(int rc)
{
    return rc == WHEELSET_OK || rc == WHEELSET_EINVAL || rc == WHEELSET_EDOMAIN
           || rc == WHEELSET_ESINGULAR || rc == WHEELSET_ESTEP || rc == WHEELSET_EMAXSTEPS
           || rc == WHEELSET_ECALLBACK || rc == WHEELSET_ENOCONV;
}

/* rc is WHEELSET_OK or in the documented list of the public function fn
 * (exact name; an unknown name fails) */
static inline int fz_documented_for(const char *fn, int rc)
{
    return ws_doc_allows_name(fn, rc);
}

static inline int fz_is_sentinel(const unsigned char *buf, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (buf[i] != FZ_SENTINEL)
            return 0;
    return 1;
}

/* The common checks on one call: buf (FZ_OUT_MAX bytes, filled with the
 * sentinel before the call) and the code; ndoubles leading doubles must be
 * finite on success; rhs = 1 for the wheelset_rhs convention. */
static inline void fz_check(const char *fn, int rc, const unsigned char *buf, int ndoubles, int rhs)
{
    int k;
    (void)rhs; /* +1 is in the lists of the wheelset_rhs functions only */
    if (!fz_documented_for(fn, rc))
        fz_fail(fn, "a return code its documentation does not list", rc);
    if (rc != 0) {
        if (!fz_is_sentinel(buf, FZ_OUT_MAX))
            fz_fail(fn, "output written on failure", rc);
        return;
    }
    for (k = 0; k < ndoubles; k++) {
        double x;
        memcpy(&x, buf + (size_t)k * sizeof(double), sizeof x);
        if (!isfinite(x)) {
            fprintf(stderr, "output[%d] = %g\n", k, x);
            fz_fail(fn, "OK with a non-finite output", rc);
        }
    }
}

/* A uniform call: the harness wraps each public function in an fz_call
 * closure-free form, runs it twice and compares. */
typedef int (*fz_fn)(const void *ctx, unsigned char *out);

/* fz_run_out: as fz_run, and copies the output buffer to out (FZ_OUT_MAX
 * bytes, may be NULL); repeat = 0 skips the determinism check (for calls
 * too slow to make twice). */
static inline int fz_run_out(const char *fn, fz_fn f, const void *ctx, int ndoubles, int rhs,
                             int repeat, unsigned char *out)
{
    unsigned char a[FZ_OUT_MAX], b[FZ_OUT_MAX];
    int rc, rc2;
    clock_t c0 = clock();
    memset(a, FZ_SENTINEL, sizeof a);
    memset(b, FZ_SENTINEL, sizeof b);
    rc = f(ctx, a);
    if (getenv("FZ_VERBOSE"))
        fprintf(stderr, "%s: rc %d, %.3f ms\n", fn, rc, 1e3 * (double)(clock() - c0) / CLOCKS_PER_SEC);
    fz_check(fn, rc, a, ndoubles, rhs);
    if (repeat) {
        rc2 = f(ctx, b);
        if (rc2 != rc || memcmp(a, b, sizeof a) != 0)
            fz_fail(fn, "a repeated call gave another result", rc2);
    }
    if (out)
        memcpy(out, a, sizeof a);
    return rc;
}

static inline int fz_run(const char *fn, fz_fn f, const void *ctx, int ndoubles, int rhs)
{
    return fz_run_out(fn, f, ctx, ndoubles, rhs, 1, NULL);
}

/* The sign of k - 1 + l of the doubles k, l, exactly (the library's model
 * check decides it exactly too; the naive k - 1.0 + l rounds 0.1 - 1 + 0.9,
 * whose exact value is 2.8e-17, to 0).  Knuth's two-sum: k + l = s + e
 * exactly; t = s - 1 is exact for s in [0.5, 2] (Sterbenz), where t is a
 * multiple of ulp(s) > 2|e|, so t != 0 decides, else e does; outside, |t| >=
 * 0.5 dwarfs e. */
static inline int fz_kl_positive(double k, double l)
{
    double s = k + l, bb = s - k, e = (k - (s - bb)) + (l - bb), t = s - 1.0;
    return t > 0.0 || (t == 0.0 && e > 0.0);
}

static inline int fz_model_valid(const wheelset_model *m)
{
    return isfinite(m->h) && isfinite(m->k) && isfinite(m->l) && isfinite(m->V) && m->h > 0.0
           && 1.0 - m->l > 0.0 && fz_kl_positive(m->k, m->l);
}

#define FZ_PI_2 1.5707963267948966

/* Open findings (tests/reliability/FINDINGS.md) that the harnesses tolerate
 * until src/ is fixed, so that a bounded run keeps looking for new ones;
 * -DFZ_STRICT turns every tolerance off. */
#define FZ_KNOWN(id) FZ_KNOWN_##id
/* none open: F1-F3 fixed in 6651c3c, F4-F6 in 18b70df; an open one reads
 *   #ifdef FZ_STRICT
 *   #define FZ_KNOWN_F7 0
 *   #else
 *   #define FZ_KNOWN_F7 1 (what is tolerated)
 *   #endif */
#define FZ_KNOWN_F1 0
#define FZ_KNOWN_F4 0
#define FZ_KNOWN_F5 0
#define FZ_KNOWN_F6 0

/* 1 when (model valid and) |h tan psi| is clearly >= 1 or |psi| >= pi/2. */
static inline int fz_psi_outside(const wheelset_model *m, double psi)
{
    if (!(fabs(psi) < FZ_PI_2))
        return 1;
    return fabs(m->h * tan(psi)) > 1.0 + 1e-9;
}

#endif

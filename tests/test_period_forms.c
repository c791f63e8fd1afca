/* test_period_forms.c - 1 - cos theta at orbit points next to the tangency
 * limit and the saddle (src/period_orbit.c, ws_orbit_point: where the
 * closed form's bracket cancels, the sums of positive terms in P of
 * ws_orbit_F_tangency and ws_orbit_F_turning, else the double-double
 * bracket or the integral in log P), against the first integral at 100 and
 * 160 digits (tests/reference/orbit_F_ref.h, gen_orbit_F_ref.py: none of
 * the library's code).
 *
 * At every point, the orbit point's 1 - cos theta (nd.F, whichever way it
 * is formed) and each of the two forms, where it applies (returns 1),
 * within 8 ulp plus what the orbit's own rounded P(A)^2 and n(cos A) carry
 * (input_rounding): the forms are sums of positive terms of a few ulp each
 * and a Gauss-Legendre sum whose rule (ws_gl_for_rho) must be exact to
 * below that.  Each form must apply at more than half the points of its
 * family.
 */
/* Calls the library's internal functions (src/period_impl.h), which the
 * amalgamation makes static: tests/packaging/amalgamation.sh skips it. */
#define WS_WHITE_BOX 1

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "../src/internal.h"
#include "../src/ddouble.h"
#include "../src/dual.h"
#include "../src/period_impl.h"
#include "reference/orbit_F_ref.h"

#define NREF (sizeof orbit_F_refs / sizeof orbit_F_refs[0])

/* Tolerance, for the forms and for the orbit point alike: 8 ulp plus
 * input_rounding.  (The margins' bounds allow 32 ulp, WS_BETA_COND, for the
 * closed form where its terms cancel by up to 32; on these points every
 * way the orbit point forms it is within 8.) */
#define TOL (8.0 * DBL_EPSILON)

typedef struct form_count {
    long n, over, applied[2];
    double worst, worst_form[2];
} form_count;

/* The inputs of the forms at the point (psi, x) of the orbit, as
 * ws_orbit_point forms them: W, P, P - P(A), q. */
static void form_inputs(const ws_orbit *o, double psi, double x, double *W, double *P, double *dPp,
                        double *q)
{
    double cp = cos(psi), sp = sin(psi), sig = sin(2.0 * x) * (o->sA * cp + o->cA * sp);
    *P = sqrt(o->P2A + o->B * sig);
    *W = *P / cp;
    *dPp = o->B * sig / (*P + o->PA);
    *q = o->h * *dPp / (o->h2 + *P * o->PA);
}

/* The relative error that the orbit's own rounded values carry into
 * 1 - cos theta (it is proportional to P(A) and, next to the turning point,
 * to n(cos A)): ws_orbit_setup forms P(A)^2 = cos^2 A - h^2 sin^2 A in
 * double unless the orbit is tangent (o->tangent: double-double), with
 * an error of ~1 ulp of its terms, and n(cos A) in double unless it is
 * below 1e-3 of its terms (WS_N_DD), likewise; 2 ulp of each cancellation
 * factor. */
static double input_rounding(const ws_orbit *o)
{
    double tn = ws_orbit_n_terms(o), t = 0.0;
    if (!o->tangent)
        t += 2.0 * DBL_EPSILON * (o->cA * o->cA + o->h2 * o->sA2) / o->P2A;
    if (o->nA > WS_N_DD * tn)
        t += 2.0 * DBL_EPSILON * tn / o->nA;
    return t;
}

static void test_orbit_F(void **state)
{
    size_t i;
    long bad = 0;
    form_count c[2] = { { 0, 0, { 0, 0 }, 0.0, { 0.0, 0.0 } }, { 0, 0, { 0, 0 }, 0.0, { 0.0, 0.0 } } };
    (void)state;
    for (i = 0; i < NREF; i++) {
        const struct orbit_F_ref *r = &orbit_F_refs[i];
        form_count *fc = &c[r->tangency];
        wheelset_model m;
        ws_orbit o;
        ws_orbit_dd dd;
        ws_node nd;
        double g, err, W, P, dPp, q, F[2], tin;
        int rc, f, ok[2];
        m.h = r->h;
        m.k = r->k;
        m.l = r->l;
        m.V = 1.0;
        rc = ws_orbit_setup(&m, r->A, &o, &dd);
        if (rc == WHEELSET_OK)
            rc = ws_orbit_point(&o, r->psi, r->x, &g, NULL, &nd);
        if (rc != WHEELSET_OK) {
            if (bad++ < 5)
                printf("rc %d at (%.17g, %.17g, %.17g) A = %.17g x = %.17g\n", rc, r->h, r->k, r->l,
                       r->A, r->x);
            continue;
        }
        fc->n++;
        err = fabs(nd.F - r->F) / r->F;
        if (err > fc->worst)
            fc->worst = err;
        tin = input_rounding(&o);
        if (err > TOL + tin && bad++ < 5)
            printf("orbit point: F %.17g, reference %.17g (rel %.2e) at (%.17g, %.17g, %.17g) A = %.17g "
                   "x = %.17g\n",
                   nd.F, r->F, err, r->h, r->k, r->l, r->A, r->x);
        if (err > TOL)
            fc->over++;
        /* each form where it applies, whichever the point uses */
        form_inputs(&o, r->psi, r->x, &W, &P, &dPp, &q);
        ok[0] = ws_orbit_F_tangency(&o, W, P, dPp, q, &F[0]);
        ok[1] = ws_orbit_F_turning(&o, W, P, dPp, &F[1]);
        for (f = 0; f < 2; f++) {
            if (!ok[f])
                continue;
            fc->applied[f]++;
            err = fabs(F[f] - r->F) / r->F;
            if (err > fc->worst_form[f])
                fc->worst_form[f] = err;
            if (err > TOL + tin && bad++ < 5)
                printf("%s form: F %.17g, reference %.17g (rel %.2e) at (%.17g, %.17g, %.17g) A = %.17g "
                       "x = %.17g\n",
                       f == 0 ? "tangency" : "turning-point", F[f], r->F, err, r->h, r->k, r->l, r->A, r->x);
        }
    }
    for (i = 0; i < 2; i++)
        printf("%s: %ld points; orbit point max rel err %.2e (%ld above 8 ulp); tangency form at %ld, "
               "max %.2e; turning-point form at %ld, max %.2e\n",
               i ? "saddle on the tangency limit" : "saddle at small h", c[i].n, c[i].worst, c[i].over,
               c[i].applied[0], c[i].worst_form[0], c[i].applied[1], c[i].worst_form[1]);
    printf("%ld failures (tolerance 8 ulp and the orbit's own rounding)\n", bad);
    assert_int_equal(bad, 0);
    /* not vacuous: each form is exercised on its family */
    assert_true(c[1].applied[0] > c[1].n / 2);
    assert_true(c[0].applied[1] > c[0].n / 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_orbit_F),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

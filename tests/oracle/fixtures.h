/* fixtures.h - test-only parameter sets and state grids shared by the oracle
 * comparisons test_contact.c and test_fields.c (header only: every test file
 * is its own program, and the Makefile links every oracle .c into each).
 *
 *   pset, sets[NSETS]       four models with the box of states to check;
 *   (the thesis sets and the real wheelset come from wheelset_fixtures.h:
 *   thesis_model, standard_geometry; include after <cmocka.h>)
 *   init_sets_with(f)       fills sets[]; f is called to fill sets[2].m when
 *                           wheelset_model_from_geometry fails for it;
 *   make_states             the grid of states of a set.
 */
#ifndef WHEELSET_TEST_ORACLE_FIXTURES_H
#define WHEELSET_TEST_ORACLE_FIXTURES_H

#include <math.h>

#include "wheelset.h"
#include "wheelset_fixtures.h"

/* ------------------------------------------------------------ parameter sets */

enum { NSETS = 4, MAXSTATES = 32 };

typedef struct pset {
    const char *name;
    wheelset_model m;
    double psi_max, theta_max; /* the grid of states: inside the physical region */
} pset;

static pset sets[NSETS];

/* what to put into the real wheelset's model g -> m when
 * wheelset_model_from_geometry refuses g */
typedef void (*pset_geometry_fallback)(const wheelset_geometry *g, wheelset_model *m);

static inline void init_sets_with(pset_geometry_fallback on_failure)
{
    wheelset_geometry g = standard_geometry(); /* conicity 1:40 */

    sets[0].name = "figure set (0.5, 1.36, 0.1, 1)";
    sets[0].m = thesis_model(0.1);
    sets[0].psi_max = 0.4;
    sets[0].theta_max = 0.15;

    sets[1].name = "(0.5, 1.36, 0.2, 1)";
    sets[1].m = thesis_model(0.2);
    sets[1].psi_max = 0.4;
    sets[1].theta_max = 0.15;

    sets[2].name = "real wheelset 1:40";
    if (wheelset_model_from_geometry(&g, &sets[2].m) != WHEELSET_OK)
        on_failure(&g, &sets[2].m);
    sets[2].psi_max = 0.05;
    sets[2].theta_max = 0.5 * sets[2].m.h * (1.0 - sets[2].m.l);

    sets[3].name = "(0.3, 2.0, 0.3, 2.5)";
    sets[3].m.h = 0.3;
    sets[3].m.k = 2.0;
    sets[3].m.l = 0.3;
    sets[3].m.V = 2.5;
    sets[3].psi_max = 0.4;
    sets[3].theta_max = 0.12;
}

/* 5 x 5 grid psi, theta in {-1, -1/2, 0, 1/2, 1} * max plus 3 off-grid states */
static inline int make_states(const pset *s, double psi[MAXSTATES], double theta[MAXSTATES])
{
    static const double f[5] = {-1.0, -0.5, 0.0, 0.5, 1.0};
    static const double extra[3][2] = {{0.3075, 0.304}, {-0.775, 0.7333}, {0.125, -0.95}};
    int i, j, n = 0;
    for (i = 0; i < 5; i++)
        for (j = 0; j < 5; j++) {
            psi[n] = f[i] * s->psi_max;
            theta[n] = f[j] * s->theta_max;
            n++;
        }
    for (i = 0; i < 3; i++) {
        psi[n] = extra[i][0] * s->psi_max;
        theta[n] = extra[i][1] * s->theta_max;
        n++;
    }
    return n;
}

#endif /* WHEELSET_TEST_ORACLE_FIXTURES_H */

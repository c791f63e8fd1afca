/* report.h - the hunting report of a wheelset, shared by the command-line
 * tool (`wheelset analyze`, tools/wheelset.c) and `make demo` (which runs
 * it for the standard wheelset).  Not part of the library: it prints. */
#ifndef WHEELSET_TOOLS_REPORT_H
#define WHEELSET_TOOLS_REPORT_H

#include <stdio.h>

#include "wheelset.h"

/* Prints the report of geometry g to f: the dimensionless model, the linear
 * hunting frequency and wavelength (the model's, Lorant's, Klingel's), the
 * third-order oscillator, the first-order amplitude-dependent frequency, the
 * physical region, and the exact amplitude-dependent period and wavelength
 * with the wavelength's sensitivities to conicity and R.  Handles v = 0,
 * omega2 <= 0 and amplitudes above A_max.  Returns WHEELSET_OK, or the
 * library's code of the first step that failed, whose name goes to *what
 * (what may be NULL). */
int ws_report_analyze(FILE *f, const wheelset_geometry *g, const char **what);

#endif

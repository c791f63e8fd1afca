/* impl.c - the one file that compiles the library from the single header
 * (WHEELSET_IMPLEMENTATION); tests/single/check.sh links probe.c with it. */
#define WHEELSET_IMPLEMENTATION
#include "wheelset.h"

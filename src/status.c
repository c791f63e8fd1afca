/* status.c - error strings and the library version. */
#include "internal.h"

int wheelset_version(void)
{
    return WHEELSET_VERSION_NUMBER;
}

const char *wheelset_strerror(int code)
{
    switch (code) {
    case WHEELSET_OK:         return "success";
    case WHEELSET_EVENT:      return "an event root was reached (integration stopped there)";
    case WHEELSET_EINVAL:     return "invalid argument (NULL pointer, NaN/Inf or non-physical parameter)";
    case WHEELSET_EDOMAIN:    return "state or argument outside the model's domain";
    case WHEELSET_ESINGULAR:  return "a denominator of the model vanishes (singular state)";
    case WHEELSET_ESTEP:      return "step size underflow";
    case WHEELSET_EMAXSTEPS:  return "maximum number of steps reached";
    case WHEELSET_ECALLBACK:  return "the right-hand side callback returned an error";
    case WHEELSET_ENOCONV:    return "iteration or quadrature did not converge";
    default:                  return "unknown error code";
    }
}

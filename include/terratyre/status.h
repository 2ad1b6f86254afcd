/* Status codes returned by every fallible terratyre call.
 *
 * 0 is success, > 0 is a usable result that carries a warning, < 0 is an
 * error (outputs untouched).  Codes and messages come from one list so they
 * cannot drift apart. */
#ifndef TERRATYRE_STATUS_H
#define TERRATYRE_STATUS_H

#include "terratyre/export.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TT_STATUS_LIST(X)                                                                  \
    X(TT_OK, 0, "success")                                                                 \
    X(TT_IMMOBILISED, 1, "the terrain cannot carry the load within the sinkage limit")    \
    X(TT_NOT_CONVERGED, 2, "an iteration reached its pass limit; the last iterate is given") \
    X(TT_ERR_INVALID, -1, "invalid parameter")                                             \
    X(TT_ERR_DOMAIN, -2, "input outside the model's domain")                               \
    X(TT_ERR_NONFINITE, -3, "the computation produced a non-finite value")                 \
    X(TT_ERR_CAPACITY, -4, "a caller-provided buffer is too small")                        \
    X(TT_ERR_DIVERGED, -5, "the integration diverged: the fixed step is beyond its stability limit")

typedef enum tt_status {
#define TT_STATUS_ENUM(name, value, text) name = value,
    TT_STATUS_LIST(TT_STATUS_ENUM)
#undef TT_STATUS_ENUM
} tt_status;

/* Caller-owned detail of a failure: a sentence naming the offending value
 * and what is allowed.  Every call that takes a tt_error accepts NULL. */
typedef struct tt_error {
    char message[512];
} tt_error;

/* A static string describing the status code (never NULL). */
TT_API const char *tt_status_str(tt_status status);

/* Name of the enum constant, e.g. "TT_IMMOBILISED" (never NULL). */
TT_API const char *tt_status_name(tt_status status);

#ifdef __cplusplus
}
#endif
#endif

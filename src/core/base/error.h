/* Internal: filling a caller's tt_error. */
#ifndef TT_CORE_ERROR_H
#define TT_CORE_ERROR_H

#include "terratyre/status.h"

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void tt_error_set(tt_error *err, const char *fmt, ...);

#endif

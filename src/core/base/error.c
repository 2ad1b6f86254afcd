#include "base/error.h"

#include <stdarg.h>
#include <stdio.h>

/* Formats into the caller's buffer only: the library does no I/O. */
void tt_error_set(tt_error *err, const char *fmt, ...)
{
    if (!err)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
}

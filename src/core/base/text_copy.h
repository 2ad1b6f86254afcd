/* Internal: a copy of a C string in malloc'd memory (strdup is POSIX, not
 * C11); NULL when out of memory. */
#ifndef TT_CORE_TEXT_COPY_H
#define TT_CORE_TEXT_COPY_H

#include <stdlib.h>
#include <string.h>

static inline char *tt_text_copy(const char *s)
{
    const size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p)
        memcpy(p, s, n);
    return p;
}

#endif

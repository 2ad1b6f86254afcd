/* Shared helpers of the cmocka tests. */
#ifndef TT_TEST_SUPPORT_H
#define TT_TEST_SUPPORT_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "terratyre/terratyre.h"
#include "terratyre/terrain_library.h"

/* |a - b| <= tol in double precision (cmocka 1.1 has only a float version) */
#define assert_double_equal(a, b, tol) check_close((a), (b), (tol), #a, #b, __FILE__, __LINE__)

static inline void check_close(double a, double b, double tol, const char *ea, const char *eb,
                               const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s = %.17g and %s = %.17g differ by %.3g > %.3g\n", ea, a, eb, b, fabs(a - b),
                    tol);
        _fail(file, line);
    }
}

static inline tt_terrain_library test_library(void)
{
    tt_terrain_library lib;
    tt_error err;
    assert_int_equal(tt_terrain_library_builtin(&lib, &err), TT_OK);
    return lib;
}

static inline const tt_terrain *test_terrain(const tt_terrain_library *lib, const char *name)
{
    const tt_terrain_entry *e = tt_terrain_library_find(lib, name);
    assert_non_null(e);
    return &e->soil;
}

/* |a - b| relative to max(|b|, floor) */
static inline double rel_diff(double a, double b, double floor)
{
    return fabs(a - b) / fmax(fabs(b), floor);
}

#endif

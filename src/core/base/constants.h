/* Internal: constants strict C does not give (<math.h> defines M_PI only
 * as an extension, so a -std=c11 or -pedantic build, MSVC and mingw in
 * strict mode have none). */
#ifndef TT_CORE_CONSTANTS_H
#define TT_CORE_CONSTANTS_H

#define TT_PI 3.14159265358979323846

#endif

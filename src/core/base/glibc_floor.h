/* Binds the libm functions whose default symbol versions are newer than
 * the binaries' stated floor (GLIBC_2.17, RHEL 7 and later) to their old
 * versions.  exp, log and pow got GLIBC_2.29 and hypot GLIBC_2.35 only
 * for changed error handling (the SVID wrappers were dropped); both
 * versions compute the same values.  Force-included into every object of
 * the library (CMakeLists.txt) on x86-64 glibc; tests/symbol_floor.sh
 * checks the result. */
#ifndef TT_GLIBC_FLOOR_H
#define TT_GLIBC_FLOOR_H

#include <features.h>

#if defined(__GLIBC__) && defined(__x86_64__)
__asm__(".symver exp,exp@GLIBC_2.2.5");
__asm__(".symver log,log@GLIBC_2.2.5");
__asm__(".symver pow,pow@GLIBC_2.2.5");
__asm__(".symver hypot,hypot@GLIBC_2.2.5");
#endif

#endif

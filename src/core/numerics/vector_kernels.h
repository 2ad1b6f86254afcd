/* Internal: one kernel set's functions, as vector_math_kernels.inc
 * compiles them once per instruction set (vector_math_<path>.c), and the
 * set as a table that vector_math.c picks from. */
#ifndef TT_CORE_VECTOR_KERNELS_H
#define TT_CORE_VECTOR_KERNELS_H

#include "terratyre/math_path.h"

#if defined(__x86_64__) && !defined(TT_PORTABLE_ONLY)
#define TT_VM_X86 1
#else
#define TT_VM_X86 0
#endif

typedef void (*tt_vm_map)(const double *restrict x, double *restrict y, int n);
typedef void (*tt_vm_map2)(const double *restrict x, double *restrict s, double *restrict c,
                           int n);

typedef struct tt_vm {
    tt_math path; /* never TT_MATH_AUTO */
    tt_vm_map exp, log, expm1;
    tt_vm_map2 sincos;
} tt_vm;

#define TT_VM_DECLARE(path)                                                                   \
    void tt_vm_exp_##path(const double *restrict x, double *restrict y, int n);               \
    void tt_vm_log_##path(const double *restrict x, double *restrict y, int n);               \
    void tt_vm_expm1_##path(const double *restrict x, double *restrict y, int n);             \
    void tt_vm_sincos_##path(const double *restrict x, double *restrict s, double *restrict c, \
                             int n);
TT_VM_DECLARE(scalar)
TT_VM_DECLARE(baseline)
TT_VM_DECLARE(avx2)
TT_VM_DECLARE(avx512)

#endif

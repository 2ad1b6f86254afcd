/* Internal: exp, log, expm1 and sincos over arrays, one kernel set per
 * instruction set (vector_math_kernels.inc).  A contact evaluation picks
 * its set once, from the model's math setting and the CPU's features; the
 * pick is recomputed per evaluation (a CPU flag test), so the library holds
 * no state.  All sets give bit-identical results. */
#ifndef TT_CORE_VECTOR_MATH_H
#define TT_CORE_VECTOR_MATH_H

#include "terratyre/model.h"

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

/* The kernels for a setting; NULL when this build or CPU lacks the path
 * (TT_MATH_AUTO always resolves). */
const tt_vm *tt_vm_for(tt_math math);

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

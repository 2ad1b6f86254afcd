/* Internal: exp, log, expm1 and sincos over arrays, one kernel set per
 * instruction set (vector_math_kernels.inc).  A contact evaluation picks
 * its set once, from the model's math setting and the CPU's features; the
 * pick is recomputed per evaluation (a CPU flag test), so the library holds
 * no state.  All sets give bit-identical results. */
#ifndef TT_CORE_VECTOR_MATH_H
#define TT_CORE_VECTOR_MATH_H

#include "numerics/vector_kernels.h"

/* The kernels for a setting; NULL when this build or CPU lacks the path
 * (TT_MATH_AUTO always resolves). */
const tt_vm *tt_vm_for(tt_math math);

/* The names of the math paths (base/choice_table.h). */
extern const tt_choice_info tt_choice_math;

#endif

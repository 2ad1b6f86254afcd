/* Which kernel set runs: the widest the CPU supports, or the one the model
 * asks for.  x86-64 builds carry AVX2 and AVX-512 sets beside the baseline
 * (SSE2); other architectures have the baseline (their own vectors, e.g.
 * NEON) and the scalar set.  TT_SCALAR_MATH (CMake option) makes "auto"
 * mean scalar. */
#include "numerics/vector_math.h"

#include "base/choice_table.h"

TT_CHOICE_TABLE(tt_choice_math, TT_MATH_LIST, "math", "kernels of exp, log, expm1, sincos over the nodes")

static const tt_vm scalar = {TT_MATH_SCALAR, tt_vm_exp_scalar, tt_vm_log_scalar,
                             tt_vm_expm1_scalar, tt_vm_sincos_scalar};
static const tt_vm baseline = {TT_MATH_BASELINE, tt_vm_exp_baseline, tt_vm_log_baseline,
                               tt_vm_expm1_baseline, tt_vm_sincos_baseline};
#if TT_VM_X86
static const tt_vm avx2 = {TT_MATH_AVX2, tt_vm_exp_avx2, tt_vm_log_avx2, tt_vm_expm1_avx2,
                           tt_vm_sincos_avx2};
static const tt_vm avx512 = {TT_MATH_AVX512, tt_vm_exp_avx512, tt_vm_log_avx512,
                             tt_vm_expm1_avx512, tt_vm_sincos_avx512};

static int has_avx2(void)
{
    return __builtin_cpu_supports("avx2");
}

static int has_avx512(void)
{
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
}
#endif

const tt_vm *tt_vm_for(tt_math math)
{
    switch (math) {
    case TT_MATH_AUTO:
#if TT_SCALAR_MATH
        return &scalar;
#elif TT_VM_X86
        return has_avx512() ? &avx512 : has_avx2() ? &avx2 : &baseline;
#else
        return &baseline;
#endif
    case TT_MATH_SCALAR:
        return &scalar;
    case TT_MATH_BASELINE:
        return &baseline;
    case TT_MATH_AVX2:
#if TT_VM_X86
        return has_avx2() ? &avx2 : NULL;
#else
        return NULL;
#endif
    case TT_MATH_AVX512:
#if TT_VM_X86
        return has_avx512() ? &avx512 : NULL;
#else
        return NULL;
#endif
    }
    return NULL;
}

int tt_math_supported(tt_math math)
{
    return (unsigned)math < TT_MATH_COUNT && tt_vm_for(math) != NULL;
}

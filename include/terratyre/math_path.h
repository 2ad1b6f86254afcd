/* The kernels of exp, log, expm1 and sincos over the quadrature nodes: the
 * model's `math` choice.  Every path gives bit-identical results; they
 * differ only in speed.  Part of the numerics layer (knows nothing of soil
 * or tyres); terratyre/model.h includes it. */
#ifndef TERRATYRE_MATH_PATH_H
#define TERRATYRE_MATH_PATH_H

#include "terratyre/choice.h"
#include "terratyre/export.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TT_MATH_LIST(X)                                                                      \
    X(TT_MATH_AUTO, "auto", "the widest vectors this CPU runs (AVX-512, else AVX2, else SSE2)")  \
    X(TT_MATH_SCALAR, "scalar", "one value at a time")                                       \
    X(TT_MATH_BASELINE, "baseline", "the architecture's baseline vectors (SSE2 on x86-64)")  \
    X(TT_MATH_AVX2, "avx2", "4 doubles per instruction (x86-64 with AVX2)")                  \
    X(TT_MATH_AVX512, "avx512", "8 doubles per instruction (x86-64 with AVX-512F/DQ)")

typedef enum tt_math { TT_MATH_LIST(TT_CHOICE_ENUM) } tt_math;
#define TT_MATH_COUNT TT_CHOICE_COUNT_OF(TT_MATH_LIST)

/* 1 if this build and CPU run the math path (TT_MATH_AUTO always). */
TT_API int tt_math_supported(tt_math math);

#ifdef __cplusplus
}
#endif
#endif

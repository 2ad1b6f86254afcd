/* The avx512 kernel set (flags from CMakeLists.txt). */
#define TT_VM_PATH avx512
#include "numerics/vector_math_kernels.inc"

/* The avx2 kernel set (flags from CMakeLists.txt). */
#define TT_VM_PATH avx2
#include "numerics/vector_math_kernels.inc"

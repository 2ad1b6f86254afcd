/* The scalar kernel set (flags from CMakeLists.txt). */
#define TT_VM_PATH scalar
#include "numerics/vector_math_kernels.inc"

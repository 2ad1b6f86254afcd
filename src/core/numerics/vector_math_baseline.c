/* The baseline kernel set (flags from CMakeLists.txt). */
#define TT_VM_PATH baseline
#include "numerics/vector_math_kernels.inc"

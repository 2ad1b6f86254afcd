/* The Janosi-Hanamoto factor over the nodes (MODEL.md 2), shared by the
 * straight-ahead and the combined-slip shear. */
#include <math.h>

#include "stress.h"
#include "vector_math.h"

void tt_janosi_factors(const tt_shape *s, const double *arc, double radius, double modulus, double *f, int n)
{
    double x[TT_STRESS_CAP];
    if (n < 1)
        return;
    if (s->locked) {
        for (int i = 0; i < n; ++i)
            f[i] = 1.0;
        return;
    }
    int i = 0;
    do /* n >= 1: a do-loop lets the compiler see x written */
        x[i] = -fabs(radius * arc[i]) / modulus;
    while (++i < n);
    s->vm->expm1(x, f, n);
    for (i = 0; i < n; ++i)
        f[i] = -f[i];
}

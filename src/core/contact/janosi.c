/* The Janosi-Hanamoto factor over the nodes (MODEL.md 2), shared by the
 * straight-ahead and the combined-slip shear. */
#include <math.h>

#include "contact/janosi.h"
#include "contact/nodes.h"
#include "numerics/vector_math.h"

void tt_janosi_factors(const tt_shape *s, const double *arc, double modulus, double *rim, double *lug, int n)
{
    double x[2 * TT_STRESS_CAP], f[2 * TT_STRESS_CAP];
    if (n < 1)
        return;
    if (s->locked) {
        for (int i = 0; i < n; ++i) {
            if (rim)
                rim[i] = 1.0;
            if (lug)
                lug[i] = 1.0;
        }
        return;
    }
    /* both radii in one kernel call: the rim's factors first, the lug tips' after */
    const int at_lug = rim ? n : 0, count = at_lug + (lug ? n : 0);
    if (count == 0)
        return;
    const double r_lug = s->r + s->t;
    if (rim)
        for (int i = 0; i < n; ++i)
            x[i] = -fabs(s->r * arc[i]) / modulus;
    if (lug)
        for (int i = 0; i < n; ++i)
            x[at_lug + i] = -fabs(r_lug * arc[i]) / modulus;
    s->vm->expm1(x, f, count);
    if (rim)
        for (int i = 0; i < n; ++i)
            rim[i] = -f[i];
    if (lug)
        for (int i = 0; i < n; ++i)
            lug[i] = -f[at_lug + i];
}

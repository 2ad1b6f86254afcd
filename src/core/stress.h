/* Internal: the integrand at one point of the contact: normal stress
 * from the pressure distribution (front, return, Wong-Reece), shear from
 * the Janosi factor, and the lug tips' stresses (MODEL.md sections 5-7). */
#ifndef TT_CORE_STRESS_H
#define TT_CORE_STRESS_H

#include "shape.h"

typedef struct tt_point {
    double theta, cs, sn;
    double R, z, p, tau;             /* base (or plain rim) */
    double R_lug, z_lug, p_lug, tau_lug;
    double cross;                    /* mu p_lug - soil strength of the lug shear */
} tt_point;

/* Shear displacement per unit radius: (theta_f - theta) - kappa (sin theta_f - sin theta). */
static inline double tt_slip_arc(const tt_shape *s, double theta, double sn)
{
    return (s->theta_f - theta) - s->kappa * (s->sin_f - sn);
}

/* The stresses at angle theta [rad] on the shape's current profile. */
void tt_stress_at(const tt_shape *s, double theta, tt_point *pt);

#endif

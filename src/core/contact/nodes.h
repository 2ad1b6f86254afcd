/* Internal: the stresses at the nodes of one piece of the contact, as
 * arrays, and the shear displacement that the shear laws read. */
#ifndef TT_CORE_NODES_H
#define TT_CORE_NODES_H

#include "contact/shape.h"

/* Most angles at a time: a piece's nodes and its two ends, whose lug
 * indicator the crossing search reads. */
#define TT_STRESS_CAP (TT_MAX_NODES + 2)

/* The stresses at up to TT_STRESS_CAP angles; theta is the input. */
typedef struct tt_nodes {
    double theta[TT_STRESS_CAP], cs[TT_STRESS_CAP], sn[TT_STRESS_CAP];
    double R[TT_STRESS_CAP], z[TT_STRESS_CAP], p[TT_STRESS_CAP], tau[TT_STRESS_CAP];
    double R_lug[TT_STRESS_CAP], z_lug[TT_STRESS_CAP], p_lug[TT_STRESS_CAP], tau_lug[TT_STRESS_CAP];
    double cross[TT_STRESS_CAP]; /* mu p_lug - soil strength of the lug shear */
    /* with a slip angle only: lateral (y) shear on the base and the lug
     * tips, the lateral lug indicator (independent shear), and the side
     * wall's bulldozing force per radian [N/rad], a magnitude */
    double tau_y[TT_STRESS_CAP], tau_lug_y[TT_STRESS_CAP], cross_y[TT_STRESS_CAP], side[TT_STRESS_CAP];
} tt_nodes;

/* The same at one point. */
typedef struct tt_point {
    double theta, cs, sn;
    double R, z, p, tau;
    double R_lug, z_lug, p_lug, tau_lug;
    double cross;
    double tau_y, tau_lug_y, cross_y, side;
} tt_point;

/* Shear displacement per unit radius: (theta_f - theta) - kappa (sin theta_f - sin theta)
 * (MODEL.md 4).  The towed wheel (Wong & Reece 1967 Part II): in front of
 * theta_m the soil wedge moves with the rim, kappa ((theta_f - theta) rate -
 * (sin theta_f - sin theta)) >= 0, zero at both ends; behind it the rim
 * slides back from theta_m, (theta_m - theta) - kappa (sin theta_m - sin theta). */
static inline double tt_slip_arc(const tt_shape *s, double theta, double sn)
{
    if (s->towed)
        return theta >= s->theta_m
                   ? s->kappa * ((s->theta_f - theta) * s->towed_rate - (s->sin_f - sn))
                   : (s->theta_m - theta) - s->kappa * (s->sin_m - sn);
    return (s->theta_f - theta) - s->kappa * (s->sin_f - sn);
}

#endif

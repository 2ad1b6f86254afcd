/* Internal: the pneumatic stage, the substitute circle (MODEL.md section 8). */
#ifndef TT_CORE_PNEUMATIC_H
#define TT_CORE_PNEUMATIC_H

#include "contact/contact_quadrature.h"

/* G: the substitute circle's radius [m] for a tyre of radius r [m] and
 * stiffness [N/m] carrying W [N] at hub sinkage z0 [m] (S 19). */
double tt_pneumatic_radius(double r, double stiffness, double W, double z0);

/* What an iteration reports besides the resultants. */
typedef struct tt_pneumatic_answer {
    int passes, converged;
    double slope; /* F'(r*) [-] for the next warm start (0: not measured) */
    double root;  /* the fixed point as the last pass estimates it [m]: its r*
                   * less its residual over the slope, the next warm start */
} tt_pneumatic_answer;

/* Iterates the substitute circle from a warm start guess = r* [m] (> r),
 * or from the rigid wheel (guess 0).  slope_guess is the warm start's F'(r*)
 * [-] (< 0; 0 for none).  Leaves s on the final profile. */
tt_status tt_pneumatic_solve(tt_shape *s, double stiffness, double guess, double slope_guess,
                             tt_resultants *out, tt_pneumatic_answer *answer);

#endif

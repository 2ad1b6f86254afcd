/* Internal: the quarter car's equations of motion, shared by the outputs
 * (quarter_car.c) and the integration (quarter_car_run.c). */
#ifndef TT_CORE_QUARTER_CAR_MODEL_H
#define TT_CORE_QUARTER_CAR_MODEL_H

#include "terratyre/quarter_car.h"

/* The soil forces and torques at a state. */
typedef struct tt_qc_forces {
    double slip, Fz, Fx, My, torque, drag;
    tt_contact contact;
    int in_contact;
} tt_qc_forces;

/* The pneumatic iteration's warm start, carried from one evaluation to the
 * next: r* [m] (0 for none) and its slope F'(r*) [-] (tt_contact); with
 * recent (may be NULL) r* is predicted from those evaluations, and each
 * evaluation joins them. */
typedef struct tt_qc_warm {
    double r_star, slope;
    tt_qc_recent *recent;
} tt_qc_warm;

/* Right-hand side.  warm is the warm start, updated; count (may be NULL)
 * counts what the contact evaluation could not converge. */
tt_status tt_qc_derivatives(const tt_quarter_car *qc, double t, const double *y, tt_qc_warm *warm,
                            double *dy, tt_qc_forces *f, tt_qc_counters *count, tt_error *err);

/* 1 when every state component is finite. */
int tt_qc_finite_state(const double *y);

/* TT_IMMOBILISED (with the message) once the hub sinkage passes the limit. */
tt_status tt_qc_check_immobilised(const tt_quarter_car *qc, const tt_qc_state *s, tt_error *err);

#endif

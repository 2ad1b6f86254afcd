/* Internal: the single-track vehicle's state vector and right-hand side. */
#ifndef TT_CORE_SINGLE_TRACK_MODEL_H
#define TT_CORE_SINGLE_TRACK_MODEL_H

#include "terratyre/single_track.h"

/* The integrated states: the tt_st_state fields after t, in order. */
enum { TT_ST_X, TT_ST_Y, TT_ST_PSI, TT_ST_U, TT_ST_V, TT_ST_R, TT_ST_WF, TT_ST_WR, TT_ST_WORK, TT_ST_SOIL,
       TT_ST_STATES };

/* One axle at its load [N] and wheel-frame speeds; *guess warm-starts its
 * load balance and is updated. */
tt_status tt_st_axle_forces(const tt_st_setup *s, double load, double vx, double vy, double omega, double *guess,
                            tt_st_axle *out, tt_error *err);

/* Both axles at (t, y) and the steering angle; guesses[2] warm-start them. */
tt_status tt_st_forces(const tt_st_setup *s, double t, const double *y, double *guesses, tt_st_axle *front,
                       tt_st_axle *rear, double *steer, tt_error *err);

/* dy/dt at (t, y) and, when rep is not NULL, the report there. */
tt_status tt_st_rhs(const tt_st_setup *s, double t, const double *y, double *dy, double *guesses, tt_st_report *rep,
                    tt_error *err);

#endif

/* Gradeability: the steepest slope a wheel climbs at steady speed, and the
 * drawbar pull on a slope (MODEL.md section 10 on inclined ground).
 *
 * On ground inclined by alpha (uphill positive) the contact works in the
 * ground frame exactly as on level ground: the soil carries the weight's
 * normal component W cos(alpha), and the wheel must pull the grade
 * resistance W sin(alpha).  The steady climb holds when the drawbar pull
 * at the normal load equals the grade resistance; the steepest slope is
 * where the largest drawbar pull over slip just does. */
#ifndef TERRATYRE_GRADEABILITY_H
#define TERRATYRE_GRADEABILITY_H

#include "terratyre/export.h"

#include "terratyre/sinkage.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tt_gradeability {
    double slope;       /* steepest slope alpha [rad] (0 when the wheel cannot pull on level ground) */
    double slip;        /* slip of the largest drawbar pull there [-] */
    double normal_load; /* W cos(alpha) [N] */
    double pull;        /* drawbar pull there = W sin(alpha) [N] */
    double level_pull;  /* the largest drawbar pull on level ground [N] */
    double level_slip;  /* its slip [-] */
    tt_sinkage sinkage; /* the load balance at slope and slip */
    int evaluations;    /* contact evaluations used */
} tt_gradeability;

/* The largest drawbar pull over slip in [0, slip_max] at normal load
 * [N]: *pull [N], *slip [-] (a grid of 0.05, refined by Brent's search
 * to 1e-7 in slip), *out the load balance there.  A slip that cannot
 * carry the load is not an operating point and is skipped (the search
 * stops where it meets one); TT_IMMOBILISED when no slip of the grid
 * carries it. */
TT_API tt_status tt_max_drawbar_pull(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                     double normal_load, double slip_max, double *pull, double *slip,
                                     tt_sinkage *out, int *evaluations, tt_error *err);

/* Whether some slip in [0, slip_max] pulls at least enough [N] at normal
 * load [N]: the search of tt_max_drawbar_pull, stopped at the first slip
 * (grid points in increasing order, then Brent's search) whose pull
 * reaches enough; *pull is that pull, or the largest when none does.
 * TT_IMMOBILISED when no slip tried carries the load. */
TT_API tt_status tt_drawbar_pull_reaches(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                         double normal_load, double slip_max, double enough, int *reaches,
                                         double *pull, int *evaluations, tt_error *err);

/* The steepest slope that weight [N] (the wheel's share of the vehicle's
 * weight) climbs at steady speed at some slip in [0, slip_max] (0 <
 * slip_max < 1): the root of max_i DP(i, W cos a) = W sin a in [0, 89.9
 * deg], over the slips that carry the load.  TT_IMMOBILISED with slope 0
 * when the wheel cannot pull (or carry the load at any slip) on level
 * ground. */
TT_API tt_status tt_gradeability_solve(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                       double weight, double slip_max, tt_gradeability *out, tt_error *err);

#ifdef __cplusplus
}
#endif
#endif

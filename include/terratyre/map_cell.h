/* One cell of a mobility map (python3 -m terratyre.map, docs/maps.md): a
 * vehicle's wheel on a cell's soil and slope, go or no-go with the reason,
 * and the cell's soil drawn from its scatter.  The cells of a map are
 * independent; these functions hold no state, so a map's cells give the
 * same answers in any order, on any worker. */
#ifndef TERRATYRE_MAP_CELL_H
#define TERRATYRE_MAP_CELL_H

#include "terratyre/export.h"

#include <stdint.h>

#include "terratyre/gradeability.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Why a cell is no-go (0: go). */
typedef enum tt_cell_reason {
    TT_CELL_GO = 0,
    TT_CELL_IMMOBILISED = 1, /* the soil does not carry the load at the stated slip */
    TT_CELL_TOO_STEEP = 2,   /* no slip pulls the grade resistance: steeper than the gradeability */
    TT_CELL_NO_PULL = 3,     /* no slip pulls at all at this load */
    TT_CELL_BAD_SOIL = 4     /* the cell's soil values are outside their allowed ranges */
} tt_cell_reason;

typedef struct tt_cell_vehicle {
    double weight;   /* the weight on one wheel [N], > 0 */
    double slip;     /* the stated slip [-], in [0, slip_max] */
    double slip_max; /* the largest slip for the pull over slip [-], in (0, 1) */
} tt_cell_vehicle;

typedef struct tt_cell {
    int reason;           /* tt_cell_reason */
    int carried;          /* 1 when the load balance at the stated slip holds */
    double sinkage;       /* hub sinkage at the stated slip on the slope [m] (0 unless carried) */
    double dp_over_w;     /* drawbar pull / weight there [-] (0 unless carried) */
    double max_dp_over_w; /* largest drawbar pull / weight over slip on level ground [-] (when asked) */
    double gradeability;  /* steepest slope climbed at steady speed [rad] (when asked) */
    int evaluations;      /* contact evaluations used */
} tt_cell;

/* The vehicle on a soil at slope [rad] (uphill positive, |slope| < 89.9
 * deg): the load balance at W cos(slope) and the stated slip, and go or
 * no-go.
 *
 * With gradeability set, the soil's gradeability is solved
 * (tt_gradeability_solve, about 100 load balances; out->gradeability and
 * max_dp_over_w) and the rule is that of a class map: not carried at the
 * stated slip is TT_CELL_IMMOBILISED, then no pull on level ground (or no
 * gradeability) TT_CELL_NO_PULL, then slope > gradeability
 * TT_CELL_TOO_STEEP.
 *
 * Without it (a sampled soil), the gradeability's own condition is tested
 * at the cell's slope instead, which is the same wherever the surplus
 * max_i DP(i, W cos a) - W sin a falls with the slope:
 *   1. not carried at the stated slip is TT_CELL_IMMOBILISED;
 *   2. a pull there that is positive and at least W sin(slope) is go;
 *   3. otherwise the slips of [0, slip_max] at W cos(slope), in
 *      tt_drawbar_pull_reaches' order (slips that sink in skipped): the
 *      first that pulls at least max(W sin(slope), 0+) makes go; a
 *      largest pull that is not positive is TT_CELL_NO_PULL; else
 *      TT_CELL_TOO_STEEP.
 *
 * A soil that fails tt_terrain_validate, or whose load balance or
 * gradeability cannot be solved (values in range that the contact cannot
 * resolve, as a soil so stiff that the wheel sinks less than 4e-10 m),
 * gives reason TT_CELL_BAD_SOIL (err says why) and TT_OK: a per-cell
 * status, not the map's error.  TT_ERR_INVALID for a vehicle, slope, tyre
 * or model out of range. */
TT_API tt_status tt_cell_eval(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              const tt_cell_vehicle *vehicle, double slope, int gradeability, tt_cell *out,
                              tt_error *err);

/* How a cell's soil values scatter. */
typedef struct tt_cell_spread {
    const double *cv; /* coefficient of variation [-] >= 0 of each terrain value, in the order of
                       * tt_terrain_params (0: fixed; a value not given stays not given) */
    int lognormal;    /* 1: lognormal with the value as its mean; 0: normal */
    uint64_t seed;    /* the map's seed */
    uint64_t cell;    /* the cell's index in the raster (row * width + column) */
} tt_cell_spread;

/* Sample k of a cell's soil: each value with cv > 0 drawn in table order
 * from the stream of (seed, cell, k); a draw outside the value's range is
 * drawn again (a truncated distribution), up to 64 times, then
 * TT_ERR_INVALID. */
TT_API tt_status tt_cell_draw(const tt_terrain *soil, const tt_cell_spread *spread, uint64_t k, tt_terrain *out,
                              tt_error *err);

#ifdef __cplusplus
}
#endif
#endif

/* Internal: a warm start for the substitute circle predicted from the
 * quarter car's recent contact evaluations.  On one soil r* is a smooth
 * function of the hub sinkage and the slip alone, so a local quadratic
 * fit through the last evaluations predicts the next one far better than
 * the last answer does (the error-controlled integrators revisit states
 * out of time order). */
#ifndef TT_CORE_WARM_PREDICTOR_H
#define TT_CORE_WARM_PREDICTOR_H

#include "terratyre/quarter_car.h"

/* r* [m] at hub sinkage z [m] and slip [-] from the quadratic in (z, slip)
 * through the held evaluations; 0 while fewer than TT_QC_RECENT / 2 + 2
 * are held or the fit is singular. */
double tt_warm_predict(const tt_qc_recent *recent, double z, double slip);

/* Adds an evaluation's z [m], slip [-] and r* [m], the oldest dropped. */
void tt_warm_record(tt_qc_recent *recent, double z, double slip, double r_star);

#endif

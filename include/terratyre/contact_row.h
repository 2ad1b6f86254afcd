/* One row of the contact and sinkage tables: the CLI's CSV columns as
 * numbers, for the bindings (Python, MATLAB/Octave) that return them as
 * arrays named after the columns. */
#ifndef TERRATYRE_CONTACT_ROW_H
#define TERRATYRE_CONTACT_ROW_H

#include "terratyre/export.h"

#include "terratyre/sinkage.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The columns, in this order: load_N, slip, z0_m, soil_sinkage_m, W_N,
 * DP_N, M_Nm, thrust_N, compaction_N, efficiency, theta_f_deg,
 * theta_r_deg, theta_m_deg, r_star_m, deflection_m, contact_length_m,
 * contact_area_m2, passes, evaluations, max_load_N, Fy_N, Mz_Nm,
 * bulldozing_N, slip_angle_deg, flags (tt_contact_flags as a number;
 * tt_contact_flags_text names it). */
enum { TT_CONTACT_COLUMNS = 25, TT_CONTACT_COLUMN_PASSES = 17, TT_CONTACT_COLUMN_EVALUATIONS = 18,
       TT_CONTACT_COLUMN_FLAGS = 24 };
TT_API const char *const *tt_contact_column_names(void);

/* The row of an answer already computed: contact c at hub sinkage z0 [m]
 * (NaN when it has none), asked at load [N], slip [-] and slip angle beta
 * [rad], after evaluations contact evaluations with max_load [N] the
 * largest load carried; radius [m] is the tyre's. */
TT_API void tt_contact_row_values(const tt_contact *c, double load, double slip, double beta, double z0,
                                  int evaluations, double max_load, double radius,
                                  double values[TT_CONTACT_COLUMNS]);

/* The row of the contact at hub sinkage a [m] (load_balance 0) or of the
 * load balance carrying load a [N] (load_balance 1), at slip [-] and slip
 * angle beta [rad].  TT_OK, TT_IMMOBILISED (the values that do not exist
 * NaN, as the CLI leaves them empty) or TT_NOT_CONVERGED; an input error
 * is negative and fills err, leaving values untouched. */
TT_API tt_status tt_contact_row(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model, int load_balance,
                                double a, double slip, double beta, double values[TT_CONTACT_COLUMNS], tt_error *err);

#ifdef __cplusplus
}
#endif
#endif

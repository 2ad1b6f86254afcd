/* One row of the quarter car's time series, as simulate writes it. */
#include "terratyre/quarter_car.h"

#include <string.h>

#include "base/constants.h"

static const char *const names[TT_QC_COLUMNS] = {
    "t_s", "x_m", "v_mps", "omega_radps", "slip", "hub_sinkage_m", "soil_sinkage_m", "body_position_m",
    "Fz_N", "Fx_N", "My_Nm", "torque_Nm", "theta_f_deg", "theta_r_deg", "efficiency", "W_torque_J",
    "W_gravity_J", "kinetic_J", "spring_J", "E_drag_J", "E_damper_J", "E_soil_J"};

const char *const *tt_qc_column_names(void)
{
    return names;
}

tt_status tt_qc_row_values(const tt_quarter_car *qc, const tt_qc_state *s, double values[TT_QC_COLUMNS],
                           tt_error *err)
{
    tt_qc_output o;
    const tt_status st = tt_qc_output_at(qc, s, &o, err);
    if (st != TT_OK)
        return st;
    const double deg = 180.0 / TT_PI;
    const double v[TT_QC_COLUMNS] = {o.t, o.x, o.v, o.omega, o.slip, o.hub_sinkage, o.soil_sinkage, o.body_position,
                                     o.Fz, o.Fx, o.My, o.torque, o.theta_f * deg, o.theta_r * deg, o.efficiency,
                                     s->y[TT_QC_W_TORQUE], s->y[TT_QC_W_GRAVITY], o.kinetic, o.spring,
                                     s->y[TT_QC_E_DRAG], s->y[TT_QC_E_DAMPER], s->y[TT_QC_E_SOIL]};
    memcpy(values, v, sizeof v);
    return TT_OK;
}

/* One row of the contact and sinkage tables, as the bindings return it. */
#include "terratyre/contact_row.h"

#include <math.h>
#include <string.h>

#include "base/constants.h"

static const char *const names[TT_CONTACT_COLUMNS] = {
    "load_N", "slip", "z0_m", "soil_sinkage_m", "W_N", "DP_N", "M_Nm", "thrust_N", "compaction_N",
    "efficiency", "theta_f_deg", "theta_r_deg", "theta_m_deg", "r_star_m", "deflection_m",
    "contact_length_m", "contact_area_m2", "passes", "evaluations", "max_load_N", "Fy_N", "Mz_Nm",
    "bulldozing_N", "slip_angle_deg", "flags"};

const char *const *tt_contact_column_names(void)
{
    return names;
}

void tt_contact_row_values(const tt_contact *c, double load, double slip, double beta, double z0, int evals,
                           double max_load, double radius, double row[TT_CONTACT_COLUMNS])
{
    const double deg = 180.0 / TT_PI;
    const double v[TT_CONTACT_COLUMNS] = {
        load, slip, z0, c->soil_sinkage, c->W, c->DP, c->M, c->thrust, c->compaction,
        tt_tractive_efficiency(c, slip, radius), c->theta_f * deg, c->theta_r * deg, c->theta_m * deg, c->r_star,
        c->deflection, c->contact_length, c->contact_area, c->passes, evals, max_load, c->Fy, c->Mz, c->bulldozing,
        beta * deg, isnan(z0) ? 0.0 : (double)tt_contact_flags(c, slip, radius)};
    memcpy(row, v, sizeof v);
}

tt_status tt_contact_row(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model, int load_balance,
                         double a, double slip, double beta, double values[TT_CONTACT_COLUMNS], tt_error *err)
{
    tt_kinematics kin = tt_kinematics_at(load_balance ? 0.0 : a, slip);
    kin.slip_angle = beta;
    if (!load_balance) {
        tt_contact c;
        const tt_status st = tt_contact_evaluate(soil, tyre, model, &kin, &c, err);
        if (st >= 0)
            tt_contact_row_values(&c, c.W, slip, beta, a, 1, c.W, tyre->radius, values);
        return st;
    }
    tt_sinkage s;
    const tt_status st = tt_sinkage_solve_kin(soil, tyre, model, &kin, a, 0.0, &s, err);
    if (st == TT_IMMOBILISED)
        tt_sinkage_unanswered(&s);
    if (st >= 0)
        tt_contact_row_values(&s.contact, a, slip, beta, s.z0, s.evaluations, s.max_load, tyre->radius, values);
    return st;
}

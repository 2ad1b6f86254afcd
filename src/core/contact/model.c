#include "terratyre/model.h"
#include "base/constants.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "base/choice_table.h"
#include "base/error.h"
#include "contact/model_choices.h"
#include "numerics/vector_math.h"

TT_CHOICE_TABLE(tt_choice_pressure, TT_PRESSURE_LIST, "pressure", "pressure distribution around the wheel")
TT_CHOICE_TABLE(tt_choice_exit, TT_EXIT_LIST, "exit", "exit (rear contact) angle")
TT_CHOICE_TABLE(tt_choice_theta_m, TT_THETA_M_LIST, "theta_m", "reference of the angle of maximum stress")
TT_CHOICE_TABLE(tt_choice_base_shear, TT_BASE_SHEAR_LIST, "base_shear", "shear on the tread base")
TT_CHOICE_TABLE(tt_choice_stage, TT_STAGE_LIST, "stage", "the report's model stage")
TT_CHOICE_TABLE(tt_choice_braking, TT_BRAKING_LIST, "braking", "negative slip with the Wong-Reece distribution")
TT_CHOICE_TABLE(tt_choice_lateral_shear, TT_LATERAL_SHEAR_LIST, "lateral_shear",
                "shear under combined slip (slip angle)")
TT_CHOICE_TABLE(tt_choice_bulldozing, TT_BULLDOZING_LIST, "bulldozing", "side-wall bulldozing under a slip angle")
TT_CHOICE_TABLE(tt_choice_slip_sinkage, TT_SLIP_SINKAGE_LIST, "slip_sinkage",
                "the slip of a slip-dependent sinkage exponent under a slip angle")
TT_CHOICE_TABLE(tt_choice_wall_friction, TT_WALL_FRICTION_LIST, "wall_friction",
                "friction on the bulldozing side wall under a slip angle")

#define FIELD(name) offsetof(tt_model, name)
#define DEG (180.0 / TT_PI)

static const tt_param_info params[] = {
    {"lambda", "-", FIELD(lambda), 0.0, 1.0, 0, "rear sinkage ratio for the lambda exit angle",
     NULL, 0},
    {"pneumatic_passes", "-", FIELD(pneumatic_passes), 0, 100, TT_PARAM_INTEGER,
     "0: converge the pneumatic iteration; N: a fixed N passes (the report: 3)", NULL, 0},
    {"pneumatic_tol", "-", FIELD(pneumatic_tol), 1e-15, 1e-2, 0,
     "tolerance on the substitute radius r*, relative to r", NULL, 0},
    {"pneumatic_max_passes", "-", FIELD(pneumatic_max_passes), 1, 200, TT_PARAM_INTEGER,
     "most pneumatic passes when converging", NULL, 0},
    {"nodes", "-", FIELD(nodes), 2, TT_MAX_NODES, TT_PARAM_INTEGER,
     "Gauss-Legendre nodes per contact segment", NULL, 0},
    {"sinkage_limit", "-", FIELD(sinkage_limit), 0.0, 1.0, TT_PARAM_LO_OPEN,
     "largest hub sinkage as a fraction of the radius", NULL, 0},
    {"sinkage_tol", "-", FIELD(sinkage_tol), 1e-15, 1e-2, 0,
     "load balance: relative tolerance on W", NULL, 0},
    {"exit_angle", "rad", FIELD(exit_angle), 0.0, TT_PI / 2, 0,
     "fixed exit angle theta_r for exit = angle", "deg", DEG},
    {"max_stress_angle", "rad", FIELD(max_stress_angle), -TT_PI / 2, TT_PI / 2, 0,
     "fixed angle of maximum stress theta_m for theta_m = fixed", "deg", DEG},
};

const tt_param_info *tt_model_params(size_t *count)
{
    if (count)
        *count = sizeof params / sizeof params[0];
    return params;
}

static const tt_model_switch switches[] = {
    {TT_CHOICE_PRESSURE, FIELD(pressure)},     {TT_CHOICE_EXIT, FIELD(exit)},
    {TT_CHOICE_THETA_M, FIELD(theta_m)},       {TT_CHOICE_BASE_SHEAR, FIELD(base_shear)},
    {TT_CHOICE_BRAKING, FIELD(braking)},       {TT_CHOICE_MATH, FIELD(math)},
    {TT_CHOICE_LATERAL_SHEAR, FIELD(lateral_shear)}, {TT_CHOICE_BULLDOZING, FIELD(bulldozing)},
    {TT_CHOICE_SLIP_SINKAGE, FIELD(slip_sinkage)},    {TT_CHOICE_WALL_FRICTION, FIELD(wall_friction)},
};

const tt_model_switch *tt_model_switches(size_t *count)
{
    *count = sizeof switches / sizeof switches[0];
    return switches;
}

tt_model tt_model_stage(tt_stage stage)
{
    /* zeroed whole, padding included, so copies of it (an FMU's saved
     * state and its checksum) hold only defined bytes */
    tt_model m;
    memset(&m, 0, sizeof m);
    m.pressure = TT_PRESSURE_WONG_REECE;
    m.exit = TT_EXIT_RETURN;
    m.theta_m = TT_THETA_M_TOTAL;
    m.base_shear = TT_BASE_SHEAR_JANOSI;
    m.tread = 1;
    m.pneumatic = 1;
    m.pneumatic_passes = 0;
    m.lambda = 0.0;
    m.pneumatic_tol = 1e-9;
    m.pneumatic_max_passes = 60;
    m.nodes = 20;
    m.sinkage_limit = 0.5;
    m.sinkage_tol = 1e-10;
    m.math = TT_MATH_AUTO;
    m.braking = TT_BRAKING_SLIP_LAW;
    m.exit_angle = 0.0;
    m.max_stress_angle = 0.0;
    m.lateral_shear = TT_LATERAL_SHEAR_ISOTROPIC;
    m.bulldozing = TT_BULLDOZING_MOBILISED;
    m.slip_sinkage = TT_SLIP_SINKAGE_LONGITUDINAL;
    m.wall_friction = TT_WALL_FRICTION_NONE;
    switch (stage) {
    case TT_STAGE_FRONT:
        m.pressure = TT_PRESSURE_BEKKER_FRONT;
        m.exit = TT_EXIT_NONE;
        m.tread = 0;
        m.pneumatic = 0;
        break;
    case TT_STAGE_RETURN:
        m.pressure = TT_PRESSURE_BEKKER_RETURN;
        m.tread = 0;
        m.pneumatic = 0;
        break;
    case TT_STAGE_WONG_REECE:
        m.tread = 0;
        m.pneumatic = 0;
        break;
    case TT_STAGE_TREAD:
        m.pneumatic = 0;
        break;
    case TT_STAGE_PNEUMATIC:
        break;
    }
    return m;
}

tt_model tt_model_default(void)
{
    return tt_model_stage(TT_STAGE_PNEUMATIC);
}

const char *tt_stage_name(tt_stage stage)
{
    return tt_choice_name(&tt_choice_stage, (int)stage);
}

int tt_stage_from_name(const char *name)
{
    if (strcmp(name, "pneumatic") == 0) /* an alias of full */
        return TT_STAGE_PNEUMATIC;
    return tt_choice_lookup(&tt_choice_stage, name);
}

const char *tt_pressure_distribution_name(tt_pressure_distribution d)
{
    return tt_choice_name(&tt_choice_pressure, (int)d);
}

const char *tt_exit_angle_name(tt_exit_angle e)
{
    return tt_choice_name(&tt_choice_exit, (int)e);
}

const char *tt_theta_m_reference_name(tt_theta_m_reference m)
{
    return tt_choice_name(&tt_choice_theta_m, (int)m);
}

const char *tt_base_shear_name(tt_base_shear s)
{
    return tt_choice_name(&tt_choice_base_shear, (int)s);
}

const char *tt_braking_name(tt_braking b)
{
    return tt_choice_name(&tt_choice_braking, (int)b);
}

const char *tt_lateral_shear_name(tt_lateral_shear s)
{
    return tt_choice_name(&tt_choice_lateral_shear, (int)s);
}

const char *tt_bulldozing_name(tt_bulldozing b)
{
    return tt_choice_name(&tt_choice_bulldozing, (int)b);
}

const char *tt_slip_sinkage_name(tt_slip_sinkage s)
{
    return tt_choice_name(&tt_choice_slip_sinkage, (int)s);
}

const char *tt_wall_friction_name(tt_wall_friction f)
{
    return tt_choice_name(&tt_choice_wall_friction, (int)f);
}

void tt_model_settle_implied(tt_model *m, int exit_given, int theta_m_given)
{
    if (!exit_given) {
        if (m->lambda != 0.0)
            m->exit = TT_EXIT_LAMBDA;
        else if (m->exit_angle != 0.0)
            m->exit = TT_EXIT_ANGLE;
        else if (m->pressure == TT_PRESSURE_BEKKER_FRONT)
            m->exit = TT_EXIT_NONE;
    }
    if (!theta_m_given && m->max_stress_angle != 0.0)
        m->theta_m = TT_THETA_M_FIXED;
}

/* A setting the chosen model would not read is an error, so that what a
 * header reports is what was computed. */
static tt_status check_combination(const tt_model *m, tt_error *err)
{
    const char *pressure = tt_pressure_distribution_name(m->pressure);
    if (m->pressure == TT_PRESSURE_BEKKER_FRONT && m->exit != TT_EXIT_NONE) {
        tt_error_set(err, "exit = %s sets a rear contact, but pressure = bekker-front has none: use "
                          "pressure = bekker-return or wong-reece, or exit = none",
                     tt_exit_angle_name(m->exit));
        return TT_ERR_INVALID;
    }
    if (m->lambda != 0.0 && m->exit != TT_EXIT_LAMBDA) {
        tt_error_set(err, "lambda = %g is read only with exit = lambda (exit = %s)", m->lambda,
                     tt_exit_angle_name(m->exit));
        return TT_ERR_INVALID;
    }
    if (m->exit_angle != 0.0 && m->exit != TT_EXIT_ANGLE) {
        tt_error_set(err, "exit_angle = %g deg is read only with exit = angle (exit = %s)",
                     m->exit_angle * DEG, tt_exit_angle_name(m->exit));
        return TT_ERR_INVALID;
    }
    if (m->max_stress_angle != 0.0 && m->theta_m != TT_THETA_M_FIXED) {
        tt_error_set(err, "max_stress_angle = %g deg is read only with theta_m = fixed (theta_m = %s)",
                     m->max_stress_angle * DEG, tt_theta_m_reference_name(m->theta_m));
        return TT_ERR_INVALID;
    }
    if (m->pressure != TT_PRESSURE_WONG_REECE && m->theta_m != TT_THETA_M_TOTAL) {
        tt_error_set(err, "theta_m = %s places the Wong-Reece maximum, but pressure = %s has none: "
                          "use pressure = wong-reece",
                     tt_theta_m_reference_name(m->theta_m), pressure);
        return TT_ERR_INVALID;
    }
    if (m->pressure != TT_PRESSURE_WONG_REECE && m->braking != TT_BRAKING_SLIP_LAW) {
        tt_error_set(err, "braking = %s is a Wong-Reece model, but pressure = %s: use pressure = "
                          "wong-reece",
                     tt_braking_name(m->braking), pressure);
        return TT_ERR_INVALID;
    }
    if (!m->tread && m->base_shear != TT_BASE_SHEAR_JANOSI) {
        tt_error_set(err, "base_shear = %s is the shear between the lugs, but tread = off",
                     tt_base_shear_name(m->base_shear));
        return TT_ERR_INVALID;
    }
    if (!m->pneumatic && m->pneumatic_passes != 0) {
        tt_error_set(err, "pneumatic_passes = %d is read only with pneumatic = on",
                     m->pneumatic_passes);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

static void available_paths(char *buf, size_t size)
{
    const tt_choice_info *c = &tt_choice_math;
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < c->count; ++i)
        if (tt_vm_for((tt_math)i) && used < size)
            used += (size_t)snprintf(buf + used, size - used, "%s%s", used ? ", " : "", c->names[i]);
}

tt_status tt_model_validate(const tt_model *m, tt_error *err)
{
    if ((unsigned)m->pressure >= TT_PRESSURE_COUNT || (unsigned)m->exit >= TT_EXIT_COUNT ||
        (unsigned)m->theta_m >= TT_THETA_M_COUNT || (unsigned)m->base_shear >= TT_BASE_SHEAR_COUNT ||
        (unsigned)m->braking >= TT_BRAKING_COUNT || (unsigned)m->lateral_shear >= TT_LATERAL_SHEAR_COUNT ||
        (unsigned)m->bulldozing >= TT_BULLDOZING_COUNT || (unsigned)m->slip_sinkage >= TT_SLIP_SINKAGE_COUNT ||
        (unsigned)m->wall_friction >= TT_WALL_FRICTION_COUNT) {
        tt_error_set(err, "model has an unknown pressure distribution, exit angle, theta_m "
                          "reference, base shear, braking, lateral shear, bulldozing, slip_sinkage or wall_friction "
                          "setting");
        return TT_ERR_INVALID;
    }
    if ((unsigned)m->math >= TT_MATH_COUNT || !tt_vm_for(m->math)) {
        char paths[128];
        available_paths(paths, sizeof paths);
        tt_error_set(err, "math = %s is not available with this CPU and build (available: %s)",
                     tt_choice_name(&tt_choice_math, (int)m->math), paths);
        return TT_ERR_INVALID;
    }
    if ((m->tread != 0 && m->tread != 1) || (m->pneumatic != 0 && m->pneumatic != 1)) {
        tt_error_set(err, "tread = %d and pneumatic = %d must each be 0 or 1", m->tread,
                     m->pneumatic);
        return TT_ERR_INVALID;
    }
    const tt_status st = tt_param_check_all(params, sizeof params / sizeof params[0], m, err);
    return st == TT_OK ? check_combination(m, err) : st;
}

/* Contact evaluation: the inputs checked, the shape set up (angles, exit,
 * maximum-stress angle), the rigid or pneumatic resultants, and the
 * public entry points (MODEL.md sections 4-9). */
#include <math.h>
#include "base/constants.h"
#include <string.h>

#include "base/error.h"
#include "contact/pneumatic.h"
#include "contact/max_stress_angle.h"
#include "contact/slip.h"
#include "contact/side_wall.h"
#include "contact/stress.h"
#include "numerics/vector_math.h"

static tt_status check_inputs(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              double z0, double slip, tt_error *err)
{
    tt_status st = tt_terrain_validate(soil, err);
    if (st == TT_OK)
        st = tt_tyre_validate(tyre, err);
    if (st == TT_OK)
        st = tt_model_validate(model, err);
    if (st != TT_OK)
        return st;
    const int reads_return = model->pressure == TT_PRESSURE_BEKKER_RETURN || model->exit == TT_EXIT_RETURN;
    if (reads_return && (isnan(soil->k0) || isnan(soil->Au))) {
        tt_error_set(err, "the terrain gives no %s (elastic unloading), which %s reads: give k0 and "
                          "Au, or %s",
                     isnan(soil->k0) ? "k0" : "Au",
                     model->pressure == TT_PRESSURE_BEKKER_RETURN ? "pressure = bekker-return" : "exit = return",
                     model->pressure == TT_PRESSURE_BEKKER_RETURN
                         ? "use pressure = bekker-front, or wong-reece with exit = none, lambda or angle"
                         : "choose exit = none, lambda or angle");
        return TT_ERR_INVALID;
    }
    const int reads_shift = model->pressure == TT_PRESSURE_WONG_REECE && model->theta_m != TT_THETA_M_FIXED &&
                            !(model->braking == TT_BRAKING_TOWED && slip < 0.0);
    if (reads_shift && (isnan(soil->c1) || isnan(soil->c2))) {
        tt_error_set(err, "the terrain gives no %s (Wong-Reece theta_m = (c1 + c2 i) ...), which "
                          "theta_m = %s reads: give it, or fix the angle (theta_m = fixed)",
                     isnan(soil->c1) ? "c1" : "c2", tt_theta_m_reference_name(model->theta_m));
        return TT_ERR_INVALID;
    }
    if (!(z0 > 0.0 && z0 <= tyre->radius)) {
        tt_error_set(err, "hub sinkage z0 = %g m is outside (0, %g] m (0 < z0 <= radius)", z0,
                     tyre->radius);
        return TT_ERR_DOMAIN;
    }
    if (!(slip >= -1.0 && slip <= 1.0)) {
        tt_error_set(err, "slip = %g is outside [-1, 1]", slip);
        return TT_ERR_DOMAIN;
    }
    return TT_OK;
}

double tt_terrain_state_surface(const tt_terrain *soil, const tt_terrain_state *state)
{
    const double ku = soil->k0 + soil->Au * state->loaded_depth;
    return ku > 0.0 ? fmax(0.0, state->loaded_depth - state->loaded_pressure / ku) : 0.0;
}

/* A rutted soil's reload line into the shape (MODEL.md 6: Wong's line). */
static tt_status set_rut(const tt_terrain *soil, const tt_terrain_state *state, tt_shape *s, tt_error *err)
{
    if (!(state->loaded_depth >= 0.0 && state->loaded_depth < 1e3) ||
        !(state->loaded_pressure >= 0.0 && state->loaded_pressure < 1e12)) {
        tt_error_set(err, "terrain state: loaded depth %g m and pressure %g Pa must be finite and >= 0",
                     state->loaded_depth, state->loaded_pressure);
        return TT_ERR_INVALID;
    }
    if (isnan(soil->k0) || isnan(soil->Au)) {
        tt_error_set(err, "the terrain gives no %s (elastic unloading), which a rutted soil reloads along: "
                          "give k0 and Au", isnan(soil->k0) ? "k0" : "Au");
        return TT_ERR_INVALID;
    }
    if (state->loaded_depth == 0.0 || state->loaded_pressure == 0.0)
        return TT_OK; /* nothing was loaded: virgin soil */
    s->rutted = 1;
    s->rut_surface = tt_terrain_state_surface(soil, state);
    s->reload_depth = state->loaded_depth - s->rut_surface;
    s->reload_k = state->loaded_pressure / s->reload_depth;
    s->reload_pu = state->loaded_pressure;
    return TT_OK;
}

/* theta_r by the model's exit rule (MODEL.md 6), capped at theta_f. */
static double exit_angle(const tt_model *model, double z0, tt_shape *s)
{
    double theta_r = 0.0;
    if (model->pressure == TT_PRESSURE_BEKKER_FRONT)
        return 0.0;
    if (model->exit == TT_EXIT_LAMBDA) {
        theta_r = acos(1.0 - model->lambda * z0 / s->r);
    } else if (model->exit == TT_EXIT_RETURN) {
        const double pu = tt_shape_pressure_at_depth(s, z0);
        const double ku = s->k0 + s->Au * (z0 + s->rut_surface); /* k_u of the total depth */
        const double ze = ku > 0.0 ? fmax(0.0, z0 - pu / ku) : 0.0;
        const double cr = s->cos_f + ze / s->r;
        theta_r = cr >= 1.0 ? 0.0 : acos(cr);
        s->exit_capped = ze <= 0.0;
    } else if (model->exit == TT_EXIT_ANGLE) {
        theta_r = model->exit_angle;
        s->exit_capped = theta_r > s->theta_f;
    }
    return fmin(theta_r, s->theta_f);
}

/* The sinkage exponent at slip and lateral slip (and what follows from it). */
static void set_exponent(tt_shape *s, const tt_terrain *soil, double slip, double lateral)
{
    s->n = tt_terrain_exponent(soil, slip);
    if (soil->law == TT_LAW_BEKKER_SLIP && lateral > 0.0 && !isnan(soil->ny))
        s->n += soil->ny * lateral; /* the wheel digs in as it slides sideways */
    s->lug_pressure_factor = pow((s->r + s->t) / s->r, s->n);
    /* node grading u^beta at an edge where p ~ x^n: the integrand then
     * behaves like u^(beta (n+1) - 1); beta = 4 keeps that smooth for the
     * small exponents of the clays */
    s->grading = s->n < 0.45 ? 4 : 3;
}

static tt_status shape_setup(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                             const tt_terrain_state *state, double z0, double slip, double beta, double n_slip,
                             double n_lateral, tt_shape *s, tt_error *err)
{
    tt_status st = check_inputs(soil, tyre, model, z0, slip, err);
    if (st != TT_OK)
        return st;
    memset(s, 0, sizeof *s);
    st = tt_terrain_pressure_coefficient(soil, tyre->width, &s->k, err);
    if (st == TT_OK && state)
        st = set_rut(soil, state, s, err);
    if (st != TT_OK)
        return st;
    s->model = model;
    s->vm = tt_vm_for(model->math);
    s->c = soil->c;
    s->tan_phi = tan(soil->phi);
    s->K = soil->K;
    s->k0 = soil->k0;
    s->Au = soil->Au;
    s->r = tyre->radius;
    s->b = tyre->width;
    s->tread = model->tread;
    s->t = model->tread ? tyre->lug_height : 0.0;
    s->a = tyre->lug_fraction;
    s->mu = tyre->lug_friction;
    set_exponent(s, soil, n_slip, n_lateral);
    s->locked = slip <= -1.0;
    s->kappa = s->locked ? INFINITY : tt_slip_speed_ratio(slip);
    s->z0 = z0;
    s->cos_f = 1.0 - z0 / s->r;
    s->sin_f = sqrt(z0 / s->r * (2.0 - z0 / s->r));
    s->theta_f = acos(s->cos_f);
    s->r_star = s->r;

    const double theta_r = exit_angle(model, z0, s);
    s->theta_r = theta_r;
    s->lo = -theta_r;
    if (model->pressure == TT_PRESSURE_WONG_REECE)
        tt_shape_set_theta_m(s, soil, model, slip, beta);
    tt_shape_update_return(s);
    return TT_OK;
}

/* Combined slip (docs/steering.md); beta = 0 leaves the shape as it was. */
static tt_status set_slip_angle(const tt_terrain *soil, const tt_model *model, double beta, tt_shape *s,
                                tt_error *err)
{
    if (!(fabs(beta) <= TT_SLIP_ANGLE_MAX_DEG * TT_PI / 180.0)) {
        tt_error_set(err, "slip angle = %g rad (%g deg) is outside [-%g, %g] deg", beta, beta * 180.0 / TT_PI,
                     TT_SLIP_ANGLE_MAX_DEG, TT_SLIP_ANGLE_MAX_DEG);
        return TT_ERR_DOMAIN;
    }
    if (beta == 0.0)
        return TT_OK;
    s->lateral = 1;
    s->isotropic = model->lateral_shear == TT_LATERAL_SHEAR_ISOTROPIC;
    s->tan_beta = tan(beta);
    s->Ky = soil->Ky > 0.0 ? soil->Ky : soil->K; /* 0 or NaN: K */
    s->side_wall = model->bulldozing;
    return tt_side_wall_setup(s, soil, err);
}

/* F_y, M_z and the side wall's share: its bulldozing pushed against the
 * lateral motion and, with wall_friction, the wedge sliding along the wall
 * (at y = b/2 on the leading side) against the travel along the heading. */
static void add_lateral(const tt_shape *s, const tt_model *model, const tt_resultants *res, tt_contact *c)
{
    const double side = s->tan_beta > 0.0 ? -1.0 : 1.0;
    c->bulldozing = side * res->side_F;
    c->Fy = s->b * res->Fy + c->bulldozing;
    c->Mz = s->b * res->Mz + side * res->side_M;
    if (model->wall_friction == TT_WALL_FRICTION_SOIL) {
        const double friction = s->tan_phi * res->side_F;
        c->DP -= friction;
        c->compaction += friction;
        c->Mz -= side * 0.5 * s->b * friction;
    }
}

static tt_status evaluate(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                          const tt_kinematics *kin, tt_shape *s, tt_contact *out, tt_error *err)
{
    const double z0 = kin->hub_sinkage, slip = kin->slip, r_star_guess = kin->r_star_guess;
    if (!(r_star_guess >= 0.0) || !isfinite(r_star_guess)) {
        tt_error_set(err, "r* guess = %g m must be 0 (none) or a finite radius", r_star_guess);
        return TT_ERR_INVALID;
    }
    if (!(kin->r_star_slope <= 0.0) || !isfinite(kin->r_star_slope)) {
        tt_error_set(err, "r* slope = %g must be 0 (none) or a previous answer's r_star_slope (< 0)",
                     kin->r_star_slope);
        return TT_ERR_INVALID;
    }
    if (kin->has_lateral_slip && !isfinite(kin->lateral_slip)) {
        tt_error_set(err, "lateral slip v_y / (r omega) = %g must be finite", kin->lateral_slip);
        return TT_ERR_INVALID;
    }
    tt_status st = shape_setup(soil, tyre, model, kin->terrain_state, z0, slip, kin->slip_angle,
                               tt_exponent_slip(model, kin), tt_lateral_slip_ratio(kin), s, err);
    if (st == TT_OK)
        st = set_slip_angle(soil, model, kin->slip_angle, s, err);
    s->lateral_given = kin->has_lateral_slip;
    s->lateral_rate = kin->lateral_slip;
    if (st != TT_OK)
        return st;

    tt_resultants res;
    tt_pneumatic_answer answer = {0, 1, 0.0, s->r};
    if (model->pneumatic)
        st = tt_pneumatic_solve(s, tyre->stiffness, r_star_guess, kin->r_star_slope, &res, &answer);
    else
        tt_shape_integrate(s, &res);
    if (st < 0) {
        tt_error_set(err, "the pneumatic iteration lost its bracket at z0 = %g m, slip = %g", z0, slip);
        return st;
    }
    tt_contact c;
    memset(&c, 0, sizeof c); /* the padding too: results compare byte for byte */
    c.W = s->b * res.W;
    c.DP = s->b * res.DP;
    c.M = s->b * res.M;
    c.thrust = s->b * res.thrust;
    c.compaction = s->b * res.compaction;
    if (s->lateral)
        add_lateral(s, model, &res, &c);
    c.contact_area = s->b * res.area;
    c.theta_f = s->theta_f;
    c.theta_r = s->theta_r;
    c.theta_m = s->theta_m;
    c.r_star = s->r_star;
    c.r_star_slope = answer.slope;
    c.r_star_root = answer.root;
    c.passes = answer.passes;
    c.converged = answer.converged;
    c.exit_capped = s->exit_capped;
    c.deflection = model->pneumatic ? fmax(c.W, 0.0) / tyre->stiffness : 0.0;
    tt_shape_profile_metrics(s, &c.soil_sinkage, &c.contact_length);
    const double check[] = {c.W,      c.DP,           c.M,          c.thrust,         c.compaction, c.Fy,
                            c.Mz,     c.contact_area, c.r_star,     c.soil_sinkage,   c.contact_length,
                            c.r_star_root};
    for (size_t i = 0; i < sizeof check / sizeof check[0]; ++i) {
        if (!isfinite(check[i])) {
            tt_error_set(err, "non-finite result at z0 = %g m, slip = %g", z0, slip);
            return TT_ERR_NONFINITE;
        }
    }
    *out = c;
    return st;
}

tt_kinematics tt_kinematics_at(double z0, double slip)
{
    const tt_kinematics kin = {z0, slip, 0.0, 0.0, 0.0, NULL, 0.0, 0.0, 0};
    return kin;
}

tt_status tt_contact_evaluate(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              const tt_kinematics *kin, tt_contact *out, tt_error *err)
{
    if (kin->ground_slope != 0.0) {
        tt_error_set(err, "ground slope %g rad must be 0: the contact works in the ground frame, a slope "
                          "enters through the normal load (terratyre/gradeability.h)",
                     kin->ground_slope);
        return TT_ERR_INVALID;
    }
    tt_shape s;
    return evaluate(soil, tyre, model, kin, &s, out, err);
}

tt_status tt_contact_eval(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                          double z0, double slip, tt_contact *out, tt_error *err)
{
    const tt_kinematics kin = tt_kinematics_at(z0, slip);
    return tt_contact_evaluate(soil, tyre, model, &kin, out, err);
}

tt_status tt_contact_eval_warm(const tt_terrain *soil, const tt_tyre *tyre,
                               const tt_model *model, double z0, double slip,
                               double r_star_guess, tt_contact *out, tt_error *err)
{
    tt_kinematics kin = tt_kinematics_at(z0, slip);
    kin.r_star_guess = r_star_guess;
    return tt_contact_evaluate(soil, tyre, model, &kin, out, err);
}

tt_status tt_contact_distribution(const tt_terrain *soil, const tt_tyre *tyre,
                                  const tt_model *model, double z0, double slip, size_t count,
                                  tt_stress_sample *samples, tt_contact *out, tt_error *err)
{
    const tt_kinematics kin = tt_kinematics_at(z0, slip);
    return tt_contact_distribution_at(soil, tyre, model, &kin, count, samples, out, err);
}

tt_status tt_contact_distribution_at(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                     const tt_kinematics *kin, size_t count, tt_stress_sample *samples,
                                     tt_contact *out, tt_error *err)
{
    if (kin->ground_slope != 0.0 || kin->r_star_guess != 0.0) {
        tt_error_set(err, "a distribution takes no ground slope (%g rad) and no r* guess (%g m)",
                     kin->ground_slope, kin->r_star_guess);
        return TT_ERR_INVALID;
    }
    if (count < 2 || !samples) {
        tt_error_set(err, "a distribution needs at least 2 sample points (got %zu)", count);
        return TT_ERR_CAPACITY;
    }
    tt_shape s;
    tt_contact c;
    const tt_status st = evaluate(soil, tyre, model, kin, &s, &c, err);
    if (st < 0)
        return st;
    for (size_t i = 0; i < count; ++i) {
        const double theta =
            i + 1 == count ? s.theta_f : s.lo + (s.theta_f - s.lo) * (double)i / (double)(count - 1);
        tt_point pt;
        tt_stress_at(&s, theta, &pt);
        tt_stress_sample *x = &samples[i];
        x->theta = theta;
        x->radius = pt.R;
        x->depth = fmax(0.0, pt.z);
        x->pressure = pt.p;
        x->shear = pt.tau;
        x->lug_pressure = pt.p_lug;
        x->lug_shear = pt.tau_lug;
        x->lateral_shear = pt.tau_y;
        x->lug_lateral_shear = pt.tau_lug_y;
        const double values[] = {x->radius,       x->depth,         x->pressure,     x->shear,
                                 x->lug_pressure, x->lug_shear,     x->lateral_shear, x->lug_lateral_shear};
        for (size_t k = 0; k < sizeof values / sizeof values[0]; ++k)
            if (!isfinite(values[k])) {
                tt_error_set(err, "the stress at theta = %.6g deg is not finite (the terrain's values "
                                  "give pressures beyond double precision)", theta * 180.0 / TT_PI);
                return TT_ERR_NONFINITE;
            }
    }
    *out = c;
    return st;
}

double tt_tractive_efficiency(const tt_contact *contact, double slip, double radius)
{
    if (isnan(contact->M) || isnan(contact->DP)) /* an answer that does not exist */
        return NAN;
    if (!(contact->M > 0.0) || slip < 0.0)
        return 0.0;
    return contact->DP * (1.0 - slip) * radius / contact->M;
}

unsigned tt_contact_flags(const tt_contact *contact, double slip, double radius)
{
    return (contact->exit_capped ? TT_FLAG_EXIT_CAPPED : 0u) |
           (tt_tractive_efficiency(contact, slip, radius) > 1.0 ? TT_FLAG_EFFICIENCY_ABOVE_1 : 0u);
}

const char *tt_contact_flags_text(unsigned flags)
{
    static const char *const text[4] = {"", "exit_capped", "efficiency_above_1", "exit_capped;efficiency_above_1"};
    return text[flags & 3u];
}

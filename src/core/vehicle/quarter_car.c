/* Quarter car (MODEL.md section 11): the equations of motion over the
 * contact forces, and the outputs at a state.  Their integration is in
 * quarter_car_run.c.  The work and loss integrals are carried as extra
 * states, so the energy books are closed by the same integrator that moves
 * the car. */
#include "terratyre/quarter_car.h"
#include "base/constants.h"

#include <math.h>
#include <string.h>

#include "terratyre/path.h"

#include "base/error.h"
#include "vehicle/quarter_car_model.h"
#include "vehicle/warm_predictor.h"
#include "vehicle/torque_input.h"


tt_status tt_quarter_car_validate(const tt_quarter_car *qc, tt_error *err)
{
    tt_status st = tt_terrain_validate(qc->soil, err);
    if (st == TT_OK)
        st = tt_tyre_validate(qc->tyre, err);
    if (st == TT_OK)
        st = tt_model_validate(qc->model, err);
    if (st == TT_OK)
        st = tt_vehicle_validate(&qc->vehicle, err);
    if (st == TT_OK)
        st = tt_torque_validate(&qc->torque, err);
    if (st == TT_OK && qc->path)
        st = tt_path_validate(qc->path, 1.0, err);
    if (st != TT_OK)
        return st;
    if ((unsigned)qc->mode > TT_QC_HORIZONTAL || (unsigned)qc->wheel_torque > TT_WHEEL_TORQUE_FX_R) {
        tt_error_set(err, "unknown quarter-car mode or wheel torque setting");
        return TT_ERR_INVALID;
    }
    if (!(fabs(qc->ground_slope) < 0.5 * TT_PI)) {
        tt_error_set(err, "ground slope = %g rad must lie within (-pi/2, pi/2)", qc->ground_slope);
        return TT_ERR_INVALID;
    }
    if (!(qc->horizontal_gain >= 0.0) || !isfinite(qc->horizontal_gain) ||
        !(qc->horizontal_sinkage >= 0.0 && qc->horizontal_sinkage <= qc->tyre->radius)) {
        tt_error_set(err, "horizontal gain = %g N must be >= 0 and horizontal sinkage = %g m in [0, r]",
                     qc->horizontal_gain, qc->horizontal_sinkage);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

void tt_qc_init(tt_qc_state *state, double v0, double omega0)
{
    memset(state, 0, sizeof *state);
    state->y[TT_QC_V] = v0;
    state->y[TT_QC_OMEGA] = omega0;
}

double tt_slip_from_speeds(double v, double omega, double radius, double slip_speed)
{
    /* (r omega - v) over the larger speed: 1 - v/(r omega) when driving,
     * r omega / v - 1 when braking (MODEL.md 4); never below slip_speed */
    const double rw = radius * omega;
    const double scale = fmax(fmax(fabs(rw), fabs(v)), slip_speed);
    const double slip = (rw - v) / scale;
    return fmin(1.0, fmax(-1.0, slip));
}

double tt_qc_slip(const tt_quarter_car *qc, double v, double omega)
{
    return tt_slip_from_speeds(v, omega, qc->tyre->radius, qc->vehicle.slip_speed);
}

double tt_qc_torque(const tt_quarter_car *qc, double t, const double *y)
{
    return tt_torque_value(&qc->torque, t, y[TT_QC_SLIP_INTEGRAL],
                           tt_qc_slip(qc, y[TT_QC_V], y[TT_QC_OMEGA]));
}


/* The contact on one soil at hub depth z below the local surface (in a
 * rut: below the rut's surface on that soil). */
static tt_status contact_on(const tt_quarter_car *qc, const tt_terrain *soil, double z, double slip,
                            const tt_qc_warm *warm, tt_contact *c, tt_error *err)
{
    tt_kinematics kin = tt_kinematics_at(z, slip);
    kin.r_star_guess = warm->r_star;
    kin.r_star_slope = warm->r_star > 0.0 ? warm->slope : 0.0;
    if (qc->path && qc->path->has_rut) {
        kin.terrain_state = &qc->path->rut;
        kin.hub_sinkage = z - tt_terrain_state_surface(soil, &qc->path->rut);
        if (!(kin.hub_sinkage > 0.0)) { /* above the rut's floor: no contact */
            memset(c, 0, sizeof *c);
            return TT_OK;
        }
    }
    return tt_contact_evaluate(soil, qc->tyre, qc->model, &kin, c, err);
}

/* a (1 - w) + b w, field by field over the resultants the car reads */
static void blend(tt_contact *a, const tt_contact *b, double w)
{
    double *fa[] = {&a->W, &a->DP, &a->M, &a->thrust, &a->compaction, &a->theta_f, &a->theta_r,
                    &a->theta_m, &a->soil_sinkage, &a->contact_length, &a->contact_area};
    const double fb[] = {b->W, b->DP, b->M, b->thrust, b->compaction, b->theta_f, b->theta_r,
                         b->theta_m, b->soil_sinkage, b->contact_length, b->contact_area};
    for (size_t i = 0; i < sizeof fb / sizeof fb[0]; ++i)
        *fa[i] += w * (fb[i] - *fa[i]);
}

/* The contact under the hub at x: the patch's soil, blended with the
 * neighbouring patch over the contact length around a boundary, so the
 * forces change continuously (at the boundary itself half of each). */
static tt_status path_contact(const tt_quarter_car *qc, double x, double z, double slip, const tt_qc_warm *warm,
                              tt_contact *c, tt_error *err)
{
    const tt_path *p = qc->path;
    const int k = p ? tt_path_patch(p, x) : -1;
    const tt_terrain *here = k >= 0 ? &p->soils[k] : qc->soil;
    tt_status st = contact_on(qc, here, z, slip, warm, c, err);
    if (st < 0 || !p || p->soil_count == 0)
        return st;
    const double half = 0.5 * c->contact_length;
    int other = -2;
    double w = 0.0;
    if (k >= 0 && x - p->soil_start[k] < half) { /* just past the boundary into patch k */
        other = k - 1;
        w = 0.5 - (x - p->soil_start[k]) / (2.0 * half);
    } else if (k + 1 < p->soil_count && p->soil_start[k + 1] - x < half) { /* nearing the next one */
        other = k + 1;
        w = 0.5 - (p->soil_start[k + 1] - x) / (2.0 * half);
    }
    if (other == -2 || !(w > 0.0))
        return st;
    tt_contact c2;
    const tt_status st2 = contact_on(qc, other >= 0 ? &p->soils[other] : qc->soil, z, slip, warm, &c2, err);
    if (st2 < 0)
        return st2;
    blend(c, &c2, w);
    return st > st2 ? st : st2;
}

double tt_qc_hub_depth(const tt_quarter_car *qc, const double *y, double *cos_a, double *sin_a)
{
    double unused_cos, unused_sin;
    cos_a = cos_a ? cos_a : &unused_cos;
    sin_a = sin_a ? sin_a : &unused_sin;
    *cos_a = 1.0;
    *sin_a = 0.0;
    if (!qc->path || qc->path->kind == TT_PROFILE_FLAT)
        return y[TT_QC_XW];
    /* The hub stands r - x_w above the datum; the rim (or the substitute
     * circle, whose hub sinkage is measured the same way) reaches r below
     * it towards the nearest ground point. */
    const double r = qc->tyre->radius;
    return r - tt_path_clearance(qc->path, y[TT_QC_X], r - y[TT_QC_XW], r, sin_a, cos_a);
}

/* F_z, F_x and M_y from the soil at the state (none in the air).  On a
 * path the hub's depth is taken normal to the local surface and the soil's
 * normal and tangential forces are turned by its slope. */
static tt_status soil_forces(const tt_quarter_car *qc, double t, const double *y, tt_qc_warm *warm, tt_qc_forces *f,
                             tt_qc_counters *count, tt_error *err)
{
    const double r = qc->tyre->radius;
    double cos_a, sin_a;
    const double xw = tt_qc_hub_depth(qc, y, &cos_a, &sin_a);
    if (qc->mode == TT_QC_HORIZONTAL) {
        f->Fx = qc->horizontal_gain * f->slip;
        f->My = f->Fx * r;
    } else if (xw > 0.0) {
        if (!(xw <= r)) {
            tt_error_set(err, "hub sinkage %g m passed the tyre radius at t = %g s", xw, t);
            return TT_IMMOBILISED;
        }
        const double predicted = warm->recent ? tt_warm_predict(warm->recent, xw, f->slip) : 0.0;
        if (predicted > r && fabs(predicted - warm->r_star) < 0.01 * r) /* a wild fit keeps the last answer */
            warm->r_star = predicted;
        const tt_status st = path_contact(qc, y[TT_QC_X], xw, f->slip, warm, &f->contact, err);
        if (st < 0)
            return st;
        if (count) {
            count->contact_not_converged += st == TT_NOT_CONVERGED;
            count->pass_limit += f->contact.passes >= qc->model->pneumatic_max_passes;
            count->passes += f->contact.passes;
        }
        f->in_contact = 1;
        f->Fz = f->contact.W;
        /* The compaction resistance resists motion: below slip_speed it fades
         * to zero at standstill (and turns for backward motion), so a wheel
         * spinning with negative drawbar pull stalls the car instead of
         * driving it backwards.  DP = thrust - compaction above that. */
        const double v_now = y[TT_QC_V];
        const double moving = fmin(1.0, fmax(-1.0, v_now / qc->vehicle.slip_speed));
        f->Fx = f->contact.thrust - f->contact.compaction * moving;
        /* F_x r: the tangential force at the rim (the normal force passes
         * through the hub), with the faded compaction resistance */
        f->My = qc->wheel_torque == TT_WHEEL_TORQUE_SHEAR ? f->contact.M : f->Fx * r;
        if (sin_a != 0.0) { /* normal and tangential forces into the car's axes */
            const double N = f->Fz, T = f->Fx;
            f->Fx = T * cos_a - N * sin_a;
            f->Fz = T * sin_a + N * cos_a;
        }
        if (f->contact.r_star > r) {
            warm->r_star = f->contact.r_star_root;
            warm->slope = f->contact.r_star_slope;
            if (warm->recent)
                tt_warm_record(warm->recent, xw, f->slip, warm->r_star);
        }
    }
    return TT_OK;
}

/* Right-hand side.  warm is the warm start, updated; counts what the
 * contact evaluation could not converge. */
tt_status tt_qc_derivatives(const tt_quarter_car *qc, double t, const double *y, tt_qc_warm *warm,
                            double *dy, tt_qc_forces *f, tt_qc_counters *count, tt_error *err)
{
    const tt_vehicle *veh = &qc->vehicle;
    memset(f, 0, sizeof *f);
    f->slip = qc->mode == TT_QC_VERTICAL ? 0.0 : tt_qc_slip(qc, y[TT_QC_V], y[TT_QC_OMEGA]);
    const tt_status st = soil_forces(qc, t, y, warm, f, count, err);
    if (st != TT_OK)
        return st;
    const double v = y[TT_QC_V], w = y[TT_QC_OMEGA];
    const double vw = y[TT_QC_VW], vq = y[TT_QC_VQ];
    const double mass = veh->body_mass + veh->wheel_mass;
    f->drag = 0.5 * veh->air_density * veh->frontal_area * veh->drag_coefficient * v * fabs(v);
    f->torque = tt_torque_value(&qc->torque, t, y[TT_QC_SLIP_INTEGRAL], f->slip);

    /* on a slope the along-ground and normal parts of gravity */
    const double g_along = veh->gravity * sin(qc->ground_slope), g_normal = veh->gravity * cos(qc->ground_slope);
    memset(dy, 0, TT_QC_STATES * sizeof dy[0]);
    if (qc->mode != TT_QC_VERTICAL) {
        dy[TT_QC_X] = v;
        dy[TT_QC_V] = (f->Fx - f->drag) / mass - g_along;
        dy[TT_QC_OMEGA] = (f->torque - f->My) / veh->inertia;
    } else {
        f->torque = 0.0; /* no spin; over a path it rolls at its speed */
        dy[TT_QC_X] = qc->path ? v : 0.0;
    }
    if (qc->mode != TT_QC_HORIZONTAL) {
        const double stretch = y[TT_QC_XW] - y[TT_QC_XQ];
        dy[TT_QC_XW] = vw;
        dy[TT_QC_VW] = (veh->wheel_mass * g_normal - f->Fz - veh->spring * stretch -
                        veh->damper * (vw - vq)) / veh->wheel_mass;
        dy[TT_QC_XQ] = vq;
        dy[TT_QC_VQ] = (veh->body_mass * g_normal + veh->spring * stretch -
                        veh->damper * (vq - vw)) / veh->body_mass;
    }
    if (qc->torque.kind == TT_TORQUE_TRACTION) {
        /* conditional integration: no wind-up while the torque is saturated */
        const double e = qc->torque.target_slip - f->slip;
        const double demand = tt_torque_demand(&qc->torque, y[TT_QC_SLIP_INTEGRAL], f->slip);
        const int saturated = (demand >= qc->torque.limit && e > 0.0) || (demand <= 0.0 && e < 0.0);
        dy[TT_QC_SLIP_INTEGRAL] = saturated ? 0.0 : e;
    }
    dy[TT_QC_W_TORQUE] = f->torque * (qc->mode == TT_QC_VERTICAL ? 0.0 : w);
    dy[TT_QC_W_GRAVITY] = g_normal * (veh->wheel_mass * dy[TT_QC_XW] + veh->body_mass * dy[TT_QC_XQ]) -
                          g_along * mass * dy[TT_QC_X];
    dy[TT_QC_E_DRAG] = f->drag * dy[TT_QC_X];
    dy[TT_QC_E_DAMPER] = veh->damper * (dy[TT_QC_XW] - dy[TT_QC_XQ]) * (dy[TT_QC_XW] - dy[TT_QC_XQ]);
    dy[TT_QC_E_SOIL] = qc->mode == TT_QC_VERTICAL ? f->Fz * vw
                                                  : f->My * w - f->Fx * v + f->Fz * dy[TT_QC_XW];
    for (int i = 0; i < TT_QC_STATES; ++i) {
        if (!isfinite(dy[i])) {
            tt_error_set(err, "the state derivative is not finite at t = %g s", t);
            return TT_ERR_NONFINITE;
        }
    }
    return TT_OK;
}

int tt_qc_finite_state(const double *y)
{
    for (int i = 0; i < TT_QC_STATES; ++i)
        if (!isfinite(y[i]))
            return 0;
    return 1;
}

tt_status tt_qc_check_immobilised(const tt_quarter_car *qc, const tt_qc_state *s, tt_error *err)
{
    const double limit = qc->model->sinkage_limit * qc->tyre->radius;
    const double depth = tt_qc_hub_depth(qc, s->y, NULL, NULL);
    if (qc->mode != TT_QC_HORIZONTAL && depth > limit) {
        tt_error_set(err, "immobilised at t = %.6g s: hub sinkage %.6g m passed the limit %.6g m "
                          "(speed %.6g m/s); the limit is the model setting sinkage_limit = %g "
                          "of the radius, which can be raised up to 1 (--sinkage-limit F, "
                          "[model] sinkage_limit)",
                     s->t, depth, limit, s->y[TT_QC_V], qc->model->sinkage_limit);
        return TT_IMMOBILISED;
    }
    return TT_OK;
}

tt_status tt_qc_output_at(const tt_quarter_car *qc, const tt_qc_state *state, tt_qc_output *out,
                          tt_error *err)
{
    double dy[TT_QC_STATES];
    tt_qc_warm warm = {state->r_star, state->r_star_slope, NULL};
    tt_qc_forces f;
    const tt_status st = tt_qc_derivatives(qc, state->t, state->y, &warm, dy, &f, NULL, err);
    if (st != TT_OK)
        return st;
    const double *y = state->y;
    const tt_vehicle *veh = &qc->vehicle;
    memset(out, 0, sizeof *out);
    out->t = state->t;
    out->x = y[TT_QC_X];
    out->v = y[TT_QC_V];
    out->omega = y[TT_QC_OMEGA];
    out->slip = f.slip;
    out->hub_sinkage = qc->mode == TT_QC_HORIZONTAL ? qc->horizontal_sinkage : tt_qc_hub_depth(qc, y, NULL, NULL);
    out->soil_sinkage = f.in_contact ? f.contact.soil_sinkage : 0.0;
    out->body_position = y[TT_QC_XQ];
    out->Fz = f.Fz;
    out->Fx = f.Fx;
    out->My = f.My;
    out->torque = f.torque;
    out->theta_f = f.contact.theta_f;
    out->theta_r = f.contact.theta_r;
    out->efficiency = f.in_contact ? tt_tractive_efficiency(&f.contact, f.slip, qc->tyre->radius) : 0.0;
    out->in_contact = f.in_contact;
    out->patch = qc->path ? tt_path_patch(qc->path, y[TT_QC_X]) : -1;
    if (qc->path) {
        double dh;
        tt_path_height(qc->path, y[TT_QC_X], &out->ground, &dh);
    }
    /* the rut left behind: the rim's depth at the exit angle (rigid) */
    out->rut = f.in_contact ? fmax(0.0, f.contact.soil_sinkage - qc->tyre->radius * (1.0 - cos(f.contact.theta_r))) : 0.0;
    const double mass = veh->body_mass + veh->wheel_mass;
    out->kinetic = 0.5 * (mass * y[TT_QC_V] * y[TT_QC_V] + veh->inertia * y[TT_QC_OMEGA] * y[TT_QC_OMEGA] +
                          veh->wheel_mass * y[TT_QC_VW] * y[TT_QC_VW] + veh->body_mass * y[TT_QC_VQ] * y[TT_QC_VQ]);
    const double stretch = y[TT_QC_XW] - y[TT_QC_XQ];
    out->spring = 0.5 * veh->spring * stretch * stretch;
    return TT_OK;
}

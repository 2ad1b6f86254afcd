/* Load-balanced sinkage (MODEL.md section 10).
 *
 * W(z0) is not guaranteed monotone once return and the pneumatic stage are
 * on, so the root is bracketed from below: find a sinkage that carries less
 * than the load, then march up until one carries at least the load; the
 * first such bracket holds the smallest root the march resolves.  The march
 * aims each step at the load on a power law W ~ z^a through its last points,
 * never stepping farther than the plain march's growing factors.  Brent's
 * method then closes the bracket in log z on log(W / load), where the power
 * law is nearly a straight line.  Reaching the sinkage limit without a
 * bracket is an answer: the wheel is immobilised. */
#include <math.h>
#include <string.h>

#include "base/error.h"
#include "contact/pneumatic.h"
#include "numerics/roots.h"
#include "terratyre/sinkage.h"

typedef struct balance {
    const tt_terrain *soil;
    const tt_tyre *tyre;
    const tt_model *model;
    double load;
    tt_kinematics kin; /* slip, slip angle, terrain state */
    tt_contact last;
    double last_z, last_u; /* the last evaluation's sinkage, and log of it when Brent chose it */
    double prev_z, prev_r_star; /* the evaluation before: sinkage and r* (0: none) */
    int evaluations;
    tt_status failure; /* first error of an evaluation, TT_OK if none */
    tt_error *err;
    double max_load, max_load_sinkage;
} balance;

static double excess(double z, void *ctx)
{
    balance *bal = ctx;
    tt_contact c;
    /* the pneumatic iteration's start (a guess; it converges from any): the
     * first two evaluations take the circle that would carry the load at z,
     * later ones r* on the secant through the last two evaluations */
    const double r = bal->tyre->radius, r_last = bal->last.r_star;
    double guess = bal->evaluations > 0 && r_last > r ? r_last : 0.0;
    if (bal->evaluations <= 1 && bal->model->pneumatic) /* the circle that carries the load here */
        guess = tt_pneumatic_radius(r, bal->tyre->stiffness, bal->load, z);
    if (guess > 0.0 && bal->prev_r_star > r && bal->prev_z != bal->last_z) {
        const double ahead = r_last + (r_last - bal->prev_r_star) / (bal->last_z - bal->prev_z) * (z - bal->last_z);
        if (ahead > r && isfinite(ahead))
            guess = ahead;
    }
    tt_kinematics kin = bal->kin;
    kin.hub_sinkage = z;
    kin.r_star_guess = guess;
    kin.r_star_slope = guess > 0.0 ? bal->last.r_star_slope : 0.0;
    const tt_status st = tt_contact_evaluate(bal->soil, bal->tyre, bal->model, &kin, &c,
                                             bal->failure == TT_OK ? bal->err : NULL);
    bal->evaluations++;
    if (st < 0) {
        if (bal->failure == TT_OK)
            bal->failure = st;
        return NAN;
    }
    bal->prev_z = bal->last_z;
    bal->prev_r_star = bal->evaluations > 1 ? bal->last.r_star : 0.0;
    bal->last = c;
    bal->last_z = z;
    if (c.W > bal->max_load || bal->evaluations == 1) {
        bal->max_load = c.W;
        bal->max_load_sinkage = z;
    }
    return c.W - bal->load;
}

/* log(W / load) from W - load; a sinkage carrying nothing (or pulling up)
 * stays below every load. */
static double log_ratio(double excess_load, double load)
{
    return log(fmax((excess_load + load) / load, 1e-300));
}

static double log_excess(double u, void *ctx)
{
    balance *bal = ctx;
    const double z = exp(u);
    const double f = excess(z, bal);
    bal->last_u = u;
    return isnan(f) ? f : log_ratio(f, bal->load);
}

/* Bekker's small-sinkage closed form, a starting point for any law. */
static double closed_form_estimate(const tt_terrain *soil, const tt_tyre *tyre, double load)
{
    double k;
    if (tt_terrain_pressure_coefficient(soil, tyre->width, &k, NULL) != TT_OK)
        return 0.05 * tyre->radius;
    const double n = soil->n;
    const double base = 3.0 * load / ((3.0 - fmin(n, 2.9)) * tyre->width * k * sqrt(2.0 * tyre->radius));
    return pow(base, 2.0 / (2.0 * n + 1.0));
}

/* The next trial sinkage from z (carrying W), stepping toward the load:
 * where the power law W ~ z^a through z reaches it, 2 % beyond so the root
 * is straddled, but never farther than the plain march's factor `limit`
 * nor closer than 1 %.  a is the secant exponent of the last two points,
 * or Bekker's small-sinkage (2n + 1)/2 before there are two. */
static double next_trial(const balance *bal, double z, double W, double exponent, double limit, int up)
{
    const double ratio = W > 0.0 ? pow(bal->load / W, 1.0 / exponent) : limit;
    const double factor = up ? fmin(fmax(1.02 * ratio, 1.01), limit) : fmin(fmax(1.02 / ratio, 1.01), limit);
    return up ? z * factor : z / factor;
}

/* The exponent of W ~ z^a through two points, if they give a usable one. */
static double secant_exponent(double z1, double W1, double z2, double W2, double fallback)
{
    if (!(W1 > 0.0 && W2 > 0.0) || z1 == z2)
        return fallback;
    const double a = log(W2 / W1) / log(z2 / z1);
    return a > 0.05 && a < 20.0 ? a : fallback;
}

/* The root's bracket [z_lo, z_hi]: from below (a sinkage that carries less
 * than the load), then a march up to the first that carries it.  The steps
 * aim at the load on a power law through the last points, capped by the
 * plain march's growing factors.  TT_IMMOBILISED when the march reaches
 * z_max without one. */
static tt_status bracket(balance *bal, double start, double ratio, double z_floor, double z_max,
                         double *z_lo_out, double *f_lo_out, double *z_hi_out, double *f_hi_out)
{
    tt_error *err = bal->err;
    const double load = bal->load;
    const double bekker = (2.0 * fmin(bal->soil->n, 2.9) + 1.0) / 2.0;
    double exponent = isfinite(bekker) && bekker > 0.05 ? bekker : 1.5;
    double z_lo = start / ratio, f_lo = excess(z_lo, bal);
    if (bal->failure != TT_OK)
        return bal->failure;
    double step = ratio * ratio;
    while (f_lo >= 0.0) {
        if (z_lo <= z_floor) {
            tt_error_set(err, "load = %g N is carried at a hub sinkage below %g m; too small to "
                              "resolve", load, z_floor);
            return TT_ERR_DOMAIN;
        }
        const double z = fmax(next_trial(bal, z_lo, f_lo + load, exponent, step, 0), z_floor);
        const double f = excess(z, bal);
        if (bal->failure != TT_OK)
            return bal->failure;
        exponent = secant_exponent(z_lo, f_lo + load, z, f + load, exponent);
        z_lo = z;
        f_lo = f;
        step *= step;
    }
    step = ratio * ratio;
    double z_hi, f_hi;
    for (;;) {
        z_hi = fmin(next_trial(bal, z_lo, f_lo + load, exponent, step, 1), z_max);
        f_hi = excess(z_hi, bal);
        if (bal->failure != TT_OK)
            return bal->failure;
        if (f_hi >= 0.0)
            break;
        if (z_hi >= z_max) {
            tt_error_set(err,
                         "immobilised: the terrain carries at most %.6g N within the sinkage "
                         "limit %.4g m (load %.6g N); the limit is the model setting "
                         "sinkage_limit = %g of the radius, which can be raised up to 1 "
                         "(--sinkage-limit F, [model] sinkage_limit)",
                         bal->max_load, z_max, load, bal->model->sinkage_limit);
            return TT_IMMOBILISED;
        }
        exponent = secant_exponent(z_lo, f_lo + load, z_hi, f_hi + load, exponent);
        z_lo = z_hi;
        f_lo = f_hi;
        step *= step;
    }
    *z_lo_out = z_lo;
    *f_lo_out = f_lo;
    *z_hi_out = z_hi;
    *f_hi_out = f_hi;
    return TT_OK;
}

/* The answer at sinkage z from the last evaluation. */
static void fill(tt_sinkage *out, const balance *bal, double z)
{
    memset(out, 0, sizeof *out);
    out->z0 = z;
    out->contact = bal->last;
    out->evaluations = bal->evaluations;
    out->max_load = bal->max_load;
    out->max_load_sinkage = bal->max_load_sinkage;
}

tt_status tt_sinkage_solve(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                           double load, double slip, double guess, tt_sinkage *out,
                           tt_error *err)
{
    return tt_sinkage_solve_on(soil, tyre, model, NULL, load, slip, guess, out, err);
}

tt_status tt_sinkage_solve_on(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              const tt_terrain_state *state, double load, double slip, double guess,
                              tt_sinkage *out, tt_error *err)
{
    tt_kinematics kin = tt_kinematics_at(0.0, slip);
    kin.terrain_state = state;
    return tt_sinkage_solve_kin(soil, tyre, model, &kin, load, guess, out, err);
}

tt_status tt_sinkage_solve_kin(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                               const tt_kinematics *kin, double load, double guess, tt_sinkage *out,
                               tt_error *err)
{
    if (!(load > 0.0) || !isfinite(load)) {
        tt_error_set(err, "load = %g N must be a positive finite force", load);
        return TT_ERR_INVALID;
    }
    if (!(guess >= 0.0) || !isfinite(guess)) {
        tt_error_set(err, "sinkage guess = %g m must be 0 (none) or a positive length", guess);
        return TT_ERR_INVALID;
    }
    balance bal;
    memset(&bal, 0, sizeof bal);
    bal.soil = soil;
    bal.tyre = tyre;
    bal.model = model;
    bal.load = load;
    bal.kin = *kin;
    bal.failure = TT_OK;
    bal.last_u = NAN; /* no evaluation chosen by Brent yet */
    bal.err = err;
    /* validates every input once, at the first evaluation */
    const double z_max = model->sinkage_limit * tyre->radius;
    const double z_floor = 1e-9 * tyre->radius;
    const int warm = guess > 0.0;
    double start = warm ? guess : closed_form_estimate(soil, tyre, load);
    if (!(start > z_floor))
        start = z_floor;
    if (start > z_max)
        start = z_max;

    double z_lo, f_lo, z_hi, f_hi;
    const tt_status st = bracket(&bal, start, warm ? 1.01 : 1.25, z_floor, z_max, &z_lo, &f_lo, &z_hi, &f_hi);
    if (st != TT_OK) {
        if (st == TT_IMMOBILISED)
            fill(out, &bal, z_max);
        return st;
    }
    /* Brent in log z on log(W / load): near a power law, so its
     * interpolation lands in two or three evaluations */
    const tt_root_result root = tt_root_brent(log_excess, &bal, log(z_lo), log(z_hi), log_ratio(f_lo, load),
                                              log_ratio(f_hi, load), fmin(1e-14 * tyre->radius / z_lo, 1e-15),
                                              log1p(model->sinkage_tol), 200);
    if (bal.failure != TT_OK)
        return bal.failure;
    const double z = bal.last_u == root.x ? bal.last_z : exp(root.x);
    if (bal.last_z != z)
        excess(z, &bal);
    fill(out, &bal, z);
    /* the answer is judged by its residual, not by the bracket's width: W can
     * jump (a lug switch, phi near 90 deg), and Brent then closes on the jump */
    const double residual = out->contact.W - load;
    if (!root.converged || !(fabs(residual) <= model->sinkage_tol * load)) {
        tt_error_set(err, "load balance stopped after %d evaluations at z0 = %.9g m with W - load = "
                          "%.6g N (%.3g of the load; tolerance %.3g)",
                     bal.evaluations, z, residual, residual / load, model->sinkage_tol);
        return TT_NOT_CONVERGED;
    }
    if (!out->contact.converged) {
        tt_error_set(err, "the pneumatic iteration did not converge at the load-balanced sinkage");
        return TT_NOT_CONVERGED;
    }
    return TT_OK;
}

void tt_sinkage_unanswered(tt_sinkage *s)
{
    tt_contact *c = &s->contact;
    s->z0 = NAN;
    c->W = c->DP = c->M = c->thrust = c->compaction = NAN;
    c->theta_f = c->theta_r = c->theta_m = c->r_star = c->soil_sinkage = NAN;
    c->contact_length = c->contact_area = c->deflection = NAN;
    c->Fy = c->Mz = c->bulldozing = NAN;
    c->exit_capped = 0;
}

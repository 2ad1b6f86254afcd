/* Shear under combined slip: slip i along the wheel and slip angle beta
 * across it (docs/steering.md).
 *
 * The rim slides on the soil by j = R_e (a_x, a_y) per point, with
 * a_x the straight-ahead slip arc (MODEL.md 4) and a_y = kappa (theta_f -
 * theta) tan(beta), the lateral speed v tan(beta) over the time the point
 * has been in contact (Ishigami et al. 2007), on the same R_e as j_x (r on
 * the base, r + t on the lug tips).  The soil's stress on the wheel opposes
 * the sliding: +x for a_x > 0 (driving), -y for a_y > 0.
 *
 * isotropic:   |tau| = s_max (1 - exp(-|j| / K)) along -j, so the
 *              resultant never exceeds c + p tan(phi);
 * independent: tau_x = s_max (1 - exp(-|j_x| / K)), tau_y = s_max (1 -
 *              exp(-|j_y| / Ky)) each with its sign (Ishigami).
 * The lug tips take min(mu p_lug, soil) per resultant (isotropic) or per
 * component (independent).  A locked wheel (omega = 0) slides along its
 * velocity: the tangential and lateral parts are cos(theta) and tan(beta)
 * of it, fully developed. */
#include <math.h>

#include "contact/stress_combined.h"
#include "contact/janosi.h"

/* The sliding per unit R_e, along (a_x) and across (a_y) the wheel. */
static void slip_arcs(const tt_shape *s, int n, const tt_nodes *q, double *ax, double *ay)
{
    for (int i = 0; i < n; ++i) {
        if (s->locked) {
            const double sign = s->towed && q->theta[i] >= s->theta_m ? 1.0 : -1.0;
            ax[i] = sign * q->cs[i];
            ay[i] = s->tan_beta;
        } else {
            ax[i] = tt_slip_arc(s, q->theta[i], q->sn[i]);
            ay[i] = s->lateral_given ? (s->theta_f - q->theta[i]) * s->lateral_rate
                                     : s->kappa * (s->theta_f - q->theta[i]) * s->tan_beta;
        }
    }
}

static void isotropic(const tt_shape *s, int n, const double *ax, const double *ay, tt_nodes *q)
{
    double hyp[TT_STRESS_CAP], ux[TT_STRESS_CAP], uy[TT_STRESS_CAP], f[TT_STRESS_CAP], fl[TT_STRESS_CAP];
    for (int i = 0; i < n; ++i) {
        hyp[i] = sqrt(ax[i] * ax[i] + ay[i] * ay[i]);
        ux[i] = hyp[i] > 0.0 ? ax[i] / hyp[i] : 0.0;
        uy[i] = hyp[i] > 0.0 ? -ay[i] / hyp[i] : 0.0;
    }
    const int literal = s->tread && s->model->base_shear == TT_BASE_SHEAR_LITERAL;
    if (literal)
        for (int i = 0; i < n; ++i)
            f[i] = 1.0;
    tt_janosi_factors(s, hyp, s->K, literal ? NULL : f, s->tread ? fl : NULL, n);
    for (int i = 0; i < n; ++i) {
        const double tau = (s->c + q->p[i] * s->tan_phi) * f[i];
        q->tau[i] = tau * ux[i];
        q->tau_y[i] = tau * uy[i];
    }
    if (!s->tread) {
        for (int i = 0; i < n; ++i)
            q->tau_lug[i] = q->tau_lug_y[i] = q->cross[i] = q->cross_y[i] = 0.0;
        return;
    }
    for (int i = 0; i < n; ++i) {
        const double rubber = s->mu * q->p_lug[i];
        const double soil = (s->c + q->p_lug[i] * s->tan_phi) * fl[i];
        const double tau = rubber < soil ? rubber : soil;
        q->cross[i] = rubber - soil;
        q->cross_y[i] = 0.0;
        q->tau_lug[i] = tau * ux[i];
        q->tau_lug_y[i] = tau * uy[i];
    }
}

static void independent(const tt_shape *s, int n, const double *ax, const double *ay, tt_nodes *q)
{
    double fx[TT_STRESS_CAP], fy[TT_STRESS_CAP], fxl[TT_STRESS_CAP], fyl[TT_STRESS_CAP];
    const int literal = s->tread && s->model->base_shear == TT_BASE_SHEAR_LITERAL;
    const double sign_y = s->tan_beta > 0.0 ? -1.0 : 1.0;
    if (literal)
        for (int i = 0; i < n; ++i)
            fx[i] = fy[i] = 1.0;
    tt_janosi_factors(s, ax, s->K, literal ? NULL : fx, s->tread ? fxl : NULL, n);
    tt_janosi_factors(s, ay, s->Ky, literal ? NULL : fy, s->tread ? fyl : NULL, n);
    for (int i = 0; i < n; ++i) {
        const double strength = s->c + q->p[i] * s->tan_phi;
        q->tau[i] = (ax[i] < 0.0 ? -1.0 : 1.0) * strength * fx[i];
        q->tau_y[i] = sign_y * strength * fy[i];
    }
    if (!s->tread) {
        for (int i = 0; i < n; ++i)
            q->tau_lug[i] = q->tau_lug_y[i] = q->cross[i] = q->cross_y[i] = 0.0;
        return;
    }
    for (int i = 0; i < n; ++i) {
        const double rubber = s->mu * q->p_lug[i], strength = s->c + q->p_lug[i] * s->tan_phi;
        const double soil_x = strength * fxl[i], soil_y = strength * fyl[i];
        q->cross[i] = rubber - soil_x;
        q->cross_y[i] = rubber - soil_y;
        q->tau_lug[i] = (ax[i] < 0.0 ? -1.0 : 1.0) * (rubber < soil_x ? rubber : soil_x);
        q->tau_lug_y[i] = sign_y * (rubber < soil_y ? rubber : soil_y);
    }
}

void tt_shear_combined(const tt_shape *s, int n, tt_nodes *q)
{
    double ax[TT_STRESS_CAP], ay[TT_STRESS_CAP];
    if (n < 1)
        return;
    slip_arcs(s, n, q, ax, ay);
    if (s->isotropic)
        isotropic(s, n, ax, ay, q);
    else
        independent(s, n, ax, ay, q);
}

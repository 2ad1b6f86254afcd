/* Contact evaluation: forces on the wheel at a given hub sinkage and slip
 * (MODEL.md sections 4-9). */
#ifndef TERRATYRE_CONTACT_H
#define TERRATYRE_CONTACT_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/model.h"
#include "terratyre/status.h"
#include "terratyre/terrain.h"
#include "terratyre/tyre.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Axes (ISO 8855 wheel axes): x forward along the wheel's heading (the
 * wheel plane), y to the left, z up, origin on the ground below the hub.
 * F_x = DP, F_z = W, M_y = -M (M opposes the wheel's forward rotation,
 * which is about +y), F_y and M_z as below.  The slip angle beta is ISO's:
 * from x to the hub's velocity, about z, so beta > 0 when the wheel moves
 * to the left of its heading; the soil then pushes it right, F_y < 0. */
typedef struct tt_contact {
    double W;              /* vertical load carried [N], up positive (F_z) */
    double DP;             /* drawbar pull [N], forward positive (F_x) */
    double M;              /* shear torque about the axle [N m], opposes rotation (-M_y) */
    double thrust;         /* gross thrust H [N] */
    double compaction;     /* compaction (motion) resistance R_c [N] */
    double Fy;             /* lateral force [N], left positive: lateral shear + bulldozing */
    double Mz;             /* aligning moment [N m] about z through the hub's foot */
    double bulldozing;     /* side-wall bulldozing's part of Fy [N] (signed) */
    double theta_f;        /* entry angle [rad] */
    double theta_r;        /* exit angle [rad], a magnitude */
    double theta_m;        /* angle of maximum normal stress [rad] */
    double r_star;         /* substitute-circle radius [m] (r when rigid) */
    double soil_sinkage;   /* deepest point of the loaded profile [m] */
    double contact_length; /* arc length of the loaded profile [m] */
    double contact_area;   /* b * integral of R dtheta [m^2] */
    double deflection;     /* tyre deflection f0 = W / k_t [m] (0 when rigid) */
    int passes;            /* pneumatic passes evaluated (0 when rigid) */
    int converged;         /* 1 when the pneumatic iteration met its tolerance */
    int exit_capped;       /* 1 when the exit rule asked for more than theta_f and
                            * theta_r = theta_f (the soil's rebound p_u/k_u at least z0,
                            * or a fixed exit angle beyond the entry angle) */
    double r_star_slope;   /* F'(r*) [-] of the circle's residual F = G(r*) - r* at the
                            * answer (< 0; 0 when rigid or not measured): a warm start's
                            * second half, with r_star */
    double r_star_root;    /* the fixed point r* as the last pass estimates it [m]: r_star
                            * less its residual over r_star_slope; within the tolerance of
                            * r_star and closer to the converged circle, so the best warm
                            * start for a nearby call (r when rigid) */
} tt_contact;

/* One point of the stress distribution along the contact. */
typedef struct tt_stress_sample {
    double theta;      /* angle from BDC [rad], positive forward */
    double radius;     /* loaded radius of the rim at theta [m] */
    double depth;      /* depth of the rim below the undisturbed surface [m] */
    double pressure;   /* normal stress on the base / plain rim [Pa] */
    double shear;      /* shear stress on the base / plain rim [Pa] */
    double lug_pressure; /* normal stress on the lug tips [Pa] (0 without tread) */
    double lug_shear;    /* shear stress on the lug tips [Pa] (0 without tread) */
    double lateral_shear;     /* lateral (y) shear stress on the base / plain rim [Pa] */
    double lug_lateral_shear; /* lateral (y) shear stress on the lug tips [Pa] */
} tt_stress_sample;

/* Soil a previous wheel has passed over (multipass): it was loaded down to
 * loaded_depth below the original surface, where the pressure reached
 * loaded_pressure, and sprang back along Wong's unloading line
 * (k_u = k0 + Au z_u) to the rut's surface z_s = z_u - p_u / k_u.  The next
 * wheel reloads along that line down to z_u and follows the loading curve
 * of the total depth beyond it (Wong 2008, repetitive loading).  Its hub
 * sinkage is measured from the rut's surface. */
typedef struct tt_terrain_state {
    double loaded_depth;    /* z_u [m] below the original surface, >= 0 */
    double loaded_pressure; /* p_u [Pa] reached there, >= 0 */
} tt_terrain_state;

/* The rut's surface z_s [m] below the original surface for a state of
 * this soil (needs k0 and Au): max(0, z_u - p_u / (k0 + Au z_u)). */
TT_API double tt_terrain_state_surface(const tt_terrain *soil, const tt_terrain_state *state);

/* The wheel's motion and the ground under it: every input of a contact
 * evaluation that is not a parameter.  Fields that later models read are
 * here already; today they must hold their neutral values. */
typedef struct tt_kinematics {
    double hub_sinkage;  /* z0 [m], 0 < z0 <= sinkage_limit * r, below the (rut's) surface */
    double slip;         /* longitudinal slip i [-] in [-1, 1], of the velocity's x part */
    double slip_angle;   /* beta [rad] in (-pi/2, pi/2), ISO 8855 (above tt_contact) */
    double ground_slope; /* alpha [rad]: must be 0; the contact works in the ground frame,
                          * a slope enters through the normal load (gradeability.h) */
    double r_star_guess; /* warm start of the pneumatic iteration [m], 0 for none */
    const tt_terrain_state *terrain_state; /* a rutted soil, or NULL for virgin soil */
    double r_star_slope; /* with r_star_guess, that answer's r_star_slope [-] (<= 0; 0 for
                          * none): the warm start then takes a Newton step */
    /* With has_lateral_slip, the lateral sliding rate v_y / (r omega) [-] in
     * place of kappa tan(beta): the same above the regularisation speed, and
     * right through v = 0, where a spinning wheel sliding sideways has
     * kappa = 0 but still slides (docs/steering.md).  beta still sets the
     * side wall's attack and the lateral shear's direction. */
    double lateral_slip;
    int has_lateral_slip;
} tt_kinematics;

/* Kinematics at hub sinkage z0 [m] and slip [-], everything else neutral. */
TT_API tt_kinematics tt_kinematics_at(double z0, double slip);

/* Forces for the motion kin.  On error out is untouched. */
TT_API tt_status tt_contact_evaluate(const tt_terrain *soil, const tt_tyre *tyre,
                                     const tt_model *model, const tt_kinematics *kin,
                                     tt_contact *out, tt_error *err);

/* Speed ratio kappa = v/(r omega) for slip i in [-1, 1] (MODEL.md 4). */
TT_API double tt_slip_speed_ratio(double slip);

/* Slip i from Wong & Reece's towed-wheel skid S = v/(r omega) - 1 >= 0
 * (their 1 - v/(r omega) is -S): i = -S / (1 + S), kappa = 1 + S.  Wong's
 * textbook skid i_s = 1 - r omega / v is -i. */
TT_API double tt_slip_from_skid(double skid);

/* Angle of maximum stress [rad] of the towed wheel (Wong & Reece 1967 Part
 * II) for friction angle phi [rad] and speed ratio kappa = v/(r omega) > 1. */
TT_API double tt_towed_theta_m(double phi, double kappa);

/* tt_contact_evaluate at hub sinkage z0 [m] and slip [-]. */
TT_API tt_status tt_contact_eval(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                          double z0, double slip, tt_contact *out, tt_error *err);

/* The same with a warm start for the pneumatic iteration: r_star_guess
 * [m] is a previous answer's r_star (0: none).  The result is the same to
 * the iteration's tolerance; it takes fewer passes. */
TT_API tt_status tt_contact_eval_warm(const tt_terrain *soil, const tt_tyre *tyre,
                               const tt_model *model, double z0, double slip,
                               double r_star_guess, tt_contact *out, tt_error *err);

/* As tt_contact_eval, and samples the stresses at count equally spaced
 * angles from -theta_r to theta_f (count >= 2) on the final profile. */
TT_API tt_status tt_contact_distribution(const tt_terrain *soil, const tt_tyre *tyre,
                                  const tt_model *model, double z0, double slip, size_t count,
                                  tt_stress_sample *samples, tt_contact *out, tt_error *err);

/* tt_contact_distribution for the motion kin (slip angle included). */
TT_API tt_status tt_contact_distribution_at(const tt_terrain *soil, const tt_tyre *tyre,
                                            const tt_model *model, const tt_kinematics *kin, size_t count,
                                            tt_stress_sample *samples, tt_contact *out, tt_error *err);

/* The largest slip angle the contact takes [deg], either way: the same in
 * the library, the command line, Python and the FMUs. */
#define TT_SLIP_ANGLE_MAX_DEG 89.9
#define TT_SLIP_ANGLE_MAX_RAD (TT_SLIP_ANGLE_MAX_DEG * 0.017453292519943295769) /* the same [rad] */

/* Tractive efficiency DP (1 - i) r / M for driving slip; 0 where it is not
 * defined (M <= 0 or i < 0); NaN when M or DP is (tt_sinkage_unanswered). */
TT_API double tt_tractive_efficiency(const tt_contact *contact, double slip, double radius);

/* Answers a user should not trust blindly (tt_contact_flags). */
enum {
    TT_FLAG_EXIT_CAPPED = 1u << 0,       /* the exit angle was capped at the entry angle */
    TT_FLAG_EFFICIENCY_ABOVE_1 = 1u << 1 /* the capped elastic return gives back more work than
                                          * the wheel put in (docs/model_options.md) */
};

/* The flags of a contact at slip on a wheel of radius [m]. */
TT_API unsigned tt_contact_flags(const tt_contact *contact, double slip, double radius);

/* The flags as text for tables: "" for none, else their names
 * ("exit_capped", "efficiency_above_1") joined by ';' (a static string). */
TT_API const char *tt_contact_flags_text(unsigned flags);

#ifdef __cplusplus
}
#endif
#endif

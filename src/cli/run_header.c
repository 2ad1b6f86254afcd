/* The commented header of every table: what was run, on which terrain,
 * tyre and model (the settings a reader needs to reproduce it). */
#include "run_header.h"

#include <math.h>
#include <string.h>

#include "escape.h"
#include "terratyre/scenario.h"
#include "terratyre/version.h"

/* The model as computed: a setting appears only where the model reads it
 * (tt_model_validate rejects the others). */
void cli_model_summary(const tt_model *m, char *buf, size_t size)
{
    char exit_text[64] = "", theta_m_text[80] = "", shear_text[40] = "", pneumatic_text[48];
    if (m->pressure != TT_PRESSURE_BEKKER_FRONT) {
        if (m->exit == TT_EXIT_LAMBDA)
            snprintf(exit_text, sizeof exit_text, " exit=lambda (%g)", m->lambda);
        else if (m->exit == TT_EXIT_ANGLE)
            snprintf(exit_text, sizeof exit_text, " exit=angle (%g deg)", m->exit_angle * 180.0 / M_PI);
        else
            snprintf(exit_text, sizeof exit_text, " exit=%s", tt_exit_angle_name(m->exit));
    }
    if (m->pressure == TT_PRESSURE_WONG_REECE) {
        if (m->theta_m == TT_THETA_M_FIXED)
            snprintf(theta_m_text, sizeof theta_m_text, " theta_m=fixed (%g deg)",
                     m->max_stress_angle * 180.0 / M_PI);
        else
            snprintf(theta_m_text, sizeof theta_m_text, " theta_m=%s braking=%s",
                     tt_theta_m_reference_name(m->theta_m), tt_braking_name(m->braking));
    }
    if (m->tread)
        snprintf(shear_text, sizeof shear_text, " base_shear=%s", tt_base_shear_name(m->base_shear));
    if (!m->pneumatic)
        snprintf(pneumatic_text, sizeof pneumatic_text, "off");
    else if (m->pneumatic_passes > 0)
        snprintf(pneumatic_text, sizeof pneumatic_text, "on (%d fixed passes)", m->pneumatic_passes);
    else
        snprintf(pneumatic_text, sizeof pneumatic_text, "on (converged to %g r)", m->pneumatic_tol);
    snprintf(buf, size, "pressure=%s%s%s tread=%s%s pneumatic=%s nodes=%d sinkage_limit=%g r",
             tt_pressure_distribution_name(m->pressure), exit_text, theta_m_text,
             m->tread ? "on" : "off", shear_text, pneumatic_text, m->nodes, m->sinkage_limit);
}

/* NAME (law ...; the values and their provenance; SI units) and the line's end */
static void write_terrain_values(FILE *f, const tt_terrain_entry *e)
{
    size_t count;
    const tt_param_info *tp = tt_terrain_params(&count);
    escape_comment(f, e->name);
    fprintf(f, " (law %s;", tt_pressure_law_name(e->soil.law));
    for (size_t i = 0; i < count; ++i) {
        if (e->provenance[i] == TT_PROVENANCE_UNUSED)
            continue;
        if (e->provenance[i] == TT_PROVENANCE_MISSING) {
            fprintf(f, " %s=(not given)", tp[i].key);
            continue;
        }
        fprintf(f, " %s=%.6g%s%s", tp[i].key, tt_param_to_shown(&tp[i], tt_param_get(&tp[i], &e->soil)),
                tp[i].shown_unit ? " " : "", tp[i].shown_unit ? tp[i].shown_unit : "");
        if (e->provenance[i] != TT_PROVENANCE_MEASURED)
            fprintf(f, "(%s)", tt_provenance_name(e->provenance[i]));
    }
    fprintf(f, "; SI units)\n");
}

void cli_write_terrain(FILE *f, const tt_terrain_entry *e)
{
    fputs("# terrain: ", f);
    write_terrain_values(f, e);
}

/* The ground under the quarter car: slope, profile, rut and soil patches. */
static void write_path(FILE *f, const tt_scenario *sc)
{
    if (sc->slope != 0.0)
        fprintf(f, "# path: slope=%.10g deg (uphill positive; x along the ground)\n", sc->slope * 180.0 / M_PI);
    if (!sc->has_path)
        return;
    const tt_path *p = &sc->path;
    fprintf(f, "# path: profile %s", tt_profile_kind_name(p->kind));
    if (p->kind == TT_PROFILE_TABLE) {
        fputs(" from ", f);
        escape_comment(f, sc->profile_file);
        fprintf(f, " (%zu points, %s)", p->count, p->cubic ? "natural cubic spline" : "linear");
    } else if (p->kind != TT_PROFILE_FLAT) {
        fprintf(f, " start=%.10g m length=%.10g m height=%.10g m", p->start, p->length, p->height);
    }
    if (p->has_rut)
        fprintf(f, "; rut z_u=%.10g m p_u=%.10g Pa", p->rut.loaded_depth, p->rut.loaded_pressure);
    fputs(p->soil_count ? "; soil patches below\n" : "; the terrain's soil throughout\n", f);
    for (int k = 0; k < p->soil_count; ++k) {
        fprintf(f, "# path soil from x=%.10g m: ", p->soil_start[k]);
        write_terrain_values(f, &sc->path_soils[k]);
    }
}

void cli_write_header(FILE *f, const cli *c, const char *what)
{
    if (what)
        fprintf(f, "# terratyre %s %s: %s\n", TERRATYRE_VERSION, c->command, what);
    for (int k = 0; k < c->terrain_count; ++k)
        cli_write_terrain(f, &c->terrains[k]);
    fprintf(f, "# tyre: radius=%g m width=%g m lug_height=%g m lug_fraction=%g lug_friction=%g "
               "stiffness=%g N/m\n",
            c->tyre.radius, c->tyre.width, c->tyre.lug_height, c->tyre.lug_fraction,
            c->tyre.lug_friction, c->tyre.stiffness);
    for (int k = 0; k < c->model_count; ++k) {
        char buf[512];
        cli_model_summary(&c->models[k], buf, sizeof buf);
        fprintf(f, "# model %s: %s\n", c->model_labels[k], buf);
        if (c->lateral)
            fprintf(f, "# model %s under a slip angle: lateral_shear=%s bulldozing=%s slip_sinkage=%s "
                       "wall_friction=%s\n", c->model_labels[k], tt_lateral_shear_name(c->models[k].lateral_shear),
                    tt_bulldozing_name(c->models[k].bulldozing), tt_slip_sinkage_name(c->models[k].slip_sinkage),
                    tt_wall_friction_name(c->models[k].wall_friction));
    }
}

/* The [single_track] vehicle and its run, in place of the quarter car's. */
static void write_single_track(FILE *f, const tt_scenario *sc)
{
    const tt_single_track *v = &sc->single_track;
    const double deg = 180.0 / M_PI;
    fprintf(f, "# single_track: mass=%g kg yaw_inertia=%g kg m^2 cg_to_front=%g m cg_to_rear=%g m wheel_inertia=%g "
               "kg m^2 tyres_per_axle=%d gravity=%g m/s^2 slip_speed=%g m/s; torque_front=%g N m torque_rear=%g "
               "N m; steer=%g deg, lane change %g deg over %g s from %g s\n",
            v->mass, v->yaw_inertia, v->cg_to_front, v->cg_to_rear, v->wheel_inertia, v->tyres_per_axle,
            v->gravity, v->slip_speed, v->torque_front, v->torque_rear, v->steer * deg, v->steer_amplitude * deg,
            v->steer_period, v->steer_start);
    fprintf(f, "# model under a slip angle: lateral_shear=%s bulldozing=%s slip_sinkage=%s wall_friction=%s\n",
            tt_lateral_shear_name(sc->model.lateral_shear), tt_bulldozing_name(sc->model.bulldozing),
            tt_slip_sinkage_name(sc->model.slip_sinkage), tt_wall_friction_name(sc->model.wall_friction));
    fprintf(f, "# run: u0=%g m/s omega0=%g rad/s end_time=%g s output_interval=%g s integrator=adaptive rtol=%g\n",
            sc->speed0, sc->omega0, sc->end_time, sc->output_interval, sc->rtol);
}

void cli_write_scenario(FILE *f, const tt_scenario *sc)
{
    fputs("# scenario: ", f);
    escape_comment(f, sc->source);
    if (sc->has_single_track)
        fputs("; the single-track vehicle ([single_track])\n", f);
    else
        fprintf(f, "; mode %s (%s)\n", tt_choice_name(tt_choice(TT_CHOICE_QC_MODE), (int)sc->mode),
                tt_choice(TT_CHOICE_QC_MODE)->descriptions[sc->mode]);
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "simulate";
    tt_terrain_entry terrain = sc->terrain;
    c.terrains = &terrain;
    c.terrain_count = 1;
    c.tyre = sc->tyre;
    c.models[0] = sc->model;
    c.model_labels[0] = sc->stage;
    c.model_count = 1;
    cli_write_header(f, &c, NULL);
    if (sc->has_single_track) {
        write_single_track(f, sc);
        return;
    }
    const tt_vehicle *v = &sc->vehicle;
    fprintf(f, "# vehicle: body_mass=%g kg wheel_mass=%g kg spring=%g N/m damper=%g N s/m inertia=%g kg m^2 "
               "air_density=%g kg/m^3 frontal_area=%g m^2 drag_coefficient=%g gravity=%g m/s^2 "
               "slip_speed=%g m/s; wheel torque %s\n",
            v->body_mass, v->wheel_mass, v->spring, v->damper, v->inertia, v->air_density,
            v->frontal_area, v->drag_coefficient, v->gravity, v->slip_speed,
            sc->wheel_torque == TT_WHEEL_TORQUE_SHEAR ? "M (shear torque)" : "F_x r (report eq. 33)");
    fprintf(f, "# torque: %s value=%g N m rate=%g N m/s limit=%g N m",
            tt_choice_name(tt_choice(TT_CHOICE_TORQUE_KIND), (int)sc->torque.kind),
            sc->torque.value, sc->torque.rate, sc->torque.limit);
    if (sc->torque.kind == TT_TORQUE_SERIES) {
        fprintf(f, " (%zu points from ", sc->torque.count);
        escape_comment(f, sc->series_file);
        fputc(')', f);
    }
    if (sc->torque.kind == TT_TORQUE_TRACTION)
        fprintf(f, " target_slip=%g kp=%g ki=%g", sc->torque.target_slip, sc->torque.kp, sc->torque.ki);
    fprintf(f, "\n# run: v0=%g m/s omega0=%g rad/s end_time=%g s output_interval=%g s integrator=%s",
            sc->speed0, sc->omega0, sc->end_time, sc->output_interval,
            tt_choice_name(tt_choice(TT_CHOICE_INTEGRATOR), sc->adaptive));
    if (sc->adaptive)
        fprintf(f, " rtol=%g atol=%g\n", sc->rtol, sc->atol);
    else
        fprintf(f, " step=%g s\n", sc->step);
    if (sc->mode == TT_QC_HORIZONTAL)
        fprintf(f, "# horizontal mode: gain=%g N per unit slip, hub sinkage=%g m\n", sc->horizontal_gain,
                sc->horizontal_sinkage);
    write_path(f, sc);
}

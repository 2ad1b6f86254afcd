#include <math.h>
#include <string.h>

#include "cli.h"
#include "run_header.h"
#include "escape.h"
#include "output_format.h"

#define DEG (180.0 / M_PI)

void cli_write_columns(FILE *f, const char *extra)
{
    fputs("# columns: terrain, stage, load [N] (target; W when sinkage is given), slip [-], "
          "status, hub sinkage z0 [m], soil sinkage [m], W [N], DP [N], M [N m], thrust [N], "
          "compaction resistance [N], tractive efficiency [-], theta_f [deg], theta_r [deg], "
          "theta_m [deg], r* [m], tyre deflection [m], contact length [m], contact area [m^2], "
          "pneumatic passes, contact evaluations, largest load within the sinkage limit [N], flags "
          "(exit_capped: the exit angle capped at the entry angle; efficiency_above_1: the capped elastic "
          "return gives back more work than the wheel put in); an immobilised row leaves empty what does "
          "not exist\n",
          f);
    fputs("terrain,stage,load_N,slip,status,z0_m,soil_sinkage_m,W_N,DP_N,M_Nm,thrust_N,"
          "compaction_N,efficiency,theta_f_deg,theta_r_deg,theta_m_deg,r_star_m,deflection_m,"
          "contact_length_m,contact_area_m2,passes,evaluations,max_load_N,flags",
          f);
    fprintf(f, "%s\n", extra ? extra : "");
}

/* ",value" in the format, or "," alone for a value that does not exist */
static void field(FILE *f, const char *format, double v)
{
    fputc(',', f);
    if (!isnan(v))
        fprintf(f, format, v);
}

void cli_write_row(FILE *f, const cli_row *row, double radius)
{
    const tt_contact *c = row->contact;
    const int answered = !isnan(row->z0);
    escape_csv(f, row->terrain);
    fprintf(f, ",%s,%.10g,%.10g,%s", row->stage, row->load, row->slip, row->status);
    const double ten[] = {row->z0, c->soil_sinkage, c->W, c->DP, c->M, c->thrust, c->compaction};
    for (size_t k = 0; k < sizeof ten / sizeof ten[0]; ++k)
        field(f, "%.10g", ten[k]);
    field(f, "%.6g", tt_tractive_efficiency(c, row->slip, radius));
    field(f, "%.8g", c->theta_f * DEG);
    field(f, "%.8g", c->theta_r * DEG);
    field(f, "%.8g", c->theta_m * DEG);
    field(f, "%.10g", c->r_star);
    field(f, "%.6g", c->deflection);
    field(f, "%.8g", c->contact_length);
    field(f, "%.8g", c->contact_area);
    fprintf(f, ",%d,%d,%.10g,%s", c->passes, row->evaluations, row->max_load,
            answered ? tt_contact_flags_text(tt_contact_flags(c, row->slip, radius)) : "");
    for (int k = 0; k < row->extra_count; ++k)
        field(f, "%.10g", row->extra[k]);
    fputc('\n', f);
}

void cli_print_result(FILE *f, const cli_row *row, double radius)
{
    const tt_contact *c = row->contact;
    fprintf(f, "terrain            %s (stage %s)\n", row->terrain, row->stage);
    fprintf(f, "status             %s\n", row->status);
    fprintf(f, "slip               %.6g\n", row->slip);
    if (isnan(row->z0)) {
        fprintf(f, "load balance       none within the sinkage limit (%d contact evaluations)\n", row->evaluations);
        fprintf(f, "largest load       %.6g N within the sinkage limit\n", row->max_load);
        return;
    }
    fprintf(f, "hub sinkage z0     %.6g m\n", row->z0);
    fprintf(f, "soil sinkage       %.6g m\n", c->soil_sinkage);
    fprintf(f, "vertical load W    %.6g N\n", c->W);
    fprintf(f, "drawbar pull DP    %.6g N\n", c->DP);
    fprintf(f, "shear torque M     %.6g N m\n", c->M);
    fprintf(f, "gross thrust       %.6g N\n", c->thrust);
    fprintf(f, "compaction resist. %.6g N\n", c->compaction);
    fprintf(f, "tractive eff.      %.4g\n", tt_tractive_efficiency(c, row->slip, radius));
    if (tt_contact_flags(c, row->slip, radius) & TT_FLAG_EFFICIENCY_ABOVE_1)
        fprintf(f, "flag               efficiency_above_1: the capped elastic return gives back more work "
                   "than the wheel put in\n");
    fprintf(f, "entry angle        %.4f deg\n", c->theta_f * DEG);
    fprintf(f, "exit angle         %.4f deg%s\n", c->theta_r * DEG,
            c->exit_capped ? " (capped at the entry angle)" : "");
    fprintf(f, "max-stress angle   %.4f deg\n", c->theta_m * DEG);
    fprintf(f, "contact length     %.6g m, area %.6g m^2\n", c->contact_length, c->contact_area);
    if (c->passes > 0)
        fprintf(f, "pneumatic          r* = %.6g m, deflection %.6g m, %d passes, %s\n", c->r_star,
                c->deflection, c->passes, c->converged ? "converged" : "NOT converged");
    if (row->evaluations > 1)
        fprintf(f, "load balance       %d contact evaluations\n", row->evaluations);
    const char *name = row->extra_names;
    for (int k = 0; k < row->extra_count && name && *name == ','; ++k) {
        const char *end = strchr(name + 1, ',');
        const int len = end ? (int)(end - name - 1) : (int)strlen(name + 1);
        fprintf(f, "%-18.*s %.6g\n", len, name + 1, row->extra[k]);
        name = end ? end : name + 1 + len;
    }
}

void cli_slope_values(double weight, double slope_deg, double pull, double *values)
{
    const double a = slope_deg / DEG;
    values[0] = slope_deg;
    values[1] = weight * cos(a);
    values[2] = weight * sin(a);
    values[3] = pull - values[2];
}

void cli_lateral_values(double beta_deg, const tt_contact *contact, double *values)
{
    values[0] = beta_deg;
    values[1] = contact->Fy;
    values[2] = contact->Mz;
    values[3] = contact->bulldozing;
}

int cli_emit_result(const cli *c, const cli_row *row, const char *what, tt_status st)
{
    cli_output out;
    const int table = c->csv || cli_table_asked(); /* --format (even csv) implies the table */
    if ((table ? cli_output_open_table(&out, c->output) : cli_output_open(&out, c->output)) != 0)
        return EXIT_USAGE;
    if (table) {
        cli_write_header(out.f, c, what);
        cli_write_columns(out.f, row->extra_names);
        cli_write_row(out.f, row, c->tyre.radius);
    } else {
        cli_print_result(out.f, row, c->tyre.radius);
    }
    if (cli_output_close(&out, 1) != 0)
        return EXIT_USAGE;
    return st == TT_OK ? EXIT_OK : EXIT_MODEL;
}

const char *cli_status_word(tt_status st)
{
    return st == TT_OK ? "ok" : st == TT_IMMOBILISED ? "immobilised" : "not-converged";
}

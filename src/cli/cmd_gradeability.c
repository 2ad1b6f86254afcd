/* terratyre gradeability: the steepest slope each terrain lets the wheel
 * climb at steady speed. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "run_header.h"
#include "escape.h"
#include "parallel.h"
#include "plot.h"

#include "terratyre/gradeability.h"

#define MAX_VALUES 32
#define DEG (180.0 / M_PI)
#define QUARTER_CAR_WEIGHT ((500.0 + 60.0) * 9.81)

static const char synopsis[] =
    "usage: terratyre gradeability [--terrain NAMES|all] [--load W,...] [--slip-max I]\n"
    "                              [--stage S,...] [-o FILE] [--plot FIG]\n"
    "\n"
    "The steepest slope the wheel climbs at steady speed on each terrain: on ground\n"
    "inclined by alpha the soil carries W cos(alpha) and the wheel must pull W sin(alpha);\n"
    "the answer is the slope where the largest drawbar pull over slip in [0, I] (default\n"
    "0.9) at that normal load equals the grade resistance.  W (default the report's quarter\n"
    "car, 5493.6 N) is the weight on the wheel.  A terrain where the wheel cannot pull on\n"
    "level ground gives slope 0 and status immobilised.  One CSV row per terrain x stage x\n"
    "load, with the slip of the largest pull and the level-ground drawbar-pull coefficient.\n"
    "\n";

enum { OPT_LOAD = 1, OPT_SLIP_MAX, OPT_THREADS, OPT_PLOT };
static const cli_option own_rows[] = {
    {"--load", "W,...", CLI_NUMBERS, 1e-6, 1e9, 0, CLI_NO_TABLE, NULL, "weights on the wheel [N]", OPT_LOAD},
    {"--slip-max", "I", CLI_NUMBER, 0.05, 0.99, 0, CLI_NO_TABLE, NULL,
     "largest slip the wheel may run at (default 0.9)", OPT_SLIP_MAX},
    {"--threads", "N", CLI_WHOLE, 1, 1024, 0, CLI_NO_TABLE, NULL,
     "threads (default: every core); the output is the same for any N", OPT_THREADS},
    {"--plot", "FIG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "also draw the slopes as bars, one per terrain (.png, .svg or .pdf); the data goes to\n"
     "-o FILE or FIG.csv", OPT_PLOT},
};

typedef struct options {
    double values[MAX_VALUES];
    int value_count;
    double slip_max;
    int threads;
    const char *plot;
} options;

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    options *o = ctx;
    if (opt->id == OPT_LOAD) {
        o->value_count = cli_number_list(opt->name, v->text, opt->lo, opt->hi, o->values, MAX_VALUES);
        return o->value_count > 0 ? 0 : -1;
    }
    if (opt->id == OPT_SLIP_MAX) {
        o->slip_max = v->number;
        return 0;
    }
    if (opt->id == OPT_THREADS) {
        o->threads = (int)v->number;
        return 0;
    }
    o->plot = v->text;
    return 0;
}

typedef struct job_ctx {
    const cli *c;
    const options *o;
} job_ctx;

static int one_row(void *ctx, int job, FILE *f, char *msg, size_t size)
{
    const job_ctx *j = ctx;
    const cli *c = j->c;
    const options *o = j->o;
    const int v = job % o->value_count, m = job / o->value_count % c->model_count;
    const int t = job / o->value_count / c->model_count;
    tt_gradeability g;
    tt_error err;
    const tt_status st = tt_gradeability_solve(&c->terrains[t].soil, &c->tyre, &c->models[m], o->values[v],
                                               o->slip_max, &g, &err);
    if (st < 0) {
        snprintf(msg, size, "%s: %s", c->terrains[t].name, err.message);
        return -1;
    }
    escape_csv(f, c->terrains[t].name);
    const double w = o->values[v];
    fprintf(f, ",%s,%.10g,%s,%.10g,%.10g,%.8g,%.10g,%.10g,%.10g,%.10g,%.8g,%.10g,%d\n", c->model_labels[m], w,
            st == TT_OK ? "ok" : "immobilised", g.slope * DEG, 100.0 * tan(g.slope), g.slip, g.normal_load, g.pull,
            g.sinkage.z0, g.level_pull, g.level_slip, g.level_pull / w, g.evaluations);
    return 0;
}

static void plot_script(FILE *f, const cli *c, const options *o)
{
    const int rows = c->terrain_count * c->model_count * o->value_count;
    fprintf(f, "set title \"Gradeability: the steepest slope climbed at steady speed\\n{/*0.75 the largest drawbar "
               "pull over slip 0 to %g at the normal load W cos(alpha)}\\n{/*0.75 equals the grade resistance W sin(alpha)}\" "
               "font F13\n", o->slip_max);
    fprintf(f, "set style fill solid 0.6 noborder\nset boxwidth 0.7\nset yrange [0:*]\nset ylabel 'slope [deg]'\n"
               "set xtics rotate by -40 left font F9 nomirror\nset bmargin 10\nset rmargin 6\nunset key\n"
               "set grid ytics\n");
    fprintf(f, "plot data using 0:(column('slope_deg')):xticlabels(strcol('terrain') . "
               "(%d > 1 ? ', ' . strcol('stage') : '')) with boxes lc 1, \\\n     data using 0:(column('slope_deg')):"
               "(sprintf('%%.1f', column('slope_deg'))) with labels offset 0,0.7 font F9 notitle\n",
            rows / c->terrain_count);
}

int cmd_gradeability(int argc, char **argv, int dry_run)
{
    cli *c;
    options *o = cli_new_command(sizeof *o, &c);
    if (!o)
        return EXIT_MODEL;
    o->slip_max = 0.9;
    c->command = "gradeability";
    const cli_spec spec = {synopsis, 1, 1, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, o};
    int rc = cli_parse(c, argc, argv, &spec);
    if (rc != EXIT_OK || c->help)
        goto done;
    if (o->value_count == 0) {
        o->values[0] = QUARTER_CAR_WEIGHT;
        o->value_count = 1;
    }
    plot_request plot;
    rc = EXIT_USAGE;
    if (o->plot) {
        if (plot_prepare(&plot, o->plot, c->output, 0) != 0)
            goto done;
        c->output = plot.csv_path;
        for (int t = 0; t < c->terrain_count; ++t)
            if (plot_check_name(c->terrains[t].name) != 0)
                goto done;
    }
    rc = EXIT_OK;
    if (dry_run)
        goto done;
    cli_output out;
    if (cli_output_open_table(&out, c->output) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    cli_write_header(out.f, c, "gradeability: the steepest slope climbed at steady speed");
    fprintf(out.f, "# columns: terrain, stage, weight [N], status, slope [deg], grade [%%], slip of the largest "
                   "pull [-], normal load W cos(alpha) [N], drawbar pull = W sin(alpha) [N], hub sinkage [m], "
                   "largest pull on level ground [N], its slip [-], its coefficient DP/W [-], contact "
                   "evaluations\nterrain,stage,weight_N,status,slope_deg,grade_pct,slip,normal_load_N,DP_N,z0_m,"
                   "level_DP_N,level_slip,level_DP_over_W,evaluations\n");
    const job_ctx job = {c, o};
    const int jobs = c->terrain_count * c->model_count * o->value_count;
    const int ok = cli_run_ordered(o->threads > 0 ? o->threads : cli_cores(), jobs, one_row, (void *)&job, out.f,
                                   "gradeability", 1) == 0;
    if (cli_output_close(&out, ok) != 0 || !ok)
        rc = ok ? EXIT_USAGE : EXIT_MODEL;
    if (rc == EXIT_OK && o->plot) {
        FILE *script = plot_begin(&plot, "terratyre gradeability");
        if (script)
            plot_script(script, c, o);
        if (!script || plot_finish(&plot, script) != 0)
            rc = EXIT_MODEL;
    }
done:
    cli_free(c);
    free(c);
    free(o);
    return rc;
}

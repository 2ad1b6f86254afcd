/* terratyre multipass: a train of identical wheels in one rut, pass by pass. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "run_header.h"
#include "escape.h"
#include "plot.h"

#include "terratyre/multipass.h"

#define QUARTER_CAR_WEIGHT ((500.0 + 60.0) * 9.81)
#define MAX_PASSES 1000

static const char synopsis[] =
    "usage: terratyre multipass [--passes N] [--load W] [--slip I] [--compare] [options]\n"
    "                           [-o FILE] [--plot FIG]\n"
    "\n"
    "N identical wheels (default 6), each carrying W [N] (default the report's quarter car,\n"
    "5493.6 N) at slip I (default 0.2), one behind another in one rut: a 6x6, or the road\n"
    "wheels of a track.  Each wheel reloads the soil along Wong's unloading-reloading line\n"
    "(k_u = k0 + Au z_u) down to the depth and pressure the wheels before it reached, and\n"
    "follows the loading curve beyond.  One CSV row per pass: the hub's depth below the\n"
    "original surface, how much deeper the soil was loaded, the rut after the soil springs\n"
    "back, and the forces (motion resistance = compaction).  --compare adds one wheel\n"
    "carrying the whole N W on virgin soil.\n"
    "\n";

enum { OPT_PASSES = 1, OPT_LOAD, OPT_SLIP, OPT_COMPARE, OPT_PLOT };
static const cli_option own_rows[] = {
    {"--passes", "N", CLI_WHOLE, 1, MAX_PASSES, 0, CLI_NO_TABLE, NULL, "wheels in the rut (default 6)", OPT_PASSES},
    {"--load", "W", CLI_NUMBER, 1e-6, 1e9, 0, CLI_NO_TABLE, NULL, "load on each wheel [N]", OPT_LOAD},
    {"--slip", "I", CLI_NUMBER, -1.0, 1.0, 0, CLI_NO_TABLE, NULL, "slip of every wheel [-] (default 0.2)", OPT_SLIP},
    {"--compare", NULL, CLI_FLAG, 0, 0, 0, CLI_NO_TABLE, NULL,
     "also one wheel carrying the train's whole load (row wheel = single)", OPT_COMPARE},
    {"--plot", "FIG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "also draw sinkage, rut and forces pass by pass (.png, .svg or .pdf)", OPT_PLOT},
};

typedef struct options {
    int passes, compare;
    double load, slip;
    const char *plot;
} options;

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    options *o = ctx;
    if (opt->id == OPT_PASSES) {
        o->passes = (int)v->number;
    } else if (opt->id == OPT_LOAD) {
        o->load = v->number;
    } else if (opt->id == OPT_SLIP) {
        o->slip = v->number;
    } else if (opt->id == OPT_COMPARE) {
        o->compare = 1;
    } else {
        o->plot = v->text;
    }
    return 0;
}

static void write_pass(FILE *f, const cli *c, const char *wheel, int pass, double load, double slip,
                       const tt_pass *p)
{
    const tt_contact *k = &p->sinkage.contact;
    escape_csv(f, c->terrains[0].name);
    fprintf(f, ",%s,%s,%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
            c->model_labels[0], wheel, pass, load, slip, p->hub_sinkage, p->extra_sinkage, p->rut_depth,
            p->loaded_depth, p->loaded_pressure, k->W, k->DP, k->M, k->thrust, k->compaction, p->sinkage.z0);
}

static void plot_script(FILE *f, const cli *c, const options *o)
{
    const double sx = plot_text_scale_x(), sy = plot_text_scale_y();
    fprintf(f, "set multiplot layout 1,2 margins %.3f,0.97,%.3f,%.3f spacing %.3f title \"", 0.08 * sx, 0.12 * sy,
            1.0 - 0.13 * sy, 0.09 * sx);
    fprintf(f, "%d wheels in one rut, %g N each at slip %g\\n{/*0.75 ", o->passes, o->load, o->slip);
    for (const char *s = c->terrains[0].name; *s; ++s)
        fputc(strchr("\"\\`@${}_^", *s) || (unsigned char)*s < 0x20 ? ' ' : *s, f);
    fprintf(f, ", stage %s; Wong's reloading line k_u = k0 + Au z_u}\" font F13\n", c->model_labels[0]);
    fprintf(f, "set xlabel 'pass'\nset xtics 1\nset key center right font F9 samplen 2 spacing 1.1\n");
    const char *sel = "(strcol('wheel') eq 'train' ? %s : NaN)";
    fprintf(f, "set ylabel 'depth [mm]'\nplot ");
    fprintf(f, "data using (column('pass')):");
    fprintf(f, sel, "1e3*column('hub_sinkage_m')");
    fprintf(f, " with linespoints lw 2 pt 7 lc 1 title 'hub depth', \\\n     "
               "data using (column('pass')):");
    fprintf(f, sel, "1e3*column('rut_depth_m')");
    fprintf(f, " with linespoints lw 2 pt 5 lc 2 dt 2 title 'rut (sprung back)', \\\n     "
               "data using (column('pass')):");
    fprintf(f, sel, "1e3*column('extra_sinkage_m')");
    fprintf(f, " with linespoints lw 2 pt 9 lc 3 dt 3 title 'extra sinkage'\n");
    fprintf(f, "set ylabel 'force [N]'\nplot data using (column('pass')):");
    fprintf(f, sel, "column('compaction_N')");
    fprintf(f, " with linespoints lw 2 pt 7 lc 1 title 'motion resistance', \\\n     "
               "data using (column('pass')):");
    fprintf(f, sel, "column('DP_N')");
    fprintf(f, " with linespoints lw 2 pt 5 lc 2 dt 2 title 'drawbar pull'\n");
}

int cmd_multipass(int argc, char **argv, int dry_run)
{
    options o = {6, 0, QUARTER_CAR_WEIGHT, 0.2, NULL};
    cli *c = calloc(1, sizeof *c);
    tt_pass *passes = calloc(MAX_PASSES, sizeof *passes);
    int rc = EXIT_MODEL;
    if (!c || !passes) {
        cli_error("out of memory");
        goto done;
    }
    c->command = "multipass";
    const cli_spec spec = {synopsis, 0, 0, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, &o};
    rc = cli_parse(c, argc, argv, &spec);
    if (rc != EXIT_OK || c->help)
        goto done;
    plot_request plot;
    if (o.plot && plot_prepare(&plot, o.plot, c->output, 0) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    if (o.plot)
        c->output = plot.csv_path;
    if (dry_run)
        goto done;
    tt_error err;
    int done_passes = 0;
    const tt_status st = tt_multipass(&c->terrains[0].soil, &c->tyre, &c->models[0], o.load, o.slip, o.passes,
                                      NULL, passes, &done_passes, &err);
    if (st < 0) {
        cli_error("%s", err.message);
        rc = EXIT_USAGE;
        goto done;
    }
    tt_pass single;
    int single_done = 0;
    tt_status st_single = TT_OK;
    if (o.compare)
        st_single = tt_multipass(&c->terrains[0].soil, &c->tyre, &c->models[0], o.load * o.passes, o.slip, 1, NULL,
                                 &single, &single_done, &err);
    cli_output out;
    if (cli_output_open_table(&out, c->output) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    cli_write_header(out.f, c, "wheels in one rut, pass by pass (Wong's unloading-reloading line)");
    fprintf(out.f, "# columns: terrain, stage, wheel (train, or single: one wheel with the whole load), pass, load "
                   "[N], slip [-], hub depth below the original surface [m], extra sinkage of the pass [m], rut "
                   "after spring-back [m], deepest loaded depth [m], its pressure [Pa], W [N], DP [N], M [N m], "
                   "thrust [N], motion resistance (compaction) [N], hub sinkage below the rut [m]\n"
                   "terrain,stage,wheel,pass,load_N,slip,hub_sinkage_m,extra_sinkage_m,rut_depth_m,loaded_depth_m,"
                   "loaded_pressure_Pa,W_N,DP_N,M_Nm,thrust_N,compaction_N,z0_on_rut_m\n");
    for (int i = 0; i < done_passes; ++i)
        write_pass(out.f, c, "train", i + 1, o.load, o.slip, &passes[i]);
    if (o.compare && single_done)
        write_pass(out.f, c, "single", 1, o.load * o.passes, o.slip, &single);
    const int complete = st == TT_OK && (!o.compare || st_single == TT_OK);
    if (!complete)
        cli_error("%s", err.message);
    if (cli_output_close(&out, 1) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    rc = complete ? EXIT_OK : EXIT_MODEL;
    if (rc == EXIT_OK && o.plot) {
        FILE *script = plot_begin(&plot, "terratyre multipass");
        if (script)
            plot_script(script, c, &o);
        if (!script || plot_finish(&plot, script) != 0)
            rc = EXIT_MODEL;
    }
done:
    if (c)
        cli_free(c);
    free(c);
    free(passes);
    return rc;
}

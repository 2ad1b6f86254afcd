/* terratyre sweep: slip sweeps over terrains, loads or sinkages and stages. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "run_header.h"
#include "parallel.h"
#include "plot.h"

#define MAX_SLIPS 2001
#define MAX_VALUES 32
#define QUARTER_CAR_WEIGHT ((500.0 + 60.0) * 9.81)

static const char synopsis[] =
    "usage: terratyre sweep [--terrain NAMES|all] [--load W,...|--sinkage Z,...]\n"
    "                       [--slip FROM:TO:STEP|I,I,...] [--stage S,...] [-o FILE]\n"
    "\n"
    "A CSV table of forces against slip: one row per terrain x stage x load (or sinkage)\n"
    "x slip.  With --load (default: the report's quarter car, 5493.6 N) every row solves\n"
    "the load balance (the report's iterative model: sinkage against slip); with\n"
    "--sinkage the hub sinkage is held (the report's Figures 2 and 3).  A terrain that\n"
    "cannot carry the load within the sinkage limit gives rows with status immobilised,\n"
    "the forces at the limit and the largest load carried.\n"
    "\n";

enum { OPT_LOAD = 1, OPT_SINKAGE, OPT_SLIP, OPT_THREADS, OPT_PLOT, OPT_UNCERTAINTY, OPT_SLOPE, OPT_SLIP_ANGLE };
static const cli_option own_rows[] = {
    {"--load", "W,...", CLI_NUMBERS, 1e-6, 1e9, 0, CLI_NO_TABLE, NULL, "vertical loads [N]", OPT_LOAD},
    {"--sinkage", "Z,...", CLI_NUMBERS, 1e-12, 100.0, 0, CLI_NO_TABLE, NULL, "hub sinkages [m] instead of loads",
     OPT_SINKAGE},
    {"--slip", "FROM:TO:STEP", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "slip range (default 0:0.9:0.01, 91 slips), or a list I,I,...", OPT_SLIP},
    {"--threads", "N", CLI_WHOLE, 1, 1024, 0, CLI_NO_TABLE, NULL,
     "threads for the independent chains (default: every core); the output is the same\n"
     "for any N", OPT_THREADS},
    {"--plot", "FIG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "also draw the sweep to FIG (.png, .svg or .pdf) with gnuplot: W (or z0) and DP\n"
     "against slip; the data goes to -o FILE or FIG.csv, the script to FIG.gp", OPT_PLOT},
    {"--uncertainty", "linear|samples=N", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "the band of W, DP, M and z0 from a fitted terrain's covariance (terratyre fit -o):\n"
     "linearised, or from N draws; columns KEY_std and the 95 % band KEY_lo, KEY_hi",
     OPT_UNCERTAINTY},
    {"--slope", "DEG", CLI_NUMBER, -89.9, 89.9, 0, CLI_NO_TABLE, NULL, CLI_SLOPE_HELP ", with --load", OPT_SLOPE},
    {"--slip-angle", "FROM:TO:STEP|DEG,...", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "slip angles [deg], each a chain over the slips: " CLI_SLIP_ANGLE_HELP, OPT_SLIP_ANGLE},
};

#define BAND_COLUMNS ",W_N_std,W_N_lo,W_N_hi,DP_N_std,DP_N_lo,DP_N_hi,M_Nm_std,M_Nm_lo,M_Nm_hi," \
                     "z0_m_std,z0_m_lo,z0_m_hi"
#define BAND_VALUES 12

typedef struct options {
    double values[MAX_VALUES];
    int value_count, by_sinkage;
    double slips[MAX_SLIPS];
    int slip_count;
    double angles[MAX_SLIPS]; /* slip angles [deg] */
    int angle_count, has_slip_angle;
    int threads; /* 0: every core */
    const char *plot;
    int uncertainty; /* 0 off, 1 linearised, 2 sampled */
    int samples;
    int has_slope;
    double slope; /* [deg] */
} options;

/* FROM:TO:STEP or a list of values in [lo, hi] into v (at most MAX_SLIPS);
 * returns the count, or -1 with a message. */
static int parse_range(const char *name, const char *text, double lo, double hi, double *v)
{
    if (!strchr(text, ':'))
        return cli_number_list(name, text, lo, hi, v, MAX_SLIPS);
    char *buf = strdup(text);
    char *b = buf ? strchr(buf, ':') : NULL, *cpos = b ? strchr(b + 1, ':') : NULL;
    if (!b || !cpos || strchr(cpos + 1, ':')) {
        cli_error("%s '%s' must be FROM:TO:STEP or a comma-separated list", name, text);
        free(buf);
        return -1;
    }
    *b = *cpos = '\0';
    char what[3][48];
    snprintf(what[0], sizeof what[0], "%s FROM", name);
    snprintf(what[1], sizeof what[1], "%s TO", name);
    snprintf(what[2], sizeof what[2], "%s STEP", name);
    double from, to, step;
    const int bad = cli_number(what[0], buf, lo, hi, &from) || cli_number(what[1], b + 1, lo, hi, &to) ||
                    cli_number(what[2], cpos + 1, 1e-6 * (hi - lo), hi - lo, &step);
    free(buf);
    if (bad)
        return -1;
    if (to < from) {
        cli_error("%s %s: TO must not be below FROM", name, text);
        return -1;
    }
    if (step > to - from && to > from) { /* one value: MATLAB's start:step:stop read as FROM:TO:STEP */
        cli_error("%s %s is FROM:TO:STEP, from %g to %g in steps of %g: that is the one value %g. For MATLAB's "
                  "start:step:stop write %g:%g:%g", name, text, from, to, step, from, from, step, to);
        return -1;
    }
    const double count = floor((to - from) / step + 1e-9) + 1.0;
    if (count > MAX_SLIPS) {
        cli_error("%s %s gives %.0f values; at most %d", name, text, count, MAX_SLIPS);
        return -1;
    }
    for (int i = 0; i < (int)count; ++i)
        v[i] = fmin(to, from + i * step);
    return (int)count;
}

static int parse_slips(options *o, const char *text)
{
    o->slip_count = parse_range("--slip", text, -1.0, 1.0, o->slips);
    return o->slip_count > 0 ? 0 : -1;
}

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    options *o = ctx;
    if (opt->id == OPT_LOAD || opt->id == OPT_SINKAGE) {
        if (o->value_count > 0) {
            cli_error("give either --load or --sinkage, once");
            return -1;
        }
        o->by_sinkage = opt->id == OPT_SINKAGE;
        o->value_count = cli_number_list(opt->name, v->text, opt->lo, opt->hi, o->values, MAX_VALUES);
        return o->value_count > 0 ? 0 : -1;
    }
    if (opt->id == OPT_SLIP)
        return parse_slips(o, v->text);
    if (opt->id == OPT_SLIP_ANGLE) {
        o->has_slip_angle = 1;
        o->angle_count = parse_range("--slip-angle", v->text, -CLI_SLIP_ANGLE_MAX, CLI_SLIP_ANGLE_MAX, o->angles);
        return o->angle_count > 0 ? 0 : -1;
    }
    if (opt->id == OPT_SLOPE) {
        o->has_slope = 1;
        o->slope = v->number;
        return 0;
    }
    if (opt->id == OPT_UNCERTAINTY) {
        double n = 0.0;
        if (strcmp(v->text, "linear") == 0) {
            o->uncertainty = 1;
            return 0;
        }
        if (strncmp(v->text, "samples=", 8) == 0 && cli_number("--uncertainty samples", v->text + 8, 2, 1e6, &n) == 0 &&
            n == floor(n)) {
            o->uncertainty = 2;
            o->samples = (int)n;
            return 0;
        }
        cli_error("--uncertainty %s must be linear or samples=N (N whole, 2 to 1e6)", v->text);
        return -1;
    }
    if (opt->id == OPT_THREADS) {
        o->threads = (int)v->number;
        return 0;
    }
    o->plot = v->text;
    return 0;
}

typedef struct sweep_job {
    const cli *c;
    const options *o;
} sweep_job;

/* The fitted values of a terrain that still are (not overridden since)
 * and their covariance; 0 when there are none. */
static int fitted_values(const tt_terrain_entry *e, const char **keys, double *covariance)
{
    const tt_param_info *params = tt_terrain_params(NULL);
    int keep[TT_TERRAIN_FIT_MAX], n = 0;
    for (int j = 0; j < e->fitted_count; ++j)
        if (e->provenance[e->fitted_param[j]] == TT_PROVENANCE_FITTED)
            keep[n++] = j;
    for (int a = 0; a < n; ++a) {
        keys[a] = params[e->fitted_param[keep[a]]].key;
        for (int b = 0; b < n; ++b)
            covariance[a * n + b] = e->covariance[keep[a] * e->fitted_count + keep[b]];
    }
    return n;
}

/* W, DP, M, z0: std, lo, hi each, at one row (NaN where the row failed). */
static int uncertainty_band(const cli *c, int t, int m, const options *o, double value, double slip,
                            tt_status row_status, double *band, char *msg, size_t size)
{
    for (int k = 0; k < BAND_VALUES; ++k)
        band[k] = NAN;
    if (row_status != TT_OK)
        return 0; /* immobilised: no band about a state that is not there */
    const char *keys[TT_TERRAIN_FIT_MAX];
    double cov[TT_TERRAIN_FIT_MAX * TT_TERRAIN_FIT_MAX];
    const int n = fitted_values(&c->terrains[t], keys, cov);
    tt_fit_row row = tt_fit_row_empty(TT_FIT_WHEEL);
    row.slip = slip;
    if (o->by_sinkage)
        row.sinkage = value;
    else
        row.load = value;
    const int targets[4] = {o->by_sinkage ? TT_TARGET_LOAD : -1, TT_TARGET_DP, TT_TARGET_TORQUE,
                            o->by_sinkage ? -1 : TT_TARGET_SINKAGE};
    tt_fit_band b;
    tt_error err;
    if (tt_fit_band_predict(&c->terrains[t].soil, &c->tyre, &c->models[m], keys, n, cov, &row,
                            o->uncertainty == 2 ? o->samples : 0, 1, &b, &err) != TT_OK) {
        snprintf(msg, size, "%s at slip %g: uncertainty: %s", c->terrains[t].name, slip, err.message);
        return -1;
    }
    for (int k = 0; k < 4; ++k) {
        if (targets[k] < 0) { /* the value held: no spread */
            band[3 * k] = 0.0;
            band[3 * k + 1] = band[3 * k + 2] = value;
            continue;
        }
        band[3 * k] = b.std[targets[k]];
        band[3 * k + 1] = b.lower[targets[k]];
        band[3 * k + 2] = b.upper[targets[k]];
    }
    return 0;
}

/* One chain of rows: a terrain, stage and load (or sinkage) over every
 * slip, each load balance warm-started from the last.  Chains are
 * independent, so they run in parallel.  -1 with a message on an error. */
static int sweep_chain(void *ctx, int job, FILE *f, char *msg, size_t size)
{
    const sweep_job *sj = ctx;
    const cli *c = sj->c;
    const options *o = sj->o;
    const int a = job % o->angle_count, rest = job / o->angle_count;
    const int v = rest % o->value_count, m = rest / o->value_count % c->model_count;
    const int t = rest / o->value_count / c->model_count;
    double guess = 0.0;
    /* on a slope the soil carries the weight's normal part */
    const double normal_load = o->has_slope ? o->values[v] * cos(o->slope * M_PI / 180.0) : o->values[v];
    for (int k = 0; k < o->slip_count; ++k) {
        const double slip = o->slips[k];
        tt_error err;
        cli_row row = {c->terrains[t].name, c->model_labels[m], "ok", o->values[v],
                       slip, o->values[v], NULL, 1, 0.0, NULL, 0, NULL};
        tt_status st;
        tt_contact contact;
        tt_sinkage sink;
        tt_kinematics kin = tt_kinematics_at(o->by_sinkage ? o->values[v] : 0.0, slip);
        kin.slip_angle = o->angles[a] * M_PI / 180.0;
        if (o->by_sinkage) {
            st = tt_contact_evaluate(&c->terrains[t].soil, &c->tyre, &c->models[m], &kin, &contact, &err);
            row.contact = &contact;
            row.load = contact.W;
            row.max_load = contact.W;
        } else {
            st = tt_sinkage_solve_kin(&c->terrains[t].soil, &c->tyre, &c->models[m], &kin, normal_load, guess,
                                      &sink, &err);
            if (st == TT_IMMOBILISED)
                tt_sinkage_unanswered(&sink);
            row.contact = &sink.contact;
            row.z0 = sink.z0;
            row.evaluations = sink.evaluations;
            row.max_load = sink.max_load;
            guess = st == TT_OK ? sink.z0 : 0.0; /* warm start along the sweep */
        }
        if (st < 0) {
            snprintf(msg, size, "%s at slip %g: %s", c->terrains[t].name, slip, err.message);
            return -1;
        }
        row.status = cli_status_word(st);
        double extra[CLI_LATERAL_VALUES + CLI_SLOPE_VALUES + BAND_VALUES];
        if (o->has_slip_angle) {
            cli_lateral_values(o->angles[a], row.contact, extra);
            row.extra_count = CLI_LATERAL_VALUES;
        }
        if (o->has_slope) {
            cli_slope_values(o->values[v], o->slope, row.contact->DP, extra + row.extra_count);
            row.extra_count += CLI_SLOPE_VALUES;
        }
        if (o->uncertainty) {
            if (uncertainty_band(c, t, m, o, normal_load, slip, st, extra + row.extra_count, msg, size) != 0)
                return -1;
            row.extra_count += BAND_VALUES;
        }
        row.extra = extra;
        cli_write_row(f, &row, c->tyre.radius);
    }
    return 0;
}

/* Defaults, the sinkages against the radius, the figure and the size. */
static int check_request(options *o, cli *c, plot_request *plot)
{
    if (o->value_count == 0) {
        o->values[0] = QUARTER_CAR_WEIGHT;
        o->value_count = 1;
    }
    if (o->slip_count == 0)
        parse_slips(o, "0:0.9:0.01");
    if (o->angle_count == 0)
        o->angle_count = 1; /* beta = 0 */
    if (o->has_slip_angle && o->uncertainty) {
        cli_error("--uncertainty is not modelled with --slip-angle (the band covers W, DP, M and z0 only)");
        return -1;
    }
    if (o->by_sinkage)
        for (int i = 0; i < o->value_count; ++i)
            if (!(o->values[i] <= c->tyre.radius)) {
                cli_error("--sinkage %g m is deeper than the tyre radius %g m", o->values[i], c->tyre.radius);
                return -1;
            }
    if (o->plot && o->angle_count > 1) {
        cli_error("--plot draws one slip angle (got %d): draw Fy against the slip angle from the CSV", o->angle_count);
        return -1;
    }
    if (o->plot) {
        if (plot_prepare(plot, o->plot, c->output, 1) != 0)
            return -1;
        c->output = plot->csv_path;
        for (int t = 0; t < c->terrain_count; ++t)
            if (plot_check_name(c->terrains[t].name) != 0)
                return -1;
    }
    if (o->has_slope && o->by_sinkage) {
        cli_error("--slope needs --load (the weight on the wheel), not --sinkage");
        return -1;
    }
    int most_fitted = 0;
    for (int t = 0; t < c->terrain_count && o->uncertainty; ++t) {
        const char *keys[TT_TERRAIN_FIT_MAX];
        double cov[TT_TERRAIN_FIT_MAX * TT_TERRAIN_FIT_MAX];
        const int fitted = fitted_values(&c->terrains[t], keys, cov);
        if (fitted == 0) {
            cli_error("--uncertainty: terrain \"%s\" carries no covariance of fitted values (fit one with "
                      "terratyre fit -o FILE and read it with --terrain-file FILE)",
                      c->terrains[t].name);
            return -1;
        }
        most_fitted = fitted > most_fitted ? fitted : most_fitted;
    }
    /* the work is the load balances: one per row, and per row a band's own
     * (a difference per fitted value when linearised, one per draw sampled) */
    const double rows = (double)c->terrain_count * c->model_count * o->value_count * o->angle_count * o->slip_count;
    const double per_row = 1.0 + (o->uncertainty == 2 ? o->samples : o->uncertainty == 1 ? most_fitted : 0);
    if (per_row == 1.0)
        return cli_check_work(c, rows, "result rows");
    char what[96];
    snprintf(what, sizeof what, "load balances (%.4g rows x %.4g each)", rows, per_row);
    return cli_check_work(c, rows * per_row, what);
}

int cmd_sweep(int argc, char **argv, int dry_run)
{
    cli *c;
    options *o = cli_new_command(sizeof *o, &c);
    if (!o)
        return EXIT_MODEL;
    c->command = "sweep";
    const cli_spec spec = {synopsis, 1, 1, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, o};
    int rc = cli_parse(c, argc, argv, &spec);
    if (rc != EXIT_OK || c->help)
        goto done;
    plot_request plot;
    if (check_request(o, c, &plot) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    c->lateral = o->has_slip_angle;
    if (dry_run)
        goto done;
    cli_output out;
    if (cli_output_open_table(&out, c->output) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    cli_write_header(out.f, c, o->by_sinkage ? "slip sweep at given hub sinkage"
                                             : "slip sweep at given load (load-balanced sinkage)");
    if (o->uncertainty == 1)
        fprintf(out.f, "# uncertainty: linearised from the fitted covariance; KEY_lo, KEY_hi = value -+ 1.96 std\n");
    else if (o->uncertainty == 2)
        fprintf(out.f, "# uncertainty: %d draws from the fitted covariance; KEY_lo, KEY_hi = 2.5 and 97.5 "
                       "percentiles\n", o->samples);
    char extra_names[512];
    snprintf(extra_names, sizeof extra_names, "%s%s%s", o->has_slip_angle ? CLI_LATERAL_COLUMNS : "",
             o->has_slope ? CLI_SLOPE_COLUMNS : "", o->uncertainty ? BAND_COLUMNS : "");
    cli_write_columns(out.f, extra_names);
    const sweep_job job = {c, o};
    const int chains = c->terrain_count * c->model_count * o->value_count * o->angle_count;
    const int ok = cli_run_ordered(o->threads > 0 ? o->threads : cli_cores(), chains, sweep_chain,
                                   (void *)&job, out.f, "sweep", o->slip_count) == 0;
    if (cli_output_close(&out, ok) != 0 || !ok)
        rc = ok ? EXIT_USAGE : EXIT_MODEL;
    if (rc == EXIT_OK && o->plot) {
        FILE *script = plot_begin(&plot, "terratyre sweep");
        const sweep_plot sp = {c, o->by_sinkage, o->values, o->value_count, o->slip_count, o->uncertainty != 0};
        if (script)
            plot_sweep_script(script, &sp);
        if (!script || plot_finish(&plot, script) != 0)
            rc = EXIT_MODEL;
    }
done:
    cli_free(c);
    free(c);
    free(o);
    return rc;
}

/* terratyre fit: terrain parameters from measurements (docs/calibration.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "fit_data.h"
#include "fit_report.h"
#include "plot.h"
#include "read_files.h"

#define MAX_FILES 16

static const char synopsis[] =
    "usage: terratyre fit --data FILE.csv [--data FILE ...] --fit n,kphi,c,phi,K\n"
    "                     [--columns KEY=HEADER,...] [--terrain START] [--tyre ...] [--stage ...]\n"
    "                     [-o FITTED.toml] [--residuals FILE.csv] [--plot FIG]\n"
    "\n"
    "Least-squares fit of terrain parameters to measured rows: single-wheel runs (slip\n"
    "with the load or the hub sinkage; drawbar pull, torque, sinkage or load measured),\n"
    "plate tests (pressure against sinkage, loading and unloading) and shear-box tests\n"
    "(shear stress against displacement).  Each residual is divided by its standard\n"
    "deviation: the KEY_std column, else --sigma, else the scatter of repeated\n"
    "conditions.  A bounded Levenberg-Marquardt runs from the start terrain and from\n"
    "--starts - 1 scattered points; the report gives the values with standard errors\n"
    "and correlations (from the Jacobian at the optimum), the RMSE per target, and on\n"
    "request a bootstrap and leave-one-condition-out cross-validation.  -o writes the\n"
    "fitted terrain as a terrain file (--terrain-file) with the fitted values marked\n"
    "and their covariance, which sweep --uncertainty propagates.  Exit status 1 when\n"
    "the fit does not converge (the best point is reported, no record written).\n"
    "\n"
    "Column KEYs (default header names in brackets): slip [slip], load [load_N],\n"
    "sinkage [sinkage_m], width [width_m], unload_from [unload_from_m], normal\n"
    "[normal_stress_Pa], displacement [displacement_m], group [condition], DP\n"
    "[drawbar_pull_N], torque [torque_Nm], pressure [pressure_Pa], shear\n"
    "[shear_stress_Pa], and KEY_std for each measured one [drawbar_pull_std_N, ...].\n"
    "\n";

enum {
    OPT_DATA = 1, OPT_FIT, OPT_COLUMNS, OPT_KIND, OPT_INPUT, OPT_TARGETS, OPT_SIGMA, OPT_LOSS,
    OPT_LOSS_SCALE, OPT_STARTS, OPT_SEED, OPT_ITERATIONS, OPT_ABSOLUTE, OPT_BOOTSTRAP, OPT_CROSS, OPT_CROSS_BY,
    OPT_LOWER, OPT_UPPER, OPT_NAME, OPT_DATE, OPT_RESIDUALS, OPT_PLOT
};
static const cli_option own_rows[] = {
    {"--data", "FILE", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "measured rows, CSV with a header line ('#' comments); repeat for several files", OPT_DATA},
    {"--fit", "KEY,...", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "terrain values to fit (any of n n1 n2 kc kphi k1 k2 kc_prime kphi_prime gamma c phi K\n"
     "k0 Au c1 c2 that the start terrain's law reads)", OPT_FIT},
    {"--columns", "KEY=HEADER,...", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "the header name of a column (see the KEYs above); KEY= leaves that column unread\n"
     "(DP_std= weighs DP by the scatter of repeats instead)", OPT_COLUMNS},
    {"--kind", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_FIT_KIND, CLI_NO_TABLE, NULL,
     "the kind of every data file (default: from its columns)", OPT_KIND},
    {"--wheel-input", "load|sinkage", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "what a wheel row holds fixed (default: load when there is a load column)", OPT_INPUT},
    {"--targets", "T,...", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "measured quantities to fit: DP torque sinkage load pressure shear (default: every one\n"
     "the files have)", OPT_TARGETS},
    {"--sigma", "T=VALUE,...", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "standard deviation of a target [SI] where the file has no T_std column", OPT_SIGMA},
    {"--loss", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_FIT_LOSS, CLI_NO_TABLE, NULL,
     "loss on the standardised residuals (default linear)", OPT_LOSS},
    {"--loss-scale", "S", CLI_NUMBER, 1e-6, 1e6, 0, CLI_NO_TABLE, NULL,
     "where a robust loss turns from quadratic, in standard deviations (default 1)", OPT_LOSS_SCALE},
    {"--starts", "N", CLI_WHOLE, 1, 10000, 0, CLI_NO_TABLE, NULL,
     "starting points: the start terrain and N - 1 scattered ones (default 8)", OPT_STARTS},
    {"--seed", "N", CLI_WHOLE, 0, 4294967295.0, 0, CLI_NO_TABLE, NULL,
     "seed of the scattered starts and the bootstrap (default 1)", OPT_SEED},
    {"--max-iterations", "N", CLI_WHOLE, 1, 1000000, 0, CLI_NO_TABLE, NULL,
     "Levenberg-Marquardt iterations per start (default 200)", OPT_ITERATIONS},
    {"--absolute-sigma", NULL, CLI_FLAG, 0, 0, 0, CLI_NO_TABLE, NULL,
     "the sigmas are true standard deviations: do not scale the covariance by the reduced\n"
     "chi-square", OPT_ABSOLUTE},
    {"--bootstrap", "N", CLI_WHOLE, 2, 100000, 0, CLI_NO_TABLE, NULL,
     "also N bootstrap refits over the rows for the standard errors", OPT_BOOTSTRAP},
    {"--cross-validate", NULL, CLI_FLAG, 0, 0, 0, CLI_NO_TABLE, NULL,
     "also leave each condition (group) out, refit and predict it", OPT_CROSS},
    {"--cross-validate-by", "condition|slip_angle", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "the same, leaving out each condition or each slip angle (to the degree) in turn,\n"
     "with the RMSE of each left-out angle", OPT_CROSS_BY},
    {"--lower", "KEY=VALUE,...", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "lower bounds (SI, phi in degrees) inside the parameter table's", OPT_LOWER},
    {"--upper", "KEY=VALUE,...", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "upper bounds, the same way", OPT_UPPER},
    {"--name", "NAME", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "name of the fitted terrain (default: the first data file's name)", OPT_NAME},
    {"--date", "YYYY-MM-DD", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "the date in the record's provenance (default: today, UTC)", OPT_DATE},
    {"--residuals", "FILE", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "every row with its prediction and residual, as CSV", OPT_RESIDUALS},
    {"--plot", "FIG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "measured points with error bars against the fitted curves, residuals below (.png,\n"
     ".svg or .pdf; data in FIG.csv, script in FIG.gp)", OPT_PLOT},
};

static int parse_targets(fit_options *o, const char *text)
{
    const tt_choice_info *targets = tt_choice(TT_CHOICE_FIT_TARGET);
    char *buf = strdup(text), *save = NULL;
    int rc = buf ? 0 : -1;
    for (char *t = buf ? strtok_r(buf, ",", &save) : NULL; t && rc == 0; t = strtok_r(NULL, ",", &save)) {
        const int k = tt_choice_lookup(targets, t);
        if (k < 0) {
            char names[256];
            tt_choice_names(targets, ", ", names, sizeof names);
            cli_error("--targets %s is not a target (%s)", t, names);
            rc = -1;
        } else {
            o->request.targets[k] = 1;
        }
    }
    free(buf);
    return rc;
}

/* KEY=VALUE,... of targets (--sigma) or of terrain values (--lower/--upper). */
static int parse_assignments(fit_options *o, const char *option, const char *text, int id)
{
    char *buf = strdup(text), *save = NULL;
    int rc = buf ? 0 : -1;
    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    for (char *t = buf ? strtok_r(buf, ",", &save) : NULL; t && rc == 0; t = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(t, '=');
        double v;
        if (!eq) {
            cli_error("%s '%s' must be KEY=VALUE", option, t);
            rc = -1;
            break;
        }
        *eq = '\0';
        if (id == OPT_SIGMA) {
            const int k = tt_choice_lookup(tt_choice(TT_CHOICE_FIT_TARGET), t);
            if (k < 0 || cli_number(option, eq + 1, 1e-300, 1e300, &v) != 0) {
                if (k < 0)
                    cli_error("%s %s: not a target (DP, torque, sinkage, load, pressure, shear)", option, t);
                rc = -1;
            } else {
                o->request.sigma[k] = v;
            }
            continue;
        }
        const tt_param_info *info = tt_param_find(params, count, t);
        if (!info || cli_number(option, eq + 1, -1e300, 1e300, &v) != 0) {
            if (!info)
                cli_error("%s %s: not a terrain value", option, t);
            rc = -1;
            continue;
        }
        if (o->bound_count == FIT_MAX_BOUNDS) {
            cli_error("%s: too many bounds", option);
            rc = -1;
            continue;
        }
        o->bounds[o->bound_count].info = info;
        o->bounds[o->bound_count].upper = id == OPT_UPPER;
        o->bounds[o->bound_count++].value = tt_param_from_shown(info, v);
    }
    free(buf);
    return rc;
}

/* YYYY-MM-DD in digits, month 1-12, day 1-31. */
static int is_date(const char *s)
{
    if (strlen(s) != 10 || s[4] != '-' || s[7] != '-')
        return 0;
    for (int i = 0; i < 10; ++i)
        if (i != 4 && i != 7 && !(s[i] >= '0' && s[i] <= '9'))
            return 0;
    const int month = (s[5] - '0') * 10 + (s[6] - '0'), day = (s[8] - '0') * 10 + (s[9] - '0');
    return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

static int cross_validate_by(fit_options *o, const char *text)
{
    if (strcmp(text, "slip_angle") != 0 && strcmp(text, "condition") != 0) {
        cli_error("--cross-validate-by '%s': leave out by condition or slip_angle", text);
        return -1;
    }
    o->cross_validate = strcmp(text, "slip_angle") == 0 ? FIT_CV_SLIP_ANGLE : FIT_CV_CONDITION;
    return 0;
}

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    fit_options *o = ctx;
    switch (opt->id) {
    case OPT_DATA:
        if (o->file_count == MAX_FILES) {
            cli_error("--data: at most %d files", MAX_FILES);
            return -1;
        }
        o->files[o->file_count++] = v->text;
        return 0;
    case OPT_FIT:
        o->fit = v->text;
        return 0;
    case OPT_COLUMNS:
        return fit_data_columns(&o->request, v->text);
    case OPT_KIND:
        o->request.kind = v->choice;
        return 0;
    case OPT_INPUT:
        if (strcmp(v->text, "load") != 0 && strcmp(v->text, "sinkage") != 0) {
            cli_error("--wheel-input %s must be load or sinkage", v->text);
            return -1;
        }
        o->request.input_sinkage = strcmp(v->text, "sinkage") == 0;
        return 0;
    case OPT_TARGETS:
        return parse_targets(o, v->text);
    case OPT_SIGMA:
    case OPT_LOWER:
    case OPT_UPPER:
        return parse_assignments(o, opt->name, v->text, opt->id);
    case OPT_LOSS:
        o->loss = v->choice;
        return 0;
    case OPT_LOSS_SCALE:
        o->loss_scale = v->number;
        return 0;
    case OPT_STARTS:
    case OPT_ITERATIONS:
    case OPT_BOOTSTRAP:
        *(opt->id == OPT_STARTS ? &o->starts : opt->id == OPT_ITERATIONS ? &o->max_iterations : &o->bootstrap) =
            (int)v->number;
        return 0;
    case OPT_SEED:
        o->seed = (unsigned long long)v->number;
        return 0;
    case OPT_ABSOLUTE:
        o->absolute_sigma = 1;
        return 0;
    case OPT_CROSS:
        o->cross_validate = FIT_CV_CONDITION;
        return 0;
    case OPT_CROSS_BY:
        return cross_validate_by(o, v->text);
    case OPT_NAME: /* the record's name, as the terrain readers hold it */
        if (!v->text[0] || strlen(v->text) >= sizeof ((tt_terrain_entry *)0)->name) {
            cli_error("--name '%.80s%s' is %zu characters: a terrain's name has 1 to %zu", v->text,
                      strlen(v->text) > 80 ? "..." : "", strlen(v->text), sizeof ((tt_terrain_entry *)0)->name - 1);
            return -1;
        }
        o->name = v->text;
        return 0;
    case OPT_DATE:
        if (!is_date(v->text)) {
            cli_error("--date %s must be a date YYYY-MM-DD (month 01-12, day 01-31)", v->text);
            return -1;
        }
        o->date = v->text;
        return 0;
    case OPT_RESIDUALS:
        o->residuals = v->text;
        return 0;
    default:
        o->plot = v->text;
        return 0;
    }
}

/* The problem from the options: parameters, bounds, rows, settings. */
static int build_problem(fit_options *o, const cli *c, tt_fit_problem *p)
{
    *p = tt_fit_problem_default();
    p->rows = o->data.rows;
    p->row_count = o->data.count;
    p->start = c->terrains[0].soil;
    p->tyre = c->tyre;
    p->model = c->models[0];
    p->loss = (tt_fit_loss)o->loss;
    p->loss_scale = o->loss_scale;
    p->starts = o->starts;
    p->seed = o->seed;
    p->max_iterations = o->max_iterations;
    p->absolute_sigma = o->absolute_sigma;
    char *save = NULL;
    for (char *k = strtok_r(o->fit_keys, ",", &save); k; k = strtok_r(NULL, ",", &save)) {
        if (p->param_count == TT_FIT_MAX_PARAMS) {
            cli_error("--fit: at most %d values", TT_FIT_MAX_PARAMS);
            return -1;
        }
        p->params[p->param_count++] = k;
    }
    int values = 0;
    for (size_t i = 0; i < o->data.count; ++i)
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            values += !isnan(o->data.rows[i].measured[t]);
    if (values <= p->param_count) {
        cli_error("%s%s: %zu rows with %d measured values for %d parameters (--fit %s): a fit needs more values "
                  "than parameters", o->files[0], o->file_count > 1 ? " and the other files" : "", o->data.count,
                  values, p->param_count, o->fit);
        return -1;
    }
    for (int b = 0; b < o->bound_count; ++b) {
        int j = 0;
        while (j < p->param_count && strcmp(p->params[j], o->bounds[b].info->key) != 0)
            ++j;
        if (j == p->param_count) {
            cli_error("%s %s: not among the values to fit (--fit %s)", o->bounds[b].upper ? "--upper" : "--lower",
                      o->bounds[b].info->key, o->fit);
            return -1;
        }
        (o->bounds[b].upper ? p->upper : p->lower)[j] = o->bounds[b].value;
    }
    return 0;
}

static void default_name(fit_options *o)
{
    if (o->name)
        return;
    const char *base = strrchr(o->files[0], '/');
    base = base ? base + 1 : o->files[0];
    snprintf(o->name_buf, sizeof o->name_buf, "%s", base);
    char *dot = strrchr(o->name_buf, '.');
    if (dot && dot != o->name_buf)
        *dot = '\0';
    o->name = o->name_buf;
}

static void today(fit_options *o)
{
    if (o->date)
        return;
    const time_t now = time(NULL);
    struct tm tm;
    gmtime_r(&now, &tm);
    strftime(o->date_buf, sizeof o->date_buf, "%Y-%m-%d", &tm);
    o->date = o->date_buf;
}

static int check_request(fit_options *o, const cli *c)
{
    if (o->file_count == 0 || !o->fit) {
        cli_error("fit needs --data FILE and --fit KEY,... (the values to fit); see --help");
        return -1;
    }
    if (c->output && o->residuals && cli_same_file(c->output, o->residuals)) {
        cli_error("-o and --residuals name the same file %s", c->output);
        return -1;
    }
    /* no output onto a file the fit reads, refused before the work */
    for (int f = 0; f < o->file_count; ++f)
        cli_note_input(o->files[f], "--data file");
    const char *const outputs[2][2] = {{"-o", c->output}, {"--residuals", o->residuals}};
    for (int i = 0; i < 2; ++i) {
        const char *input = cli_input_at(outputs[i][1]);
        if (input) {
            cli_error("%s %s is the %s this command reads; give the output another name", outputs[i][0],
                      outputs[i][1], input);
            return -1;
        }
    }
    plot_request figure;
    if (o->plot && plot_prepare(&figure, o->plot, o->residuals, 2) != 0)
        return -1;
    o->fit_keys = strdup(o->fit);
    return o->fit_keys ? 0 : -1;
}

int cmd_fit(int argc, char **argv, int dry_run)
{
    cli *c;
    fit_options *o = cli_new_command(sizeof *o, &c);
    if (!o)
        return EXIT_MODEL;
    o->request = fit_data_request_default();
    const tt_fit_problem defaults = tt_fit_problem_default();
    o->loss_scale = defaults.loss_scale;
    o->starts = defaults.starts;
    o->seed = defaults.seed;
    o->max_iterations = defaults.max_iterations;
    c->command = "fit";
    const cli_spec spec = {synopsis, 0, 0, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, o};
    int rc = cli_parse(c, argc, argv, &spec);
    if (rc != EXIT_OK || c->help)
        goto done;
    rc = EXIT_USAGE;
    if (check_request(o, c) != 0)
        goto done;
    for (int f = 0; f < o->file_count; ++f)
        if (fit_data_read(&o->data, o->files[f], &o->request) != 0)
            goto done;
    if (fit_data_finish(&o->data, &o->request) != 0)
        goto done;
    tt_fit_problem problem;
    if (build_problem(o, c, &problem) != 0)
        goto done;
    /* the work: every row's prediction in each fit's Jacobian, over the
     * starts, the bootstrap and the left-out groups; a wheel row's is a load
     * balance, a plate or shear row's a closed form */
    const double fits = o->starts + o->bootstrap + (o->cross_validate ? o->data.groups.count : 0);
    double wheel_rows = 0.0;
    for (size_t i = 0; i < o->data.count; ++i)
        wheel_rows += o->data.rows[i].kind == TT_FIT_WHEEL;
    char wheel_work[128], row_work[128];
    snprintf(wheel_work, sizeof wheel_work, "load balances (%.0f wheel rows x %.4g fits x %d values + 1)",
             wheel_rows, fits, problem.param_count);
    snprintf(row_work, sizeof row_work, "predictions (%zu rows x %.4g fits x %d values + 1)", o->data.count, fits,
             problem.param_count);
    if (cli_check_work(c, wheel_rows * fits * (problem.param_count + 1), wheel_work) != 0 ||
        cli_check_work_limit(c, (double)o->data.count * fits * (problem.param_count + 1), CLI_MAX_PREDICTIONS,
                             row_work) != 0)
        goto done;
    default_name(o);
    today(o);
    if (dry_run) {
        rc = EXIT_OK;
        goto done;
    }
    rc = fit_report_run(o, c, &problem);
done:
    fit_data_free(&o->data);
    fit_data_request_free(&o->request);
    free(o->fit_keys);
    cli_free(c);
    free(c);
    free(o);
    return rc;
}

/* terratyre fit: run the fit and give back the report, the record, the
 * residual table and the figure. */
#include "fit_report.h"
#include "fit_rmse.h"
#include "run_header.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "escape.h"
#include "fit_record.h"
#include "plot_fit.h"
#include "plot.h"

#define CURVE_POINTS 121
#define MAX_CURVES 8

static double seconds_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const tt_param_info *param_of(const tt_fit_problem *p, int j)
{
    size_t count;
    const tt_param_info *table = tt_terrain_params(&count);
    return tt_param_find(table, count, p->params[j]);
}

static double shown_scale(const tt_param_info *info)
{
    return info->shown_scale != 0.0 ? info->shown_scale : 1.0;
}

static const char *shown_unit(const tt_param_info *info)
{
    return info->shown_unit ? info->shown_unit : info->unit;
}

static void print_setup(FILE *f, const fit_options *o, const cli *c, const tt_fit_problem *p)
{
    int kinds[TT_FIT_KIND_COUNT] = {0};
    for (size_t i = 0; i < p->row_count; ++i)
        ++kinds[p->rows[i].kind];
    fprintf(f, "terratyre fit: %zu rows from", p->row_count);
    for (int k = 0; k < o->file_count; ++k) {
        fputc(' ', f);
        cli_write_escaped(f, o->files[k]);
    }
    fprintf(f, " (");
    for (int k = 0, first = 1; k < TT_FIT_KIND_COUNT; ++k)
        if (kinds[k]) {
            fprintf(f, "%s%d %s", first ? "" : ", ", kinds[k], tt_fit_kind_name((tt_fit_kind)k));
            first = 0;
        }
    fprintf(f, "), %d conditions\n", o->data.groups.count);
    fputs("start terrain: ", f);
    cli_write_escaped(f, c->terrains[0].name);
    fprintf(f, " (law %s)\n", tt_pressure_law_name(p->start.law));
    if (kinds[TT_FIT_WHEEL]) {
        char buf[512];
        cli_model_summary(&p->model, buf, sizeof buf);
        fprintf(f, "wheel rows: tyre r = %g m, b = %g m, lugs %g m; model %s: %s\n", p->tyre.radius,
                p->tyre.width, p->tyre.lug_height, c->model_labels[0], buf);
    }
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        if (o->data.target_used[t])
            fprintf(f, "target %-9s sigma from %s\n", tt_fit_target_name((tt_fit_target)t),
                    o->data.sigma_origin[t]);
    fprintf(f, "loss %s", tt_fit_loss_name(p->loss));
    if (p->loss != TT_FIT_LOSS_LINEAR)
        fprintf(f, " (scale %g sigma)", p->loss_scale);
    fprintf(f, ", %d starts (seed %llu), covariance %s\n", p->starts, p->seed,
            p->absolute_sigma ? "from the sigmas as given" : "scaled by the reduced chi-square");
}

static void print_values(FILE *f, const tt_fit_problem *p, const tt_fit_result *r, const double *boot)
{
    fprintf(f, "\n%-11s %14s %14s %9s  %-10s%s\n", "value", "fitted", "std error", "rel", "unit",
            boot ? "    bootstrap" : "");
    for (int j = 0; j < p->param_count; ++j) {
        const tt_param_info *info = param_of(p, j);
        const double k = shown_scale(info), v = r->value[j] * k, e = r->std_error[j] * fabs(k);
        fprintf(f, "%-11s %14.6g %14.4g %8.1f%%  %-10s", info->key, v, e, v != 0.0 ? 100.0 * e / fabs(v) : 0.0,
                shown_unit(info));
        if (boot)
            fprintf(f, " %12.4g", boot[j] * fabs(k));
        if (r->at_bound[j])
            fprintf(f, "  at its %s bound (held; no error)", r->at_bound[j] < 0 ? "lower" : "upper");
        else if (r->unidentified[j])
            fprintf(f, "  unidentified");
        else if (v != 0.0 && e > 0.5 * fabs(v))
            fprintf(f, "  poorly identified");
        fprintf(f, "\n");
    }
    fprintf(f, "\ncorrelation%*s", 1, "");
    for (int j = 0; j < p->param_count; ++j)
        fprintf(f, " %7s", p->params[j]);
    fprintf(f, "\n");
    for (int j = 0; j < p->param_count; ++j) {
        fprintf(f, "%-11s ", p->params[j]);
        for (int k = 0; k < p->param_count; ++k)
            fprintf(f, " %7.3f", r->correlation[j * p->param_count + k]);
        fprintf(f, "\n");
    }
    for (int j = 0; j < p->param_count; ++j)
        for (int k = j + 1; k < p->param_count; ++k) {
            const double rho = r->correlation[j * p->param_count + k];
            if (fabs(rho) > 0.95)
                fprintf(f, "%s and %s correlate at %.3f: the data fix a combination of the two more than "
                           "each\n", p->params[j], p->params[k], rho);
        }
    fprintf(f, "condition number of the scaled normal matrix: %.3g\n", r->condition);
}

static void put_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, ",%.10g", v);
    else
        fputs(",", f);
}

/* The measured rows with their fits (and cross-validated predictions). */
static int write_rows(FILE *f, const fit_options *o, const tt_fit_problem *p, const tt_fit_result *r,
                      const double *cv)
{
    const int *used = o->data.target_used;
    fputs("series,file,line,kind,group,slip,load,sinkage,width,unload_from,normal,displacement", f);
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        if (used[t]) {
            const char *n = tt_fit_target_name((tt_fit_target)t);
            fprintf(f, ",%s_measured,%s_sigma,%s_fit,%s_residual%s%s%s", n, n, n, n, cv ? "," : "", cv ? n : "",
                    cv ? "_cv" : "");
        }
    fputc('\n', f);
    for (size_t i = 0; i < p->row_count; ++i) {
        const tt_fit_row *row = &p->rows[i];
        double pred[TT_TARGET_COUNT];
        tt_error err;
        if (tt_fit_predict(p, &r->soil, row, pred, &err) != TT_OK) {
            cli_error("%s:%d: %s", o->data.row_file[i], row->line, err.message);
            return -1;
        }
        fprintf(f, "data,");
        escape_csv(f, o->data.row_file[i]);
        fprintf(f, ",%d,%s,%d", row->line, tt_fit_kind_name(row->kind), row->group);
        const double inputs[] = {row->slip,        row->load,   row->sinkage,     row->width,
                                 row->unload_from, row->normal, row->displacement};
        for (size_t k = 0; k < sizeof inputs / sizeof inputs[0]; ++k)
            put_number(f, inputs[k]);
        for (int t = 0; t < TT_TARGET_COUNT; ++t) {
            if (!used[t])
                continue;
            const int has = !isnan(row->measured[t]);
            put_number(f, row->measured[t]);
            put_number(f, has ? row->sigma[t] : NAN);
            put_number(f, has ? pred[t] : NAN);
            put_number(f, has ? (pred[t] - row->measured[t]) / row->sigma[t] : NAN);
            if (cv)
                put_number(f, cv[i * TT_TARGET_COUNT + t]);
        }
        fputc('\n', f);
    }
    return 0;
}

/* The fitted curves through the data of the first kind: over slip at the
 * mean load (wheel), over sinkage per plate width, over displacement per
 * normal stress. */
static int write_curves(FILE *f, const fit_options *o, const tt_fit_problem *p, const tt_fit_result *r,
                        fit_plot *plot, const double *cv)
{
    const tt_fit_kind kind = p->rows[0].kind;
    double keys[MAX_CURVES], extent[MAX_CURVES], lo[MAX_CURVES], sum[MAX_CURVES];
    int count[MAX_CURVES], curves = 0;
    for (size_t i = 0; i < p->row_count; ++i) {
        const tt_fit_row *row = &p->rows[i];
        if (row->kind != kind || (kind == TT_FIT_PLATE && !isnan(row->unload_from)))
            continue;
        const double key = kind == TT_FIT_WHEEL ? 0.0 : kind == TT_FIT_PLATE ? row->width : row->normal;
        const double x = kind == TT_FIT_WHEEL ? row->slip : kind == TT_FIT_PLATE ? row->sinkage : row->displacement;
        const double level = kind == TT_FIT_WHEEL ? (isfinite(row->load) ? row->load : row->sinkage) : 0.0;
        int c = 0;
        while (c < curves && keys[c] != key)
            ++c;
        if (c == curves) {
            if (curves == MAX_CURVES)
                continue;
            keys[c] = key;
            extent[c] = x;
            lo[c] = x;
            sum[c] = 0.0;
            count[c] = 0;
            ++curves;
        }
        extent[c] = fmax(extent[c], x);
        lo[c] = fmin(lo[c], x);
        sum[c] += level;
        ++count[c];
    }
    plot->curve_count = curves;
    plot->curve_rows = CURVE_POINTS;
    for (int c = 0; c < curves; ++c) {
        tt_fit_row row = tt_fit_row_empty(kind);
        const double mean = sum[c] / count[c];
        const int by_load = kind == TT_FIT_WHEEL && isfinite(p->rows[0].load);
        if (kind == TT_FIT_WHEEL) {
            snprintf(plot->curve_label[c], sizeof plot->curve_label[c], "fit, mean %s %.3g %s", by_load ? "load" : "sinkage",
                     mean, by_load ? "N" : "m");
            (by_load ? &row.load : &row.sinkage)[0] = mean;
        } else if (kind == TT_FIT_PLATE) {
            snprintf(plot->curve_label[c], sizeof plot->curve_label[c], "fit, width %.3g m", keys[c]);
            row.width = keys[c];
        } else {
            snprintf(plot->curve_label[c], sizeof plot->curve_label[c], "fit, %.3g kPa", keys[c] / 1e3);
            row.normal = keys[c];
        }
        const double from = kind == TT_FIT_WHEEL ? lo[c] : 0.0;
        for (int k = 0; k < CURVE_POINTS; ++k) {
            const double x = from + (extent[c] - from) * k / (CURVE_POINTS - 1.0);
            double pred[TT_TARGET_COUNT];
            if (kind == TT_FIT_WHEEL)
                row.slip = x;
            else if (kind == TT_FIT_PLATE)
                row.sinkage = x;
            else
                row.displacement = x;
            const int ok = tt_fit_predict(p, &r->soil, &row, pred, NULL) == TT_OK;
            fprintf(f, "fit,,,%s,%d", tt_fit_kind_name(kind), c);
            const double inputs[] = {row.slip, row.load, row.sinkage, row.width, row.unload_from, row.normal,
                                     row.displacement};
            for (size_t i = 0; i < sizeof inputs / sizeof inputs[0]; ++i)
                put_number(f, inputs[i]);
            for (int t = 0; t < TT_TARGET_COUNT; ++t)
                if (o->data.target_used[t]) {
                    fputs(",,", f);
                    put_number(f, ok ? pred[t] : NAN);
                    fputs(",", f);
                    if (cv)
                        fputs(",", f);
                }
            fputc('\n', f);
        }
    }
    return 0;
}

static int write_table(const char *path, const fit_options *o, const cli *c, const tt_fit_problem *p,
                       const tt_fit_result *r, const double *cv, fit_plot *plot)
{
    cli_output out;
    if (cli_output_open_table(&out, path) != 0)
        return -1;
    cli_write_header(out.f, c, "measured rows against the fitted model (SI units)");
    int rc = write_rows(out.f, o, p, r, cv);
    if (rc == 0 && plot)
        rc = write_curves(out.f, o, p, r, plot, cv);
    return cli_output_close(&out, rc == 0) != 0 || rc != 0 ? -1 : 0;
}

static int draw(const fit_options *o, const cli *c, const tt_fit_problem *p, const tt_fit_result *r,
                const double *cv)
{
    plot_request req;
    if (plot_prepare(&req, o->plot, o->residuals, 2) != 0)
        return -1;
    fit_plot fp = {c, o, p->rows[0].kind, {0}, (long)p->row_count, 0, 0, {""}};
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        fp.targets[t] = o->data.target_used[t];
    if (write_table(req.csv_path, o, c, p, r, cv, &fp) != 0)
        return -1;
    FILE *script = plot_begin(&req, "terratyre fit");
    if (script)
        plot_fit_script(script, &fp);
    return !script || plot_finish(&req, script) != 0 ? -1 : 0;
}

static void say_written(FILE *rep, const char *name, const char *path)
{
    fputs("fitted terrain \"", rep);
    cli_write_escaped(rep, name);
    fputs("\" written to ", rep);
    cli_write_escaped(rep, path);
    fputs(" (use it with --terrain-file)\n", rep);
}

/* What a converged fit still says about itself: in the report, and on
 * stderr when the report is not there. */
static void print_warnings(FILE *rep, const tt_fit_problem *problem, const tt_fit_result *res)
{
    char warnings[4096];
    if (tt_fit_warnings_text(problem, res, warnings, sizeof warnings) == 0)
        return;
    fputc('\n', rep);
    for (char *line = strtok(warnings, "\n"); line; line = strtok(NULL, "\n")) {
        fprintf(rep, "warning: %s\n", line);
        if (rep != stderr)
            fprintf(stderr, "terratyre fit: warning: %s\n", line);
    }
}

/* --cross-validate(-by): *cv gets the left-out predictions (freed by the
 * caller); the RMSE lines to rep.  -1 (said, nothing held). */
static int cross_validate(FILE *rep, const fit_options *o, const tt_fit_problem *problem, const tt_fit_result *res,
                          double **cv_out)
{
    double *cv = malloc(sizeof(double) * problem->row_count * TT_TARGET_COUNT);
    if (!cv) {
        cli_error("cross-validation: out of memory");
        return -1;
    }
    if (o->cross_validate == FIT_CV_SLIP_ANGLE) {
        if (fit_cross_validate_by_angle(rep, problem, res, cv) != 0) {
            free(cv);
            return -1;
        }
        *cv_out = cv;
        return 0;
    }
    double cv_rmse[TT_TARGET_COUNT];
    int unpredicted = 0;
    tt_error err;
    if (tt_fit_cross_validate(problem, res, cv, cv_rmse, &unpredicted, &err) != TT_OK) {
        cli_error("cross-validation: %s", err.message);
        free(cv);
        return -1;
    }
    char what[96];
    snprintf(what, sizeof what, "RMSE leaving each of %d conditions out:", o->data.groups.count);
    print_rmse(rep, what, cv_rmse, res->target_rows);
    if (unpredicted)
        fprintf(rep, "  (%d left-out rows not predicted: the refit without them immobilises the wheel there)\n",
                unpredicted);
    *cv_out = cv;
    return 0;
}

int fit_report_run(const fit_options *o, const cli *c, const tt_fit_problem *problem)
{
    const int record_to_stdout = c->output && strcmp(c->output, "-") == 0;
    FILE *rep = record_to_stdout ? stderr : stdout;
    print_setup(rep, o, c, problem);
    tt_fit_result res;
    tt_error err;
    const double t0 = seconds_now();
    const tt_status st = tt_fit_run(problem, &res, &err);
    const double elapsed = seconds_now() - t0;
    if (st < 0) {
        cli_error("%s", err.message);
        return st == TT_ERR_INVALID ? EXIT_USAGE : EXIT_MODEL;
    }
    fprintf(rep, "\n%s: %s (%d iterations; %d of %d starts reach the best cost; %ld row evaluations, %.3g s)\n",
            res.converged ? "converged" : "NOT CONVERGED", res.message, res.iterations, res.starts_agreeing,
            res.starts_run, res.evaluations, elapsed);
    fprintf(rep, "chi-square %.6g for %d measured values and %d degrees of freedom (reduced %.4g)\n", res.chi2,
            res.residual_count, res.dof, res.chi2 / res.dof);
    double boot[TT_FIT_MAX_PARAMS];
    int boot_failed = 0, have_boot = 0;
    if (o->bootstrap > 0) {
        if (tt_fit_bootstrap(problem, &res, o->bootstrap, boot, &boot_failed, &err) != TT_OK) {
            cli_error("bootstrap: %s", err.message);
            return EXIT_MODEL;
        }
        have_boot = 1;
    }
    print_values(rep, problem, &res, have_boot ? boot : NULL);
    print_warnings(rep, problem, &res);
    if (have_boot)
        fprintf(rep, "bootstrap: %d resamples of the rows, %d left out (not converged)\n", o->bootstrap,
                boot_failed);
    fprintf(rep, "\n");
    print_rmse(rep, "RMSE of the fit:                    ", res.rmse, res.target_rows);
    double *cv = NULL;
    if (o->cross_validate && cross_validate(rep, o, problem, &res, &cv) != 0)
        return EXIT_MODEL;
    int rc = EXIT_OK;
    if (!res.converged) {
        cli_error("the fit did not converge (%s); the best point found is reported above%s", res.message,
                  c->output ? " and no record was written" : "");
        rc = EXIT_MODEL;
    } else if (c->output) {
        cli_output out;
        if (cli_output_open(&out, record_to_stdout ? NULL : c->output) != 0) {
            free(cv);
            return EXIT_USAGE;
        }
        fit_record_write(out.f, o, c, problem, &res);
        if (cli_output_close(&out, 1) != 0)
            rc = EXIT_USAGE;
        else if (!record_to_stdout)
            say_written(rep, o->name, c->output);
    }
    if (rc == EXIT_OK && o->plot)
        rc = draw(o, c, problem, &res, cv) == 0 ? EXIT_OK : EXIT_MODEL;
    else if (rc == EXIT_OK && o->residuals)
        rc = write_table(o->residuals, o, c, problem, &res, cv, NULL) == 0 ? EXIT_OK : EXIT_USAGE;
    free(cv);
    return rc;
}

/* terratyre fit -o: the fitted terrain as a record of the terrain files
 * (data/terrains.toml's format), read back with --terrain-file. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "escape.h"
#include "fit_record.h"
#include "run_header.h"

static void key_list(FILE *f, const char *key, const char *const *items, int count)
{
    fprintf(f, "%s = [", key);
    for (int k = 0; k < count; ++k)
        fprintf(f, "%s\"%s\"", k ? ", " : "", items[k]);
    fprintf(f, "]\n");
}

/* "fitted to FILE and FILE, DATE" as one TOML string: the files' names
 * (without their folders) and the date escaped as every string is. */
static void write_fitted_source(FILE *f, const fit_options *o)
{
    size_t size = 64 + strlen(o->date);
    for (int k = 0; k < o->file_count; ++k)
        size += strlen(o->files[k]) + 5;
    char *text = malloc(size);
    if (!text) {
        escape_toml(f, "fitted (the files' names did not fit in memory)");
        return;
    }
    size_t n = (size_t)snprintf(text, size, "fitted to ");
    for (int k = 0; k < o->file_count; ++k) {
        const char *base = strrchr(o->files[k], '/');
        n += (size_t)snprintf(text + n, size - n, "%s%s", base ? base + 1 : o->files[k],
                              k + 1 < o->file_count ? " and " : "");
    }
    /* the readers hold fitted_source in a fixed field: shorten the names, never the date */
    const size_t room = sizeof ((tt_terrain_entry *)0)->fitted_source - 1, tail = strlen(o->date) + 2;
    if (n + tail > room)
        n = (size_t)snprintf(text + room - tail - 3, size - (room - tail - 3), "...") + room - tail - 3;
    snprintf(text + n, size - n, ", %s", o->date);
    escape_toml(f, text);
    free(text);
}

/* fit_warnings = ["...", ...]: what the report warned of, kept with the values */
static void write_warnings(FILE *f, const tt_fit_problem *p, const tt_fit_result *r)
{
    char text[4096];
    if (tt_fit_warnings_text(p, r, text, sizeof text) == 0)
        return;
    fputs("fit_warnings = [", f);
    int k = 0;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        fputs(k++ ? ", " : "", f);
        escape_toml(f, line);
    }
    fputs("]\n", f);
}

void fit_record_write(FILE *f, const fit_options *o, const cli *c, const tt_fit_problem *p,
                      const tt_fit_result *r)
{
    const tt_terrain_entry *start = &c->terrains[0];
    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    fprintf(f, "# Written by terratyre %s fit on %s.\n# Fitted to", TERRATYRE_VERSION, o->date);
    for (int k = 0; k < o->file_count; ++k) {
        fputc(' ', f);
        escape_comment(f, o->files[k]);
    }
    fprintf(f, " (%zu rows); chi-square %.6g for %d degrees of freedom.\n# Start: ", p->row_count, r->chi2,
            r->dof);
    escape_comment(f, start->name);
    if (p->rows[0].kind == TT_FIT_WHEEL || p->row_count > 0) {
        char buf[512];
        cli_model_summary(&p->model, buf, sizeof buf);
        fprintf(f, "; wheel rows with tyre r = %g m, b = %g m and model %s (%s).\n", p->tyre.radius, p->tyre.width,
                c->model_labels[0], buf);
    }
    fprintf(f, "# Standard errors:");
    for (int j = 0; j < p->param_count; ++j)
        fprintf(f, " %s %.4g%s", p->params[j], r->std_error[j], r->at_bound[j] ? " (at a bound)" : "");
    fprintf(f, " (SI, phi in rad).\n# covariance: row-major over `fitted`, SI units with phi in rad (phi "
               "itself is given in degrees).\n");
    fprintf(f, "[[terrain]]\nname = ");
    escape_toml(f, o->name);
    fprintf(f, "\nunits = \"SI\"\nlaw = \"%s\"\nsource = ", tt_pressure_law_name(p->start.law));
    escape_toml(f, start->source);
    fprintf(f, "\nfitted_source = ");
    write_fitted_source(f, o);
    fputc('\n', f);
    key_list(f, "fitted", p->params, p->param_count);
    if (!(r->warnings & TT_FIT_WARN_UNIDENTIFIED)) { /* infinite errors: no band to propagate */
        fprintf(f, "covariance = [");
        for (int k = 0; k < p->param_count * p->param_count; ++k)
            fprintf(f, "%s%.17g", k ? ", " : "", r->covariance[k]);
        fprintf(f, "]\n");
    }
    write_warnings(f, p, r);
    /* values neither measured by the start's source nor fitted */
    const char *assumed[TT_TERRAIN_PARAM_MAX];
    int assumed_count = 0;
    for (size_t i = 0; i < count; ++i) {
        int fitted = 0;
        for (int j = 0; j < p->param_count; ++j)
            fitted |= strcmp(p->params[j], params[i].key) == 0;
        if (!fitted && (start->provenance[i] == TT_PROVENANCE_ASSUMED ||
                        start->provenance[i] == TT_PROVENANCE_OVERRIDE))
            assumed[assumed_count++] = params[i].key;
    }
    if (assumed_count)
        key_list(f, "assumed", assumed, assumed_count);
    if (start->has_moisture)
        fprintf(f, "moisture = %.17g\n", start->moisture);
    for (size_t i = 0; i < count; ++i) {
        const tt_provenance pv = start->provenance[i];
        const double v = tt_param_get(&params[i], &r->soil);
        int fitted = 0;
        for (int j = 0; j < p->param_count; ++j)
            fitted |= strcmp(p->params[j], params[i].key) == 0;
        if (!tt_terrain_param_applies(p->start.law, &params[i]) || !isfinite(v) ||
            (pv == TT_PROVENANCE_UNUSED && !fitted))
            continue;
        fprintf(f, "%s = %.17g\n", params[i].key, tt_param_to_shown(&params[i], v));
    }
    /* the set-up the wheel rows were predicted with, read back by --fitted */
    const size_t size = tt_fitted_setup_text(&p->tyre, &p->model, c->model_labels[0], NULL, 0) + 1;
    char *setup = malloc(size);
    if (setup) {
        tt_fitted_setup_text(&p->tyre, &p->model, c->model_labels[0], setup, size);
        fprintf(f, "# The tyre and model of the fit (--fitted FILE uses them).\n%s", setup);
    } else {
        fputs("# (out of memory: the set-up was not written; --fitted will refuse this record)\n", f);
    }
    free(setup);
}

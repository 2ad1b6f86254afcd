/* terratyre terrains: the library, with the provenance of every value. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "escape.h"
#include "output_format.h"

static const char synopsis[] =
    "usage: terratyre terrains [--terrain-file FILE] [--csv] [--show NAME] [-o FILE]\n"
    "\n"
    "Lists the terrain library (built in: the report's 21 Figure 16 terrains and the two\n"
    "Table 1 sands).  Values are shown in the literature's units; a '*' marks an assumed\n"
    "value (not measured), '!' a value overridden with --set.  --show NAME gives every\n"
    "value in its file's units and in SI (the unit --set takes).  --csv lists every\n"
    "terrain in SI units with a provenance column per value.\n"
    "\n";

static const cli_option own_rows[] = {
    {"--show", "NAME", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "every value of one terrain with unit, provenance and source", 1},
};

typedef struct options {
    const char *show;
} options;

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    (void)opt;
    ((options *)ctx)->show = v->text;
    return 0;
}

static char mark_of(const tt_terrain_entry *e, const char *key)
{
    static const char marks[] = {' ', '*', '!', ' ', '-', '+'}; /* by tt_provenance */
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    const tt_param_info *info = tt_param_find(p, count, key);
    const unsigned pv = info ? (unsigned)e->provenance[info - p] : 0u;
    return pv < sizeof marks ? marks[pv] : ' ';
}

/* One terrain: each value in the unit system of its file (the literature's
 * units for the built-in library) and in SI, the unit --set takes. */
static void show_one(FILE *out, const tt_terrain_entry *e)
{
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    fprintf(out, "%s\n  pressure law  %s\n", e->name, tt_pressure_law_name(e->soil.law));
    if (e->has_moisture)
        fprintf(out, "  moisture      %g %%\n", e->moisture);
    fprintf(out, "  %-10s %14s %-12s %14s %-10s %-9s\n", "key", e->units, "", "SI (--set)", "",
            "source");
    for (size_t i = 0; i < count; ++i) {
        if (e->provenance[i] == TT_PROVENANCE_UNUSED)
            continue;
        if (e->provenance[i] == TT_PROVENANCE_MISSING) {
            fprintf(out, "  %-10s %14s %-12s %14s %-10s %-9s %s\n", p[i].key, "-", "", "-", "",
                    "not given", p[i].description);
            continue;
        }
        const double si = tt_param_get(&p[i], &e->soil);
        double factor = 1.0, shown = tt_param_to_shown(&p[i], si);
        const char *unit = p[i].shown_unit ? p[i].shown_unit : p[i].unit;
        if (!p[i].shown_unit && tt_terrain_file_unit(e->units, &p[i], e->soil.n, &factor, &unit) == 0)
            shown = si / factor;
        const char *si_unit = p[i].shown_unit ? p[i].shown_unit : p[i].unit;
        fprintf(out, "  %-10s %14.6g %-12s %14.8g %-10s %-9s %s\n", p[i].key, shown,
                strcmp(unit, "-") ? unit : "", tt_param_to_shown(&p[i], si),
                strcmp(si_unit, "-") ? si_unit : "", tt_provenance_name(e->provenance[i]),
                p[i].description);
    }
    fprintf(out, "  measured values: %s\n", e->source);
    if (e->assumed_source[0])
        fprintf(out, "  assumed values:  %s\n", e->assumed_source);
    if (e->fitted_source[0] || e->fitted_count) {
        fprintf(out, "  fitted values:   %s", e->fitted_source[0] ? e->fitted_source : "(no fitted_source)");
        for (int j = 0; j < e->fitted_count; ++j) {
            const tt_param_info *info = &p[e->fitted_param[j]];
            const double sd = sqrt(fmax(e->covariance[j * e->fitted_count + j], 0.0));
            const char *unit = info->shown_unit ? info->shown_unit : strcmp(info->unit, "-") ? info->unit : "";
            fprintf(out, "%s %s +- %.4g%s%s", j ? "," : "; standard errors", info->key,
                    sd * fabs(info->shown_scale != 0.0 ? info->shown_scale : 1.0), *unit ? " " : "", unit);
        }
        fprintf(out, "\n");
    }
}

/* Every terrain in SI with a provenance column per value. */
static void list_csv(FILE *out, const cli *c)
{
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    fprintf(out, "# terratyre %s terrain library, SI units (phi in deg); <key>_source: measured, "
           "assumed, override, unused, not given or fitted\nname,law,moisture_pct", TERRATYRE_VERSION);
    for (size_t i = 0; i < count; ++i)
        fprintf(out, ",%s,%s_source", p[i].key, p[i].key);
    fprintf(out, ",source\n");
    for (int k = 0; k < c->terrain_count; ++k) {
        const tt_terrain_entry *e = &c->terrains[k];
        escape_csv(out, e->name);
        fprintf(out, ",%s,", tt_pressure_law_name(e->soil.law));
        if (e->has_moisture)
            fprintf(out, "%g", e->moisture);
        for (size_t i = 0; i < count; ++i)
            fprintf(out, ",%.10g,%s", tt_param_to_shown(&p[i], tt_param_get(&p[i], &e->soil)),
                   tt_provenance_name(e->provenance[i]));
        fputc(',', out);
        escape_csv(out, e->source);
        fputc('\n', out);
    }
}

/* The readable table in the literature's units. */
static void list_table(FILE *out, const cli *c)
{
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    const tt_param_info *kc = tt_param_find(p, count, "kc");
    fprintf(out, "%-24s %-10s %5s %6s %10s %10s %7s %6s %6s %8s %6s %6s\n", "terrain", "law",
           "w[%]", "n", "kc|k1", "kphi|k2", "c[kPa]", "phi", "K[m]", "Au", "c1", "c2");
    for (int k = 0; k < c->terrain_count; ++k) {
        const tt_terrain_entry *e = &c->terrains[k];
        const tt_terrain *s = &e->soil;
        const int bek = tt_terrain_param_applies(s->law, kc);
        char moisture[16] = "-";
        if (e->has_moisture)
            snprintf(moisture, sizeof moisture, "%g", e->moisture);
        fprintf(out, "%-24s %-10s %5s %6.4g %10.5g %10.5g %7.4g %5.4g%c %5.3g%c %7.3g%c %5.3g%c %5.3g%c\n",
               e->name, tt_pressure_law_name(s->law), moisture, s->n,
               (bek ? s->kc : s->k1) / 1e3, (bek ? s->kphi : s->k2) / 1e3, s->c / 1e3,
               s->phi * 180.0 / 3.14159265358979323846, mark_of(e, "phi"), s->K,
               mark_of(e, "K"), s->Au / 1e3, mark_of(e, "Au"), s->c1, mark_of(e, "c1"), s->c2,
               mark_of(e, "c2"));
    }
    fprintf(out, "\nkc, kphi in kN/m^(n+1), kN/m^(n+2) (bekker); k1, k2 in kPa, kPa/m (wong-reece);\n"
           "phi in deg, Au in kN/m^4.  * assumed, + fitted, ! overridden, - not given (see --show NAME for sources)\n");
}

int cmd_terrains(int argc, char **argv, int dry_run)
{
    options o = {NULL};
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "terrains";
    const cli_spec spec = {synopsis, 1, 0, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, &o};
    char **args = calloc((size_t)argc + 3, sizeof *args);
    if (!args) {
        cli_error("out of memory");
        return EXIT_MODEL;
    }
    int has_terrain = 0;
    for (int i = 0; i < argc; ++i) {
        args[i] = argv[i];
        has_terrain |= strcmp(argv[i], "--terrain") == 0 || strncmp(argv[i], "--terrain=", 10) == 0;
    }
    int n = argc;
    if (!has_terrain) { /* list everything unless asked otherwise */
        args[n++] = "--terrain";
        args[n++] = "all";
    }
    int rc = cli_parse(&c, n, args, &spec);
    free(args);
    if (rc != EXIT_OK || c.help || dry_run) {
        cli_free(&c);
        return rc;
    }
    cli_output output;
    const int table = !o.show && (c.csv || cli_table_asked()); /* --format (even csv) implies --csv */
    if ((table ? cli_output_open_table(&output, c.output) : cli_output_open(&output, c.output)) != 0) {
        cli_free(&c);
        return EXIT_USAGE;
    }
    FILE *out = output.f;
    if (o.show) {
        const tt_terrain_entry *e = tt_terrain_library_find(&c.lib, o.show);
        if (!e) {
            cli_error("unknown terrain '%s'; run 'terratyre terrains' for the names", o.show);
            cli_output_close(&output, 0);
            cli_free(&c);
            return EXIT_USAGE;
        }
        for (int k = 0; k < c.terrain_count; ++k)
            if (strcmp(c.terrains[k].name, e->name) == 0)
                e = &c.terrains[k]; /* with --set overrides */
        show_one(out, e);
        rc = cli_output_close(&output, 1) == 0 ? EXIT_OK : EXIT_USAGE;
        cli_free(&c);
        return rc;
    }
    if (table)
        list_csv(out, &c);
    else
        list_table(out, &c);
    rc = cli_output_close(&output, 1) == 0 ? EXIT_OK : EXIT_USAGE;
    cli_free(&c);
    return rc;
}

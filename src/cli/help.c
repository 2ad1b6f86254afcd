#include "help.h"

#include <string.h>

#include "terratyre/terratyre.h"

static void names(FILE *f, tt_choice_id id, const char *sep)
{
    char buf[256];
    tt_choice_names(tt_choice(id), sep, buf, sizeof buf);
    fputs(buf, f);
}

/* items, space-separated and wrapped under the option column */
static void wrapped(FILE *f, const char *const *items, size_t count)
{
    int column = 88;
    for (size_t i = 0; i < count; ++i) {
        if (column + 1 + (int)strlen(items[i]) >= 88) {
            fputs(i ? "\n                        " : "                        ", f);
            column = 24 + fprintf(f, "%s", items[i]);
        } else {
            column += fprintf(f, " %s", items[i]);
        }
    }
    fputc('\n', f);
}

/* every key of a parameter table, with its value in object when given */
static void keys(FILE *f, const tt_param_info *p, size_t count, const void *object)
{
    char text[32][48];
    const char *items[32];
    for (size_t i = 0; i < count && i < 32; ++i) {
        if (object)
            snprintf(text[i], sizeof text[i], "%s=%g", p[i].key, tt_param_to_shown(&p[i], tt_param_get(&p[i], object)));
        else
            snprintf(text[i], sizeof text[i], "%s", p[i].key);
        items[i] = text[i];
    }
    wrapped(f, items, count < 32 ? count : 32);
}

static void common_help(FILE *f)
{
    size_t n;
    const tt_param_info *terrain = tt_terrain_params(&n);
    fputs("terrain:\n"
          "  --terrain NAME        library terrain (default \"LETE sand\"; case, spaces, - and _\n"
          "                        are ignored: lete-sand works)\n"
          "  --terrain-file FILE   read the library from FILE instead of the built-in one\n"
          "  --set KEY=VALUE       override one terrain value, SI units, phi in degrees:\n", f);
    keys(f, terrain, n, NULL);
    const tt_tyre tyre = tt_tyre_default();
    const tt_param_info *tp = tt_tyre_params(&n);
    fputs("tyre:\n  --tyre KEY=VALUE      any of (the defaults, SI):\n", f);
    keys(f, tp, n, &tyre);
    const tt_model m = tt_model_default();
    fputs("model (a stage, then switches that change it):\n  --stage NAME          ", f);
    names(f, TT_CHOICE_STAGE, " | ");
    fprintf(f, " (default %s)\n  --pressure D          ", tt_stage_name(TT_STAGE_PNEUMATIC));
    names(f, TT_CHOICE_PRESSURE, " | ");
    fputs("\n  --exit E              ", f);
    names(f, TT_CHOICE_EXIT, " | ");
    fputs("     --lambda X  rear sinkage ratio\n  --theta-m REF         ", f);
    names(f, TT_CHOICE_THETA_M, " | ");
    fputs("\n  --tread on|off        --base-shear ", f);
    names(f, TT_CHOICE_BASE_SHEAR, "|");
    fprintf(f, "\n  --pneumatic on|off    --passes N  (0: converge, default %d; 3: the report's loop)\n",
            m.pneumatic_passes);
    fprintf(f, "  --nodes N             Gauss-Legendre nodes per contact segment (default %d)\n", m.nodes);
    fprintf(f, "  --sinkage-limit F     largest hub sinkage as a fraction of r (default %g)\n",
            m.sinkage_limit);
    fputs("  --model KEY=VALUE     any numeric model setting (the defaults):\n", f);
    const tt_param_info *mp = tt_model_params(&n);
    keys(f, mp, n, &m);
}

void cli_print_usage(FILE *f, const char *usage)
{
    const char *mark = strchr(usage, CLI_COMMON_HELP[0]);
    if (!mark) {
        fputs(usage, f);
        return;
    }
    fwrite(usage, 1, (size_t)(mark - usage), f);
    common_help(f);
    fputs(mark + 1, f);
}

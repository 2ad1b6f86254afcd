/* The figure of terratyre fit: measured points with error bars against
 * the fitted curves, standardised residuals below. */
#include <math.h>
#include <string.h>

#include "escape.h"
#include "plot_fit.h"
#include "plot.h"

typedef struct axis {
    const char *column, *label;
    double scale; /* shown = SI * scale */
} axis;

static axis target_axis(int t)
{
    static const axis axes[TT_TARGET_COUNT] = {
        {"DP", "drawbar pull DP [N]", 1.0},    {"torque", "torque M [N m]", 1.0},
        {"sinkage", "hub sinkage z_0 [mm]", 1e3}, {"load", "vertical load W [N]", 1.0},
        {"pressure", "pressure p [kPa]", 1e-3}, {"shear", "shear stress {/Symbol t} [kPa]", 1e-3},
        {"Fy", "lateral force F_y [N]", 1.0}};
    return axes[t];
}

static axis input_axis(int kind)
{
    static const axis axes[TT_FIT_KIND_COUNT] = {{"slip", "slip i [-]", 1.0},
                                                 {"sinkage", "plate sinkage z [mm]", 1e3},
                                                 {"displacement", "shear displacement j [mm]", 1e3}};
    return axes[kind];
}

void plot_fit_script(FILE *f, const fit_plot *p)
{
    int panels[TT_TARGET_COUNT], count = 0;
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        tt_fit_row probe = tt_fit_row_empty((tt_fit_kind)p->kind);
        probe.load = t == TT_TARGET_LOAD ? NAN : 1.0;
        if (p->targets[t] && tt_fit_row_has_target(&probe, (tt_fit_target)t))
            panels[count++] = t;
    }
    const double sx = plot_text_scale_x(), sy = plot_text_scale_y();
    const axis x = input_axis(p->kind);
    fprintf(f, "set multiplot layout 2,%d margins %.3f,0.98,%.3f,%.3f spacing %.3f,%.3f title \"Fit of ", count,
            0.085 * sx, 0.085 * sy, 1.0 - 0.09 * sy, 0.09 * sx, 0.085 * sy);
    for (int k = 0; k < p->o->file_count; ++k) {
        const char *base = strrchr(p->o->files[k], '/');
        base = base ? base + 1 : p->o->files[k];
        for (const char *s = base; *s; ++s) { /* a title in double quotes: no specials, _ literal */
            if (*s == '_' || *s == '^')
                fprintf(f, "\\\\%c", *s);
            else
                fputc(strchr("\"\\`@${}", *s) || (unsigned char)*s < 0x20 ? '?' : *s, f);
        }
        fputs(k + 1 < p->o->file_count ? ", " : "", f);
    }
    fprintf(f, ": %s\\n{/*0.75 measured with their sigma; residuals (model - measured) / sigma below}\" "
               "font F13\n", p->o->fit);
    fprintf(f, "set tics font F10\nset xlabel font F11\nset ylabel font F11\n");
    /* the key where the curves leave room: the top middle of a V-shaped sinkage
     * panel, else the top left of rising curves */
    const int key_panel = count > 1 && p->kind == TT_FIT_WHEEL ? count - 1 : 0;
    fprintf(f, "set key inside %s font F9 spacing 1.0 samplen 2\n", key_panel ? "top center" : "top left");
    if (p->kind == TT_FIT_WHEEL)
        fprintf(f, "set xtics 0.5\n");
    fprintf(f, "set ytics autofreq\nset mytics 2\n");
    for (int row = 0; row < 2; ++row)
        for (int k = 0; k < count; ++k) {
            const axis y = target_axis(panels[k]);
            fprintf(f, "set xlabel '%s'\n", x.label);
            if (row == 0)
                fprintf(f, "set ylabel '%s'\n", y.label);
            else
                fprintf(f, "set ylabel '%s residual [sigma]'\n", y.column);
            fprintf(f, k == key_panel && row == 0 ? "set key\n" : "unset key\n");
            if (row == 1) {
                fprintf(f, "plot 0 with lines lc rgb '#888888' notitle, \\\n     data every ::0::%ld using "
                           "(column('%s')*%g):(column('%s_residual')) with points pt 7 ps 0.8 lc 1 notitle\n",
                        p->data_rows - 1, x.column, x.scale, y.column);
                continue;
            }
            fprintf(f, "plot data every ::0::%ld using (column('%s')*%g):(column('%s_measured')*%g):"
                       "(column('%s_sigma')*%g) with yerrorbars pt 7 ps 0.8 lc 1 title 'measured'",
                    p->data_rows - 1, x.column, x.scale, y.column, y.scale, y.column, y.scale);
            fprintf(f, ", \\\n     data every ::0::%ld using (column('%s')*%g):(column('%s_fit')*%g) with points "
                       "pt 6 ps 0.9 lc 2 title 'fit, each row'",
                    p->data_rows - 1, x.column, x.scale, y.column, y.scale);
            for (int c = 0; c < p->curve_count; ++c) {
                const long first = p->data_rows + c * p->curve_rows;
                fprintf(f, ", \\\n     data every ::%ld::%ld using (column('%s')*%g):(column('%s_fit')*%g) with "
                           "lines lw 2 lc %d dt %d title ",
                        first, first + p->curve_rows - 1, x.column, x.scale, y.column, y.scale, 3 + c % 6,
                        1 + c % 5);
                escape_gnuplot(f, p->curve_label[c]);
            }
            fprintf(f, "\n");
        }
}

/* The gnuplot scripts of the report's figure types. */
#include <math.h>
#include <string.h>

#include "plot.h"

#include "escape.h"

#define DEG (180.0 / M_PI)

/* the characters of a subtitle line (at 0.8 of the text size) that the
 * stacked figures hold: about 135 at the screen size */
#define TITLE_CHARS(sx) ((int)(135.0 / (sx)))

static void caption_tyre(FILE *f, const tt_tyre *t)
{
    fprintf(f, "tyre r = %g m, b = %g m, lugs %g m over %g of the contact, k_t = %g kN/m", t->radius,
            t->width, t->lug_height, t->lug_fraction, t->stiffness / 1e3);
}

static const char *describe_stage(const char *label)
{
    const tt_choice_info *stages = tt_choice(TT_CHOICE_STAGE);
    const int stage = tt_choice_lookup(stages, label);
    return stage >= 0 ? stages->descriptions[stage] : label;
}

/* What tells a sweep's series apart: the terrain, the stage and the load
 * or sinkage, each only where the figure has more than one (the rest goes
 * into the subtitle); a single series keeps its terrain's name. */
static void series_title(FILE *f, const sweep_plot *p, int t, int m, int v)
{
    const cli *c = p->c;
    char title[256];
    size_t n = 0;
    title[0] = '\0';
    if (c->terrain_count > 1 || (c->model_count == 1 && p->value_count == 1))
        n += (size_t)snprintf(title + n, sizeof title - n, "%s", c->terrains[t].name);
    if (c->model_count > 1 && n < sizeof title)
        n += (size_t)snprintf(title + n, sizeof title - n, "%s%s", n ? ", " : "", describe_stage(c->model_labels[m]));
    if (p->value_count > 1 && n < sizeof title)
        snprintf(title + n, sizeof title - n, "%s%s %g %s", n ? ", " : "", p->by_sinkage ? "z_0 =" : "W =",
                 p->values[v], p->by_sinkage ? "m" : "N");
    escape_gnuplot(f, title);
}

/* The parts common to every series, a subtitle line of their own (a
 * double-quoted gnuplot string: names with a double quote are refused
 * before plotting); 1 when it wrote one. */
static int common_caption(FILE *f, const sweep_plot *p)
{
    const cli *c = p->c;
    const char *sep = "";
    if (c->terrain_count == 1 && !(c->model_count == 1 && p->value_count == 1)) {
        for (const char *q = c->terrains[0].name; *q; ++q)
            fputs(*q == '\\' ? "\\\\" : (char[]){*q, 0}, f);
        sep = ", ";
    }
    if (c->model_count == 1) {
        fprintf(f, "%s%s", sep, describe_stage(c->model_labels[0]));
        sep = ", ";
    }
    if (p->value_count == 1) {
        fprintf(f, "%s%s %g %s", sep, p->by_sinkage ? "z_0 =" : "W =", p->values[0], p->by_sinkage ? "m" : "N");
        sep = ", ";
    }
    return sep[0] != '\0';
}

void plot_sweep_script(FILE *f, const sweep_plot *p)
{
    const cli *c = p->c;
    const int series_count = c->terrain_count * c->model_count * p->value_count;
    const double sx = plot_text_scale_x(), sy = plot_text_scale_y();
    /* the key under both panels, in as many columns as its rows need to fit
     * in a fifth of the figure (at most 4), every series named */
    const int fit_rows = (int)(0.18 / (0.026 * sy));
    int key_cols = (series_count + fit_rows - 1) / (fit_rows > 0 ? fit_rows : 1);
    key_cols = key_cols < 1 ? 1 : key_cols > 4 ? 4 : key_cols;
    const int key_rows = (series_count + key_cols - 1) / key_cols;
    const double bottom = (0.135 + 0.026 * key_rows) * sy;
    /* the title's lines: the heading, the common parts (when there are
     * some), the tyre, the settings' note */
    const int common = c->model_count == 1 || p->value_count == 1 || c->terrain_count == 1;
    const double top = 1.0 - (0.12 + (common ? 0.04 : 0.0)) * sy;
    fprintf(f, "set multiplot layout 1,2 margins %.3f,0.97,%.3f,%.3f spacing %.3f title \"", 0.09 * sx, bottom,
            top, 0.085 * sx);
    fprintf(f, p->by_sinkage ? "Vertical load and drawbar pull against slip at a given hub sinkage"
                             : "Load-balanced hub sinkage and drawbar pull against slip");
    fprintf(f, "\\n{/*0.8 ");
    if (common_caption(f, p))
        fprintf(f, "}\\n{/*0.8 ");
    caption_tyre(f, &c->tyre);
    fprintf(f, "}\\n{/*0.7 model settings in the CSV header}\" font F14\n");
    fprintf(f, "set xlabel 'slip i [-]'\nset key at screen 0.5,%.3f center top vertical maxcols %d maxrows %d "
               "width 1 font F10 spacing 1.1 samplen 3\n",
            bottom - 0.085 * sy, key_cols, key_rows);
    for (int panel = 0; panel < 2; ++panel) {
        const char *column = panel == 1 ? "DP_N" : p->by_sinkage ? "W_N" : "z0_m";
        fprintf(f, "set ylabel '%s'\n", panel == 1 ? "drawbar pull DP [N]"
                                        : p->by_sinkage ? "vertical load W [N]" : "hub sinkage z_0 [m]");
        fprintf(f, panel == 0 ? "unset key\n" : "set key\n");
        fprintf(f, "plot ");
        int series = 0;
        for (int t = 0; t < c->terrain_count; ++t)
            for (int m = 0; m < c->model_count; ++m)
                for (int v = 0; v < p->value_count; ++v, ++series) {
                    if (series)
                        fprintf(f, ", \\\n     ");
                    if (p->band) { /* the 95 % band under the line, in the key once */
                        const char *stem = panel == 1 ? "DP_N" : p->by_sinkage ? "W_N" : "z0_m";
                        fprintf(f, "data every ::%ld::%ld using (column('slip')):(column('%s_lo')):"
                                   "(column('%s_hi')) with filledcurves fs transparent solid 0.2 noborder "
                                   "lc %d title '%s', \\\n     ",
                                (long)series * p->slip_count, (long)(series + 1) * p->slip_count - 1, stem, stem,
                                plot_series_colour(series), series ? "" : "95 % band");
                    }
                    /* the series' rows by position: names never take part in selection */
                    char style[64];
                    plot_series_style(style, sizeof style, series);
                    fprintf(f, "data every ::%ld::%ld using (column('slip')):(strcol('status') eq 'ok' ? "
                               "column('%s') : NaN) with linespoints lw 2 %s title ",
                            (long)series * p->slip_count, (long)(series + 1) * p->slip_count - 1, column, style);
                    series_title(f, p, t, m, v);
                }
        fprintf(f, "\n");
    }
}

/* the rows of one series in the distribution CSV, by position */
static void write_rows(FILE *f, const distribution_series *s)
{
    fprintf(f, "data every ::%ld::%ld using ", s->first_row, s->first_row + s->row_count - 1);
}

/* The entry and exit rays (once) and each slip's maximum-stress ray. */
static void mark_angles(FILE *f, const distribution_series *s, int count, const char *terrain, double r)
{
    int arrow = 10, k = 0;
    for (int i = 0; i < count; ++i) {
        if (strcmp(s[i].terrain, terrain) != 0)
            continue;
        const double R = 1.45 * r;
        const int lc = 1 + k % 8;
        const double angles[3] = {s[i].theta_f, -s[i].theta_r, s[i].theta_m};
        const char *names[3] = {"{/Symbol q}_f", "{/Symbol q}_r", "{/Symbol q}_m"};
        for (int a = 0; a < 3; ++a) {
            if (a < 2 && k > 0 && fabs(angles[a] - (a == 0 ? s[0].theta_f : -s[0].theta_r)) < 1e-9)
                continue; /* the same entry/exit for every slip at a given sinkage */
            if (a == 2)
                fprintf(f, "set arrow %d from 0,0 to %g,%g nohead dt 3 lc %d lw 1.2\n", arrow++,
                        1.15 * R * sin(angles[a]), -1.15 * R * cos(angles[a]), lc);
            else
                fprintf(f, "set arrow %d from 0,0 to %g,%g nohead dt 3 lc rgb 'black' lw 1\n", arrow++,
                        R * sin(angles[a]), -R * cos(angles[a]));
            if (a < 2 && k == 0)
                fprintf(f, "set label %d \"%s\" at %g,%g center font F10\n", arrow, names[a],
                        1.08 * R * sin(angles[a]), -1.08 * R * cos(angles[a]));
            else if (a == 2 && k == 0) /* one label: the slips' theta_m lie close together, by colour */
                fprintf(f, "set label %d \"%s\" at %g,%g center font F9\n", arrow, names[a],
                        1.25 * R * sin(angles[a]), -1.25 * R * cos(angles[a]));
        }
        ++k;
    }
}

/* one polar panel: the wheel, the loaded rim, p and tau drawn outward */
static void polar_panel(FILE *f, const cli *c, const distribution_series *s, int count,
                        const char *terrain)
{
    const double r = c->tyre.radius;
    double p_max = 0.0, z0 = 0.0;
    for (int i = 0; i < count; ++i)
        if (strcmp(s[i].terrain, terrain) == 0) {
            p_max = fmax(p_max, s[i].p_max);
            z0 = fmax(z0, s[i].z0);
        }
    if (!(p_max > 0.0))
        p_max = 1.0;
    const double scale = 0.6 * r; /* p_max is drawn 0.6 r outside the rim */
    fprintf(f, "reset\nset datafile separator ','\nset datafile columnheaders\nunset grid\n");
    fputs("set title ", f);
    escape_gnuplot(f, terrain);
    /* the second line short enough for one of two panels at the paper size */
    fprintf(f, " . \", hub sinkage %.4g m\\n{/*0.85 normal solid, shear dashed%s}\"\n", z0,
            c->lateral ? ", |lateral| dotted" : "");
    fprintf(f, "set size ratio -1\nset xrange [%g:%g]\nset yrange [%g:%g]\n", -1.7 * r, 1.7 * r,
            -2.0 * r, 1.1 * r);
    fprintf(f, "set xlabel 'x [m] (direction of travel ->)'\nset ylabel 'y [m]'\n");
    fprintf(f, "set key top left vertical font F10 box opaque\n");
    fprintf(f, "set object 1 circle at 0,0 size %g fillstyle empty border lc rgb '#555555' lw 1.5\n", r);
    fprintf(f, "set arrow from %g,%g to %g,%g nohead lc rgb '#8b5a2b' lw 2\n", -1.7 * r, -(r - z0), 1.7 * r,
            -(r - z0));
    fprintf(f, "set label 'soil surface' at %g,%g font F9 tc rgb '#8b5a2b'\n", 1.05 * r,
            -(r - z0) + 0.04 * r);
    fprintf(f, "pmax = %.10g\nsc = %.10g\n", p_max, scale);
    /* the stress scale: a bar as long as a round stress near half the largest */
    const double step = pow(10.0, floor(log10(p_max)));
    const double nice = p_max >= 5 * step ? 5 * step : p_max >= 2 * step ? 2 * step : step;
    const double bar = scale * nice / p_max, bx = -1.6 * r, by = -1.88 * r; /* bottom left, clear of the angles */
    fprintf(f, "set arrow from %g,%g to %g,%g heads size screen 0.006,90 lw 2 lc rgb 'black'\n", bx, by,
            bx + bar, by);
    fprintf(f, "set label 'scale: %g kPa' at %g,%g left font F9\n", nice / 1e3, bx, by + 0.09 * r);
    fprintf(f, "px(t, R, p) = (R + sc * p / pmax) * sin(t * pi / 180)\n");
    fprintf(f, "py(t, R, p) = -(R + sc * p / pmax) * cos(t * pi / 180)\n");
    mark_angles(f, s, count, terrain, r);
    fprintf(f, "plot ");
    int k = 0;
    for (int i = 0; i < count; ++i) {
        if (strcmp(s[i].terrain, terrain) != 0)
            continue;
        const int lc = 1 + k % 8;
        if (k)
            fprintf(f, ", \\\n     ");
        const char *const columns[4] = {"column('pressure_Pa')", "column('shear_Pa')", "0",
                                        "abs(column('lateral_shear_Pa'))"};
        for (int part = 0; part < 3 + c->lateral; ++part) {
            write_rows(f, &s[i]);
            fprintf(f, "(px(column('theta_deg'), column('radius_m'), %s)):"
                       "(py(column('theta_deg'), column('radius_m'), %s)) ",
                    columns[part], columns[part]);
            /* slips told apart by colour and by a marker, so in grey too */
            if (part == 0)
                fprintf(f, "with linespoints lw 2.5 dt 1 lc %d pt %d pi -15 ps 0.8 title 'i = %g', \\\n     ",
                        lc, 4 + k % 6, s[i].slip);
            else if (part == 1)
                fprintf(f, "with lines lw 1.5 dt 2 lc %d notitle, \\\n     ", lc);
            else if (part == 2)
                fprintf(f, "with lines lw 3 dt 1 lc rgb 'black' %s%s", k == 0 ? "title 'loaded rim'" : "notitle",
                        c->lateral ? ", \\\n     " : "");
            else
                fprintf(f, "with lines lw 1.5 dt 3 lc %d notitle", lc);
        }
        ++k;
    }
    fprintf(f, "\n");
}

/* 1 if series i is the first of its terrain */
static int first_of_terrain(const distribution_series *s, int i)
{
    for (int j = 0; j < i; ++j)
        if (strcmp(s[j].terrain, s[i].terrain) == 0)
            return 0;
    return 1;
}

void plot_distribution_script(FILE *f, const cli *c, const distribution_series *s, int count)
{
    int n = 0;
    for (int i = 0; i < count; ++i)
        n += first_of_terrain(s, i);
    fprintf(f, "set multiplot layout 1,%d title \"Stress distribution on the wheel (%s)\\n{/*0.8 ", n,
            describe_stage(c->model_labels[0]));
    caption_tyre(f, &c->tyre);
    fprintf(f, "}\" font F14\n");
    for (int i = 0; i < count; ++i)
        if (first_of_terrain(s, i))
            polar_panel(f, c, s, count, s[i].terrain);
}

void plot_profile_script(FILE *f, const cli *c, const distribution_series *s)
{
    const double r = c->tyre.radius;
    const double xe = r * sin(s->theta_f), ye = -r * cos(s->theta_f);
    const double xx = -r * sin(s->theta_r), yx = -r * cos(s->theta_r);
    const double pad = 0.25 * (xe - xx) + 0.01;
    fputs("set title \"Loaded tyre profile against the rigid circle: \" . ", f);
    escape_gnuplot(f, s->terrain);
    fprintf(f, " . \", slip %g\\n{/*0.8 ", s->slip);
    caption_tyre(f, &c->tyre);
    fprintf(f, "}\\n{/*0.8 hub sinkage z_0 = %.4g m, substitute circle r* = %.4g m}\" font F13\n", s->z0, s->r_star);
    fprintf(f, "set size ratio -1\nset xrange [%g:%g]\nset yrange [%g:%g]\n", xx - pad, xe + pad, -r - 0.3 * pad,
            ye + 0.6 * pad);
    fprintf(f, "set xlabel 'x [m] (direction of travel ->)'\nset ylabel 'y [m] (hub at 0)'\n");
    fprintf(f, "set key bottom right font F10\nset samples 1000\n");
    fprintf(f, "set arrow from %g,%g to %g,%g nohead lc rgb '#8b5a2b' lw 2\n", xx - pad, -(r - s->z0), xe + pad,
            -(r - s->z0));
    fprintf(f, "set label 'undisturbed soil surface' at %g,%g center font F10 tc rgb '#8b5a2b'\n",
            0.5 * (xx + xe), -(r - s->z0) + 0.06 * pad);
    fprintf(f, "set label 'E (entry)' at %g,%g font F10 offset 1,0.5\nset label 'X (exit)' at %g,%g right font F10 offset -1,0.5\n",
            xe, ye, xx, yx);
    fprintf(f, "set arrow from %g,%g to %g,%g nohead dt 3 lc rgb '#777777'\n", xx, yx, xe, ye);
    fprintf(f, "r = %.10g\n", r);
    fprintf(f, "plot (abs(x) < r ? -sqrt(r * r - x * x) : NaN) with lines lw 2 dt 2 lc rgb '#555555' title 'rigid circle r', \\\n");
    fputs("     ", f);
    write_rows(f, s);
    fputs("(column('radius_m') * sin(column('theta_deg') * pi / 180)):"
          "(-column('radius_m') * cos(column('theta_deg') * pi / 180)) with lines lw 3 lc rgb '#c0392b' "
          "title 'loaded profile (substitute circle)', \\\n", f);
    fprintf(f, "     '+' using (%g):(%g) with points pt 7 ps 1.5 lc rgb 'black' notitle, "
               "'+' using (%g):(%g) with points pt 7 ps 1.5 lc rgb 'black' notitle\n",
            xe, ye, xx, yx);
}

void plot_simulate_script(FILE *f, const char *title, double radius)
{
    const double sx = plot_text_scale_x(), sy = plot_text_scale_y();
    const int lines = plot_title_lines(NULL, title, TITLE_CHARS(sx));
    fprintf(f, "set multiplot layout 5,1 margins %.3f,%.3f,%.3f,%.3f spacing 0,%.3f title \"Quarter car over time\\n\" . ",
            0.09 * sx, 1.0 - 0.17 * sx, 0.06 * sy, 1.0 - (0.09 + 0.022 * (lines - 1)) * sy, 0.015 * sy);
    plot_title_lines(f, title, TITLE_CHARS(sx));
    fprintf(f, " font F14\n");
    /* the layout's margins alone place every panel: their plot areas line up */
    fprintf(f, "set key outside right top font F10\nset format x ''\n");
    fprintf(f, "r = %.10g\nset autoscale xfix\n", radius);
    fprintf(f, "set ylabel 'speed [m/s]'\nplot data using (column('t_s')):(column('v_mps')) with lines lw 2 title 'v', "
               "data using (column('t_s')):(r * column('omega_radps')) with lines lw 2 dt 2 title 'r {/Symbol w}'\n");
    fprintf(f, "set ylabel 'sinkage [m]'\nplot data using (column('t_s')):(column('hub_sinkage_m')) with lines lw 2 title 'hub z_0', "
               "data using (column('t_s')):(column('soil_sinkage_m')) with lines lw 2 dt 2 title 'soil (rut)'\n");
    fprintf(f, "set ylabel 'slip [-]'\nplot data using (column('t_s')):(column('slip')) with lines lw 2 lc 3 title 'i'\n");
    fprintf(f, "set ylabel 'force [N]'\nplot data using (column('t_s')):(column('Fz_N')) with lines lw 2 lc 4 title 'F_z', "
               "data using (column('t_s')):(column('Fx_N')) with lines lw 2 lc 6 title 'F_x (DP)'\n");
    fprintf(f, "set format x '%%g'\nset xlabel 't [s]'\nset ylabel 'torque [N m]'\n"
               "plot data using (column('t_s')):(column('torque_Nm')) with lines lw 2 lc 7 title 'applied T', "
               "data using (column('t_s')):(column('My_Nm')) with lines lw 2 dt 2 lc 8 title 'M_y (soil)'\n");
}

void plot_single_track_script(FILE *f, const char *title)
{
    const double sx = plot_text_scale_x(), sy = plot_text_scale_y();
    const int lines = plot_title_lines(NULL, title, TITLE_CHARS(sx));
    fprintf(f, "set multiplot layout 3,1 margins %.3f,%.3f,%.3f,%.3f spacing 0,%.3f title \"Single-track vehicle\\n"
               "\" . ", 0.09 * sx, 1.0 - 0.17 * sx, 0.07 * sy, 1.0 - (0.1 + 0.022 * (lines - 1)) * sy, 0.06 * sy);
    plot_title_lines(f, title, TITLE_CHARS(sx));
    fprintf(f, " font F14\nset key outside right top font F10\n");
    fprintf(f, "set xlabel 'X [m]'\nset ylabel 'Y [m]'\n"
               "plot data using (column('X_m')):(column('Y_m')) with lines lw 2 lc 1 title 'path of the centre of mass'\n");
    fprintf(f, "set autoscale xfix\nset xlabel 't [s]'\nset ylabel 'yaw rate [rad/s]'\nset y2label 'steer [deg]'\n"
               "set y2tics nomirror\nset ytics nomirror\n"
               "plot data using (column('t_s')):(column('r_radps')) with lines lw 2 lc 2 title 'r', "
               "data using (column('t_s')):(column('steer_deg')) axes x1y2 with lines lw 2 dt 2 lc 7 title "
               "'steer {/Symbol d}'\nunset y2tics\nunset y2label\nset ytics mirror\n");
    fprintf(f, "set ylabel 'lateral force [N]'\n"
               "plot data using (column('t_s')):(column('Fy_front_N')) with lines lw 2 lc 4 title 'F_y front', "
               "data using (column('t_s')):(column('Fy_rear_N')) with lines lw 2 lc 6 title 'F_y rear'\n");
}

void plot_path_script(FILE *f, const char *title, double radius)
{
    const double sx = plot_text_scale_x(), sy = plot_text_scale_y();
    const int lines = plot_title_lines(NULL, title, TITLE_CHARS(sx));
    fprintf(f, "set multiplot layout 2,1 margins %.3f,%.3f,%.3f,%.3f spacing 0,%.3f title \"The path under the "
               "wheel\\n\" . ", 0.09 * sx, 1.0 - 0.17 * sx, 0.08 * sy, 1.0 - (0.1 + 0.022 * (lines - 1)) * sy,
            0.03 * sy);
    plot_title_lines(f, title, TITLE_CHARS(sx));
    fprintf(f, " font F14\nset key outside right top font F10\nr = %.10g\n"
               "set autoscale xfix\nset format x ''\n", radius);
    /* ground, the rim's lowest point (the hub sinkage below it) and the rut left */
    fprintf(f, "set ylabel 'height [m]'\n"
               "plot data using (column('x_m')):(column('ground_m')) with lines lw 2 lc 7 title 'ground', "
               "data using (column('x_m')):(column('ground_m') - column('hub_sinkage_m')) with lines lw 2 lc 1 "
               "title 'rim bottom', data using (column('x_m')):(column('ground_m') - column('rut_m')) with lines "
               "lw 2 dt 2 lc 2 title 'rut left'\n");
    fprintf(f, "set format x '%%g'\nset xlabel 'x [m]'\nset ylabel 'force [N]'\nset y2label 'soil patch'\n"
               "set y2tics 1 nomirror\nset ytics nomirror\nset y2range [-0.5:*]\n"
               "plot data using (column('x_m')):(column('Fz_N')) with lines lw 2 lc 4 title 'F_z', "
               "data using (column('x_m')):(column('Fx_N')) with lines lw 2 lc 6 title 'F_x', "
               "data using (column('x_m')):(column('patch') + 1) axes x1y2 with steps lw 1 dt 3 lc 8 title "
               "'soil patch (1: the first)'\n");
}

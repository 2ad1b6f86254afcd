/* Figures: a gnuplot script written next to the CSV, rendered by gnuplot
 * (run directly, no shell).  Without gnuplot the CSV and the script are
 * still written and the command succeeds. */
#ifndef TT_CLI_PLOT_H
#define TT_CLI_PLOT_H

#include <stdio.h>

#include "cli.h"

typedef struct plot_request {
    const char *plot_path;  /* FILE.png | .svg | .pdf */
    char csv_path[4096];    /* the data the script reads */
    char script_path[4096]; /* FILE.gp */
    char terminal[160];     /* gnuplot terminal line for the extension and figure size */
    double font_scale;      /* the scripts' font sizes are for 11 pt on 15 x 10 in; times this */
    cli_output script;      /* the script being written */
} plot_request;

/* --figure-size screen|paper|slide|WxH (inches), taken before dispatch:
 * screen 15 x 10 in (the default), paper 7 x 4.5 in at 8 pt (a two-column
 * journal figure), slide 13.33 x 7.5 in at 18 pt.  -1 (said) if unknown. */
int plot_set_figure_size(const char *text);

/* How much larger the text is against the figure than on the screen size,
 * across and up: the layouts' margins (fractions of the figure) grow by it. */
double plot_text_scale_x(void);
double plot_text_scale_y(void);

/* Checks the extension and fixes the CSV (csv_output, or FILE.csv when
 * NULL) and script paths (a figure of stacked_panels rows is made at
 * least 1.6 in a row tall at the paper and slide sizes); the three must be different files and free of
 * control characters.  Prints the reason and returns -1 on error. */
int plot_prepare(plot_request *req, const char *plot_path, const char *csv_output, int stacked_panels);

/* gnuplot cannot read a CSV field holding a doubled quote (RFC 4180's
 * escape): refuses, with the reason, to draw such a terrain's data. */
int plot_check_name(const char *terrain);

/* Opens the script (complete or absent, as every output) and writes its
 * preamble (terminal, output, CSV reading). */
FILE *plot_begin(plot_request *req, const char *made_by);

/* Closes the script and runs gnuplot on it.  0 on success or when gnuplot
 * is missing (said on stderr); -1 when gnuplot failed (the figure is removed). */
int plot_finish(plot_request *req, FILE *script);

/* The figures. */
typedef struct sweep_plot {
    const cli *c;
    int by_sinkage;
    const double *values;
    int value_count;
    int slip_count; /* rows per series, in the CSV's order: terrain, stage, value */
    int band;       /* the CSV has the 95 % band columns (--uncertainty) */
} sweep_plot;
void plot_sweep_script(FILE *f, const sweep_plot *p);

/* How series k of a figure is drawn, one place for every figure: a colour
 * of the 8 (Okabe & Ito), a dash pattern of 5 and a marker of 7, periods
 * with no common factor, so that the first 280 series differ in all three
 * and read apart in grey by dash and marker: "lc N dt N pt N pi N ps 0.7"
 * into buf. */
int plot_series_colour(int k);

/* A subtitle as a gnuplot string expression at 0.8 of the text size,
 * broken at "; " into lines of at most max_chars (a part longer than that
 * keeps a line of its own); the number of lines.  f NULL: only counts. */
int plot_title_lines(FILE *f, const char *text, int max_chars);
void plot_series_style(char *buf, size_t size, int k);

typedef struct distribution_series {
    const char *terrain;
    double slip, z0, W, theta_f, theta_r, theta_m, r_star; /* angles [rad] */
    double p_max;                                          /* [Pa] */
    long first_row, row_count;                             /* its rows in the CSV */
} distribution_series;
void plot_distribution_script(FILE *f, const cli *c, const distribution_series *s, int count);
void plot_profile_script(FILE *f, const cli *c, const distribution_series *s);

void plot_simulate_script(FILE *f, const char *title, double radius);
/* The single-track vehicle: its path, yaw rate and steer, lateral forces. */
void plot_single_track_script(FILE *f, const char *title);
/* Over a path: the ground, the rim and the rut, and the forces, against distance. */
void plot_path_script(FILE *f, const char *title, double radius);

#endif

/* terratyre fit: the figure. */
#ifndef TT_CLI_PLOT_FIT_H
#define TT_CLI_PLOT_FIT_H

#include "fit_options.h"

/* The figure's script (plot_fit.c): panels per target, residuals below.
 * The CSV has the measured rows first (series "data"), then the fitted
 * curves (series "fit"), curve_rows of them per curve. */
typedef struct fit_plot {
    const cli *c;
    const fit_options *o;
    int kind;            /* tt_fit_kind of the rows drawn */
    int targets[TT_TARGET_COUNT];
    long data_rows;
    int curve_count;     /* fitted curves, each curve_rows long */
    long curve_rows;
    char curve_label[8][96];
} fit_plot;
void plot_fit_script(FILE *f, const fit_plot *p);

#endif

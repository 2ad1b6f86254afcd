/* terratyre fit: the run and what it gives back (report, record,
 * residual table, figure). */
#ifndef TT_CLI_FIT_REPORT_H
#define TT_CLI_FIT_REPORT_H

#include "cli.h"
#include "fit_data.h"

#define FIT_MAX_BOUNDS 32

typedef struct fit_options {
    const char *files[16];
    int file_count;
    const char *fit;      /* --fit as given */
    char *fit_keys;       /* a copy cut into keys */
    fit_data_request request;
    fit_data data;
    int loss;
    double loss_scale;
    int starts, max_iterations, bootstrap, cross_validate, absolute_sigma;
    unsigned long long seed;
    struct {
        const tt_param_info *info;
        int upper;
        double value; /* SI */
    } bounds[FIT_MAX_BOUNDS];
    int bound_count;
    const char *name, *date, *residuals, *plot;
    char name_buf[64], date_buf[16];
} fit_options;

/* Fits, reports on stdout (stderr when the record goes to stdout), writes
 * -o, --residuals and --plot.  Returns the exit status. */
int fit_report_run(const fit_options *o, const cli *c, const tt_fit_problem *problem);

/* The fitted terrain as a terrain-file record (fit_record.c). */
void fit_record_write(FILE *f, const fit_options *o, const cli *c, const tt_fit_problem *problem,
                      const tt_fit_result *result);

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

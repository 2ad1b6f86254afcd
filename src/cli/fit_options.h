/* terratyre fit: the options of one run, as the command read them. */
#ifndef TT_CLI_FIT_OPTIONS_H
#define TT_CLI_FIT_OPTIONS_H

#include "cli.h"
#include "fit_data.h"

#define FIT_MAX_BOUNDS 32

/* --cross-validate (leave one condition out) and --cross-validate-by slip_angle */
enum { FIT_CV_NONE, FIT_CV_CONDITION, FIT_CV_SLIP_ANGLE };

typedef struct fit_options {
    const char *files[16];
    int file_count;
    const char *fit;      /* --fit as given */
    char *fit_keys;       /* a copy cut into keys */
    fit_data_request request;
    fit_data data;
    int loss;
    double loss_scale;
    int starts, max_iterations, bootstrap, cross_validate /* FIT_CV_* */, absolute_sigma;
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

#endif

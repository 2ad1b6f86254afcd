/* terratyre fit: measured rows from CSV files (columns by name, mapped
 * with --columns), checked at file:line. */
#ifndef TT_CLI_FIT_DATA_H
#define TT_CLI_FIT_DATA_H

#include "terratyre/fit.h"

#include "fit_groups.h"

/* The logical columns a data file can have; --columns KEY=HEADER maps one
 * to a header name. */
#define FIT_COLUMN_LIST(X)                                                                    \
    X(COL_SLIP, "slip", "slip")                                                               \
    X(COL_LOAD, "load", "load_N,load,W_N")                                                    \
    X(COL_SINKAGE, "sinkage", "sinkage_m,sinkage,z0_m,z_m")                                   \
    X(COL_WIDTH, "width", "width_m,plate_width_m,width")                                      \
    X(COL_UNLOAD_FROM, "unload_from", "unload_from_m,z_u_m,unload_from")                      \
    X(COL_NORMAL, "normal", "normal_stress_Pa,sigma_Pa,normal")                               \
    X(COL_DISPLACEMENT, "displacement", "displacement_m,j_m,displacement")                    \
    X(COL_GROUP, "group", "condition,group")                                                  \
    X(COL_DP, "DP", "drawbar_pull_N,DP_N,DP")                                                 \
    X(COL_TORQUE, "torque", "torque_Nm,M_Nm,torque")                                          \
    X(COL_PRESSURE, "pressure", "pressure_Pa,p_Pa,pressure")                                  \
    X(COL_SHEAR, "shear", "shear_stress_Pa,tau_Pa,shear")                                     \
    X(COL_DP_STD, "DP_std", "drawbar_pull_std_N,DP_std_N,DP_std")                             \
    X(COL_TORQUE_STD, "torque_std", "torque_std_Nm,M_std_Nm,torque_std")                      \
    X(COL_SINKAGE_STD, "sinkage_std", "sinkage_std_m,sinkage_std")                            \
    X(COL_LOAD_STD, "load_std", "load_std_N,load_std")                                        \
    X(COL_PRESSURE_STD, "pressure_std", "pressure_std_Pa,pressure_std")                       \
    X(COL_SHEAR_STD, "shear_std", "shear_stress_std_Pa,tau_std_Pa,shear_std")

#define FIT_COLUMN_ENUM(name, key, aliases) name,
typedef enum fit_column { FIT_COLUMN_LIST(FIT_COLUMN_ENUM) FIT_COLUMN_COUNT } fit_column;

typedef struct fit_data_request {
    char *columns[FIT_COLUMN_COUNT]; /* --columns: header names, owned (NULL: the aliases) */
    int kind;                  /* tt_fit_kind, -1: from the columns */
    int input_sinkage;         /* wheel rows: -1 from the columns, 0 load, 1 hub sinkage */
    int targets[TT_TARGET_COUNT]; /* --targets: 1 to fit; all 0: every target column there is */
    double sigma[TT_TARGET_COUNT]; /* --sigma: NaN where not given */
} fit_data_request;

typedef struct fit_data {
    tt_fit_row *rows;
    size_t count, capacity;
    const char **row_file; /* the file of each row (as given) */
    int file_count;
    fit_groups groups;     /* the conditions, numbered */
    int target_used[TT_TARGET_COUNT]; /* targets some row carries */
    char sigma_origin[TT_TARGET_COUNT][96]; /* how each target's sigma was set */
} fit_data;

/* Maps --columns "KEY=HEADER,..." into req; -1 (said) on an unknown key. */
int fit_data_columns(fit_data_request *req, const char *text);

/* Reads one CSV file and appends its rows; -1 (said, file:line).  path
 * must outlive data (rows point at it). */
int fit_data_read(fit_data *data, const char *path, const fit_data_request *req);

/* The same from a file's text (cut in place); path labels it. */
int fit_data_parse(fit_data *data, char *text, const char *path, const fit_data_request *req);

/* A request with nothing asked: every column by its default names. */
fit_data_request fit_data_request_default(void);
void fit_data_request_free(fit_data_request *req);

/* After every file: the sigma of targets without a _std column (--sigma,
 * else the pooled scatter of repeated conditions, else 1 for a single
 * target); -1 (said) when several targets have no way to be weighed. */
int fit_data_finish(fit_data *data, const fit_data_request *req);

void fit_data_free(fit_data *data);

#endif

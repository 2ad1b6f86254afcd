/* terratyre fit: measured rows from CSV files (columns by name, mapped
 * with --columns), checked at file:line. */
#ifndef TT_CLI_FIT_DATA_H
#define TT_CLI_FIT_DATA_H

#include "terratyre/fit.h"

#include "fit_groups.h"

/* The logical columns a data file can have (TT_FIT_COLUMN_LIST,
 * terratyre/fit.h); --columns KEY=HEADER maps one to a header name. */
#define FIT_COLUMN_LIST TT_FIT_COLUMN_LIST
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

/* Measured rows for terratyre fit from CSV files (fit_data.h). */
#include "fit_data.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "terratyre/config_file.h"

#include "cli.h"

#define MAX_FIELDS 256
#define MAX_ROWS 1000000

#define FIT_COLUMN_KEY(name, key, aliases) key,
#define FIT_COLUMN_ALIASES(name, key, aliases) aliases,
static const char *const column_key[] = {FIT_COLUMN_LIST(FIT_COLUMN_KEY)};
static const char *const column_aliases[] = {FIT_COLUMN_LIST(FIT_COLUMN_ALIASES)};

/* the value column and the _std column of each target */
static const fit_column target_column[TT_TARGET_COUNT] = {COL_DP, COL_TORQUE, COL_SINKAGE, COL_LOAD,
                                                         COL_PRESSURE, COL_SHEAR, COL_FY};
static const fit_column target_std_column[TT_TARGET_COUNT] = {
    COL_DP_STD, COL_TORQUE_STD, COL_SINKAGE_STD, COL_LOAD_STD, COL_PRESSURE_STD, COL_SHEAR_STD, COL_FY_STD};

fit_data_request fit_data_request_default(void)
{
    fit_data_request req;
    memset(&req, 0, sizeof req);
    req.kind = -1;
    req.input_sinkage = -1;
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        req.sigma[t] = NAN;
    return req;
}

void fit_data_request_free(fit_data_request *req)
{
    for (int k = 0; k < FIT_COLUMN_COUNT; ++k) {
        free(req->columns[k]);
        req->columns[k] = NULL;
    }
}

int fit_data_columns(fit_data_request *req, const char *text)
{
    const char *p = text;
    while (*p) {
        const char *end = strchr(p, ',');
        const size_t len = end ? (size_t)(end - p) : strlen(p);
        const char *eq = memchr(p, '=', len);
        int found = -1;
        for (int k = 0; eq && k < FIT_COLUMN_COUNT; ++k)
            if (strlen(column_key[k]) == (size_t)(eq - p) && strncmp(p, column_key[k], (size_t)(eq - p)) == 0)
                found = k;
        if (found < 0) {
            char keys[512] = "";
            for (int k = 0; k < FIT_COLUMN_COUNT; ++k)
                snprintf(keys + strlen(keys), sizeof keys - strlen(keys), "%s%s", k ? ", " : "", column_key[k]);
            cli_error("--columns '%.*s' must be KEY=HEADER with KEY one of %s", (int)len, p, keys);
            return -1;
        }
        char *header = strndup(eq + 1, (size_t)(p + len - eq - 1));
        if (!header)
            return -1;
        free(req->columns[found]); /* a later --columns for the same key wins */
        req->columns[found] = header;
        p += len + (end != NULL);
    }
    return 0;
}

static void trim(char **s)
{
    char *a = *s;
    while (*a == ' ' || *a == '\t')
        ++a;
    char *e = a + strlen(a);
    while (e > a && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n'))
        *--e = '\0';
    *s = a;
}

/* Splits a line in place at commas (a field may be "quoted"); -1 if too many. */
static int split(char *line, char **fields)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n == MAX_FIELDS)
            return -1;
        while (*p == ' ' || *p == '\t')
            ++p;
        if (*p == '"') {
            char *start = ++p, *w = p;
            while (*p && !(*p == '"' && p[1] != '"')) {
                if (*p == '"')
                    ++p; /* "" inside quotes */
                *w++ = *p++;
            }
            if (*p == '"')
                ++p;
            char *after = p;
            *w = '\0';
            fields[n++] = start;
            while (*after && *after != ',')
                ++after;
            if (!*after)
                return n;
            p = after + 1;
            continue;
        }
        fields[n++] = p;
        char *comma = strchr(p, ',');
        if (!comma) {
            trim(&fields[n - 1]);
            return n;
        }
        *comma = '\0';
        trim(&fields[n - 1]);
        p = comma + 1;
    }
}

static int find_column(char **header, int count, const fit_data_request *req, fit_column col)
{
    if (req->columns[col] && !req->columns[col][0])
        return -1; /* KEY= : the file's column of that name is not read */
    if (req->columns[col]) {
        for (int i = 0; i < count; ++i)
            if (strcmp(header[i], req->columns[col]) == 0)
                return i;
        return -2; /* asked for and absent */
    }
    const char *a = column_aliases[col];
    while (*a) {
        const char *end = strchr(a, ',');
        const size_t len = end ? (size_t)(end - a) : strlen(a);
        for (int i = 0; i < count; ++i)
            if (strlen(header[i]) == len && strncmp(header[i], a, len) == 0)
                return i;
        a += len + (end != NULL);
    }
    return -1;
}

typedef struct reader {
    const char *path;
    int line;
    char **fields;
    int field_count;
    int col[FIT_COLUMN_COUNT];
} reader;

/* The number in column col of the current line; -1 (said) if absent or bad. */
static int number_at(const reader *r, char **header, fit_column col, double *out)
{
    const int i = r->col[col];
    if (i >= r->field_count || r->fields[i][0] == '\0') {
        cli_error("%s:%d: no value in column %s", r->path, r->line, header[i]);
        return -1;
    }
    const char *why;
    if (tt_parse_number(r->fields[i], out, &why) != 0) {
        cli_error("%s:%d: %s = '%.40s' is not a finite number (%s)", r->path, r->line, header[i], r->fields[i],
                  why);
        return -1;
    }
    return 0;
}

static int detect_kind(const reader *r, const fit_data_request *req, const char *path)
{
    if (req->kind >= 0)
        return req->kind;
    if (r->col[COL_SLIP] >= 0)
        return TT_FIT_WHEEL;
    if (r->col[COL_PRESSURE] >= 0)
        return TT_FIT_PLATE;
    if (r->col[COL_SHEAR] >= 0)
        return TT_FIT_SHEAR;
    cli_error("%s: cannot tell the kind of data: no slip (wheel), pressure (plate) or shear (shear box) "
              "column; name one with --columns or give --kind",
              path);
    return -1;
}

/* The inputs each kind needs. */
static int require(const reader *r, const char *path, fit_column col, const char *why)
{
    if (r->col[col] >= 0)
        return 0;
    cli_error("%s: no %s column (%s); looked for %s%s%s", path, column_key[col], why,
              r->col[col] == -2 ? "" : column_aliases[col], r->col[col] == -2 ? "the --columns name " : "",
              r->col[col] == -2 ? "given" : "");
    return -1;
}

static int add_row(fit_data *d, const tt_fit_row *row, const char *path)
{
    if (d->count == MAX_ROWS) {
        cli_error("%s: more than %d rows", path, MAX_ROWS);
        return -1;
    }
    if (d->count == d->capacity) {
        const size_t cap = d->capacity ? 2 * d->capacity : 256;
        tt_fit_row *rows = realloc(d->rows, sizeof *rows * cap);
        const char **files = realloc(d->row_file, sizeof *files * cap);
        if (rows)
            d->rows = rows;
        if (files)
            d->row_file = files;
        if (!rows || !files) {
            cli_error("out of memory");
            return -1;
        }
        d->capacity = cap;
    }
    d->rows[d->count] = *row;
    d->row_file[d->count++] = path;
    return 0;
}

/* A loading curve of a plate test (consecutive loading rows of one width
 * and group) must go deeper with every row and never lose pressure. */
static int check_plate_curve(const tt_fit_row *prev, const tt_fit_row *row, const char *path)
{
    if (!prev || prev->kind != TT_FIT_PLATE || !isnan(prev->unload_from) || !isnan(row->unload_from) ||
        prev->width != row->width || prev->group != row->group)
        return 0;
    if (!(row->sinkage > prev->sinkage) || row->measured[TT_TARGET_PRESSURE] < prev->measured[TT_TARGET_PRESSURE]) {
        cli_error("%s:%d: the plate curve is not monotonic: sinkage %g m and pressure %g Pa after %g m and %g Pa "
                  "(a loading curve goes deeper and does not lose pressure; start a new test with its own "
                  "group, or mark unloading rows with unload_from)",
                  path, row->line, row->sinkage, row->measured[TT_TARGET_PRESSURE], prev->sinkage,
                  prev->measured[TT_TARGET_PRESSURE]);
        return -1;
    }
    return 0;
}

/* A wheel row's slip angle (degrees in the file) and, with the travel and
 * rim speeds, its wheel-frame slip from them (tt_fit_wheel_frame_slip):
 * a slip column of such data is formed from the total travel speed. */
static int wheel_slip_angle(reader *r, char **header, tt_fit_row *row)
{
    if (r->col[COL_SLIP_ANGLE] < 0)
        return 0;
    double deg, travel, rim;
    if (number_at(r, header, COL_SLIP_ANGLE, &deg) != 0)
        return -1;
    if (!(fabs(deg) <= TT_SLIP_ANGLE_MAX_DEG)) {
        cli_error("%s:%d: %s = %g deg is outside [-%g, %g] deg (a wheel sliding at 90 deg or more has no "
                  "heading to roll along)", r->path, r->line, header[r->col[COL_SLIP_ANGLE]], deg,
                  TT_SLIP_ANGLE_MAX_DEG, TT_SLIP_ANGLE_MAX_DEG);
        return -1;
    }
    row->slip_angle = tt_fit_slip_angle_rad(deg);
    if (r->col[COL_TRAVEL_SPEED] < 0 || r->col[COL_RIM_SPEED] < 0)
        return 0;
    if (number_at(r, header, COL_TRAVEL_SPEED, &travel) != 0 || number_at(r, header, COL_RIM_SPEED, &rim) != 0)
        return -1;
    if (!(travel > 0.0) || !(rim >= 0.0)) {
        cli_error("%s:%d: travel speed %g m/s and rim speed %g m/s: the travel speed must be positive and the rim "
                  "speed >= 0 to form the wheel-frame slip", r->path, r->line, travel, rim);
        return -1;
    }
    row->slip = tt_fit_wheel_frame_slip(travel, rim, row->slip_angle);
    return 0;
}

/* The condition of a row: the group column, else the inputs but the load
 * and sinkage a testbed only roughly repeats. */
static void condition_key(const reader *r, const tt_fit_row *row, int file_index, char *key, size_t size)
{
    if (r->col[COL_GROUP] >= 0)
        snprintf(key, size, "%d|%.256s", file_index, r->fields[r->col[COL_GROUP]]);
    else if (row->kind == TT_FIT_WHEEL && r->col[COL_SLIP_ANGLE] >= 0)
        snprintf(key, size, "%d|slip %.2f angle %.0f", file_index, row->slip, row->slip_angle * 180.0 / M_PI);
    else if (row->kind == TT_FIT_WHEEL)
        snprintf(key, size, "%d|slip %.2f", file_index, row->slip);
    else if (row->kind == TT_FIT_PLATE)
        snprintf(key, size, "%d|width %.4g", file_index, row->width);
    else
        snprintf(key, size, "%d|normal %.3g", file_index, row->normal);
}

/* One data line into a row; -1 (said). */
static int read_row(fit_data *d, reader *r, char **header, int kind, int input_sinkage, const int *targets,
                    int file_index)
{
    tt_fit_row row = tt_fit_row_empty((tt_fit_kind)kind);
    row.line = r->line;
    static const fit_column inputs[3][3] = {{COL_SLIP, COL_LOAD, COL_SINKAGE},
                                            {COL_WIDTH, COL_SINKAGE, COL_UNLOAD_FROM},
                                            {COL_NORMAL, COL_DISPLACEMENT, COL_GROUP}};
    double v[3] = {NAN, NAN, NAN};
    for (int k = 0; k < 3; ++k) {
        const fit_column col = inputs[kind][k];
        if (col == COL_GROUP || r->col[col] < 0)
            continue;
        if (kind == TT_FIT_WHEEL && ((col == COL_LOAD && input_sinkage) || (col == COL_SINKAGE && !input_sinkage)))
            continue;
        if (kind == TT_FIT_PLATE && col == COL_UNLOAD_FROM && r->col[col] < r->field_count &&
            r->fields[r->col[col]][0] == '\0')
            continue; /* an empty unload_from: a loading row */
        if (number_at(r, header, col, &v[k]) != 0)
            return -1;
    }
    if (kind == TT_FIT_WHEEL) {
        row.slip = v[0];
        row.load = v[1];
        row.sinkage = v[2];
        if (wheel_slip_angle(r, header, &row) != 0)
            return -1;
    } else if (kind == TT_FIT_PLATE) {
        row.width = v[0];
        row.sinkage = v[1];
        row.unload_from = v[2];
    } else {
        row.normal = v[0];
        row.displacement = v[1];
    }
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        if (!targets[t])
            continue;
        if (number_at(r, header, target_column[t], &row.measured[t]) != 0)
            return -1;
        row.sigma[t] = NAN; /* set by the _std column now, or by fit_data_finish */
        if (r->col[target_std_column[t]] >= 0) {
            if (number_at(r, header, target_std_column[t], &row.sigma[t]) != 0)
                return -1;
            if (!(row.sigma[t] > 0.0)) {
                cli_error("%s:%d: %s = %g must be a positive standard deviation", r->path, r->line,
                          header[r->col[target_std_column[t]]], row.sigma[t]);
                return -1;
            }
        }
    }
    char key[320];
    condition_key(r, &row, file_index, key, sizeof key);
    row.group = fit_groups_find(&d->groups, key);
    if (row.group < 0) {
        cli_error("out of memory");
        return -1;
    }
    tt_error err;
    tt_fit_row check = row;
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        if (isnan(check.sigma[t]))
            check.sigma[t] = 1.0;
    if (kind == TT_FIT_PLATE && check_plate_curve(d->count ? &d->rows[d->count - 1] : NULL, &row, r->path) != 0)
        return -1;
    if (tt_fit_row_check(&check, &err) != TT_OK) {
        cli_error("%s:%d: %s", r->path, r->line, err.message);
        return -1;
    }
    return add_row(d, &row, r->path);
}

/* The header line: columns found, the kind, a wheel's input and the
 * targets; -1 (said). */
static int read_header(reader *r, char **header, int header_count, const fit_data_request *req, const char *path,
                       int *kind_out, int *input_sinkage_out, int *targets)
{
    int kind, input_sinkage = 0;
    for (int k = 0; k < FIT_COLUMN_COUNT; ++k) {
        r->col[k] = find_column(header, header_count, req, (fit_column)k);
        if (r->col[k] == -2) {
            cli_error("%s:%d: no column '%s' (asked for as %s by --columns)", path, r->line,
                      req->columns[k], column_key[k]);
            return -1;
        }
    }
    if ((kind = detect_kind(r, req, path)) < 0)
        return -1;
    if (kind == TT_FIT_WHEEL) {
        input_sinkage = req->input_sinkage >= 0 ? req->input_sinkage : r->col[COL_LOAD] < 0;
        if (require(r, path, COL_SLIP, "the wheel's slip") != 0 ||
            require(r, path, input_sinkage ? COL_SINKAGE : COL_LOAD,
                    input_sinkage ? "the hub sinkage the wheel was held at" : "the load on the wheel") != 0)
            return -1;
    } else if (kind == TT_FIT_PLATE) {
        if (require(r, path, COL_WIDTH, "the plate width") != 0 ||
            require(r, path, COL_SINKAGE, "the plate sinkage") != 0)
            return -1;
    } else if (require(r, path, COL_NORMAL, "the normal stress") != 0 ||
               require(r, path, COL_DISPLACEMENT, "the shear displacement") != 0) {
        return -1;
    }
    int any_request = 0, any = 0;
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        any_request |= req->targets[t];
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        tt_fit_row probe = tt_fit_row_empty((tt_fit_kind)kind);
        probe.load = input_sinkage ? NAN : 1.0;
        const int applies = tt_fit_row_has_target(&probe, (tt_fit_target)t);
        const int present = r->col[target_column[t]] >= 0;
        if (any_request && req->targets[t] && (!applies || !present)) {
            cli_error("%s: --targets %s: %s", path, tt_fit_target_name((tt_fit_target)t),
                      !applies ? "not a quantity this kind of row predicts" : "no such column in the file");
            return -1;
        }
        targets[t] = applies && present && (!any_request || req->targets[t]);
        any |= targets[t];
    }
    if (!any) {
        cli_error("%s: no measured column to fit (a %s file has %s)", path, tt_fit_kind_name((tt_fit_kind)kind),
                  kind == TT_FIT_WHEEL ? (input_sinkage ? "DP, torque or load" : "DP, torque or sinkage")
                  : kind == TT_FIT_PLATE ? "pressure" : "shear");
        return -1;
    }
    *kind_out = kind;
    *input_sinkage_out = input_sinkage;
    return 0;
}

/* Slip angles that all stay below 1.6 (and are not all 0) look like
 * radians in a column that is read in degrees. */
static void warn_radians(const fit_data *d, size_t first_row, const char *path, const char *column)
{
    double largest = 0.0;
    for (size_t i = first_row; i < d->count; ++i)
        largest = fmax(largest, fabs(d->rows[i].slip_angle) * 180.0 / M_PI);
    if (largest > 0.0 && largest < 1.6)
        fprintf(stderr, "terratyre fit: warning: %s: every %s is below 1.6 (largest %.4g): the column is read in "
                        "degrees; if these are radians, convert them (x 57.2958)\n", path, column, largest);
}

int fit_data_read(fit_data *d, const char *path, const fit_data_request *req)
{
    char *text;
    tt_error err;
    if (tt_read_text_file(path, &text, &err) != TT_OK) {
        cli_error("%s", err.message);
        return -1;
    }
    const int rc = fit_data_parse(d, text, path, req);
    free(text);
    return rc;
}

int fit_data_parse(fit_data *d, char *text, const char *path, const fit_data_request *req)
{
    char *fields[MAX_FIELDS], *header_line = NULL, *header[MAX_FIELDS];
    int header_count = 0, rc = -1, kind = -1, input_sinkage = 0, targets[TT_TARGET_COUNT] = {0};
    reader r = {path, 0, fields, 0, {0}};
    const int file_index = d->file_count++;
    const size_t first_row = d->count;
    char *save = NULL;
    for (char *line = text; line; line = save) {
        char *nl = strchr(line, '\n');
        save = nl ? nl + 1 : NULL;
        if (nl)
            *nl = '\0';
        ++r.line;
        char *s = line;
        if (r.line == 1 && strncmp(s, "\xEF\xBB\xBF", 3) == 0)
            s += 3;
        trim(&s);
        if (*s == '\0' || *s == '#')
            continue;
        if (!header_line) {
            header_line = s;
            header_count = split(s, header);
            if (header_count < 0) {
                cli_error("%s:%d: more than %d columns", path, r.line, MAX_FIELDS);
                goto done;
            }
            if (read_header(&r, header, header_count, req, path, &kind, &input_sinkage, targets) != 0)
                goto done;
            continue;
        }
        r.field_count = split(s, fields);
        if (r.field_count < 0) {
            cli_error("%s:%d: more than %d fields", path, r.line, MAX_FIELDS);
            goto done;
        }
        if (r.field_count != header_count) {
            cli_error("%s:%d: %d fields, the header has %d", path, r.line, r.field_count, header_count);
            goto done;
        }
        if (read_row(d, &r, header, kind, input_sinkage, targets, file_index) != 0)
            goto done;
    }
    if (header_line && r.col[COL_SLIP_ANGLE] >= 0)
        warn_radians(d, first_row, path, header[r.col[COL_SLIP_ANGLE]]);
    if (!header_line)
        cli_error("%s: no header line (the column names) and no rows", path);
    else if (d->count == first_row)
        cli_error("%s: a header and no data rows", path);
    else
        rc = 0;
    for (int t = 0; t < TT_TARGET_COUNT && rc == 0; ++t)
        d->target_used[t] |= targets[t];
done:
    return rc;
}

/* A torque series: the CSV of time and torque a scenario's [torque]
 * file = "..." names, or the text given inline. */
#include "torque_series.h"
#include "base/text_copy.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"

#define TFIELD(name) offsetof(tt_torque_input, name)
static const tt_param_info torque_params[] = {
    {"value", "N m", TFIELD(value), -1e7, 1e7, 0, "constant torque, or the ramp's start", NULL, 0},
    {"rate", "N m/s", TFIELD(rate), -1e7, 1e7, 0, "ramp slope", NULL, 0},
    {"limit", "N m", TFIELD(limit), 0.0, 1e7, TT_PARAM_LO_OPEN, "ramp cap / controller's largest torque", NULL, 0},
    {"target_slip", "-", TFIELD(target_slip), -1.0, 1.0, TT_PARAM_LO_OPEN | TT_PARAM_HI_OPEN, "controller target slip", NULL, 0},
    {"kp", "N m", TFIELD(kp), 0.0, 1e9, 0, "controller proportional gain per unit slip", NULL, 0},
    {"ki", "N m/s", TFIELD(ki), 0.0, 1e9, 0, "controller integral gain per unit slip", NULL, 0},
};

void tt_scenario_free_series(tt_scenario *sc)
{
    free((void *)sc->torque.times);
    free((void *)sc->torque.torques);
    sc->torque.times = sc->torque.torques = NULL;
    sc->torque.count = 0;
}

const tt_param_info *tt_scenario_torque_params(size_t *count)
{
    *count = sizeof torque_params / sizeof torque_params[0];
    return torque_params;
}

tt_status tt_scenario_load_series(tt_scenario *sc, const char *path, tt_error *err)
{
    char *text;
    tt_status st = tt_read_text_file(path, &text, err);
    if (st != TT_OK)
        return st;
    st = tt_scenario_parse_series(sc, text, path, err);
    free(text);
    return st;
}

/* The torque range of the [torque] section's value. */
static int torque_in_range(double v)
{
    return v >= torque_params[0].lo && v <= torque_params[0].hi;
}

/* One line of a torque series: 1 a (t, T) row, 0 nothing (blank or a
 * comment), 2 a header row (only as the first), -1 an error (said).
 * previous: the time of the row before (NULL for none). */
static int series_row(char *row, const char *path, int line, int first, const double *previous,
                      double *t, double *v, tt_error *err)
{
    char *hash = strchr(row, '#');
    if (hash)
        *hash = '\0';
    char *cr = strchr(row, '\r');
    if (cr && cr[1] != '\0') {
        if (err)
            snprintf(err->message, sizeof err->message,
                     "%s:%d: carriage return without a line feed (old Mac line ends): save "
                     "the file with LF or CRLF line ends", path, line);
        return -1;
    }
    if (cr)
        *cr = '\0';
    char *p = row;
    while (*p == ' ' || *p == '\t')
        ++p;
    if (!*p)
        return 0;
    char *comma = strchr(p, ',');
    if (!comma) {
        if (err)
            snprintf(err->message, sizeof err->message, "%s:%d: expected 't,T' (time [s], torque [N m])", path, line);
        return -1;
    }
    *comma = '\0';
    char *a = p, *b = comma + 1;
    while (*b == ' ' || *b == '\t')
        ++b;
    for (char *e = a + strlen(a); e > a && (e[-1] == ' ' || e[-1] == '\t'); --e)
        e[-1] = '\0';
    for (char *e = b + strlen(b); e > b && (e[-1] == ' ' || e[-1] == '\t'); --e)
        e[-1] = '\0';
    const char *why;
    if (tt_parse_number(a, t, &why) != 0 || tt_parse_number(b, v, &why) != 0) {
        if (first && !strchr("0123456789+-.", a[0]))
            return 2; /* a header row such as "t,T" */
        if (err)
            snprintf(err->message, sizeof err->message, "%s:%d: '%.40s,%.40s' is not two numbers (%s)", path, line, a, b, why);
        return -1;
    }
    if (!(*t >= 0.0 && *t <= 1e9) || !torque_in_range(*v)) {
        if (err)
            snprintf(err->message, sizeof err->message,
                     "%s:%d: (t, T) = (%g s, %g N m) is outside the allowed t in [0, 1e9] s, "
                     "T in [%g, %g] N m", path, line, *t, *v, torque_params[0].lo, torque_params[0].hi);
        return -1;
    }
    if (previous && !(*t > *previous)) {
        if (err)
            snprintf(err->message, sizeof err->message, "%s:%d: time %g s does not increase (previous %g s)", path, line, *t, *previous);
        return -1;
    }
    return 1;
}

tt_status tt_scenario_parse_series(tt_scenario *sc, const char *series, const char *path,
                                   tt_error *err)
{
    tt_status st = TT_OK;
    char *text = tt_text_copy(series);
    if (!text) {
        if (err)
            snprintf(err->message, sizeof err->message, "%s: out of memory", path);
        return TT_ERR_INVALID;
    }
    if (strncmp(text, "\xEF\xBB\xBF", 3) == 0) /* a UTF-8 byte-order mark */
        memmove(text, text + 3, strlen(text + 3) + 1);
    size_t cap = 0, n = 0;
    double *ts = NULL, *vs = NULL;
    int line = 0, header_seen = 0;
    char *next = text;
    while (next) {
        char *row = next;
        char *nl = strchr(row, '\n');
        if (nl)
            *nl = '\0';
        next = nl ? nl + 1 : NULL;
        ++line;
        double t, v;
        const int got = series_row(row, path, line, n == 0 && !header_seen, n ? &ts[n - 1] : NULL, &t, &v, err);
        if (got < 0) {
            st = TT_ERR_INVALID;
            break;
        }
        header_seen |= got == 2;
        if (got != 1)
            continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            double *nt = realloc(ts, cap * sizeof *ts), *nv = nt ? realloc(vs, cap * sizeof *vs) : NULL;
            if (!nt || !nv) {
                free(nt ? nt : ts);
                free(vs);
                free(text);
                if (err)
                    snprintf(err->message, sizeof err->message, "%s: out of memory", path);
                return TT_ERR_INVALID;
            }
            ts = nt;
            vs = nv;
        }
        ts[n] = t;
        vs[n] = v;
        ++n;
    }
    free(text);
    if (st == TT_OK && n == 0) {
        if (err)
            snprintf(err->message, sizeof err->message, "%s: no (time, torque) rows", path);
        st = TT_ERR_INVALID;
    }
    if (st != TT_OK) {
        free(ts);
        free(vs);
        return st;
    }
    tt_scenario_free_series(sc); /* the old series only: a [path] read before stays */
    sc->torque.times = ts;
    sc->torque.torques = vs;
    sc->torque.count = n;
    sc->torque.kind = TT_TORQUE_SERIES;
    return TT_OK;
}


/* Reader of terratyre's configuration files (terrain libraries, scenarios):
 * a strict subset of TOML.
 *
 *   # comment                 key = 1.5e3          key = "text \"quoted\""
 *   [section]                 key = true           key = ["a", "b"]
 *   [[array_section]]         key = [1.5e3, -2]
 *
 * Numbers are parsed strictly: trailing garbage ("0.79x"), hex, NaN and
 * infinities are errors.  Duplicate keys and duplicate [sections] are
 * errors.  Strings have no length limit and hold printable text only: a
 * control character (tab, newline, ...) in a string is an error, and the
 * only escapes are \" and \\.  A UTF-8 byte-order mark is skipped; line
 * ends are LF or CRLF.  Every error names file:line:column. */
#ifndef TERRATYRE_CONFIG_FILE_H
#define TERRATYRE_CONFIG_FILE_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum tt_value_type {
    TT_VALUE_NUMBER,
    TT_VALUE_STRING,
    TT_VALUE_BOOL,
    TT_VALUE_LIST /* list of strings or numbers, each kept as its text */
} tt_value_type;

typedef struct tt_config_entry {
    char key[64];
    tt_value_type type;
    double number;   /* TT_VALUE_NUMBER, and 0/1 for TT_VALUE_BOOL */
    char *text;      /* TT_VALUE_STRING; TT_VALUE_LIST: items separated by '\0' */
    int list_count;  /* TT_VALUE_LIST */
    int line, column;
    int used;        /* set by tt_config_take, for unknown-key reports */
} tt_config_entry;

typedef struct tt_config_table {
    char name[64]; /* "" for the keys before any [section] */
    int is_array;  /* declared as [[name]] */
    int line;
    tt_config_entry *entries;
    size_t count, capacity;
} tt_config_table;

typedef struct tt_config {
    char *path;     /* as given, for messages (owned) */
    tt_config_table *tables;
    size_t count, capacity;
} tt_config;

/* Parses text (NUL-terminated).  path names it in messages. */
TT_API tt_status tt_config_parse(const char *text, const char *path, tt_config *out, tt_error *err);

/* Reads a whole text file (at most 64 MiB, no NUL bytes); free() it. */
TT_API tt_status tt_read_text_file(const char *path, char **text, tt_error *err);

/* Reads and parses a file. */
TT_API tt_status tt_config_load(const char *path, tt_config *out, tt_error *err);

TT_API void tt_config_free(tt_config *config);

/* The entry for key in table, marked used; NULL if absent. */
TT_API tt_config_entry *tt_config_take(tt_config_table *table, const char *key);

/* Fails on the first entry no tt_config_take asked for ("unknown key"). */
TT_API tt_status tt_config_check_used(const tt_config *config, const tt_config_table *table,
                               tt_error *err);

/* "path:line:column: " + message, into err. */
TT_API void tt_config_error_at(tt_error *err, const tt_config *config, int line, int column,
                        const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* Strict number from a whole string (for command-line values too):
 * returns 0 and sets *value, or -1 with a reason in why. */
TT_API int tt_parse_number(const char *text, double *value, const char **why);

#ifdef __cplusplus
}
#endif
#endif

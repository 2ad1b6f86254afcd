/* A parsed configuration's values: taking entries, checking every key was
 * used, strict numbers, file:line:column messages, reading a text file
 * whole, freeing (terratyre/config_file.h).  The parser: config_file.c. */
#include "terratyre/config_file.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tt_config_error_at(tt_error *err, const tt_config *config, int line, int column,
                        const char *fmt, ...)
{
    if (!err)
        return;
    int n = snprintf(err->message, sizeof err->message, "%s:%d:%d: ", config->path, line, column);
    if (n < 0 || (size_t)n >= sizeof err->message)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message + n, sizeof err->message - (size_t)n, fmt, ap);
    va_end(ap);
}

int tt_parse_number(const char *text, double *value, const char **why)
{
    const char *p = text;
    if (*p == '+' || *p == '-')
        ++p;
    if (!isdigit((unsigned char)*p) && !(*p == '.' && isdigit((unsigned char)p[1]))) {
        *why = "not a decimal number";
        return -1;
    }
    for (const char *q = text; *q; ++q) {
        if (!isdigit((unsigned char)*q) && !strchr("+-.eE", *q)) {
            *why = "trailing characters after the number";
            return -1;
        }
    }
    errno = 0;
    char *end = NULL;
    const double v = strtod(text, &end);
    if (end == text || *end != '\0') {
        *why = "trailing characters after the number";
        return -1;
    }
    if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0)) {
        *why = "not a finite number (beyond +-1.8e308)";
        return -1;
    }
    if (v != 0.0 && !isnormal(v)) { /* strtod's ERANGE on underflow */
        *why = "too small to represent: nonzero values must be at least 2.2e-308 in magnitude";
        return -1;
    }
    if (v == 0.0 && errno == ERANGE) {
        *why = "too small to represent: it underflows to zero (write 0 if zero is meant)";
        return -1;
    }
    *value = v;
    return 0;
}

tt_status tt_read_text_file(const char *path, char **text, tt_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (err)
            snprintf(err->message, sizeof err->message, "%s: cannot open: %s", path, strerror(errno));
        return TT_ERR_INVALID;
    }
    size_t size = 0, cap = 4096;
    char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + size, 1, cap - size - 1, f)) > 0) {
        size += got;
        if (size + 1 >= cap) {
            char *p = cap < (64u << 20) ? realloc(buf, cap * 2) : NULL;
            if (!p) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = p;
            cap *= 2;
        }
    }
    const int failed = ferror(f);
    fclose(f);
    if (!buf || failed) {
        free(buf);
        if (err)
            snprintf(err->message, sizeof err->message, "%s: cannot read (or larger than 64 MiB)",
                     path);
        return TT_ERR_INVALID;
    }
    buf[size] = '\0';
    if (strlen(buf) != size) {
        free(buf);
        if (err)
            snprintf(err->message, sizeof err->message, "%s: contains a NUL byte; not a text file",
                     path);
        return TT_ERR_INVALID;
    }
    *text = buf;
    return TT_OK;
}

void tt_config_free(tt_config *config)
{
    for (size_t i = 0; config->tables && i < config->count; ++i) {
        for (size_t j = 0; j < config->tables[i].count; ++j)
            free(config->tables[i].entries[j].text);
        free(config->tables[i].entries);
    }
    free(config->tables);
    free(config->path);
    memset(config, 0, sizeof *config);
}

tt_config_entry *tt_config_take(tt_config_table *table, const char *key)
{
    for (size_t i = 0; i < table->count; ++i) {
        if (strcmp(table->entries[i].key, key) == 0) {
            table->entries[i].used = 1;
            return &table->entries[i];
        }
    }
    return NULL;
}

tt_status tt_config_check_used(const tt_config *config, const tt_config_table *table,
                               tt_error *err)
{
    for (size_t i = 0; i < table->count; ++i) {
        const tt_config_entry *e = &table->entries[i];
        if (!e->used) {
            tt_config_error_at(err, config, e->line, e->column, "unknown key %s in %s%s%s", e->key,
                               table->name[0] ? "[" : "the top level", table->name,
                               table->name[0] ? "]" : "");
            return TT_ERR_INVALID;
        }
    }
    return TT_OK;
}

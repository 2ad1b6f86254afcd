#include "terratyre/config_file.h"
#include "base/text_copy.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int grow(void **items, size_t *capacity, size_t count, size_t size)
{
    if (count < *capacity)
        return 0;
    const size_t cap = *capacity ? 2 * *capacity : 8;
    void *p = realloc(*items, cap * size);
    if (!p)
        return -1;
    *items = p;
    *capacity = cap;
    return 0;
}

static tt_config_table *add_table(tt_config *c, const char *name, int is_array, int line)
{
    if (grow((void **)&c->tables, &c->capacity, c->count, sizeof *c->tables) != 0)
        return NULL;
    tt_config_table *t = &c->tables[c->count++];
    memset(t, 0, sizeof *t);
    snprintf(t->name, sizeof t->name, "%s", name);
    t->is_array = is_array;
    t->line = line;
    return t;
}

static int is_bare(int ch)
{
    return isalnum(ch) || ch == '_' || ch == '-';
}

typedef struct cursor {
    const char *line_start, *p;
    int line;
} cursor;

static int col(const cursor *cur, const char *at)
{
    return (int)(at - cur->line_start) + 1;
}

static const char *skip_blank(const char *p)
{
    while (*p == ' ' || *p == '\t')
        ++p;
    return p;
}

static int at_line_end(const char *p)
{
    p = skip_blank(p);
    return *p == '\0' || *p == '\n' || *p == '#' || (*p == '\r' && p[1] == '\n');
}

/* Text that grows as it is read: no value is cut at a fixed size. */
typedef struct text_buffer {
    char *data;
    size_t len, cap;
} text_buffer;

static int buffer_put(text_buffer *b, char ch)
{
    if (b->len + 1 >= b->cap) {
        const size_t cap = b->cap ? 2 * b->cap : 64;
        char *p = realloc(b->data, cap);
        if (!p)
            return -1;
        b->data = p;
        b->cap = cap;
    }
    b->data[b->len++] = ch;
    b->data[b->len] = '\0';
    return 0;
}

/* Strings end up in CSV headers, gnuplot scripts and messages: a control
 * character (a raw one; there are no escapes that make one) is refused here,
 * once, for every string of every file. */
static int is_control(unsigned char ch)
{
    return ch < 0x20 || ch == 0x7f;
}

/* A TOML feature these files do not take, said at its place. */
static int unsupported(tt_config *c, const cursor *cur, const char *at, const char *feature, tt_error *err)
{
    tt_config_error_at(err, c, cur->line, col(cur, at), "this TOML feature is not supported: %s", feature);
    return -1;
}

/* A quoted string starting at *pp (at the quote, " or '); appends it to buf.
 * A 'literal string' has no escapes. */
static int read_string(tt_config *c, const cursor *cur, const char **pp, text_buffer *buf,
                       tt_error *err)
{
    const char quote = **pp;
    if (strncmp(*pp, quote == '"' ? "\"\"\"" : "'''", 3) == 0)
        return unsupported(c, cur, *pp,
                           quote == '"' ? "multi-line strings (\"\"\"...\"\"\"); strings are one line"
                                        : "multi-line literal strings ('''...'''); strings are one line",
                           err);
    const char *p = *pp + 1;
    for (;;) {
        char ch = *p;
        if (ch == '\0' || ch == '\n' || (ch == '\r' && (p[1] == '\n' || p[1] == '\0'))) {
            tt_config_error_at(err, c, cur->line, col(cur, *pp), "unterminated string");
            return -1;
        }
        if (ch == quote)
            break;
        if (is_control((unsigned char)ch)) {
            tt_config_error_at(err, c, cur->line, col(cur, p),
                               "control character 0x%02x in a string (strings must be printable "
                               "text on one line)",
                               (unsigned)(unsigned char)ch);
            return -1;
        }
        if (ch == '\\' && quote == '"') {
            const char e = p[1];
            ch = e == '"' ? '"' : e == '\\' ? '\\' : 0;
            if (!ch) {
                tt_config_error_at(err, c, cur->line, col(cur, p),
                                   "this TOML feature is not supported: the escape '\\%c' (strings are "
                                   "one printable line; the escapes are \\\" and \\\\)",
                                   e && !is_control((unsigned char)e) ? e : ' ');
                return -1;
            }
            ++p;
        }
        if (buffer_put(buf, ch) != 0) {
            tt_config_error_at(err, c, cur->line, col(cur, *pp), "out of memory");
            return -1;
        }
        ++p;
    }
    *pp = p + 1;
    return 0;
}

static const char *number_feature(const char *t);
static int strip_digit_separators(char *t);

/* A number in a list (a covariance, ...): checked as a value is, kept as
 * its text; the reader of the key converts it. */
static int read_list_number(tt_config *c, const cursor *cur, const char **pp, text_buffer *buf,
                            const tt_config_entry *e, tt_error *err)
{
    const char *start = *pp, *p = start;
    while (*p && !isspace((unsigned char)*p) && *p != ',' && *p != ']' && *p != '#')
        ++p;
    char token[64];
    const size_t len = (size_t)(p - start);
    double value;
    const char *why = "not a number";
    if (len == 0 || len >= sizeof token) {
        tt_config_error_at(err, c, cur->line, col(cur, start),
                           "expected a \"quoted string\", a number or ']' in the list");
        return -1;
    }
    memcpy(token, start, len);
    token[len] = '\0';
    const char *feature = number_feature(token);
    if (feature)
        return unsupported(c, cur, start, feature, err);
    if (strip_digit_separators(token) != 0 || tt_parse_number(token, &value, &why) != 0) {
        tt_config_error_at(err, c, cur->line, col(cur, start), "%s: list item %.*s: %s", e->key, (int)len,
                           start, why);
        return -1;
    }
    for (const char *q = token; *q; ++q)
        if (buffer_put(buf, *q) != 0)
            return tt_config_error_at(err, c, cur->line, 1, "out of memory"), -1;
    *pp = p;
    return 0;
}

/* A [list] of quoted strings or numbers starting at *pp (at the bracket),
 * the items kept as text in buf separated by NULs; errors said. */
static int read_list(tt_config *c, const cursor *cur, const char **pp, text_buffer *buf,
                     tt_config_entry *e, tt_error *err)
{
    const char *p = skip_blank(*pp + 1);
    while (*p != ']') {
        if (*p == '"' || *p == '\'') {
            if (read_string(c, cur, &p, buf, err) != 0)
                return -1;
        } else if (read_list_number(c, cur, &p, buf, e, err) != 0) {
            return -1;
        }
        if (buffer_put(buf, '\0') != 0) /* the separating NUL */
            return tt_config_error_at(err, c, cur->line, 1, "out of memory"), -1;
        e->list_count++;
        p = skip_blank(p);
        if (*p == ',')
            p = skip_blank(p + 1);
        else if (*p != ']') {
            tt_config_error_at(err, c, cur->line, col(cur, p), "expected ',' or ']' in the list");
            return -1;
        }
    }
    if (buffer_put(buf, '\0') != 0)
        return tt_config_error_at(err, c, cur->line, 1, "out of memory"), -1;
    *pp = p + 1;
    return 0;
}

/* TOML number forms these files do not take (NULL: none). */
static const char *number_feature(const char *t)
{
    const char *u = t + (*t == '+' || *t == '-');
    if (u[0] == '0' && (u[1] == 'x' || u[1] == 'o' || u[1] == 'b'))
        return "hexadecimal, octal and binary integers; write the value in decimal";
    if (strcmp(u, "inf") == 0 || strcmp(u, "nan") == 0)
        return "inf and nan; every value must be a finite number";
    if (isdigit((unsigned char)u[0]) && strlen(u) >= 5 && isdigit((unsigned char)u[3]) && u[4] == '-')
        return "dates and times";
    if (strchr(u, ':'))
        return "dates and times";
    return NULL;
}

/* TOML's 1_000: each underscore between two digits, removed; -1 otherwise. */
static int strip_digit_separators(char *t)
{
    char *w = t;
    for (const char *r = t; *r; ++r) {
        if (*r == '_') {
            if (r == t || !isdigit((unsigned char)r[-1]) || !isdigit((unsigned char)r[1]))
                return -1;
            continue;
        }
        *w++ = *r;
    }
    *w = '\0';
    return 0;
}

static int parse_value(tt_config *c, const cursor *cur, const char *p, tt_config_entry *e,
                       tt_error *err)
{
    text_buffer buf = {NULL, 0, 0};
    e->text = NULL;
    int rc = -1;
    if (*p == '{') {
        unsupported(c, cur, p, "inline tables ({...}); write the keys in a [section]", err);
        goto done;
    }
    if (*p == '"' || *p == '\'') {
        if (buffer_put(&buf, '\0') != 0) /* an empty string is still a string */
            goto oom;
        buf.len = 0;
        if (read_string(c, cur, &p, &buf, err) != 0)
            goto done;
        e->type = TT_VALUE_STRING;
    } else if (*p == '[') {
        e->type = TT_VALUE_LIST;
        if (read_list(c, cur, &p, &buf, e, err) != 0)
            goto done;
    } else {
        const char *start = p;
        while (*p && !isspace((unsigned char)*p) && *p != '#')
            ++p;
        const size_t len = (size_t)(p - start);
        if (len == 0) {
            tt_config_error_at(err, c, cur->line, col(cur, start), "missing value after '='");
            goto done;
        }
        for (size_t i = 0; i < len; ++i)
            if (buffer_put(&buf, start[i]) != 0)
                goto oom;
        if (strcmp(buf.data, "true") == 0 || strcmp(buf.data, "false") == 0) {
            e->type = TT_VALUE_BOOL;
            e->number = buf.data[0] == 't';
        } else {
            const char *why = NULL, *feature = number_feature(buf.data);
            if (feature) {
                unsupported(c, cur, start, feature, err);
                goto done;
            }
            if (strip_digit_separators(buf.data) != 0) {
                tt_config_error_at(err, c, cur->line, col(cur, start),
                                   "%s = %.*s: an underscore in a number must stand between two digits",
                                   e->key, (int)(len > 40 ? 40 : len), start);
                goto done;
            }
            if (tt_parse_number(buf.data, &e->number, &why) != 0) {
                tt_config_error_at(err, c, cur->line, col(cur, start),
                                   "%s = %.40s%s: %s (expected a number, a \"quoted string\", "
                                   "true/false or a [list])",
                                   e->key, buf.data, len > 40 ? "..." : "", why);
                goto done;
            }
            e->type = TT_VALUE_NUMBER;
        }
    }
    if (!at_line_end(p)) {
        tt_config_error_at(err, c, cur->line, col(cur, skip_blank(p)),
                           "unexpected text after the value of %s", e->key);
        goto done;
    }
    if (e->type == TT_VALUE_STRING || e->type == TT_VALUE_LIST) {
        e->text = buf.data;
        buf.data = NULL;
    }
    rc = 0;
    goto done;
oom:
    tt_config_error_at(err, c, cur->line, 1, "out of memory");
done:
    free(buf.data);
    return rc;
}

static int parse_header(tt_config *c, const cursor *cur, const char *p, tt_config_table **table,
                        tt_error *err)
{
    const int is_array = p[1] == '[';
    const char *name = p + (is_array ? 2 : 1);
    const char *q = name;
    while (is_bare((unsigned char)*q))
        ++q;
    const size_t len = (size_t)(q - name);
    if (len > 0 && *q == '.')
        return unsupported(c, cur, p, "dotted table names ([a.b]); the sections are [assumed], [[terrain]], "
                                      "[terrain], [tyre], [model], [vehicle], [initial], [torque], [run]",
                           err);
    if (len == 0 || len >= sizeof((*table)->name) || *q != ']' || (is_array && q[1] != ']')) {
        tt_config_error_at(err, c, cur->line, col(cur, p),
                           "malformed section header (expected [name] or [[name]])");
        return -1;
    }
    char buf[64];
    memcpy(buf, name, len);
    buf[len] = '\0';
    if (!at_line_end(q + (is_array ? 2 : 1))) {
        tt_config_error_at(err, c, cur->line, col(cur, q), "unexpected text after the section header");
        return -1;
    }
    for (size_t i = 0; i < c->count; ++i) {
        if (strcmp(c->tables[i].name, buf) != 0)
            continue;
        if (!is_array || !c->tables[i].is_array) {
            tt_config_error_at(err, c, cur->line, col(cur, p),
                               "section [%s] is already defined at line %d", buf, c->tables[i].line);
            return -1;
        }
    }
    *table = add_table(c, buf, is_array, cur->line);
    if (!*table) {
        tt_config_error_at(err, c, cur->line, 1, "out of memory");
        return -1;
    }
    return 0;
}

static int parse_entry(tt_config *c, const cursor *cur, const char *p, tt_config_table *t,
                       tt_error *err)
{
    const char *key = p;
    while (is_bare((unsigned char)*p))
        ++p;
    const size_t len = (size_t)(p - key);
    if (len == 0 && (*p == '"' || *p == '\''))
        return unsupported(c, cur, key, "quoted keys; keys are bare words (letters, digits, _ and -)", err);
    if (len == 0) {
        tt_config_error_at(err, c, cur->line, col(cur, key),
                           "expected 'key = value', a [section] or a comment");
        return -1;
    }
    if (*skip_blank(p) == '.')
        return unsupported(c, cur, key, "dotted keys (a.b = ...); write b in a section [a]", err);
    if (len >= sizeof t->entries[0].key) {
        tt_config_error_at(err, c, cur->line, col(cur, key), "key is too long");
        return -1;
    }
    p = skip_blank(p);
    if (*p != '=') {
        tt_config_error_at(err, c, cur->line, col(cur, p), "expected '=' after the key %.*s",
                           (int)len, key);
        return -1;
    }
    tt_config_entry e;
    memset(&e, 0, sizeof e);
    memcpy(e.key, key, len);
    e.line = cur->line;
    e.column = col(cur, key);
    for (size_t i = 0; i < t->count; ++i) {
        if (strcmp(t->entries[i].key, e.key) == 0) {
            tt_config_error_at(err, c, cur->line, e.column, "duplicate key %s (first set at line %d)",
                               e.key, t->entries[i].line);
            return -1;
        }
    }
    if (parse_value(c, cur, skip_blank(p + 1), &e, err) != 0)
        return -1;
    if (grow((void **)&t->entries, &t->capacity, t->count, sizeof *t->entries) != 0) {
        free(e.text);
        tt_config_error_at(err, c, cur->line, 1, "out of memory");
        return -1;
    }
    t->entries[t->count++] = e;
    return 0;
}

/* Refuses what would otherwise give a misleading message further on. */
static int check_text(const char *text, tt_config *c, tt_error *err)
{
    int line = 1, column = 1;
    for (const char *p = text; *p; ++p, ++column) {
        if (*p == '\n') {
            ++line;
            column = 0;
        } else if (*p == '\r' && p[1] != '\n') {
            tt_config_error_at(err, c, line, column,
                               "carriage return without a line feed (old Mac line ends): save "
                               "the file with LF or CRLF line ends");
            return -1;
        }
    }
    return 0;
}

tt_status tt_config_parse(const char *text, const char *path, tt_config *out, tt_error *err)
{
    tt_config c;
    memset(&c, 0, sizeof c);
    c.path = tt_text_copy(path ? path : "<text>");
    tt_config_table *table = c.path ? add_table(&c, "", 0, 1) : NULL;
    if (!table) {
        if (err)
            snprintf(err->message, sizeof err->message, "out of memory");
        tt_config_free(&c);
        return TT_ERR_INVALID;
    }
    if (strncmp(text, "\xEF\xBB\xBF", 3) == 0) /* a UTF-8 byte-order mark */
        text += 3;
    if (check_text(text, &c, err) != 0) {
        tt_config_free(&c);
        return TT_ERR_INVALID;
    }
    cursor cur = {text, text, 1};
    while (*cur.line_start) {
        const char *p = skip_blank(cur.line_start);
        int rc = 0;
        if (!at_line_end(p)) {
            if (*p == '[') {
                rc = parse_header(&c, &cur, p, &table, err);
            } else {
                /* tables may move when a later header grows the array */
                rc = parse_entry(&c, &cur, p, &c.tables[c.count - 1], err);
            }
        }
        if (rc != 0) {
            tt_config_free(&c);
            return TT_ERR_INVALID;
        }
        const char *nl = strchr(cur.line_start, '\n');
        if (!nl)
            break;
        cur.line_start = nl + 1;
        cur.line++;
    }
    *out = c;
    return TT_OK;
}

tt_status tt_config_load(const char *path, tt_config *out, tt_error *err)
{
    char *text;
    tt_status st = tt_read_text_file(path, &text, err);
    if (st != TT_OK)
        return st;
    st = tt_config_parse(text, path, out, err);
    free(text);
    return st;
}


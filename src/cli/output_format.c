/* --format csv|tsv|json and --header comment|none|sidecar: every table the
 * commands write is CSV with '#' metadata lines; this rewrites that text
 * for the format asked, once the table is complete. */
#include "output_format.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "messages.h"

static cli_table_format table_format = {CLI_FORMAT_CSV, CLI_HEADER_COMMENT};
static int table_asked; /* --format or --header was given */

int cli_set_table_format(const char *format, const char *header)
{
    static const char *const formats[] = {"csv", "tsv", "json"};
    static const char *const headers[] = {"comment", "none", "sidecar"};
    for (int i = 0; format && i < 3; ++i)
        if (strcmp(format, formats[i]) == 0)
            table_format.format = (cli_format)i, format = NULL;
    for (int i = 0; header && i < 3; ++i)
        if (strcmp(header, headers[i]) == 0)
            table_format.header = (cli_header)i, header = NULL;
    table_asked = 1;
    if (format)
        cli_error("--format '%s' is not one of: csv, tsv, json", format);
    if (header)
        cli_error("--header '%s' is not one of: comment, none, sidecar", header);
    return format || header ? -1 : 0;
}

cli_table_format cli_get_table_format(void)
{
    return table_format;
}

int cli_table_asked(void)
{
    return table_asked;
}

int cli_table_reformatted(void)
{
    return table_format.format != CLI_FORMAT_CSV || table_format.header != CLI_HEADER_COMMENT;
}

/* The fields of one CSV line ("" quoting, as escape_csv writes); the line
 * is rewritten in place and fields point into it. */
static int split_csv(char *line, char **fields, int max)
{
    int n = 0;
    char *r = line, *w = line;
    while (n < max) {
        fields[n++] = w;
        if (*r == '"') {
            ++r;
            while (*r && !(*r == '"' && r[1] != '"'))
                *w++ = (*r == '"') ? (r += 2, '"') : *r++;
            if (*r == '"')
                ++r;
        } else {
            while (*r && *r != ',')
                *w++ = *r++;
        }
        const int more = *r == ',';
        *w++ = '\0';
        if (!more)
            break;
        ++r;
    }
    return n;
}

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        const unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            fprintf(f, "\\%c", ch);
        else if (ch < 0x20)
            fprintf(f, "\\u%04x", ch);
        else
            fputc(ch, f);
    }
    fputc('"', f);
}

/* A field as JSON: a number when the whole field is one, null when it is
 * empty (a value that does not exist), else a string. */
static void json_value(FILE *f, const char *s)
{
    char *end;
    if (!*s) {
        fputs("null", f);
        return;
    }
    if (*s && strspn(s, "0123456789+-.eE") == strlen(s) && (strtod(s, &end), *end == '\0')) {
        fputs(s, f);
        return;
    }
    json_string(f, s);
}

static void metadata_array(FILE *f, char **meta, int count)
{
    fputc('[', f);
    for (int i = 0; i < count; ++i) {
        if (i)
            fputs(", ", f);
        json_string(f, meta[i]);
    }
    fputc(']', f);
}

enum { MAX_FIELDS = 64 };

int cli_table_rewrite(char *text, FILE *out, FILE *sidecar)
{
    const cli_table_format tf = table_format;
    size_t lines = 1;
    for (const char *p = text; *p; ++p)
        lines += *p == '\n';
    char **meta = malloc(sizeof *meta * lines);
    if (!meta)
        return -1;
    int meta_count = 0, have_columns = 0, ncol = 0;
    char *columns[MAX_FIELDS];
    char *save = NULL;
    /* pass 1: the metadata lines, wherever they are (the status comes last) */
    char *copy = strdup(text);
    if (!copy) {
        free(meta);
        return -1;
    }
    for (char *line = strtok_r(copy, "\n", &save); line; line = strtok_r(NULL, "\n", &save))
        if (line[0] == '#')
            meta[meta_count++] = line + (line[1] == ' ' ? 2 : 1);
    if (tf.format == CLI_FORMAT_JSON && tf.header == CLI_HEADER_COMMENT) {
        fputs("{\"metadata\": ", out);
        metadata_array(out, meta, meta_count);
        fputs("}\n", out);
    }
    save = NULL;
    for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        if (line[0] == '#') {
            if (tf.header == CLI_HEADER_COMMENT && tf.format != CLI_FORMAT_JSON)
                fprintf(out, "%s\n", line);
            continue;
        }
        if (tf.format == CLI_FORMAT_CSV && have_columns) { /* the row as written */
            fprintf(out, "%s\n", line);
            continue;
        }
        if (tf.format == CLI_FORMAT_CSV) /* the column line: kept as written, split for the sidecar */
            fprintf(out, "%s\n", line);
        char *fields[MAX_FIELDS];
        const int n = split_csv(line, fields, MAX_FIELDS);
        if (!have_columns) {
            have_columns = 1;
            ncol = n;
            memcpy(columns, fields, sizeof(char *) * (size_t)n);
            if (tf.format == CLI_FORMAT_JSON)
                continue;
        }
        if (tf.format == CLI_FORMAT_JSON) {
            fputc('{', out);
            for (int i = 0; i < n && i < ncol; ++i) {
                if (i)
                    fputs(", ", out);
                json_string(out, columns[i]);
                fputs(": ", out);
                json_value(out, fields[i]);
            }
            fputs("}\n", out);
        } else if (tf.format == CLI_FORMAT_TSV) {
            for (int i = 0; i < n; ++i)
                fprintf(out, "%s%s", i ? "\t" : "", fields[i]);
            fputc('\n', out);
        }
    }
    if (sidecar) {
        fputs("{\"metadata\": ", sidecar);
        metadata_array(sidecar, meta, meta_count);
        fputs(", \"columns\": ", sidecar);
        metadata_array(sidecar, columns, have_columns ? ncol : 0);
        fprintf(sidecar, ", \"format\": \"%s\"}\n",
                tf.format == CLI_FORMAT_JSON ? "json" : tf.format == CLI_FORMAT_TSV ? "tsv" : "csv");
    }
    free(copy);
    free(meta);
    return 0;
}

/* The table format every command writes in: --format csv|tsv|json and
 * --header comment|none|sidecar, taken before dispatch (src/cli/main.c). */
#ifndef TT_CLI_OUTPUT_FORMAT_H
#define TT_CLI_OUTPUT_FORMAT_H

#include <stdio.h>

typedef enum { CLI_FORMAT_CSV, CLI_FORMAT_TSV, CLI_FORMAT_JSON } cli_format;
typedef enum { CLI_HEADER_COMMENT, CLI_HEADER_NONE, CLI_HEADER_SIDECAR } cli_header;

typedef struct cli_table_format {
    cli_format format;
    cli_header header;
} cli_table_format;

/* Sets the format; NULL leaves a part as it is.  -1 (said) for a bad name. */
int cli_set_table_format(const char *format, const char *header);
cli_table_format cli_get_table_format(void);

/* 1 when --format or --header was given (even as the default csv): the
 * commands that print a readable block then write their table. */
int cli_table_asked(void);

/* 1 when the tables are to be rewritten (not CSV with comments). */
int cli_table_reformatted(void);

/* Writes the CSV table text (modified in place) to out in the format set;
 * with sidecar non-NULL also the metadata as one JSON object.  -1 on
 * memory exhaustion. */
int cli_table_rewrite(char *text, FILE *out, FILE *sidecar);

#endif

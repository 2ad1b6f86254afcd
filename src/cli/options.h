/* Command-line options as tables: every command lists its options (name,
 * kind, range, help) and one parser reads argv against the command's table
 * and the shared one, in the forms --name value and --name=value.  The
 * usage text is generated from the same tables. */
#ifndef TT_CLI_OPTIONS_H
#define TT_CLI_OPTIONS_H

#include <stdio.h>

#include "terratyre/choice.h"

typedef enum cli_kind {
    CLI_HEADING, /* not an option: a heading in the usage text */
    CLI_FLAG,    /* no value */
    CLI_TEXT,    /* any text (a name, a path) */
    CLI_NUMBER,  /* a number in [lo, hi] */
    CLI_WHOLE,   /* a whole number in [lo, hi] (a count, a seed) */
    CLI_NUMBERS, /* comma-separated numbers in [lo, hi] */
    CLI_CHOICE,  /* one of a choice table's names */
    CLI_CHOICES, /* comma-separated names of a choice table (checked by the command) */
    CLI_SWITCH,  /* on | off */
    CLI_ASSIGN   /* KEY=VALUE for a parameter table */
} cli_kind;

/* Where a CLI_ASSIGN row's keys and defaults come from. */
typedef enum cli_table { CLI_NO_TABLE, CLI_TERRAIN_TABLE, CLI_TYRE_TABLE, CLI_MODEL_TABLE } cli_table;

typedef struct cli_option {
    const char *name;     /* "--load" (or the heading's text) */
    const char *metavar;  /* "W,..."; NULL for a choice: its names */
    cli_kind kind;
    double lo, hi;        /* CLI_NUMBER, CLI_WHOLE, CLI_NUMBERS */
    tt_choice_id choice;  /* CLI_CHOICE */
    cli_table table;      /* CLI_ASSIGN: its keys; or the default of default_key */
    const char *default_key; /* a model setting whose default the help shows */
    const char *help;     /* lines separated by '\n' */
    int id;               /* for the command's handler */
} cli_option;

/* The value of one option as the handler gets it: checked by its kind. */
typedef struct cli_value {
    const char *text;
    double number; /* CLI_NUMBER, CLI_WHOLE */
    int choice;    /* CLI_CHOICE, CLI_SWITCH (1 on, 0 off) */
} cli_value;

/* Takes one option; returns 0, or -1 after saying what is wrong. */
typedef int (*cli_handler)(void *ctx, const cli_option *option, const cli_value *value);

typedef struct cli_option_set {
    const cli_option *rows;
    int count;
    cli_handler take;
    void *ctx;
} cli_option_set;

/* Reads argv against the sets in order (the first that names an option
 * takes it).  positional: where a first non-option argument goes (NULL:
 * none allowed).  Returns 0, 1 for --help (usage printed), -1 (said). */
int cli_read_options(int argc, char **argv, const cli_option_set *sets, int set_count,
                     const char **positional, const char *command, const char *synopsis);

/* The usage: the synopsis text, then every set's rows. */
void cli_print_options(FILE *f, const char *synopsis, const cli_option_set *sets, int set_count);

#endif

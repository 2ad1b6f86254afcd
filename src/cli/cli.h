/* Command-line front end: shared option handling for every subcommand. */
#ifndef TT_CLI_H
#define TT_CLI_H

#include <stdio.h>

#include "terratyre/terratyre.h"
#include "terratyre/terrain_library.h"

#include "messages.h"
#include "options.h"
#include "output_file.h"
#include "values.h"

enum { EXIT_OK = 0, EXIT_MODEL = 1, EXIT_USAGE = 2 };

/* The largest run a command accepts without --allow-large: result rows or
 * load balances of sweep, samples of distribution, RK4 steps or CSV rows
 * of simulate, a fit's load balances (wheel rows); and a fit's closed-form
 * predictions (plate and shear rows, each well under a microsecond). */
#define CLI_MAX_WORK 1000000L
#define CLI_MAX_PREDICTIONS 100000000L

/* Everything the common options set.  Subcommands read what they need. */
typedef struct cli {
    const char *command;
    tt_terrain_library lib;
    tt_terrain_entry *terrains; /* selected, with overrides applied (owned) */
    int terrain_count;
    tt_tyre tyre;
    tt_model models[TT_STAGE_COUNT]; /* one per selected stage */
    const char *model_labels[TT_STAGE_COUNT];
    int model_count;
    const char *output;  /* -o FILE, NULL for stdout */
    int csv;             /* --csv */
    int help;
    int allow_large;     /* --allow-large: no CLI_MAX_WORK bound */
    int lateral;         /* a slip angle is given: the header names the lateral model */
    tt_fitted fitted;    /* --fitted FILE: the record's terrain, tyre and model */
} cli;

/* A command's options and how the common ones resolve. */
typedef struct cli_spec {
    const char *synopsis;     /* the usage text above the option list */
    int multi_terrain;        /* --terrain accepts a list and "all" */
    int multi_stage;          /* --stage accepts a list */
    const cli_option *rows;   /* the command's own options */
    int row_count;
    cli_handler take;
    void *ctx;
} cli_spec;

/* --slip and --skid, the conventions (MODEL.md 4). */
#define CLI_SLIP_HELP                                                                         \
    "slip [-] (default 0): driving 1 - v/(r omega) in [0, 1], braking r omega/v - 1\n"        \
    "in [-1, 0]; speed ratio kappa = v/(r omega) = 1 - i or 1/(1 + i)"
#define CLI_SKID_HELP                                                                         \
    "skid [-] of Wong & Reece's towed wheel, S = v/(r omega) - 1 >= 0 (their\n"               \
    "1 - v/(r omega) = -S): the same as --slip -S/(1+S); kappa = 1 + S; Wong's\n"            \
    "textbook skid 1 - r omega/v is S/(1+S)"

/* The shared options as given, in order (repeatable ones as arrays). */
typedef struct cli_raw {
    const char *terrain, *terrain_file, *stage, *fitted;
    const char **sets, **tyre, **model_sets;
    int set_count, tyre_count, model_set_count;
    /* switches applied to every stage's model, -1 when not given */
    int pressure, exit, theta_m, tread, base_shear, pneumatic, math, braking, lateral_shear, bulldozing, slip_sinkage,
        wall_friction;
    /* --lambda, --nodes, ...: model settings whose row names the key */
    struct cli_setting {
        const cli_option *option;
        const char *text;
    } *settings;
    int setting_count;
    int lambda_given;  /* --lambda implies --exit lambda */
    int theta_r_given; /* --theta-r DEG implies --exit angle */
} cli_raw;

/* What the shared options change instead of the defaults (simulate: the
 * scenario's terrain, tyre and model). */
typedef struct cli_base {
    const tt_terrain_entry *terrain;
    tt_tyre tyre;
    tt_model model;
    const char *stage;
} cli_base;

/* Reads argv after the command (0, 1 for --help, -1 said); then resolves
 * the shared options into c from base (NULL: the defaults).  cli_parse is
 * both with no positional argument, returning EXIT_OK or EXIT_USAGE. */
int cli_read(cli *c, cli_raw *r, int argc, char **argv, const cli_spec *spec, const char **positional);
int cli_resolve(cli *c, const cli_raw *r, const cli_spec *spec, const cli_base *base);
void cli_raw_free(cli_raw *r);
int cli_parse(cli *c, int argc, char **argv, const cli_spec *spec);

/* The usage of a command: its synopsis, its options and the shared ones. */
void cli_print_help(FILE *f, const cli_spec *spec);
void cli_free(cli *c);

/* A command's options (size bytes) and its cli, zeroed on the heap (the
 * larger commands' are too big for the stack); NULL, said, when out of
 * memory.  The caller frees both. */
void *cli_new_command(size_t size, cli **c);

/* Refuses work above CLI_MAX_WORK (unless --allow-large), naming its size. */
int cli_check_work(const cli *c, double work, const char *what);
/* The same against another limit. */
int cli_check_work_limit(const cli *c, double work, long limit, const char *what);

/* The commands; dry_run: parse and check the arguments, compute nothing. */
int cmd_terrains(int argc, char **argv, int dry_run);
int cmd_contact(int argc, char **argv, int dry_run);
int cmd_sinkage(int argc, char **argv, int dry_run);
int cmd_sweep(int argc, char **argv, int dry_run);
int cmd_distribution(int argc, char **argv, int dry_run);
int cmd_simulate(int argc, char **argv, int dry_run);
int cmd_check(int argc, char **argv, int dry_run);
int cmd_fit(int argc, char **argv, int dry_run);
int cmd_gradeability(int argc, char **argv, int dry_run);
int cmd_multipass(int argc, char **argv, int dry_run);
/* Runs "terratyre argv[0] ..." (argv[0] is the command name). */
int cli_dispatch(int argc, char **argv, int dry_run);


/* The result table shared by contact, sinkage and sweep. */
typedef struct cli_row {
    const char *terrain, *stage, *status;
    double load, slip, z0;
    const tt_contact *contact;
    int evaluations;
    double max_load;
    const double *extra; /* more columns after the shared ones (--slope, --uncertainty) */
    int extra_count;
    const char *extra_names; /* ",name,..." of the extra columns (contact, sinkage) */
} cli_row;

/* --slope DEG of sinkage and sweep: the load is the weight, the soil
 * carries W cos(alpha), the wheel pulls W sin(alpha) up the slope. */
#define CLI_SLOPE_COLUMNS ",slope_deg,normal_load_N,grade_resistance_N,net_pull_N"
#define CLI_SLOPE_VALUES 4
#define CLI_SLOPE_HELP                                                                        \
    "ground slope [deg], uphill positive: the load is the weight, the soil carries\n"       \
    "its normal part W cos(alpha) and the net pull is DP - W sin(alpha) (columns\n"         \
    "slope_deg, normal_load_N, grade_resistance_N, net_pull_N)"
/* --slip-angle DEG of contact, sinkage, sweep and distribution: the slip
 * angle beta (ISO 8855, terratyre/contact.h) and the lateral columns. */
#define CLI_LATERAL_COLUMNS ",slip_angle_deg,Fy_N,Mz_Nm,bulldozing_N"
#define CLI_LATERAL_VALUES 4
#define CLI_SLIP_ANGLE_HELP                                                                   \
    "slip angle beta [deg] (ISO 8855: from the wheel's heading to its velocity, > 0 when\n" \
    "it moves to the left); adds the columns slip_angle_deg, Fy_N (lateral force, left\n"  \
    "positive), Mz_Nm (aligning moment) and bulldozing_N (the side wall's part of Fy)"
#define CLI_SLIP_ANGLE_MAX TT_SLIP_ANGLE_MAX_DEG
/* The lateral columns of a contact at slip angle beta [deg]. */
void cli_lateral_values(double beta_deg, const tt_contact *contact, double *values);


/* The four slope columns of a row at weight [N], slope [deg] and drawbar pull [N]. */
void cli_slope_values(double weight, double slope_deg, double pull, double *values);

/* The shared columns; extra: ",name,..." of the rows' extra columns, or NULL. */
void cli_write_columns(FILE *f, const char *extra);
void cli_write_row(FILE *f, const cli_row *row, double radius);
/* One result to -o or stdout, as CSV (--csv) or a readable block; returns
 * the exit status for st. */
int cli_emit_result(const cli *c, const cli_row *row, const char *what, tt_status st);

/* "ok", "immobilised" or "not-converged". */
const char *cli_status_word(tt_status st);

/* Human-readable block of one result. */
void cli_print_result(FILE *f, const cli_row *row, double radius);
#endif

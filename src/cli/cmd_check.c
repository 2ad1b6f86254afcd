/* terratyre check FILE: validates a terrain or scenario file and prints
 * what it understood (every value in SI with its provenance). */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "run_header.h"
#include "values.h"
#include "terratyre/config_file.h"
#include "terratyre/scenario.h"

static const char synopsis[] =
    "usage: terratyre check FILE...\n"
    "\n"
    "Reads each terrain file (one with [[terrain]] records) or scenario file and prints\n"
    "what it understood: every terrain with its law, values in SI and their provenance,\n"
    "or the scenario's terrain, tyre, model, vehicle, torque and run.  An error names\n"
    "file:line:column.  Exit status 0 when every file is valid, 2 otherwise.\n";

/* 1 if the file has [[terrain]] records (a terrain file), 0 if not, -1 on a parse error. */
static int is_terrain_file(const char *path, tt_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err->message, sizeof err->message, "cannot read %s", path);
        return -1;
    }
    char *text = NULL;
    size_t size = 0;
    FILE *m = open_memstream(&text, &size);
    char chunk[4096];
    size_t n;
    while (m && (n = fread(chunk, 1, sizeof chunk, f)) > 0)
        fwrite(chunk, 1, n, m);
    fclose(f);
    if (!m || fclose(m) != 0) {
        free(text);
        snprintf(err->message, sizeof err->message, "out of memory reading %s", path);
        return -1;
    }
    tt_config config;
    const tt_status st = tt_config_parse(text, path, &config, err);
    free(text);
    if (st != TT_OK)
        return -1;
    int terrain = 0;
    for (size_t i = 0; i < config.count; ++i)
        terrain |= config.tables[i].is_array && strcmp(config.tables[i].name, "terrain") == 0;
    tt_config_free(&config);
    return terrain;
}

static int check_one(const char *path)
{
    tt_error err;
    const int kind = is_terrain_file(path, &err);
    if (kind < 0) {
        cli_error("%s", err.message);
        return EXIT_USAGE;
    }
    if (kind) {
        tt_terrain_library lib;
        if (tt_terrain_library_load(path, &lib, &err) != TT_OK) {
            cli_error("%s", err.message);
            return EXIT_USAGE;
        }
        printf("%s: a terrain file, %zu terrains, valid\n", path, lib.count);
        for (size_t i = 0; i < lib.count; ++i) {
            cli_write_terrain(stdout, &lib.entries[i]);
            cli_warn_angle_units(&lib.entries[i]);
        }
        tt_terrain_library_free(&lib);
        return EXIT_OK;
    }
    tt_scenario sc;
    tt_status st = tt_scenario_load(path, &sc, &err);
    if (st == TT_OK)
        st = tt_scenario_validate(&sc, &err);
    if (st != TT_OK) {
        tt_scenario_free(&sc);
        cli_error("%s", err.message);
        return EXIT_USAGE;
    }
    printf("%s: a scenario file, valid\n", path);
    cli_warn_angle_units(&sc.terrain);
    cli_write_scenario(stdout, &sc);
    tt_scenario_free(&sc);
    return EXIT_OK;
}

int cmd_check(int argc, char **argv, int dry_run)
{
    if (argc >= 1 && (strcmp(argv[0], "--help") == 0 || strcmp(argv[0], "-h") == 0)) {
        fputs(synopsis, stdout);
        return EXIT_OK;
    }
    if (argc < 1) {
        cli_error("check needs a FILE; see --help");
        return EXIT_USAGE;
    }
    int rc = EXIT_OK;
    for (int i = 0; i < argc && !dry_run; ++i)
        if (check_one(argv[i]) != EXIT_OK)
            rc = EXIT_USAGE;
    return rc;
}

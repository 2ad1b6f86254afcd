/* The files a scenario names (a torque series, a ground profile), found
 * relative to the scenario's folder. */
#include "referenced_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *tt_scenario_file_path(const tt_config *config, const tt_config_entry *file, const char *base_dir,
                            tt_error *err)
{
    if (file->type != TT_VALUE_STRING || !file->text[0]) {
        tt_config_error_at(err, config, file->line, file->column, "file must be a \"path\"");
        return NULL;
    }
    if (!base_dir) {
        tt_config_error_at(err, config, file->line, file->column,
                           "file = \"%s\": a scenario given as text cannot name files", file->text);
        return NULL;
    }
    /* relative to the scenario file's folder (given with or without its
     * closing '/': "examples" and "examples/" name the same folder) */
    const int relative = file->text[0] != '/';
    const size_t dir = relative ? strlen(base_dir) : 0;
    const char *sep = dir && base_dir[dir - 1] != '/' ? "/" : "";
    const size_t need = dir + strlen(sep) + strlen(file->text) + 1;
    char *path = malloc(need);
    if (!path) {
        tt_config_error_at(err, config, file->line, file->column, "out of memory");
        return NULL;
    }
    snprintf(path, need, "%s%s%s", relative ? base_dir : "", relative ? sep : "", file->text);
    return path;
}

/* Internal: the files a scenario names (referenced_file.c). */
#ifndef TT_IO_REFERENCED_FILE_H
#define TT_IO_REFERENCED_FILE_H

#include "terratyre/config_file.h"

/* A file = "..." entry's path, relative to base_dir (referenced_file.c):
 * malloc'd, or NULL with the reason (not a path, a scenario given as text,
 * out of memory) at file:line. */
char *tt_scenario_file_path(const tt_config *config, const tt_config_entry *file, const char *base_dir,
                            tt_error *err);

#endif

/* The files a command reads, by device and inode.  The command line's one
 * table of them: a command runs once per process (the fuzzer's and the
 * choice tests' dry runs clear it between commands). */
#include "read_files.h"

#include <stdio.h>
#include <sys/stat.h>

#define MAX_INPUTS 64

static struct {
    dev_t dev;
    ino_t ino;
    char what[96];
} inputs[MAX_INPUTS];
static int input_count;

void cli_inputs_clear(void)
{
    input_count = 0;
}

void cli_note_input(const char *path, const char *what)
{
    struct stat st;
    if (!path || !path[0] || stat(path, &st) != 0 || input_count == MAX_INPUTS)
        return;
    inputs[input_count].dev = st.st_dev;
    inputs[input_count].ino = st.st_ino;
    snprintf(inputs[input_count].what, sizeof inputs[input_count].what, "%s", what);
    ++input_count;
}

const char *cli_input_at(const char *path)
{
    struct stat st;
    if (!path || stat(path, &st) != 0)
        return NULL;
    for (int i = 0; i < input_count; ++i)
        if (inputs[i].dev == st.st_dev && inputs[i].ino == st.st_ino)
            return inputs[i].what;
    return NULL;
}

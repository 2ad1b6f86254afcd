/* Fuzz target: the command line.  The input is up to 64 NUL-separated
 * arguments after a command chosen by the first byte; every command parses
 * and checks them in dry-run mode (nothing is computed or written).  An
 * argument naming an existing device or FIFO is skipped: reading one is the
 * user's choice (it may block), not a defect. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

static int names_special_file(const char *arg)
{
    const char *eq = strchr(arg, '=');
    const char *candidates[2] = {arg, eq ? eq + 1 : NULL};
    for (int i = 0; i < 2; ++i) {
        struct stat st;
        if (candidates[i] && candidates[i][0] && stat(candidates[i], &st) == 0 &&
            !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
            return 1;
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    static const char *const commands[] = {"terrains", "contact", "sinkage", "sweep",
                                           "distribution", "simulate", "unknown"};
    if (size < 1)
        return 0;
    char *text = malloc(size);
    if (!text)
        return 0;
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    char *argv[66];
    int argc = 0;
    argv[argc++] = (char *)commands[data[0] % 7];
    for (char *p = text; argc < 65 && p < text + size - 1; p += strlen(p) + 1)
        argv[argc++] = p;
    argv[argc] = NULL;
    int special = 0;
    for (int i = 1; i < argc; ++i)
        special |= names_special_file(argv[i]);
    if (!special) {
        const int rc = cli_dispatch(argc, argv, 1);
        if (rc != EXIT_OK && rc != EXIT_MODEL && rc != EXIT_USAGE)
            abort();
    }
    free(text);
    return 0;
}

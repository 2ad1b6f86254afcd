/* What the command line says on stderr: errors, progress, --quiet. */
#include "messages.h"

#include <stdarg.h>
#include <unistd.h>

void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("terratyre: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* --quiet: the command line's one setting outside the option tables (it is
 * taken before dispatch, so every command has it). */
static int quiet_flag;

void cli_set_quiet(int quiet)
{
    quiet_flag = quiet;
}

int cli_quiet(void)
{
    return quiet_flag;
}

void cli_progress(const char *label, long done, long total)
{
    if (quiet_flag || !isatty(STDERR_FILENO))
        return;
    fprintf(stderr, "\r%s %ld/%ld", label, done, total);
    if (done == total)
        fputc('\n', stderr);
    fflush(stderr);
}

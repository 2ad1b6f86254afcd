/* What the command line says on stderr: errors, progress, --quiet. */
#include "messages.h"

#include <stdarg.h>
#include <stdlib.h>
#include <unistd.h>

void cli_write_escaped(FILE *f, const char *s)
{
    for (const unsigned char *p = (const unsigned char *)s; *p; ++p)
        if (*p < 0x20 || *p == 0x7f)
            fprintf(f, "\\x%02x", *p);
        else
            fputc(*p, f);
}

/* Messages quote what the user gave (a file's field, a name, an option):
 * a control character in it is shown as \xNN, never sent to the terminal. */
void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char small[1024];
    const int need = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    char *text = small;
    if (need >= (int)sizeof small && (text = malloc((size_t)need + 1)) != NULL) {
        va_start(ap, fmt);
        vsnprintf(text, (size_t)need + 1, fmt, ap);
        va_end(ap);
    }
    fputs("terratyre: ", stderr);
    cli_write_escaped(stderr, text ? text : small);
    fputc('\n', stderr);
    if (text != small)
        free(text);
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

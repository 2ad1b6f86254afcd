/* What the command line says on stderr (messages.c). */
#ifndef TT_CLI_MESSAGES_H
#define TT_CLI_MESSAGES_H

#include <stdio.h>

/* "terratyre: " + message on stderr. */
void cli_error(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

/* s with every control character (and DEL) shown as \xNN. */
void cli_write_escaped(FILE *f, const char *s);

/* Progress on stderr only when it is a terminal. */
void cli_progress(const char *label, long done, long total);

/* --quiet: no progress and no run summary on stderr (errors and warnings stay). */
void cli_set_quiet(int quiet);
int cli_quiet(void);

#endif

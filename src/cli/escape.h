/* Every string that terratyre did not write itself (terrain names, sources,
 * paths) reaches a generated file through one of these escapers, one per
 * target.  Nothing else may print such a string into those files. */
#ifndef TT_CLI_ESCAPE_H
#define TT_CLI_ESCAPE_H

#include <stdio.h>

/* A CSV field, RFC 4180: always quoted, quotes doubled. */
void escape_csv(FILE *f, const char *s);

/* A gnuplot single-quoted string literal: quotes doubled.  gnuplot expands
 * `backquotes` and @macros inside double quotes but never inside single
 * quotes, so single quotes are the only form names may use.  Control
 * characters (a newline would end the command) are written as '?'. */
void escape_gnuplot(FILE *f, const char *s);

/* Text inside a '#' comment line (CSV header, script comment): control
 * characters, which would start a new uncommented line, become '?'. */
void escape_comment(FILE *f, const char *s);

/* A basic TOML string of the terrain files: quoted, \" and \\ escaped,
 * control characters (which the files refuse) written as '?'. */
void escape_toml(FILE *f, const char *s);

/* 1 if s holds a control character (refused in output paths). */
int has_control_character(const char *s);

#endif

/* The files a command reads, so that no output of it is written onto one
 * of them (read_files.c).  Compared by device and inode: another name, a
 * link or a relative path of the same file is the same file. */
#ifndef TT_CLI_READ_FILES_H
#define TT_CLI_READ_FILES_H

/* Forgets the files of the command before (the dispatcher calls it). */
void cli_inputs_clear(void);

/* Notes that the command reads path, described by what ("--data file"). */
void cli_note_input(const char *path, const char *what);

/* The description of the input that path names, or NULL. */
const char *cli_input_at(const char *path);

#endif

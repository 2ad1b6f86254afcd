/* Independent jobs on several threads, their outputs written in job order:
 * the bytes are the same for any thread count. */
#ifndef TT_CLI_PARALLEL_H
#define TT_CLI_PARALLEL_H

#include <stddef.h>
#include <stdio.h>

/* One job: writes its rows to out; returns 0, or -1 with a message in msg. */
typedef int (*cli_job_fn)(void *ctx, int job, FILE *out, char *msg, size_t size);

/* The processors online (at least 1). */
int cli_cores(void);

/* Runs jobs 0 .. count-1 on up to threads threads and writes each job's
 * output to dest in job order, with progress (rows_per_job per job) under
 * label.  A failing job's message is printed and nothing after it is
 * written, as a single thread would stop there.  Returns 0 or -1. */
int cli_run_ordered(int threads, int count, cli_job_fn fn, void *ctx, FILE *dest, const char *label,
                    long rows_per_job);

#endif

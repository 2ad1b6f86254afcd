/* The ordered job runner: workers take jobs in increasing order, each into
 * its own memory stream; the calling thread writes the streams in order as
 * they complete.  Workers stay at most a window of jobs ahead of the
 * writer, so memory holds a few jobs' rows, not the whole output. */
#include "parallel.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

enum { PENDING, DONE };

typedef struct slot {
    char *buf;
    size_t len;
    int state, failed;
    char msg[1024];
} slot;

typedef struct pool {
    pthread_mutex_t lock;
    pthread_cond_t changed;
    int next_job, next_write, count, window, stop;
    slot *slots;
    cli_job_fn fn;
    void *ctx;
} pool;

int cli_cores(void)
{
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

static void run_job(pool *p, int j)
{
    slot *s = &p->slots[j];
    char *buf = NULL;
    size_t len = 0;
    int failed = 1;
    char msg[sizeof s->msg] = "out of memory for a job's rows";
    FILE *out = open_memstream(&buf, &len);
    if (out) {
        failed = p->fn(p->ctx, j, out, msg, sizeof msg) != 0;
        failed |= fclose(out) != 0;
    }
    pthread_mutex_lock(&p->lock);
    s->buf = buf;
    s->len = len;
    s->failed = failed;
    memcpy(s->msg, msg, sizeof msg);
    s->state = DONE;
    p->stop |= failed;
    pthread_cond_broadcast(&p->changed);
    pthread_mutex_unlock(&p->lock);
}

static void *worker(void *arg)
{
    pool *p = arg;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!p->stop && p->next_job < p->count && p->next_job >= p->next_write + p->window)
            pthread_cond_wait(&p->changed, &p->lock);
        if (p->stop || p->next_job >= p->count)
            break;
        const int j = p->next_job++;
        pthread_mutex_unlock(&p->lock);
        run_job(p, j);
        pthread_mutex_lock(&p->lock);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

/* The calling thread's part: each job's rows in order; -1 at a failure. */
static int write_in_order(pool *p, FILE *dest, const char *label, long rows_per_job)
{
    int rc = 0;
    for (int w = 0; w < p->count && rc == 0; ++w) {
        pthread_mutex_lock(&p->lock);
        while (p->slots[w].state != DONE)
            pthread_cond_wait(&p->changed, &p->lock);
        pthread_mutex_unlock(&p->lock);
        slot *s = &p->slots[w];
        if (s->failed) {
            cli_error("%s", s->msg);
            rc = -1;
        } else if (fwrite(s->buf, 1, s->len, dest) != s->len) {
            cli_error("cannot write the output");
            rc = -1;
        }
        free(s->buf);
        s->buf = NULL;
        pthread_mutex_lock(&p->lock);
        p->next_write = w + 1;
        p->stop |= rc != 0;
        pthread_cond_broadcast(&p->changed);
        pthread_mutex_unlock(&p->lock);
        if (rc == 0)
            cli_progress(label, (w + 1) * rows_per_job, p->count * rows_per_job);
    }
    return rc;
}

int cli_run_ordered(int threads, int count, cli_job_fn fn, void *ctx, FILE *dest, const char *label,
                    long rows_per_job)
{
    if (count <= 0)
        return 0;
    if (threads > count)
        threads = count;
    pool p = {.next_job = 0, .next_write = 0, .count = count, .window = 4 * threads, .stop = 0,
              .fn = fn, .ctx = ctx};
    p.slots = calloc((size_t)count, sizeof *p.slots);
    pthread_t *ids = calloc((size_t)threads, sizeof *ids);
    if (!p.slots || !ids) {
        free(p.slots);
        free(ids);
        cli_error("out of memory for %d jobs", count);
        return -1;
    }
    pthread_mutex_init(&p.lock, NULL);
    pthread_cond_init(&p.changed, NULL);
    int started = 0;
    while (started < threads && pthread_create(&ids[started], NULL, worker, &p) == 0)
        ++started;
    int rc;
    if (started == 0) {
        cli_error("cannot start a worker thread");
        rc = -1;
    } else {
        rc = write_in_order(&p, dest, label, rows_per_job);
    }
    pthread_mutex_lock(&p.lock);
    p.stop = 1;
    pthread_cond_broadcast(&p.changed);
    pthread_mutex_unlock(&p.lock);
    for (int i = 0; i < started; ++i)
        pthread_join(ids[i], NULL);
    for (int j = 0; j < count; ++j)
        free(p.slots[j].buf);
    pthread_cond_destroy(&p.changed);
    pthread_mutex_destroy(&p.lock);
    free(p.slots);
    free(ids);
    return rc;
}

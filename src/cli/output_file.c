#include "output_file.h"
#include "output_format.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "messages.h"
#include "escape.h"
#include "read_files.h"

/* The temporaries to remove when a signal ends the run.  The CLI holds at
 * most a few outputs at once; the handler only reads this table. */
#define MAX_TEMPORARIES 8
static char *volatile temporaries[MAX_TEMPORARIES];

static void remove_temporaries(int sig)
{
    for (int i = 0; i < MAX_TEMPORARIES; ++i)
        if (temporaries[i])
            unlink(temporaries[i]);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_handlers(void)
{
    static const int signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ};
    for (size_t i = 0; i < sizeof signals / sizeof signals[0]; ++i) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = remove_temporaries;
        sigemptyset(&sa.sa_mask);
        struct sigaction old;
        if (sigaction(signals[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
            continue; /* keep what the caller chose to ignore (nohup) */
        sigaction(signals[i], &sa, NULL);
    }
}

static int remember(char *path)
{
    for (int i = 0; i < MAX_TEMPORARIES; ++i)
        if (!temporaries[i]) {
            install_handlers();
            temporaries[i] = path;
            return 0;
        }
    return -1;
}

static void forget(const char *path)
{
    for (int i = 0; i < MAX_TEMPORARIES; ++i)
        if (temporaries[i] == path)
            temporaries[i] = NULL;
}

static char *join_temporary(const char *target)
{
    const char *slash = strrchr(target, '/');
    const size_t dir = slash ? (size_t)(slash - target) + 1 : 0;
    const char *base = target + dir;
    const size_t size = dir + strlen(base) + 32;
    char *p = malloc(size);
    if (p)
        snprintf(p, size, "%.*s.%s.partial-XXXXXX", (int)dir, target, base);
    return p;
}

static int open_stream(cli_output *o, const char *path)
{
    const int fd = open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0 || !(o->f = fdopen(fd, "w"))) {
        cli_error("cannot write %s: %s", path, strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    return 0;
}

int cli_output_open(cli_output *o, const char *path)
{
    memset(o, 0, sizeof *o);
    o->shown = path;
    if (!path || strcmp(path, "-") == 0) {
        o->f = stdout;
        return 0;
    }
    if (!path[0] || has_control_character(path)) {
        cli_error("output path '%s' is empty or holds a control character", path);
        return -1;
    }
    struct stat st, lst;
    const int exists = stat(path, &st) == 0;
    if (!exists && lstat(path, &lst) == 0) {
        cli_error("cannot write %s: it is a symbolic link to nothing", path);
        return -1;
    }
    if (exists && S_ISDIR(st.st_mode)) {
        cli_error("cannot write %s: it is a directory", path);
        return -1;
    }
    const char *input = exists ? cli_input_at(path) : NULL;
    if (input) {
        cli_error("cannot write %s: it is the %s this command reads; give the output another name", path, input);
        return -1;
    }
    if (exists && !S_ISREG(st.st_mode))
        return open_stream(o, path); /* a device, FIFO or socket: never replaced */
    /* write through a link to its regular file, keeping the link */
    o->final_path = exists ? realpath(path, NULL) : strdup(path);
    o->temp_path = o->final_path ? join_temporary(o->final_path) : NULL;
    if (!o->temp_path) {
        cli_error("cannot write %s: %s", path, strerror(errno ? errno : ENOMEM));
        free(o->final_path);
        o->final_path = NULL;
        return -1;
    }
    const int fd = mkstemp(o->temp_path);
    if (fd < 0) {
        cli_error("cannot write %s: cannot create a temporary beside it: %s", path, strerror(errno));
        free(o->final_path);
        free(o->temp_path);
        o->final_path = o->temp_path = NULL;
        return -1;
    }
    if (exists) {
        if (fchown(fd, st.st_uid, st.st_gid) != 0) {
            /* not root: the file becomes ours, as any editor's save would */
        }
        fchmod(fd, st.st_mode & 07777);
    } else {
        const mode_t mask = umask(0);
        umask(mask);
        fchmod(fd, 0666 & ~mask);
    }
    if (remember(o->temp_path) != 0 || !(o->f = fdopen(fd, "w"))) {
        cli_error("cannot write %s: too many outputs at once", path);
        close(fd);
        unlink(o->temp_path);
        forget(o->temp_path);
        free(o->final_path);
        free(o->temp_path);
        o->final_path = o->temp_path = NULL;
        return -1;
    }
    return 0;
}

int cli_output_open_table(cli_output *o, const char *path)
{
    const int sidecar = cli_get_table_format().header == CLI_HEADER_SIDECAR;
    if (sidecar && (!path || strcmp(path, "-") == 0)) {
        cli_error("--header sidecar writes FILE.json beside the output: give -o FILE");
        return -1;
    }
    if (cli_output_open(o, path) != 0)
        return -1;
    if (sidecar && !o->temp_path) {
        cli_error("--header sidecar needs -o to name a regular file, not %s", path);
        cli_output_close(o, 0);
        return -1;
    }
    if (!cli_table_reformatted())
        return 0;
    o->target = o->f;
    o->f = open_memstream(&o->table, &o->table_size);
    if (!o->f) {
        cli_error("out of memory for the table");
        o->f = o->target;
        o->target = NULL;
        cli_output_close(o, 0);
        return -1;
    }
    return 0;
}

/* The table rewritten into its output, and the sidecar beside it (each
 * complete or not at all). */
static int finish_table(cli_output *o, int success)
{
    const int failed = fclose(o->f) != 0;
    o->f = o->target;
    o->target = NULL;
    int ok = success && !failed && o->table;
    cli_output side = {0};
    char *side_path = NULL;
    if (ok && cli_get_table_format().header == CLI_HEADER_SIDECAR) {
        const size_t n = strlen(o->shown) + 6;
        side_path = malloc(n);
        ok = side_path && (snprintf(side_path, n, "%s.json", o->shown), cli_output_open(&side, side_path) == 0);
    }
    if (ok && cli_table_rewrite(o->table, o->f, side.f) != 0) {
        cli_error("out of memory rewriting the table");
        ok = 0;
    }
    if (side.f)
        ok = cli_output_close(&side, ok) == 0 && ok;
    free(side_path);
    free(o->table);
    o->table = NULL;
    return ok;
}

int cli_output_close(cli_output *o, int success)
{
    if (!o->f)
        return -1;
    if (o->target)
        success = finish_table(o, success);
    if (o->f == stdout) {
        o->f = NULL;
        if (fflush(stdout) != 0 || ferror(stdout)) {
            cli_error("writing to standard output failed: %s", strerror(errno));
            return -1;
        }
        return 0;
    }
    const int failed = (fflush(o->f) != 0) | ferror(o->f) | (fclose(o->f) != 0);
    const int saved = errno;
    o->f = NULL;
    int rc = 0;
    if (!o->temp_path) { /* streamed */
        if (failed) {
            cli_error("writing %s failed: %s", o->shown, strerror(saved));
            rc = -1;
        }
        return success && !failed ? rc : -1;
    }
    if (!success || failed) {
        unlink(o->temp_path);
        if (failed)
            cli_error("writing %s failed (%s); nothing was written", o->shown, strerror(saved));
        rc = -1;
    } else if (rename(o->temp_path, o->final_path) != 0) {
        cli_error("cannot create %s: %s", o->shown, strerror(errno));
        unlink(o->temp_path);
        rc = -1;
    }
    forget(o->temp_path);
    free(o->temp_path);
    free(o->final_path);
    o->temp_path = o->final_path = NULL;
    return rc;
}

/* realpath of the directory part + the last component (which may not exist). */
char *cli_absolute_path(const char *path)
{
    const char *slash = strrchr(path, '/');
    char *dir = slash ? strndup(path, (size_t)(slash - path) + 1) : strdup(".");
    char *real = dir ? realpath(dir, NULL) : NULL;
    const char *base = slash ? slash + 1 : path;
    const size_t size = (real ? strlen(real) : 0) + strlen(base) + 2;
    char *out = real ? malloc(size) : NULL;
    if (out)
        snprintf(out, size, "%s/%s", real, base);
    free(dir);
    free(real);
    return out;
}

int cli_same_file(const char *a, const char *b)
{
    if (!a || !b)
        return 0;
    if (strcmp(a, b) == 0)
        return 1;
    struct stat sa, sb;
    if (stat(a, &sa) == 0 && stat(b, &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    char *ca = cli_absolute_path(a), *cb = cli_absolute_path(b);
    const int same = ca && cb && strcmp(ca, cb) == 0;
    free(ca);
    free(cb);
    return same;
}

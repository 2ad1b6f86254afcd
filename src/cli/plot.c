#include "plot.h"

#include "escape.h"
#include "output_format.h"
#include "read_files.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const char *extension(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    return dot && (!slash || dot > slash) ? dot : "";
}

static int fits(const char *what, int n, size_t size)
{
    if (n < 0 || (size_t)n >= size) {
        cli_error("%s path is longer than %zu characters", what, size - 1);
        return 0;
    }
    return 1;
}

/* The figure's printed size [in] and text size [pt]; the CLI's one setting for figures. */
static struct figure_size {
    double width, height, font;
    int legacy; /* screen: the 0.1.0 terminals exactly */
} figure = {15.0, 10.0, 11.0, 1};

int plot_set_figure_size(const char *text)
{
    static const struct {
        const char *name;
        struct figure_size size;
    } presets[] = {{"screen", {15.0, 10.0, 11.0, 1}}, {"paper", {7.0, 4.5, 8.0, 0}}, {"slide", {13.33, 7.5, 18.0, 0}}};
    for (size_t i = 0; i < sizeof presets / sizeof presets[0]; ++i)
        if (strcmp(text, presets[i].name) == 0) {
            figure = presets[i].size;
            return 0;
        }
    double w, h;
    char tail;
    if (sscanf(text, "%lfx%lf%c", &w, &h, &tail) == 2 && w >= 1.0 && w <= 40.0 && h >= 1.0 && h <= 40.0) {
        figure = (struct figure_size){w, h, 9.0, 0};
        return 0;
    }
    cli_error("--figure-size '%s' is not paper, slide, screen or WxH in inches (each in [1, 40])", text);
    return -1;
}

double plot_text_scale_x(void)
{
    return figure.legacy ? 1.0 : (figure.font / figure.width) / (11.0 / 15.0);
}

double plot_text_scale_y(void)
{
    return figure.legacy ? 1.0 : (figure.font / figure.height) / (11.0 / 10.0);
}

/* The terminal line for a figure size: PNG at 150 pixels per inch, SVG at
 * 72, PDF in inches; text in points at the printed size. */
static int terminal_for(plot_request *req, const char *ext, int stacked_panels)
{
    struct figure_size tall = figure;
    tall.height = fmax(tall.height, 1.6 * stacked_panels);
    const struct figure_size *z = &tall;
    int n = -1;
    if (z->legacy) {
        const char *t = strcmp(ext, ".png") == 0   ? "pngcairo size 1500,1000 enhanced font 'Sans,11'"
                        : strcmp(ext, ".svg") == 0 ? "svg size 1500,1000 dynamic enhanced font 'Sans,11'"
                        : strcmp(ext, ".pdf") == 0 ? "pdfcairo size 15in,10in enhanced font 'Sans,11'"
                                                   : NULL;
        if (t)
            n = snprintf(req->terminal, sizeof req->terminal, "%s", t);
        req->font_scale = 1.0;
    } else if (strcmp(ext, ".png") == 0) { /* cairo's font points are pixels at 72 per inch */
        n = snprintf(req->terminal, sizeof req->terminal, "pngcairo size %d,%d enhanced font 'Sans,%.3g'",
                     (int)(z->width * 150), (int)(z->height * 150), z->font * 150 / 72);
        req->font_scale = z->font * 150 / 72 / 11.0;
    } else if (strcmp(ext, ".svg") == 0) {
        n = snprintf(req->terminal, sizeof req->terminal, "svg size %d,%d dynamic enhanced font 'Sans,%.3g'",
                     (int)(z->width * 72), (int)(z->height * 72), z->font);
        req->font_scale = z->font / 11.0;
    } else if (strcmp(ext, ".pdf") == 0) {
        n = snprintf(req->terminal, sizeof req->terminal, "pdfcairo size %.4gin,%.4gin enhanced font 'Sans,%.3g'",
                     z->width, z->height, z->font);
        req->font_scale = z->font / 11.0;
    }
    return n > 0 && (size_t)n < sizeof req->terminal ? 0 : -1;
}

int plot_prepare(plot_request *req, const char *plot_path, const char *csv_output, int stacked_panels)
{
    memset(req, 0, sizeof *req);
    if (cli_table_reformatted()) {
        cli_error("--plot reads back the CSV with its '#' header: leave out --format and --header");
        return -1;
    }
    const char *ext = extension(plot_path);
    if (terminal_for(req, ext, stacked_panels) != 0) {
        cli_error("--plot %s: the file name must end in .png, .svg or .pdf", plot_path);
        return -1;
    }
    if (has_control_character(plot_path)) {
        cli_error("--plot path '%s' holds a control character", plot_path);
        return -1;
    }
    const int stem = (int)(strlen(plot_path) - strlen(ext));
    req->plot_path = plot_path;
    if (!fits("--plot", snprintf(req->script_path, sizeof req->script_path, "%.*s.gp", stem, plot_path),
              sizeof req->script_path))
        return -1;
    const int n = csv_output && strcmp(csv_output, "-") != 0
                      ? snprintf(req->csv_path, sizeof req->csv_path, "%s", csv_output)
                      : snprintf(req->csv_path, sizeof req->csv_path, "%.*s.csv", stem, plot_path);
    if (!fits("the data", n, sizeof req->csv_path))
        return -1;
    if (has_control_character(req->csv_path)) {
        cli_error("output path '%s' holds a control character", req->csv_path);
        return -1;
    }
    const char *const paths[3] = {req->plot_path, req->csv_path, req->script_path};
    for (int i = 0; i < 3; ++i) {
        const char *input = cli_input_at(paths[i]);
        if (input) {
            cli_error("--plot %s: %s is the %s this command reads; give the figure another name", plot_path,
                      paths[i], input);
            return -1;
        }
    }
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (cli_same_file(paths[i], paths[j])) {
                cli_error("--plot %s: the figure, its data (%s) and its script (%s) must be three "
                          "different files", plot_path, req->csv_path, req->script_path);
                return -1;
            }
    return 0;
}

int plot_check_name(const char *terrain)
{
    if (!strchr(terrain, '"'))
        return 0;
    cli_error("--plot: terrain \"%s\" has a double quote in its name, which gnuplot cannot read "
              "back from the CSV; rename it, or leave out --plot (the CSV itself is fine)", terrain);
    return -1;
}

FILE *plot_begin(plot_request *req, const char *made_by)
{
    if (cli_output_open(&req->script, req->script_path) != 0)
        return NULL;
    FILE *f = req->script.f;
    fprintf(f, "# gnuplot script written by terratyre %s (%s).\n"
               "# Edit freely and render again with: gnuplot ",
            TERRATYRE_VERSION, made_by);
    escape_comment(f, req->script_path);
    /* absolute paths: the script renders from any folder */
    char *plot_abs = cli_absolute_path(req->plot_path), *csv_abs = cli_absolute_path(req->csv_path);
    /* tt_output: where terratyre has gnuplot draw it (a temporary beside
     * the figure, renamed into place when gnuplot succeeds) */
    fprintf(f, "\nset terminal %s\nset output (exists('tt_output') ? tt_output : ", req->terminal);
    escape_gnuplot(f, plot_abs ? plot_abs : req->plot_path);
    fputc(')', f);
    fprintf(f, "\nset datafile separator ','\nset datafile columnheaders\ndata = ");
    escape_gnuplot(f, csv_abs ? csv_abs : req->csv_path);
    free(plot_abs);
    free(csv_abs);
    fprintf(f, "\nfs = %.4g  # the figure's text size against the 11 pt of the 15 x 10 in screen size\n",
            req->font_scale);
    for (int pt = 9; pt <= 14; ++pt) /* the fonts the figures use, F9 .. F14 */
        fprintf(f, "F%d = sprintf('Sans,%%g', %d * fs)\n", pt, pt);
    fprintf(f, "set grid lc rgb '#dddddd'\nset border lw 1.2\n");
    /* Okabe & Ito's colour-blind-safe palette (yellow, faint on white, left
     * out); the overlays add a dash pattern or a marker per series, so they
     * read in grey too */
    static const char *const colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                          "#E69F00", "#56B4E9", "#000000", "#999999"};
    for (int i = 0; i < 8; ++i)
        fprintf(f, "set linetype %d lc rgb '%s' lw 1\n", i + 1, colours[i]);
    return f;
}

/* one subtitle line at 0.8 of the text size (an enhanced-text group ends
 * at a line break, so each line has its own) */
static void emit_line(FILE *f, const char *line, int index)
{
    if (!f)
        return;
    fprintf(f, "%s\"{/*0.8 \" . ", index ? " . \"\\n\" . " : "");
    escape_gnuplot(f, line);
    fputs(" . \"}\"", f);
}

int plot_title_lines(FILE *f, const char *text, int max_chars)
{
    char line[1024];
    size_t used = 0;
    int lines = 0;
    const char *p = text;
    while (*p) {
        const char *end = strstr(p, "; ");
        const size_t len = end ? (size_t)(end - p) : strlen(p);
        /* a break before this part when it would overrun the line */
        if (used > 0 && (int)(used + 2 + len) > max_chars) {
            line[used] = '\0';
            emit_line(f, line, lines);
            ++lines;
            used = 0;
        }
        if (used > 0 && used + 2 < sizeof line) {
            memcpy(line + used, "; ", 2);
            used += 2;
        }
        const size_t room = sizeof line - 1 - used, take = len < room ? len : room;
        memcpy(line + used, p, take);
        used += take;
        p += len + (end ? 2 : 0);
    }
    line[used] = '\0';
    emit_line(f, line, lines);
    return lines + 1;
}

int plot_series_colour(int k)
{
    return 1 + k % 8;
}

void plot_series_style(char *buf, size_t size, int k)
{
    static const int markers[7] = {7, 5, 9, 11, 13, 4, 6}; /* filled circle, square, triangles, diamond, ... */
    snprintf(buf, size, "lc %d dt %d pt %d pi -12 ps 0.7", plot_series_colour(k), 1 + k % 5, markers[k % 7]);
}

/* gnuplot on PATH? */
static int find_gnuplot(void)
{
    const char *path = getenv("PATH");
    if (!path)
        return 0;
    char dir[4096];
    for (const char *p = path; *p;) {
        const char *colon = strchr(p, ':');
        const size_t n = colon ? (size_t)(colon - p) : strlen(p);
        if (n > 0 && n + 9 < sizeof dir) {
            memcpy(dir, p, n);
            strcpy(dir + n, "/gnuplot");
            if (access(dir, X_OK) == 0)
                return 1;
        }
        p += n + (colon ? 1 : 0);
    }
    return 0;
}

int plot_finish(plot_request *req, FILE *script)
{
    fprintf(script, "unset multiplot\nset output\n");
    if (cli_output_close(&req->script, 1) != 0)
        return -1;
    if (!find_gnuplot()) {
        fprintf(stderr, "terratyre: gnuplot is not installed, so %s was not drawn; the data is in %s "
                        "and the script in %s (apt-get install gnuplot-nox, then gnuplot %s)\n",
                req->plot_path, req->csv_path, req->script_path, req->script_path);
        return 0;
    }
    /* the figure as every output: drawn into an unpredictable temporary
     * beside it (removed on a signal), renamed into place when complete */
    cli_output image;
    if (cli_output_open(&image, req->plot_path) != 0)
        return -1;
    char *assign = NULL;
    if (image.temp_path) { /* gnuplot writes the temporary by its name; ours stays empty */
        const size_t n = strlen(image.temp_path) * 2 + 16;
        if ((assign = malloc(n)) != NULL) {
            FILE *m = fmemopen(assign, n, "w");
            fputs("tt_output=", m);
            escape_gnuplot(m, image.temp_path);
            fclose(m);
        }
    }
    fflush(NULL);
    const pid_t pid = fork();
    if (pid < 0) {
        cli_error("cannot start gnuplot: %s", strerror(errno));
        free(assign);
        cli_output_close(&image, 0);
        return -1;
    }
    if (pid == 0) {
        char *const with[] = {"gnuplot", "-e", assign, (char *)req->script_path, NULL};
        char *const plain[] = {"gnuplot", (char *)req->script_path, NULL};
        execvp("gnuplot", assign ? with : plain);
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    free(assign);
    const int drawn = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!drawn)
        cli_error("gnuplot failed on %s; no figure was written", req->script_path);
    return cli_output_close(&image, drawn) == 0 && drawn ? 0 : -1;
}

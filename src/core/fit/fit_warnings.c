/* What a fit says about itself in words (tt_fit_warnings_text): the same
 * lines for the CLI's report, its record and Python's FitResult. */
#include "terratyre/fit.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

typedef struct text {
    char *buf;
    size_t size, used;
    int lines;
} text;

static void line(text *t, const char *fmt, ...)
{
    if (t->size == 0)
        return;
    if (t->lines++ > 0 && t->used + 1 < t->size)
        t->buf[t->used++] = '\n';
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(t->buf + t->used, t->size - t->used, fmt, ap);
    va_end(ap);
    if (n > 0)
        t->used = t->used + (size_t)n < t->size ? t->used + (size_t)n : t->size - 1;
}

/* The keys of the parameters whose flag is set, comma-separated. */
static void keys_where(const tt_fit_problem *p, const int *flag, char *out, size_t size)
{
    out[0] = '\0';
    for (int j = 0; j < p->param_count; ++j)
        if (flag[j]) {
            const size_t used = strlen(out);
            snprintf(out + used, size - used, "%s%s", used ? ", " : "", p->params[j]);
        }
}

int tt_fit_warnings_text(const tt_fit_problem *p, const tt_fit_result *r, char *buf, size_t size)
{
    text t = {buf, size, 0, 0};
    if (size)
        buf[0] = '\0';
    if (r->warnings & TT_FIT_WARN_CHI2)
        line(&t, "reduced chi-square %.4g is far above 1: the model does not describe the data within their "
                 "sigmas (check the tyre, the model and the data's units, or the sigmas are too small)",
             r->chi2 / r->dof);
    for (int j = 0; j < p->param_count; ++j)
        if (r->at_bound[j])
            line(&t, "%s = %.6g is held at its %s bound: the best fit lies beyond the allowed range, and the "
                     "other values' errors assume it is fixed there",
                 p->params[j], r->value[j], r->at_bound[j] < 0 ? "lower" : "upper");
    if (r->warnings & TT_FIT_WARN_UNIDENTIFIED) {
        char keys[256];
        keys_where(p, r->unidentified, keys, sizeof keys);
        line(&t, "the data do not separate %s (the Jacobian is rank deficient, condition %.3g): their errors "
                 "are infinite and the record carries no covariance; add data that tell them apart (a second "
                 "plate width, another load or slip) or fit fewer values",
             keys, r->condition);
    }
    for (int j = 0; j < p->param_count; ++j)
        if (!r->at_bound[j] && !r->unidentified[j] && r->std_error[j] > 0.5 * fabs(r->value[j]))
            line(&t, "%s = %.6g is poorly identified: its standard error %.4g is over half the value",
                 p->params[j], r->value[j], r->std_error[j]);
    return t.lines;
}

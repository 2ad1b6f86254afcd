/* Fuzz target: the data files of terratyre fit.  Whatever the text, the
 * reader either refuses it (said) or gives rows that the library's own
 * checks accept, with a positive sigma on every measured value. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "fit_data.h"
#include "fuzz_input.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    char *text = fuzz_text(data, size);
    if (!text)
        return 0;
    fit_data d = {0};
    const fit_data_request req = fit_data_request_default();
    if (fit_data_parse(&d, text, "fuzz.csv", &req) == 0 && fit_data_finish(&d, &req) == 0) {
        if (d.count == 0)
            abort();
        for (size_t i = 0; i < d.count; ++i) {
            tt_error err;
            int targets = 0;
            if (tt_fit_row_check(&d.rows[i], &err) != TT_OK || d.rows[i].group < 0)
                abort();
            for (int t = 0; t < TT_TARGET_COUNT; ++t)
                if (!isnan(d.rows[i].measured[t])) {
                    ++targets;
                    if (!(d.rows[i].sigma[t] > 0.0) || !isfinite(d.rows[i].measured[t]))
                        abort();
                }
            if (targets == 0)
                abort();
        }
    }
    fit_data_free(&d);
    free(text);
    return 0;
}

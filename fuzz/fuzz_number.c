/* Fuzz target: strict number parsing (files and command-line values). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "fuzz_input.h"
#include "terratyre/config_file.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    char *text = fuzz_text(data, size);
    if (!text)
        return 0;
    double v = 0.0;
    const char *why = NULL;
    if (tt_parse_number(text, &v, &why) == 0) {
        /* accepted: finite, normal or zero, and the same number printed back */
        if (!isfinite(v) || (v != 0.0 && !isnormal(v)))
            abort();
        char again[64];
        snprintf(again, sizeof again, "%.17g", v);
        double w;
        if (tt_parse_number(again, &w, &why) != 0 || w != v)
            abort();
    } else if (!why || !why[0]) {
        abort(); /* a refusal always says why */
    }
    free(text);
    return 0;
}

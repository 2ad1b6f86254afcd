/* The fuzzer's bytes as a NUL-terminated string (the readers take text;
 * a NUL inside ends the text, as tt_read_text_file refuses such files). */
#ifndef TT_FUZZ_INPUT_H
#define TT_FUZZ_INPUT_H

#include <stdlib.h>
#include <string.h>

#include "terratyre/scenario.h"

static inline char *fuzz_text(const unsigned char *data, size_t size)
{
    char *text = malloc(size + 1);
    if (text) {
        memcpy(text, data, size);
        text[size] = '\0';
    }
    return text;
}

/* The built-in default scenario, parsed once (it reads the built-in
 * library, which would otherwise dominate every execution). */
static inline const tt_scenario *fuzz_default_scenario(void)
{
    static tt_scenario base;
    static int have_base;
    tt_error err;
    if (!have_base && tt_scenario_default(&base, &err) != TT_OK)
        abort();
    have_base = 1;
    return &base;
}

#endif

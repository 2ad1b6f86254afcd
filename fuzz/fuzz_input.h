/* The fuzzer's bytes as a NUL-terminated string (the readers take text;
 * a NUL inside ends the text, as tt_read_text_file refuses such files). */
#ifndef TT_FUZZ_INPUT_H
#define TT_FUZZ_INPUT_H

#include <stdlib.h>
#include <string.h>

static inline char *fuzz_text(const unsigned char *data, size_t size)
{
    char *text = malloc(size + 1);
    if (text) {
        memcpy(text, data, size);
        text[size] = '\0';
    }
    return text;
}

#endif

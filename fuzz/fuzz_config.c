/* Fuzz target: the configuration reader, as a terrain library and as a
 * scenario (text only: a scenario given as text may not name files). */
#include <stddef.h>

#include "fuzz_input.h"
#include "terratyre/scenario.h"
#include "terratyre/terrain_library.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    char *text = fuzz_text(data, size);
    if (!text)
        return 0;
    tt_error err;
    tt_terrain_library lib;
    if (tt_terrain_library_parse(text, "fuzz.toml", &lib, &err) == TT_OK) {
        for (size_t i = 0; i < lib.count; ++i) /* every record is valid and overridable */
            if (tt_terrain_validate(&lib.entries[i].soil, &err) != TT_OK)
                abort();
        tt_terrain_library_free(&lib);
    }
    tt_scenario sc;
    if (tt_scenario_parse_over(fuzz_default_scenario(), text, "fuzz.toml", NULL, &sc, &err) == TT_OK) {
        if (tt_scenario_validate(&sc, &err) != TT_OK)
            abort();
        tt_scenario_free(&sc);
    }
    free(text);
    return 0;
}

/* Fuzz target: the torque-series CSV reader. */
#include <math.h>
#include <stddef.h>

#include "fuzz_input.h"
#include "terratyre/scenario.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    char *text = fuzz_text(data, size);
    if (!text)
        return 0;
    tt_error err;
    tt_scenario sc = *fuzz_default_scenario();
    if (tt_scenario_parse_series(&sc, text, "fuzz.csv", &err) == TT_OK) {
        if (sc.torque.count == 0)
            abort();
        for (size_t i = 0; i < sc.torque.count; ++i) /* finite, increasing, in range */
            if (!isfinite(sc.torque.torques[i]) || !(sc.torque.times[i] >= 0.0) ||
                (i > 0 && !(sc.torque.times[i] > sc.torque.times[i - 1])))
                abort();
    }
    tt_scenario_free(&sc);
    free(text);
    return 0;
}

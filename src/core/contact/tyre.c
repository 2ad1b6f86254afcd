#include "terratyre/tyre.h"

#include <math.h>
#include <stddef.h>

#define FIELD(name) offsetof(tt_tyre, name)

static const tt_param_info params[] = {
    {"radius", "m", FIELD(radius), 0.0, 10.0, TT_PARAM_LO_OPEN, "undeformed radius r", NULL, 0},
    {"width", "m", FIELD(width), 0.0, 10.0, TT_PARAM_LO_OPEN, "width b", NULL, 0},
    {"lug_height", "m", FIELD(lug_height), 0.0, 1.0, 0, "lug (tread) height t", NULL, 0},
    {"lug_fraction", "-", FIELD(lug_fraction), 0.0, 1.0, 0,
     "fraction a of the contact under lug tips", NULL, 0},
    {"lug_friction", "-", FIELD(lug_friction), 0.0, 10.0, 0,
     "rubber-soil friction coefficient mu", NULL, 0},
    /* below 1 kN/m a tyre could not carry even a rover wheel's load within
     * its radius; above 1e20 N/m it is rigid to double precision */
    {"stiffness", "N/m", FIELD(stiffness), 1e3, 1e20, 0,
     "vertical tyre stiffness k_t (pneumatic stage)", NULL, 0},
};

tt_tyre tt_tyre_default(void)
{
    const tt_tyre tyre = {
        .radius = 0.4,
        .width = 0.3,
        .lug_height = 0.03,
        .lug_fraction = 0.4,
        .lug_friction = 0.5,
        .stiffness = 350e3,
    };
    return tyre;
}

const tt_param_info *tt_tyre_params(size_t *count)
{
    if (count)
        *count = sizeof params / sizeof params[0];
    return params;
}

tt_status tt_tyre_validate(const tt_tyre *tyre, tt_error *err)
{
    return tt_param_check_all(params, sizeof params / sizeof params[0], tyre, err);
}

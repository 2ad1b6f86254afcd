#include "terratyre/terrain.h"
#include "base/constants.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "base/error.h"
#include "soil/pressure_law.h"

#define DEG (180.0 / TT_PI)
#define FIELD(name) offsetof(tt_terrain, name)

static const tt_param_info params[] = {
    {"n", "-", FIELD(n), 0.0, 5.0, TT_PARAM_LO_OPEN, "sinkage exponent", NULL, 0},
    {"kc", "N/m^(n+1)", FIELD(kc), 0.0, INFINITY, 0, "Bekker cohesive modulus", NULL, 0},
    {"kphi", "N/m^(n+2)", FIELD(kphi), 0.0, INFINITY, 0, "Bekker frictional modulus", NULL, 0},
    {"k1", "Pa", FIELD(k1), 0.0, INFINITY, 0, "Wong-Reece 1967 pressure coefficient", NULL, 0},
    {"k2", "Pa/m", FIELD(k2), 0.0, INFINITY, 0, "Wong-Reece 1967 pressure coefficient", NULL, 0},
    {"kc_prime", "-", FIELD(kc_prime), 0.0, INFINITY, 0, "Reece cohesive modulus", NULL, 0},
    {"kphi_prime", "-", FIELD(kphi_prime), 0.0, INFINITY, 0, "Reece frictional modulus", NULL, 0},
    {"gamma", "N/m^3", FIELD(gamma), 0.0, INFINITY, TT_PARAM_OPTIONAL,
     "soil unit weight (read by the reece law and by side-wall bulldozing)", NULL, 0},
    {"c", "Pa", FIELD(c), 0.0, INFINITY, 0, "cohesion", NULL, 0},
    {"phi", "rad", FIELD(phi), 0.0, TT_PI / 2, TT_PARAM_LO_OPEN | TT_PARAM_HI_OPEN,
     "angle of internal friction", "deg", DEG},
    {"K", "m", FIELD(K), 0.0, INFINITY, TT_PARAM_LO_OPEN, "Janosi shear deformation modulus", NULL,
     0},
    {"k0", "Pa/m", FIELD(k0), 0.0, INFINITY, TT_PARAM_OPTIONAL,
     "unloading slope at zero sinkage (read by the elastic return)", NULL, 0},
    {"Au", "Pa/m^2", FIELD(Au), 0.0, INFINITY, TT_PARAM_OPTIONAL,
     "growth of the unloading slope with sinkage (read by the elastic return)", NULL, 0},
    {"c1", "-", FIELD(c1), 0.0, 1.0, TT_PARAM_OPTIONAL,
     "Wong-Reece maximum-stress coefficient (read by theta_m = total, entry)", NULL, 0},
    {"c2", "-", FIELD(c2), -1.0, 1.0, TT_PARAM_OPTIONAL,
     "Wong-Reece maximum-stress slip coefficient (read by theta_m = total, entry)", NULL, 0},
    {"n1", "-", FIELD(n1), -1.0, 5.0, 0, "growth of the sinkage exponent with |slip|", NULL, 0},
    {"n2", "-", FIELD(n2), -1.0, 5.0, TT_PARAM_OPTIONAL,
     "growth of the sinkage exponent with |slip| under skid (bekker-slip; not given: n1)", NULL, 0},
    {"Ky", "m", FIELD(Ky), 0.0, INFINITY, TT_PARAM_OPTIONAL,
     "lateral Janosi shear modulus (read by lateral_shear = independent; 0 or not given: K)", NULL, 0},
    {"ny", "-", FIELD(ny), -1.0, 5.0, TT_PARAM_OPTIONAL,
     "growth of the sinkage exponent with the lateral slip under a slip angle (bekker-slip; not given: none)",
     NULL, 0},
    {"c1b", "1/rad", FIELD(c1b), -5.0, 5.0, TT_PARAM_OPTIONAL,
     "growth of c1 with |slip angle| (read by theta_m = total, entry under a slip angle; not given: none)", NULL, 0},
    {"c2b", "1/rad", FIELD(c2b), -5.0, 5.0, TT_PARAM_OPTIONAL,
     "growth of c2 with |slip angle| (read by theta_m = total, entry under a slip angle; not given: none)", NULL, 0},
};

_Static_assert(sizeof params / sizeof params[0] <= TT_TERRAIN_PARAM_MAX,
               "TT_TERRAIN_PARAM_MAX holds every terrain parameter");

const tt_param_info *tt_terrain_params(size_t *count)
{
    if (count)
        *count = sizeof params / sizeof params[0];
    return params;
}

int tt_terrain_param_applies(tt_pressure_law law, const tt_param_info *info)
{
    const ptrdiff_t i = info - params;
    if (i < 0 || (size_t)i >= sizeof params / sizeof params[0])
        return 0;
    return tt_law_claims(law, info->offset) != 0;
}

const char *tt_pressure_law_name(tt_pressure_law law)
{
    return tt_choice_name(&tt_choice_law, (int)law);
}

int tt_pressure_law_from_name(const char *name)
{
    return tt_choice_lookup(&tt_choice_law, name);
}

double tt_terrain_exponent(const tt_terrain *soil, double slip)
{
    const tt_law_row *row = tt_law_row_of(soil->law);
    return row ? row->exponent(soil, slip) : soil->n;
}

tt_status tt_terrain_validate(const tt_terrain *soil, tt_error *err)
{
    if ((unsigned)soil->law >= TT_LAW_COUNT) {
        char names[256];
        tt_choice_names(&tt_choice_law, ", ", names, sizeof names);
        tt_error_set(err, "pressure law %d is not one of %s", (int)soil->law, names);
        return TT_ERR_INVALID;
    }
    for (size_t i = 0; i < sizeof params / sizeof params[0]; ++i) {
        if (!tt_terrain_param_applies(soil->law, &params[i]))
            continue;
        const tt_status s = tt_param_check(&params[i], tt_param_get(&params[i], soil), err);
        if (s != TT_OK)
            return s;
    }
    if (soil->law == TT_LAW_REECE && isnan(soil->gamma)) {
        tt_error_set(err, "the reece law reads the soil unit weight gamma (N/m^3), which the terrain "
                          "does not give");
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

tt_status tt_terrain_pressure_coefficient(const tt_terrain *soil, double width, double *k,
                                          tt_error *err)
{
    const tt_law_row *row = tt_law_row_of(soil->law);
    const double value = row ? row->coefficient(soil, width) : 0.0;
    if (!(value > 0.0) || !isfinite(value)) {
        tt_error_set(err,
                     "the %s pressure law gives a pressure coefficient of %g N/m^(n+2) for a "
                     "width of %g m; it must be positive (check the moduli)",
                     tt_pressure_law_name(soil->law), value, width);
        return TT_ERR_INVALID;
    }
    *k = value;
    return TT_OK;
}

double tt_terrain_shear_strength(const tt_terrain *soil, double pressure)
{
    return soil->c + pressure * tan(soil->phi);
}

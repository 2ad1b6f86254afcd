#include "terratyre/terrain.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "error.h"

#define DEG (180.0 / M_PI)
#define FIELD(name) offsetof(tt_terrain, name)

/* Law masks: which fields each pressure law reads. */
#define ALL_LAWS 7u
#define BEKKER (1u << TT_LAW_BEKKER)
#define WONG_REECE (1u << TT_LAW_WONG_REECE)
#define REECE (1u << TT_LAW_REECE)

static const tt_param_info params[] = {
    {"n", "-", FIELD(n), 0.0, 5.0, TT_PARAM_LO_OPEN, "sinkage exponent", NULL, 0},
    {"kc", "N/m^(n+1)", FIELD(kc), 0.0, INFINITY, 0, "Bekker cohesive modulus", NULL, 0},
    {"kphi", "N/m^(n+2)", FIELD(kphi), 0.0, INFINITY, 0, "Bekker frictional modulus", NULL, 0},
    {"k1", "Pa", FIELD(k1), 0.0, INFINITY, 0, "Wong-Reece 1967 pressure coefficient", NULL, 0},
    {"k2", "Pa/m", FIELD(k2), 0.0, INFINITY, 0, "Wong-Reece 1967 pressure coefficient", NULL, 0},
    {"kc_prime", "-", FIELD(kc_prime), 0.0, INFINITY, 0, "Reece cohesive modulus", NULL, 0},
    {"kphi_prime", "-", FIELD(kphi_prime), 0.0, INFINITY, 0, "Reece frictional modulus", NULL, 0},
    {"gamma", "N/m^3", FIELD(gamma), 0.0, INFINITY, 0, "soil unit weight (read by the reece law)", NULL, 0},
    {"c", "Pa", FIELD(c), 0.0, INFINITY, 0, "cohesion", NULL, 0},
    {"phi", "rad", FIELD(phi), 0.0, M_PI / 2, TT_PARAM_LO_OPEN | TT_PARAM_HI_OPEN,
     "angle of internal friction", "deg", DEG},
    {"K", "m", FIELD(K), 0.0, INFINITY, TT_PARAM_LO_OPEN, "Janosi shear deformation modulus", NULL,
     0},
    {"k0", "Pa/m", FIELD(k0), 0.0, INFINITY, 0, "unloading slope at zero sinkage", NULL, 0},
    {"Au", "Pa/m^2", FIELD(Au), 0.0, INFINITY, 0, "growth of the unloading slope with sinkage",
     NULL, 0},
    {"c1", "-", FIELD(c1), 0.0, 1.0, 0, "Wong-Reece maximum-stress coefficient", NULL, 0},
    {"c2", "-", FIELD(c2), -1.0, 1.0, 0, "Wong-Reece maximum-stress slip coefficient", NULL, 0},
};

static const unsigned param_laws[] = {
    ALL_LAWS, BEKKER, BEKKER, WONG_REECE, WONG_REECE, REECE, REECE, ALL_LAWS,
    ALL_LAWS, ALL_LAWS, ALL_LAWS, ALL_LAWS, ALL_LAWS, ALL_LAWS, ALL_LAWS,
};

_Static_assert(sizeof params / sizeof params[0] == sizeof param_laws / sizeof param_laws[0],
               "one law mask per terrain parameter");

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
    return (param_laws[i] >> law) & 1u;
}

static const char *const law_names[] = {"bekker", "wong-reece", "reece"};

const char *tt_pressure_law_name(tt_pressure_law law)
{
    if ((unsigned)law < sizeof law_names / sizeof law_names[0])
        return law_names[law];
    return "unknown";
}

int tt_pressure_law_from_name(const char *name)
{
    for (size_t i = 0; i < sizeof law_names / sizeof law_names[0]; ++i)
        if (strcmp(law_names[i], name) == 0)
            return (int)i;
    return -1;
}

tt_status tt_terrain_validate(const tt_terrain *soil, tt_error *err)
{
    if ((unsigned)soil->law > TT_LAW_REECE) {
        tt_error_set(err, "pressure law %d is not one of bekker, wong-reece, reece",
                     (int)soil->law);
        return TT_ERR_INVALID;
    }
    for (size_t i = 0; i < sizeof params / sizeof params[0]; ++i) {
        if (!tt_terrain_param_applies(soil->law, &params[i]))
            continue;
        const tt_status s = tt_param_check(&params[i], tt_param_get(&params[i], soil), err);
        if (s != TT_OK)
            return s;
    }
    return TT_OK;
}

tt_status tt_terrain_pressure_coefficient(const tt_terrain *soil, double width, double *k,
                                          tt_error *err)
{
    double value = 0.0;
    switch (soil->law) {
    case TT_LAW_BEKKER:
        value = soil->kc / width + soil->kphi;
        break;
    case TT_LAW_WONG_REECE:
        value = (soil->k1 + width * soil->k2) / pow(width, soil->n);
        break;
    case TT_LAW_REECE:
        value = (soil->c * soil->kc_prime + soil->gamma * width * soil->kphi_prime) /
                pow(width, soil->n);
        break;
    }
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

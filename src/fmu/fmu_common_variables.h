/* Internal: the parameter rows both FMUs share, first in their tables. */
#ifndef TT_FMU_COMMON_VARIABLES_H
#define TT_FMU_COMMON_VARIABLES_H

#define FMU_PAR(name, place, key, unit, text) \
    {name, FMU_REAL, FMU_PARAMETER, place, key, 0, unit, text, 0, 0}

#define FMU_TERRAIN_TYRE_STAGE_VARIABLES                                                                   \
    {"terrain", FMU_STRING, FMU_PARAMETER, FMU_AT_TEXT, NULL, FMU_TEXT_TERRAIN, NULL,                      \
     "library terrain name (terratyre terrains lists them)", 0, 0},                                         \
    {"terrain_from_library", FMU_BOOLEAN, FMU_PARAMETER, FMU_AT_FLAG, NULL, FMU_FLAG_FROM_LIBRARY, NULL,   \
     "true: use the named library terrain; false: the explicit soil.* values (Bekker law)", 0, 0},          \
    FMU_PAR("soil.n", FMU_AT_SOIL, "n", NULL, "sinkage exponent [-]"),                                     \
    FMU_PAR("soil.kc", FMU_AT_SOIL, "kc", NULL, "Bekker cohesive modulus [N/m^(n+1)]"),                    \
    FMU_PAR("soil.kphi", FMU_AT_SOIL, "kphi", NULL, "Bekker frictional modulus [N/m^(n+2)]"),              \
    FMU_PAR("soil.c", FMU_AT_SOIL, "c", "Pa", "cohesion"),                                                 \
    FMU_PAR("soil.phi", FMU_AT_SOIL, "phi", "deg", "angle of internal friction"),                          \
    FMU_PAR("soil.K", FMU_AT_SOIL, "K", "m", "Janosi shear deformation modulus"),                          \
    FMU_PAR("soil.k0", FMU_AT_SOIL, "k0", "Pa/m", "unloading slope at zero sinkage"),                      \
    FMU_PAR("soil.Au", FMU_AT_SOIL, "Au", "Pa/m2", "growth of the unloading slope with sinkage"),          \
    FMU_PAR("soil.c1", FMU_AT_SOIL, "c1", NULL, "Wong-Reece maximum-stress coefficient [-]"),              \
    FMU_PAR("soil.c2", FMU_AT_SOIL, "c2", NULL, "Wong-Reece maximum-stress slip coefficient [-]"),         \
    FMU_PAR("tyre.radius", FMU_AT_TYRE, "radius", "m", "undeformed radius r"),                             \
    FMU_PAR("tyre.width", FMU_AT_TYRE, "width", "m", "width b"),                                           \
    FMU_PAR("tyre.lug_height", FMU_AT_TYRE, "lug_height", "m", "lug height t"),                            \
    FMU_PAR("tyre.lug_fraction", FMU_AT_TYRE, "lug_fraction", NULL, "fraction of the contact under lug tips [-]"), \
    FMU_PAR("tyre.lug_friction", FMU_AT_TYRE, "lug_friction", NULL, "rubber-soil friction coefficient [-]"), \
    FMU_PAR("tyre.stiffness", FMU_AT_TYRE, "stiffness", "N/m", "vertical tyre stiffness (pneumatic stage)"), \
    {"stage", FMU_STRING, FMU_PARAMETER, FMU_AT_TEXT, NULL, FMU_TEXT_STAGE, NULL,                          \
     "model stage: front, return, wong-reece, tread or full", 0, 0},                                        \
    {"model.nodes", FMU_INTEGER, FMU_PARAMETER, FMU_AT_MODEL, "nodes", 0, NULL,                            \
     "Gauss-Legendre nodes per contact segment", 0, 0},                                                     \
    FMU_PAR("model.sinkage_limit", FMU_AT_MODEL, "sinkage_limit", NULL, "largest hub sinkage / r [-]")

#define FMU_IN(name, slot, unit, lo, hi, text) \
    {name, FMU_REAL, FMU_INPUT, FMU_AT_REAL, NULL, slot, unit, text, lo, hi}
#define FMU_OUT(name, slot, unit, text) \
    {name, FMU_REAL, FMU_OUTPUT, FMU_AT_REAL, NULL, slot, unit, text, 0, 0}
#define FMU_LOCAL_PAR(name, slot, unit, lo, hi, text) \
    {name, FMU_REAL, FMU_PARAMETER, FMU_AT_REAL, NULL, slot, unit, text, lo, hi}

#endif

/* Terrain (soil) parameters: pressure-sinkage law, Mohr-Coulomb strength,
 * Janosi-Hanamoto shear, unloading and the Wong-Reece maximum-stress
 * coefficients (MODEL.md section 2).  All fields are SI. */
#ifndef TERRATYRE_TERRAIN_H
#define TERRATYRE_TERRAIN_H

#include "terratyre/choice.h"
#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/param.h"
#include "terratyre/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Pressure-sinkage laws; each one's coefficient and the fields it reads
 * are its row in src/core/pressure_law.c. */
#define TT_LAW_LIST(X)                                                                       \
    X(TT_LAW_BEKKER, "bekker", "p = (kc/b + kphi) z^n")                                      \
    X(TT_LAW_WONG_REECE, "wong-reece", "p = (k1 + b k2) (z/b)^n")                            \
    X(TT_LAW_REECE, "reece", "p = (c kc' + gamma b kphi') (z/b)^n")                     \
    X(TT_LAW_BEKKER_SLIP, "bekker-slip", "Bekker with n = n + n1 |i| (Ishigami et al. 2007), n + n2 |i| under skid")

typedef enum tt_pressure_law {
    TT_LAW_LIST(TT_CHOICE_ENUM)
} tt_pressure_law;
#define TT_LAW_COUNT TT_CHOICE_COUNT_OF(TT_LAW_LIST)

#define TT_TERRAIN_PARAM_MAX 32 /* terrain parameters tt_terrain_params may list */

typedef struct tt_terrain {
    tt_pressure_law law;
    double n;          /* sinkage exponent [-], > 0 (n0 of the bekker-slip law) */
    double n1;         /* growth of the exponent with |slip| [-] (bekker-slip law) */
    double kc;         /* Bekker cohesive modulus [N/m^(n+1)] (Bekker law) */
    double kphi;       /* Bekker frictional modulus [N/m^(n+2)] (Bekker law) */
    double k1;         /* Wong-Reece 1967 pressure coefficient [Pa] */
    double k2;         /* Wong-Reece 1967 pressure coefficient [Pa/m] */
    double kc_prime;   /* Reece cohesive modulus [-] */
    double kphi_prime; /* Reece frictional modulus [-] */
    double gamma;      /* soil unit weight [N/m^3] (Reece law, side-wall bulldozing);
                        * NaN: not given */
    double c;          /* cohesion [Pa] */
    double phi;        /* angle of internal friction [rad], in (0, pi/2) */
    double K;          /* Janosi shear deformation modulus [m] */
    /* NaN in the four below means "not given": a model that reads one
     * refuses to run and says which (the elastic return reads k0, Au; the
     * Wong-Reece theta_m laws read c1, c2) */
    double k0;         /* unloading slope at zero sinkage [Pa/m] */
    double Au;         /* growth of the unloading slope with sinkage [Pa/m^2] */
    double c1;         /* Wong-Reece maximum-stress coefficient [-] */
    double c2;         /* Wong-Reece maximum-stress slip coefficient [-] */
    double n2;         /* growth of the exponent with |slip| under skid, i < 0 [-]
                        * (bekker-slip law; NaN: n1 on both sides) */
    double Ky;         /* lateral Janosi modulus [m] (lateral_shear = independent);
                        * 0 or NaN: the same as K */
    double ny;         /* growth of the exponent with the lateral slip |v_y| / max(r omega,
                        * |v|) under a slip angle [-] (bekker-slip; NaN: not given, none) */
    double c1b;        /* growth of c1 with |beta| [1/rad] under a slip angle (NaN: none) */
    double c2b;        /* growth of c2 with |beta| [1/rad] under a slip angle (NaN: none) */
} tt_terrain;

/* The numeric fields of tt_terrain with units and ranges. */
TT_API const tt_param_info *tt_terrain_params(size_t *count);

/* 1 if the law reads the field the description points at. */
TT_API int tt_terrain_param_applies(tt_pressure_law law, const tt_param_info *info);

/* Name of a law (TT_LAW_LIST) and its inverse (-1 for an unknown name). */
TT_API const char *tt_pressure_law_name(tt_pressure_law law);
TT_API int tt_pressure_law_from_name(const char *name);

/* The sinkage exponent at slip [-]: n, or for bekker-slip n + n1 slip when
 * driving and n + n2 |slip| under skid (n2 not given: n1). */
TT_API double tt_terrain_exponent(const tt_terrain *soil, double slip);

/* Checks every field the law uses (finite, in range).  Fields of the other
 * laws are ignored. */
TT_API tt_status tt_terrain_validate(const tt_terrain *soil, tt_error *err);

/* Pressure-sinkage coefficient k for a plate of width b [m]: p = k z^n
 * [N/m^(n+2)].  Fails if k is not positive for this width. */
TT_API tt_status tt_terrain_pressure_coefficient(const tt_terrain *soil, double width, double *k,
                                          tt_error *err);

/* Shear strength s = c + p tan(phi) [Pa] at normal pressure p [Pa]. */
TT_API double tt_terrain_shear_strength(const tt_terrain *soil, double pressure);

#ifdef __cplusplus
}
#endif
#endif

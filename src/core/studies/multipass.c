/* Wheels in one rut (terratyre/multipass.h): each pass reloads the soil
 * along Wong's line to the depth and pressure the passes before it
 * reached, and loads it further along the loading curve beyond. */
#include "terratyre/multipass.h"

#include <math.h>
#include <string.h>

#include "base/error.h"

tt_status tt_multipass(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model, double load,
                       double slip, int passes, const tt_terrain_state *state, tt_pass *out, int *done,
                       tt_error *err)
{
    *done = 0;
    if (passes < 1 || passes > 1000) {
        tt_error_set(err, "passes = %d must be 1 to 1000", passes);
        return TT_ERR_INVALID;
    }
    if (isnan(soil->k0) || isnan(soil->Au)) {
        tt_error_set(err, "the terrain gives no %s (elastic unloading): the multipass effect reloads the soil "
                          "along Wong's line k_u = k0 + Au z_u; give k0 and Au", isnan(soil->k0) ? "k0" : "Au");
        return TT_ERR_INVALID;
    }
    double k;
    tt_status st = tt_terrain_pressure_coefficient(soil, tyre->width, &k, err);
    if (st != TT_OK)
        return st;
    const double n = tt_terrain_exponent(soil, slip);
    tt_terrain_state now = state ? *state : (tt_terrain_state){0.0, 0.0};
    for (int i = 0; i < passes; ++i) {
        const int rutted = now.loaded_depth > 0.0 && now.loaded_pressure > 0.0;
        const double surface = rutted ? tt_terrain_state_surface(soil, &now) : 0.0;
        tt_pass *p = &out[i];
        memset(p, 0, sizeof *p);
        st = tt_sinkage_solve_on(soil, tyre, model, rutted ? &now : NULL, load, slip, 0.0, &p->sinkage, err);
        if (st < 0 || st == TT_IMMOBILISED)
            return st;
        p->hub_sinkage = surface + p->sinkage.z0;
        /* the deepest point of this pass, and what the soil there felt */
        const double deepest = surface + p->sinkage.contact.soil_sinkage;
        p->extra_sinkage = fmax(0.0, deepest - now.loaded_depth);
        if (deepest > now.loaded_depth) {
            now.loaded_depth = deepest;
            now.loaded_pressure = fmax(now.loaded_pressure, k * pow(deepest, n));
        }
        p->loaded_depth = now.loaded_depth;
        p->loaded_pressure = now.loaded_pressure;
        p->rut_depth = tt_terrain_state_surface(soil, &now);
        *done = i + 1;
    }
    return TT_OK;
}

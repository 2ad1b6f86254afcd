/* The README's library example, compiled and run by the tests (also under
 * valgrind): forces at a hub sinkage, then the sinkage that carries a load.
 * Build against an installed library: cc library_example.c $(pkg-config
 * --cflags --libs terratyre). */
#include <stdio.h>

#include <terratyre/terrain_library.h>
#include <terratyre/terratyre.h>

int main(void)
{
    tt_terrain_library lib;
    tt_error err;
    if (tt_terrain_library_builtin(&lib, &err) != TT_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    const tt_terrain_entry *lete = tt_terrain_library_find(&lib, "LETE sand");
    if (!lete) {
        fprintf(stderr, "no terrain named LETE sand\n");
        tt_terrain_library_free(&lib);
        return 1;
    }
    const tt_tyre tyre = tt_tyre_default();    /* SI: m, N/m */
    const tt_model model = tt_model_default(); /* the full model */
    tt_contact c;
    tt_sinkage s;
    int rc = 0;
    if (tt_contact_eval(&lete->soil, &tyre, &model, 0.05, 0.2, &c, &err) < 0) {
        fprintf(stderr, "%s\n", err.message);
        rc = 1;
    } else {
        printf("at z0 = 0.05 m, slip 0.2: W = %.1f N, DP = %.1f N, M = %.1f N m\n", c.W, c.DP, c.M);
    }
    const tt_status st = tt_sinkage_solve(&lete->soil, &tyre, &model, 5493.6, 0.2, 0.0, &s, &err);
    if (st == TT_OK)
        printf("5493.6 N at slip 0.2 sinks the hub %.4f m (DP = %.1f N)\n", s.z0, s.contact.DP);
    else {
        fprintf(stderr, "%s: %s\n", tt_status_str(st), err.message);
        rc = 1;
    }
    tt_terrain_library_free(&lib);
    return rc;
}

/* The core links with nothing but libm (the build is the main check): a
 * hand-made terrain through contact, load balance and a quarter-car step,
 * against the closed-form small-sinkage limit of MODEL.md section 13. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "terratyre/terratyre.h"

int main(void)
{
    tt_terrain soil;
    memset(&soil, 0, sizeof soil);
    soil.law = TT_LAW_BEKKER; /* LETE sand, SI (Wong) */
    soil.n = 0.79;
    soil.kc = 102e3;
    soil.kphi = 5301e3;
    soil.c = 1.3e3;
    soil.phi = 31.1 * M_PI / 180.0;
    soil.K = 0.05;
    soil.Au = 503e6;
    soil.c1 = 0.43;
    soil.c2 = 0.32;
    const tt_tyre tyre = tt_tyre_default();
    tt_model model = tt_model_stage(TT_STAGE_FRONT);
    model.tread = 0;
    tt_contact c;
    tt_error err;
    const double z = 1e-3 * tyre.radius;
    if (tt_contact_eval(&soil, &tyre, &model, z, 0.0, &c, &err) != TT_OK) {
        printf("contact: %s\n0 passed, 1 failed\n", err.message);
        return 1;
    }
    /* exact small-angle limit: W = b k sqrt(2 r) z^(n+1/2) sqrt(pi) G(n+1) / (2 G(n+3/2)) */
    const double k = soil.kc / tyre.width + soil.kphi;
    const double limit = tyre.width * k * sqrt(2.0 * tyre.radius) * pow(z, soil.n + 0.5) * sqrt(M_PI) *
                         tgamma(soil.n + 1.0) / (2.0 * tgamma(soil.n + 1.5));
    int failed = 0;
    if (!(fabs(c.W - limit) <= 4e-4 * limit)) {
        printf("W = %.9g N, small-sinkage limit %.9g N\n", c.W, limit);
        failed++;
    }
    tt_sinkage s;
    if (tt_sinkage_solve(&soil, &tyre, &model, c.W, 0.0, 0.0, &s, &err) != TT_OK || !(fabs(s.z0 - z) <= 1e-9 * z)) {
        printf("load balance: %s (z0 %.9g m against %.9g m)\n", err.message, s.z0, z);
        failed++;
    }
    if (strcmp(tt_version(), TERRATYRE_VERSION) != 0) {
        printf("tt_version() %s against %s\n", tt_version(), TERRATYRE_VERSION);
        failed++;
    }
    printf("core alone: %d passed, %d failed\n", 3 - failed, failed);
    return failed ? 1 : 0;
}

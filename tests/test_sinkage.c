/* Load balance: accuracy, warm starts, immobilisation, robustness over the
 * whole library. */
#include <stdio.h>

#include "test_support.h"

#define QUARTER_CAR_WEIGHT ((500.0 + 60.0) * 9.81)

static void balances_the_load(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    const tt_terrain *soil = test_terrain(&lib, "LETE sand");
    for (double slip = -0.5; slip <= 0.9; slip += 0.35) {
        tt_sinkage cold, warm;
        tt_error err;
        assert_int_equal(tt_sinkage_solve(soil, &tyre, &model, QUARTER_CAR_WEIGHT, slip, 0.0, &cold, &err), TT_OK);
        assert_double_equal(cold.contact.W, QUARTER_CAR_WEIGHT, 1e-9 * QUARTER_CAR_WEIGHT);
        tt_contact check;
        assert_int_equal(tt_contact_eval(soil, &tyre, &model, cold.z0, slip, &check, NULL), TT_OK);
        assert_double_equal(check.W, QUARTER_CAR_WEIGHT, 1e-9 * QUARTER_CAR_WEIGHT);
        /* a warm start from a nearby answer gives the same root in fewer evaluations */
        assert_int_equal(tt_sinkage_solve(soil, &tyre, &model, QUARTER_CAR_WEIGHT, slip, cold.z0 * 1.003, &warm, &err), TT_OK);
        assert_double_equal(warm.z0, cold.z0, 1e-9 * cold.z0);
        assert_true(warm.evaluations <= cold.evaluations);
    }
    tt_terrain_library_free(&lib);
}

static void weak_terrain_immobilises(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    tt_sinkage out;
    tt_error err;
    const tt_status st = tt_sinkage_solve(test_terrain(&lib, "Sandy loam 6"), &tyre, &model,
                                          QUARTER_CAR_WEIGHT, 0.2, 0.0, &out, &err);
    assert_int_equal(st, TT_IMMOBILISED);
    assert_double_equal(out.z0, model.sinkage_limit * tyre.radius, 0);
    assert_true(out.max_load > 0.0 && out.max_load < QUARTER_CAR_WEIGHT);
    assert_non_null(strstr(err.message, "immobilised"));
    /* a lighter load is carried */
    assert_int_equal(tt_sinkage_solve(test_terrain(&lib, "Sandy loam 6"), &tyre, &model,
                                      0.5 * out.max_load, 0.2, 0.0, &out, &err), TT_OK);
    tt_terrain_library_free(&lib);
}

static void bad_loads_are_rejected(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    tt_sinkage out;
    tt_error err;
    const double loads[] = {0.0, -5.0, NAN, INFINITY};
    for (size_t i = 0; i < 4; ++i) {
        assert_int_equal(tt_sinkage_solve(test_terrain(&lib, "LETE sand"), &tyre, &model, loads[i], 0.1, 0.0, &out, &err), TT_ERR_INVALID);
        assert_non_null(strstr(err.message, "load ="));
    }
    tt_terrain_library_free(&lib);
}

/* Every library terrain x slips -1..1 x loads 100 N..50 kN x every stage:
 * finite numbers or an explicit status, never NaN. */
static void robust_over_the_library(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const double loads[] = {100, 300, 1000, 3000, 10000, 30000, 50000};
    long counts[3] = {0, 0, 0};
    for (int stage = 0; stage < TT_STAGE_COUNT; ++stage) {
        const tt_model model = tt_model_stage((tt_stage)stage);
        for (size_t i = 0; i < lib.count; ++i) {
            for (size_t l = 0; l < sizeof loads / sizeof loads[0]; ++l) {
                double guess = 0.0;
                for (int k = -10; k <= 10; ++k) {
                    tt_sinkage out;
                    tt_error err;
                    const tt_status st = tt_sinkage_solve(&lib.entries[i].soil, &tyre, &model, loads[l],
                                                          0.1 * k, guess, &out, &err);
                    if (!(st == TT_OK || st == TT_IMMOBILISED || st == TT_NOT_CONVERGED)) {
                        print_error("%s stage %d load %g slip %g: %s\n", lib.entries[i].name, stage,
                                    loads[l], 0.1 * k, err.message);
                        fail();
                    }
                    counts[st == TT_OK ? 0 : st == TT_IMMOBILISED ? 1 : 2]++;
                    /* The load balance judges its answer by |W - load| <= sinkage_tol load.
                     * Only sinkages below 1e-4 r (micrometres) under the pneumatic stage miss it: the
                     * substitute circle is then hundreds of metres across and W carries
                     * rounding of ~1e-9 from its geometry; they say so with the residual. */
                    if (st == TT_NOT_CONVERGED) {
                        assert_non_null(strstr(err.message, "W - load ="));
                        if (!(model.pneumatic && out.z0 < 1e-4 * tyre.radius)) {
                            print_error("%s stage %d load %g slip %g: %s\n", lib.entries[i].name,
                                        stage, loads[l], 0.1 * k, err.message);
                            fail();
                        }
                    }
                    const tt_contact *c = &out.contact;
                    const double v[] = {out.z0, out.max_load, c->W, c->DP, c->M, c->thrust, c->compaction,
                                        c->theta_f, c->theta_r, c->theta_m, c->r_star, c->soil_sinkage,
                                        c->contact_length, c->contact_area, c->deflection};
                    for (size_t j = 0; j < sizeof v / sizeof v[0]; ++j)
                        assert_true(isfinite(v[j]));
                    if (st == TT_OK)
                        assert_true(fabs(c->W - loads[l]) <= model.sinkage_tol * loads[l]);
                    guess = st == TT_OK ? out.z0 : 0.0;
                }
            }
        }
    }
    printf("  robustness: %ld ok, %ld immobilised, %ld not converged\n", counts[0], counts[1], counts[2]);
    assert_true(counts[2] <= 20); /* the micrometre cases above, and no others */
    tt_terrain_library_free(&lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(balances_the_load),
        cmocka_unit_test(weak_terrain_immobilises),
        cmocka_unit_test(bad_loads_are_rejected),
        cmocka_unit_test(robust_over_the_library),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

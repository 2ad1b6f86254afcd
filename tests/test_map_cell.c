/* One cell of a mobility map (terratyre/map_cell.h): the sampled soils
 * have the stated mean and scatter (closed forms of the lognormal and the
 * normal), repeat for the same stream and differ between cells; the go
 * rule at the cell's slope follows from the load balance and the largest
 * pull over slip, and agrees with slope <= gradeability away from it; bad
 * vehicles are refused and bad soils are a status. */
#include <stdio.h>

#include "terratyre/map_cell.h"
#include "test_support.h"

#define DEG (M_PI / 180.0)
#define DRAWS 20000

static size_t index_of(const char *key)
{
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    return (size_t)(tt_param_find(p, count, key) - p);
}

static void draws_have_the_stated_mean_and_scatter(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_terrain *sand = test_terrain(&lib, "LETE sand");
    double cv[TT_TERRAIN_PARAM_MAX] = {0};
    cv[index_of("kphi")] = 0.3;
    cv[index_of("c")] = 0.5;
    tt_cell_spread spread = {cv, 1, 42, 7};
    double sum = 0.0, sum2 = 0.0, log_sum = 0.0, log_sum2 = 0.0, c_sum = 0.0;
    tt_error err;
    for (int k = 0; k < DRAWS; ++k) {
        tt_terrain d;
        assert_int_equal(tt_cell_draw(sand, &spread, (uint64_t)k, &d, &err), TT_OK);
        assert_double_equal(d.n, sand->n, 0.0); /* not scattered: unchanged */
        const double x = d.kphi / sand->kphi, l = log(x);
        sum += x, sum2 += x * x, log_sum += l, log_sum2 += l * l, c_sum += d.c / sand->c;
    }
    const double mean = sum / DRAWS, sd = sqrt(sum2 / DRAWS - mean * mean);
    const double sigma2 = log1p(0.3 * 0.3), log_mean = log_sum / DRAWS;
    printf("  kphi / value: mean %.4f (1), cv %.4f (0.3), log mean %.5f (%.5f), log variance %.5f (%.5f)\n", mean,
           sd / mean, log_mean, -0.5 * sigma2, log_sum2 / DRAWS - log_mean * log_mean, sigma2);
    assert_true(fabs(mean - 1.0) < 4.0 * 0.3 / sqrt(DRAWS));
    assert_true(fabs(log_mean + 0.5 * sigma2) < 4.0 * sqrt(sigma2 / DRAWS));
    assert_true(fabs(log_sum2 / DRAWS - log_mean * log_mean - sigma2) < 4.0 * sigma2 * sqrt(2.0 / DRAWS));
    assert_true(fabs(c_sum / DRAWS - 1.0) < 4.0 * 0.5 / sqrt(DRAWS));
    /* the same stream draws the same soil; another cell, another one */
    tt_terrain a, b;
    tt_cell_draw(sand, &spread, 3, &a, &err);
    tt_cell_draw(sand, &spread, 3, &b, &err);
    assert_memory_equal(&a, &b, sizeof a);
    spread.cell = 8;
    tt_cell_draw(sand, &spread, 3, &b, &err);
    assert_true(a.kphi != b.kphi);
    /* normal draws of a wide scatter stay inside the range (0, 5] of n: drawn again */
    double cv_n[TT_TERRAIN_PARAM_MAX] = {0};
    cv_n[index_of("n")] = 1.0;
    const tt_cell_spread wide = {cv_n, 0, 1, 1};
    int low = 0;
    for (int k = 0; k < 2000; ++k) {
        tt_terrain d;
        assert_int_equal(tt_cell_draw(sand, &wide, (uint64_t)k, &d, &err), TT_OK);
        assert_true(d.n > 0.0 && d.n <= 5.0);
        low += d.n < sand->n;
    }
    assert_true(low > 600 && low < 1000); /* truncated below: fewer than half under the value */
    cv_n[index_of("n")] = -0.1;
    tt_terrain d;
    assert_int_equal(tt_cell_draw(sand, &wide, 0, &d, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "coefficient of variation of n"));
    tt_terrain_library_free(&lib);
}

/* The rule written out here from the load balance and the largest pull. */
static int rule(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model, const tt_cell_vehicle *v,
                double slope)
{
    tt_sinkage s;
    tt_error err;
    if (tt_sinkage_solve(soil, tyre, model, v->weight * cos(slope), v->slip, 0.0, &s, &err) != TT_OK)
        return TT_CELL_IMMOBILISED;
    const double grade = v->weight * sin(slope);
    if (s.contact.DP > 0.0 && s.contact.DP >= grade)
        return TT_CELL_GO;
    double pull, slip;
    int evaluations;
    if (tt_max_drawbar_pull(soil, tyre, model, v->weight * cos(slope), v->slip_max, &pull, &slip, NULL,
                            &evaluations, &err) != TT_OK || !(pull > 0.0))
        return TT_CELL_NO_PULL;
    return pull >= grade ? TT_CELL_GO : TT_CELL_TOO_STEEP;
}

static void the_rule_follows_from_its_parts(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    tt_model model = tt_model_stage(TT_STAGE_PNEUMATIC);
    model.pneumatic = 0;
    const tt_cell_vehicle v = {5493.6, 0.2, 0.9};
    const char *const names[] = {"LETE sand", "Dry sand", "Heavy clay 1", "Sandy loam 4", "Snow 2"};
    for (size_t t = 0; t < sizeof names / sizeof *names; ++t) {
        const tt_terrain *soil = test_terrain(&lib, names[t]);
        tt_cell graded;
        tt_error err;
        assert_int_equal(tt_cell_eval(soil, &tyre, &model, &v, 0.0, 1, &graded, &err), TT_OK);
        printf("  %-13s gradeability %.3f deg, level DP/W %.4f\n", names[t], graded.gradeability / DEG,
               graded.max_dp_over_w);
        for (double deg = 0.0; deg <= 40.0; deg += 2.5) {
            tt_cell c;
            assert_int_equal(tt_cell_eval(soil, &tyre, &model, &v, deg * DEG, 0, &c, &err), TT_OK);
            assert_int_equal(c.reason, rule(soil, &tyre, &model, &v, deg * DEG));
            tt_cell g;
            assert_int_equal(tt_cell_eval(soil, &tyre, &model, &v, deg * DEG, 1, &g, &err), TT_OK);
            assert_int_equal(g.carried, c.carried);
            assert_double_equal(g.sinkage, c.sinkage, 0.0);
            if (fabs(deg * DEG - graded.gradeability) > 0.01) /* the two rules away from the gradeability */
                assert_int_equal(g.reason, c.reason);
        }
    }
    tt_terrain_library_free(&lib);
}

static void bad_vehicles_are_refused_and_bad_soils_a_status(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_stage(TT_STAGE_WONG_REECE);
    const tt_terrain *sand = test_terrain(&lib, "LETE sand");
    tt_cell c;
    tt_error err;
    const tt_cell_vehicle heavy = {-1.0, 0.2, 0.9}, skidding = {5e3, 0.95, 0.9}, fine = {5e3, 0.2, 0.9};
    assert_int_equal(tt_cell_eval(sand, &tyre, &model, &heavy, 0.0, 0, &c, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "weight = -1"));
    assert_int_equal(tt_cell_eval(sand, &tyre, &model, &skidding, 0.0, 0, &c, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "slip = 0.95"));
    assert_int_equal(tt_cell_eval(sand, &tyre, &model, &fine, 1.6, 0, &c, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "slope = 1.6"));
    tt_terrain bad = *sand;
    bad.phi = 2.0;
    assert_int_equal(tt_cell_eval(&bad, &tyre, &model, &fine, 0.1, 1, &c, &err), TT_OK);
    assert_int_equal(c.reason, TT_CELL_BAD_SOIL);
    assert_int_equal(c.carried, 0);
    assert_non_null(strstr(err.message, "phi"));
    tt_terrain_library_free(&lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(draws_have_the_stated_mean_and_scatter),
        cmocka_unit_test(the_rule_follows_from_its_parts),
        cmocka_unit_test(bad_vehicles_are_refused_and_bad_soils_a_status),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

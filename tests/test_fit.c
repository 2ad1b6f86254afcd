/* Calibration (terratyre/fit.h): recovery of known parameters from the
 * model's own data with noise (1-sigma coverage over 200 repeats), exact
 * recovery from a bad start, the bands against the delta method in closed
 * form, bootstrap and cross-validation, and refused problems. */
#include <stdio.h>
#include <stdlib.h>

#include "test_support.h"

#include "terratyre/fit.h"

#define REPEATS 200

/* The test's own noise: xorshift64* and Box-Muller. */
static double noise(uint64_t *s)
{
    double u[2];
    for (int k = 0; k < 2; ++k) {
        *s ^= *s >> 12;
        *s ^= *s << 25;
        *s ^= *s >> 27;
        u[k] = ((double)((*s * 0x2545F4914F6CDD1Dull) >> 11) + 0.5) * 0x1.0p-53;
    }
    return sqrt(-2.0 * log(u[0])) * cos(2.0 * M_PI * u[1]);
}

static tt_terrain dry_sand(void)
{
    tt_terrain s;
    memset(&s, 0, sizeof s);
    s.law = TT_LAW_BEKKER;
    s.n = 1.1;
    s.kc = 990.0;
    s.kphi = 1.5284e6;
    s.c = 1040.0;
    s.phi = 28.0 * M_PI / 180.0;
    s.K = 0.025;
    s.k0 = 5e6;
    s.Au = 2e8;
    s.c1 = 0.43;
    s.c2 = 0.32;
    s.n2 = NAN;
    return s;
}

/* Plate rows: three widths loading 5..50 mm, two unloading branches. */
static size_t plate_rows(tt_fit_row *rows, const tt_terrain *truth, double sigma, uint64_t *rng, const void *ctx)
{
    (void)ctx;
    size_t n = 0;
    const double widths[3] = {0.05, 0.1, 0.2};
    tt_fit_problem p = tt_fit_problem_default();
    for (int w = 0; w < 3; ++w)
        for (int k = 1; k <= 10; ++k) {
            rows[n] = tt_fit_row_empty(TT_FIT_PLATE);
            rows[n].width = widths[w];
            rows[n].sinkage = 0.005 * k;
            rows[n].group = w;
            ++n;
        }
    for (int u = 0; u < 2; ++u)
        for (int k = 1; k <= 5; ++k) {
            rows[n] = tt_fit_row_empty(TT_FIT_PLATE);
            rows[n].width = 0.1;
            rows[n].unload_from = 0.03 + 0.01 * u;
            rows[n].sinkage = rows[n].unload_from - 0.0005 * k;
            rows[n].group = 3 + u;
            ++n;
        }
    for (size_t i = 0; i < n; ++i) {
        double pred[TT_TARGET_COUNT];
        assert_int_equal(tt_fit_predict(&p, truth, &rows[i], pred, NULL), TT_OK);
        rows[i].measured[TT_TARGET_PRESSURE] = pred[TT_TARGET_PRESSURE] + (rng ? sigma * noise(rng) : 0.0);
        rows[i].sigma[TT_TARGET_PRESSURE] = sigma;
    }
    return n;
}

/* Shear-box rows: three normal stresses, j = 1..45 mm. */
static size_t shear_rows(tt_fit_row *rows, const tt_terrain *truth, double sigma, uint64_t *rng, const void *ctx)
{
    (void)ctx;
    size_t n = 0;
    tt_fit_problem p = tt_fit_problem_default();
    for (int s = 0; s < 3; ++s)
        for (int k = 0; k < 12; ++k) {
            tt_fit_row *r = &rows[n++];
            *r = tt_fit_row_empty(TT_FIT_SHEAR);
            r->normal = 1e4 * (1 << s);
            r->displacement = 0.001 + 0.004 * k;
            r->group = s;
            double pred[TT_TARGET_COUNT];
            assert_int_equal(tt_fit_predict(&p, truth, r, pred, NULL), TT_OK);
            r->measured[TT_TARGET_SHEAR] = pred[TT_TARGET_SHEAR] + (rng ? sigma * noise(rng) : 0.0);
            r->sigma[TT_TARGET_SHEAR] = sigma;
        }
    return n;
}

/* Single-wheel rows of the rigid Wong-Reece wheel at 10 slips, two loads:
 * drawbar pull and sinkage measured. */
static size_t wheel_rows(tt_fit_row *rows, const tt_fit_problem *p, const tt_terrain *truth, double sigma_dp,
                         double sigma_z, uint64_t *rng)
{
    size_t n = 0;
    for (int l = 0; l < 2; ++l)
        for (int k = 0; k < 10; ++k) {
            tt_fit_row *r = &rows[n++];
            *r = tt_fit_row_empty(TT_FIT_WHEEL);
            r->slip = -0.45 + 0.15 * k;
            r->load = 3000.0 + 2000.0 * l;
            r->group = k;
            double pred[TT_TARGET_COUNT];
            assert_int_equal(tt_fit_predict(p, truth, r, pred, NULL), TT_OK);
            r->measured[TT_TARGET_DP] = pred[TT_TARGET_DP] + (rng ? sigma_dp * noise(rng) : 0.0);
            r->sigma[TT_TARGET_DP] = sigma_dp;
            r->measured[TT_TARGET_SINKAGE] = pred[TT_TARGET_SINKAGE] + (rng ? sigma_z * noise(rng) : 0.0);
            r->sigma[TT_TARGET_SINKAGE] = sigma_z;
        }
    return n;
}

static tt_fit_problem wheel_problem(void)
{
    tt_fit_problem p = tt_fit_problem_default();
    p.tyre = tt_tyre_default();
    p.model = tt_model_stage(TT_STAGE_WONG_REECE);
    return p;
}

/* Fits REPEATS noisy copies and counts how often each parameter's 1-sigma
 * interval covers the truth: about 68 % (binomial sd 3.3 % at 200). */
static void coverage(tt_fit_problem *p, const tt_terrain *truth, tt_fit_row *rows,
                     size_t (*make)(tt_fit_row *, const tt_terrain *, double, uint64_t *, const void *),
                     double sigma, const char *what)
{
    uint64_t rng = 0x9E3779B97F4A7C15ull;
    int covered[TT_FIT_MAX_PARAMS] = {0};
    for (int rep = 0; rep < REPEATS; ++rep) {
        p->row_count = make(rows, truth, sigma, &rng, p);
        p->rows = rows;
        tt_fit_result r;
        tt_error err;
        const tt_status st = tt_fit_run(p, &r, &err);
        if (st != TT_OK)
            fail_msg("%s repeat %d: %s %s", what, rep, tt_status_name(st), st < 0 ? err.message : r.message);
        for (int j = 0; j < p->param_count; ++j) {
            size_t count;
            const tt_param_info *table = tt_terrain_params(&count);
            const tt_param_info *info = tt_param_find(table, count, p->params[j]);
            covered[j] += fabs(r.value[j] - tt_param_get(info, truth)) <= r.std_error[j];
        }
    }
    for (int j = 0; j < p->param_count; ++j) {
        const double f = (double)covered[j] / REPEATS;
        printf("# %s: %s covered by its 1-sigma interval in %.1f %% of %d fits\n", what, p->params[j], 100.0 * f,
               REPEATS);
        assert_true(f >= 0.60 && f <= 0.76);
    }
}

static void plate_recovery(void **state)
{
    (void)state;
    const tt_terrain truth = dry_sand();
    tt_fit_row rows[64];
    tt_fit_problem p = tt_fit_problem_default();
    p.start = truth;
    p.start.n = 0.9;
    p.start.kc = 3000.0;
    p.start.kphi = 1e6;
    p.start.k0 = 1e7;
    p.start.Au = 1e8;
    const char *keys[] = {"n", "kc", "kphi", "k0", "Au"};
    memcpy(p.params, keys, sizeof keys);
    p.param_count = 5;
    p.starts = 1;
    coverage(&p, &truth, rows, plate_rows, 500.0, "plate");
}

static void shear_recovery(void **state)
{
    (void)state;
    const tt_terrain truth = dry_sand();
    tt_fit_row rows[64];
    tt_fit_problem p = tt_fit_problem_default();
    p.start = truth;
    p.start.c = 3000.0;
    p.start.phi = 0.4;
    p.start.K = 0.01;
    const char *keys[] = {"c", "phi", "K"};
    memcpy(p.params, keys, sizeof keys);
    p.param_count = 3;
    p.starts = 1;
    coverage(&p, &truth, rows, shear_rows, 200.0, "shear box");
}

static size_t wheel_make(tt_fit_row *rows, const tt_terrain *truth, double sigma, uint64_t *rng, const void *ctx)
{
    return wheel_rows(rows, ctx, truth, sigma, 2e-4, rng);
}

static void wheel_recovery(void **state)
{
    (void)state;
    tt_terrain truth = dry_sand();
    tt_fit_row rows[64];
    tt_fit_problem p = wheel_problem();
    p.start = truth;
    p.start.n = 1.0;
    p.start.kphi = 2e6;
    p.start.K = 0.015;
    const char *keys[] = {"n", "kphi", "K"};
    memcpy(p.params, keys, sizeof keys);
    p.param_count = 3;
    p.starts = 1;
    coverage(&p, &truth, rows, wheel_make, 20.0, "single wheel");
}

/* Exact data from a start a factor 3 off, six wheel parameters plus the
 * plate and shear box together: the multistart finds the truth. */
static void exact_data_from_a_bad_start(void **state)
{
    (void)state;
    const tt_terrain truth = dry_sand();
    tt_fit_row rows[160];
    tt_fit_problem p = wheel_problem();
    size_t n = wheel_rows(rows, &p, &truth, 5.0, 1e-4, NULL);
    n += plate_rows(rows + n, &truth, 500.0, NULL, NULL);
    n += shear_rows(rows + n, &truth, 200.0, NULL, NULL);
    for (size_t i = 20; i < n; ++i)
        rows[i].group += 100 * (i >= 20 + 40 ? 2 : 1);
    p.rows = rows;
    p.row_count = n;
    p.start = truth;
    p.start.n = 0.5;
    p.start.kc = 3000.0;
    p.start.kphi = 5e6;
    p.start.c = 3000.0;
    p.start.phi = 0.2;
    p.start.K = 0.07;
    const char *keys[] = {"n", "kc", "kphi", "c", "phi", "K"};
    memcpy(p.params, keys, sizeof keys);
    p.param_count = 6;
    tt_fit_result r;
    tt_error err;
    assert_int_equal(tt_fit_run(&p, &r, &err), TT_OK);
    const double want[6] = {truth.n, truth.kc, truth.kphi, truth.c, truth.phi, truth.K};
    for (int j = 0; j < 6; ++j)
        assert_double_equal(r.value[j], want[j], 1e-5 * fabs(want[j]));
    assert_true(r.chi2 < 1e-6);
    assert_true(r.starts_agreeing >= 1 && r.starts_run == 8);
    assert_int_equal(r.residual_count, 40 + 40 + 36);

    /* leaving a group out of exact data still predicts it exactly */
    double *cv = malloc(sizeof(double) * n * TT_TARGET_COUNT), rmse[TT_TARGET_COUNT];
    assert_non_null(cv);
    int unpredicted = -1;
    assert_int_equal(tt_fit_cross_validate(&p, &r, cv, rmse, &unpredicted, &err), TT_OK);
    assert_int_equal(unpredicted, 0);
    assert_true(rmse[TT_TARGET_DP] < 1e-3 && rmse[TT_TARGET_PRESSURE] < 1e-2 && rmse[TT_TARGET_SHEAR] < 1e-2);
    for (size_t i = 0; i < n; ++i)
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            assert_int_equal(isnan(cv[i * TT_TARGET_COUNT + t]), isnan(rows[i].measured[t]));
    free(cv);
}

/* The bootstrap's spread and the Jacobian's standard errors agree on a
 * well-posed fit (within 30 % at 300 resamples).  The pairs bootstrap
 * assumes rows drawn at random, so the shear tests here are at random
 * normal stresses and displacements (on a three-level design it
 * overstates the friction angle's error by 1.6 times). */
static void bootstrap_agrees_with_the_jacobian(void **state)
{
    (void)state;
    const tt_terrain truth = dry_sand();
    tt_fit_row rows[64];
    uint64_t rng = 7;
    tt_fit_problem p = tt_fit_problem_default();
    for (int i = 0; i < 60; ++i) {
        rows[i] = tt_fit_row_empty(TT_FIT_SHEAR);
        rows[i].normal = 5e3 + 35e3 * (0.5 + 0.5 * erf(noise(&rng) / sqrt(2.0)));
        rows[i].displacement = 0.001 + 0.044 * (0.5 + 0.5 * erf(noise(&rng) / sqrt(2.0)));
        rows[i].group = i;
        double pred[TT_TARGET_COUNT];
        assert_int_equal(tt_fit_predict(&p, &truth, &rows[i], pred, NULL), TT_OK);
        rows[i].measured[TT_TARGET_SHEAR] = pred[TT_TARGET_SHEAR] + 200.0 * noise(&rng);
        rows[i].sigma[TT_TARGET_SHEAR] = 200.0;
    }
    p.rows = rows;
    p.row_count = 60;
    p.start = truth;
    const char *keys[] = {"c", "phi", "K"};
    memcpy(p.params, keys, sizeof keys);
    p.param_count = 3;
    tt_fit_result r;
    tt_error err;
    assert_int_equal(tt_fit_run(&p, &r, &err), TT_OK);
    double boot[TT_FIT_MAX_PARAMS];
    int failed = -1;
    assert_int_equal(tt_fit_bootstrap(&p, &r, 300, boot, &failed, &err), TT_OK);
    assert_int_equal(failed, 0);
    for (int j = 0; j < 3; ++j) {
        printf("# bootstrap %s: %.4g against %.4g from the Jacobian\n", keys[j], boot[j], r.std_error[j]);
        assert_true(boot[j] > 0.7 * r.std_error[j] && boot[j] < 1.3 * r.std_error[j]);
    }
    /* the correlation matrix is one: symmetric, unit diagonal, within [-1, 1] */
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            assert_double_equal(r.correlation[a * 3 + b], r.correlation[b * 3 + a], 1e-12);
            assert_true(fabs(r.correlation[a * 3 + b]) <= 1.0 + 1e-12);
        }
}

/* The band of a shear stress against the delta method in closed form:
 * tau = (c + s tan phi)(1 - exp(-j/K)). */
static void band_matches_the_delta_method(void **state)
{
    (void)state;
    const tt_terrain soil = dry_sand();
    tt_fit_row row = tt_fit_row_empty(TT_FIT_SHEAR);
    row.normal = 2e4;
    row.displacement = 0.01;
    const char *keys[] = {"c", "phi", "K"};
    const double sd[3] = {150.0, 0.02, 0.003}, rho_c_phi = -0.6;
    double cov[9] = {sd[0] * sd[0], rho_c_phi * sd[0] * sd[1], 0, rho_c_phi * sd[0] * sd[1], sd[1] * sd[1], 0,
                     0, 0, sd[2] * sd[2]};
    const double e = exp(-row.displacement / soil.K), strength = soil.c + row.normal * tan(soil.phi);
    const double g[3] = {1.0 - e, row.normal / (cos(soil.phi) * cos(soil.phi)) * (1.0 - e),
                         -strength * e * row.displacement / (soil.K * soil.K)};
    double var = 0.0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            var += g[a] * cov[a * 3 + b] * g[b];
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    tt_fit_band band;
    tt_error err;
    assert_int_equal(tt_fit_band_predict(&soil, &tyre, &model, keys, 3, cov, &row, 0, 1, &band, &err), TT_OK);
    assert_double_equal(band.std[TT_TARGET_SHEAR], sqrt(var), 2e-3 * sqrt(var));
    assert_double_equal(band.upper[TT_TARGET_SHEAR] - band.value[TT_TARGET_SHEAR], 1.96 * sqrt(var),
                        3e-3 * sqrt(var));
    assert_true(isnan(band.std[TT_TARGET_DP]));
    /* sampled: the spread within 3 % at 20 000 draws, the band about the value */
    assert_int_equal(tt_fit_band_predict(&soil, &tyre, &model, keys, 3, cov, &row, 20000, 1, &band, &err), TT_OK);
    assert_int_equal(band.samples + band.failed, 20000);
    assert_double_equal(band.std[TT_TARGET_SHEAR], sqrt(var), 0.03 * sqrt(var));
    assert_true(band.lower[TT_TARGET_SHEAR] < band.value[TT_TARGET_SHEAR] &&
                band.upper[TT_TARGET_SHEAR] > band.value[TT_TARGET_SHEAR]);
}

static void refused(tt_fit_problem *p, const char *expect)
{
    tt_fit_result r;
    tt_error err;
    const tt_status st = tt_fit_run(p, &r, &err);
    if (st >= 0 || !strstr(err.message, expect))
        fail_msg("expected an error with '%s', got %s: %s", expect, tt_status_name(st), st < 0 ? err.message : "");
}

static void bad_problems_are_refused(void **state)
{
    (void)state;
    const tt_terrain truth = dry_sand();
    tt_fit_row rows[64];
    tt_fit_problem p = tt_fit_problem_default();
    p.rows = rows;
    p.row_count = shear_rows(rows, &truth, 200.0, NULL, NULL);
    p.start = truth;
    const char *keys[] = {"c", "phi", "K"};
    memcpy(p.params, keys, sizeof keys);
    p.param_count = 3;

    p.row_count = 1;
    refused(&p, "1 measured values for 3 parameters");
    p.row_count = 36;
    p.params[2] = "k1";
    refused(&p, "does not read k1");
    p.params[2] = "stiffness";
    refused(&p, "'stiffness' is not a terrain parameter");
    p.params[2] = "phi";
    refused(&p, "phi is listed twice");
    p.params[2] = "K";
    p.lower[0] = 5e3;
    p.upper[0] = 4e3;
    refused(&p, "the bounds of c");
    p.lower[0] = p.upper[0] = NAN;
    rows[5].measured[TT_TARGET_SHEAR] = NAN;
    rows[5].line = 17;
    refused(&p, "line 17: the row has no measured value");
    rows[5].measured[TT_TARGET_SHEAR] = 1e3;
    rows[5].sigma[TT_TARGET_SHEAR] = 0.0;
    refused(&p, "line 17: shear = 1000 with sigma 0");
    rows[5].sigma[TT_TARGET_SHEAR] = 1.0;
    rows[5].measured[TT_TARGET_DP] = 3.0;
    refused(&p, "a shear row cannot be fitted to DP");
    rows[5].measured[TT_TARGET_DP] = NAN;
    rows[5].displacement = -1.0;
    refused(&p, "displacement -1 m");
    rows[5].displacement = 0.01;

    tt_fit_row wheel = tt_fit_row_empty(TT_FIT_WHEEL);
    wheel.slip = 0.2;
    wheel.load = 3000.0;
    wheel.sinkage = 0.02;
    wheel.measured[TT_TARGET_DP] = 100.0;
    tt_error err;
    assert_int_equal(tt_fit_row_check(&wheel, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "either a load or a hub sinkage"));
    wheel.sinkage = NAN;
    wheel.slip = 1.5;
    assert_int_equal(tt_fit_row_check(&wheel, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "slip = 1.5"));

    /* not converged: the best point, flagged, never a silent success */
    p.max_iterations = 1;
    p.starts = 1;
    p.start.c = 4000.0;
    tt_fit_result r;
    assert_int_equal(tt_fit_run(&p, &r, &err), TT_NOT_CONVERGED);
    assert_int_equal(r.converged, 0);
    assert_non_null(strstr(r.message, "iteration limit"));
    assert_true(isfinite(r.value[0]) && isfinite(r.chi2));
}

/* A wheel that the start cannot float (immobilised at every start) is an
 * error that says so, not a hang or NaN. */
static void unevaluable_start_is_an_error(void **state)
{
    (void)state;
    tt_terrain truth = dry_sand();
    tt_fit_row rows[32];
    tt_fit_problem p = wheel_problem();
    p.rows = rows;
    p.row_count = wheel_rows(rows, &p, &truth, 5.0, 1e-4, NULL);
    for (size_t i = 0; i < p.row_count; ++i)
        rows[i].load = 1e8;
    p.start = truth;
    const char *keys[] = {"K"};
    memcpy(p.params, keys, sizeof keys);
    p.param_count = 1;
    p.starts = 2;
    refused(&p, "cannot be evaluated at any of the 2 starts");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(plate_recovery),
        cmocka_unit_test(shear_recovery),
        cmocka_unit_test(wheel_recovery),
        cmocka_unit_test(exact_data_from_a_bad_start),
        cmocka_unit_test(bootstrap_agrees_with_the_jacobian),
        cmocka_unit_test(band_matches_the_delta_method),
        cmocka_unit_test(bad_problems_are_refused),
        cmocka_unit_test(unevaluable_start_is_an_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

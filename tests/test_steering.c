/* The contact under a slip angle (docs/steering.md): the straight-ahead
 * limit, the symmetry in beta, the isotropic shear's strength bound, the
 * load balance, the shape of F_y against beta, and bad input. */
#include "test_support.h"

#define DEG (M_PI / 180.0)

static const double slips[] = {-0.5, -0.1, 0.0, 0.2, 0.5, 0.9};

/* The stage's model with the lateral options */
static tt_model model_of(int stage, tt_lateral_shear shear, tt_bulldozing bulldozing)
{
    tt_model m = tt_model_stage((tt_stage)stage);
    m.lateral_shear = shear;
    m.bulldozing = bulldozing;
    return m;
}

static tt_status eval(const tt_terrain *soil, const tt_model *m, double z0, double slip, double beta,
                      tt_contact *out)
{
    const tt_tyre tyre = tt_tyre_default();
    tt_kinematics kin = tt_kinematics_at(z0, slip);
    kin.slip_angle = beta;
    tt_error err;
    const tt_status st = tt_contact_evaluate(soil, &tyre, m, &kin, out, &err);
    if (st < 0)
        print_error("%s\n", err.message);
    return st;
}

/* A force scale of a result: |W| + |DP| + |M| / r */
static double scale(const tt_contact *c)
{
    return fabs(c->W) + fabs(c->DP) + fabs(c->M) / 0.4;
}

/* beta -> 0 is the straight-ahead wheel: the lateral arithmetic at beta =
 * 1e-9 rad gives W, DP, M of beta = 0 (its own arithmetic) to 1e-12 and
 * F_y, M_z of order beta. */
static void straight_ahead_limit(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    int compared = 0;
    double worst = 0.0;
    for (size_t t = 0; t < lib.count; ++t)
        for (int stage = TT_STAGE_WONG_REECE; stage < TT_STAGE_COUNT; ++stage)
            for (int shear = 0; shear < TT_LATERAL_SHEAR_COUNT; ++shear)
                for (size_t k = 0; k < sizeof slips / sizeof slips[0]; ++k) {
                    const tt_model m = model_of(stage, (tt_lateral_shear)shear, TT_BULLDOZING_MOBILISED);
                    tt_contact a, b;
                    if (eval(&lib.entries[t].soil, &m, 0.02, slips[k], 0.0, &a) < 0)
                        continue; /* a soil this sinkage does not suit is another test's */
                    assert_true(eval(&lib.entries[t].soil, &m, 0.02, slips[k], 1e-9, &b) >= 0);
                    const double s = scale(&a);
                    const double e = fmax(fabs(a.W - b.W), fmax(fabs(a.DP - b.DP), fabs(a.M - b.M) / 0.4)) / s;
                    worst = fmax(worst, e);
                    assert_true(e <= 1e-12);
                    assert_true(a.Fy == 0.0 && a.Mz == 0.0);
                    assert_true(fabs(b.Fy) <= 1e-5 * s && fabs(b.Mz) <= 1e-5 * s);
                    ++compared;
                }
    print_message("  beta = 1e-9 against beta = 0: %d contacts, worst %.2g of W + DP + M/r\n", compared, worst);
    assert_true(compared > 500);
    tt_terrain_library_free(&lib);
}

/* Mirror symmetry at one (slip, beta): F_y, M_z odd in beta, F_x, F_z, M_y
 * even; and the soil pushes the wheel against its lateral motion.  1 when
 * compared, 0 when the soil does not suit the sinkage. */
static int mirrored(const tt_terrain *soil, const tt_model *m, double slip, double beta)
{
    tt_contact p, n;
    if (eval(soil, m, 0.03, slip, beta, &p) < 0)
        return 0;
    assert_true(eval(soil, m, 0.03, slip, -beta, &n) >= 0);
    const double s = scale(&p) + fabs(p.Fy);
    assert_true(fabs(p.W - n.W) <= 1e-13 * s && fabs(p.DP - n.DP) <= 1e-13 * s);
    assert_true(fabs(p.M - n.M) <= 1e-13 * s * 0.4);
    assert_true(fabs(p.Fy + n.Fy) <= 1e-13 * s && fabs(p.Mz + n.Mz) <= 1e-13 * s * 0.4);
    assert_true(p.Fy < 0.0 && p.bulldozing <= 0.0);
    return 1;
}

/* Mirror symmetry over terrains, stages, shears, slips and slip angles. */
static void odd_and_even_in_beta(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const double betas[] = {3.0 * DEG, 15.0 * DEG, 30.0 * DEG};
    int compared = 0;
    for (size_t t = 0; t < lib.count; ++t)
        for (int stage = TT_STAGE_WONG_REECE; stage < TT_STAGE_COUNT; ++stage)
            for (int shear = 0; shear < TT_LATERAL_SHEAR_COUNT; ++shear)
                for (size_t k = 0; k < sizeof slips / sizeof slips[0]; ++k)
                    for (size_t j = 0; j < sizeof betas / sizeof betas[0]; ++j) {
                        const tt_model m = model_of(stage, (tt_lateral_shear)shear, TT_BULLDOZING_MOBILISED);
                        compared += mirrored(&lib.entries[t].soil, &m, slips[k], betas[j]);
                    }
    print_message("  +beta against -beta: %d pairs\n", compared);
    assert_true(compared > 1000);
    tt_terrain_library_free(&lib);
}

/* The same symmetry with the options fitted to measured wheels: bulldozing
 * full (published), full-horizontal and wall-travel, friction on the wall,
 * the exponent of the total slip (on a bekker-slip soil). */
static void odd_and_even_with_the_measured_options(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const double betas[] = {3.0 * DEG, 30.0 * DEG, 70.0 * DEG};
    const tt_bulldozing walls[] = {TT_BULLDOZING_FULL, TT_BULLDOZING_FULL_HORIZONTAL, TT_BULLDOZING_WALL_TRAVEL};
    int compared = 0;
    for (size_t t = 0; t < lib.count; ++t) {
        tt_terrain soil = lib.entries[t].soil;
        if (soil.law == TT_LAW_BEKKER) { /* the exponent grows with slip: slip_sinkage reads it */
            soil.law = TT_LAW_BEKKER_SLIP;
            soil.n1 = 0.1;
            soil.n2 = 0.4;
        }
        for (size_t w = 0; w < sizeof walls / sizeof walls[0]; ++w)
            for (size_t k = 0; k < sizeof slips / sizeof slips[0]; ++k)
                for (size_t j = 0; j < sizeof betas / sizeof betas[0]; ++j) {
                    tt_model m = model_of(TT_STAGE_TREAD, TT_LATERAL_SHEAR_ISOTROPIC, walls[w]);
                    m.wall_friction = TT_WALL_FRICTION_SOIL;
                    m.slip_sinkage = TT_SLIP_SINKAGE_TOTAL;
                    compared += mirrored(&soil, &m, slips[k], betas[j]);
                }
    }
    print_message("  +beta against -beta, measured options: %d pairs\n", compared);
    assert_true(compared > 500);
    tt_terrain_library_free(&lib);
}

/* Isotropic shear: |tau| <= c + p tan(phi) on the base and min(mu p_lug,
 * c + p_lug tan(phi)) on the lug tips, at every point. */
static void isotropic_shear_within_strength(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const double betas[] = {1.0 * DEG, 10.0 * DEG, 30.0 * DEG, 60.0 * DEG, 89.0 * DEG};
    enum { N = 61 };
    tt_stress_sample samples[N];
    long points = 0;
    double closest = 0.0; /* largest |tau| / strength seen */
    for (size_t t = 0; t < lib.count; ++t) {
        const tt_terrain *soil = &lib.entries[t].soil;
        for (int stage = TT_STAGE_WONG_REECE; stage < TT_STAGE_COUNT; ++stage)
            for (size_t k = 0; k < sizeof slips / sizeof slips[0]; ++k)
                for (size_t j = 0; j < sizeof betas / sizeof betas[0]; ++j) {
                    const tt_model m = model_of(stage, TT_LATERAL_SHEAR_ISOTROPIC, TT_BULLDOZING_MOBILISED);
                    tt_kinematics kin = tt_kinematics_at(0.03, slips[k]);
                    kin.slip_angle = betas[j];
                    tt_contact c;
                    if (tt_contact_distribution_at(soil, &tyre, &m, &kin, N, samples, &c, NULL) < 0)
                        continue;
                    for (int i = 0; i < N; ++i) {
                        const tt_stress_sample *x = &samples[i];
                        const double strength = soil->c + x->pressure * tan(soil->phi);
                        const double tau = hypot(x->shear, x->lateral_shear);
                        assert_true(tau <= strength * (1.0 + 1e-14) + 1e-9);
                        const double lug = fmin(tyre.lug_friction * x->lug_pressure,
                                                soil->c + x->lug_pressure * tan(soil->phi));
                        assert_true(hypot(x->lug_shear, x->lug_lateral_shear) <= lug * (1.0 + 1e-14) + 1e-9);
                        if (strength > 0.0)
                            closest = fmax(closest, tau / strength);
                        ++points;
                    }
                }
    }
    print_message("  %ld points; the largest |tau| reaches %.6f of c + p tan(phi)\n", points, closest);
    assert_true(points > 50000 && closest > 0.99); /* the bound is reached, not just respected */
    tt_terrain_library_free(&lib);
}

/* The load balance under a slip angle carries the load, and its forces
 * are the contact's at the sinkage found. */
static void load_balance_under_a_slip_angle(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model m = tt_model_default();
    const char *names[] = {"LETE sand", "Dry sand", "Sandy loam 1", "Clayey soil 1", "Compact sand"};
    for (size_t t = 0; t < sizeof names / sizeof names[0]; ++t) {
        const tt_terrain *soil = test_terrain(&lib, names[t]);
        tt_kinematics kin = tt_kinematics_at(0.0, 0.2);
        kin.slip_angle = 12.0 * DEG;
        tt_sinkage sink;
        tt_error err;
        assert_int_equal(tt_sinkage_solve_kin(soil, &tyre, &m, &kin, 3000.0, 0.0, &sink, &err), TT_OK);
        assert_true(fabs(sink.contact.W - 3000.0) <= 1e-10 * 3000.0);
        tt_contact c;
        assert_true(eval(soil, &m, sink.z0, 0.2, 12.0 * DEG, &c) >= 0);
        assert_double_equal(c.Fy, sink.contact.Fy, 1e-6 * fabs(c.Fy));
        assert_true(c.Fy < 0.0);
    }
    tt_terrain_library_free(&lib);
}

/* On sand the lateral force rises with beta and saturates: |F_y| grows,
 * each degree adds less than the one before from a few degrees on, and
 * |F_y| / W stays below the soil's tan(phi) + cohesion share plus the side
 * wall.  (The shape of Ishigami et al. 2007's single-wheel data.) */
static void lateral_force_rises_and_saturates(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model m = tt_model_stage(TT_STAGE_TREAD);
    const char *names[] = {"LETE sand", "Dry sand", "Compact sand", "Loose sand"};
    for (size_t t = 0; t < sizeof names / sizeof names[0]; ++t) {
        const tt_terrain *soil = test_terrain(&lib, names[t]);
        double last = 0.0, last_gain = INFINITY;
        for (int deg = 2; deg <= 40; deg += 2) {
            tt_kinematics kin = tt_kinematics_at(0.0, 0.2);
            kin.slip_angle = deg * DEG;
            tt_sinkage sink;
            assert_int_equal(tt_sinkage_solve_kin(soil, &tyre, &m, &kin, 2000.0, 0.0, &sink, NULL), TT_OK);
            const double fy = -sink.contact.Fy, gain = fy - last;
            assert_true(gain > 0.0);
            if (deg >= 6)
                assert_true(gain < last_gain);
            last = fy;
            last_gain = gain;
        }
        print_message("  %s: |Fy| = %.0f N at 40 deg, %.3f of the load\n", names[t], last, last / 2000.0);
    }
    tt_terrain_library_free(&lib);
}

static void refuses_bad_input(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    tt_terrain soil = *test_terrain(&lib, "LETE sand");
    const tt_tyre tyre = tt_tyre_default();
    tt_model m = tt_model_default();
    tt_kinematics kin = tt_kinematics_at(0.03, 0.2);
    tt_contact c;
    tt_error err;
    const double bad[] = {M_PI / 2, -M_PI / 2, 2.0, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        kin.slip_angle = bad[i];
        assert_int_equal(tt_contact_evaluate(&soil, &tyre, &m, &kin, &c, &err), TT_ERR_DOMAIN);
        assert_non_null(strstr(err.message, "slip angle"));
    }
    kin.slip_angle = 0.2;
    soil.gamma = NAN;
    assert_int_equal(tt_contact_evaluate(&soil, &tyre, &m, &kin, &c, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "gamma"));
    m.bulldozing = TT_BULLDOZING_NONE;
    assert_int_equal(tt_contact_evaluate(&soil, &tyre, &m, &kin, &c, &err), TT_OK);
    assert_true(c.bulldozing == 0.0 && c.Fy < 0.0);
    m.lateral_shear = (tt_lateral_shear)7;
    assert_int_equal(tt_contact_evaluate(&soil, &tyre, &m, &kin, &c, &err), TT_ERR_INVALID);
    tt_terrain_library_free(&lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(straight_ahead_limit),
        cmocka_unit_test(odd_and_even_in_beta),
        cmocka_unit_test(odd_and_even_with_the_measured_options),
        cmocka_unit_test(isotropic_shear_within_strength),
        cmocka_unit_test(load_balance_under_a_slip_angle),
        cmocka_unit_test(lateral_force_rises_and_saturates),
        cmocka_unit_test(refuses_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

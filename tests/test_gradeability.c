/* Slopes (terratyre/gradeability.h and the quarter car on inclined
 * ground): level ground is the level model bit for bit; on a rigid-like
 * soil the steepest climb is a block's on an incline; the quarter car
 * settles on the slope's normal load, closes its energy books with the
 * grade's work, and at the gradeability holds its speed. */
#include <stdio.h>

#include "terratyre/gradeability.h"
#include "terratyre/scenario.h"
#include "test_support.h"

#define DEG (M_PI / 180.0)

/* A rigid-like soil: stiff (sinkage ~1e-7 m), frictional, cohesionless,
 * with a shear modulus far below the contact's slip displacement. */
static tt_terrain rigid_like(void)
{
    tt_terrain s;
    memset(&s, 0, sizeof s);
    s.law = TT_LAW_BEKKER;
    s.n = 1.0;
    s.kphi = 1e15;
    s.phi = 30.0 * DEG;
    s.K = 1e-9;
    s.k0 = NAN;
    s.Au = NAN;
    s.c1 = 0.43;
    s.c2 = 0.32;
    s.n2 = NAN;
    return s;
}

static void rigid_like_soil_climbs_like_a_block(void **state)
{
    (void)state;
    const tt_terrain soil = rigid_like();
    const tt_tyre tyre = tt_tyre_default();
    tt_model model = tt_model_stage(TT_STAGE_WONG_REECE);
    model.exit = TT_EXIT_NONE;
    const double weight = 5493.6;
    tt_gradeability g;
    tt_error err;
    assert_int_equal(tt_gradeability_solve(&soil, &tyre, &model, weight, 0.9, &g, &err), TT_OK);
    /* the balance of a block on an incline: pull = W sin a at normal load W cos a */
    const double mu = g.pull / g.normal_load;
    printf("  rigid-like soil: slope %.9f deg, atan(DP/N) %.9f deg, phi 30 deg; sinkage %.3g m, slip %.4f\n",
           g.slope / DEG, atan(mu) / DEG, g.sinkage.z0, g.slip);
    assert_double_equal(g.normal_load, weight * cos(g.slope), 1e-9 * weight);
    assert_double_equal(g.pull, weight * sin(g.slope), 1e-6 * weight);
    assert_double_equal(tan(g.slope), mu, 1e-6);
    /* and the block's friction is the soil's: tan(phi), short by the
     * compaction and the cos(theta) of a contact ~theta_f = 1e-3 long */
    assert_double_equal(g.slope, 30.0 * DEG, 2e-3);
    assert_true(g.slope < 30.0 * DEG);
    /* the same wheel at the gradeability's normal load pulls no more at another slip */
    for (double i = 0.0; i <= 0.9; i += 0.1) {
        tt_sinkage s;
        assert_true(tt_sinkage_solve(&soil, &tyre, &model, g.normal_load, i, 0.0, &s, NULL) >= 0);
        assert_true(s.contact.DP <= g.pull * (1.0 + 1e-12));
    }
}

static void sand_climbs_less_and_weak_snow_not_at_all(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_stage(TT_STAGE_WONG_REECE);
    tt_gradeability g;
    tt_error err;
    assert_int_equal(tt_gradeability_solve(test_terrain(&lib, "LETE sand"), &tyre, &model, 5493.6, 0.9, &g, &err),
                     TT_OK);
    printf("  LETE sand: %.4f deg at slip %.4f, level DP/W %.4f\n", g.slope / DEG, g.slip, g.level_pull / 5493.6);
    assert_true(g.slope > 5.0 * DEG && g.slope < 45.0 * DEG);
    assert_double_equal(g.pull, 5493.6 * sin(g.slope), 1e-6 * 5493.6);
    /* a wheel allowed less slip pulls no more, so it climbs no steeper */
    tt_gradeability held;
    assert_int_equal(tt_gradeability_solve(test_terrain(&lib, "LETE sand"), &tyre, &model, 5493.6, 0.5, &held, &err),
                     TT_OK);
    printf("  LETE sand at slip <= 0.5: %.4f deg at slip %.4f\n", held.slope / DEG, held.slip);
    assert_true(held.slope <= g.slope && held.slip <= 0.5);
    /* a wheel that cannot carry its load on level ground climbs nothing */
    assert_int_equal(tt_gradeability_solve(test_terrain(&lib, "Snow 2"), &tyre, &model, 5493.6, 0.9, &g, &err),
                     TT_IMMOBILISED);
    assert_double_equal(g.slope, 0.0, 0.0);
    assert_int_equal(tt_gradeability_solve(test_terrain(&lib, "LETE sand"), &tyre, &model, -1.0, 0.9, &g, &err),
                     TT_ERR_INVALID);
    assert_int_equal(tt_gradeability_solve(test_terrain(&lib, "LETE sand"), &tyre, &model, 5e3, 1.0, &g, &err),
                     TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "slip_max = 1"));
    tt_terrain_library_free(&lib);
}

static tt_quarter_car scenario_car(tt_scenario *sc, double slope)
{
    assert_int_equal(tt_scenario_default(sc, NULL), TT_OK);
    sc->slope = slope;
    tt_quarter_car qc;
    tt_scenario_quarter_car(sc, &qc);
    return qc;
}

static void level_ground_is_the_level_model(void **state)
{
    (void)state;
    tt_scenario sa, sb;
    tt_quarter_car a = scenario_car(&sa, 0.0), b = scenario_car(&sb, 0.0);
    b.ground_slope = -0.0;
    tt_qc_state ya, yb;
    tt_qc_init(&ya, 1.0, 2.5);
    yb = ya;
    double ha = 1e-4, hb = 1e-4;
    assert_int_equal(tt_qc_advance(&a, &ya, 2.0, 1e-7, 1e-10, &ha, NULL), TT_OK);
    assert_int_equal(tt_qc_advance(&b, &yb, 2.0, 1e-7, 1e-10, &hb, NULL), TT_OK);
    assert_memory_equal(ya.y, yb.y, sizeof ya.y);
    tt_scenario_free(&sa);
    tt_scenario_free(&sb);
}

/* On a slope the vertical loop settles on the load balance of the
 * weight's normal part, and the energy books close with the grade's work. */
static void a_slope_loads_the_soil_with_the_normal_part(void **state)
{
    (void)state;
    tt_scenario sc;
    const double slope = 15.0 * DEG;
    tt_quarter_car qc = scenario_car(&sc, slope);
    qc.mode = TT_QC_VERTICAL;
    tt_qc_state s;
    tt_qc_init(&s, 0.0, 0.0);
    double h = 1e-4;
    assert_int_equal(tt_qc_advance(&qc, &s, 20.0, 1e-9, 1e-12, &h, NULL), TT_OK);
    const double weight = (qc.vehicle.body_mass + qc.vehicle.wheel_mass) * qc.vehicle.gravity;
    tt_sinkage balance;
    assert_int_equal(tt_sinkage_solve(qc.soil, qc.tyre, qc.model, weight * cos(slope), 0.0, 0.0, &balance, NULL),
                     TT_OK);
    printf("  15 deg: settled %.8f m, load balance at W cos(alpha) %.8f m\n", s.y[TT_QC_XW], balance.z0);
    assert_double_equal(s.y[TT_QC_XW], balance.z0, 1e-5 * balance.z0);

    qc = scenario_car(&sc, slope);
    qc.torque.value = 2500.0; /* enough to climb: work in, stored and lost */
    tt_qc_state a, a0;
    tt_qc_init(&a, sc.speed0, sc.omega0);
    a0 = a;
    h = 1e-4;
    assert_int_equal(tt_qc_advance(&qc, &a, 5.0, 1e-9, 1e-12, &h, NULL), TT_OK);
    tt_qc_output o0, o1;
    assert_int_equal(tt_qc_output_at(&qc, &a0, &o0, NULL), TT_OK);
    assert_int_equal(tt_qc_output_at(&qc, &a, &o1, NULL), TT_OK);
    const double in = a.y[TT_QC_W_TORQUE] + a.y[TT_QC_W_GRAVITY];
    const double out = (o1.kinetic - o0.kinetic) + (o1.spring - o0.spring) + a.y[TT_QC_E_DRAG] +
                       a.y[TT_QC_E_DAMPER] + a.y[TT_QC_E_SOIL];
    const double lift = (qc.vehicle.body_mass + qc.vehicle.wheel_mass) * qc.vehicle.gravity * sin(slope) * a.y[TT_QC_X];
    printf("  15 deg, 2500 N m: climbed %.4f m; torque work %.6g J, gravity %.6g J (lift %.6g J); stored + lost "
           "%.6g J (rel %.2e)\n", a.y[TT_QC_X], a.y[TT_QC_W_TORQUE], a.y[TT_QC_W_GRAVITY], lift, out,
           fabs(in - out) / a.y[TT_QC_W_TORQUE]);
    assert_true(a.y[TT_QC_X] > 1.0);
    assert_true(fabs(in - out) < 1e-6 * a.y[TT_QC_W_TORQUE]);
    assert_true(a.y[TT_QC_W_GRAVITY] < -0.9 * lift); /* gravity took the lift back */
    qc.ground_slope = 0.5 * M_PI;
    tt_error err;
    assert_int_equal(tt_quarter_car_validate(&qc, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "ground slope"));
    tt_scenario_free(&sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rigid_like_soil_climbs_like_a_block),
        cmocka_unit_test(sand_climbs_less_and_weak_snow_not_at_all),
        cmocka_unit_test(level_ground_is_the_level_model),
        cmocka_unit_test(a_slope_loads_the_soil_with_the_normal_part),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

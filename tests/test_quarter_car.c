/* Quarter car: the vertical loop settles on the load-balanced sinkage, the
 * coupled run converges in the step size and agrees with the adaptive
 * integrator, the energy books close, constant torque with drag reaches
 * the steady state of a direct solve, weak terrain immobilises. */
#include <stdio.h>

#include "terratyre/path.h"
#include "terratyre/scenario.h"
#include "test_support.h"
#include "vehicle/warm_predictor.h"

static tt_quarter_car car_on(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model)
{
    tt_quarter_car qc;
    memset(&qc, 0, sizeof qc);
    qc.soil = soil;
    qc.tyre = tyre;
    qc.model = model;
    qc.vehicle = tt_vehicle_default();
    qc.torque.kind = TT_TORQUE_CONSTANT;
    qc.torque.value = 1000.0;
    qc.torque.limit = 1e4;
    return qc;
}

static tt_status run_rk4(const tt_quarter_car *qc, tt_qc_state *s, double end, double dt)
{
    const long n = (long)llround(end / dt);
    for (long k = 1; k <= n; ++k) {
        const tt_status st = tt_qc_step(qc, s, dt, NULL);
        s->t = k * dt;
        if (st != TT_OK)
            return st;
    }
    return TT_OK;
}

static void vertical_loop_settles_on_the_load_balance(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    const char *names[] = {"LETE sand", "Dry sand", "Sandy loam 1", "Grenville loam", "Compact sand"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
        tt_quarter_car qc = car_on(test_terrain(&lib, names[i]), &tyre, &model);
        qc.mode = TT_QC_VERTICAL;
        tt_qc_state s;
        tt_qc_init(&s, 1.0, 2.5);
        double peaks[3] = {0}, prev = 0.0, prev2 = 0.0;
        int npeaks = 0;
        for (long k = 1; k <= 10000; ++k) {
            assert_int_equal(tt_qc_step(&qc, &s, 1e-3, NULL), TT_OK);
            s.t = k * 1e-3;
            const double xw = s.y[TT_QC_XW];
            if (k > 2 && prev > prev2 && prev >= xw && npeaks < 3)
                peaks[npeaks++] = prev;
            prev2 = prev;
            prev = xw;
        }
        const double weight = (qc.vehicle.body_mass + qc.vehicle.wheel_mass) * qc.vehicle.gravity;
        tt_sinkage balance;
        assert_int_equal(tt_sinkage_solve(qc.soil, &tyre, &model, weight, 0.0, 0.0, &balance, NULL), TT_OK);
        const double e = fabs(s.y[TT_QC_XW] - balance.z0) / balance.z0;
        printf("  vertical loop, %-14s settled %.7f m, load balance %.7f m (rel %.1e); first peaks %.5f %.5f %.5f m\n",
               names[i], s.y[TT_QC_XW], balance.z0, e, peaks[0], peaks[1], peaks[2]);
        assert_true(e < 1e-4);
        /* a damped oscillation: it overshoots, and each peak is lower */
        assert_int_equal(npeaks, 3);
        assert_true(peaks[0] > balance.z0);
        assert_true(peaks[0] > peaks[1] && peaks[1] > peaks[2]);
    }
    tt_terrain_library_free(&lib);
}

static void coupled_run_converges_and_closes_its_energy_books(void **state)
{
    (void)state;
    tt_scenario sc;
    assert_int_equal(tt_scenario_default(&sc, NULL), TT_OK);
    tt_quarter_car qc;
    tt_scenario_quarter_car(&sc, &qc);
    tt_qc_state a, b, c;
    tt_qc_init(&a, sc.speed0, sc.omega0);
    b = c = a;
    assert_int_equal(run_rk4(&qc, &a, sc.end_time, 1e-3), TT_OK);
    assert_int_equal(run_rk4(&qc, &b, sc.end_time, 5e-4), TT_OK);
    double h = 1e-4;
    assert_int_equal(tt_qc_advance(&qc, &c, sc.end_time, 1e-9, 1e-12, &h, NULL), TT_OK);
    const int idx[] = {TT_QC_V, TT_QC_OMEGA, TT_QC_XW};
    const char *names[] = {"v", "omega", "hub sinkage"};
    for (int i = 0; i < 3; ++i) {
        const double ya = a.y[idx[i]], yb = b.y[idx[i]], yc = c.y[idx[i]];
        printf("  coupled, t = 10 s, %-11s dt %.10g  dt/2 %.10g  adaptive %.10g\n", names[i], ya, yb, yc);
        assert_true(rel_diff(ya, yb, 1e-12) < 1e-5);
        assert_true(rel_diff(ya, yc, 1e-12) < 1e-5);
        assert_true(rel_diff(yb, yc, 1e-12) < 1e-5);
    }
    /* work in = change of stored energy + losses */
    tt_qc_output o0, o1;
    tt_qc_state s0;
    tt_qc_init(&s0, sc.speed0, sc.omega0);
    assert_int_equal(tt_qc_output_at(&qc, &s0, &o0, NULL), TT_OK);
    assert_int_equal(tt_qc_output_at(&qc, &a, &o1, NULL), TT_OK);
    const double in = a.y[TT_QC_W_TORQUE] + a.y[TT_QC_W_GRAVITY];
    const double out = (o1.kinetic - o0.kinetic) + (o1.spring - o0.spring) + a.y[TT_QC_E_DRAG] +
                       a.y[TT_QC_E_DAMPER] + a.y[TT_QC_E_SOIL];
    printf("  energy: in %.10g J, stored + lost %.10g J (rel %.2e)\n", in, out, fabs(in - out) / in);
    assert_true(fabs(in - out) < 1e-3 * in);
    /* the soil loss is a physical dissipation: positive */
    assert_true(a.y[TT_QC_E_SOIL] > 0.0);
    tt_scenario_free(&sc);
}

/* the slip where the shear torque carries the applied torque, at the
 * load-balanced sinkage of the whole weight */
static double torque_balance(double slip, void *ctx, const tt_quarter_car *qc, double *dp, double *z)
{
    (void)ctx;
    const double weight = (qc->vehicle.body_mass + qc->vehicle.wheel_mass) * qc->vehicle.gravity;
    tt_sinkage s;
    assert_int_equal(tt_sinkage_solve(qc->soil, qc->tyre, qc->model, weight, slip, 0.0, &s, NULL), TT_OK);
    *dp = s.contact.DP;
    *z = s.z0;
    return s.contact.M - qc->torque.value;
}

static void constant_torque_reaches_the_drag_balance(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_stage(TT_STAGE_TREAD);
    tt_quarter_car qc = car_on(test_terrain(&lib, "LETE sand"), &tyre, &model);
    qc.torque.value = 300.0;
    qc.vehicle.frontal_area = 10.0; /* a drag chute, so the balance comes within 40 s */
    qc.vehicle.drag_coefficient = 1.0;
    /* direct solve: M(i) = T by bisection, then DP(i) = drag(v) */
    double lo = 0.0, hi = 0.9, dp = 0.0, z = 0.0;
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (torque_balance(mid, NULL, &qc, &dp, &z) > 0.0)
            hi = mid;
        else
            lo = mid;
    }
    const double slip = 0.5 * (lo + hi);
    torque_balance(slip, NULL, &qc, &dp, &z);
    const double k = 0.5 * qc.vehicle.air_density * qc.vehicle.frontal_area * qc.vehicle.drag_coefficient;
    const double v = sqrt(dp / k), omega = v / (tyre.radius * (1.0 - slip));
    tt_qc_state s;
    tt_qc_init(&s, 1.0, 2.5);
    double h = 1e-3;
    assert_int_equal(tt_qc_advance(&qc, &s, 60.0, 1e-8, 1e-10, &h, NULL), TT_OK);
    printf("  drag balance: slip %.6f; v %.6f vs %.6f m/s, omega %.6f vs %.6f rad/s, sinkage %.6f vs %.6f m\n",
           tt_qc_slip(&qc, s.y[TT_QC_V], s.y[TT_QC_OMEGA]), s.y[TT_QC_V], v, s.y[TT_QC_OMEGA], omega,
           s.y[TT_QC_XW], z);
    assert_true(rel_diff(s.y[TT_QC_V], v, 0) < 1e-3);
    assert_true(rel_diff(s.y[TT_QC_OMEGA], omega, 0) < 1e-3);
    assert_true(rel_diff(s.y[TT_QC_XW], z, 0) < 1e-3);
    tt_terrain_library_free(&lib);
}

static void weak_terrain_immobilises_within_a_second(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    const char *names[] = {"Sandy loam 6", "Snow 2"};
    for (size_t i = 0; i < 2; ++i) {
        tt_quarter_car qc = car_on(test_terrain(&lib, names[i]), &tyre, &model);
        tt_qc_state s;
        tt_qc_init(&s, 1.0, 2.5);
        tt_error err;
        tt_status st = TT_OK;
        for (long k = 1; k <= 1000 && st == TT_OK; ++k) {
            st = tt_qc_step(&qc, &s, 1e-3, &err);
            s.t = k * 1e-3;
        }
        printf("  %s: %s\n", names[i], st == TT_IMMOBILISED ? err.message : "not immobilised");
        assert_int_equal(st, TT_IMMOBILISED);
        assert_true(s.t <= 1.0);
        assert_non_null(strstr(err.message, "immobilised at t ="));
    }
    tt_terrain_library_free(&lib);
}

static void bad_car_is_rejected(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    tt_quarter_car qc = car_on(test_terrain(&lib, "LETE sand"), &tyre, &model);
    tt_error err;
    qc.vehicle.body_mass = -500;
    assert_int_equal(tt_quarter_car_validate(&qc, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "body_mass = -500 kg"));
    qc.vehicle = tt_vehicle_default();
    const double times[] = {0.0, 2.0, 1.0}, torques[] = {0.0, 10.0, 20.0};
    qc.torque.kind = TT_TORQUE_SERIES;
    qc.torque.times = times;
    qc.torque.torques = torques;
    qc.torque.count = 3;
    assert_int_equal(tt_quarter_car_validate(&qc, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "must increase"));
    qc.torque.count = 2; /* 0 -> 10 N m over 2 s */
    assert_int_equal(tt_quarter_car_validate(&qc, &err), TT_OK);
    tt_qc_state s;
    tt_qc_init(&s, 1.0, 2.5);
    assert_double_equal(tt_qc_torque(&qc, 0.5, s.y), 2.5, 1e-12);
    assert_double_equal(tt_qc_torque(&qc, 5.0, s.y), 10.0, 0);
    assert_int_equal(tt_qc_step(&qc, &s, -1.0, &err), TT_ERR_INVALID);
    assert_int_equal(tt_qc_step(&qc, &s, NAN, &err), TT_ERR_INVALID);
    tt_terrain_library_free(&lib);
}

/* The default scenario's car (its soil, tyre and model live in *sc), and
 * its initial state. */
static void default_car(tt_scenario *sc, tt_quarter_car *qc, tt_qc_state *s)
{
    assert_int_equal(tt_scenario_default(sc, NULL), TT_OK);
    tt_scenario_quarter_car(sc, qc);
    tt_qc_init(s, sc->speed0, sc->omega0);
}

static double passes_per_evaluation(const tt_qc_state *s)
{
    return (double)s->counters.passes / (double)s->evaluations;
}

/* The largest relative difference of speed, wheel speed and hub sinkage. */
static double end_state_difference(const tt_qc_state *a, const tt_qc_state *b)
{
    const int idx[] = {TT_QC_V, TT_QC_OMEGA, TT_QC_XW};
    double worst = 0.0;
    for (int i = 0; i < 3; ++i)
        worst = fmax(worst, rel_diff(a->y[idx[i]], b->y[idx[i]], 1e-12));
    return worst;
}

/* RK4's stages start their circles from their own extrapolated history:
 * on the default scenario that takes fewer passes than the chain from the
 * stage before (the history cleared before every step), and the two runs
 * end within the circle's tolerance of each other. */
static void rk4_stages_start_from_their_own_history(void **state)
{
    (void)state;
    tt_scenario sc;
    tt_quarter_car qc;
    tt_qc_state a, b;
    default_car(&sc, &qc, &a);
    b = a;
    const double dt = 1e-3;
    const long steps = lround(sc.end_time / dt);
    for (long k = 1; k <= steps; ++k) {
        assert_int_equal(tt_qc_step(&qc, &a, dt, NULL), TT_OK);
        b.stages.count = 0; /* no history: each stage from the one before */
        assert_int_equal(tt_qc_step(&qc, &b, dt, NULL), TT_OK);
        a.t = b.t = k * dt;
    }
    const double per_a = passes_per_evaluation(&a), per_b = passes_per_evaluation(&b);
    printf("  RK4 1 ms, %g s: %.3f passes per evaluation from the stage history, %.3f from the chain\n",
           sc.end_time, per_a, per_b);
    assert_true(per_a < 1.35 && per_a < 0.8 * per_b);
    assert_true(end_state_difference(&a, &b) < 1e-8);
}

/* The predicted warm start against functions it must reproduce: a
 * quadratic in (z, slip) to rounding, the same with the slip held fixed
 * (the vertical mode: a singular column), nothing from too few points or
 * from a ring tt_qc_init did not make. */
static void the_warm_start_prediction_fits_recent_evaluations(void **state)
{
    (void)state;
    tt_qc_recent held;
    memset(&held, 0, sizeof held);
    const double z0 = 0.03, s0 = 0.2;
#define QUADRATIC(z, s)                                                                               \
    (0.7 + 3.0 * ((z) - z0) - 0.4 * ((s) - s0) + 50.0 * ((z) - z0) * ((z) - z0) +                     \
     2.0 * ((z) - z0) * ((s) - s0) - 0.3 * ((s) - s0) * ((s) - s0))
    for (int i = 0; i < 20; ++i) {
        const double z = z0 + 1e-4 * sin(1.3 * i), s = s0 + 1e-3 * cos(0.7 * i + 0.2);
        if (i == 6)
            assert_true(tt_warm_predict(&held, z, s) == 0.0); /* 6 of the 8 it needs */
        tt_warm_record(&held, z, s, QUADRATIC(z, s));
    }
    assert_int_equal(held.count, TT_QC_RECENT);
    const double z = z0 + 3e-5, s = s0 - 2e-4;
    assert_double_equal(tt_warm_predict(&held, z, s), QUADRATIC(z, s), 1e-12);
    memset(&held, 0, sizeof held);
    for (int i = 0; i < 12; ++i) {
        const double zi = z0 + 1e-4 * sin(1.3 * i);
        tt_warm_record(&held, zi, s0, QUADRATIC(zi, s0));
    }
    assert_double_equal(tt_warm_predict(&held, z, s0), QUADRATIC(z, s0), 1e-12);
#undef QUADRATIC
    held.count = 1000; /* a state not made by tt_qc_init: no prediction, no write outside the ring */
    held.next = -7;
    assert_true(tt_warm_predict(&held, z, s0) == 0.0);
    tt_warm_record(&held, z, s0, 0.7);
    assert_true(held.count == TT_QC_RECENT && held.next == 1);
}

/* With the prediction the default scenario takes fewer than 2 passes per
 * evaluation where the last answer alone took 2.77, and ends within 1e-6
 * of rtol 1e-11. */
static void the_adaptive_run_starts_from_predicted_circles(void **state)
{
    (void)state;
    tt_scenario sc;
    tt_quarter_car qc;
    tt_qc_state a, ref;
    default_car(&sc, &qc, &a);
    ref = a;
    double ha = 1e-3, href = 1e-3;
    assert_int_equal(tt_qc_advance(&qc, &a, sc.end_time, 1e-7, 1e-10, &ha, NULL), TT_OK);
    assert_int_equal(tt_qc_advance(&qc, &ref, sc.end_time, 1e-11, 1e-13, &href, NULL), TT_OK);
    printf("  adaptive rtol 1e-7, %g s: %.3f passes per evaluation (2.77 from the last answer alone)\n",
           sc.end_time, passes_per_evaluation(&a));
    assert_true(passes_per_evaluation(&a) < 2.0);
    assert_true(end_state_difference(&a, &ref) < 1e-6);
}

/* The step limit over a path, against its definition: a quarter of the
 * feature's scale on it (the reach widening it), the distance to it added
 * away from it; a soil boundary counts as a feature of the reach's scale. */
static void path_features_bound_the_travel_per_step(void **state)
{
    (void)state;
    tt_path p;
    memset(&p, 0, sizeof p);
    p.kind = TT_PROFILE_FLAT;
    assert_true(isinf(tt_path_travel_limit(&p, 3.0, 0.5)));
    p.kind = TT_PROFILE_BUMP;
    p.start = 10.0;
    p.length = 2.0;
    p.height = 0.01;
    assert_double_equal(tt_path_travel_limit(&p, 4.0, 0.5), 5.5 + 0.5, 1e-12);
    assert_double_equal(tt_path_travel_limit(&p, 9.7, 0.5), 0.5, 1e-12);
    assert_double_equal(tt_path_travel_limit(&p, 11.0, 0.5), 0.5, 1e-12);
    assert_double_equal(tt_path_travel_limit(&p, 13.0, 0.5), 0.5 + 0.5, 1e-12);
    p.kind = TT_PROFILE_SINE; /* from start on, for ever */
    assert_double_equal(tt_path_travel_limit(&p, 1e4, 0.5), 0.5, 1e-12);
    const double x[] = {0.0, 1.0, 1.2, 3.0}, h[] = {0.0, 0.01, 0.0, 0.0};
    p.kind = TT_PROFILE_TABLE;
    p.x = x;
    p.h = h;
    p.count = 4;
    assert_double_equal(tt_path_travel_limit(&p, 0.5, 0.5), 0.25 * 0.2, 1e-12); /* the next segment is short */
    assert_double_equal(tt_path_travel_limit(&p, 2.5, 0.5), 0.25 * 0.2, 1e-12);
    assert_double_equal(tt_path_travel_limit(&p, 5.0, 0.5), 1.5 + 0.25 * 0.2, 1e-12); /* the last segment and its neighbour */
    p.kind = TT_PROFILE_FLAT;
    p.soil_count = 1;
    p.soil_start[0] = 20.0;
    assert_double_equal(tt_path_travel_limit(&p, 10.0, 0.5), 9.5 + 0.125, 1e-12);
    assert_double_equal(tt_path_travel_limit(&p, 20.2, 0.5), 0.125, 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(vertical_loop_settles_on_the_load_balance),
        cmocka_unit_test(coupled_run_converges_and_closes_its_energy_books),
        cmocka_unit_test(constant_torque_reaches_the_drag_balance),
        cmocka_unit_test(weak_terrain_immobilises_within_a_second),
        cmocka_unit_test(bad_car_is_rejected),
        cmocka_unit_test(path_features_bound_the_travel_per_step),
        cmocka_unit_test(rk4_stages_start_from_their_own_history),
        cmocka_unit_test(the_warm_start_prediction_fits_recent_evaluations),
        cmocka_unit_test(the_adaptive_run_starts_from_predicted_circles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

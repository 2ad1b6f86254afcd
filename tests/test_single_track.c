/* The single-track vehicle (terratyre/single_track.h): a steady turn at
 * small steer against the linear bicycle model built from the library's
 * cornering stiffnesses, the energy balance of a lane change, the mirror
 * symmetry of steering left and right, and bad input. */
#include "test_support.h"

#define DEG (M_PI / 180.0)

typedef struct world {
    tt_terrain_library lib;
    tt_tyre tyre;
    tt_model model;
    tt_single_track car;
    tt_st_setup setup;
} world;

static void world_init(world *w, const char *terrain)
{
    w->lib = test_library();
    w->tyre = tt_tyre_default();
    w->model = tt_model_default();
    w->car = tt_single_track_default();
    w->setup = (tt_st_setup){test_terrain(&w->lib, terrain), &w->tyre, &w->model, &w->car};
}

/* One tyre of an axle with static load [N] at slip and slip angle. */
static tt_contact tyre_at(const world *w, double load, double slip, double beta)
{
    tt_kinematics kin = tt_kinematics_at(0.0, slip);
    kin.slip_angle = beta;
    tt_sinkage s;
    tt_error err;
    const tt_status st = tt_sinkage_solve_kin(w->setup.soil, &w->tyre, &w->model, &kin, load, 0.0, &s, &err);
    if (st != TT_OK)
        print_error("%s\n", err.message);
    assert_int_equal(st, TT_OK);
    return s.contact;
}

typedef struct field {
    const world *w;
    double load;
    int torque; /* 1: the root of M, 0: of DP + target */
    double target;
} field;

static double residual(const field *f, double slip)
{
    const tt_contact c = tyre_at(f->w, f->load, slip, 0.0);
    return f->torque ? c.M : c.DP + f->target;
}

/* Bisection in slip over [lo, hi] (the residual changes sign there). */
static double slip_root(const field *f, double lo, double hi)
{
    double flo = residual(f, lo);
    for (int k = 0; k < 80 && hi - lo > 1e-15; ++k) {
        const double mid = 0.5 * (lo + hi), fm = residual(f, mid);
        if ((fm < 0.0) == (flo < 0.0)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

static double omega_for(double v, double slip, double radius)
{
    return slip >= 0.0 ? v / (radius * (1.0 - slip)) : v * (1.0 + slip) / radius;
}

typedef struct last_row {
    tt_st_state s;
    int rows;
} last_row;

static int keep_last(void *ctx, const tt_st_state *s)
{
    last_row *l = ctx;
    l->s = *s;
    ++l->rows;
    return 0;
}

/* A steady turn at 0.1 deg of steer, rear drive holding the speed: the yaw
 * rate against the linear bicycle model of the same car, whose cornering
 * and aligning stiffnesses are dF_y/dbeta, dM_z/dbeta at beta = 0 of the
 * library at each axle's slip (central differences). */
static void steady_turn_is_the_linear_bicycle(void **state)
{
    (void)state;
    const char *terrains[] = {"LETE sand", "Sandy loam 1", "Compact sand"}; /* below their critical speeds */
    for (size_t t = 0; t < sizeof terrains / sizeof terrains[0]; ++t) {
        world w;
        world_init(&w, terrains[t]);
        tt_single_track *car = &w.car;
        const double n = car->tyres_per_axle, a = car->cg_to_front, b = car->cg_to_rear, L = a + b;
        const double load_f = car->mass * car->gravity * b / L / n, load_r = car->mass * car->gravity * a / L / n;
        /* straight running at constant speed: the front rolls free (M = 0),
         * the rear pulls what the front resists */
        const field free_rolling = {&w, load_f, 1, 0.0};
        const double slip_f = slip_root(&free_rolling, -0.5, 0.3);
        const tt_contact front0 = tyre_at(&w, load_f, slip_f, 0.0);
        const field pulling = {&w, load_r, 0, front0.DP};
        const double slip_r = slip_root(&pulling, -0.2, 0.9);
        const tt_contact rear0 = tyre_at(&w, load_r, slip_r, 0.0);
        assert_true(fabs(rear0.DP + front0.DP) <= 1e-6 * load_r && fabs(front0.M) <= 1e-6 * load_f);
        car->torque_rear = n * rear0.M;
        car->steer = 0.1 * DEG;
        const double u0 = 5.0, h = 1e-5;
        tt_st_state s = {0.0, 0.0, 0.0, 0.0, u0, 0.0, 0.0, omega_for(u0, slip_f, 0.4), omega_for(u0, slip_r, 0.4),
                         0.0, 0.0};
        last_row last = {s, 0};
        tt_error err;
        assert_int_equal(tt_st_run(&w.setup, &s, 8.0, 0.5, 1e-9, keep_last, &last, NULL, &err), TT_OK);
        assert_int_equal(last.rows, 17);
        /* the linear model at the speed reached */
        const double u = s.u;
        const double Cf = n * (tyre_at(&w, load_f, slip_f, h).Fy - tyre_at(&w, load_f, slip_f, -h).Fy) / (2 * h);
        const double Cr = n * (tyre_at(&w, load_r, slip_r, h).Fy - tyre_at(&w, load_r, slip_r, -h).Fy) / (2 * h);
        const double Mf = n * (tyre_at(&w, load_f, slip_f, h).Mz - tyre_at(&w, load_f, slip_f, -h).Mz) / (2 * h);
        const double Mr = n * (tyre_at(&w, load_r, slip_r, h).Mz - tyre_at(&w, load_r, slip_r, -h).Mz) / (2 * h);
        const double Xf = n * front0.DP, d = car->steer, m = car->mass;
        /* beta_f = (v + a r)/u - d, beta_r = (v - b r)/u:
         *   lateral  m u r = Cf beta_f + Xf d + Cr beta_r
         *   yaw      0     = a (Cf beta_f + Xf d) - b Cr beta_r + Mf beta_f + Mr beta_r */
        const double A11 = (Cf + Cr) / u, A12 = (a * Cf - b * Cr) / u - m * u, B1 = (Cf - Xf) * d;
        const double A21 = (a * Cf - b * Cr + Mf + Mr) / u, A22 = (a * a * Cf + b * b * Cr + a * Mf - b * Mr) / u;
        const double B2 = (a * (Cf - Xf) + Mf) * d;
        const double det = A11 * A22 - A12 * A21;
        const double r_lin = (A11 * B2 - A21 * B1) / det;
        const double gradient = m / L * (b / -Cf - a / -Cr); /* understeer gradient [rad s^2/m] */
        print_message("  %s: Cf %.0f, Cr %.0f N/rad, Mf %.1f, Mr %.1f N m/rad, K %.4g rad s^2/m (%s); "
                      "yaw rate %.8g rad/s, linear %.8g (%.2g); u %.6f m/s; slips %.4f %.4f\n",
                      terrains[t], -Cf, -Cr, Mf, Mr, gradient, gradient > 0 ? "understeer" : "oversteer", s.r, r_lin,
                      fabs(s.r - r_lin) / fabs(r_lin), u, slip_f, slip_r);
        assert_true(fabs(s.r - r_lin) <= 1e-3 * fabs(r_lin));
        assert_true(fabs(u - u0) < 1e-3 * u0); /* the speed held */
        tt_terrain_library_free(&w.lib);
    }
}

/* A lane change under drive: the torques' work is the kinetic energy
 * gained plus what the soil absorbed. */
static void energy_closes(void **state)
{
    (void)state;
    world w;
    world_init(&w, "LETE sand");
    w.car.torque_rear = 600.0;
    w.car.steer_amplitude = 4.0 * DEG;
    w.car.steer_start = 1.0;
    w.car.steer_period = 3.0;
    tt_st_state s = {0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 10.0, 10.5, 0.0, 0.0};
    tt_st_report r0, r1;
    assert_int_equal(tt_st_report_at(&w.setup, &s, &r0, NULL), TT_OK);
    long evaluations = 0;
    assert_int_equal(tt_st_run(&w.setup, &s, 6.0, 0.1, 1e-8, NULL, NULL, &evaluations, NULL), TT_OK);
    assert_int_equal(tt_st_report_at(&w.setup, &s, &r1, NULL), TT_OK);
    const double gained = r1.kinetic_energy - r0.kinetic_energy;
    const double miss = s.work_in - s.dissipated - gained;
    print_message("  lane change: work %.6g J = kinetic %.6g J + soil %.6g J, off by %.2g J (%.1e); Y %.3f m, "
                  "%ld evaluations\n",
                  s.work_in, gained, s.dissipated, miss, fabs(miss) / s.work_in, s.y, evaluations);
    assert_true(fabs(miss) <= 1e-6 * s.work_in);
    assert_true(s.dissipated > 0.0 && fabs(s.y) > 0.1); /* the soil takes work; the car moved sideways */
    tt_terrain_library_free(&w.lib);
}

/* Steering right is steering left in the mirror; and steering left turns
 * the car left. */
static void mirror_symmetry(void **state)
{
    (void)state;
    world w;
    world_init(&w, "Compact sand");
    w.model = tt_model_stage(TT_STAGE_TREAD);
    w.car.torque_rear = 500.0;
    w.car.steer = 6.0 * DEG;
    tt_st_state left = {0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 7.5, 8.0, 0.0, 0.0}, right = left;
    assert_int_equal(tt_st_run(&w.setup, &left, 3.0, 1.0, 1e-7, NULL, NULL, NULL, NULL), TT_OK);
    w.car.steer = -6.0 * DEG;
    assert_int_equal(tt_st_run(&w.setup, &right, 3.0, 1.0, 1e-7, NULL, NULL, NULL, NULL), TT_OK);
    print_message("  steer +-6 deg, 3 s: X %.6f m, Y %+.6f / %+.6f m, r %+.6f / %+.6f rad/s\n", left.x, left.y, right.y,
                  left.r, right.r);
    assert_true(left.r > 0.0 && left.y > 0.0);
    /* the forces mirror bit for bit; the integrator's stiffness probe (a
     * power iteration from a fixed vector) does not, so the runs agree to
     * far below their tolerance, not bit for bit */
    assert_double_equal(right.x, left.x, 1e-9 * fabs(left.x));
    assert_double_equal(right.y, -left.y, 1e-9 * fabs(left.y));
    assert_double_equal(right.r, -left.r, 1e-9 * fabs(left.r));
    assert_double_equal(right.u, left.u, 1e-9 * left.u);
    tt_terrain_library_free(&w.lib);
}

/* A car at rest with no torque stays at rest: the compaction resistance
 * fades at standstill instead of pushing it backwards (it once reached
 * -3.4 m/s in 5 s, the soil supplying 9 kJ); what remains is the slip
 * regularisation's creep, far below slip_speed. */
static void at_rest_stays_at_rest(void **state)
{
    (void)state;
    world w;
    world_init(&w, "Sandy loam 1");
    tt_st_state s = {0};
    assert_int_equal(tt_st_run(&w.setup, &s, 5.0, 0.5, 1e-7, NULL, NULL, NULL, NULL), TT_OK);
    tt_st_report r;
    assert_int_equal(tt_st_report_at(&w.setup, &s, &r, NULL), TT_OK);
    print_message("  at rest, 5 s: u %.3g m/s, X %.3g m, kinetic %.3g J, soil %.3g J\n", s.u, s.x,
                  r.kinetic_energy, s.dissipated);
    assert_true(fabs(s.u) < 1e-2 * w.car.slip_speed && fabs(s.x) < 1e-3);
    /* the wheels settle at a small backward spin, where the shear torque
     * of the regularised slip vanishes: about 1 uJ from the soil */
    assert_true(r.kinetic_energy < 1e-3 && s.dissipated > -1e-3);
    tt_terrain_library_free(&w.lib);
}

/* Reversing is refused, not driven with forces of the forward law. */
static void reversing_is_refused(void **state)
{
    (void)state;
    world w;
    world_init(&w, "Sandy loam 1");
    w.car.torque_front = w.car.torque_rear = -300.0;
    tt_st_state s = {0};
    tt_error err;
    assert_int_equal(tt_st_run(&w.setup, &s, 5.0, 0.5, 1e-7, NULL, NULL, NULL, &err), TT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "reverses"));
    assert_true(s.u >= -2.0 * w.car.slip_speed);
    tt_terrain_library_free(&w.lib);
}

/* A lane change of half a second is seen by the default tolerance: the
 * adaptive step once crossed the whole manoeuvre and the car went straight. */
static void a_quick_manoeuvre_is_seen(void **state)
{
    (void)state;
    world w;
    world_init(&w, "Sandy loam 1");
    w.car.torque_rear = 500.0;
    w.car.steer_amplitude = 3.0 * DEG;
    w.car.steer_start = 1.0;
    w.car.steer_period = 0.5;
    const tt_st_state s0 = {0.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 12.5, 13.0, 0.0, 0.0};
    tt_st_state coarse = s0, fine = s0;
    assert_int_equal(tt_st_run(&w.setup, &coarse, 4.0, 0.5, 1e-7, NULL, NULL, NULL, NULL), TT_OK);
    assert_int_equal(tt_st_run(&w.setup, &fine, 4.0, 0.5, 1e-11, NULL, NULL, NULL, NULL), TT_OK);
    print_message("  0.5 s lane change: Y %.6g m at rtol 1e-7, %.6g m at 1e-11\n", coarse.y, fine.y);
    assert_true(fabs(fine.y) > 0.01);
    assert_double_equal(coarse.y, fine.y, 1e-3 * fabs(fine.y));
    tt_terrain_library_free(&w.lib);
}

static void refuses_bad_input(void **state)
{
    (void)state;
    world w;
    world_init(&w, "LETE sand");
    tt_st_state s = {0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 7.5, 8.0, 0.0, 0.0};
    tt_error err;
    w.car.mass = -1.0;
    assert_int_equal(tt_st_run(&w.setup, &s, 1.0, 0.1, 1e-7, NULL, NULL, NULL, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "mass"));
    w.car = tt_single_track_default();
    w.car.steer = 1.0;
    w.car.steer_amplitude = 0.5;
    assert_int_equal(tt_st_run(&w.setup, &s, 1.0, 0.1, 1e-7, NULL, NULL, NULL, &err), TT_ERR_INVALID);
    w.car = tt_single_track_default();
    assert_int_equal(tt_st_run(&w.setup, &s, 1.0, 0.1, 0.0, NULL, NULL, NULL, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "rtol"));
    /* a car the soil cannot carry is immobilised, not a NaN */
    w.car.mass = 5e5;
    w.car.yaw_inertia = 1e6;
    assert_int_equal(tt_st_run(&w.setup, &s, 1.0, 0.1, 1e-7, NULL, NULL, NULL, &err), TT_IMMOBILISED);
    tt_terrain_library_free(&w.lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(steady_turn_is_the_linear_bicycle),
        cmocka_unit_test(energy_closes),
        cmocka_unit_test(mirror_symmetry),
        cmocka_unit_test(at_rest_stays_at_rest),
        cmocka_unit_test(reversing_is_refused),
        cmocka_unit_test(a_quick_manoeuvre_is_seen),
        cmocka_unit_test(refuses_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

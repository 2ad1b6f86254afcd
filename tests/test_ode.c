/* The integrators against closed forms: the Prothero-Robinson problem
 * y' = lambda (y - cos t) - sin t (solution cos t for any lambda) beside a
 * harmonic pair (sin t, cos t); L-stability far beyond any explicit
 * method's reach; the adaptive driver's switch; event location. */
#include <stdio.h>

#include "test_support.h"
#include "numerics/ode.h"
#include "numerics/rosenbrock.h"
#include "numerics/ode_adaptive.h"

typedef struct stiff_problem {
    double lambda;
} stiff_problem;

static tt_status prothero_robinson(void *ctx, double t, const double *y, double *dy, tt_error *err)
{
    (void)err;
    const stiff_problem *sp = ctx;
    dy[0] = sp->lambda * (y[0] - cos(t)) - sin(t);
    dy[1] = y[2];
    dy[2] = -y[1];
    return TT_OK;
}

static tt_status accept_all(void *ctx, double t, const double *y, tt_error *err)
{
    (void)ctx, (void)t, (void)y, (void)err;
    return TT_OK;
}

typedef struct outcome {
    double error; /* worst |y - exact| at t = 2 */
    long evaluations;
    tt_ode_stats stats;
    tt_status status;
} outcome;

enum { DP5, ROS, AUTO };

static outcome solve(int method, double lambda, double rtol, long limit)
{
    stiff_problem sp = {lambda};
    outcome o = {0.0, 0, {0, 0, 0, 0, 0, 0}, TT_OK};
    const tt_ode_problem p = {3, prothero_robinson, accept_all, &sp, &o.evaluations, limit, 0, 2,
                              7u, 1, &o.stats, NULL, NULL, NULL};
    double y[3] = {1.0, 0.0, 1.0}, t = 0.0, h = 1e-4;
    int switched = 0, stiff = 0;
    if (method == DP5)
        o.status = tt_ode_dp5_advance(&p, &t, y, 2.0, rtol, 1e-3 * rtol, &h, 0, &switched, NULL);
    else if (method == ROS)
        o.status = tt_ode_ros_advance(&p, &t, y, 2.0, rtol, 1e-3 * rtol, &h, 0, &switched, NULL);
    else
        o.status = tt_ode_auto_advance(&p, &t, y, 2.0, rtol, 1e-3 * rtol, &h, &stiff, NULL);
    const double exact[3] = {cos(2.0), sin(2.0), cos(2.0)};
    for (int i = 0; i < 3; ++i)
        o.error = fmax(o.error, fabs(y[i] - exact[i]));
    if (o.status == TT_OK)
        assert_double_equal(t, 2.0, 0.0);
    return o;
}

static void each_method_converges_to_the_closed_form(void **state)
{
    (void)state;
    for (int method = DP5; method <= AUTO; ++method) {
        double previous = INFINITY;
        for (double rtol = 1e-4; rtol >= 1e-10; rtol *= 1e-2) {
            const outcome o = solve(method, -1e3, rtol, 0);
            printf("method %d rtol %.0e: error %.2e, %ld evaluations\n", method, rtol, o.error,
                   o.evaluations);
            assert_int_equal(o.status, TT_OK);
            assert_true(o.error <= 10.0 * rtol); /* the global error follows the tolerance */
            assert_true(o.error < previous);
            previous = o.error;
        }
    }
}

static void the_implicit_method_is_l_stable(void **state)
{
    (void)state;
    /* lambda = -1e10: an explicit method needs 7e9 steps; ROS34PW2 damps it */
    const outcome ros = solve(ROS, -1e10, 1e-6, 0);
    assert_int_equal(ros.status, TT_OK);
    assert_true(ros.error <= 1e-4);
    assert_true(ros.stats.implicit_steps < 500);
    const outcome dp5 = solve(DP5, -1e10, 1e-6, 100000);
    assert_int_equal(dp5.status, TT_NOT_CONVERGED); /* the evaluation budget ends it */
}

static void the_adaptive_driver_switches_only_when_stiff(void **state)
{
    (void)state;
    const outcome stiff = solve(AUTO, -1e5, 1e-8, 0), explicit_only = solve(DP5, -1e5, 1e-8, 0);
    assert_true(stiff.stats.to_implicit >= 1);
    assert_true(stiff.error <= 1e-5);
    assert_true(5 * stiff.evaluations < explicit_only.evaluations);
    const outcome mild = solve(AUTO, -1.0, 1e-8, 0);
    assert_int_equal(mild.stats.to_implicit, 0);
    assert_int_equal(mild.stats.implicit_steps, 0);
}

static tt_status uniform_motion(void *ctx, double t, const double *y, double *dy, tt_error *err)
{
    (void)ctx, (void)t, (void)err;
    dy[0] = 1.0 + 0.0 * y[0];
    return TT_OK;
}

static double passes_0_3(void *ctx, const double *y)
{
    (void)ctx;
    return y[0] - 0.3;
}

static tt_status stop_past(void *ctx, double t, const double *y, tt_error *err)
{
    (void)ctx, (void)t, (void)err;
    return y[0] > 0.3 ? TT_IMMOBILISED : TT_OK;
}

static void a_terminal_event_is_located(void **state)
{
    (void)state;
    for (int method = DP5; method <= ROS; ++method) {
        long evaluations = 0;
        const tt_ode_problem p = {1, uniform_motion, stop_past, NULL, &evaluations, 0, 0, 0, 1u, 0, NULL,
                                  passes_0_3, NULL, NULL};
        double y[1] = {0.0}, t = 0.0, h = 0.25; /* steps of 0.25 s would stop at 0.5 */
        int switched;
        const tt_status st = method == DP5
                                 ? tt_ode_dp5_advance(&p, &t, y, 2.0, 1e-6, 1e-9, &h, 0, &switched, NULL)
                                 : tt_ode_ros_advance(&p, &t, y, 2.0, 1e-6, 1e-9, &h, 0, &switched, NULL);
        assert_int_equal(st, TT_IMMOBILISED);
        assert_true(t > 0.3 && t <= 0.3 + 1e-6);
        assert_double_equal(y[0], t, 1e-12);
    }
}

/* A short pulse of forcing at x = y[1] in [5, 5.1]: dy0/dt = 1 there, 0
 * elsewhere; y0 ends at 0.1 when the pulse is seen. */
static tt_status pulse(void *ctx, double t, const double *y, double *dy, tt_error *err)
{
    (void)ctx, (void)t, (void)err;
    dy[0] = y[1] >= 5.0 && y[1] <= 5.1 ? 1.0 : 0.0;
    dy[1] = 1.0;
    return TT_OK;
}

static double pulse_step_limit(void *ctx, double t, const double *y)
{
    (void)ctx, (void)t;
    const double x = y[1], away = x < 5.0 ? 5.0 - x : x > 5.1 ? x - 5.1 : 0.0;
    return away + 0.025;
}

static void a_step_limit_keeps_short_forcing_in_view(void **state)
{
    (void)state;
    for (int method = DP5; method <= ROS; ++method)
        for (int capped = 0; capped <= 1; ++capped) {
            long evaluations = 0;
            const tt_ode_problem p = {2,    pulse, accept_all, NULL, &evaluations, 0, 0, 1, 3u, 0, NULL, NULL,
                                      NULL, capped ? pulse_step_limit : NULL};
            double y[2] = {0.0, 0.0}, t = 0.0, h = 0.25;
            int switched;
            const tt_status st = method == DP5
                                     ? tt_ode_dp5_advance(&p, &t, y, 10.0, 1e-8, 1e-10, &h, 0, &switched, NULL)
                                     : tt_ode_ros_advance(&p, &t, y, 10.0, 1e-8, 1e-10, &h, 0, &switched, NULL);
            assert_int_equal(st, TT_OK);
            if (capped)
                assert_double_equal(y[0], 0.1, 1e-6);
            else
                assert_true(y[0] == 0.0); /* the steps jump the pulse: why the limit exists */
        }
}

/* samples every 0.07 s from the continuous extensions, against the closed form */
typedef struct sampled {
    int count;
    double worst, last_t;
} sampled;

static int check_sample(void *ctx, double t, const double *y)
{
    sampled *s = ctx;
    const double exact[3] = {cos(t), sin(t), cos(t)};
    for (int i = 0; i < 3; ++i)
        s->worst = fmax(s->worst, fabs(y[i] - exact[i]));
    s->count++;
    s->last_t = t;
    return 0;
}

static void output_rows_come_from_the_continuous_extensions(void **state)
{
    (void)state;
    for (int method = DP5; method <= ROS; ++method) {
        stiff_problem sp = {-1e3};
        long evaluations = 0, plain = 0;
        sampled got = {0, 0.0, 0.0};
        tt_ode_samples rows;
        tt_ode_samples_init(&rows, 0.0, 0.07, 2.0);
        rows.fn = check_sample;
        rows.ctx = &got;
        const tt_ode_problem p = {3, prothero_robinson, accept_all, &sp, &evaluations, 0, 0, 2, 7u, 1, NULL, NULL,
                                  &rows, NULL};
        double y[3] = {1.0, 0.0, 1.0}, t = 0.0, h = 1e-4;
        int switched;
        const tt_status st = method == DP5
                                 ? tt_ode_dp5_advance(&p, &t, y, 2.0, 1e-8, 1e-11, &h, 0, &switched, NULL)
                                 : tt_ode_ros_advance(&p, &t, y, 2.0, 1e-8, 1e-11, &h, 0, &switched, NULL);
        assert_int_equal(st, TT_OK);
        assert_int_equal(got.count, 29); /* 0.07, ..., 1.96, and 2 */
        assert_double_equal(got.last_t, 2.0, 0.0);
        assert_true(got.worst <= 1e-7);
        /* the same run without rows: the rows cost no steps */
        const outcome o = solve(method, -1e3, 1e-8, 0);
        plain = o.evaluations;
        printf("method %d: rows within %.2e of the closed form; %ld evaluations with rows, %ld without\n",
               method, got.worst, evaluations, plain);
        assert_int_equal(evaluations, plain);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_method_converges_to_the_closed_form),
        cmocka_unit_test(the_implicit_method_is_l_stable),
        cmocka_unit_test(the_adaptive_driver_switches_only_when_stiff),
        cmocka_unit_test(a_terminal_event_is_located),
        cmocka_unit_test(a_step_limit_keeps_short_forcing_in_view),
        cmocka_unit_test(output_rows_come_from_the_continuous_extensions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

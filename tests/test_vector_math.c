/* The vector kernels (src/core/vector_math_kernels.inc): each within its
 * stated ulp bound of glibc's libm over the ranges the contact uses and
 * beyond, libm's answer at the special values, bit-identical results on
 * every path this CPU runs at every array length, and contact results that
 * do not depend on the path. */
#include <stdio.h>
#include <stdlib.h>

#include "test_support.h"
#include "numerics/vector_math.h"

/* distance in units of the last place of ref */
static double ulps(double got, double ref)
{
    if (got == ref || (isnan(got) && isnan(ref)))
        return 0.0;
    if (!isfinite(got) || !isfinite(ref) || ref == 0.0)
        return INFINITY;
    return fabs(got - ref) / (nextafter(fabs(ref), INFINITY) - fabs(ref));
}

/* uniform in [lo, hi) from a fixed linear congruential sequence */
static double uniform(uint64_t *state, double lo, double hi)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*state >> 11) * 0x1p-53;
}

typedef struct worst {
    double exp, expm1, log, sin, cos;
} worst;

static worst sample_errors(const tt_vm *vm)
{
    worst w = {0, 0, 0, 0, 0};
    uint64_t state = 12345;
    double x[TT_MAX_NODES], y[TT_MAX_NODES], c[TT_MAX_NODES];
    for (int rep = 0; rep < 3000; ++rep) {
        const double scale = rep % 3 == 0 ? 1e-3 : rep % 3 == 1 ? 1.0 : 30.0;
        for (int i = 0; i < TT_MAX_NODES; ++i)
            x[i] = uniform(&state, -scale, scale);
        vm->exp(x, y, TT_MAX_NODES);
        for (int i = 0; i < TT_MAX_NODES; ++i)
            w.exp = fmax(w.exp, ulps(y[i], exp(x[i])));
        vm->expm1(x, y, TT_MAX_NODES);
        for (int i = 0; i < TT_MAX_NODES; ++i)
            w.expm1 = fmax(w.expm1, ulps(y[i], expm1(x[i])));
        vm->sincos(x, y, c, TT_MAX_NODES);
        for (int i = 0; i < TT_MAX_NODES; ++i) {
            w.sin = fmax(w.sin, ulps(y[i], sin(x[i])));
            w.cos = fmax(w.cos, ulps(c[i], cos(x[i])));
        }
        for (int i = 0; i < TT_MAX_NODES; ++i)
            x[i] = exp(uniform(&state, -700.0, 700.0) * (rep % 2 ? 1.0 : 1e-3));
        vm->log(x, y, TT_MAX_NODES);
        for (int i = 0; i < TT_MAX_NODES; ++i)
            w.log = fmax(w.log, ulps(y[i], log(x[i])));
    }
    return w;
}

static void kernels_within_their_ulp_bounds_of_libm(void **state)
{
    (void)state;
    for (int m = TT_MATH_SCALAR; m < TT_MATH_COUNT; ++m) {
        const tt_vm *vm = tt_vm_for((tt_math)m);
        if (!vm)
            continue;
        const worst w = sample_errors(vm);
        printf("math=%-8s exp %.0f, expm1 %.0f, log %.0f, sin %.0f, cos %.0f ulp from libm\n",
               tt_choice_name(tt_choice(TT_CHOICE_MATH), m), w.exp, w.expm1, w.log, w.sin, w.cos);
        assert_true(w.exp <= 1.0 && w.log <= 1.0 && w.sin <= 1.0 && w.cos <= 1.0);
        assert_true(w.expm1 <= 2.0);
    }
}

static void special_values_follow_libm(void **state)
{
    (void)state;
    const double x[] = {0.0,  -0.0,   1.0,    -1.0,     INFINITY, -INFINITY, NAN,
                        1e-310, -800.0, 800.0, 709.5,   -745.0,  -708.5,    2e5,
                        1e300, 0x1p-1022, 1e-20, -40.0, -60.5,   3.0e4};
    enum { N = sizeof x / sizeof x[0] };
    double y[N], c[N];
    for (int m = TT_MATH_SCALAR; m < TT_MATH_COUNT; ++m) {
        const tt_vm *vm = tt_vm_for((tt_math)m);
        if (!vm)
            continue;
        vm->exp(x, y, N);
        for (int i = 0; i < N; ++i)
            assert_true(ulps(y[i], exp(x[i])) <= 1.0);
        vm->expm1(x, y, N);
        for (int i = 0; i < N; ++i)
            assert_true(ulps(y[i], expm1(x[i])) <= 2.0);
        vm->log(x, y, N);
        for (int i = 0; i < N; ++i)
            assert_true(ulps(y[i], log(x[i])) <= 1.0 || (isinf(y[i]) && y[i] == log(x[i])));
        vm->sincos(x, y, c, N);
        for (int i = 0; i < N; ++i) {
            assert_true(ulps(y[i], sin(x[i])) <= 1.0 || (isnan(y[i]) && isnan(sin(x[i]))));
            assert_true(ulps(c[i], cos(x[i])) <= 1.0 || (isnan(c[i]) && isnan(cos(x[i]))));
        }
    }
}

static int same_bits(const double *a, const double *b, int n)
{
    return memcmp(a, b, (size_t)n * sizeof a[0]) == 0;
}

static void every_path_gives_the_same_bits_at_every_length(void **state)
{
    (void)state;
    const tt_vm *ref = tt_vm_for(TT_MATH_SCALAR);
    uint64_t seed = 99;
    double x[TT_MAX_NODES], pos[TT_MAX_NODES];
    for (int i = 0; i < TT_MAX_NODES; ++i) {
        x[i] = uniform(&seed, -3.0, 3.0);
        pos[i] = exp(uniform(&seed, -30.0, 5.0));
    }
    int paths = 0;
    for (int m = TT_MATH_BASELINE; m < TT_MATH_COUNT; ++m) {
        const tt_vm *vm = tt_vm_for((tt_math)m);
        if (!vm)
            continue;
        ++paths;
        for (int n = 1; n <= TT_MAX_NODES; ++n) {
            double a[TT_MAX_NODES], b[TT_MAX_NODES], a2[TT_MAX_NODES], b2[TT_MAX_NODES];
            ref->exp(x, a, n), vm->exp(x, b, n);
            assert_true(same_bits(a, b, n));
            ref->expm1(x, a, n), vm->expm1(x, b, n);
            assert_true(same_bits(a, b, n));
            ref->log(pos, a, n), vm->log(pos, b, n);
            assert_true(same_bits(a, b, n));
            ref->sincos(x, a, a2, n), vm->sincos(x, b, b2, n);
            assert_true(same_bits(a, b, n) && same_bits(a2, b2, n));
        }
    }
    assert_true(paths >= 1); /* the baseline always exists */
}

static void contact_results_do_not_depend_on_the_path(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    for (int stage = 0; stage < TT_STAGE_COUNT; ++stage)
        for (size_t t = 0; t < lib.count; ++t)
            for (double slip = -0.5; slip <= 0.91; slip += 0.35) {
                tt_model model = tt_model_stage((tt_stage)stage);
                model.math = TT_MATH_SCALAR;
                tt_contact ref, c;
                assert_int_equal(tt_contact_eval(&lib.entries[t].soil, &tyre, &model, 0.03, slip, &ref, NULL), TT_OK);
                for (int m = TT_MATH_AUTO; m < TT_MATH_COUNT; ++m) {
                    model.math = (tt_math)m;
                    if (!tt_math_supported(model.math))
                        continue;
                    assert_int_equal(tt_contact_eval(&lib.entries[t].soil, &tyre, &model, 0.03, slip, &c, NULL), TT_OK);
                    assert_double_equal(c.W, ref.W, 1e-12 * fabs(ref.W));
                    assert_double_equal(c.DP, ref.DP, 1e-12 * fabs(ref.W));
                    assert_double_equal(c.M, ref.M, 1e-12 * fabs(ref.W) * tyre.radius);
                }
            }
    tt_terrain_library_free(&lib);
}

static void an_unavailable_path_is_refused_by_name(void **state)
{
    (void)state;
    tt_model model = tt_model_default();
    tt_error err;
    model.math = (tt_math)TT_MATH_COUNT;
    assert_int_equal(tt_model_validate(&model, &err), TT_ERR_INVALID);
    for (int m = 0; m < TT_MATH_COUNT; ++m) {
        model.math = (tt_math)m;
        const tt_status st = tt_model_validate(&model, &err);
        assert_int_equal(st, tt_math_supported(model.math) ? TT_OK : TT_ERR_INVALID);
        if (st != TT_OK)
            assert_non_null(strstr(err.message, "available: auto, scalar, baseline"));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(kernels_within_their_ulp_bounds_of_libm),
        cmocka_unit_test(special_values_follow_libm),
        cmocka_unit_test(every_path_gives_the_same_bits_at_every_length),
        cmocka_unit_test(contact_results_do_not_depend_on_the_path),
        cmocka_unit_test(an_unavailable_path_is_refused_by_name),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

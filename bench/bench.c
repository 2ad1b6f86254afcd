/* Benchmarks: median time per call over many calls, one thread.  Prints
 * figures; asserts nothing (speed is measured here, not in the tests). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "terratyre/terratyre.h"
#include "terratyre/terrain_library.h"

#define BATCHES 31

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct job {
    const tt_terrain_library *lib;
    tt_tyre tyre;
    tt_model model;
    int solve;     /* 1: load balance, 0: contact at a sinkage */
    int terrain;   /* -1: cycle through the library */
    double slip_angle; /* [rad] */
} job;

static double sink_cache;

static void one(const job *j, int k)
{
    const size_t t = j->terrain >= 0 ? (size_t)j->terrain : (size_t)k % j->lib->count;
    const tt_terrain *soil = &j->lib->entries[t].soil;
    const double slip = 0.1 * (k % 10);
    tt_kinematics kin = tt_kinematics_at(0.05, slip);
    kin.slip_angle = j->slip_angle;
    if (j->solve) {
        tt_sinkage s;
        tt_sinkage_solve_kin(soil, &j->tyre, &j->model, &kin, 3000.0, 0.0, &s, NULL);
        sink_cache += s.z0;
    } else {
        tt_contact c;
        tt_contact_evaluate(soil, &j->tyre, &j->model, &kin, &c, NULL);
        sink_cache += c.W;
    }
}

/* median over BATCHES batches of the time per call [s] */
static double median_time(const job *j, int calls)
{
    double t[BATCHES];
    for (int b = 0; b < BATCHES; ++b) {
        const double t0 = now();
        for (int k = 0; k < calls; ++k)
            one(j, k + b);
        t[b] = (now() - t0) / calls;
    }
    qsort(t, BATCHES, sizeof t[0], cmp);
    return t[BATCHES / 2];
}

/* One quarter-car run from the report's initial state to t_end [s]: the
 * median wall time of reps runs, the end state and the work. */
typedef struct qc_run {
    double wall, v, omega, hub;
    long evaluations;
    tt_status status;
} qc_run;

static qc_run time_qc(const tt_quarter_car *qc, const tt_qc_integrator *integ, double t_end, int reps)
{
    qc_run r = {0};
    double t[5];
    for (int rep = 0; rep < reps; ++rep) {
        tt_qc_state s;
        tt_qc_init(&s, 1.0, 2.5);
        double h = 1e-3;
        const double t0 = now();
        r.status = tt_qc_run(qc, &s, t_end, integ, &h, NULL);
        t[rep] = now() - t0;
        r.v = s.y[TT_QC_V];
        r.omega = s.y[TT_QC_OMEGA];
        r.hub = s.y[TT_QC_XW];
        r.evaluations = s.evaluations;
    }
    qsort(t, (size_t)reps, sizeof t[0], cmp);
    r.wall = t[reps / 2];
    sink_cache += r.v;
    return r;
}

static double end_state_error(const qc_run *a, const qc_run *ref)
{
    const double e[] = {fabs(a->v - ref->v) / fabs(ref->v), fabs(a->omega - ref->omega) / fabs(ref->omega),
                        fabs(a->hub - ref->hub) / fabs(ref->hub)};
    return fmax(e[0], fmax(e[1], e[2]));
}

static void car_on(tt_quarter_car *qc, const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                   double torque)
{
    memset(qc, 0, sizeof *qc);
    qc->soil = soil;
    qc->tyre = tyre;
    qc->model = model;
    qc->vehicle = tt_vehicle_default();
    qc->torque.kind = TT_TORQUE_CONSTANT;
    qc->torque.value = torque;
}

/* The default scenario (LETE sand, 1000 N m, 10 s) with each integrator
 * against a tight reference, then the stiffest stall of tests/stiff_runs.py
 * (Upland sandy loam, 500 N m, 4 s): evaluations per simulated second. */
static void quarter_car_runs(const tt_terrain_library *lib, int lete)
{
    const tt_tyre tyre = tt_tyre_default();
    const tt_model full = tt_model_default(), rigid = tt_model_stage(TT_STAGE_TREAD);
    tt_quarter_car qc;
    car_on(&qc, &lib->entries[lete].soil, &tyre, &full, 1000.0);
    const tt_qc_integrator tight = {TT_INTEGRATOR_ADAPTIVE, 1e-3, 1e-11, 1e-13};
    const qc_run ref = time_qc(&qc, &tight, 10.0, 1);
    const struct {
        const char *label;
        const tt_model *model;
        tt_qc_integrator integ;
        double target_x;
    } runs[] = {
        {"quarter car 10 s, default (adaptive rtol 1e-7), pneumatic", &full, {TT_INTEGRATOR_ADAPTIVE, 1e-3, 1e-7, 1e-10}, 100},
        {"quarter car 10 s, adaptive rtol 1e-6, pneumatic", &full, {TT_INTEGRATOR_ADAPTIVE, 1e-3, 1e-6, 1e-10}, 0},
        {"quarter car 10 s, adaptive rtol 1e-8, pneumatic", &full, {TT_INTEGRATOR_ADAPTIVE, 1e-3, 1e-8, 1e-10}, 0},
        {"quarter car 10 s, RK4 1 ms, pneumatic", &full, {TT_INTEGRATOR_RK4, 1e-3, 0, 0}, 40},
        {"quarter car 10 s, RK4 1 ms, rigid", &rigid, {TT_INTEGRATOR_RK4, 1e-3, 0, 0}, 0},
    };
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; ++i) {
        qc.model = runs[i].model;
        const qc_run r = time_qc(&qc, &runs[i].integ, 10.0, 5);
        printf("  %-62s %9.3f s   (%.0fx real time", runs[i].label, r.wall, 10.0 / r.wall);
        if (runs[i].target_x > 0)
            printf(", target >= %.0fx", runs[i].target_x);
        printf("; %ld evaluations", r.evaluations);
        if (runs[i].model == &full)
            printf("; end state %.1e from adaptive rtol 1e-11", end_state_error(&r, &ref));
        printf(")\n");
    }
    const tt_terrain *upland = &tt_terrain_library_find(lib, "Upland sandy loam")->soil;
    car_on(&qc, upland, &tyre, &full, 500.0);
    const tt_qc_integrator tight_implicit = {TT_INTEGRATOR_ROSENBROCK, 1e-3, 1e-11, 1e-13};
    const qc_run stiff_ref = time_qc(&qc, &tight_implicit, 4.0, 1);
    const struct {
        const char *label;
        tt_qc_integrator integ;
    } stiff[] = {
        {"stiff stall 4 s, RK4 1 ms (beyond its stability limit)", {TT_INTEGRATOR_RK4, 1e-3, 0, 0}},
        {"stiff stall 4 s, RK4 20 us (stable)", {TT_INTEGRATOR_RK4, 2e-5, 0, 0}},
        {"stiff stall 4 s, Dormand-Prince rtol 1e-7", {TT_INTEGRATOR_DP5, 1e-3, 1e-7, 1e-10}},
        {"stiff stall 4 s, ROS34PW2 rtol 1e-7", {TT_INTEGRATOR_ROSENBROCK, 1e-3, 1e-7, 1e-10}},
        {"stiff stall 4 s, default (adaptive rtol 1e-7)", {TT_INTEGRATOR_ADAPTIVE, 1e-3, 1e-7, 1e-10}},
    };
    for (size_t i = 0; i < sizeof stiff / sizeof stiff[0]; ++i) {
        const qc_run r = time_qc(&qc, &stiff[i].integ, 4.0, 1);
        printf("  %-62s %9.3f s   (%.0f evaluations per simulated s; end state %.1e from ROS34PW2 rtol 1e-11)\n",
               stiff[i].label, r.wall, r.evaluations / 4.0, end_state_error(&r, &stiff_ref));
    }
}

/* Under a slip angle against straight ahead, in the same run (target: the
 * pneumatic full model at beta != 0 costs at most 1.5x beta = 0). */
static void steering_costs(const tt_terrain_library *lib)
{
    const struct {
        const char *label;
        tt_stage stage;
        tt_lateral_shear shear;
        tt_bulldozing side;
        int solve, calls;
        tt_slip_sinkage slip_sinkage;
    } cases[] = {
        {"rigid full, isotropic, side wall", TT_STAGE_TREAD, TT_LATERAL_SHEAR_ISOTROPIC,
         TT_BULLDOZING_MOBILISED, 0, 2000, TT_SLIP_SINKAGE_LONGITUDINAL},
        {"rigid full, independent shear", TT_STAGE_TREAD, TT_LATERAL_SHEAR_INDEPENDENT, TT_BULLDOZING_MOBILISED, 0,
         2000, TT_SLIP_SINKAGE_LONGITUDINAL},
        {"pneumatic full, isotropic, side wall", TT_STAGE_PNEUMATIC, TT_LATERAL_SHEAR_ISOTROPIC,
         TT_BULLDOZING_MOBILISED, 0, 200, TT_SLIP_SINKAGE_LONGITUDINAL},
        {"pneumatic full, no side wall", TT_STAGE_PNEUMATIC, TT_LATERAL_SHEAR_ISOTROPIC, TT_BULLDOZING_NONE, 0, 200,
         TT_SLIP_SINKAGE_LONGITUDINAL},
        {"load balance 3 kN, pneumatic full", TT_STAGE_PNEUMATIC, TT_LATERAL_SHEAR_ISOTROPIC,
         TT_BULLDOZING_MOBILISED, 1, 23, TT_SLIP_SINKAGE_LONGITUDINAL},
        /* the structure fitted to the measured wheels (docs/steering.md) */
        {"rigid W-R, total slip, wall-travel", TT_STAGE_WONG_REECE, TT_LATERAL_SHEAR_ISOTROPIC,
         TT_BULLDOZING_WALL_TRAVEL, 0, 2000, TT_SLIP_SINKAGE_TOTAL},
        {"rigid W-R, isotropic, side wall", TT_STAGE_WONG_REECE,
         TT_LATERAL_SHEAR_ISOTROPIC, TT_BULLDOZING_MOBILISED, 0, 2000, TT_SLIP_SINKAGE_LONGITUDINAL},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        job j = {lib, tt_tyre_default(), tt_model_stage(cases[i].stage), cases[i].solve, -1, 0.0};
        j.model.lateral_shear = cases[i].shear;
        j.model.bulldozing = cases[i].side;
        j.model.slip_sinkage = cases[i].slip_sinkage;
        const double straight = 1e6 * median_time(&j, cases[i].calls);
        j.slip_angle = 10.0 * M_PI / 180.0;
        const double steered = 1e6 * median_time(&j, cases[i].calls);
        char label[96];
        snprintf(label, sizeof label, "beta 10 deg, %s, all terrains", cases[i].label);
        printf("  %-62s %9.2f us  (%.2fx beta = 0%s)\n", label, steered, steered / straight,
               cases[i].stage == TT_STAGE_PNEUMATIC && !cases[i].solve ? "; target <= 1.5x" : "");
    }
}

int main(void)
{
    tt_terrain_library lib;
    tt_error err;
    if (tt_terrain_library_builtin(&lib, &err) != TT_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    const int lete = (int)(tt_terrain_library_find(&lib, "LETE sand") - lib.entries);
    const struct {
        const char *label;
        tt_stage stage;
        int solve, terrain, calls;
        double target_us;
    } cases[] = {
        {"contact, rigid full (Wong-Reece + return + tread), LETE sand", TT_STAGE_TREAD, 0, lete, 2000, 2},
        {"contact, rigid full, all 23 terrains x slips 0..0.9", TT_STAGE_TREAD, 0, -1, 2000, 2},
        {"contact, rigid Wong-Reece + return, no tread, all terrains", TT_STAGE_WONG_REECE, 0, -1, 2000, 0},
        {"contact, pneumatic full (r* to 1e-9 r), LETE sand", TT_STAGE_PNEUMATIC, 0, lete, 200, 20},
        {"contact, pneumatic full, all 23 terrains x slips 0..0.9", TT_STAGE_PNEUMATIC, 0, -1, 200, 20},
        {"load balance (3 kN), pneumatic full, LETE sand", TT_STAGE_PNEUMATIC, 1, lete, 20, 100},
        {"load balance (3 kN), pneumatic full, all 23 terrains", TT_STAGE_PNEUMATIC, 1, -1, 23, 100},
    };
    printf("terratyre %s benchmark: median time per call over %d batches, one thread\n",
           TERRATYRE_VERSION, BATCHES);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        job j = {&lib, tt_tyre_default(), tt_model_stage(cases[i].stage), cases[i].solve,
                 cases[i].terrain, 0.0};
        const double us = 1e6 * median_time(&j, cases[i].calls);
        if (cases[i].target_us > 0)
            printf("  %-62s %9.2f us  (target <= %g us)\n", cases[i].label, us, cases[i].target_us);
        else
            printf("  %-62s %9.2f us\n", cases[i].label, us);
    }
    /* each math path on the rigid and pneumatic full model, in the same run */
    for (int stage = TT_STAGE_TREAD; stage <= TT_STAGE_PNEUMATIC; ++stage) {
        job j = {&lib, tt_tyre_default(), tt_model_stage((tt_stage)stage), 0, -1, 0.0};
        j.model.math = TT_MATH_SCALAR;
        const int calls = stage == TT_STAGE_TREAD ? 2000 : 200;
        const double scalar_us = 1e6 * median_time(&j, calls);
        for (int m = TT_MATH_SCALAR; m < TT_MATH_COUNT; ++m) {
            if (!tt_math_supported((tt_math)m))
                continue;
            j.model.math = (tt_math)m;
            const double us = m == TT_MATH_SCALAR ? scalar_us : 1e6 * median_time(&j, calls);
            char label[96];
            snprintf(label, sizeof label, "contact, %s full, all terrains, math=%s",
                     stage == TT_STAGE_TREAD ? "rigid" : "pneumatic",
                     tt_choice_name(tt_choice(TT_CHOICE_MATH), m));
            printf("  %-62s %9.2f us  (%.2fx scalar)\n", label, us, scalar_us / us);
        }
    }
    steering_costs(&lib);
    quarter_car_runs(&lib, lete);
    tt_terrain_library_free(&lib);
    return sink_cache == 0.12345 ? 2 : 0; /* keeps the work observable */
}

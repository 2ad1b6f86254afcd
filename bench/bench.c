/* Benchmarks: median time per call over many calls, one thread.  Prints
 * figures; asserts nothing (speed is measured here, not in the tests). */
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
} job;

static double sink_cache;

static void one(const job *j, int k)
{
    const size_t t = j->terrain >= 0 ? (size_t)j->terrain : (size_t)k % j->lib->count;
    const tt_terrain *soil = &j->lib->entries[t].soil;
    const double slip = 0.1 * (k % 10);
    if (j->solve) {
        tt_sinkage s;
        tt_sinkage_solve(soil, &j->tyre, &j->model, 3000.0, slip, 0.0, &s, NULL);
        sink_cache += s.z0;
    } else {
        tt_contact c;
        tt_contact_eval(soil, &j->tyre, &j->model, 0.05, slip, &c, NULL);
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
        {"load balance (3 kN), pneumatic full, LETE sand", TT_STAGE_PNEUMATIC, 1, lete, 20, 200},
        {"load balance (3 kN), pneumatic full, all 23 terrains", TT_STAGE_PNEUMATIC, 1, -1, 23, 200},
    };
    printf("terratyre %s benchmark: median time per call over %d batches, one thread\n",
           TERRATYRE_VERSION, BATCHES);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        job j = {&lib, tt_tyre_default(), tt_model_stage(cases[i].stage), cases[i].solve,
                 cases[i].terrain};
        const double us = 1e6 * median_time(&j, cases[i].calls);
        if (cases[i].target_us > 0)
            printf("  %-62s %9.2f us  (target <= %g us)\n", cases[i].label, us, cases[i].target_us);
        else
            printf("  %-62s %9.2f us\n", cases[i].label, us);
    }
    /* each math path on the rigid and pneumatic full model, in the same run */
    for (int stage = TT_STAGE_TREAD; stage <= TT_STAGE_PNEUMATIC; ++stage) {
        job j = {&lib, tt_tyre_default(), tt_model_stage((tt_stage)stage), 0, -1};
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
    /* quarter car: the default scenario, 10 s simulated */
    const struct {
        const char *label;
        tt_stage stage;
        int adaptive;
        double target_s;
    } runs[] = {
        {"quarter car 10 s, RK4 1 ms, pneumatic full", TT_STAGE_PNEUMATIC, 0, 0.1},
        {"quarter car 10 s, RK4 1 ms, rigid full", TT_STAGE_TREAD, 0, 0.02},
        {"quarter car 10 s, adaptive rtol 1e-7, pneumatic full", TT_STAGE_PNEUMATIC, 1, 0},
    };
    const tt_terrain *soil = &lib.entries[lete].soil;
    const tt_tyre tyre = tt_tyre_default();
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; ++i) {
        const tt_model model = tt_model_stage(runs[i].stage);
        tt_quarter_car qc;
        memset(&qc, 0, sizeof qc);
        qc.soil = soil;
        qc.tyre = &tyre;
        qc.model = &model;
        qc.vehicle = tt_vehicle_default();
        qc.torque.kind = TT_TORQUE_CONSTANT;
        qc.torque.value = 1000.0;
        double t[5];
        long evals = 0;
        for (int rep = 0; rep < 5; ++rep) {
            tt_qc_state s;
            tt_qc_init(&s, 1.0, 2.5);
            const double t0 = now();
            if (runs[i].adaptive) {
                double h = 1e-3;
                tt_qc_advance(&qc, &s, 10.0, 1e-7, 1e-9, &h, NULL);
            } else {
                for (long k = 1; k <= 10000; ++k) {
                    tt_qc_step(&qc, &s, 1e-3, NULL);
                    s.t = k * 1e-3;
                }
            }
            t[rep] = now() - t0;
            evals = s.evaluations;
            sink_cache += s.y[TT_QC_V];
        }
        qsort(t, 5, sizeof t[0], cmp);
        if (runs[i].target_s > 0)
            printf("  %-62s %9.3f s   (%.0fx real time, %ld force evaluations; target <= %g s)\n",
                   runs[i].label, t[2], 10.0 / t[2], evals, runs[i].target_s);
        else
            printf("  %-62s %9.3f s   (%.0fx real time, %ld force evaluations)\n", runs[i].label, t[2],
                   10.0 / t[2], evals);
    }
    tt_terrain_library_free(&lib);
    return sink_cache == 0.12345 ? 2 : 0; /* keeps the work observable */
}

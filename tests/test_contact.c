/* Contact model: closed-form limit, MODEL.md section 13 invariants,
 * quadrature convergence, input validation. */
#include <stdio.h>

#include "test_support.h"

/* Bekker's closed form for a rigid wheel (MODEL.md 13) */
static double bekker_closed_form(const tt_terrain *s, const tt_tyre *t, double W)
{
    const double D = 2.0 * t->radius;
    return pow(3.0 * W / ((3.0 - s->n) * (s->kc + t->width * s->kphi) * sqrt(D)),
               2.0 / (2.0 * s->n + 1.0));
}

static void sinkage_approaches_bekker_closed_form(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    /* Bekker's (3 - n)/3 factor stands for the exact small-angle integral
     * I(n) below; the sinkage it gives is within 4 % of the exact one for
     * about 0.75 <= n <= 1.2 (equal at n = 1), so these are the library's
     * terrains where the 4 % check applies (North Gower, n = 0.73, is at 4.1 %) */
    const char *names[] = {"Dry sand", "Sandy loam 3", "LETE sand", "Upland sandy loam",
                           "Grenville loam"};
    tt_tyre tyre = tt_tyre_default();
    tt_model model = tt_model_stage(TT_STAGE_FRONT);
    double worst = 0.0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
        tt_terrain soil = *test_terrain(&lib, names[i]);
        assert_true(soil.n >= 0.5);
        soil.c = 0.0; /* shear excluded from the load balance */
        soil.phi = 1e-12;
        for (double ratio = 0.01; ratio <= 0.0601; ratio += 0.01) {
            /* the load that the closed form says sinks the wheel to ratio * r */
            const double z = ratio * tyre.radius;
            const tt_terrain *s = &soil;
            const double W = (3.0 - s->n) * (s->kc + tyre.width * s->kphi) *
                             sqrt(2.0 * tyre.radius) * pow(z, (2.0 * s->n + 1.0) / 2.0) / 3.0;
            assert_double_equal(bekker_closed_form(s, &tyre, W), z, 1e-12);
            tt_sinkage out;
            tt_error err;
            assert_int_equal(tt_sinkage_solve(&soil, &tyre, &model, W, 0.0, 0.0, &out, &err), TT_OK);
            const double e = fabs(out.z0 - z) / z;
            worst = fmax(worst, e);
            if (!(e < 0.04)) {
                print_error("%s z0/r %.2f: solved %.6g m, closed form %.6g m\n", names[i], ratio, out.z0, z);
                fail();
            }
        }
    }
    printf("  closed form: worst relative sinkage difference %.3g%% (z0/r <= 0.06, 5 terrains)\n",
           100.0 * worst);
    tt_terrain_library_free(&lib);
}

/* The small-sinkage limit of the rigid front-only wheel without shear, in
 * closed form for every n: with cos(t) - cos(tf) ~ (tf^2 - t^2)/2,
 * W = b k sqrt(D) z0^(n + 1/2) I(n), I(n) = sqrt(pi) Gamma(n+1) / (2 Gamma(n+3/2)). */
static void sinkage_approaches_the_exact_small_angle_limit(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    tt_tyre tyre = tt_tyre_default();
    tt_model model = tt_model_stage(TT_STAGE_FRONT);
    double worst = 0.0;
    for (size_t i = 0; i < lib.count; ++i) {
        tt_terrain soil = lib.entries[i].soil;
        soil.c = 0.0;
        soil.phi = 1e-12;
        double k;
        assert_int_equal(tt_terrain_pressure_coefficient(&soil, tyre.width, &k, NULL), TT_OK);
        const double n = soil.n;
        const double I = sqrt(M_PI) * tgamma(n + 1.0) / (2.0 * tgamma(n + 1.5));
        const double z = 1e-3 * tyre.radius;
        const double W = tyre.width * k * sqrt(2.0 * tyre.radius) * pow(z, n + 0.5) * I;
        tt_sinkage out;
        assert_int_equal(tt_sinkage_solve(&soil, &tyre, &model, W, 0.0, 0.0, &out, NULL), TT_OK);
        const double e = fabs(out.z0 - z) / z;
        worst = fmax(worst, e);
        assert_true(e < 2e-3);
    }
    printf("  small-angle limit: worst relative sinkage difference %.3g (z0/r = 1e-3, all 23 terrains)\n", worst);
    tt_terrain_library_free(&lib);
}

static void pressure_continuous_and_zero_at_the_ends(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    tt_tyre tyre = tt_tyre_default();
    enum { N = 40001 };
    static tt_stress_sample samples[N];
    const char *names[] = {"LETE sand", "Heavy clay 2", "Snow 1", "Compact sand"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; ++k) {
        for (int stage = TT_STAGE_RETURN; stage <= TT_STAGE_PNEUMATIC; ++stage) {
            tt_model model = tt_model_stage((tt_stage)stage);
            tt_contact c;
            assert_int_equal(tt_contact_distribution(test_terrain(&lib, names[k]), &tyre, &model,
                                                     0.06, 0.3, N, samples, &c, NULL), TT_OK);
            double pmax = 0.0;
            for (int i = 0; i < N; ++i)
                pmax = fmax(pmax, samples[i].pressure);
            assert_true(pmax > 0.0);
            /* the one exception (MODEL.md 13): Bekker with return on a capped
             * exit ends on the unloading line, above zero */
            if (stage == TT_STAGE_RETURN && c.exit_capped)
                assert_true(samples[0].pressure > 1e-3 * pmax);
            else
                assert_double_equal(samples[0].pressure, 0.0, 1e-9 * pmax);
            assert_double_equal(samples[N - 1].pressure, 0.0, 1e-9 * pmax);
            /* across theta_m the step between neighbours is as small as anywhere smooth */
            for (int i = 1; i < N; ++i) {
                if (samples[i - 1].theta <= c.theta_m && samples[i].theta > c.theta_m) {
                    const double jump = fabs(samples[i].pressure - samples[i - 1].pressure);
                    assert_true(jump < 1e-3 * pmax);
                    /* and the maximum sits at theta_m */
                    assert_true(samples[i - 1].pressure > 0.999 * pmax || samples[i].pressure > 0.999 * pmax);
                }
            }
        }
    }
    tt_terrain_library_free(&lib);
}

/* Bekker with return: behind BDC the pressure follows Wong's unloading line
 * p = p_u - k_u (z_u - z), k_u = k0 + Au z_u (MODEL.md 5, 6.2), computed
 * here from the terrain values, on the rim and on the lug tips; the exit is
 * capped at theta_f when the rebound p_u / k_u reaches the sinkage. */
static void return_follows_wongs_unloading_line(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const struct {
        const char *terrain;
        double z0;
        int capped;
    } cases[] = {{"LETE sand", 0.01, 1},    {"LETE sand", 0.004, 1}, {"LETE sand", 0.06, 0},
                 {"Heavy clay 1", 0.03, 1}, {"Heavy clay 1", 0.1, 0}, {"Dry sand", 0.02, -1}};
    enum { N = 41 };
    tt_stress_sample samples[N];
    int capped_seen = 0, open_seen = 0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        const tt_terrain *soil = test_terrain(&lib, cases[k].terrain);
        assert_int_equal(soil->law, TT_LAW_BEKKER);
        const double ks = soil->kc / tyre.width + soil->kphi;
        for (int tread = 0; tread <= 1; ++tread) {
            tt_model m = tt_model_stage(TT_STAGE_RETURN);
            m.tread = tread;
            tt_contact c;
            const double z0 = cases[k].z0, r = tyre.radius, t = tread ? tyre.lug_height : 0.0;
            assert_int_equal(tt_contact_distribution(soil, &tyre, &m, z0, 0.3, N, samples, &c, NULL),
                             TT_OK);
            const double pu = ks * pow(z0, soil->n), ku = soil->k0 + soil->Au * z0;
            const int capped = pu / ku >= z0;
            if (cases[k].capped >= 0)
                assert_int_equal(capped, cases[k].capped);
            assert_int_equal(c.exit_capped, capped);
            const double theta_f = acos(1.0 - z0 / r);
            const double theta_r = capped ? theta_f : acos(1.0 - z0 / r + (z0 - pu / ku) / r);
            assert_double_equal(c.theta_r, theta_r, 1e-12);
            capped_seen += capped;
            open_seen += !capped;
            const double zl0 = (r + t) * (1.0 - cos(theta_f));
            const double pl = ks * pow(zl0, soil->n), kl = soil->k0 + soil->Au * zl0;
            for (int i = 0; i < N; ++i) {
                const double th = samples[i].theta;
                if (!(th < 0.0))
                    continue;
                const double z = r * (cos(th) - cos(theta_f));
                assert_double_equal(samples[i].pressure, fmax(0.0, pu - ku * (z0 - z)), 1e-9 * pu);
                if (tread) {
                    const double zl = (r + t) * (cos(th) - cos(theta_f));
                    assert_double_equal(samples[i].lug_pressure, fmax(0.0, pl - kl * (zl0 - zl)),
                                        1e-9 * pl);
                }
            }
            /* the first sample is the exit: zero unless capped, p_u - k_u z0 if capped */
            assert_double_equal(samples[0].pressure, capped ? pu - ku * z0 : 0.0, 1e-9 * pu);
        }
    }
    assert_true(capped_seen > 0 && open_seen > 0);
    tt_terrain_library_free(&lib);
}

static void compare(const tt_contact *a, const tt_contact *b, double tol)
{
    const double scale = fabs(b->W) + fabs(b->DP) + 1.0;
    assert_double_equal(a->W, b->W, tol * scale);
    assert_double_equal(a->DP, b->DP, tol * scale);
    assert_double_equal(a->M, b->M, tol * scale * 0.4);
}

static void tread_limits_equal_the_plain_rim(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    for (int pneumatic = 0; pneumatic <= 1; ++pneumatic) {
        tt_model plain = tt_model_stage(pneumatic ? TT_STAGE_PNEUMATIC : TT_STAGE_TREAD);
        plain.tread = 0;
        tt_model treaded = plain;
        treaded.tread = 1;
        for (size_t i = 0; i < lib.count; ++i) {
            tt_terrain soil = lib.entries[i].soil;
            for (double slip = -0.5; slip <= 0.91; slip += 0.35) {
                tt_contact a, b;
                /* a = 0: no lugs */
                tt_tyre tyre = tt_tyre_default();
                tyre.lug_fraction = 0.0;
                assert_int_equal(tt_contact_eval(&soil, &tyre, &treaded, 0.05, slip, &a, NULL), TT_OK);
                assert_int_equal(tt_contact_eval(&soil, &tyre, &plain, 0.05, slip, &b, NULL), TT_OK);
                compare(&a, &b, 1e-9); /* equal up to quadrature cuts */
                /* t = 0, a > 0, mu large; cohesionless so rubber never binds */
                tyre = tt_tyre_default();
                tyre.lug_height = 0.0;
                tyre.lug_friction = 10.0;
                soil.c = 0.0;
                assert_int_equal(tt_contact_eval(&soil, &tyre, &treaded, 0.05, slip, &a, NULL), TT_OK);
                assert_int_equal(tt_contact_eval(&soil, &tyre, &plain, 0.05, slip, &b, NULL), TT_OK);
                compare(&a, &b, 1e-9); /* equal up to quadrature cuts */
                soil.c = lib.entries[i].soil.c;
            }
        }
    }
    tt_terrain_library_free(&lib);
}

static void stiff_tyre_is_rigid_and_stiff_soil_has_no_return(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    tt_tyre tyre = tt_tyre_default();
    const tt_model rigid = tt_model_stage(TT_STAGE_TREAD);
    const tt_model pneumatic = tt_model_stage(TT_STAGE_PNEUMATIC);
    for (size_t i = 0; i < lib.count; ++i) {
        const tt_terrain *soil = &lib.entries[i].soil;
        tt_contact r, p1, p2;
        assert_int_equal(tt_contact_eval(soil, &tyre, &rigid, 0.06, 0.2, &r, NULL), TT_OK);
        double previous = INFINITY;
        for (double kt = 1e8; kt <= 1e20; kt *= 1e4) {
            tyre.stiffness = kt;
            assert_int_equal(tt_contact_eval(soil, &tyre, &pneumatic, 0.06, 0.2, &p1, NULL), TT_OK);
            const double d = fabs(p1.W - r.W) / fabs(r.W);
            assert_true(d <= previous); /* approaches the rigid answer monotonically */
            previous = d;
        }
        assert_true(previous < 1e-6);
        tyre = tt_tyre_default();
        /* Au -> infinity: the soil springs back to the BDC depth, theta_r -> 0 */
        tt_terrain stiff = *soil;
        double last = INFINITY;
        for (double Au = 1e6; Au <= 1e22; Au *= 1e4) {
            stiff.Au = Au;
            assert_int_equal(tt_contact_eval(&stiff, &tyre, &rigid, 0.06, 0.2, &p2, NULL), TT_OK);
            assert_true(p2.theta_r <= last);
            last = p2.theta_r;
        }
        assert_true(last < 1e-4);
    }
    tt_terrain_library_free(&lib);
}

typedef struct quantity {
    const char *name;
    double (*get)(const tt_contact *);
} quantity;

static double get_W(const tt_contact *c) { return c->W; }
static double get_DP(const tt_contact *c) { return c->DP; }
static double get_M(const tt_contact *c) { return c->M / 0.4; }
static double get_H(const tt_contact *c) { return c->thrust; }
static double get_Rc(const tt_contact *c) { return c->compaction; }
static double get_rstar(const tt_contact *c) { return c->r_star; }
static double get_soil(const tt_contact *c) { return c->soil_sinkage; }
static double get_length(const tt_contact *c) { return c->contact_length; }
static double get_area(const tt_contact *c) { return c->contact_area; }

static void quadrature_converged(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const quantity q[] = {{"W", get_W},           {"DP", get_DP},         {"M/r", get_M},
                          {"thrust", get_H},      {"compaction", get_Rc}, {"r*", get_rstar},
                          {"soil sinkage", get_soil}, {"length", get_length}, {"area", get_area}};
    double worst = 0.0;
    char where[256] = "";
    long cases = 0, capped = 0;
    /* every stage, and Bekker with return on the lug tips and the pneumatic
     * tyre, where the unloading lines reach zero inside the contact */
    enum { MODELS = TT_STAGE_COUNT + 2 };
    tt_model models[MODELS];
    const char *labels[MODELS];
    for (int stage = 0; stage < TT_STAGE_COUNT; ++stage) {
        models[stage] = tt_model_stage((tt_stage)stage);
        labels[stage] = tt_stage_name((tt_stage)stage);
    }
    for (int pneumatic = 0; pneumatic <= 1; ++pneumatic) {
        tt_model *m = &models[TT_STAGE_COUNT + pneumatic];
        *m = tt_model_stage(pneumatic ? TT_STAGE_PNEUMATIC : TT_STAGE_TREAD);
        m->pressure = TT_PRESSURE_BEKKER_RETURN;
        labels[TT_STAGE_COUNT + pneumatic] = pneumatic ? "full, bekker-return" : "tread, bekker-return";
    }
    for (int model = 0; model < MODELS; ++model) {
        for (size_t i = 0; i < lib.count; ++i) {
            for (double z = 0.005; z <= 0.2 + 1e-12; z += 0.0325) {
                for (int k = -9; k <= 9; ++k) {
                    const double slip = 0.1 * k;
                    tt_model m = models[model];
                    tt_contact a, b;
                    assert_true(tt_contact_eval(&lib.entries[i].soil, &tyre, &m, z, slip, &a, NULL) >= 0);
                    m.nodes *= 2;
                    assert_true(tt_contact_eval(&lib.entries[i].soil, &tyre, &m, z, slip, &b, NULL) >= 0);
                    /* forces relative to the size of the force system (a force that
                     * crosses zero has no relative error of its own) */
                    const double force = fabs(b.W) + fabs(b.DP) + fabs(b.M) / tyre.radius;
                    for (size_t j = 0; j < sizeof q / sizeof q[0]; ++j) {
                        const double floor = j < 5 ? 1e-3 * force + 1e-9 : 1e-12;
                        const double e = rel_diff(q[j].get(&a), q[j].get(&b), floor);
                        if (e > worst) {
                            worst = e;
                            snprintf(where, sizeof where, "%s, stage %s, %s, z0 %.4g m, slip %.1f",
                                     q[j].name, labels[model], lib.entries[i].name, z, slip);
                        }
                    }
                    ++cases;
                    capped += a.exit_capped && m.pressure == TT_PRESSURE_BEKKER_RETURN;
                }
            }
        }
    }
    printf("  convergence: %ld cases (%ld Bekker-with-return on a capped exit), worst relative "
           "change on doubling the nodes %.3g (%s)\n",
           cases, capped, worst, where);
    assert_true(worst < 1e-6);
    assert_true(capped > 300); /* the capped regime is covered, not just present */
    tt_terrain_library_free(&lib);
}

/* A warm start reaches the same substitute circle in fewer passes. */
static void pneumatic_warm_start_agrees(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    long cold_passes = 0, warm_passes = 0;
    for (size_t i = 0; i < lib.count; ++i) {
        for (double slip = -0.6; slip <= 0.9; slip += 0.3) {
            tt_contact cold, warm;
            assert_int_equal(tt_contact_eval(&lib.entries[i].soil, &tyre, &model, 0.05, slip, &cold, NULL), TT_OK);
            assert_int_equal(tt_contact_eval_warm(&lib.entries[i].soil, &tyre, &model, 0.05, slip,
                                                  1.001 * cold.r_star, &warm, NULL), TT_OK);
            assert_double_equal(warm.r_star, cold.r_star, 2e-9 * tyre.radius);
            assert_double_equal(warm.W, cold.W, 1e-7 * fabs(cold.W));
            cold_passes += cold.passes;
            warm_passes += warm.passes;
        }
    }
    printf("  warm start: %ld passes against %ld cold\n", warm_passes, cold_passes);
    assert_true(warm_passes < cold_passes);
    tt_terrain_library_free(&lib);
}

/* The default model with its circle converged to 1e-14: the reference the
 * pneumatic iteration's answers are measured against. */
static tt_model converged_model(void)
{
    tt_model m = tt_model_default();
    m.pneumatic_tol = 1e-14;
    return m;
}

/* Along a chain of sinkages and slips (as a quarter car moves), the warm
 * start with its slope lands as close to the converged circle as a cold
 * start (against pneumatic_tol 1e-14), in fewer passes than without it. */
static void warm_start_slope_converges_in_fewer_passes(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default(), tight = converged_model();
    long with_slope = 0, without = 0;
    double worst = 0.0;
    for (size_t i = 0; i < lib.count; ++i) {
        tt_contact a = {0}, b = {0};
        for (int k = 0; k < 60; ++k) {
            const double z = 0.02 + 5e-5 * k, slip = 0.1 + 1e-3 * k; /* small steps, as between a quarter car's evaluations */
            tt_kinematics ka = tt_kinematics_at(z, slip), kb = ka;
            ka.r_star_guess = a.r_star > tyre.radius ? a.r_star : 0.0;
            ka.r_star_slope = ka.r_star_guess > 0.0 ? a.r_star_slope : 0.0;
            kb.r_star_guess = b.r_star > tyre.radius ? b.r_star : 0.0;
            tt_contact ref;
            assert_int_equal(tt_contact_evaluate(&lib.entries[i].soil, &tyre, &model, &ka, &a, NULL), TT_OK);
            assert_int_equal(tt_contact_evaluate(&lib.entries[i].soil, &tyre, &model, &kb, &b, NULL), TT_OK);
            assert_int_equal(tt_contact_eval(&lib.entries[i].soil, &tyre, &tight, z, slip, &ref, NULL), TT_OK);
            assert_true(a.r_star_slope < -0.5 || a.r_star == tyre.radius);
            worst = fmax(worst, fabs(a.W - ref.W) / fabs(ref.W));
            with_slope += a.passes;
            without += b.passes;
        }
    }
    printf("  warm start with its slope: %ld passes, without %ld; W within %.2g of the converged\n", with_slope,
           without, worst);
    assert_true(worst < 2e-10);
    assert_true(with_slope < 0.9 * without);
    tt_error err;
    tt_contact c;
    tt_kinematics kin = tt_kinematics_at(0.04, 0.3);
    kin.r_star_guess = 0.5;
    kin.r_star_slope = 1.0;
    assert_int_equal(tt_contact_evaluate(&lib.entries[0].soil, &tyre, &model, &kin, &c, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "r* slope = 1 must be 0 (none)"));
    kin.r_star_slope = NAN;
    assert_int_equal(tt_contact_evaluate(&lib.entries[0].soil, &tyre, &model, &kin, &c, &err), TT_ERR_INVALID);
    tt_terrain_library_free(&lib);
}

/* A cold solve against the circle converged to 1e-14: r* within the
 * tolerance 1e-9 min(r, 100 z0) on every terrain and slip, in fewer passes
 * than Brent alone took from the same bracket (4.77 on average). */
static void cold_solves_meet_the_tolerance_in_few_passes(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default(), tight = converged_model();
    long passes = 0, cases = 0;
    double worst = 0.0; /* |r* - converged| over the tolerance */
    for (size_t i = 0; i < lib.count; ++i)
        for (int k = 0; k < 10; ++k) {
            const double z = 0.05, slip = 0.1 * k;
            tt_contact c, ref;
            assert_int_equal(tt_contact_eval(&lib.entries[i].soil, &tyre, &model, z, slip, &c, NULL), TT_OK);
            assert_int_equal(tt_contact_eval(&lib.entries[i].soil, &tyre, &tight, z, slip, &ref, NULL), TT_OK);
            const double tol = model.pneumatic_tol * fmin(tyre.radius, 100.0 * z);
            worst = fmax(worst, fabs(c.r_star - ref.r_star) / tol);
            passes += c.passes;
            cases++;
        }
    printf("  %ld cold solves: %.2f passes each, r* within %.2f of the tolerance\n", cases,
           (double)passes / cases, worst);
    assert_true(worst <= 1.0);
    assert_true((double)passes / cases < 4.3);
    tt_terrain_library_free(&lib);
}

/* r_star_root, the Newton step from the final pass, against the circle
 * converged to 1e-14: it stays within the tolerance of r_star and lies
 * closer to the converged circle, cold and warm. */
static void the_root_estimate_improves_on_the_last_pass(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default(), tight = converged_model();
    double err_pass = 0.0, err_root = 0.0;
    int cases = 0;
    for (size_t i = 0; i < lib.count; ++i) {
        tt_contact warm = {0};
        for (int k = 0; k < 10; ++k) {
            const double z = 0.02 + 2e-4 * k, slip = 0.1 * k;
            tt_kinematics kin = tt_kinematics_at(z, slip);
            kin.r_star_guess = warm.r_star > tyre.radius ? warm.r_star_root : 0.0;
            kin.r_star_slope = kin.r_star_guess > 0.0 ? warm.r_star_slope : 0.0;
            tt_contact ref;
            assert_int_equal(tt_contact_evaluate(&lib.entries[i].soil, &tyre, &model, &kin, &warm, NULL), TT_OK);
            assert_int_equal(tt_contact_eval(&lib.entries[i].soil, &tyre, &tight, z, slip, &ref, NULL), TT_OK);
            if (ref.r_star == tyre.radius)
                continue;
            const double tol = model.pneumatic_tol * fmin(tyre.radius, 100.0 * z);
            assert_true(fabs(warm.r_star_root - warm.r_star) <= tol);
            err_pass = fmax(err_pass, fabs(warm.r_star - ref.r_star));
            err_root = fmax(err_root, fabs(warm.r_star_root - ref.r_star));
            cases++;
        }
    }
    printf("  %d contacts: the final pass within %.2g m of the converged r*, its root estimate within %.2g m\n",
           cases, err_pass, err_root);
    assert_true(cases > 100);
    assert_true(err_root < 0.1 * err_pass);
    tt_terrain_library_free(&lib);
}

static void rejects_bad_input_with_a_message(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_terrain good = *test_terrain(&lib, "LETE sand");
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    tt_contact out;
    memset(&out, 0x5a, sizeof out);
    const tt_contact untouched = out;
    tt_error err;
    assert_int_equal(tt_contact_eval(&good, &tyre, &model, 0.0, 0.1, &out, &err), TT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "z0 = 0 m"));
    assert_int_equal(tt_contact_eval(&good, &tyre, &model, NAN, 0.1, &out, &err), TT_ERR_DOMAIN);
    assert_int_equal(tt_contact_eval(&good, &tyre, &model, 0.5, 0.1, &out, &err), TT_ERR_DOMAIN);
    assert_int_equal(tt_contact_eval(&good, &tyre, &model, 0.05, 1.5, &out, &err), TT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "slip = 1.5"));
    assert_int_equal(tt_contact_eval(&good, &tyre, &model, 0.05, NAN, &out, &err), TT_ERR_DOMAIN);
    tt_terrain bad = good;
    bad.phi = M_PI / 2;
    assert_int_equal(tt_contact_eval(&bad, &tyre, &model, 0.05, 0.1, &out, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "phi = 90 deg"));
    bad = good;
    bad.n = -1;
    assert_int_equal(tt_contact_eval(&bad, &tyre, &model, 0.05, 0.1, &out, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "n = -1"));
    bad = good;
    bad.K = INFINITY;
    assert_int_equal(tt_contact_eval(&bad, &tyre, &model, 0.05, 0.1, &out, &err), TT_ERR_INVALID);
    tt_tyre t2 = tyre;
    t2.width = -0.3;
    assert_int_equal(tt_contact_eval(&good, &t2, &model, 0.05, 0.1, &out, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "width = -0.3 m"));
    tt_model m2 = model;
    m2.nodes = 1000;
    assert_int_equal(tt_contact_eval(&good, &tyre, &m2, 0.05, 0.1, &out, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "nodes = 1000"));
    assert_memory_equal(&out, &untouched, sizeof out);
    tt_terrain_library_free(&lib);
}

/* the kinematics struct is the one entry point: the old calls are wrappers */
static void kinematics_entry_point(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_terrain *soil = test_terrain(&lib, "LETE sand");
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    tt_contact a, b;
    tt_kinematics kin = tt_kinematics_at(0.04, 0.3);
    assert_int_equal(tt_contact_evaluate(soil, &tyre, &model, &kin, &a, NULL), TT_OK);
    assert_int_equal(tt_contact_eval(soil, &tyre, &model, 0.04, 0.3, &b, NULL), TT_OK);
    assert_memory_equal(&a, &b, sizeof a);
    kin.r_star_guess = a.r_star;
    assert_int_equal(tt_contact_evaluate(soil, &tyre, &model, &kin, &a, NULL), TT_OK);
    assert_int_equal(tt_contact_eval_warm(soil, &tyre, &model, 0.04, 0.3, b.r_star, &b, NULL), TT_OK);
    assert_memory_equal(&a, &b, sizeof a);
    tt_error err;
    kin.slip_angle = 2.0;
    assert_int_equal(tt_contact_evaluate(soil, &tyre, &model, &kin, &a, &err), TT_ERR_DOMAIN);
    assert_non_null(strstr(err.message, "outside [-89.9, 89.9] deg"));
    kin.slip_angle = 89.95 * M_PI / 180.0; /* the one range of the library, the CLI, Python and the FMU */
    assert_int_equal(tt_contact_evaluate(soil, &tyre, &model, &kin, &a, &err), TT_ERR_DOMAIN);
    kin.slip_angle = 0.0;
    kin.ground_slope = 0.1;
    assert_int_equal(tt_contact_evaluate(soil, &tyre, &model, &kin, &a, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "ground slope"));
    tt_terrain_library_free(&lib);
}

/* The slip-dependent exponent law: n1 = 0 is the Bekker law bit for bit;
 * n1 > 0 is the Bekker law with n = n0 + n1 |i| at each slip. */
static void bekker_slip_law(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_tyre tyre = tt_tyre_default();
    int compared = 0;
    for (size_t t = 0; t < lib.count; ++t) {
        const tt_terrain *plain = &lib.entries[t].soil;
        if (plain->law != TT_LAW_BEKKER)
            continue;
        for (int stage = 0; stage < TT_STAGE_COUNT; ++stage) {
            const tt_model model = tt_model_stage((tt_stage)stage);
            for (double slip = -0.6; slip <= 0.91; slip += 0.3) {
                tt_terrain with = *plain;
                with.law = TT_LAW_BEKKER_SLIP;
                with.n1 = 0.0;
                with.n2 = NAN; /* not given: n1 on the skid side too */
                tt_contact a, b;
                assert_int_equal(tt_contact_eval(plain, &tyre, &model, 0.04, slip, &a, NULL), TT_OK);
                assert_int_equal(tt_contact_eval(&with, &tyre, &model, 0.04, slip, &b, NULL), TT_OK);
                assert_memory_equal(&a, &b, sizeof a);
                with.n1 = 0.3;
                tt_terrain shifted = *plain;
                shifted.n = plain->n + 0.3 * fabs(slip);
                assert_int_equal(tt_contact_eval(&with, &tyre, &model, 0.04, slip, &a, NULL), TT_OK);
                assert_int_equal(tt_contact_eval(&shifted, &tyre, &model, 0.04, slip, &b, NULL), TT_OK);
                assert_memory_equal(&a, &b, sizeof a);
                with.n2 = 0.55; /* its own skid growth: read only at i < 0 */
                shifted.n = plain->n + (slip < 0.0 ? 0.55 : 0.3) * fabs(slip);
                assert_int_equal(tt_contact_eval(&with, &tyre, &model, 0.04, slip, &a, NULL), TT_OK);
                assert_int_equal(tt_contact_eval(&shifted, &tyre, &model, 0.04, slip, &b, NULL), TT_OK);
                assert_memory_equal(&a, &b, sizeof a);
                ++compared;
            }
        }
    }
    assert_true(compared >= 5 * 20 * 5);
    /* in a terrain file: n1 is required by the law, and only read by it */
    const char *text = "[[terrain]]\nname = \"digging sand\"\nunits = \"SI\"\nlaw = \"bekker-slip\"\n"
                       "n = 1.1\nn1 = 0.2\nkc = 900\nkphi = 1.5e6\nc = 1e3\nphi = 28\nK = 0.02\n"
                       "k0 = 0\nAu = 5e8\nc1 = 0.43\nc2 = 0.32\n";
    tt_terrain_library one;
    tt_error err;
    assert_int_equal(tt_terrain_library_parse(text, "t.toml", &one, &err), TT_OK);
    assert_int_equal(one.entries[0].soil.law, TT_LAW_BEKKER_SLIP);
    assert_double_equal(tt_terrain_exponent(&one.entries[0].soil, -0.5), 1.2, 1e-15);
    size_t count;
    const tt_param_info *table = tt_terrain_params(&count);
    assert_int_equal(one.entries[0].provenance[tt_param_find(table, count, "n2") - table], TT_PROVENANCE_MISSING);
    tt_terrain_library_free(&one);
    tt_terrain_library_free(&lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(kinematics_entry_point),
        cmocka_unit_test(bekker_slip_law),
        cmocka_unit_test(sinkage_approaches_bekker_closed_form),
        cmocka_unit_test(sinkage_approaches_the_exact_small_angle_limit),
        cmocka_unit_test(pressure_continuous_and_zero_at_the_ends),
        cmocka_unit_test(return_follows_wongs_unloading_line),
        cmocka_unit_test(tread_limits_equal_the_plain_rim),
        cmocka_unit_test(stiff_tyre_is_rigid_and_stiff_soil_has_no_return),
        cmocka_unit_test(quadrature_converged),
        cmocka_unit_test(pneumatic_warm_start_agrees),
        cmocka_unit_test(warm_start_slope_converges_in_fewer_passes),
        cmocka_unit_test(the_root_estimate_improves_on_the_last_pass),
        cmocka_unit_test(cold_solves_meet_the_tolerance_in_few_passes),
        cmocka_unit_test(rejects_bad_input_with_a_message),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

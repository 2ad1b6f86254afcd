/* Terrain files: the built-in library, unit conversion, provenance, and the
 * rejection of malformed files with file:line:column. */
#include <stdio.h>

#include "test_support.h"

static void builtin_has_the_reports_terrains(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    assert_int_equal(lib.count, 23);
    const char *names[] = {"Dry sand", "Sandy loam 6", "Heavy clay 2", "LETE sand", "Grenville loam",
                           "Snow 3", "Compact sand", "Loose sand"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i)
        assert_non_null(tt_terrain_library_find(&lib, names[i]));
    /* name matching ignores case, spaces, '-' and '_' */
    assert_ptr_equal(tt_terrain_library_find(&lib, "lete-SAND"), tt_terrain_library_find(&lib, "LETE sand"));
    assert_null(tt_terrain_library_find(&lib, "moon dust"));
    /* kN/m^(n+2) in the file -> N/m^(n+2) */
    const tt_terrain *lete = test_terrain(&lib, "LETE sand");
    assert_double_equal(lete->kphi, 5301e3, 1e-6);
    assert_double_equal(lete->phi, 31.1 * M_PI / 180.0, 1e-15);
    tt_terrain_library_free(&lib);
}

static void table1_sands_convert_from_imperial(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    const tt_terrain *s = test_terrain(&lib, "Compact sand");
    const double psi = 4.4482216152605 / (0.0254 * 0.0254); /* Pa per lb/in^2 */
    assert_int_equal(s->law, TT_LAW_WONG_REECE);
    assert_double_equal(s->k1, 20.0 * psi, 1e-6);
    assert_double_equal(s->k2, 2.5 * psi / 0.0254, 1e-6);
    assert_double_equal(s->c, 0.10 * psi, 1e-9);
    assert_double_equal(s->gamma, 0.0575 * psi / 0.0254, 1e-6);
    assert_double_equal(s->K, 1.5 * 0.0254, 1e-15);
    assert_double_equal(s->n, 0.4706, 0);
    /* MODEL.md 2: read this way a 2006 lb wheel sinks inches, not past its radius */
    tt_tyre tyre = tt_tyre_default();
    tt_model model = tt_model_stage(TT_STAGE_WONG_REECE);
    model.exit = TT_EXIT_NONE;
    tt_sinkage out;
    assert_int_equal(tt_sinkage_solve(s, &tyre, &model, 2006 * 4.4482216152605, 0.0, 0.0, &out, NULL), TT_OK);
    assert_true(out.z0 > 0.01 && out.z0 < 0.2);
    tt_terrain_library_free(&lib);
}

static void provenance_is_tracked(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    const size_t K = (size_t)(tt_param_find(p, count, "K") - p);
    const size_t n = (size_t)(tt_param_find(p, count, "n") - p);
    const size_t kc = (size_t)(tt_param_find(p, count, "kc") - p);
    const tt_terrain_entry *dry = tt_terrain_library_find(&lib, "Dry sand");
    const tt_terrain_entry *compact = tt_terrain_library_find(&lib, "Compact sand");
    assert_int_equal(dry->provenance[K], TT_PROVENANCE_ASSUMED);
    assert_int_equal(dry->provenance[n], TT_PROVENANCE_MEASURED);
    assert_int_equal(compact->provenance[K], TT_PROVENANCE_MEASURED);
    assert_int_equal(compact->provenance[kc], TT_PROVENANCE_UNUSED);
    tt_terrain_entry e = *dry;
    tt_error err;
    assert_int_equal(tt_terrain_entry_override(&e, "K=0.02", &err), TT_OK);
    assert_double_equal(e.soil.K, 0.02, 0);
    assert_int_equal(e.provenance[K], TT_PROVENANCE_OVERRIDE);
    assert_int_equal(tt_terrain_entry_override(&e, "phi=95", &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "phi = 95 deg"));
    assert_int_equal(tt_terrain_entry_override(&e, "K=0.0x", &err), TT_ERR_INVALID);
    assert_int_equal(tt_terrain_entry_override(&e, "k1=5", &err), TT_ERR_INVALID);
    assert_int_equal(tt_terrain_entry_override(&e, "zeta=5", &err), TT_ERR_INVALID);
    tt_terrain_library_free(&lib);
}

#define GOOD_HEAD "[assumed]\nunits = \"kN-kPa\"\nK = 0.05\nk0 = 0\nAu = 503000\nc1 = 0.43\nc2 = 0.32\n"
#define GOOD_RECORD "[[terrain]]\nname = \"T\"\nunits = \"kN-kPa\"\nn = 0.8\nkc = 1\nkphi = 100\nc = 1\n"

/* Each bad file must fail with "file:line:column:" and the words given. */
static void rejects_bad_files(void **state)
{
    (void)state;
    static const struct {
        const char *text, *where, *words;
    } cases[] = {
        {GOOD_HEAD GOOD_RECORD "phi = 30\n", NULL, NULL},
        {GOOD_HEAD GOOD_RECORD "phi = 30\nfoo = 1\n", "t.toml:16:1:", "unknown key foo"},
        {GOOD_HEAD GOOD_RECORD "phi = 30\nn = 0.7\n", "t.toml:16:1:", "duplicate key n"},
        {GOOD_HEAD "[[terrain]]\nname = \"T\"\nunits = \"kN-kPa\"\nn = 0.79x\n", "t.toml:11:5:", "trailing"},
        {GOOD_HEAD "[[terrain]]\nname = \"T\"\nunits = \"kN-kPa\"\nn = nan\n", "t.toml:11:5:", "not supported: inf and nan"},
        {GOOD_HEAD "[[terrain]]\nname = \"T\"\nunits = \"kN-kPa\"\nn = inf\n", "t.toml:11:5:", "not supported: inf and nan"},
        {GOOD_HEAD "[[terrain]]\nname = \"T\"\nunits = \"kN-kPa\"\nn = 1e999\n", "t.toml:11:5:", "finite"},
        {GOOD_HEAD "[[terrain]]\nname = \"T\"\nunits = \"kN-kPa\"\nn = 0\nkc = 1\nkphi = 1\nc = 1\nphi = 30\n", "t.toml:11:1:", "n = 0"},
        {GOOD_HEAD GOOD_RECORD "phi = 90\n", "t.toml:15:1:", "phi = 90 deg"},
        {GOOD_HEAD GOOD_RECORD "phi = 0\n", "t.toml:15:1:", "phi = 0 deg"},
        {GOOD_HEAD GOOD_RECORD "phi = 30\nK = 0\n", "t.toml:16:1:", "K = 0"},
        {GOOD_HEAD GOOD_RECORD "phi = -5\n", "t.toml:15:1:", "outside"},
        {GOOD_HEAD GOOD_RECORD, "t.toml:8:1:", "no value for phi"},
        {GOOD_RECORD "phi = 30\n", "t.toml:1:1:", "no value for K"},
        {GOOD_HEAD GOOD_RECORD "phi = 30\n" GOOD_RECORD "phi = 30\n", "t.toml:16:1:", "defined twice"},
        {GOOD_HEAD GOOD_RECORD "phi = 30\nk1 = 3\n", "t.toml:16:1:", "not read by the bekker"},
        {GOOD_HEAD "[[terrain]]\nname = \"T\"\nunits = \"furlongs\"\n", "t.toml:10:1:", "not a known unit system"},
        {GOOD_HEAD "[[terrain]]\nname = \"T\n", "t.toml:9:8:", "unterminated string"},
        {GOOD_HEAD "[terrains]\n", "t.toml:8:1:", "unknown section"},
        {GOOD_HEAD "[assumed]\n", "t.toml:8:1:", "already defined"},
        {GOOD_HEAD "[[terrain]\n", "t.toml:8:1:", "malformed section header"},
        {GOOD_HEAD "just words\n", "t.toml:8:6:", "expected '='"},
        {GOOD_HEAD GOOD_RECORD "phi = 30 31\n", "t.toml:15:10:", "unexpected text"},
        {GOOD_HEAD GOOD_RECORD "phi = 30\nassumed = [\"Q\"]\n", "t.toml:16:1:", "not a value of this terrain"},
        {GOOD_HEAD, "t.toml:1:1:", "no [[terrain]] records"},
        {"", "t.toml:1:1:", "no [[terrain]] records"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        tt_terrain_library lib;
        tt_error err = {""};
        const tt_status st = tt_terrain_library_parse(cases[i].text, "t.toml", &lib, &err);
        if (!cases[i].where) {
            assert_int_equal(st, TT_OK);
            tt_terrain_library_free(&lib);
            continue;
        }
        if (st == TT_OK || strncmp(err.message, cases[i].where, strlen(cases[i].where)) != 0 ||
            !strstr(err.message, cases[i].words)) {
            print_error("case %zu: status %d, message '%s', wanted '%s' ... '%s'\n", i, st,
                        err.message, cases[i].where, cases[i].words);
            fail();
        }
    }
}

static void loads_a_file_from_disk(void **state)
{
    (void)state;
    const char *path = "test_terrain_file.toml";
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(GOOD_HEAD GOOD_RECORD "phi = 30\nmoisture = 12\nassumed = [\"c\"]\n", f);
    fclose(f);
    tt_terrain_library lib;
    tt_error err;
    assert_int_equal(tt_terrain_library_load(path, &lib, &err), TT_OK);
    assert_int_equal(lib.count, 1);
    assert_double_equal(lib.entries[0].soil.kphi, 1e5, 1e-9);
    assert_true(lib.entries[0].has_moisture);
    tt_terrain_library_free(&lib);
    remove(path);
    assert_int_equal(tt_terrain_library_load("no/such/file.toml", &lib, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "no/such/file.toml: cannot open"));
}

/* A file need not give what the chosen model never reads: k0, Au (the
 * elastic return) and c1, c2 (the Wong-Reece theta_m laws).  A model that
 * reads one refuses and names it. */
static void values_a_model_never_reads_are_optional(void **state)
{
    (void)state;
    const char *text = "[[terrain]]\nname = \"Bare\"\nunits = \"SI\"\nn = 1.1\nkc = 990\n"
                       "kphi = 1.5e6\nc = 1000\nphi = 28\nK = 0.025\n";
    tt_terrain_library lib;
    tt_error err;
    assert_int_equal(tt_terrain_library_parse(text, "bare.toml", &lib, &err), TT_OK);
    const tt_terrain_entry *e = &lib.entries[0];
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    const char *optional[] = {"k0", "Au", "c1", "c2"};
    for (size_t i = 0; i < 4; ++i) {
        const tt_param_info *info = tt_param_find(p, count, optional[i]);
        assert_int_equal(e->provenance[info - p], TT_PROVENANCE_MISSING);
        assert_true(isnan(tt_param_get(info, &e->soil)));
    }
    const tt_tyre tyre = tt_tyre_default();
    tt_contact c;
    tt_model m = tt_model_stage(TT_STAGE_FRONT);
    assert_int_equal(tt_contact_eval(&e->soil, &tyre, &m, 0.05, 0.2, &c, &err), TT_OK);
    assert_true(isfinite(c.W) && c.W > 0.0);
    m = tt_model_stage(TT_STAGE_RETURN);
    assert_int_equal(tt_contact_eval(&e->soil, &tyre, &m, 0.05, 0.2, &c, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "no k0"));
    m = tt_model_stage(TT_STAGE_WONG_REECE);
    m.exit = TT_EXIT_LAMBDA;
    m.lambda = 0.5;
    assert_int_equal(tt_contact_eval(&e->soil, &tyre, &m, 0.05, 0.2, &c, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "no c1"));
    m.theta_m = TT_THETA_M_FIXED; /* a fixed theta_m reads neither */
    m.max_stress_angle = 0.1;
    assert_int_equal(tt_contact_eval(&e->soil, &tyre, &m, 0.05, 0.2, &c, &err), TT_OK);
    assert_double_equal(c.theta_m, 0.1, 1e-15);
    tt_terrain_library_free(&lib);
}

/* law=NAME changes the law; what the new law reads must then be set. */
static void an_override_changes_the_law(void **state)
{
    (void)state;
    tt_terrain_library lib = test_library();
    tt_terrain_entry e = *tt_terrain_library_find(&lib, "LETE sand");
    tt_error err;
    assert_int_equal(tt_terrain_entry_override(&e, "law=wong-reece", &err), TT_OK);
    assert_int_equal(e.soil.law, TT_LAW_WONG_REECE);
    assert_int_equal(tt_terrain_entry_check(&e, &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "no value for k1"));
    assert_int_equal(tt_terrain_entry_override(&e, "k1=1e4", &err), TT_OK);
    assert_int_equal(tt_terrain_entry_override(&e, "k2=5e5", &err), TT_OK);
    assert_int_equal(tt_terrain_entry_check(&e, &err), TT_OK);
    double k;
    assert_int_equal(tt_terrain_pressure_coefficient(&e.soil, 0.3, &k, &err), TT_OK);
    assert_double_equal(k, (1e4 + 0.3 * 5e5) / pow(0.3, e.soil.n), 1e-9 * k); /* (k1 + b k2) / b^n */
    assert_int_equal(tt_terrain_entry_override(&e, "law=mud", &err), TT_ERR_INVALID);
    assert_non_null(strstr(err.message, "not a pressure law"));
    tt_terrain_library_free(&lib);
}

/* A record terratyre fit wrote: fitted values marked, the covariance read
 * as numbers and checked against the fitted list. */
static void a_fitted_record_carries_its_covariance(void **state)
{
    (void)state;
    const char *head = "[[terrain]]\nname = \"f\"\nunits = \"SI\"\nsource = \"s\"\nn = 1.1\nkc = 0\n"
                       "kphi = 8e6\nc = 1000\nphi = 29\nK = 0.01\nfitted_source = \"fitted to a.csv, 2026-12-15\"\n";
    char text[1024];
    tt_terrain_library lib;
    tt_error err;
    snprintf(text, sizeof text, "%sfitted = [\"c\", \"K\"]\ncovariance = [4e4, -1.5, -1.5, 1e-4]\n", head);
    assert_int_equal(tt_terrain_library_parse(text, "f.toml", &lib, &err), TT_OK);
    const tt_terrain_entry *e = &lib.entries[0];
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    assert_int_equal(e->fitted_count, 2);
    assert_string_equal(p[e->fitted_param[0]].key, "c");
    assert_int_equal(e->provenance[e->fitted_param[1]], TT_PROVENANCE_FITTED);
    assert_int_equal(e->provenance[tt_param_find(p, count, "kphi") - p], TT_PROVENANCE_MEASURED);
    assert_double_equal(e->covariance[1], -1.5, 0.0);
    assert_double_equal(e->covariance[3], 1e-4, 0.0);
    assert_string_equal(e->fitted_source, "fitted to a.csv, 2026-12-15");
    assert_string_equal(tt_provenance_name(TT_PROVENANCE_FITTED), "fitted");
    tt_terrain_library_free(&lib);
    static const struct {
        const char *tail, *message;
    } bad[] = {
        {"fitted = [\"c\"]\ncovariance = [1, 2]\n", "1 x 1 = 1 numbers"},
        {"fitted = [\"c\", \"K\"]\ncovariance = [1, 2, 2, 1]\n", "not a covariance matrix at (1, 2)"},
        {"fitted = [\"c\", \"K\"]\ncovariance = [1, 0, 0.1, 1]\n", "not a covariance matrix"},
        {"fitted = [\"c\"]\ncovariance = [-1]\n", "not a covariance matrix"},
        {"fitted = [\"k1\"]\n", "fitted lists \"k1\""},
        {"fitted = [\"c\", \"c\"]\n", "twice"},
        {"covariance = [1]\n", "covariance needs fitted"},
        {"fitted = [\"c\"]\ncovariance = [1e]\n", "list item 1e"},
        {"fitted = [\"c\"]\ncovariance = [nan]\n", "inf and nan"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        snprintf(text, sizeof text, "%s%s", head, bad[i].tail);
        assert_int_equal(tt_terrain_library_parse(text, "f.toml", &lib, &err), TT_ERR_INVALID);
        if (!strstr(err.message, bad[i].message))
            fail_msg("'%s': '%s' lacks '%s'", bad[i].tail, err.message, bad[i].message);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(builtin_has_the_reports_terrains),
        cmocka_unit_test(table1_sands_convert_from_imperial),
        cmocka_unit_test(provenance_is_tracked),
        cmocka_unit_test(rejects_bad_files),
        cmocka_unit_test(loads_a_file_from_disk),
        cmocka_unit_test(values_a_model_never_reads_are_optional),
        cmocka_unit_test(an_override_changes_the_law),
        cmocka_unit_test(a_fitted_record_carries_its_covariance),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The contact and the load balance over broadcast arrays, the stress
 * distribution and the gradeability. */
#include "gateway.h"

#include <math.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979323846

/* Three inputs expanded together by MATLAB's implicit expansion rules:
 * each dimension equal or 1. */
typedef struct expansion {
    const double *x[3];
    mwSize nd[3], dims[3][8];
    mwSize out_nd, out_dims[8];
    size_t n;
} expansion;

static void expand(expansion *e, const mxArray *const *a, const char *const *names)
{
    e->out_nd = 2;
    for (int k = 0; k < 3; ++k) {
        if (!mxIsDouble(a[k]) || mxIsComplex(a[k]) || mxIsSparse(a[k]))
            gw_input_error("%s must be a real double array", names[k]);
        e->nd[k] = mxGetNumberOfDimensions(a[k]);
        if (e->nd[k] > 8)
            gw_input_error("%s has %zu dimensions (at most 8)", names[k], (size_t)e->nd[k]);
        memcpy(e->dims[k], mxGetDimensions(a[k]), e->nd[k] * sizeof(mwSize));
        e->x[k] = mxGetPr(a[k]);
        if (e->nd[k] > e->out_nd)
            e->out_nd = e->nd[k];
    }
    e->n = 1;
    for (mwSize d = 0; d < e->out_nd; ++d) {
        mwSize size = 1;
        for (int k = 0; k < 3; ++k) {
            const mwSize s = d < e->nd[k] ? e->dims[k][d] : 1;
            if (s == 1)
                continue;
            if (size != 1 && s != size)
                gw_input_error("%s, %s and %s have sizes that do not expand together (dimension %zu: %zu and %zu)",
                               names[0], names[1], names[2], (size_t)d + 1, (size_t)size, (size_t)s);
            size = s;
        }
        /* a dimension of 0 in any input empties the result */
        for (int k = 0; k < 3; ++k)
            if (d < e->nd[k] && e->dims[k][d] == 0)
                size = 0;
        e->out_dims[d] = size;
        e->n *= size;
    }
}

/* The element of input k at output linear index i. */
static double element(const expansion *e, int k, size_t i)
{
    size_t index = 0, stride = 1;
    for (mwSize d = 0; d < e->out_nd; ++d) {
        const size_t sub = i % e->out_dims[d];
        i /= e->out_dims[d];
        const mwSize s = d < e->nd[k] ? e->dims[k][d] : 1;
        if (s != 1)
            index += sub * stride;
        stride *= s;
    }
    return e->x[k][index];
}

static const char *status_at(const void *ctx, size_t k)
{
    return gw_status_word(((const tt_status *)ctx)[k]);
}

static const char *flags_at(const void *ctx, size_t k)
{
    return tt_contact_flags_text((unsigned)((const double *)ctx)[k]);
}

/* A call's terrain (prhs[0]) and its name-value arguments names[0..count),
 * the last two 'tyre' and 'model': v gets the values, s the set-up. */
static void read_call(const char *command, int nrhs, const mxArray **prhs, const char *const *names, int count,
                      const mxArray **v, gw_setup *s)
{
    if (nrhs < 1)
        gw_input_error("terratyre.%s needs a terrain", command);
    gw_name_values(command, nrhs - 1, prhs + 1, names, count, v);
    gw_terrain_of(prhs[0], &s->soil);
    gw_tyre_of(v[count - 2], &s->tyre);
    gw_model_of(v[count - 1], &s->model);
}

/* contact and sinkage: the columns of terratyre/contact_row.h over the
 * expanded inputs, status and flags as cellstr. */
static void evaluate(const char *command, int load_balance, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    static const char *const names[] = {"sinkage", "load", "slip", "slipAngle", "tyre", "model"};
    const mxArray *v[6];
    gw_setup s;
    read_call(command, nrhs, prhs, names, 6, v, &s);
    const char *first = load_balance ? "load" : "sinkage";
    if (!v[load_balance])
        gw_input_error("terratyre.%s needs '%s' (%s)", command, first, load_balance ? "the vertical load [N]"
                                                                                        : "the hub sinkage [m]");
    if (v[1 - load_balance])
        gw_input_error("terratyre.%s takes '%s', not '%s' (terratyre.%s takes that)", command, first,
                       names[1 - load_balance], load_balance ? "contact" : "sinkage");
    mxArray *zero = mxCreateDoubleScalar(0.0);
    const mxArray *in[3] = {v[load_balance], v[2] ? v[2] : zero, v[3] ? v[3] : zero};
    const char *in_names[3] = {first, "slip", "slipAngle"};
    expansion e;
    expand(&e, in, in_names);
    const char *const *columns = tt_contact_column_names();
    double *col[TT_CONTACT_COLUMNS];
    mxArray *arrays[TT_CONTACT_COLUMNS];
    for (int k = 0; k < TT_CONTACT_COLUMNS; ++k) {
        arrays[k] = mxCreateUninitNumericArray(e.out_nd, e.out_dims, mxDOUBLE_CLASS, mxREAL); /* every element is written */
        col[k] = mxGetPr(arrays[k]);
    }
    tt_status *status = mxMalloc((e.n ? e.n : 1) * sizeof *status);
    for (size_t i = 0; i < e.n; ++i) {
        const double a = element(&e, 0, i), slip = element(&e, 1, i), deg = element(&e, 2, i);
        if (!isfinite(a) || !isfinite(slip) || !isfinite(deg))
            gw_input_error("terratyre.%s: element %zu: %s = %g, slip = %g, slipAngle = %g deg must be finite", command,
                           i + 1, first, a, slip, deg);
        if (fabs(deg) > TT_SLIP_ANGLE_MAX_DEG)
            gw_input_error("terratyre.%s: element %zu: slipAngle = %g deg is outside [-%g, %g] deg", command, i + 1,
                           deg, TT_SLIP_ANGLE_MAX_DEG, TT_SLIP_ANGLE_MAX_DEG);
        double row[TT_CONTACT_COLUMNS];
        tt_error err;
        status[i] = tt_contact_row(&s.soil, &s.tyre, &s.model, load_balance, a, slip, deg * PI / 180.0, row, &err);
        if (status[i] < 0)
            gw_input_error("terratyre.%s: element %zu (%s = %g, slip = %g, slipAngle = %g deg): %s", command, i + 1,
                           first, a, slip, deg, err.message);
        row[TT_CONTACT_COLUMNS - 2] = deg; /* the slip angle as given, as the CLI prints it */
        for (int k = 0; k < TT_CONTACT_COLUMNS; ++k)
            col[k][i] = row[k];
    }
    /* status and flags as codes with their words: the +terratyre wrapper
     * indexes the words (one shared string per word, not one per element) */
    for (size_t i = 0; i < e.n; ++i)
        col[TT_CONTACT_COLUMN_FLAGS][i] = (double)((unsigned)col[TT_CONTACT_COLUMN_FLAGS][i] & 3u);
    mxArray *codes = mxCreateNumericArray(e.out_nd, e.out_dims, mxDOUBLE_CLASS, mxREAL);
    double *code = mxGetPr(codes);
    for (size_t i = 0; i < e.n; ++i)
        code[i] = status[i] == TT_OK ? 0 : status[i] == TT_IMMOBILISED ? 1 : 2;
    mxFree(status);
    const char *fields[TT_CONTACT_COLUMNS + 3];
    memcpy(fields, columns, sizeof(const char *) * TT_CONTACT_COLUMNS);
    fields[TT_CONTACT_COLUMNS] = "status";
    fields[TT_CONTACT_COLUMNS + 1] = "status_words";
    fields[TT_CONTACT_COLUMNS + 2] = "flag_words";
    mxArray *out = mxCreateStructMatrix(1, 1, TT_CONTACT_COLUMNS + 3, fields);
    for (int k = 0; k < TT_CONTACT_COLUMNS; ++k)
        mxSetFieldByNumber(out, 0, k, arrays[k]);
    mxSetFieldByNumber(out, 0, TT_CONTACT_COLUMNS, codes);
    mxSetFieldByNumber(out, 0, TT_CONTACT_COLUMNS + 1, gw_cellstr(2, (const mwSize[]){1, 3}, 3, status_at,
                                                                  (const tt_status[]){TT_OK, TT_IMMOBILISED,
                                                                                      TT_NOT_CONVERGED}));
    mxSetFieldByNumber(out, 0, TT_CONTACT_COLUMNS + 2, gw_cellstr(2, (const mwSize[]){1, 4}, 4, flags_at,
                                                                  (const double[]){0, 1, 2, 3}));
    mxDestroyArray(zero);
    plhs[0] = out;
}

void gw_contact(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    evaluate("contact", 0, plhs, nrhs, prhs);
}

void gw_sinkage(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    evaluate("sinkage", 1, plhs, nrhs, prhs);
}

/* distribution(terrain, 'sinkage', z, 'slip', i, 'slipAngle', deg, 'points', n, ...)
 * -> struct of the stress columns and the forces (a contact row). */
void gw_distribution(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    static const char *const names[] = {"sinkage", "slip", "slipAngle", "points", "tyre", "model"};
    const mxArray *v[6];
    gw_setup s;
    read_call("distribution", nrhs, prhs, names, 6, v, &s);
    if (!v[0])
        gw_input_error("terratyre.distribution needs 'sinkage' (the hub sinkage [m])");
    const double z0 = gw_scalar(v[0], "sinkage"), slip = v[1] ? gw_scalar(v[1], "slip") : 0.0;
    const double deg = v[2] ? gw_scalar(v[2], "slipAngle") : 0.0, points = v[3] ? gw_scalar(v[3], "points") : 181;
    if (!(points >= 2 && points <= 1e6 && points == floor(points)))
        gw_input_error("terratyre.distribution: points = %g must be a whole number in [2, 1e6]", points);
    if (fabs(deg) > TT_SLIP_ANGLE_MAX_DEG)
        gw_input_error("terratyre.distribution: slipAngle = %g deg is outside [-%g, %g] deg", deg,
                       TT_SLIP_ANGLE_MAX_DEG, TT_SLIP_ANGLE_MAX_DEG);
    const size_t n = (size_t)points;
    tt_stress_sample *samples = mxMalloc(n * sizeof *samples);
    tt_kinematics kin = tt_kinematics_at(z0, slip);
    kin.slip_angle = deg * PI / 180.0;
    tt_contact c;
    tt_error err;
    const tt_status st = tt_contact_distribution_at(&s.soil, &s.tyre, &s.model, &kin, n, samples, &c, &err);
    if (st < 0)
        gw_input_error("terratyre.distribution (sinkage = %g, slip = %g, slipAngle = %g deg): %s", z0, slip, deg,
                       err.message);
    static const char *const fields[] = {"theta_deg", "radius_m", "depth_m", "pressure_Pa", "shear_Pa",
                                         "lug_pressure_Pa", "lug_shear_Pa", "lateral_shear_Pa",
                                         "lug_lateral_shear_Pa", "forces"};
    mxArray *out = mxCreateStructMatrix(1, 1, 10, (const char **)fields);
    for (int k = 0; k < 9; ++k) {
        mxArray *a = mxCreateDoubleMatrix((mwSize)n, 1, mxREAL);
        double *d = mxGetPr(a);
        for (size_t i = 0; i < n; ++i) {
            const tt_stress_sample *q = &samples[i];
            const double row[9] = {q->theta * GW_DEG, q->radius, q->depth, q->pressure, q->shear, q->lug_pressure,
                                   q->lug_shear, q->lateral_shear, q->lug_lateral_shear};
            d[i] = row[k];
        }
        mxSetFieldByNumber(out, 0, k, a);
    }
    mxFree(samples);
    double row[TT_CONTACT_COLUMNS];
    tt_contact_row_values(&c, c.W, slip, kin.slip_angle, z0, 1, c.W, s.tyre.radius, row);
    row[TT_CONTACT_COLUMNS - 2] = deg;
    const char *const *columns = tt_contact_column_names();
    mxArray *forces = mxCreateStructMatrix(1, 1, 0, NULL);
    for (int k = 0; k < TT_CONTACT_COLUMNS; ++k) {
        mxAddField(forces, columns[k]);
        mxSetField(forces, 0, columns[k], k == TT_CONTACT_COLUMN_FLAGS
                                              ? mxCreateString(tt_contact_flags_text((unsigned)row[k]))
                                              : mxCreateDoubleScalar(row[k]));
    }
    mxAddField(forces, "status");
    mxSetField(forces, 0, "status", mxCreateString(gw_status_word(st)));
    mxSetFieldByNumber(out, 0, 9, forces);
    plhs[0] = out;
}

/* gradeability(terrain, 'weight', W, 'slipMax', 0.9, ...) -> the CLI's gradeability columns */
void gw_gradeability(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    static const char *const names[] = {"weight", "slipMax", "tyre", "model"};
    const mxArray *v[4];
    gw_setup s;
    read_call("gradeability", nrhs, prhs, names, 4, v, &s);
    if (!v[0])
        gw_input_error("terratyre.gradeability needs 'weight' (the weight on the wheel [N])");
    const double weight = gw_scalar(v[0], "weight"), slip_max = v[1] ? gw_scalar(v[1], "slipMax") : 0.9;
    tt_gradeability g;
    tt_error err;
    const tt_status st = tt_gradeability_solve(&s.soil, &s.tyre, &s.model, weight, slip_max, &g, &err);
    if (st < 0)
        gw_input_error("terratyre.gradeability (weight = %g N, slipMax = %g): %s", weight, slip_max, err.message);
    static const char *const fields[] = {"weight_N", "status", "slope_deg", "grade_pct", "slip", "normal_load_N",
                                         "DP_N", "z0_m", "level_DP_N", "level_slip", "level_DP_over_W",
                                         "evaluations"};
    const double values[] = {weight, 0, g.slope * GW_DEG, 100.0 * tan(g.slope), g.slip, g.normal_load, g.pull,
                             g.sinkage.z0, g.level_pull, g.level_slip, g.level_pull / weight, g.evaluations};
    mxArray *out = mxCreateStructMatrix(1, 1, 12, (const char **)fields);
    for (int k = 0; k < 12; ++k)
        mxSetFieldByNumber(out, 0, k, k == 1 ? mxCreateString(st == TT_OK ? "ok" : "immobilised")
                                             : mxCreateDoubleScalar(values[k]));
    plhs[0] = out;
}

/* bench(n): seconds of n rigid contacts of LETE sand in a plain C loop,
 * the reference of the array call's overhead. */
void gw_bench(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    const double n = nrhs > 0 ? gw_scalar(prhs[0], "n") : 10000;
    tt_terrain_library lib;
    tt_error err;
    tt_terrain_library_builtin(&lib, &err);
    const tt_terrain soil = tt_terrain_library_find(&lib, "LETE sand")->soil;
    tt_terrain_library_free(&lib);
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_stage(TT_STAGE_RETURN);
    double row[TT_CONTACT_COLUMNS], sum = 0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long i = 0; i < (long)n; ++i) {
        tt_contact_row(&soil, &tyre, &model, 0, 0.02 + 1e-6 * (double)(i % 1000), 0.2, 0.0, row, &err);
        sum += row[4];
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    plhs[0] = mxCreateDoubleScalar((double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    if (nlhs > 1)
        plhs[1] = mxCreateDoubleScalar(sum);
}

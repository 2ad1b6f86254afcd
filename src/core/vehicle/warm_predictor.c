/* The quarter car's predicted warm start (warm_predictor.h): least squares
 * of r* on 1, dz, ds, dz^2, dz ds, ds^2 about the point asked for, so the
 * prediction is the constant term. */
#include "vehicle/warm_predictor.h"

#include <math.h>

#include "numerics/symmetric_matrix.h"

#define TERMS 6

double tt_warm_predict(const tt_qc_recent *recent, double z, double slip)
{
    const int n = recent->count;
    if (n < TT_QC_RECENT / 2 + 2 || n > TT_QC_RECENT) /* too few, or not a ring tt_qc_init made */
        return 0.0;
    /* scales that make the columns O(1): the spread of the held points */
    double sz = 0.0, ss = 0.0;
    for (int i = 0; i < n; ++i) {
        sz = fmax(sz, fabs(recent->z[i] - z));
        ss = fmax(ss, fabs(recent->slip[i] - slip));
    }
    sz = sz > 0.0 ? 1.0 / sz : 0.0;
    ss = ss > 0.0 ? 1.0 / ss : 0.0;
    double a[TERMS * TERMS] = {0}, b[TERMS] = {0}, c[TERMS];
    for (int i = 0; i < n; ++i) {
        const double u = (recent->z[i] - z) * sz, v = (recent->slip[i] - slip) * ss;
        const double row[TERMS] = {1.0, u, v, u * u, u * v, v * v};
        for (int j = 0; j < TERMS; ++j) {
            b[j] += row[j] * recent->r_star[i];
            for (int k = 0; k < TERMS; ++k)
                a[j * TERMS + k] += row[j] * row[k];
        }
    }
    /* a ridge far below the O(1) entries: a column that is all zero (the
     * slip in the vertical mode) leaves its coefficient at 0 */
    for (int j = 0; j < TERMS; ++j)
        a[j * TERMS + j] += 1e-14 * n;
    if (tt_sym_solve(TERMS, a, b, c) != 0 || !isfinite(c[0]))
        return 0.0;
    return c[0];
}

void tt_warm_record(tt_qc_recent *recent, double z, double slip, double r_star)
{
    const int at = recent->next >= 0 && recent->next < TT_QC_RECENT ? recent->next : 0;
    recent->z[at] = z;
    recent->slip[at] = slip;
    recent->r_star[at] = r_star;
    recent->next = (at + 1) % TT_QC_RECENT;
    recent->count = recent->count >= 0 && recent->count < TT_QC_RECENT ? recent->count + 1 : TT_QC_RECENT;
}

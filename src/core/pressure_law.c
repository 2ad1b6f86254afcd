/* The pressure-sinkage laws (MODEL.md section 2). */
#include "pressure_law.h"

#include <math.h>
#include <string.h>

static double bekker(const tt_terrain *soil, double width)
{
    return soil->kc / width + soil->kphi;
}

static double wong_reece(const tt_terrain *soil, double width)
{
    return (soil->k1 + width * soil->k2) / pow(width, soil->n);
}

static double reece(const tt_terrain *soil, double width)
{
    return (soil->c * soil->kc_prime + soil->gamma * width * soil->kphi_prime) / pow(width, soil->n);
}

static double fixed_exponent(const tt_terrain *soil, double slip)
{
    (void)slip;
    return soil->n;
}

/* Ishigami et al. (2007): n = n0 + n1 |i|, the wheel digging in with slip */
static double slip_exponent(const tt_terrain *soil, double slip)
{
    return soil->n + soil->n1 * fabs(slip);
}

static const tt_law_row rows[TT_LAW_COUNT] = {
    [TT_LAW_BEKKER] = {{"kc", "kphi", NULL}, bekker, fixed_exponent},
    [TT_LAW_WONG_REECE] = {{"k1", "k2", NULL}, wong_reece, fixed_exponent},
    [TT_LAW_REECE] = {{"kc_prime", "kphi_prime", NULL}, reece, fixed_exponent},
    [TT_LAW_BEKKER_SLIP] = {{"kc", "kphi", "n1", NULL}, bekker, slip_exponent},
};

const tt_law_row *tt_law_row_of(tt_pressure_law law)
{
    return (unsigned)law < TT_LAW_COUNT ? &rows[law] : NULL;
}

static int row_reads(const tt_law_row *row, const char *key)
{
    for (int i = 0; row->reads[i]; ++i)
        if (strcmp(row->reads[i], key) == 0)
            return 1;
    return 0;
}

int tt_law_claims(tt_pressure_law law, const char *key)
{
    int claimed = 0;
    for (int l = 0; l < TT_LAW_COUNT; ++l)
        claimed |= row_reads(&rows[l], key);
    if (!claimed)
        return -1;
    return (unsigned)law < TT_LAW_COUNT && row_reads(&rows[law], key);
}

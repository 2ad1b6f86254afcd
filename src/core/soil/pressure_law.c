/* The pressure-sinkage laws (MODEL.md section 2). */
#include "soil/pressure_law.h"

#include <math.h>
#include <stddef.h>

#include "base/choice_table.h"

TT_CHOICE_TABLE(tt_choice_law, TT_LAW_LIST, "law", "pressure-sinkage law")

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

/* Ishigami et al. (2007): n = n0 + n1 |i|, the wheel digging in with slip;
 * a locked or skidding wheel digs in at its own rate n2 when it is given
 * (Pavlov & Johnson's smooth-wheel sand needs it: docs/calibration.md) */
static double slip_exponent(const tt_terrain *soil, double slip)
{
    const double growth = slip < 0.0 && !isnan(soil->n2) ? soil->n2 : soil->n1;
    return soil->n + growth * fabs(slip);
}

#define FIELD(name) offsetof(tt_terrain, name)
_Static_assert(offsetof(tt_terrain, law) == 0, "offset 0 ends a row's list");
static const tt_law_row rows[TT_LAW_COUNT] = {
    [TT_LAW_BEKKER] = {{FIELD(kc), FIELD(kphi), 0}, bekker, fixed_exponent},
    [TT_LAW_WONG_REECE] = {{FIELD(k1), FIELD(k2), 0}, wong_reece, fixed_exponent},
    [TT_LAW_REECE] = {{FIELD(kc_prime), FIELD(kphi_prime), 0}, reece, fixed_exponent},
    [TT_LAW_BEKKER_SLIP] = {{FIELD(kc), FIELD(kphi), FIELD(n1), FIELD(n2), FIELD(ny), 0}, bekker, slip_exponent},
};

const tt_law_row *tt_law_row_of(tt_pressure_law law)
{
    return (unsigned)law < TT_LAW_COUNT ? &rows[law] : NULL;
}

static int row_reads(const tt_law_row *row, size_t offset)
{
    for (int i = 0; row->reads[i]; ++i)
        if (row->reads[i] == offset)
            return 1;
    return 0;
}

int tt_law_claims(tt_pressure_law law, size_t offset)
{
    int claimed = 0;
    for (int l = 0; l < TT_LAW_COUNT; ++l)
        claimed |= row_reads(&rows[l], offset);
    if (!claimed)
        return -1;
    return (unsigned)law < TT_LAW_COUNT && row_reads(&rows[law], offset);
}

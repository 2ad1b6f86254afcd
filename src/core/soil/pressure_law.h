/* Internal: one row per pressure-sinkage law: the fields only it reads, its
 * pressure coefficient k (p = k z^n) and its sinkage exponent at a slip.
 * Adding a law is its entry in TT_LAW_LIST (terrain.h, with any new field),
 * its fields in terrain.c's table, and its row here. */
#ifndef TT_CORE_PRESSURE_LAW_H
#define TT_CORE_PRESSURE_LAW_H

#include "terratyre/terrain.h"

/* The names of the laws (pressure_law.c). */
extern const tt_choice_info tt_choice_law;

typedef struct tt_law_row {
    size_t reads[6]; /* offsets in tt_terrain of the law's own fields, 0-terminated */
    double (*coefficient)(const tt_terrain *soil, double width); /* k [N/m^(n+2)] */
    double (*exponent)(const tt_terrain *soil, double slip);     /* n [-] */
} tt_law_row;

/* The row of law, NULL for an unknown law. */
const tt_law_row *tt_law_row_of(tt_pressure_law law);

/* 1 if the field at offset is one law's own and law reads it, 0 if it is
 * another law's own, -1 if no law claims it (every law reads it). */
int tt_law_claims(tt_pressure_law law, size_t offset);

#endif

/* Internal: Hegedus' side-wall bulldozing under a slip angle (side_wall.c). */
#ifndef TT_CORE_SIDE_WALL_H
#define TT_CORE_SIDE_WALL_H

#include "contact/nodes.h"
#include "terratyre/terrain.h"

/* Hegedus' coefficients of the side wall into s (side_wall.c); refuses a
 * terrain without a unit weight. */
tt_status tt_side_wall_setup(tt_shape *s, const tt_terrain *soil, tt_error *err);

/* The side wall's bulldozing force per radian at the nodes (side_wall.c). */
void tt_side_wall_nodes(const tt_shape *s, int n, tt_nodes *q);

#endif

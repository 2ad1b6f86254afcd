/* Internal: the contact cut where its integrand has kinks known in
 * advance (BDC, theta_m, shear reversals, the zeros of the unloading lines,
 * a rut's reload depth), each piece graded or linear in u. */
#ifndef TT_CORE_CONTACT_SEGMENTS_H
#define TT_CORE_CONTACT_SEGMENTS_H

#include "contact/shape.h"

/* A segment of the contact, parametrised by u in [0, 1]: linearly, or
 * graded as u^beta toward an end where the pressure vanishes like a
 * power (its integrand is then smooth in u).  Cuts inside a segment are
 * made in u, so a piece next to such an end keeps the grading. */
typedef enum map_kind { MAP_LINEAR, MAP_GRADED_LO, MAP_GRADED_HI } map_kind;

typedef struct segment {
    double a, b;
    map_kind kind;
} segment;

/* The segments between BDC and theta_m; returns their count (<= 2). */
int tt_contact_segments(const tt_shape *s, segment *seg);

/* Angles of the kinks inside the contact [rad], up to 8; returns how many. */
int tt_contact_kinks(const tt_shape *s, double *kinks);

#endif

/* Internal: the slip a slip-dependent sinkage exponent reads
 * (slip_sinkage, docs/steering.md); slip.c also holds the public slip
 * conventions of terratyre/contact.h (speed ratio, skid). */
#ifndef TT_CORE_SLIP_H
#define TT_CORE_SLIP_H

#include "terratyre/contact.h"
#include "terratyre/model.h"

/* The longitudinal slip; with slip_sinkage = total under a slip angle the
 * slip of the hub's whole velocity against the rim, (r omega - |v|) /
 * max(r omega, |v|) with |v| / (r omega) = hypot(kappa, v_y / (r omega)):
 * sliding sideways then reads as skid.  Inputs unchecked (the contact
 * checks them before it uses the answer). */
double tt_exponent_slip(const tt_model *model, const tt_kinematics *kin);

/* The lateral slip |v_y| / max(r omega, |v|) in [0, 1] under a slip angle
 * (0 straight ahead; |sin beta| on a locked wheel): the bekker-slip law's
 * exponent grows by ny times it. */
double tt_lateral_slip_ratio(const tt_kinematics *kin);

#endif

/* terratyre: off-road tyre on soft terrain.  Umbrella header. */
#ifndef TERRATYRE_H
#define TERRATYRE_H

#include "terratyre/contact.h"
#include "terratyre/contact_row.h"
#include "terratyre/fit.h"
#include "terratyre/fitted.h"
#include "terratyre/gradeability.h"
#include "terratyre/map_cell.h"
#include "terratyre/model.h"
#include "terratyre/multipass.h"
#include "terratyre/param.h"
#include "terratyre/quarter_car.h"
#include "terratyre/single_track.h"
#include "terratyre/sinkage.h"
#include "terratyre/status.h"
#include "terratyre/terrain.h"
#include "terratyre/tyre.h"
#include "terratyre/version.h"

#endif

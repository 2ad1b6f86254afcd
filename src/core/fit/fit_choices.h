/* Internal: the tables of the fit's choice lists (terratyre/fit.h has the
 * lists; fit_rows.c the tables). */
#ifndef TT_CORE_FIT_CHOICES_H
#define TT_CORE_FIT_CHOICES_H

#include "terratyre/fit.h"

extern const tt_choice_info tt_choice_fit_kind, tt_choice_fit_loss, tt_choice_fit_target;

#endif

/* Internal: the values of a config table by their descriptions, and the
 * [tyre] and [model] sections that scenarios and fitted records share. */
#ifndef TT_IO_SETUP_SECTIONS_H
#define TT_IO_SETUP_SECTIONS_H

#include <stddef.h>

#include "terratyre/choice.h"
#include "terratyre/config_file.h"
#include "terratyre/model.h"
#include "terratyre/param.h"

/* Every numeric key of table that params describes, checked and set in
 * object (values in their shown units, stored in SI). */
tt_status tt_config_apply_params(const tt_config *config, tt_config_table *table, const tt_param_info *params,
                                 size_t count, void *object, tt_error *err);

/* A string key naming a value of the choice; *out untouched when absent. */
tt_status tt_config_take_choice(const tt_config *config, tt_config_table *table, tt_choice_id id, int *out,
                                tt_error *err);

/* A true/false key; *out untouched when absent. */
tt_status tt_config_take_bool(const tt_config *config, tt_config_table *table, const char *key, int *out,
                              tt_error *err);

/* A [model] section over *model: stage (which restarts from that stage and
 * writes its name into stage), the switches, the numeric settings; the
 * wheel_torque choice of scenarios when wheel_torque is not NULL (left
 * unread otherwise, so that tt_config_check_used refuses it). */
tt_status tt_read_model_section(const tt_config *config, tt_config_table *table, tt_model *model, char *stage,
                                size_t stage_size, int *wheel_torque, tt_error *err);
#endif

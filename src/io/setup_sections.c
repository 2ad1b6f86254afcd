/* The values of a config table by their descriptions, and the [model]
 * section that scenarios and fitted records share. */
#include "setup_sections.h"

#include <stdio.h>
#include <string.h>

/* every numeric key of table that a description names */
tt_status tt_config_apply_params(const tt_config *config, tt_config_table *table,
                              const tt_param_info *params, size_t count, void *object,
                              tt_error *err)
{
    for (size_t i = 0; i < count; ++i) {
        tt_config_entry *e = tt_config_take(table, params[i].key);
        if (!e)
            continue;
        if (e->type != TT_VALUE_NUMBER) {
            tt_config_error_at(err, config, e->line, e->column, "%s must be a number (%s)",
                               params[i].key, params[i].unit);
            return TT_ERR_INVALID;
        }
        const double si = tt_param_from_shown(&params[i], e->number);
        tt_error why;
        if (tt_param_check(&params[i], si, &why) != TT_OK) {
            tt_config_error_at(err, config, e->line, e->column, "%s", why.message);
            return TT_ERR_INVALID;
        }
        tt_param_set(&params[i], object, si);
    }
    return TT_OK;
}

/* a string key that must name a value of the choice; *out untouched when absent */
tt_status tt_config_take_choice(const tt_config *config, tt_config_table *table, tt_choice_id id,
                             int *out, tt_error *err)
{
    const tt_choice_info *c = tt_choice(id);
    tt_config_entry *e = tt_config_take(table, c->key);
    if (!e)
        return TT_OK;
    const int value = e->type == TT_VALUE_STRING ? tt_choice_lookup(c, e->text) : -1;
    if (value >= 0) {
        *out = value;
        return TT_OK;
    }
    char names[256];
    tt_choice_names(c, "\", \"", names, sizeof names);
    tt_config_error_at(err, config, e->line, e->column, "%s must be one of \"%s\"", c->key, names);
    return TT_ERR_INVALID;
}

tt_status tt_config_take_bool(const tt_config *config, tt_config_table *table, const char *key,
                           int *out, tt_error *err)
{
    tt_config_entry *e = tt_config_take(table, key);
    if (!e)
        return TT_OK;
    if (e->type != TT_VALUE_BOOL) {
        tt_config_error_at(err, config, e->line, e->column, "%s must be true or false", key);
        return TT_ERR_INVALID;
    }
    *out = (int)e->number;
    return TT_OK;
}

tt_status tt_read_model_section(const tt_config *config, tt_config_table *t, tt_model *model, char *stage_name,
                                size_t stage_size, int *wheel_torque, tt_error *err)
{
    int stage = -1;
    tt_status st = tt_config_take_choice(config, t, TT_CHOICE_STAGE, &stage, err);
    if (st != TT_OK)
        return st;
    if (stage >= 0) {
        *model = tt_model_stage((tt_stage)stage);
        snprintf(stage_name, stage_size, "%s", tt_stage_name((tt_stage)stage));
    }
    const int exit_given = tt_config_take(t, "exit") != NULL;
    const int theta_m_given = tt_config_take(t, "theta_m") != NULL;
    size_t n;
    const tt_model_switch *sw = tt_model_switches(&n);
    for (size_t i = 0; i < n && st == TT_OK; ++i) {
        int v;
        memcpy(&v, (char *)model + sw[i].offset, sizeof v); /* the enums are ints */
        if ((st = tt_config_take_choice(config, t, sw[i].id, &v, err)) == TT_OK)
            memcpy((char *)model + sw[i].offset, &v, sizeof v);
    }
    if (st == TT_OK && wheel_torque)
        st = tt_config_take_choice(config, t, TT_CHOICE_WHEEL_TORQUE, wheel_torque, err);
    if (st == TT_OK)
        st = tt_config_take_bool(config, t, "tread", &model->tread, err);
    if (st == TT_OK)
        st = tt_config_take_bool(config, t, "pneumatic", &model->pneumatic, err);
    if (st != TT_OK)
        return st;
    size_t count;
    const tt_param_info *p = tt_model_params(&count);
    st = tt_config_apply_params(config, t, p, count, model, err);
    if (st == TT_OK)
        tt_model_settle_implied(model, exit_given, theta_m_given);
    return st;
}

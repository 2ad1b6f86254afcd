#include "terratyre/param.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/error.h"

static double shown_scale(const tt_param_info *info)
{
    return info->shown_scale != 0.0 ? info->shown_scale : 1.0;
}

double tt_param_to_shown(const tt_param_info *info, double si)
{
    return si * shown_scale(info);
}

double tt_param_from_shown(const tt_param_info *info, double shown_value)
{
    return shown_value / shown_scale(info);
}

static const char *shown_unit(const tt_param_info *info)
{
    return info->shown_unit ? info->shown_unit : info->unit;
}

void tt_param_range_str(const tt_param_info *info, char *buf, size_t size)
{
    const double lo = tt_param_to_shown(info, info->lo);
    const double hi = tt_param_to_shown(info, info->hi);
    const char *unit = shown_unit(info);
    const char *space = strcmp(unit, "-") == 0 ? "" : " ";
    if (strcmp(unit, "-") == 0)
        unit = "";
    if (isinf(info->hi))
        snprintf(buf, size, "%s %.6g%s%s", (info->flags & TT_PARAM_LO_OPEN) ? ">" : ">=", lo,
                 space, unit);
    else
        snprintf(buf, size, "%c%.6g, %.6g%c%s%s", (info->flags & TT_PARAM_LO_OPEN) ? '(' : '[',
                 lo, hi, (info->flags & TT_PARAM_HI_OPEN) ? ')' : ']', space, unit);
}

tt_status tt_param_check(const tt_param_info *info, double value, tt_error *err)
{
    const int below = (info->flags & TT_PARAM_LO_OPEN) ? !(value > info->lo) : !(value >= info->lo);
    const int above = (info->flags & TT_PARAM_HI_OPEN) ? !(value < info->hi) : !(value <= info->hi);
    const int fraction = (info->flags & TT_PARAM_INTEGER) && value != floor(value);
    if (isfinite(value) && !below && !above && !fraction)
        return TT_OK;
    if ((info->flags & TT_PARAM_OPTIONAL) && isnan(value))
        return TT_OK;
    /* the message is formatted only on failure: checks sit on the hot path */
    const char *unit = shown_unit(info);
    char range[96];
    tt_param_range_str(info, range, sizeof range);
    if (!isfinite(value))
        tt_error_set(err, "%s = %g is not a finite number; allowed: %s", info->key, value, range);
    else if (fraction)
        tt_error_set(err, "%s = %.9g must be a whole number in %s", info->key,
                     tt_param_to_shown(info, value), range);
    else
        tt_error_set(err, "%s = %.9g%s%s is outside the allowed range %s", info->key,
                     tt_param_to_shown(info, value), strcmp(unit, "-") == 0 ? "" : " ",
                     strcmp(unit, "-") == 0 ? "" : unit, range);
    return TT_ERR_INVALID;
}

tt_status tt_param_check_all(const tt_param_info *table, size_t count, const void *object,
                             tt_error *err)
{
    for (size_t i = 0; i < count; ++i) {
        const tt_status s = tt_param_check(&table[i], tt_param_get(&table[i], object), err);
        if (s != TT_OK)
            return s;
    }
    return TT_OK;
}

double tt_param_get(const tt_param_info *info, const void *object)
{
    const char *base = (const char *)object + info->offset;
    if (info->flags & TT_PARAM_INTEGER) {
        int v;
        memcpy(&v, base, sizeof v);
        return (double)v;
    }
    double v;
    memcpy(&v, base, sizeof v);
    return v;
}

void tt_param_set(const tt_param_info *info, void *object, double value)
{
    char *base = (char *)object + info->offset;
    if (info->flags & TT_PARAM_INTEGER) {
        const int v = (int)value;
        memcpy(base, &v, sizeof v);
    } else {
        memcpy(base, &value, sizeof value);
    }
}

const tt_param_info *tt_param_find(const tt_param_info *table, size_t count, const char *key)
{
    for (size_t i = 0; i < count; ++i)
        if (strcmp(table[i].key, key) == 0)
            return &table[i];
    return NULL;
}

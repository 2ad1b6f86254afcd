/* Looking up and naming the values of one choice list (the lists' tables
 * are defined by the layers that own them: base/choice_table.h). */
#include "terratyre/choice.h"

#include <stdio.h>
#include <string.h>

int tt_choice_lookup(const tt_choice_info *choice, const char *name)
{
    for (int i = 0; i < choice->count; ++i)
        if (strcmp(choice->names[i], name) == 0)
            return i;
    return -1;
}

const char *tt_choice_name(const tt_choice_info *choice, int value)
{
    return value >= 0 && value < choice->count ? choice->names[value] : "unknown";
}

size_t tt_choice_names(const tt_choice_info *choice, const char *sep, char *buf, size_t size)
{
    size_t need = 0;
    if (size)
        buf[0] = '\0';
    for (int i = 0; i < choice->count; ++i) {
        const int n = snprintf(buf ? buf + (need < size ? need : size) : NULL,
                               need < size ? size - need : 0, "%s%s", i ? sep : "", choice->names[i]);
        need += n > 0 ? (size_t)n : 0;
    }
    return need;
}

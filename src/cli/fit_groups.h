/* The conditions of a fit's rows as group numbers (fit_groups.c). */
#ifndef TT_CLI_FIT_GROUPS_H
#define TT_CLI_FIT_GROUPS_H

#include <stddef.h>

typedef struct fit_groups {
    char **keys;       /* the condition of each group number */
    int count, capacity;
    int *slots;        /* open addressing over keys: group + 1, 0 empty */
    size_t slot_count; /* a power of two, over twice count */
} fit_groups;

/* The group number of a condition key, new keys appended in order; -1
 * when out of memory.  Linear in the rows: a hash table over the keys. */
int fit_groups_find(fit_groups *g, const char *key);

void fit_groups_free(fit_groups *g);

#endif

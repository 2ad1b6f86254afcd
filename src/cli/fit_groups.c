/* The conditions of a fit's rows, numbered in order of appearance: a hash
 * table over their keys (fit_groups.h). */
#include "fit_groups.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint64_t key_hash(const char *key)
{
    uint64_t h = 14695981039346656037u; /* FNV-1a, 64 bits */
    for (const unsigned char *p = (const unsigned char *)key; *p; ++p)
        h = (h ^ *p) * 1099511628211u;
    return h;
}

/* The slot of key in the table: its group's, or the empty one it goes in. */
static size_t group_slot(const fit_groups *d, const char *key)
{
    size_t i = (size_t)(key_hash(key) & (d->slot_count - 1));
    while (d->slots[i] && strcmp(d->keys[d->slots[i] - 1], key) != 0)
        i = (i + 1) & (d->slot_count - 1);
    return i;
}

/* Keeps the table under half full; -1 out of memory. */
static int grow_slots(fit_groups *d)
{
    if (d->slot_count > 2 * (size_t)d->count + 2)
        return 0;
    const size_t count = d->slot_count ? 2 * d->slot_count : 256;
    int *slots = calloc(count, sizeof *slots);
    if (!slots)
        return -1;
    free(d->slots);
    d->slots = slots;
    d->slot_count = count;
    for (int g = 0; g < d->count; ++g)
        d->slots[group_slot(d, d->keys[g])] = g + 1;
    return 0;
}

/* The group number of a condition key, new keys appended; -1 out of memory.
 * A hash table: a file of a million conditions reads in linear time. */
int fit_groups_find(fit_groups *d, const char *key)
{
    if (grow_slots(d) != 0)
        return -1;
    const size_t slot = group_slot(d, key);
    if (d->slots[slot])
        return d->slots[slot] - 1;
    if (d->count == d->capacity) {
        const int cap = d->capacity ? 2 * d->capacity : 64;
        char **k = realloc(d->keys, sizeof(char *) * (size_t)cap);
        if (!k)
            return -1;
        d->keys = k;
        d->capacity = cap;
    }
    d->keys[d->count] = strdup(key);
    if (!d->keys[d->count])
        return -1;
    d->slots[slot] = d->count + 1;
    return d->count++;
}

void fit_groups_free(fit_groups *d)
{
    for (int g = 0; g < d->count; ++g)
        free(d->keys[g]);
    free(d->keys);
    free(d->slots);
    *d = (fit_groups){0};
}

/* Internal: the seeded random numbers of the fits (extra starts,
 * bootstrap, sampled bands).  The state is the caller's, so results depend
 * on the seed only, never on threads or call order elsewhere. */
#ifndef TT_CORE_RANDOM_STREAM_H
#define TT_CORE_RANDOM_STREAM_H

#include <math.h>
#include <stdint.h>

/* Uniform in [0, 1): splitmix64 (Steele, Lea & Flood 2014). */
static inline double tt_random_uniform(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * 0x1.0p-53;
}

/* Standard normal (Box-Muller). */
static inline double tt_random_normal(uint64_t *state)
{
    const double u = 1.0 - tt_random_uniform(state), v = tt_random_uniform(state);
    return sqrt(-2.0 * log(u)) * cos(2.0 * M_PI * v);
}

#endif

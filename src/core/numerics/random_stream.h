/* Internal: the seeded random numbers of the fits (extra starts,
 * bootstrap, sampled bands) and of the maps' sampled soils.  The state is the caller's, so results depend
 * on the seed only, never on threads or call order elsewhere. */
#ifndef TT_CORE_RANDOM_STREAM_H
#define TT_CORE_RANDOM_STREAM_H

#include <math.h>
#include "base/constants.h"
#include <stdint.h>

#define TT_RANDOM_GAMMA 0x9E3779B97F4A7C15ull

/* splitmix64's output function (Steele, Lea & Flood 2014). */
static inline uint64_t tt_random_mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform in [0, 1): splitmix64. */
static inline double tt_random_uniform(uint64_t *state)
{
    return (double)(tt_random_mix(*state += TT_RANDOM_GAMMA) >> 11) * 0x1.0p-53;
}

/* The starting state of the stream numbered (a, b) of a seed: streams of
 * different numbers are independent, so a map's cell draws the same
 * samples whoever evaluates it. */
static inline uint64_t tt_random_stream(uint64_t seed, uint64_t a, uint64_t b)
{
    const uint64_t s = tt_random_mix(seed + TT_RANDOM_GAMMA);
    return tt_random_mix(tt_random_mix(s ^ (a + TT_RANDOM_GAMMA)) ^ (b + TT_RANDOM_GAMMA));
}

/* Standard normal (Box-Muller). */
static inline double tt_random_normal(uint64_t *state)
{
    const double u = 1.0 - tt_random_uniform(state), v = tt_random_uniform(state);
    return sqrt(-2.0 * log(u)) * cos(2.0 * TT_PI * v);
}

#endif

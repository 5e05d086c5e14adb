/* The C tests' deterministic random numbers: each test file keeps its own
 * 64-bit state (and seed), so its sequence does not depend on the others.
 * splitmix64 for most; xorshift64* where a test was written with it (the
 * analysis tests), kept so that they see the samples they always saw. */
#ifndef FURUTA_TESTS_RNG_H
#define FURUTA_TESTS_RNG_H

#include <stdint.h>

static inline uint64_t rng_splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static inline uint64_t rng_xorshift64star(uint64_t *state)
{
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    return *state * 2685821657736338717ULL;
}

/* [0, 1) from the top 53 bits */
static inline double rng_unit(uint64_t bits)
{
    return (double)(bits >> 11) * 0x1.0p-53;
}

#endif

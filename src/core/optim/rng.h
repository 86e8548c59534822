/* Seeded pseudo-random numbers for the optimisers: xoshiro256** seeded
 * through splitmix64. Plain value state, no globals: one generator per
 * run, drawn from one thread only, so a seed fixes the whole sequence. */
#ifndef SJ_RNG_H
#define SJ_RNG_H

#include <stdint.h>

typedef struct SjRng {
    uint64_t s[4];
} SjRng;

/* Expands `seed` (any value, 0 included) into a full state. */
void sj_rng_seed(SjRng *r, uint64_t seed);

/* Next 64 random bits (xoshiro256**). */
uint64_t sj_rng_next(SjRng *r);

/* Uniform in [0, 1), 53 random bits. */
double sj_rng_uniform(SjRng *r);

/* Standard normal deviate (Box-Muller; two uniforms per call, no cache,
 * so the stream position depends only on the number of calls). */
double sj_rng_normal(SjRng *r);

/* splitmix64 step: mixes *state and advances it; also a good hash for
 * deriving independent seeds. */
uint64_t sj_splitmix64(uint64_t *state);

#endif

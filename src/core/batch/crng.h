/* Counter-based random numbers for batches: Philox4x32-10 (Salmon et al.,
 * "Parallel random numbers: as easy as 1, 2, 3", SC 2011). A draw is a
 * pure function of (seed, index, dim, k): sample `index` of a batch reads
 * its numbers without any shared state, so a batch gives the same numbers
 * whatever the thread count, shard layout or order of completion.
 *
 * The 128-bit counter is (index low, index high, dim, k) and the 64-bit
 * key is the seed; each call gives 128 bits, of which the uniforms use
 * the first 53. dim separates the inputs of one sample (one per varied
 * field), k separates several draws for the same input. */
#ifndef SJ_CRNG_H
#define SJ_CRNG_H

#include <stdint.h>

/* The raw block function: out = Philox4x32-10(ctr, key). */
void sj_philox4x32(const uint32_t ctr[4], const uint32_t key[2], uint32_t out[4]);

/* 64 random bits for (seed, index, dim, k). */
uint64_t sj_crng_bits(uint64_t seed, uint64_t index, uint32_t dim, uint32_t k);

/* Uniform in the open interval (0, 1): (53 bits + 1/2) / 2^53. */
double sj_crng_uniform(uint64_t seed, uint64_t index, uint32_t dim, uint32_t k);

#endif

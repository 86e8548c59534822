/* Designs of experiments: where sample i of n puts each of its inputs, as
 * a uniform u in (0, 1) per input dimension (the distributions of dist.h
 * turn it into a value). Every function here is pure in (seed, n, i, dim),
 * so any sample can be computed alone, on any thread or machine.
 *
 *   random  independent uniforms from the counter-based generator (crng.h);
 *   lhs     Latin hypercube: in each dimension the n samples fall one in
 *           each of the n equal strata, the stratum of sample i given by a
 *           keyed pseudo-random permutation of 0..n-1 (a Feistel network
 *           with cycle walking, so no permutation is stored), the place in
 *           the stratum uniform;
 *   sobol   Sobol' points (Joe and Kuo's direction numbers, 32-bit, up to
 *           SJ_SOBOL_MAX_DIM dimensions) with a random digital shift keyed
 *           by the seed, taken at the centre of their 2^-32 cell so that no
 *           u is 0 or 1; the first 2^m points of each dimension lie one in
 *           each interval of width 2^-m. */
#ifndef SJ_DESIGN_H
#define SJ_DESIGN_H

#include <stdint.h>

#define SJ_SOBOL_MAX_DIM 32

typedef enum SjDesign {
    SJ_DESIGN_RANDOM,
    SJ_DESIGN_LHS,
    SJ_DESIGN_SOBOL,
    SJ_DESIGN_NKINDS
} SjDesign;

/* "random", "lhs", "sobol"; -1 when unknown. */
int sj_design_parse(const char *name);
const char *sj_design_name(SjDesign d);

/* u in (0, 1) of sample i (0 <= i < n) in dimension dim. Sobol' needs
 * dim < SJ_SOBOL_MAX_DIM and i < 2^32 (callers check). */
double sj_design_u(SjDesign d, uint64_t seed, uint64_t n, uint64_t i, uint32_t dim);

/* The unshifted Sobol' point as a 32-bit fraction (i in Gray-code order:
 * point 0 is 0, point 1 is 1/2 in every dimension). */
uint32_t sj_sobol_bits(uint64_t i, uint32_t dim);

/* A bijection of [0, n) keyed by key (n >= 1). */
uint64_t sj_permute(uint64_t i, uint64_t n, uint64_t key);

#endif

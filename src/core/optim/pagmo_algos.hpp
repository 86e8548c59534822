/* The pagmo algorithms skipjet offers, by name, with the settings it runs
 * them with (private to pagmo_method.cpp and pagmo_algos.cpp). */
#ifndef SJ_PAGMO_ALGOS_HPP
#define SJ_PAGMO_ALGOS_HPP

#include <pagmo/algorithm.hpp>
#include <pagmo/bfe.hpp>

struct SjPagmoAlgo {
    const char *name;
    bool batch;       /* takes a batch evaluator (pagmo's set_bfe) */
    bool multi;       /* multi-objective */
    bool one_per_gen; /* a generation evaluates one point (sea, ihs), not a population */
    unsigned min_pop; /* smallest population it accepts */
    unsigned pop_step;/* the population must be a multiple of this (nsga2: 4) */
    /* default population for dim parameters */
    unsigned (*default_pop)(unsigned dim);
    /* the algorithm, running gen generations per evolve call with its
     * memory kept between calls; bfe (may be null) for the batch ones */
    pagmo::algorithm (*make)(unsigned gen, unsigned pop, unsigned seed, const pagmo::bfe *bfe);
};

/* NULL when unknown; name is lower-case. */
const SjPagmoAlgo *sj_pagmo_algo_find(const char *name);

/* All of them, terminated by a null name. */
extern const SjPagmoAlgo sj_pagmo_algos[];

#endif

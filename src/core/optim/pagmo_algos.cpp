/* The pagmo algorithms by name. Each is run with pagmo's published
 * defaults except:
 *   - memory on, so that calling evolve for a few generations at a time
 *     (between migrations, penalty raises and progress reports) continues
 *     the same search instead of starting it again;
 *   - stopping tolerances ftol = xtol = 1e-9 (pagmo works in the unit
 *     cube of the box here, and the composite value of a 6000 km flight is
 *     about 0.16, so this is a few centimetres of range): a converged
 *     island is restarted by the driver;
 *   - CMA-ES and xNES start with a step of a tenth of the box (pagmo: 0.5
 *     and 1), as the populations start around the start point;
 *   - GACO's kernel size is the population when that is below 63.
 * Default populations: CMA-ES and xNES 4 + 3 ln n (Hansen's lambda, at
 * least 8), the rest 20 (NSGA-II 24, a multiple of 4). */
#include "pagmo_algos.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>

namespace {

const double TOL = 1e-9;
const double SIGMA0 = 0.1; /* initial step of CMA-ES and xNES, of the box */

unsigned pop_es(unsigned dim)
{
    unsigned lambda = 4u + (unsigned)std::floor(3.0 * std::log((double)dim));
    return std::max(lambda, 8u);
}
unsigned pop_20(unsigned) { return 20u; }
unsigned pop_24(unsigned) { return 24u; }

template <typename A> pagmo::algorithm with_bfe(A a, const pagmo::bfe *b)
{
    if (b) a.set_bfe(*b);
    return pagmo::algorithm(std::move(a));
}

pagmo::algorithm mk_cmaes(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::cmaes(g, -1, -1, -1, -1, SIGMA0, TOL, TOL, true, false, s));
}
pagmo::algorithm mk_xnes(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::xnes(g, -1, -1, -1, SIGMA0, TOL, TOL, true, false, s));
}
pagmo::algorithm mk_sade(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::sade(g, 2u, 1u, TOL, TOL, true, s));
}
pagmo::algorithm mk_de1220(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(
        pagmo::de1220(g, pagmo::de1220_statics<void>::allowed_variants, 1u, TOL, TOL, true, s));
}
pagmo::algorithm mk_de(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::de(g, 0.8, 0.9, 2u, TOL, TOL, s));
}
pagmo::algorithm mk_pso(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::pso(g, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, s));
}
pagmo::algorithm mk_pso_gen(unsigned g, unsigned, unsigned s, const pagmo::bfe *b)
{
    return with_bfe(pagmo::pso_gen(g, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, s), b);
}
pagmo::algorithm mk_gaco(unsigned g, unsigned pop, unsigned s, const pagmo::bfe *b)
{
    unsigned ker = std::min(63u, pop);
    return with_bfe(pagmo::gaco(g, ker, 1.0, 0., 0.01, 1u, 7u, 100000u, 100000u, 0., true, s), b);
}
pagmo::algorithm mk_sga(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::sga(g, .90, 1., 0.02, 1., 2u, "exponential", "polynomial",
                                       "tournament", s));
}
pagmo::algorithm mk_sea(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::sea(g, s));
}
pagmo::algorithm mk_bee(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::bee_colony(g, 20u, s));
}
pagmo::algorithm mk_gwo(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::gwo(g, s));
}
pagmo::algorithm mk_ihs(unsigned g, unsigned, unsigned s, const pagmo::bfe *)
{
    return pagmo::algorithm(pagmo::ihs(g, 0.85, 0.35, 0.99, 1e-5, 1., s));
}
pagmo::algorithm mk_nsga2(unsigned g, unsigned, unsigned s, const pagmo::bfe *b)
{
    return with_bfe(pagmo::nsga2(g, 0.95, 10., 0.01, 50., s), b);
}
pagmo::algorithm mk_moead(unsigned g, unsigned pop, unsigned s, const pagmo::bfe *)
{
    unsigned neigh = std::min(20u, pop > 1 ? pop - 1 : 1u);
    return pagmo::algorithm(pagmo::moead(g, "low discrepancy", "tchebycheff", neigh, 1.0, 0.5, 20., 0.9, 2u,
                                         true, s));
}
pagmo::algorithm mk_nspso(unsigned g, unsigned, unsigned s, const pagmo::bfe *b)
{
    return with_bfe(pagmo::nspso(g, 0.6, 2.0, 2.0, 1.0, 0.5, 60u, "crowding distance", true, s),
                    b);
}

} // namespace

/* name, batch, multi, one_per_gen, min_pop, pop_step, default_pop, make */
const SjPagmoAlgo sj_pagmo_algos[] = {
    {"cmaes", false, false, false, 5, 1, pop_es, mk_cmaes},
    {"xnes", false, false, false, 5, 1, pop_es, mk_xnes},
    {"sade", false, false, false, 7, 1, pop_20, mk_sade},
    {"de1220", false, false, false, 7, 1, pop_20, mk_de1220},
    {"de", false, false, false, 5, 1, pop_20, mk_de},
    {"pso", false, false, false, 2, 1, pop_20, mk_pso},
    {"pso_gen", true, false, false, 2, 1, pop_20, mk_pso_gen},
    {"gaco", true, false, false, 2, 1, pop_20, mk_gaco},
    {"sga", false, false, false, 2, 1, pop_20, mk_sga},
    {"sea", false, false, true, 1, 1, pop_20, mk_sea},
    {"bee_colony", false, false, false, 2, 1, pop_20, mk_bee},
    {"gwo", false, false, false, 3, 1, pop_20, mk_gwo},
    {"ihs", false, false, true, 1, 1, pop_20, mk_ihs},
    {"nsga2", true, true, false, 8, 4, pop_24, mk_nsga2},
    {"moead", false, true, false, 2, 1, pop_24, mk_moead},
    {"nspso", true, true, false, 2, 1, pop_24, mk_nspso},
    {nullptr, false, false, false, 0, 0, nullptr, nullptr},
};

const SjPagmoAlgo *sj_pagmo_algo_find(const char *name)
{
    for (const SjPagmoAlgo *a = sj_pagmo_algos; a->name; a++)
        if (std::strcmp(a->name, name) == 0) return a;
    return nullptr;
}

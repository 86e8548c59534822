/* "pagmo:NAME": pagmo2's population-based algorithms driven by skipjet's
 * run bookkeeping (optim_internal.h), so that penalties, budgets, the
 * progress callback, cancel and the result are the same as for the other
 * methods.
 *
 * pagmo sees the unit cube over the parameters whose bounds differ
 * (x = lower + u (upper - lower); points it proposes outside the cube are
 * clamped before they are flown) and a fitness that is the composite
 * functional with the current penalty coefficients.
 *
 * The run is a sequence of epochs. In an epoch every island (population)
 * evolves `migrate_every` generations; the evaluations each makes are
 * logged, and after the epoch the owning thread records them (island by
 * island, each in the order it made them) into the run: best point,
 * history, progress calls and stop tests see one fixed order, whatever the
 * number of threads. Islands evolve in parallel on the optimiser's thread
 * pool; a single island of an algorithm that takes a batch evaluator
 * (pagmo's bfe: pso_gen, gaco, nsga2, nspso) evaluates each generation's
 * population as one batch on the pool instead, the results again taken in
 * index order. Every island has its own seed drawn from the run's seed.
 *
 * Every island starts from the start point and Gaussian points around it
 * (a tenth of the box in each parameter), since the schedules near a
 * sensible start fly far better than random ones.
 *
 * Between epochs:
 *   - an island that made no evaluation (pagmo's algorithm met its
 *     tolerances) is restarted: a new random population around its best
 *     individual and a fresh algorithm, from the next seed of the island;
 *   - migration (islands > 1), synchronous on a ring: the best individual
 *     of island i - 1 replaces the worst of island i when it is better;
 *   - penalty coefficients are raised while the best point violates a
 *     constraint, and every population is rescored from the objective and
 *     constraint values cached for its members (no new evaluation; an
 *     algorithm's private memory, such as PSO's particle bests, keeps the
 *     old scores).
 * The evaluation budget is split between the islands at the start of each
 * epoch; an evaluation past an island's share, or after a cancel or the
 * time limit, is not made and scores as a failure (1e30). */
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "pagmo_algos.hpp"

extern "C" {
#include "pagmo_method.h"
#include "pool.h"
#include "rng.h"
#include "sj_clock.h"
}

namespace {

const double FAIL = 1e30;
const unsigned DEFAULT_MIGRATE_EVERY = 10;
const double INIT_SPREAD = 0.1; /* like the adaptive method's first steps */

struct Cached {
    std::vector<double> obj;
    std::vector<double> c;
    bool ok;
};

/* one evaluation made during an epoch */
struct Eval {
    std::vector<double> x; /* the full parameter vector flown */
    std::vector<double> c;
    std::vector<double> obj; /* nobj values */
    int rc = 0;
};

/* a point of a multi-objective run's front */
struct FrontPoint {
    std::vector<double> x, f, c;
};

struct Run;

struct Island {
    Run *run = nullptr;
    int index = 0;
    int thread = 0;   /* pool thread evolving it this epoch */
    long quota = 0;   /* evaluations it may make this epoch */
    long used = 0;
    bool cut = false; /* an evaluation was refused */
    std::vector<Eval> log;
    std::map<std::vector<double>, Cached> cache; /* by decision vector u */
    std::unique_ptr<pagmo::algorithm> algo;
    std::unique_ptr<pagmo::population> pop;
    uint64_t seed_state = 0;
    std::exception_ptr error;
};

struct Run {
    SjOptRun *r = nullptr;
    const SjPagmoAlgo *algo = nullptr;
    std::vector<int> active;   /* parameters with upper > lower */
    std::vector<double> base;  /* x with the fixed parameters set */
    unsigned pop_size = 0;
    unsigned gens = 0;         /* generations per evolve call */
    std::vector<Island> islands;
    SjPool *pool = nullptr;
    bool batch_on_pool = false; /* one island; its batches go to the pool */
    size_t nobj = 1;
    std::vector<FrontPoint> front; /* multi-objective: non-dominated feasible points */
};

bool admit(Island &I)
{
    const SjOptRun *r = I.run->r;
    const SjOptOptions *o = r->o;
    bool stop = I.used >= I.quota || sj_cancel_requested(o->cancel) ||
                (o->max_time_s > 0 && sj_monotonic_s() - r->t_start >= o->max_time_s);
    if (stop) {
        I.cut = true;
        return false;
    }
    I.used++;
    return true;
}

void u_to_x(const Run &R, const double *u, std::vector<double> &x)
{
    x = R.base;
    for (size_t k = 0; k < R.active.size(); k++) {
        int i = R.active[k];
        double v = std::min(1.0, std::max(0.0, u[k]));
        x[(size_t)i] = R.r->lo[i] + v * (R.r->hi[i] - R.r->lo[i]);
    }
    sj_optrun_clamp(R.r, x.data());
}

/* flies e.x (sized by the caller); no allocation, so it can run on a worker */
void evaluate(const Run &R, int thread, Eval &e)
{
    e.rc = R.r->eval(R.r->ud, thread, e.x.data(), e.obj.data(), e.c.data());
}

bool eval_ok(const SjOptRun *r, const Eval &e)
{
    if (e.rc != 0) return false;
    for (double v : e.obj)
        if (!std::isfinite(v)) return false;
    for (int j = 0; j < r->ncon; j++)
        if (!std::isfinite(e.c[(size_t)j])) return false;
    return true;
}

/* the fitness: each objective's composite with the current coefficients */
pagmo::vector_double score(const SjOptRun *r, const std::vector<double> &obj, const double *c,
                           bool ok)
{
    pagmo::vector_double f(obj.size(), FAIL);
    for (size_t i = 0; ok && i < obj.size(); i++) {
        double v = sj_optrun_value(r, obj[i], c, 1);
        if (std::isfinite(v) && v < FAIL) f[i] = v;
    }
    return f;
}

/* logs an evaluation made for decision vector u and returns its fitness */
pagmo::vector_double accept(Island &I, const double *u, size_t nu, Eval &&e)
{
    const SjOptRun *r = I.run->r;
    bool ok = eval_ok(r, e);
    pagmo::vector_double f = score(r, e.obj, e.c.data(), ok);
    I.cache[std::vector<double>(u, u + nu)] = Cached{e.obj, e.c, ok};
    I.log.push_back(std::move(e));
    return f;
}

Eval fresh_eval(const Run &R, const double *u)
{
    Eval e;
    u_to_x(R, u, e.x);
    e.c.assign((size_t)(R.r->ncon > 0 ? R.r->ncon : 1), 0.0);
    e.obj.assign(R.nobj, NAN);
    return e;
}

/* pagmo's view of the problem: the unit cube, nobj objectives */
struct Udp {
    Island *isl = nullptr;
    pagmo::vector_double fitness(const pagmo::vector_double &u) const
    {
        Island &I = *isl;
        if (!admit(I)) return pagmo::vector_double(I.run->nobj, FAIL);
        Eval e = fresh_eval(*I.run, u.data());
        evaluate(*I.run, I.thread, e);
        return accept(I, u.data(), u.size(), std::move(e));
    }
    pagmo::vector_double::size_type get_nobj() const { return isl ? isl->run->nobj : 1; }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const
    {
        size_t m = isl->run->active.size();
        return {pagmo::vector_double(m, 0.0), pagmo::vector_double(m, 1.0)};
    }
    std::string get_name() const { return "skipjet"; }
};

struct BatchCtx {
    const Run *R;
    Eval *ev;
};

void batch_item(void *ctx, int thread, int i)
{
    BatchCtx *b = static_cast<BatchCtx *>(ctx);
    evaluate(*b->R, thread, b->ev[i]);
}

/* pagmo's batch evaluator: the population of a generation on the pool */
struct Bfe {
    pagmo::vector_double operator()(const pagmo::problem &p, const pagmo::vector_double &dvs) const
    {
        Island &I = *p.extract<Udp>()->isl;
        const Run &R = *I.run;
        size_t nx = p.get_nx(), n = nx ? dvs.size() / nx : 0, nf = R.nobj;
        pagmo::vector_double f(n * nf, FAIL);
        size_t k = 0;
        while (k < n && admit(I)) k++;
        std::vector<Eval> ev;
        ev.reserve(k);
        for (size_t i = 0; i < k; i++) ev.push_back(fresh_eval(R, &dvs[i * nx]));
        BatchCtx ctx{&R, ev.data()};
        if (R.pool && k > 1) sj_pool_run(R.pool, (int)k, batch_item, &ctx);
        else
            for (size_t i = 0; i < k; i++) evaluate(R, I.thread, ev[i]);
        for (size_t i = 0; i < k; i++) {
            pagmo::vector_double fi = accept(I, &dvs[i * nx], nx, std::move(ev[i]));
            std::copy(fi.begin(), fi.end(), f.begin() + (std::ptrdiff_t)(i * nf));
        }
        return f;
    }
};

unsigned next_seed(Island &I)
{
    return (unsigned)sj_splitmix64(&I.seed_state);
}

bool dominates(const std::vector<double> &a, const std::vector<double> &b)
{
    bool less = false;
    for (size_t i = 0; i < a.size(); i++) {
        if (a[i] > b[i]) return false;
        less = less || a[i] < b[i];
    }
    return less;
}

/* the most crowded point: smallest distance to its nearest neighbour, in
 * objectives scaled by the front's extent (the first such, for ties) */
size_t most_crowded(const std::vector<FrontPoint> &F)
{
    size_t m = std::min(F[0].f.size(), (size_t)SJ_OPT_MAX_OBJECTIVES);
    double lo[SJ_OPT_MAX_OBJECTIVES], hi[SJ_OPT_MAX_OBJECTIVES];
    for (size_t i = 0; i < m; i++) lo[i] = HUGE_VAL, hi[i] = -HUGE_VAL;
    for (const FrontPoint &p : F)
        for (size_t i = 0; i < m; i++) lo[i] = std::min(lo[i], p.f[i]), hi[i] = std::max(hi[i], p.f[i]);
    size_t worst = 0;
    double dmin = HUGE_VAL;
    for (size_t a = 0; a < F.size(); a++) {
        double d = HUGE_VAL;
        for (size_t b = 0; b < F.size(); b++) {
            if (a == b) continue;
            double s = 0;
            for (size_t i = 0; i < m; i++) {
                double w = hi[i] > lo[i] ? hi[i] - lo[i] : 1;
                double t = (F[a].f[i] - F[b].f[i]) / w;
                s += t * t;
            }
            d = std::min(d, s);
        }
        if (d < dmin) dmin = d, worst = a;
    }
    return worst;
}

/* a recorded evaluation into the front: feasible, not dominated, not a
 * duplicate; it removes the points it dominates */
void front_add(Run &R, const Eval &e)
{
    const SjOptRun *r = R.r;
    if (!eval_ok(r, e) || !sj_penalty_feasible(&r->pen, e.c.data())) return;
    for (const FrontPoint &p : R.front)
        if (p.f == e.obj || dominates(p.f, e.obj)) return;
    R.front.erase(std::remove_if(R.front.begin(), R.front.end(),
                                 [&](const FrontPoint &p) { return dominates(e.obj, p.f); }),
                  R.front.end());
    R.front.push_back(FrontPoint{e.x, e.obj, std::vector<double>(e.c.begin(), e.c.begin() + r->ncon)});
    if (R.front.size() > SJ_OPT_MAX_FRONT) R.front.erase(R.front.begin() + (std::ptrdiff_t)most_crowded(R.front));
}

/* the front into the run (malloc'd arrays, moved to the result) */
int front_out(Run &R, SjErr *err)
{
    SjOptRun *r = R.r;
    size_t n = R.front.size(), d = (size_t)r->dim, m = R.nobj, c = (size_t)r->ncon;
    /* also called after every epoch, for the progress calls: the last copy goes */
    std::free(r->front_x);
    std::free(r->front_obj);
    std::free(r->front_c);
    r->nfront = 0;
    r->front_x = (double *)std::malloc((n * d > 0 ? n * d : 1) * sizeof(double));
    r->front_obj = (double *)std::malloc((n * m > 0 ? n * m : 1) * sizeof(double));
    r->front_c = (double *)std::malloc((n * c > 0 ? n * c : 1) * sizeof(double));
    if (!r->front_x || !r->front_obj || !r->front_c)
        return sj_err(err, SJ_ENOMEM, "opts.objectives: out of memory for the front");
    for (size_t i = 0; i < n; i++) {
        std::copy(R.front[i].x.begin(), R.front[i].x.end(), r->front_x + i * d);
        std::copy(R.front[i].f.begin(), R.front[i].f.end(), r->front_obj + i * m);
        std::copy(R.front[i].c.begin(), R.front[i].c.end(), r->front_c + i * c);
    }
    r->nfront = (int)n;
    return SJ_OK;
}

typedef std::function<void(Island &)> IslandJob;

struct EpochCtx {
    Run *R;
    const IslandJob *job;
};

void run_job(Island &I, const IslandJob &job)
{
    try {
        job(I);
    } catch (...) {
        I.error = std::current_exception();
    }
}

void epoch_item(void *ctx, int thread, int i)
{
    EpochCtx *e = static_cast<EpochCtx *>(ctx);
    Island &I = e->R->islands[(size_t)i];
    I.thread = thread;
    run_job(I, *e->job);
}

/* Runs job on every island (in parallel when there are several and a
 * pool), then records their evaluations in island order. Returns the
 * number of evaluations made. */
long run_epoch(Run &R, const IslandJob &job)
{
    SjOptRun *r = R.r;
    long left = sj_optrun_remaining(r), n = (long)R.islands.size();
    for (Island &I : R.islands) {
        I.quota = left / n + (I.index < left % n ? 1 : 0);
        I.used = 0;
        I.cut = false;
        I.log.clear();
        I.thread = 0;
    }
    EpochCtx ctx{&R, &job};
    if (R.pool && n > 1 && !R.batch_on_pool) sj_pool_run(R.pool, (int)n, epoch_item, &ctx);
    else
        for (Island &I : R.islands) run_job(I, job);
    long made = 0;
    for (Island &I : R.islands) made += I.used;
    r->made += made;
    for (Island &I : R.islands) {
        if (I.error) std::rethrow_exception(I.error);
        for (const Eval &e : I.log) {
            if (r->stop != SJ_STOP_NONE) break;
            sj_optrun_record(r, e.x.data(), e.rc, e.obj[0], e.c.data());
            if (R.nobj > 1) front_add(R, e);
        }
        I.log.clear();
    }
    /* the front so far, for the progress calls of the next epoch */
    SjErr ferr{};
    if (R.nobj > 1 && front_out(R, &ferr) != SJ_OK) throw std::bad_alloc();
    return made;
}

/* a population of R.pop_size: the centre, then Gaussian points around it
 * (INIT_SPREAD of the box, clamped into it) */
void fill_population(Run &R, Island &I, const pagmo::vector_double &centre)
{
    pagmo::problem prob{Udp{&I}};
    I.pop.reset(new pagmo::population(prob, 0u, next_seed(I)));
    SjRng rng;
    sj_rng_seed(&rng, next_seed(I));
    I.pop->push_back(centre);
    pagmo::vector_double u(centre.size());
    while (I.pop->size() < R.pop_size) {
        for (size_t k = 0; k < u.size(); k++)
            u[k] = std::min(1.0, std::max(0.0, centre[k] + INIT_SPREAD * sj_rng_normal(&rng)));
        I.pop->push_back(u);
    }
    static const Bfe bfe{};
    pagmo::bfe b{bfe};
    I.algo.reset(new pagmo::algorithm(
        R.algo->make(R.gens, R.pop_size, next_seed(I), R.batch_on_pool ? &b : nullptr)));
}

void trim_cache(Island &I)
{
    std::map<std::vector<double>, Cached> keep;
    for (const pagmo::vector_double &x : I.pop->get_x()) {
        auto it = I.cache.find(x);
        if (it != I.cache.end()) keep.insert(*it);
    }
    I.cache.swap(keep);
}

/* after a penalty raise: every member's fitness with the new coefficients */
void rescore(Run &R)
{
    for (Island &I : R.islands) {
        const auto xs = I.pop->get_x();
        for (size_t i = 0; i < xs.size(); i++) {
            auto it = I.cache.find(xs[i]);
            if (it == I.cache.end()) continue;
            const Cached &k = it->second;
            I.pop->set_xf(i, xs[i], score(R.r, k.obj, k.c.data(), k.ok));
        }
    }
}

/* synchronous ring: island i takes the best of island i - 1 (as it was
 * before any replacement) in place of its worst, if better */
void migrate(Run &R)
{
    size_t n = R.islands.size();
    if (n < 2 || R.nobj > 1) return;
    std::vector<pagmo::vector_double> bx(n), bf(n);
    std::vector<Cached> bc(n);
    std::vector<bool> have(n, false);
    for (size_t i = 0; i < n; i++) {
        const pagmo::population &p = *R.islands[i].pop;
        if (p.size() == 0) continue;
        size_t b = p.best_idx();
        bx[i] = p.get_x()[b];
        bf[i] = p.get_f()[b];
        auto it = R.islands[i].cache.find(bx[i]);
        have[i] = it != R.islands[i].cache.end();
        if (have[i]) bc[i] = it->second;
    }
    for (size_t i = 0; i < n; i++) {
        size_t s = (i + n - 1) % n;
        pagmo::population &p = *R.islands[i].pop;
        if (p.size() == 0 || bx[s].empty()) continue;
        size_t w = p.worst_idx();
        if (!(bf[s][0] < p.get_f()[w][0])) continue;
        p.set_xf(w, bx[s], bf[s]);
        if (have[s]) R.islands[i].cache[bx[s]] = bc[s];
    }
}

int setup(Run &R, SjOptRun *r, const char *name, SjErr *err)
{
    const SjOptOptions *o = r->o;
    R.r = r;
    R.algo = sj_pagmo_algo_find(name);
    if (!R.algo) return sj_err(err, SJ_EINVAL, "opts.method: unknown pagmo algorithm '%s'", name);
    R.nobj = (size_t)r->nobj;
    if (R.algo->multi && R.nobj < 2)
        return sj_err(err, SJ_EINVAL, "opts.method: pagmo:%s is multi-objective: give "
                      "opts.objectives", name);
    if (!R.algo->multi && R.nobj > 1)
        return sj_err(err, SJ_EINVAL, "opts.objectives: pagmo:%s is single-objective (the "
                      "multi-objective ones: nsga2, moead, nspso)", name);
    R.base.assign(r->lo, r->lo + r->dim);
    for (int i = 0; i < r->dim; i++)
        if (r->hi[i] > r->lo[i]) R.active.push_back(i);
    unsigned m = (unsigned)R.active.size();
    R.pop_size = o->population > 0 ? (unsigned)o->population : R.algo->default_pop(m ? m : 1);
    if (R.pop_size < R.algo->min_pop || R.pop_size % R.algo->pop_step != 0)
        return sj_err(err, SJ_EINVAL, "opts.population: pagmo:%s needs at least %u individuals%s "
                      "(got %u)", name, R.algo->min_pop,
                      R.algo->pop_step > 1 ? ", a multiple of 4" : "", R.pop_size);
    unsigned every = o->migrate_every > 0 ? (unsigned)o->migrate_every : DEFAULT_MIGRATE_EVERY;
    R.gens = R.algo->one_per_gen ? every * R.pop_size : every;
    size_t n = (size_t)(o->islands > 0 ? o->islands : 1);
    R.islands = std::vector<Island>(n);
    uint64_t st = o->seed;
    for (size_t i = 0; i < n; i++) {
        R.islands[i].run = &R;
        R.islands[i].index = (int)i;
        R.islands[i].seed_state = sj_splitmix64(&st);
    }
    int threads = r->threads;
    if (n > 1) threads = std::min(threads, (int)n);
    else if (!R.algo->batch) threads = 1;
    if (threads > 1) {
        R.pool = sj_pool_new(threads);
        if (!R.pool) return sj_err(err, SJ_ENOMEM, "opts.threads: out of memory for %d threads",
                                   threads);
        threads = sj_pool_threads(R.pool);
        R.batch_on_pool = n == 1;
    }
    r->threads = threads;
    return SJ_OK;
}

/* no free parameter: the start point is the answer */
void fixed_point(SjOptRun *r, const double *x0)
{
    std::vector<double> c((size_t)(r->ncon > 0 ? r->ncon : 1)), obj((size_t)r->nobj, NAN);
    int rc = r->eval(r->ud, 0, x0, obj.data(), c.data());
    r->made++;
    sj_optrun_record(r, x0, rc, obj[0], c.data());
    if (r->stop == SJ_STOP_NONE) r->stop = SJ_STOP_CONVERGED;
}

int drive(SjOptRun *r, const double *x0, const char *name, SjErr *err)
{
    Run R;
    int rc = setup(R, r, name, err);
    if (rc < 0 || R.active.empty()) {
        sj_pool_free(R.pool);
        if (rc >= 0) fixed_point(r, x0);
        return rc;
    }
    std::unique_ptr<SjPool, void (*)(SjPool *)> pool_guard(R.pool, sj_pool_free);
    pagmo::vector_double u0(R.active.size());
    for (size_t k = 0; k < R.active.size(); k++) {
        int i = R.active[k];
        u0[k] = (x0[i] - r->lo[i]) / (r->hi[i] - r->lo[i]);
    }
    run_epoch(R, [&](Island &I) {
        fill_population(R, I, u0);
    });
    int idle = 0;
    while (sj_optrun_check(r) == SJ_STOP_NONE) {
        long made = run_epoch(R, [](Island &I) { *I.pop = I.algo->evolve(*I.pop); });
        if (sj_optrun_check(r) != SJ_STOP_NONE) break;
        std::vector<bool> restart(R.islands.size());
        bool any = false;
        for (const Island &I : R.islands) {
            bool converged = I.used == 0 && !I.cut;
            restart[(size_t)I.index] = converged;
            any = any || converged;
        }
        if (any) {
            made += run_epoch(R, [&](Island &I) {
                if (!restart[(size_t)I.index]) return;
                size_t b = R.nobj > 1 ? 0 : I.pop->best_idx();
                pagmo::vector_double best = I.pop->get_x()[b];
                fill_population(R, I, best);
            });
            for (bool b : restart) r->restarts += b;
        }
        idle = made > 0 ? 0 : idle + 1;
        if (idle >= 2) {
            r->stop = SJ_STOP_CONVERGED;
            break;
        }
        migrate(R);
        for (Island &I : R.islands) trim_cache(I);
        if (sj_optrun_raise(r) > 0) rescore(R);
    }
    return R.nobj > 1 ? front_out(R, err) : SJ_OK;
}

} // namespace

extern "C" int sj_opt_pagmo_available(void)
{
    return 1;
}

extern "C" const char *sj_opt_pagmo_names(void)
{
    static std::string names;
    static const bool done = [] {
        for (const SjPagmoAlgo *a = sj_pagmo_algos; a->name; a++) {
            if (!names.empty()) names += ", ";
            names += a->name;
        }
        return true;
    }();
    (void)done;
    return names.c_str();
}

extern "C" int sj_opt_pagmo_check(const char *name, char *canon, SjErr *err)
{
    char low[32];
    size_t len = name ? std::strlen(name) : 0;
    if (len > 0 && len < sizeof low) {
        for (size_t i = 0; i <= len; i++) low[i] = (char)std::tolower((unsigned char)name[i]);
        if (sj_pagmo_algo_find(low)) {
            if (canon) std::memcpy(canon, low, len + 1);
            return SJ_OK;
        }
    }
    return sj_err(err, SJ_EINVAL, "unknown pagmo algorithm '%s' (known: %s)", name ? name : "",
                  sj_opt_pagmo_names());
}

extern "C" int sj_opt_pagmo(SjOptRun *r, const double *x0, const char *name, SjErr *err)
{
    try {
        return drive(r, x0, name, err);
    } catch (const std::bad_alloc &) {
        return sj_err(err, SJ_ENOMEM, "opts.method: pagmo:%s ran out of memory", name);
    } catch (const std::exception &e) {
        return sj_err(err, SJ_EINVAL, "opts.method: pagmo:%s failed: %.180s", name, e.what());
    }
}

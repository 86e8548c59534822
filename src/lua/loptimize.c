/***
 * sj.optimize(sc, opts): engine-schedule optimisation of a skip flight
 * (src/core/optim/schedule_opt.h), the paper's formulation.
 *
 *   local r = sj.optimize(sj.preset("fig7"), { burns = 15, seed = 1, evals = 20000 })
 *   print(r.summary.range / 1e3, r.evals, r.wall_s)
 *   r.best_scenario           -- the scenario with the schedule as {on, off} pairs
 *
 * opts (all optional; SI units, angles in degrees, unknown keys rejected):
 *   burns        number of burns (default: the scenario's, or 15)
 *   param        "paper" (default) | "duty" | "direct"
 *   method       "adaptive" (default) | "nlopt:NAME" (LN_SBPLX, LN_BOBYQA, GN_CRS2_LM, ...)
 *   seed         integer (default 1)
 *   evals        evaluation budget (default 10000)
 *   time         wall-time budget, s (default none)
 *   threads      worker threads (default: the core count); results never depend on it
 *   batch        adaptive: points per batch (default 8)
 *   target       stop once reached: a range in m (objective "range"), fuel in kg
 *                ("fuel") or the objective's value (a function)
 *   stall        stop after this many evaluations without improvement
 *   objective    "range" (default: maximise range for the fuel) | "fuel" (minimise
 *                fuel for opts.range metres) | function(summary, schedule) -> value
 *                to minimise (keep it positive, of order one: e.g. 1e6 / summary.range)
 *   range        required range, m (objective "fuel")
 *   constraints  { H_min = 5000, theta_max = 10, theta_min = -10, Q = 2e10,
 *                  q_max = 1e5, envelope = true, H_max = {max = 60000, eps = 100},
 *                  range = {min = 5e6}, {fn = function(summary, schedule) return psi end,
 *                  eps = 1, kind = "le" | "eq"} }
 *                a bare number bounds the *_min quantities (H_min, theta_min,
 *                theta_min_basic) from below and the others from above; envelope = true keeps the ramjet inside its Isp table
 *                (envelope_time <= 0); eps defaults per quantity (10 m, 0.1 deg, ...)
 *   bounds       { lambda = {0.3, 0.7}, t = {5, 150}, T_k = {2000, 5000}, f = {..},
 *                  gap = {..}, dur = {..} } per group, or { {lo, hi}, ... } per component
 *   horizon, burn_max, burn_min   the scenario-level numbers of the default box (s)
 *   from_scenario  start from the scenario's schedule when it has `burns` burns (true)
 *   search_rtol  dopri5 rtol floor during the search (default: the scenario's)
 *   progress     function(p) called every progress_every (100) evaluations with
 *                {evals, wall_s, value, objective, feasible, restarts, range, x,
 *                schedule} (schedule: the best point as {on, off} pairs);
 *                returning false stops the run (the best so far is kept)
 *   progress_every
 *
 * Result: best_scenario, trajectory, summary, value, x, history ({eval, value,
 * objective, wall_s[, range]} at each improvement), constraints ({name, quantity, value,
 * actual, bound, eps, holds, k}), feasible, flight_ok, evals, failed_evals,
 * wall_s, method, seed, threads, param, stop, restarts, initial_range, dim.
 *
 * A function objective or constraint is called from the optimiser's worker
 * threads, one at a time (a mutex serialises every use of the Lua state);
 * it must be a pure function of its arguments for a seeded run to be
 * reproducible. Errors inside it or inside progress stop the run and are
 * raised after it. Ctrl-C (the host's cancel flag) stops the run and keeps
 * the best so far (r.stop == "cancel"): under `skipjet run` the script goes
 * on with that result, and a later Ctrl-C interrupts it as usual.
 */
#include <stdlib.h>
#include <string.h>

#include "loptimize.h"

/* C data that must survive a Lua error: a userdata with __gc, which also
 * drops the run's registry references */
typedef struct Held {
    SjSchedResult *res;
    LOpt *lo;
    lua_State **co;
} Held;

static int held_gc(lua_State *L)
{
    Held *h = luaL_checkudata(L, 1, "skipjet.OptimizeHeld");
    if (h->res) sj_sched_result_free(h->res);
    free(h->res);
    if (h->lo) {
        lopt_release(L, h->lo);
        pthread_mutex_destroy(&h->lo->mu);
    }
    free(h->lo);
    free(h->co);
    h->res = NULL, h->lo = NULL, h->co = NULL;
    return 0;
}

static Held *push_held(lua_State *L)
{
    Held *h = lua_newuserdatauv(L, sizeof *h, 0);
    memset(h, 0, sizeof *h);
    if (luaL_newmetatable(L, "skipjet.OptimizeHeld")) {
        lua_pushcfunction(L, held_gc);
        lua_setfield(L, -2, "__gc");
        lua_pushboolean(L, 0);
        lua_setfield(L, -2, "__metatable");
    }
    lua_setmetatable(L, -2);
    h->lo = calloc(1, sizeof *h->lo);
    h->res = calloc(1, sizeof *h->res);
    if (!h->lo || !h->res) luaL_error(L, "optimize: out of memory");
    pthread_mutex_init(&h->lo->mu, NULL);
    h->lo->L = L;
    h->lo->fn_ref = h->lo->progress_ref = LUA_NOREF;
    sj_traj_init(&h->res->trajectory);
    return h;
}

/* one Lua thread per worker for the function callbacks, anchored in a
 * table on the stack */
static void push_threads(lua_State *L, Held *h, const SjSchedOptions *o)
{
    LOpt *lo = h->lo;
    lo->nthreads = o->opt.threads > 0 ? o->opt.threads : sj_opt_default_threads();
    lua_createtable(L, lo->nthreads, 0);
    h->co = calloc((size_t)lo->nthreads, sizeof *h->co);
    if (!h->co) luaL_error(L, "optimize: out of memory");
    lo->co = h->co;
    for (int i = 0; i < lo->nthreads; i++) {
        lo->co[i] = lua_newthread(L);
        lua_rawseti(L, -2, i + 1);
    }
}

static int l_optimize(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    int opts = 0;
    if (!lua_isnoneornil(L, 2)) {
        luaL_checktype(L, 2, LUA_TTABLE);
        opts = 2;
    }
    lua_settop(L, 2);
    SjScenario sc;
    sjl_checkscenario(L, 1, &sc);

    Held *h = push_held(L);
    LOpt *lo = h->lo;
    LOptSpace *sp = lua_newuserdatauv(L, sizeof *sp, 0);
    SjSchedOptions o;
    sj_sched_options_init(&o);
    o.opt.seed = 1;
    lopt_read_options(L, opts, lo, &o, sp);
    lopt_read_box(L, opts, &sc, lo, &o, sp);
    push_threads(L, h, &o);

    o.opt.progress = lopt_progress_fn;
    o.opt.progress_ud = lo;
    if (lo->progress_ref == LUA_NOREF && o.opt.progress_every == 0) o.opt.progress_every = 20;
    lo->host_cancel = sjl_get_cancel(L);
    o.opt.cancel = &lo->stop_flag;

    SjErr err = {0};
    int rc = sj_sched_optimize(&sc, &o, h->res, &err);
    lopt_release(L, lo);
    if (lo->errored) return luaL_error(L, "optimize: %s", lo->errmsg);
    if (rc < 0) return luaL_error(L, "optimize: %s", err.msg);
    /* a Ctrl-C stopped the search: the best so far is the result, and the
     * script goes on with it (where the host can take the interrupt back) */
    if (lo->host_cancel && *lo->host_cancel && !sjl_consume_interrupt(L))
        return luaL_error(L, "interrupted!");
    lopt_push_result(L, 1, h->res, &o, lo);
    return 1;
}

void sjl_open_optimize(lua_State *L)
{
    static const luaL_Reg f[] = {{"optimize", l_optimize}, {NULL, NULL}};
    luaL_setfuncs(L, f, 0);
}

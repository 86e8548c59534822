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
 *                {evals, wall_s, value, objective, feasible, restarts, range, x};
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
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "earth.h"
#include "lskipjet.h"
#include "schedule_opt.h"

#define MAX_USER SJ_MAX_CONSTRAINTS

typedef struct LOpt {
    lua_State *L;
    pthread_mutex_t mu;
    int nthreads;
    lua_State **co;     /* one Lua thread per worker (anchored in a table) */
    int fn_ref;         /* objective function, or LUA_NOREF */
    int ncfn;
    int cfn_ref[MAX_USER];
    char cfn_name[MAX_USER][32];
    int progress_ref;
    int errored;
    char errmsg[512];
    volatile int *host_cancel; /* the host's Ctrl-C flag (may be NULL) */
    volatile int stop_flag;    /* the run's cancel flag: Ctrl-C or a callback error; written
                                  only by progress_fn, between batches */
    SjSchedObjective objective;
    double unit;
    int dim;
} LOpt;

/* {==== option parsing ====} */

static const char *const known_opts[] = {
    "burns", "param", "method", "seed", "evals", "time", "threads", "batch", "target", "stall",
    "objective", "range", "constraints", "bounds", "horizon", "burn_max", "burn_min",
    "from_scenario", "search_rtol", "progress", "progress_every", NULL};

static int opt_field(lua_State *L, int opts, const char *key)
{
    return opts ? lua_getfield(L, opts, key) : (lua_pushnil(L), LUA_TNIL);
}

static double opt_number(lua_State *L, int opts, const char *key, double def)
{
    int t = opt_field(L, opts, key);
    double v = def;
    if (t == LUA_TNUMBER) v = lua_tonumber(L, -1);
    else if (t != LUA_TNIL)
        luaL_error(L, "optimize: opts.%s: expected a number (got %s)", key, luaL_typename(L, -1));
    lua_pop(L, 1);
    return v;
}

static lua_Integer opt_integer(lua_State *L, int opts, const char *key, lua_Integer def)
{
    int t = opt_field(L, opts, key);
    lua_Integer v = def;
    if (t == LUA_TNUMBER) {
        int ok;
        v = lua_tointegerx(L, -1, &ok);
        if (!ok)
            luaL_error(L, "optimize: opts.%s: expected an integer (got %s)", key,
                       lua_tostring(L, -1));
    } else if (t != LUA_TNIL) {
        luaL_error(L, "optimize: opts.%s: expected an integer (got %s)", key, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    return v;
}

static int clamp_int(lua_State *L, const char *key, lua_Integer v, lua_Integer lo, lua_Integer hi)
{
    if (v < lo || v > hi)
        luaL_error(L, "optimize: opts.%s: must be in %I..%I (got %I)", key, lo, hi, v);
    return (int)v;
}

static void check_known(lua_State *L, int opts)
{
    lua_pushnil(L);
    while (lua_next(L, opts)) {
        if (lua_type(L, -2) != LUA_TSTRING)
            luaL_error(L, "optimize: opts: option names must be strings");
        const char *k = lua_tostring(L, -2);
        int found = 0;
        for (int i = 0; known_opts[i] && !found; i++) found = !strcmp(k, known_opts[i]);
        if (!found) {
            luaL_Buffer b;
            luaL_buffinit(L, &b);
            for (int i = 0; known_opts[i]; i++) {
                if (i) luaL_addstring(&b, ", ");
                luaL_addstring(&b, known_opts[i]);
            }
            luaL_pushresult(&b);
            luaL_error(L, "optimize: opts.%s: unknown option (known: %s)", k, lua_tostring(L, -1));
        }
        lua_pop(L, 1);
    }
}

/* A constraint entry `name = spec` on a summary quantity. */
static void parse_qty_constraint(lua_State *L, const char *name, int idx, SjSchedConstraint *c)
{
    idx = lua_absindex(L, idx);
    const char *qname = strcmp(name, "envelope") == 0 ? "envelope_time" : name;
    int q = sj_sched_qty_parse(qname);
    if (q < 0)
        luaL_error(L, "optimize: opts.constraints.%s: unknown quantity (H_min, H_max, "
                   "theta_min, theta_max, Q, q_max, heat_rate_max, envelope, range, duration, "
                   "burns, burn_time, fuel_used, mean_speed, V_max, ...)", name);
    double scale = sj_sched_qty_is_angle((SjSchedQty)q) ? SJ_DEG : 1;
    int lower_kind = strstr(qname, "_min") != NULL; /* H_min, theta_min, theta_min_basic */
    memset(c, 0, sizeof *c);
    c->qty = (SjSchedQty)q;
    if (strcmp(name, "envelope") == 0) {
        if (lua_type(L, idx) != LUA_TBOOLEAN)
            luaL_error(L, "optimize: opts.constraints.envelope: expected true or false (got %s)",
                       luaL_typename(L, idx));
        c->kind = SJ_SCON_MAX;
        c->bound = 0;
        return;
    }
    if (lua_type(L, idx) == LUA_TNUMBER) {
        c->kind = lower_kind ? SJ_SCON_MIN : SJ_SCON_MAX;
        c->bound = lua_tonumber(L, idx) * scale;
        return;
    }
    if (!lua_istable(L, idx))
        luaL_error(L, "optimize: opts.constraints.%s: expected a number or {min=|max=|eq=, "
                   "eps=, k0=} (got %s)", name, luaL_typename(L, idx));
    int given = 0;
    static const char *const kinds[] = {"min", "max", "eq"};
    for (int k = 0; k < 3; k++) {
        if (lua_getfield(L, idx, kinds[k]) != LUA_TNIL) {
            if (!lua_isnumber(L, -1))
                luaL_error(L, "optimize: opts.constraints.%s.%s: expected a number (got %s)", name,
                           kinds[k], luaL_typename(L, -1));
            if (given++)
                luaL_error(L, "optimize: opts.constraints.%s: give one of min, max, eq", name);
            c->kind = (SjSchedConKind)k;
            c->bound = lua_tonumber(L, -1) * scale;
        }
        lua_pop(L, 1);
    }
    if (!given) luaL_error(L, "optimize: opts.constraints.%s: give one of min, max, eq", name);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
        if (strcmp(k, "min") && strcmp(k, "max") && strcmp(k, "eq") && strcmp(k, "eps") &&
            strcmp(k, "k0"))
            luaL_error(L, "optimize: opts.constraints.%s.%s: unknown key (min, max, eq, eps, k0)",
                       name, k);
        lua_pop(L, 1);
    }
    c->eps = opt_number(L, idx, "eps", 0) * scale;
    c->k0 = opt_number(L, idx, "k0", 0);
    if (c->eps < 0) luaL_error(L, "optimize: opts.constraints.%s.eps: must be > 0 (got %f)", name,
                               c->eps / scale);
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* constraints table at idx -> quantity constraints (sorted by name, so the
 * order never depends on the table's iteration order) and function ones */
static void parse_constraints(lua_State *L, int idx, LOpt *lo, SjSchedConstraint *con, int *ncon,
                              SjConstraint *ucon)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx))
        luaL_error(L, "optimize: opts.constraints: expected a table (got %s)", luaL_typename(L, idx));
    const char *names[SJ_MAX_CONSTRAINTS];
    int nn = 0;
    lua_Integer nlist = (lua_Integer)lua_rawlen(L, idx);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        if (lua_type(L, -2) == LUA_TSTRING) {
            if (nn == SJ_MAX_CONSTRAINTS) luaL_error(L, "optimize: opts.constraints: too many");
            names[nn++] = lua_tostring(L, -2); /* the key stays alive in the table */
        } else if (!lua_isinteger(L, -2) || lua_tointeger(L, -2) < 1 ||
                   lua_tointeger(L, -2) > nlist) {
            luaL_error(L, "optimize: opts.constraints: keys must be quantity names or 1..n");
        }
        lua_pop(L, 1);
    }
    qsort(names, (size_t)nn, sizeof names[0], cmp_str);
    *ncon = 0;
    for (int i = 0; i < nn; i++) {
        lua_getfield(L, idx, names[i]);
        if (!(strcmp(names[i], "envelope") == 0 && lua_isboolean(L, -1) && !lua_toboolean(L, -1)))
            parse_qty_constraint(L, names[i], -1, &con[(*ncon)++]);
        lua_pop(L, 1);
    }
    lo->ncfn = 0;
    for (lua_Integer i = 1; i <= nlist; i++) {
        lua_rawgeti(L, idx, i);
        int e = lua_gettop(L);
        if (!lua_istable(L, e))
            luaL_error(L, "optimize: opts.constraints[%I]: expected {fn = function, eps =, kind =} "
                       "(got %s)", i, luaL_typename(L, e));
        if (lua_getfield(L, e, "fn") != LUA_TFUNCTION)
            luaL_error(L, "optimize: opts.constraints[%I].fn: expected a function (got %s)", i,
                       luaL_typename(L, -1));
        if (lo->ncfn + *ncon >= SJ_MAX_CONSTRAINTS - 1)
            luaL_error(L, "optimize: opts.constraints: at most %d", SJ_MAX_CONSTRAINTS - 1);
        lo->cfn_ref[lo->ncfn] = luaL_ref(L, LUA_REGISTRYINDEX);
        SjConstraint *u = &ucon[lo->ncfn];
        memset(u, 0, sizeof *u);
        snprintf(lo->cfn_name[lo->ncfn], sizeof lo->cfn_name[0], "constraints[%d]", (int)i);
        u->name = lo->cfn_name[lo->ncfn++];
        u->eps = opt_number(L, e, "eps", 1);
        u->k0 = opt_number(L, e, "k0", 0);
        u->kind = SJ_CON_LE;
        if (lua_getfield(L, e, "kind") != LUA_TNIL) {
            const char *k = lua_tostring(L, -1);
            if (k && !strcmp(k, "eq")) u->kind = SJ_CON_EQ;
            else if (!k || strcmp(k, "le"))
                luaL_error(L, "optimize: opts.constraints[%I].kind: \"le\" or \"eq\" (got %s)", i,
                           k ? k : luaL_typename(L, -1));
        }
        lua_pop(L, 1);
        if (!(u->eps > 0))
            luaL_error(L, "optimize: opts.constraints[%I].eps: must be > 0 (got %f)", i, u->eps);
        lua_pop(L, 1);
    }
}

/* bounds table -> p->lower/upper */
static void parse_bounds(lua_State *L, int idx, SjParam *p)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx))
        luaL_error(L, "optimize: opts.bounds: expected a table (got %s)", luaL_typename(L, idx));
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        char label[48];
        int from = 0, to = -1;
        if (lua_type(L, -2) == LUA_TSTRING) {
            const char *g = lua_tostring(L, -2);
            snprintf(label, sizeof label, "bounds.%s", g);
            char name[32];
            for (int i = 0; i < p->dim; i++) {
                sj_param_name(p, i, name, sizeof name);
                char *br = strchr(name, '[');
                if (br) *br = 0;
                if (!strcmp(name, g)) {
                    if (to < 0) from = i;
                    to = i;
                }
            }
            if (to < 0)
                luaL_error(L, "optimize: opts.%s: no such parameter group in the '%s' "
                           "parameterisation", label, sj_param_kind_name(p->kind));
        } else if (lua_isinteger(L, -2)) {
            lua_Integer i = lua_tointeger(L, -2);
            snprintf(label, sizeof label, "bounds[%lld]", (long long)i);
            if (i < 1 || i > p->dim)
                luaL_error(L, "optimize: opts.%s: only %d parameters", label, p->dim);
            from = to = (int)i - 1;
        } else {
            luaL_error(L, "optimize: opts.bounds: keys must be group names or indices");
        }
        if (!lua_istable(L, -1) || lua_rawlen(L, -1) != 2)
            luaL_error(L, "optimize: opts.%s: expected {lower, upper}", label);
        lua_rawgeti(L, -1, 1);
        lua_rawgeti(L, -2, 2);
        if (!lua_isnumber(L, -2) || !lua_isnumber(L, -1))
            luaL_error(L, "optimize: opts.%s: expected two numbers", label);
        double lo = lua_tonumber(L, -2), hi = lua_tonumber(L, -1);
        for (int i = from; i <= to; i++) p->lower[i] = lo, p->upper[i] = hi;
        lua_pop(L, 3);
    }
}

/* {==== callbacks ====} */

static void set_error(LOpt *lo, const char *what, const char *msg)
{
    if (!lo->errored) {
        snprintf(lo->errmsg, sizeof lo->errmsg, "%s: %s", what, msg ? msg : "(error object)");
        lo->errored = 1;
    }
    /* the run stops at the next progress call, on the owning thread:
     * workers never write the flag they poll */
}

/* calls the function `ref` with (summary, schedule) on thread co; returns
 * 0 and the number in *out, or -1 after recording an error */
static int call_number(LOpt *lo, lua_State *co, int ref, const SjSchedule *s,
                       const SjTrajectory *tr, const char *what, double *out)
{
    lua_rawgeti(co, LUA_REGISTRYINDEX, ref);
    sjl_pushsummary(co, tr);
    sjl_pushschedule(co, s);
    if (lua_pcall(co, 2, 1, 0) != LUA_OK) {
        set_error(lo, what, lua_tostring(co, -1));
        lua_pop(co, 1);
        return -1;
    }
    int ok = lua_type(co, -1) == LUA_TNUMBER;
    *out = ok ? lua_tonumber(co, -1) : NAN;
    if (!ok) {
        char msg[96];
        snprintf(msg, sizeof msg, "must return a number (got %s)", luaL_typename(co, -1));
        set_error(lo, what, msg);
    }
    lua_pop(co, 1);
    return ok ? 0 : -1;
}

static int user_fn(void *ud, int thread, const SjSchedule *s, const SjTrajectory *tr, double *phi,
                   double *c)
{
    LOpt *lo = ud;
    if (thread < 0 || thread >= lo->nthreads) return -1;
    int rc = 0;
    pthread_mutex_lock(&lo->mu);
    if (lo->errored) rc = -1;
    lua_State *co = lo->co[thread];
    if (!rc && phi && call_number(lo, co, lo->fn_ref, s, tr, "opts.objective", phi) < 0) rc = -1;
    for (int j = 0; !rc && j < lo->ncfn; j++) {
        char what[48];
        snprintf(what, sizeof what, "opts.constraints[%d].fn", j + 1);
        if (call_number(lo, co, lo->cfn_ref[j], s, tr, what, &c[j]) < 0) rc = -1;
    }
    pthread_mutex_unlock(&lo->mu);
    return rc;
}

/* Always installed: passes the host's Ctrl-C on to the run's own flag
 * (which a callback error also sets), then calls the Lua progress. */
static int progress_fn(void *ud, const SjOptProgress *p)
{
    LOpt *lo = ud;
    if (lo->host_cancel && *lo->host_cancel) lo->stop_flag = 1;
    if (lo->errored) {
        lo->stop_flag = 1;
        return 1;
    }
    if (lo->progress_ref == LUA_NOREF) return 0;
    lua_State *L = lo->L;
    pthread_mutex_lock(&lo->mu);
    lua_rawgeti(L, LUA_REGISTRYINDEX, lo->progress_ref);
    lua_createtable(L, 0, 8);
    lua_pushinteger(L, p->evals);
    lua_setfield(L, -2, "evals");
    lua_pushnumber(L, p->wall_s);
    lua_setfield(L, -2, "wall_s");
    lua_pushnumber(L, p->value);
    lua_setfield(L, -2, "value");
    lua_pushnumber(L, p->objective);
    lua_setfield(L, -2, "objective");
    lua_pushboolean(L, p->feasible);
    lua_setfield(L, -2, "feasible");
    lua_pushinteger(L, p->restarts);
    lua_setfield(L, -2, "restarts");
    if (lo->objective == SJ_SOBJ_RANGE && p->objective > 0 && p->objective < 10) {
        lua_pushnumber(L, lo->unit / p->objective);
        lua_setfield(L, -2, "range");
    }
    lua_createtable(L, lo->dim, 0);
    for (int i = 0; i < lo->dim; i++) {
        lua_pushnumber(L, p->x[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "x");
    int stop = 0;
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        set_error(lo, "opts.progress", lua_tostring(L, -1));
        stop = 1;
    } else {
        stop = lua_type(L, -1) == LUA_TBOOLEAN && !lua_toboolean(L, -1);
    }
    lua_pop(L, 1);
    pthread_mutex_unlock(&lo->mu);
    return stop;
}

/* {==== result ====} */

static void setnum(lua_State *L, const char *k, double v)
{
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k);
}

static void push_result(lua_State *L, int sc_idx, SjSchedResult *r, const SjSchedOptions *o,
                        const LOpt *lo)
{
    const SjOptResult *op = &r->opt;
    lua_createtable(L, 0, 24);
    int R = lua_gettop(L);

    /* best_scenario: the given scenario, normalised, with the schedule written out */
    sjl_pushscenario_from(L, sc_idx);
    sjl_pushschedule(L, &r->schedule);
    lua_setfield(L, -2, "schedule");
    lua_pushvalue(L, -1);
    lua_setfield(L, R, "best_scenario");
    int B = lua_gettop(L);
    sjl_pushtrajectory(L, &r->trajectory, &r->best, B);
    lua_setfield(L, R, "trajectory");
    lua_pop(L, 1);
    lua_getfield(L, R, "trajectory");
    lua_getfield(L, -1, "summary");
    lua_setfield(L, R, "summary");
    lua_pop(L, 1);

    setnum(L, "value", op->value);
    setnum(L, "objective", op->objective);
    lua_createtable(L, op->dim, 0);
    for (int i = 0; i < op->dim; i++) {
        lua_pushnumber(L, op->x[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, R, "x");
    lua_createtable(L, op->dim, 0);
    for (int i = 0; i < op->dim; i++) {
        char name[32];
        lua_pushstring(L, sj_param_name(&r->param, i, name, sizeof name));
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, R, "x_names");

    lua_createtable(L, (int)op->n_history, 0);
    for (long i = 0; i < op->n_history; i++) {
        lua_createtable(L, 0, 4);
        lua_pushinteger(L, op->history[i].eval);
        lua_setfield(L, -2, "eval");
        setnum(L, "value", op->history[i].value);
        setnum(L, "objective", op->history[i].objective);
        setnum(L, "wall_s", op->history[i].wall_s);
        if (o->objective == SJ_SOBJ_RANGE && op->history[i].objective < 10)
            setnum(L, "range", lo->unit / op->history[i].objective);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    lua_setfield(L, R, "history");

    lua_createtable(L, r->ncon, 0);
    for (int j = 0; j < r->ncon; j++) {
        lua_createtable(L, 0, 8);
        lua_pushstring(L, r->con_name[j]);
        lua_setfield(L, -2, "name");
        double scale = 1;
        if (o->objective == SJ_SOBJ_FUEL && j == o->ncon) {
            lua_pushliteral(L, "range");
            lua_setfield(L, -2, "quantity");
            lua_pushliteral(L, "min");
            lua_setfield(L, -2, "kind");
            setnum(L, "bound", o->required_range_m);
            setnum(L, "actual", o->required_range_m - r->con_value[j]);
        }
        if (j < o->ncon) {
            const SjSchedConstraint *q = &o->con[j];
            scale = sj_sched_qty_is_angle(q->qty) ? 1 / SJ_DEG : 1;
            lua_pushstring(L, sj_sched_qty_name(q->qty));
            lua_setfield(L, -2, "quantity");
            setnum(L, "bound", q->bound * scale);
            double actual = q->kind == SJ_SCON_MIN ? q->bound - r->con_value[j]
                                                   : r->con_value[j] + q->bound;
            setnum(L, "actual", actual * scale);
            static const char *const kn[] = {"min", "max", "eq"};
            lua_pushstring(L, kn[q->kind]);
            lua_setfield(L, -2, "kind");
        }
        setnum(L, "value", r->con_value[j] * scale);
        setnum(L, "eps", r->con[j].eps * scale);
        setnum(L, "k", op->penalty_k[j]);
        lua_pushboolean(L, r->con_holds[j]);
        lua_setfield(L, -2, "holds");
        lua_rawseti(L, -2, j + 1);
    }
    lua_setfield(L, R, "constraints");

    lua_pushboolean(L, r->feasible);
    lua_setfield(L, R, "feasible");
    lua_pushboolean(L, r->flight_ok);
    lua_setfield(L, R, "flight_ok");
    lua_pushinteger(L, op->evals);
    lua_setfield(L, R, "evals");
    lua_pushinteger(L, op->failed_evals);
    lua_setfield(L, R, "failed_evals");
    setnum(L, "wall_s", op->wall_s);
    lua_pushstring(L, op->method);
    lua_setfield(L, R, "method");
    lua_pushinteger(L, (lua_Integer)op->seed);
    lua_setfield(L, R, "seed");
    lua_pushinteger(L, op->threads);
    lua_setfield(L, R, "threads");
    lua_pushstring(L, sj_param_kind_name(r->param.kind));
    lua_setfield(L, R, "param");
    lua_pushinteger(L, r->param.burns);
    lua_setfield(L, R, "burns");
    lua_pushinteger(L, op->dim);
    lua_setfield(L, R, "dim");
    lua_pushstring(L, sj_opt_stop_name(op->stop));
    lua_setfield(L, R, "stop");
    lua_pushinteger(L, op->restarts);
    lua_setfield(L, R, "restarts");
    if (isfinite(r->initial_range_m)) setnum(L, "initial_range", r->initial_range_m);
}

/* {==== sj.optimize ====} */

static void release(lua_State *L, LOpt *lo)
{
    if (lo->fn_ref != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, lo->fn_ref);
    if (lo->progress_ref != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, lo->progress_ref);
    for (int j = 0; j < lo->ncfn; j++) luaL_unref(L, LUA_REGISTRYINDEX, lo->cfn_ref[j]);
    lo->fn_ref = lo->progress_ref = LUA_NOREF;
    lo->ncfn = 0;
}

/* C data that must survive a Lua error: a userdata with __gc */
typedef struct Held {
    SjSchedResult *res;
    LOpt *lo;
    lua_State **co;
} Held;

static int held_gc(lua_State *L)
{
    Held *h = lua_touserdata(L, 1);
    if (h->res) sj_sched_result_free(h->res);
    free(h->res);
    if (h->lo) pthread_mutex_destroy(&h->lo->mu);
    free(h->lo);
    free(h->co);
    h->res = NULL, h->lo = NULL, h->co = NULL;
    return 0;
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
    sjl_toscenario(L, 1, &sc);

    Held *h = lua_newuserdatauv(L, sizeof *h, 0); /* 3 */
    memset(h, 0, sizeof *h);
    if (luaL_newmetatable(L, "skipjet.OptimizeHeld")) {
        lua_pushcfunction(L, held_gc);
        lua_setfield(L, -2, "__gc");
    }
    lua_setmetatable(L, -2);
    h->lo = calloc(1, sizeof *h->lo);
    h->res = calloc(1, sizeof *h->res);
    if (!h->lo || !h->res) return luaL_error(L, "optimize: out of memory");
    LOpt *lo = h->lo;
    pthread_mutex_init(&lo->mu, NULL);
    lo->L = L;
    lo->fn_ref = lo->progress_ref = LUA_NOREF;
    sj_traj_init(&h->res->trajectory);

    SjSchedOptions o;
    sj_sched_options_init(&o);
    o.opt.seed = 1;
    SjSchedConstraint *con = lua_newuserdatauv(L, sizeof(SjSchedConstraint) * SJ_MAX_CONSTRAINTS, 0);
    SjConstraint *ucon = lua_newuserdatauv(L, sizeof(SjConstraint) * SJ_MAX_CONSTRAINTS, 0);
    double *bounds = lua_newuserdatauv(L, sizeof(double) * 2 * SJ_PARAM_MAX_DIM, 0); /* 4..6 */

    if (opts) {
        check_known(L, opts);
        lua_Integer burns = opt_integer(L, opts, "burns", 0);
        if (opt_field(L, opts, "burns") != LUA_TNIL) o.burns = clamp_int(L, "burns", burns, 1, SJ_MAX_BURNS);
        lua_pop(L, 1);
        if (opt_field(L, opts, "param") != LUA_TNIL) {
            SjErr e = {0};
            if (sj_param_kind_parse(lua_tostring(L, -1), &o.param, "opts.param", &e) < 0)
                return luaL_error(L, "optimize: %s", e.msg);
        }
        lua_pop(L, 1);
        if (opt_field(L, opts, "method") != LUA_TNIL) {
            if (!lua_isstring(L, -1)) return luaL_error(L, "optimize: opts.method: expected a string");
            o.opt.method = lua_tostring(L, -1); /* opts keeps it alive */
        }
        lua_pop(L, 1);
        lua_Integer seed = opt_integer(L, opts, "seed", 1);
        if (seed < 0) return luaL_error(L, "optimize: opts.seed: must be >= 0 (got %I)", seed);
        o.opt.seed = (uint64_t)seed;
        o.opt.max_evals = (long)opt_integer(L, opts, "evals", 0);
        if (opt_field(L, opts, "evals") != LUA_TNIL && o.opt.max_evals < 1)
            return luaL_error(L, "optimize: opts.evals: must be >= 1 (got %d)",
                              (int)o.opt.max_evals);
        lua_pop(L, 1);
        o.opt.max_time_s = opt_number(L, opts, "time", 0);
        lua_Integer th = opt_integer(L, opts, "threads", 0);
        if (opt_field(L, opts, "threads") != LUA_TNIL) o.opt.threads = clamp_int(L, "threads", th, 1, 256);
        lua_pop(L, 1);
        o.opt.batch = clamp_int(L, "batch", opt_integer(L, opts, "batch", 0), 0, 4096);
        o.opt.stall_evals = (long)opt_integer(L, opts, "stall", 0);
        o.horizon_s = opt_number(L, opts, "horizon", 0);
        o.burn_max_s = opt_number(L, opts, "burn_max", 0);
        o.burn_min_s = opt_number(L, opts, "burn_min", 0);
        o.search_rtol = opt_number(L, opts, "search_rtol", 0);
        o.required_range_m = opt_number(L, opts, "range", 0);
        if (opt_field(L, opts, "from_scenario") != LUA_TNIL) o.from_scenario = lua_toboolean(L, -1);
        lua_pop(L, 1);
        o.opt.progress_every = (long)opt_integer(L, opts, "progress_every", 0);
        if (o.opt.progress_every < 0)
            return luaL_error(L, "optimize: opts.progress_every: must be >= 1 (got %d)",
                              (int)o.opt.progress_every);

        int t = opt_field(L, opts, "objective");
        if (t == LUA_TFUNCTION) {
            o.objective = SJ_SOBJ_USER;
            lo->fn_ref = luaL_ref(L, LUA_REGISTRYINDEX);
        } else {
            if (t == LUA_TSTRING) {
                const char *ob = lua_tostring(L, -1);
                if (!strcmp(ob, "fuel")) o.objective = SJ_SOBJ_FUEL;
                else if (strcmp(ob, "range"))
                    return luaL_error(L, "optimize: opts.objective: \"range\", \"fuel\" or a "
                                      "function (got \"%s\")", ob);
            } else if (t != LUA_TNIL) {
                return luaL_error(L, "optimize: opts.objective: \"range\", \"fuel\" or a function "
                                  "(got %s)", luaL_typename(L, -1));
            }
            lua_pop(L, 1);
        }
        if (opt_field(L, opts, "constraints") != LUA_TNIL) {
            parse_constraints(L, -1, lo, con, &o.ncon, ucon);
            o.con = con;
            o.user_ncon = lo->ncfn;
            o.user_con = ucon;
        }
        lua_pop(L, 1);
        t = opt_field(L, opts, "progress");
        if (t == LUA_TFUNCTION) lo->progress_ref = luaL_ref(L, LUA_REGISTRYINDEX);
        else if (t != LUA_TNIL)
            return luaL_error(L, "optimize: opts.progress: expected a function (got %s)",
                              luaL_typename(L, -1));
        else lua_pop(L, 1);
    }
    lo->objective = o.objective;
    lo->unit = 1e6;
    if (o.objective == SJ_SOBJ_USER || lo->ncfn > 0) {
        o.user = user_fn;
        o.user_ud = lo;
    }

    /* the box: defaults for the scenario, then the user's overrides */
    SjErr err = {0};
    SjParam p;
    if (opts && opt_field(L, opts, "bounds") != LUA_TNIL) {
        if (sj_sched_param(&sc, &o, &p, &err) < 0) {
            release(L, lo);
            return luaL_error(L, "optimize: %s", err.msg);
        }
        parse_bounds(L, -1, &p);
        memcpy(bounds, p.lower, sizeof(double) * (size_t)p.dim);
        memcpy(bounds + SJ_PARAM_MAX_DIM, p.upper, sizeof(double) * (size_t)p.dim);
        o.lower = bounds;
        o.upper = bounds + SJ_PARAM_MAX_DIM;
        /* fix the derived numbers so the box matches the parameterisation */
        o.horizon_s = p.horizon_s;
        o.burn_max_s = p.burn_max_s;
        o.burn_min_s = p.burn_min_s;
        o.burns = p.burns;
    }
    if (opts) lua_pop(L, 1);

    if (opts && opt_field(L, opts, "target") != LUA_TNIL) {
        if (!lua_isnumber(L, -1)) return luaL_error(L, "optimize: opts.target: expected a number");
        double tv = lua_tonumber(L, -1);
        if (o.objective == SJ_SOBJ_RANGE) {
            if (!(tv > 0)) return luaL_error(L, "optimize: opts.target: a range > 0 m (got %f)", tv);
            o.opt.target = lo->unit / tv;
        } else if (o.objective == SJ_SOBJ_FUEL) {
            o.opt.target = tv / sc.vehicle.fuel;
        } else {
            o.opt.target = tv;
        }
    }
    if (opts) lua_pop(L, 1);

    /* one Lua thread per worker for the function callbacks */
    lo->nthreads = o.opt.threads > 0 ? o.opt.threads : sj_opt_default_threads();
    lo->dim = 0;
    lua_createtable(L, lo->nthreads, 0); /* anchors the threads */
    h->co = calloc((size_t)lo->nthreads, sizeof *h->co);
    if (!h->co) return luaL_error(L, "optimize: out of memory");
    lo->co = h->co;
    for (int i = 0; i < lo->nthreads; i++) {
        lo->co[i] = lua_newthread(L);
        lua_rawseti(L, -2, i + 1);
    }
    o.opt.progress = progress_fn;
    o.opt.progress_ud = lo;
    if (lo->progress_ref == LUA_NOREF && o.opt.progress_every == 0) o.opt.progress_every = 20;
    lo->host_cancel = sjl_get_cancel(L);
    o.opt.cancel = &lo->stop_flag;

    /* the dimension for progress tables */
    {
        SjParam q;
        if (sj_sched_param(&sc, &o, &q, &err) < 0) {
            release(L, lo);
            return luaL_error(L, "optimize: %s", err.msg);
        }
        lo->dim = q.dim;
    }

    int rc = sj_sched_optimize(&sc, &o, h->res, &err);
    if (rc < 0) {
        release(L, lo);
        if (lo->errored) return luaL_error(L, "optimize: %s", lo->errmsg);
        return luaL_error(L, "optimize: %s", err.msg);
    }
    if (lo->errored) {
        release(L, lo);
        return luaL_error(L, "optimize: %s", lo->errmsg);
    }
    release(L, lo);
    /* a Ctrl-C stopped the search: the best so far is the result, and the
     * script goes on with it (where the host can take the interrupt back) */
    if (lo->host_cancel && *lo->host_cancel && !sjl_consume_interrupt(L))
        return luaL_error(L, "interrupted!");
    push_result(L, 1, h->res, &o, lo);
    return 1;
}

void sjl_open_optimize(lua_State *L)
{
    static const luaL_Reg f[] = {{"optimize", l_optimize}, {NULL, NULL}};
    luaL_setfuncs(L, f, 0);
}

/* sj.optimize's options: the opts table -> SjSchedOptions, with messages
 * that name the option ("optimize: opts.burns: must be in 1..256 (got 0)"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "earth.h"
#include "loptimize.h"

static const char *const known_opts[] = {
    "burns", "param", "method", "seed", "evals", "time", "threads", "batch", "target", "stall",
    "objective", "range", "constraints", "bounds", "horizon", "burn_max", "burn_min",
    "from_scenario", "search_rtol", "progress", "progress_every", "islands", "population",
    "migrate_every", "objectives", "ref", "polish", "polish_evals", "throttle_min", NULL};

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
    int q = sj_summary_find(qname);
    if (!sj_summary_is_quantity(q))
        luaL_error(L, "optimize: opts.constraints.%s: unknown quantity (H_min, H_max, "
                   "theta_min, theta_max, Q, q_max, heat_rate_max, envelope, range, duration, "
                   "burns, burn_time, fuel_used, mean_speed, V_max, ...)", name);
    double scale = sj_summary_is_angle(q) ? SJ_DEG : 1;
    int lower_kind = strstr(qname, "_min") != NULL; /* H_min, theta_min, theta_min_basic */
    memset(c, 0, sizeof *c);
    c->qty = q;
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
        /* a group's members are not contiguous in the direct kinds (gap[1],
         * dur[1], gap[2], ...): mark each one */
        unsigned char member[SJ_PARAM_MAX_DIM] = {0};
        int found = 0;
        if (lua_type(L, -2) == LUA_TSTRING) {
            const char *g = lua_tostring(L, -2);
            snprintf(label, sizeof label, "bounds.%s", g);
            char name[32];
            for (int i = 0; i < p->dim; i++) {
                sj_param_name(p, i, name, sizeof name);
                char *br = strchr(name, '[');
                if (br) *br = 0;
                if (!strcmp(name, g)) member[i] = 1, found = 1;
            }
            if (!found)
                luaL_error(L, "optimize: opts.%s: no such parameter group in the '%s' "
                           "parameterisation", label, sj_param_kind_name(p->kind));
        } else if (lua_isinteger(L, -2)) {
            lua_Integer i = lua_tointeger(L, -2);
            snprintf(label, sizeof label, "bounds[%lld]", (long long)i);
            if (i < 1 || i > p->dim)
                luaL_error(L, "optimize: opts.%s: only %d parameters", label, p->dim);
            member[i - 1] = 1;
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
        for (int i = 0; i < p->dim; i++)
            if (member[i]) p->lower[i] = lo, p->upper[i] = hi;
        lua_pop(L, 3);
    }
}


/* burns, param, method, seed, budgets, threads and the scenario-level
 * numbers of the default box */
static void read_run_options(lua_State *L, int opts, SjSchedOptions *o)
{
    lua_Integer burns = opt_integer(L, opts, "burns", 0);
    if (opt_field(L, opts, "burns") != LUA_TNIL) o->burns = clamp_int(L, "burns", burns, 1, SJ_MAX_BURNS);
    lua_pop(L, 1);
    if (opt_field(L, opts, "param") != LUA_TNIL) {
        SjErr e = {0};
        if (sj_param_kind_parse(lua_tostring(L, -1), &o->param, "opts.param", &e) < 0)
            luaL_error(L, "optimize: %s", e.msg);
    }
    lua_pop(L, 1);
    if (opt_field(L, opts, "method") != LUA_TNIL) {
        if (!lua_isstring(L, -1)) luaL_error(L, "optimize: opts.method: expected a string");
        o->opt.method = lua_tostring(L, -1); /* opts keeps it alive */
    }
    lua_pop(L, 1);
    lua_Integer seed = opt_integer(L, opts, "seed", 1);
    if (seed < 0) luaL_error(L, "optimize: opts.seed: must be >= 0 (got %I)", seed);
    o->opt.seed = (uint64_t)seed;
    o->opt.max_evals = (long)opt_integer(L, opts, "evals", 0);
    if (opt_field(L, opts, "evals") != LUA_TNIL && o->opt.max_evals < 1)
        luaL_error(L, "optimize: opts.evals: must be >= 1 (got %d)", (int)o->opt.max_evals);
    lua_pop(L, 1);
    o->opt.max_time_s = opt_number(L, opts, "time", 0);
    lua_Integer th = opt_integer(L, opts, "threads", 0);
    if (opt_field(L, opts, "threads") != LUA_TNIL) o->opt.threads = clamp_int(L, "threads", th, 1, 256);
    lua_pop(L, 1);
    o->opt.batch = clamp_int(L, "batch", opt_integer(L, opts, "batch", 0), 0, 4096);
    o->opt.islands = clamp_int(L, "islands", opt_integer(L, opts, "islands", 1), 1, 256);
    o->opt.population = clamp_int(L, "population", opt_integer(L, opts, "population", 0), 0, 100000);
    o->opt.migrate_every =
        clamp_int(L, "migrate_every", opt_integer(L, opts, "migrate_every", 0), 0, 1000000);
    o->opt.stall_evals = (long)opt_integer(L, opts, "stall", 0);
    if (opt_field(L, opts, "polish") != LUA_TNIL) {
        if (!lua_isstring(L, -1)) luaL_error(L, "optimize: opts.polish: expected a string");
        o->opt.polish = lua_tostring(L, -1); /* opts keeps it alive */
    }
    lua_pop(L, 1);
    o->opt.polish_evals = (long)opt_integer(L, opts, "polish_evals", 0);
    o->horizon_s = opt_number(L, opts, "horizon", 0);
    o->burn_max_s = opt_number(L, opts, "burn_max", 0);
    o->burn_min_s = opt_number(L, opts, "burn_min", 0);
    o->throttle_min = opt_number(L, opts, "throttle_min", 0.1);
    if (!(o->throttle_min > 0 && o->throttle_min <= 1)) {
        char got[32];
        snprintf(got, sizeof got, "%g", sj_printable(o->throttle_min));
        luaL_error(L, "optimize: opts.throttle_min: must be in (0, 1] (got %s)", got);
    }
    o->search_rtol = opt_number(L, opts, "search_rtol", 0);
    o->required_range_m = opt_number(L, opts, "range", 0);
    if (opt_field(L, opts, "from_scenario") != LUA_TNIL) o->from_scenario = lua_toboolean(L, -1);
    lua_pop(L, 1);
    o->opt.progress_every = (long)opt_integer(L, opts, "progress_every", 0);
    if (o->opt.progress_every < 0)
        luaL_error(L, "optimize: opts.progress_every: must be >= 1 (got %d)",
                   (int)o->opt.progress_every);
}

/* objective, constraints and progress: the Lua functions among them are
 * kept as registry references in lo */
static void read_functions(lua_State *L, int opts, LOpt *lo, SjSchedOptions *o, LOptSpace *sp)
{
    int t = opt_field(L, opts, "objective");
    if (t == LUA_TFUNCTION) {
        o->objective = SJ_SOBJ_USER;
        lo->fn_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    } else {
        if (t == LUA_TSTRING) {
            const char *ob = lua_tostring(L, -1);
            if (!strcmp(ob, "fuel")) o->objective = SJ_SOBJ_FUEL;
            else if (strcmp(ob, "range"))
                luaL_error(L, "optimize: opts.objective: \"range\", \"fuel\" or a function "
                           "(got \"%s\")", ob);
        } else if (t != LUA_TNIL) {
            luaL_error(L, "optimize: opts.objective: \"range\", \"fuel\" or a function (got %s)",
                       luaL_typename(L, -1));
        }
        lua_pop(L, 1);
    }
    if (opt_field(L, opts, "constraints") != LUA_TNIL) {
        parse_constraints(L, -1, lo, sp->con, &o->ncon, sp->ucon);
        o->con = sp->con;
        o->user_ncon = lo->ncfn;
        o->user_con = sp->ucon;
    }
    lua_pop(L, 1);
    t = opt_field(L, opts, "progress");
    if (t == LUA_TFUNCTION) lo->progress_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    else if (t != LUA_TNIL)
        luaL_error(L, "optimize: opts.progress: expected a function (got %s)", luaL_typename(L, -1));
    else lua_pop(L, 1);
}

void lopt_read_options(lua_State *L, int opts, LOpt *lo, SjSchedOptions *o, LOptSpace *sp)
{
    if (opts) {
        check_known(L, opts);
        read_run_options(L, opts, o);
        read_functions(L, opts, lo, o, sp);
        lopt_read_objectives(L, opts, o, sp->ref);
    }
    lo->objective = o->objective;
    lo->unit = 1e6;
    if (o->objective == SJ_SOBJ_USER || lo->ncfn > 0) {
        o->user = lopt_user_fn;
        o->user_ud = lo;
    }
}

/* opts.target in the minimiser's units */
static void read_target(lua_State *L, int opts, const SjScenario *sc, const LOpt *lo,
                        SjSchedOptions *o)
{
    if (opt_field(L, opts, "target") != LUA_TNIL) {
        if (!lua_isnumber(L, -1)) luaL_error(L, "optimize: opts.target: expected a number");
        double tv = lua_tonumber(L, -1);
        if (o->objective == SJ_SOBJ_RANGE) {
            if (!(tv > 0)) luaL_error(L, "optimize: opts.target: a range > 0 m (got %f)", tv);
            o->opt.target = lo->unit / tv;
        } else if (o->objective == SJ_SOBJ_FUEL) {
            o->opt.target = tv / sc->vehicle.fuel;
        } else {
            o->opt.target = tv;
        }
    }
    lua_pop(L, 1);
}

void lopt_read_box(lua_State *L, int opts, const SjScenario *sc, LOpt *lo, SjSchedOptions *o,
                   LOptSpace *sp)
{
    SjErr err = {0};
    if (opts && opt_field(L, opts, "bounds") != LUA_TNIL) {
        SjParam p;
        if (sj_sched_param(sc, o, &p, &err) < 0) luaL_error(L, "optimize: %s", err.msg);
        parse_bounds(L, -1, &p);
        memcpy(sp->lower, p.lower, sizeof(double) * (size_t)p.dim);
        memcpy(sp->upper, p.upper, sizeof(double) * (size_t)p.dim);
        o->lower = sp->lower;
        o->upper = sp->upper;
        /* fix the derived numbers so the box matches the parameterisation */
        o->horizon_s = p.horizon_s;
        o->burn_max_s = p.burn_max_s;
        o->burn_min_s = p.burn_min_s;
        o->throttle_min = p.throttle_min;
        o->burns = p.burns;
    }
    if (opts) {
        lua_pop(L, 1);
        read_target(L, opts, sc, lo, o);
    }
    /* the parameterisation of the run, for progress tables */
    if (sj_sched_param(sc, o, &lo->param, &err) < 0) luaL_error(L, "optimize: %s", err.msg);
    if (o->lower) {
        memcpy(lo->param.lower, o->lower, sizeof(double) * (size_t)lo->param.dim);
        memcpy(lo->param.upper, o->upper, sizeof(double) * (size_t)lo->param.dim);
    }
}

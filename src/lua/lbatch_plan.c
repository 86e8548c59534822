/* Plan tables -> SjPlan: the base, one of grid / montecarlo / sample /
 * points, outputs, events, what a point runs; and the plan's hash, over a
 * canonical text of the whole table (keys sorted, numbers exact) with the
 * base scenario in full. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "lbatch.h"

static const char *const default_outputs[] = {"range", "duration", "fuel_used", "H_min", "H_max",
                                              "V_max", "theta_max", "Q", "q_max", NULL};

static int plan_error(lua_State *L, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    lua_pushstring(L, "plan: ");
    lua_pushvfstring(L, fmt, ap);
    va_end(ap);
    lua_concat(L, 2);
    return lua_error(L);
}

static int plan_gc(lua_State *L)
{
    LPlan *lp = luaL_checkudata(L, 1, SJL_PLAN);
    free(lp->values);
    lp->values = NULL;
    return 0;
}

LPlan *sjl_checkplan(lua_State *L, int idx)
{
    return luaL_checkudata(L, idx, SJL_PLAN);
}

void sjl_plan_pushfn(lua_State *L, int plan_idx)
{
    lua_getiuservalue(L, plan_idx, 1);
}

uint64_t sjl_fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 1099511628211ULL;
    return h;
}

/* {==== canonical text for the hash ====} */

typedef struct Canon {
    uint64_t h;
} Canon;

static void canon_str(Canon *c, const char *s, size_t n)
{
    char len[24];
    int k = snprintf(len, sizeof len, "%zu:", n);
    c->h = sjl_fnv1a(c->h, len, (size_t)k);
    c->h = sjl_fnv1a(c->h, s, n);
}

static void canon_value(lua_State *L, int idx, Canon *c, int depth);

typedef struct KeyText {
    char *text;
    int slot;
} KeyText;

static int cmp_key(const void *a, const void *b)
{
    return strcmp(((const KeyText *)a)->text, ((const KeyText *)b)->text);
}

/* a key's canonical text (numbers and strings only) */
static char *key_text(lua_State *L, int idx)
{
    char buf[64];
    const char *s;
    size_t n;
    if (lua_type(L, idx) == LUA_TNUMBER) {
        if (lua_isinteger(L, idx)) snprintf(buf, sizeof buf, "i%020lld", (long long)lua_tointeger(L, idx) + (1LL << 62));
        else snprintf(buf, sizeof buf, "f%a", lua_tonumber(L, idx));
        s = buf;
        n = strlen(buf);
    } else if (lua_type(L, idx) == LUA_TSTRING) {
        s = lua_tolstring(L, idx, &n);
    } else {
        s = luaL_typename(L, idx);
        n = strlen(s);
    }
    char *t = malloc(n + 2);
    if (!t) return NULL;
    t[0] = lua_type(L, idx) == LUA_TSTRING ? 's' : 'n';
    memcpy(t + 1, s, n);
    t[n + 1] = 0;
    return t;
}

static void canon_table(lua_State *L, int idx, Canon *c, int depth)
{
    idx = lua_absindex(L, idx);
    lua_newtable(L); /* keys by slot */
    int keys = lua_gettop(L), n = 0;
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        lua_pushvalue(L, -1);
        lua_rawseti(L, keys, ++n);
    }
    KeyText *kt = calloc((size_t)n + 1, sizeof *kt);
    if (!kt) luaL_error(L, "plan: out of memory");
    for (int i = 0; i < n; i++) {
        lua_rawgeti(L, keys, i + 1);
        kt[i].text = key_text(L, -1);
        kt[i].slot = i + 1;
        lua_pop(L, 1);
    }
    qsort(kt, (size_t)n, sizeof *kt, cmp_key);
    canon_str(c, "{", 1);
    for (int i = 0; i < n; i++) {
        canon_str(c, kt[i].text ? kt[i].text : "?", kt[i].text ? strlen(kt[i].text) : 1);
        lua_rawgeti(L, keys, kt[i].slot);
        lua_gettable(L, idx);
        canon_value(L, -1, c, depth + 1);
        lua_pop(L, 1);
        free(kt[i].text);
    }
    canon_str(c, "}", 1);
    free(kt);
    lua_pop(L, 1);
}

static int dump_writer(lua_State *L, const void *p, size_t sz, void *ud)
{
    (void)L;
    Canon *c = ud;
    c->h = sjl_fnv1a(c->h, p, sz);
    return 0;
}

static void canon_value(lua_State *L, int idx, Canon *c, int depth)
{
    char buf[64];
    if (depth > 32) luaL_error(L, "plan: nested too deeply (a cycle?)");
    switch (lua_type(L, idx)) {
    case LUA_TNUMBER:
        if (lua_isinteger(L, idx)) snprintf(buf, sizeof buf, "i%lld", (long long)lua_tointeger(L, idx));
        else snprintf(buf, sizeof buf, "f%a", lua_tonumber(L, idx));
        canon_str(c, buf, strlen(buf));
        break;
    case LUA_TSTRING: {
        size_t n;
        const char *s = lua_tolstring(L, idx, &n);
        canon_str(c, "s", 1);
        canon_str(c, s, n);
        break;
    }
    case LUA_TBOOLEAN:
        canon_str(c, lua_toboolean(L, idx) ? "true" : "false", lua_toboolean(L, idx) ? 4 : 5);
        break;
    case LUA_TTABLE:
        if (luaL_getmetafield(L, idx, "__name") != LUA_TNIL) {
            /* a scenario object: its full text */
            lua_pop(L, 1);
            const char *s = luaL_tolstring(L, idx, NULL);
            canon_str(c, s, strlen(s));
            lua_pop(L, 1);
        } else {
            canon_table(L, idx, c, depth);
        }
        break;
    case LUA_TFUNCTION:
        canon_str(c, "fn", 2);
        lua_pushvalue(L, idx);
        if (!lua_iscfunction(L, -1)) lua_dump(L, dump_writer, c, 1);
        lua_pop(L, 1);
        break;
    default:
        canon_str(c, luaL_typename(L, idx), strlen(luaL_typename(L, idx)));
    }
}

/* {==== reading ====} */

static void check_keys(lua_State *L, int idx, const char *what, const char *const *known)
{
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING) plan_error(L, "%s: keys must be names", what);
        const char *k = lua_tostring(L, -1);
        int ok = 0;
        for (int i = 0; known[i]; i++) ok |= !strcmp(k, known[i]);
        if (!ok) {
            luaL_Buffer b;
            luaL_buffinit(L, &b);
            for (int i = 0; known[i]; i++) {
                if (i) luaL_addstring(&b, ", ");
                luaL_addstring(&b, known[i]);
            }
            luaL_pushresult(&b);
            plan_error(L, "%s: unknown key \"%s\" (known: %s)", what, k, lua_tostring(L, -1));
        }
    }
}

/* pushes the base scenario object (a preset name, a file path, a table) */
static void read_base(lua_State *L, int plan, LPlan *lp)
{
    int t = lua_getfield(L, plan, "base");
    if (t == LUA_TSTRING) {
        const char *s = lua_tostring(L, -1);
        size_t n = strlen(s);
        int is_file = strchr(s, '/') || (n > 4 && !strcmp(s + n - 4, ".lua"));
        lua_getfield(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
        lua_getfield(L, -1, "skipjet");
        lua_getfield(L, -1, is_file ? "load" : "preset");
        lua_pushvalue(L, -4);
        if (lua_pcall(L, 1, 1, 0) != LUA_OK) plan_error(L, "base: %s", lua_tostring(L, -1));
        lua_replace(L, -4);
        lua_pop(L, 2);
    } else if (t == LUA_TTABLE) {
        if (sjl_toscenario_msg(L, -1, &lp->p.base)) plan_error(L, "base: %s", lua_tostring(L, -1));
        sjl_pushscenario_from(L, -1);
        lua_remove(L, -2);
    } else {
        plan_error(L, "base: expected a preset name, a scenario table or a scenario file's path (got %s)",
                   luaL_typename(L, -1));
    }
    sjl_checkscenario(L, -1, &lp->p.base);
}

static double number_at(lua_State *L, int idx, lua_Integer i, const char *what)
{
    lua_rawgeti(L, idx, i);
    if (lua_type(L, -1) != LUA_TNUMBER)
        plan_error(L, "%s: value %d must be a number (got %s)", what, (int)i, luaL_typename(L, -1));
    double v = lua_tonumber(L, -1);
    lua_pop(L, 1);
    return v;
}

/* sorted keys of the map at idx, pushed as a list */
static void push_sorted_keys(lua_State *L, int idx, const char *what)
{
    idx = lua_absindex(L, idx);
    lua_newtable(L);
    int n = 0;
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING) plan_error(L, "%s: keys must be field paths", what);
        lua_pushvalue(L, -1);
        lua_rawseti(L, -3, ++n);
    }
    lua_getglobal(L, "table");
    if (lua_istable(L, -1)) {
        lua_getfield(L, -1, "sort");
        lua_pushvalue(L, -3);
        lua_call(L, 1, 0);
    }
    lua_pop(L, 1);
}

static double *take_values(lua_State *L, LPlan *lp, size_t n)
{
    /* plan values live in one array allocated up front (see count_values) */
    (void)L;
    double *v = lp->values + lp->nvalues;
    lp->nvalues += n;
    return v;
}

static void add_input_or_raise(lua_State *L, int rc, const char *what, const SjErr *e)
{
    if (rc) plan_error(L, "%s: %s", what, e->msg);
}

static void read_grid(lua_State *L, int g, LPlan *lp)
{
    SjErr e = {0};
    if (lua_rawlen(L, g) > 0) {
        for (lua_Integer a = 1; a <= (lua_Integer)lua_rawlen(L, g); a++) {
            lua_rawgeti(L, g, a);
            int ax = lua_gettop(L);
            if (!lua_istable(L, ax) || lua_rawgeti(L, ax, 1) != LUA_TSTRING || lua_rawgeti(L, ax, 2) != LUA_TTABLE)
                plan_error(L, "grid: axis %d: expected {path, {values...}}", (int)a);
            const char *path = lua_tostring(L, -2);
            lua_Integer n = (lua_Integer)lua_rawlen(L, -1);
            double *v = take_values(L, lp, (size_t)n);
            for (lua_Integer k = 1; k <= n; k++) v[k - 1] = number_at(L, -1, k, path);
            add_input_or_raise(L, sj_plan_add_axis(&lp->p, path, v, (long)n, &e), "grid", &e);
            lua_settop(L, ax - 1);
        }
        return;
    }
    push_sorted_keys(L, g, "grid");
    int keys = lua_gettop(L);
    for (lua_Integer a = 1; a <= (lua_Integer)lua_rawlen(L, keys); a++) {
        lua_rawgeti(L, keys, a);
        const char *path = lua_tostring(L, -1);
        if (lua_gettable(L, g) != LUA_TTABLE) plan_error(L, "grid[\"%s\"]: expected a list of values", path);
        lua_rawgeti(L, keys, a);
        path = lua_tostring(L, -1);
        lua_Integer n = (lua_Integer)lua_rawlen(L, -2);
        double *v = take_values(L, lp, (size_t)n);
        for (lua_Integer k = 1; k <= n; k++) v[k - 1] = number_at(L, -2, k, path);
        add_input_or_raise(L, sj_plan_add_axis(&lp->p, path, v, (long)n, &e), "grid", &e);
        lua_pop(L, 2);
    }
    lua_pop(L, 1);
}

/* {"normal", sd}, {"uniform", lo, hi}, {"truncnormal", sd, lo, hi}; relative = true */
static void read_dist(lua_State *L, int spec, const char *what, const char *path, SjDist *d)
{
    memset(d, 0, sizeof *d);
    if (!lua_istable(L, spec) || lua_rawgeti(L, spec, 1) != LUA_TSTRING)
        plan_error(L, "%s[\"%s\"]: expected {\"normal\", sd}, {\"uniform\", lo, hi} or {\"truncnormal\", sd, lo, hi}",
                   what, path);
    int k = sj_dist_parse(lua_tostring(L, -1));
    if (k < 0) plan_error(L, "%s[\"%s\"]: unknown distribution \"%s\" (normal, uniform, truncnormal)", what, path,
                          lua_tostring(L, -1));
    lua_pop(L, 1);
    d->kind = k;
    char label[96];
    snprintf(label, sizeof label, "%s[\"%s\"]", what, path);
    int want = k == SJ_DIST_NORMAL ? 2 : k == SJ_DIST_UNIFORM ? 3 : 4;
    if ((int)lua_rawlen(L, spec) != want)
        plan_error(L, "%s: %s takes %d parameter%s (got %d)", label, sj_dist_name(k), want - 1, want > 2 ? "s" : "",
                   (int)lua_rawlen(L, spec) - 1);
    if (k == SJ_DIST_UNIFORM) {
        d->lo = number_at(L, spec, 2, label);
        d->hi = number_at(L, spec, 3, label);
    } else {
        d->sd = number_at(L, spec, 2, label);
        if (k == SJ_DIST_TRUNCNORMAL) d->lo = number_at(L, spec, 3, label), d->hi = number_at(L, spec, 4, label);
    }
    lua_getfield(L, spec, "relative");
    d->relative = lua_toboolean(L, -1);
    lua_pop(L, 1);
}

static long read_count(lua_State *L, int t, const char *key, const char *what)
{
    lua_getfield(L, t, key);
    if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > SJ_PLAN_MAX_POINTS)
        plan_error(L, "%s.%s: an integer in 1 .. %d required (got %s)", what, key, (int)SJ_PLAN_MAX_POINTS,
                   luaL_tolstring(L, -1, NULL));
    long n = (long)lua_tointeger(L, -1);
    lua_pop(L, 1);
    return n;
}

static void read_seed_design(lua_State *L, int t, const char *what, SjPlan *p, SjDesign def)
{
    lua_getfield(L, t, "seed");
    if (!lua_isnil(L, -1) && !lua_isinteger(L, -1)) plan_error(L, "%s.seed: an integer required", what);
    p->seed = lua_isnil(L, -1) ? 1 : (uint64_t)lua_tointeger(L, -1);
    lua_pop(L, 1);
    lua_getfield(L, t, "design");
    p->design = def;
    if (!lua_isnil(L, -1)) {
        int d = lua_type(L, -1) == LUA_TSTRING ? sj_design_parse(lua_tostring(L, -1)) : -1;
        if (d < 0) plan_error(L, "%s.design: \"lhs\", \"sobol\" or \"random\" (got %s)", what, luaL_tolstring(L, -1, NULL));
        p->design = d;
    }
    lua_pop(L, 1);
    p->kind = SJ_PLAN_DESIGN;
}

/* A Monte Carlo dispersion or a sample range of the entry at value for
 * path; what names the table ("montecarlo.dispersions"). */
typedef void (*EntryFn)(lua_State *L, const char *what, const char *path, int value, LPlan *lp);

/* form[field] (a table by field path, at least one entry), entry by entry
 * in path order: fn for each; form_name.field names it in errors */
static void read_entries(lua_State *L, int form, const char *form_name, const char *field, LPlan *lp,
                         EntryFn fn)
{
    char what[64];
    snprintf(what, sizeof what, "%s.%s", form_name, field);
    if (lua_getfield(L, form, field) != LUA_TTABLE) plan_error(L, "%s: a table required", what);
    int tbl = lua_gettop(L);
    push_sorted_keys(L, tbl, what);
    int keys = lua_gettop(L);
    if (lua_rawlen(L, keys) == 0) plan_error(L, "%s: none given", what);
    for (lua_Integer a = 1; a <= (lua_Integer)lua_rawlen(L, keys); a++) {
        lua_rawgeti(L, keys, a);
        const char *path = lua_tostring(L, -1);
        lua_pushvalue(L, -1);
        lua_gettable(L, tbl);
        fn(L, what, path, lua_gettop(L), lp);
        lua_pop(L, 2);
    }
    lua_pop(L, 2);
}

static void add_dispersion(lua_State *L, const char *what, const char *path, int value, LPlan *lp)
{
    SjDist d;
    read_dist(L, value, what, path, &d);
    SjErr e = {0};
    if (sj_plan_add_dispersion(&lp->p, path, &d, what, &e))
        plan_error(L, "%s%s", strncmp(e.msg, "montecarlo", 10) ? "montecarlo.dispersions: " : "", e.msg);
}

static void read_montecarlo(lua_State *L, int mc, LPlan *lp)
{
    static const char *const known[] = {"samples", "seed", "design", "dispersions", NULL};
    check_keys(L, mc, "montecarlo", known);
    lp->p.n = read_count(L, mc, "samples", "montecarlo");
    read_seed_design(L, mc, "montecarlo", &lp->p, SJ_DESIGN_RANDOM);
    read_entries(L, mc, "montecarlo", "dispersions", lp, add_dispersion);
}

static void add_range(lua_State *L, const char *what, const char *path, int value, LPlan *lp)
{
    char label[96];
    snprintf(label, sizeof label, "%s[\"%s\"]", what, path);
    if (!lua_istable(L, value) || lua_rawlen(L, value) != 2) plan_error(L, "%s: expected {lo, hi}", label);
    SjDist d = {SJ_DIST_UNIFORM, 0, number_at(L, value, 1, label), number_at(L, value, 2, label), 0};
    SjErr e = {0};
    if (sj_plan_add_dispersion(&lp->p, path, &d, what, &e)) plan_error(L, "%s", e.msg);
}

static void read_sample(lua_State *L, int st, LPlan *lp)
{
    static const char *const known[] = {"n", "seed", "design", "ranges", NULL};
    check_keys(L, st, "sample", known);
    lp->p.n = read_count(L, st, "n", "sample");
    read_seed_design(L, st, "sample", &lp->p, SJ_DESIGN_LHS);
    read_entries(L, st, "sample", "ranges", lp, add_range);
}

/* points = {inputs = {paths...}, values = {{...}, ...}} */
static void read_points(lua_State *L, int pt, LPlan *lp)
{
    static const char *const known[] = {"inputs", "values", NULL};
    check_keys(L, pt, "points", known);
    if (lua_getfield(L, pt, "inputs") != LUA_TTABLE || lua_rawlen(L, -1) == 0)
        plan_error(L, "points.inputs: a list of field paths required");
    int ins = lua_gettop(L);
    if (lua_getfield(L, pt, "values") != LUA_TTABLE || lua_rawlen(L, -1) == 0)
        plan_error(L, "points.values: a list of rows required");
    int vals = lua_gettop(L);
    int ni = (int)lua_rawlen(L, ins);
    long n = (long)lua_rawlen(L, vals);
    double *v = take_values(L, lp, (size_t)n * (size_t)ni);
    static const double none = 0;
    for (int j = 0; j < ni; j++) {
        if (lua_rawgeti(L, ins, j + 1) != LUA_TSTRING) plan_error(L, "points.inputs[%d]: a field path required", j + 1);
        SjErr e = {0};
        if (sj_plan_add_axis(&lp->p, lua_tostring(L, -1), &none, 1, &e)) plan_error(L, "points.inputs: %s", e.msg);
        lua_pop(L, 1);
    }
    for (long i = 0; i < n; i++) {
        lua_rawgeti(L, vals, i + 1);
        char label[48];
        snprintf(label, sizeof label, "points.values[%ld]", i + 1);
        if (!lua_istable(L, -1) || (int)lua_rawlen(L, -1) != ni) plan_error(L, "%s: expected %d numbers", label, ni);
        for (int j = 0; j < ni; j++) v[i * ni + j] = number_at(L, -1, j + 1, label);
        lua_pop(L, 1);
    }
    lp->p.kind = SJ_PLAN_LIST;
    lp->p.list = v;
    lp->p.n = n;
    lua_pop(L, 2);
}

/* room for every grid value and point of the plan, counted before reading */
static size_t count_values(lua_State *L, int plan)
{
    size_t n = 0;
    if (lua_getfield(L, plan, "grid") == LUA_TTABLE) {
        lua_pushnil(L);
        while (lua_next(L, -2)) {
            if (lua_istable(L, -1)) {
                if (lua_rawgeti(L, -1, 2) == LUA_TTABLE) n += lua_rawlen(L, -1);
                lua_pop(L, 1);
                n += lua_rawlen(L, -1);
            }
            lua_pop(L, 1);
        }
    }
    lua_pop(L, 1);
    if (lua_getfield(L, plan, "points") == LUA_TTABLE) {
        size_t ni = lua_getfield(L, -1, "inputs") == LUA_TTABLE ? lua_rawlen(L, -1) : 0;
        size_t nv = lua_getfield(L, -2, "values") == LUA_TTABLE ? lua_rawlen(L, -1) : 0;
        n += ni * nv;
        lua_pop(L, 2);
    }
    lua_pop(L, 1);
    return n;
}

static void read_run(lua_State *L, int plan, int ud, LPlan *lp)
{
    int t = lua_getfield(L, plan, "run");
    if (t == LUA_TFUNCTION) {
        lp->p.run = SJ_RUN_USER;
        lp->has_fn = 1;
        lua_setiuservalue(L, ud, 1);
        return;
    }
    if (t == LUA_TNIL || (t == LUA_TSTRING && !strcmp(lua_tostring(L, -1), "flight"))) lp->p.run = SJ_RUN_FLIGHT;
    else if (t == LUA_TSTRING && !strcmp(lua_tostring(L, -1), "optimize")) lp->p.run = SJ_RUN_OPTIMIZE;
    else plan_error(L, "run: \"flight\", \"optimize\" or a function (got %s)", luaL_tolstring(L, -1, NULL));
    lua_pop(L, 1);
    int has_opts = lua_getfield(L, plan, "optimize") != LUA_TNIL;
    if (has_opts && lp->p.run != SJ_RUN_OPTIMIZE) plan_error(L, "optimize: options given but run is not \"optimize\"");
    if (lp->p.run == SJ_RUN_OPTIMIZE) {
        if (has_opts && !lua_istable(L, -1)) plan_error(L, "optimize: a table of sj.optimize options required");
        LOpt lo;
        memset(&lo, 0, sizeof lo);
        lo.L = L;
        lo.fn_ref = lo.progress_ref = LUA_NOREF;
        int opts = has_opts ? lua_gettop(L) : 0;
        lopt_read_options(L, opts, &lo, &lp->p.opt, &lp->opt_space);
        if (lp->p.opt.user || lo.fn_ref != LUA_NOREF || lo.progress_ref != LUA_NOREF || lo.ncfn > 0) {
            lopt_release(L, &lo);
            plan_error(L, "optimize: a batch point's optimisation cannot call Lua functions (objective, "
                          "constraints or progress)");
        }
        lopt_read_box(L, opts, &lp->p.base, &lo, &lp->p.opt, &lp->opt_space);
    }
    lua_pop(L, 1);
}

static void read_outputs(lua_State *L, int plan, LPlan *lp)
{
    SjErr e = {0};
    int t = lua_getfield(L, plan, "outputs");
    if (t == LUA_TNIL) {
        for (int k = 0; default_outputs[k]; k++)
            if (sj_plan_add_output(&lp->p, default_outputs[k], &e)) plan_error(L, "%s", e.msg);
    } else if (t == LUA_TTABLE && lua_rawlen(L, -1) > 0) {
        for (lua_Integer k = 1; k <= (lua_Integer)lua_rawlen(L, -1); k++) {
            if (lua_rawgeti(L, -1, k) != LUA_TSTRING) plan_error(L, "outputs[%d]: a name required", (int)k);
            if (sj_plan_add_output(&lp->p, lua_tostring(L, -1), &e)) plan_error(L, "%s", e.msg);
            lua_pop(L, 1);
        }
    } else {
        plan_error(L, "outputs: a list of summary field names required");
    }
    lua_pop(L, 1);
    t = lua_getfield(L, plan, "events");
    if (t == LUA_TTABLE) {
        for (lua_Integer k = 1; k <= (lua_Integer)lua_rawlen(L, -1); k++) {
            if (lua_rawgeti(L, -1, k) != LUA_TSTRING) plan_error(L, "events[%d]: a string \"OUTPUT OP NUMBER\" required", (int)k);
            if (sj_plan_add_event(&lp->p, lua_tostring(L, -1), &e)) plan_error(L, "%s", e.msg);
            lua_pop(L, 1);
        }
    } else if (t != LUA_TNIL) {
        plan_error(L, "events: a list of strings such as \"range < 5500e3\" required");
    }
    lua_pop(L, 1);
}

LPlan *sjl_toplan(lua_State *L, int idx, const char *extra, size_t len)
{
    static const char *const known[] = {"base", "grid", "montecarlo", "sample", "points", "outputs",
                                        "events", "run", "optimize", "name", NULL};
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx)) plan_error(L, "expected a table (got %s)", luaL_typename(L, idx));
    check_keys(L, idx, "plan", known);
    LPlan *lp = lua_newuserdatauv(L, sizeof *lp, 1);
    memset(lp, 0, sizeof *lp);
    luaL_setmetatable(L, SJL_PLAN);
    int ud = lua_gettop(L);
    read_base(L, idx, lp);
    int base = lua_gettop(L);
    SjScenario b = lp->p.base;
    sj_plan_init(&lp->p, &b);
    size_t nv = count_values(L, idx);
    lp->values = malloc((nv ? nv : 1) * sizeof *lp->values);
    if (!lp->values) plan_error(L, "out of memory for %zu values", nv);
    read_run(L, idx, ud, lp);
    int forms = 0;
    const char *form = NULL;
    static const char *const kinds[] = {"grid", "montecarlo", "sample", "points", NULL};
    for (int k = 0; kinds[k]; k++) {
        if (lua_getfield(L, idx, kinds[k]) != LUA_TNIL) {
            if (!lua_istable(L, -1)) plan_error(L, "%s: a table required", kinds[k]);
            forms++;
            form = kinds[k];
            int t = lua_gettop(L);
            if (k == 0) read_grid(L, t, lp);
            else if (k == 1) read_montecarlo(L, t, lp);
            else if (k == 2) read_sample(L, t, lp);
            else read_points(L, t, lp);
        }
        lua_pop(L, 1);
    }
    if (forms != 1)
        plan_error(L, forms ? "give one of grid, montecarlo, sample, points (got more, the last %s)"
                            : "give one of grid, montecarlo, sample, points%s",
                   forms ? form : "");
    read_outputs(L, idx, lp);
    SjErr e = {0};
    if (sj_plan_finish(&lp->p, &e)) plan_error(L, "%s", e.msg);
    /* the hash: version, the plan with its base in full, extra text */
    Canon c = {1469598103934665603ULL};
    canon_str(&c, "skipjet-plan-1 " SKIPJET_VERSION, strlen("skipjet-plan-1 " SKIPJET_VERSION));
    lua_pushvalue(L, base);
    canon_value(L, -1, &c, 0);
    lua_pop(L, 1);
    canon_value(L, idx, &c, 0);
    if (extra) canon_str(&c, extra, len);
    lp->hash = c.h;
    snprintf(lp->hash_hex, sizeof lp->hash_hex, "%016llx", (unsigned long long)c.h);
    lua_settop(L, ud);
    return lp;
}

const SjPlan *sjl_pushplan_from(lua_State *L, int idx)
{
    return &sjl_toplan(L, idx, NULL, 0)->p;
}

void sjl_open_plan_type(lua_State *L)
{
    if (luaL_newmetatable(L, SJL_PLAN)) {
        lua_pushcfunction(L, plan_gc);
        lua_setfield(L, -2, "__gc");
        lua_pushliteral(L, "skipjet.Plan");
        lua_setfield(L, -2, "__name");
    }
    lua_pop(L, 1);
}

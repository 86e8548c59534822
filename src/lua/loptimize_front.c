/* sj.optimize's multi-objective parts: opts.objectives and opts.ref in,
 * r.front out (its points sorted by the first objective, each with its
 * values, summary, scenario and x), and how a front draws itself for
 * sj.plot (the __sjplot metamethod: the points, objective against
 * objective, and the knee as a series of its own). */
#include <stdlib.h>
#include <string.h>

#include "earth.h"
#include "loptimize.h"

#define FRONT_META "skipjet.Front"

/* quantities where larger is better when no sense is given */
static int default_maximise(const char *name)
{
    return !strcmp(name, "range") || !strcmp(name, "range_basic") ||
           !strcmp(name, "range_descent") || !strcmp(name, "mean_speed");
}

static void parse_one(lua_State *L, int idx, int i, SjSchedObjQty *q)
{
    idx = lua_absindex(L, idx);
    const char *name = NULL, *sense = NULL;
    if (lua_type(L, idx) == LUA_TSTRING) {
        name = lua_tostring(L, idx);
    } else if (lua_istable(L, idx)) {
        lua_rawgeti(L, idx, 1);
        lua_rawgeti(L, idx, 2);
        name = lua_tostring(L, -2);
        sense = lua_tostring(L, -1);
        lua_pop(L, 2); /* the strings stay alive in the table */
    }
    if (!name)
        luaL_error(L, "optimize: opts.objectives[%d]: expected a quantity name or {name, "
                   "\"max\"|\"min\"} (got %s)", i, luaL_typename(L, idx));
    int qty = sj_summary_find(name);
    if (!sj_summary_is_quantity(qty))
        luaL_error(L, "optimize: opts.objectives[%d]: '%s' is not a summary quantity (range, Q, "
                   "q_max, heat_rate_max, fuel_used, duration, burn_time, H_min, H_max, V_max, "
                   "mean_speed, ...)", i, name);
    q->qty = qty;
    q->maximise = default_maximise(name);
    if (sense) {
        if (!strcmp(sense, "max")) q->maximise = 1;
        else if (!strcmp(sense, "min")) q->maximise = 0;
        else luaL_error(L, "optimize: opts.objectives[%d]: sense \"max\" or \"min\" (got \"%s\")",
                        i, sense);
    }
}

static void parse_ref(lua_State *L, int idx, const SjSchedOptions *o, double *ref)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx))
        luaL_error(L, "optimize: opts.ref: expected a table of %d values (got %s)", o->nobj,
                   luaL_typename(L, idx));
    for (int k = 0; k < o->nobj; k++) {
        const char *name = sj_summary_name(o->objs[k].qty);
        if (lua_getfield(L, idx, name) == LUA_TNIL) {
            lua_pop(L, 1);
            lua_rawgeti(L, idx, k + 1);
        }
        if (!lua_isnumber(L, -1))
            luaL_error(L, "optimize: opts.ref.%s: expected a number (got %s)", name,
                       luaL_typename(L, -1));
        double scale = sj_summary_is_angle(o->objs[k].qty) ? SJ_DEG : 1;
        ref[k] = lua_tonumber(L, -1) * scale;
        lua_pop(L, 1);
    }
}

void lopt_read_objectives(lua_State *L, int opts, SjSchedOptions *o, double *ref)
{
    if (lua_getfield(L, opts, "objectives") == LUA_TNIL) {
        lua_pop(L, 1);
        if (lua_getfield(L, opts, "ref") != LUA_TNIL)
            luaL_error(L, "optimize: opts.ref: only with opts.objectives");
        lua_pop(L, 1);
        return;
    }
    int t = lua_gettop(L);
    if (!lua_istable(L, t))
        luaL_error(L, "optimize: opts.objectives: expected a list of 2 or 3 quantities (got %s)",
                   luaL_typename(L, t));
    lua_Integer n = (lua_Integer)lua_rawlen(L, t);
    if (n < 2 || n > SJ_OPT_MAX_OBJECTIVES)
        luaL_error(L, "optimize: opts.objectives: give 2 or 3 quantities (got %I)", n);
    o->nobj = (int)n;
    for (int i = 0; i < o->nobj; i++) {
        lua_rawgeti(L, t, i + 1);
        parse_one(L, -1, i + 1, &o->objs[i]);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    if (lua_getfield(L, opts, "ref") != LUA_TNIL) {
        parse_ref(L, -1, o, ref);
        o->front_ref = ref;
    }
    lua_pop(L, 1);
}

static double user_scale(const SjSchedFront *f, int k)
{
    return sj_summary_is_angle(f->obj[k].qty) ? 1 / SJ_DEG : 1;
}

static void push_values(lua_State *L, const SjSchedFront *f, const double *v)
{
    lua_createtable(L, 0, f->nobj);
    for (int k = 0; k < f->nobj; k++) {
        lua_pushnumber(L, v[k] * user_scale(f, k));
        lua_setfield(L, -2, sj_summary_name(f->obj[k].qty));
    }
}

static const SjSchedFront *sort_front;
static int cmp_first(const void *a, const void *b)
{
    const SjSchedFront *f = sort_front;
    double va = f->values[*(const int *)a * f->nobj], vb = f->values[*(const int *)b * f->nobj];
    return va < vb ? -1 : va > vb;
}

/* one point: values, summary, scenario (sc_idx with the schedule), x */
static void push_front_point(lua_State *L, int sc_idx, const SjSchedFront *f, int i)
{
    lua_createtable(L, 0, 4);
    push_values(L, f, f->values + i * f->nobj);
    lua_setfield(L, -2, "values");
    SjTrajectory tr;
    sj_traj_init(&tr);
    tr.sum = f->summary[i];
    sjl_pushsummary(L, &tr);
    lua_setfield(L, -2, "summary");
    sjl_pushscenario_from(L, sc_idx);
    sjl_pushschedule(L, &f->schedule[i]);
    lua_setfield(L, -2, "schedule");
    lua_setfield(L, -2, "scenario");
    lua_createtable(L, f->dim, 0);
    for (int d = 0; d < f->dim; d++) {
        lua_pushnumber(L, f->x[i * f->dim + d]);
        lua_rawseti(L, -2, d + 1);
    }
    lua_setfield(L, -2, "x");
}

static int front_plot(lua_State *L);

void lopt_push_front(lua_State *L, int R, int sc_idx, const SjSchedFront *f)
{
    if (f->nobj < 2) return;
    int n = f->n;
    int *order = lua_newuserdatauv(L, sizeof(int) * (size_t)(n > 0 ? n : 1), 0);
    for (int i = 0; i < n; i++) order[i] = i;
    sort_front = f;
    qsort(order, (size_t)n, sizeof *order, cmp_first);
    lua_createtable(L, 0, 8);
    lua_createtable(L, f->nobj, 0);
    for (int k = 0; k < f->nobj; k++) {
        lua_createtable(L, 0, 2);
        lua_pushstring(L, sj_summary_name(f->obj[k].qty));
        lua_setfield(L, -2, "name");
        lua_pushstring(L, f->obj[k].maximise ? "max" : "min");
        lua_setfield(L, -2, "sense");
        lua_rawseti(L, -2, k + 1);
    }
    lua_setfield(L, -2, "objectives");
    push_values(L, f, f->ref);
    lua_setfield(L, -2, "ref");
    lua_pushboolean(L, f->ref_given);
    lua_setfield(L, -2, "ref_given");
    lua_pushnumber(L, f->hypervolume);
    lua_setfield(L, -2, "hypervolume");
    lua_createtable(L, n, 0);
    for (int j = 0; j < n; j++) {
        push_front_point(L, sc_idx, f, order[j]);
        lua_rawseti(L, -2, j + 1);
        if (order[j] == f->knee) {
            lua_pushinteger(L, j + 1);
            lua_setfield(L, -3, "knee");
        }
    }
    lua_setfield(L, -2, "points");
    if (luaL_newmetatable(L, FRONT_META)) {
        lua_pushcfunction(L, front_plot);
        lua_setfield(L, -2, "__sjplot");
    }
    lua_setmetatable(L, -2);
    lua_setfield(L, R, "front");
    lua_pop(L, 1); /* order */
}

/* columns {name = {...}} of the points in list (indices 1..n, or the knee) */
static void push_columns(lua_State *L, int F, int nobj, int only)
{
    lua_getfield(L, F, "points");
    int P = lua_gettop(L);
    lua_Integer n = (lua_Integer)lua_rawlen(L, P);
    lua_createtable(L, 0, nobj);
    int C = lua_gettop(L);
    lua_getfield(L, F, "objectives");
    int O = lua_gettop(L);
    for (int k = 1; k <= nobj; k++) {
        lua_rawgeti(L, O, k);
        lua_getfield(L, -1, "name");
        const char *name = lua_tostring(L, -1);
        lua_createtable(L, (int)n, 0);
        int row = 0;
        for (lua_Integer i = 1; i <= n; i++) {
            if (only > 0 && i != only) continue;
            lua_rawgeti(L, P, i);
            lua_getfield(L, -1, "values");
            lua_getfield(L, -1, name);
            lua_rawseti(L, -4, ++row);
            lua_pop(L, 2);
        }
        lua_setfield(L, C, name);
        lua_pop(L, 2);
    }
    lua_settop(L, C);
    lua_remove(L, P);
}

/* front:__sjplot(spec) -> data, spec: the points and the knee, objective
 * 1 against objective 2 (and 1 against 3); the caller's spec fields win */
static int front_plot(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    lua_settop(L, 2);
    lua_getfield(L, 1, "objectives");
    int nobj = (int)lua_rawlen(L, -1);
    lua_pop(L, 1);
    lua_getfield(L, 1, "knee");
    int knee = lua_isinteger(L, -1) ? (int)lua_tointeger(L, -1) : 0;
    lua_pop(L, 1);
    lua_createtable(L, 2, 0); /* 3: data */
    push_columns(L, 1, nobj, 0);
    lua_rawseti(L, 3, 1);
    if (knee > 0) {
        push_columns(L, 1, nobj, knee);
        lua_rawseti(L, 3, 2);
    }
    lua_createtable(L, 0, 6); /* 4: spec */
    if (lua_istable(L, 2)) {
        lua_pushnil(L);
        while (lua_next(L, 2)) {
            lua_pushvalue(L, -2);
            lua_insert(L, -2);
            lua_settable(L, 4);
        }
    }
    const char *names[SJ_OPT_MAX_OBJECTIVES] = {0};
    lua_getfield(L, 1, "objectives");
    for (int k = 0; k < nobj && k < SJ_OPT_MAX_OBJECTIVES; k++) {
        lua_rawgeti(L, -1, k + 1);
        lua_getfield(L, -1, "name");
        names[k] = lua_tostring(L, -1); /* alive in the front */
        lua_pop(L, 2);
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 4, "panels") == LUA_TNIL) {
        lua_createtable(L, nobj - 1, 0);
        for (int k = 1; k < nobj; k++) {
            lua_pushfstring(L, "%s:%s", names[0], names[k]);
            lua_rawseti(L, -2, k);
        }
        lua_setfield(L, 4, "panels");
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 4, "style") == LUA_TNIL) {
        lua_pushliteral(L, "points");
        lua_setfield(L, 4, "style");
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 4, "labels") == LUA_TNIL) {
        lua_createtable(L, 2, 0);
        lua_pushliteral(L, "Pareto front");
        lua_rawseti(L, -2, 1);
        lua_pushliteral(L, "knee");
        lua_rawseti(L, -2, 2);
        lua_setfield(L, 4, "labels");
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 4, "title") == LUA_TNIL) {
        lua_getfield(L, 1, "hypervolume");
        lua_pushfstring(L, "Pareto front, %d objectives (hypervolume %s)", nobj,
                        lua_tostring(L, -1));
        lua_setfield(L, 4, "title");
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return 2;
}

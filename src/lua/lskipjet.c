/* luaopen_skipjet: the module table, the small model functions, presets,
 * sandboxed scenario files, and sj.simulate. */
#define _GNU_SOURCE
#include <ctype.h>
#include <unistd.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "config.h"
#include "atmosphere.h"
#include "earth.h"
#include "isp.h"
#include "lsandbox.h"
#include "lskipjet.h"

/* {==== paths ====} */

/* adds the directory holding skipjet/init.lua's siblings to package.path */
static void add_lua_path(lua_State *L)
{
    char buf[PATH_MAX];
    if (sjl_find_lua("skipjet/sweep.lua", buf, sizeof buf)) return;
    buf[strlen(buf) - strlen("skipjet/sweep.lua")] = 0;
    lua_getglobal(L, "package");
    if (!lua_istable(L, -1)) {
        lua_pop(L, 1);
        return;
    }
    lua_getfield(L, -1, "path");
    const char *old = lua_tostring(L, -1);
    if (!old || !strstr(old, buf)) {
        lua_pushfstring(L, "%s?.lua;%s", buf, old ? old : "");
        lua_setfield(L, -3, "path");
    }
    lua_pop(L, 2);
}

/* {==== cancel flag ====} */

static const char CANCEL_KEY = 'c';

void sjl_set_cancel(lua_State *L, atomic_int *flag)
{
    lua_pushlightuserdata(L, (void *)flag);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &CANCEL_KEY);
}

atomic_int *sjl_get_cancel(lua_State *L)
{
    lua_rawgetp(L, LUA_REGISTRYINDEX, &CANCEL_KEY);
    atomic_int *p = lua_touserdata(L, -1);
    lua_pop(L, 1);
    return p;
}

static const char CONSUME_KEY = 'k';

void sjl_set_consume(lua_State *L, SjlConsumeFn fn)
{
    lua_pushlightuserdata(L, (void *)&CONSUME_KEY);
    if (fn) lua_pushcfunction(L, (lua_CFunction)(void (*)(void))fn); else lua_pushnil(L);
    lua_rawset(L, LUA_REGISTRYINDEX);
}

int sjl_consume_interrupt(lua_State *L)
{
    lua_rawgetp(L, LUA_REGISTRYINDEX, &CONSUME_KEY);
    lua_CFunction f = lua_tocfunction(L, -1);
    lua_pop(L, 1);
    if (!f) return 0;
    ((SjlConsumeFn)(void (*)(void))f)(L);
    return 1;
}

/* {==== model functions ====} */

static double checkfinite(lua_State *L, int arg, const char *what)
{
    double v = luaL_checknumber(L, arg);
    if (!isfinite(v)) luaL_argerror(L, arg, lua_pushfstring(L, "%s must be finite", what));
    return v;
}

static int l_atmosphere(lua_State *L)
{
    double H = checkfinite(L, 1, "H");
    SjAtmos a;
    sj_atmosphere(H, &a);
    lua_createtable(L, 0, 4);
    lua_pushnumber(L, a.rho_kgm3);
    lua_setfield(L, -2, "rho");
    lua_pushnumber(L, a.p_Pa);
    lua_setfield(L, -2, "p");
    lua_pushnumber(L, a.T_K);
    lua_setfield(L, -2, "T");
    lua_pushnumber(L, a.a_mps);
    lua_setfield(L, -2, "a");
    return 1;
}

static int l_gravity(lua_State *L)
{
    lua_pushnumber(L, sj_gravity(checkfinite(L, 1, "H")));
    return 1;
}

/* sj.isp(M, H [, model]): model "cubic" | "linear" | "fit" | a number, or
 * an engine table {isp=, interp=, envelope=}; returns Isp and whether the
 * point lies outside the table */
static int l_isp(lua_State *L)
{
    double M = checkfinite(L, 1, "M"), H = checkfinite(L, 2, "H");
    SjIspSource src = SJ_ISP_TABLE;
    SjInterp interp = SJ_INTERP_CUBIC;
    SjEnvelope env = SJ_ENV_EXTRAPOLATE;
    double cst = 0;
    SjIspTable tab, *tp = NULL;
    if (lua_type(L, 3) == LUA_TSTRING) {
        const char *m = lua_tostring(L, 3);
        if (!strcmp(m, "linear")) interp = SJ_INTERP_LINEAR;
        else if (!strcmp(m, "fit")) src = SJ_ISP_FIT;
        else if (strcmp(m, "cubic") && strcmp(m, "table"))
            return luaL_error(L, "isp: unknown model \"%s\" (expected cubic, linear, fit or an engine table)", m);
    } else if (lua_istable(L, 3)) {
        lua_newtable(L);
        lua_pushvalue(L, 3);
        lua_setfield(L, -2, "engine");
        SjScenario sc;
        sjl_checkscenario(L, -1, &sc);
        src = sc.engine.isp;
        interp = sc.engine.interp;
        env = sc.engine.envelope;
        cst = sc.engine.isp_const;
        if (sc.engine.has_table) tab = sc.engine.table, tp = &tab;
    } else if (lua_type(L, 3) == LUA_TNUMBER) {
        src = SJ_ISP_CONST;
        cst = lua_tonumber(L, 3);
    } else if (!lua_isnoneornil(L, 3)) {
        return luaL_typeerror(L, 3, "model name or engine table");
    }
    SjIspModel *m = malloc(sizeof *m);
    if (!m) return luaL_error(L, "isp: out of memory");
    SjErr err = {0};
    if (sj_isp_init(m, tp, src, interp, env, cst, &err)) {
        free(m);
        return luaL_error(L, "%s", err.msg);
    }
    int out;
    double v = sj_isp_eval(m, M, H, &out);
    free(m);
    lua_pushnumber(L, v);
    lua_pushboolean(L, out);
    return 2;
}

/* {==== simulate ====} */

static int l_simulate(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    SjScenario sc;
    sjl_checkscenario(L, 1, &sc);
    SjTrajectory tr;
    sj_traj_init(&tr);
    /* lend the run a work space kept in the registry: trajectories made in
     * a loop then allocate only their own rows */
    static const char WORK_KEY = 'w';
    if (lua_rawgetp(L, LUA_REGISTRYINDEX, &WORK_KEY) != LUA_TUSERDATA) {
        lua_pop(L, 1);
        lua_newuserdatauv(L, sj_flight_work_size(), 0);
        lua_pushvalue(L, -1);
        lua_rawsetp(L, LUA_REGISTRYINDEX, &WORK_KEY);
    }
    tr.work = lua_touserdata(L, -1);
    lua_pop(L, 1); /* the registry keeps it alive */
    SjErr err = {0};
    int rc = sj_simulate(&sc, sjl_get_cancel(L), &tr, &err);
    tr.work = NULL;
    if (rc == SJ_EINTR) {
        sj_traj_free(&tr);
        return luaL_error(L, "interrupted!");
    }
    if (rc) {
        sj_traj_free(&tr);
        return luaL_error(L, "simulate: %s", err.msg);
    }
    sjl_pushtrajectory(L, &tr, &sc, 1);
    return 1;
}

/* sj._time_core(sc [, seconds]): CPU microseconds per sj_simulate call in a C
 * loop (no Lua in the loop); for scripts/bench to measure the binding's
 * overhead. Not part of the stable API. */
static int l_time_core(lua_State *L)
{
    SjScenario sc;
    sjl_checkscenario(L, 1, &sc);
    double budget = luaL_optnumber(L, 2, 1.0);
    SjTrajectory tr;
    sj_traj_init(&tr);
    struct timespec t0, t1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
    long n = 0;
    double el;
    do {
        if (sj_simulate(&sc, sjl_get_cancel(L), &tr, NULL)) break;
        n++;
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
        el = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    } while (el < budget);
    sj_traj_free(&tr);
    lua_pushnumber(L, n ? el / (double)n * 1e6 : 0);
    lua_pushinteger(L, n);
    return 2;
}

/* {==== scenario files (sandboxed) and presets ====} */

/* sj.load(path [, budgets]): budgets = {instructions=, memory= (bytes),
 * seconds=}, each defaulting to the sandbox's */
static int l_load(lua_State *L)
{
    const char *path = luaL_checkstring(L, 1);
    SjlBudgets b = {0};
    if (!lua_isnoneornil(L, 2)) {
        luaL_checktype(L, 2, LUA_TTABLE);
        static const char *const keys[] = {"instructions", "memory", "seconds"};
        double v[3];
        for (int i = 0; i < 3; i++) {
            int t = lua_getfield(L, 2, keys[i]);
            v[i] = t == LUA_TNIL ? 0 : lua_tonumber(L, -1);
            if (t != LUA_TNIL && !(t == LUA_TNUMBER && v[i] > 0 && v[i] < 1e18))
                return luaL_error(L, "load: budgets.%s must be a positive number (got %s)", keys[i],
                                  luaL_tolstring(L, -1, NULL));
            lua_pop(L, 1);
        }
        lua_pushnil(L);
        while (lua_next(L, 2)) {
            const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
            if (!k || (strcmp(k, "instructions") && strcmp(k, "memory") && strcmp(k, "seconds")))
                return luaL_error(L, "load: unknown budget %s (budgets: instructions, memory, seconds)",
                                  luaL_tolstring(L, -2, NULL));
            lua_pop(L, 1);
        }
        b.instructions = (long long)v[0];
        b.memory = (long long)v[1];
        b.seconds = v[2];
    }
    lua_settop(L, 1);
    return sjl_load_scenario_file(L, path, path, &b);
}

static int l_preset(lua_State *L)
{
    const char *name = luaL_checkstring(L, 1);
    for (const char *p = name; *p; p++)
        if (!(isalnum((unsigned char)*p) || *p == '_' || *p == '-'))
            return luaL_error(L, "preset: bad name \"%s\"", name);
    char rel[128], path[PATH_MAX];
    snprintf(rel, sizeof rel, "scenarios/%s.lua", name);
    if (sjl_find_data(rel, path, sizeof path))
        return luaL_error(L, "preset: unknown preset \"%s\" (presets: fig5, fig6, fig7, burya; data in $SKIPJET_DATA)",
                          name);
    return sjl_load_scenario_file(L, path, lua_pushfstring(L, "preset %s", name), NULL);
}

static int l_data_path(lua_State *L)
{
    char path[PATH_MAX];
    const char *rel = luaL_optstring(L, 1, "isp_table1.csv");
    if (sjl_find_data(rel, path, sizeof path)) return 0;
    lua_pushstring(L, path);
    return 1;
}

/* lazy submodules: sj.sweep, sj.report, ... are require("skipjet.<name>") */
static int mod_index(lua_State *L)
{
    const char *k = luaL_checkstring(L, 2);
    for (const char *p = k; *p; p++)
        if (!(isalnum((unsigned char)*p) || *p == '_')) return 0;
    lua_getglobal(L, "require");
    lua_pushfstring(L, "skipjet.%s", k);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        const char *msg = lua_tostring(L, -1);
        if (msg && strstr(msg, "not found:")) return 0; /* no such submodule: nil */
        return lua_error(L);
    }
    lua_pushvalue(L, 2);
    lua_pushvalue(L, -2);
    lua_rawset(L, 1);
    return 1;
}

int luaopen_skipjet(lua_State *L)
{
    static const luaL_Reg f[] = {
        {"atmosphere", l_atmosphere}, {"gravity", l_gravity}, {"isp", l_isp}, {"simulate", l_simulate},
        {"load", l_load}, {"preset", l_preset}, {"data_path", l_data_path}, {"_time_core", l_time_core},
        {NULL, NULL}};
    luaL_newlib(L, f);
    lua_pushliteral(L, SKIPJET_VERSION);
    lua_setfield(L, -2, "version");
    sjl_open_scenario(L);
    sjl_open_trajectory(L);
    sjl_open_files(L);
    sjl_open_plot(L);
    sjl_open_optimize(L);
    sjl_open_batch(L);
    lua_newtable(L);
    lua_pushcfunction(L, mod_index);
    lua_setfield(L, -2, "__index");
    lua_setmetatable(L, -2);
    add_lua_path(L);
    return 1;
}

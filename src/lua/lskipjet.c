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

#define LOAD_BUDGET 10000000 /* instructions a scenario file may execute */

static const char BUDGET_KEY = 'b';

static void budget_hook(lua_State *L, lua_Debug *ar)
{
    (void)ar;
    lua_rawgetp(L, LUA_REGISTRYINDEX, &BUDGET_KEY);
    lua_Integer left = lua_tointeger(L, -1) - 1000;
    lua_pop(L, 1);
    lua_pushinteger(L, left);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &BUDGET_KEY);
    if (left <= 0) luaL_error(L, "scenario file exceeded its budget of %d instructions", LOAD_BUDGET);
}

static void copy_fields(lua_State *L, const char *lib, const char *const *names)
{
    lua_newtable(L);
    lua_getglobal(L, lib);
    for (int i = 0; names[i]; i++) {
        lua_getfield(L, -1, names[i]);
        lua_setfield(L, -3, names[i]);
    }
    lua_pop(L, 1);
}

static void push_sandbox(lua_State *L)
{
    static const char *const base[] = {"assert", "error", "ipairs", "next", "pairs", "pcall", "select",
                                       "tonumber", "tostring", "type", "rawequal", "rawlen", NULL};
    static const char *const str[] = {"byte", "char", "find", "format", "gmatch", "gsub", "len", "lower",
                                      "match", "reverse", "sub", "upper", NULL};
    static const char *const tab[] = {"concat", "insert", "remove", "sort", "unpack", NULL};
    static const char *const math_[] = {"abs", "ceil", "cos", "deg", "exp", "floor", "fmod", "huge", "log",
                                        "max", "min", "pi", "rad", "sin", "sqrt", "tan", "tointeger",
                                        "type", "ult", "maxinteger", "mininteger", "atan", "asin", "acos",
                                        "modf", NULL};
    lua_newtable(L);
    for (int i = 0; base[i]; i++) {
        lua_getglobal(L, base[i]);
        lua_setfield(L, -2, base[i]);
    }
    copy_fields(L, "string", str);
    lua_setfield(L, -2, "string");
    copy_fields(L, "table", tab);
    lua_setfield(L, -2, "table");
    copy_fields(L, "math", math_);
    lua_setfield(L, -2, "math");
}

/* A scenario file may allocate at most LOAD_MEMORY bytes more than the
 * state held when it started: the state's allocator is wrapped for the
 * time of the load (frees of older blocks only lower the count). */
#define LOAD_MEMORY (64 << 20)

typedef struct Budget {
    lua_Alloc f;
    void *ud;
    long long used, limit;
    int hit;
} Budget;

static void *budget_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    Budget *b = ud;
    long long delta = (long long)nsize - (ptr ? (long long)osize : 0);
    if (nsize > 0 && delta > 0 && b->used + delta > b->limit) {
        b->hit = 1;
        return NULL; /* Lua raises a memory error */
    }
    void *p = b->f(b->ud, ptr, osize, nsize);
    if (p || nsize == 0) b->used += delta;
    return p;
}

/* runs the chunk on top of the stack in the sandbox; leaves its result */
static int run_sandboxed(lua_State *L)
{
    /* stack: chunk */
    push_sandbox(L);
    if (!lua_setupvalue(L, -2, 1)) lua_pop(L, 1);
    lua_Hook old = lua_gethook(L);
    int omask = lua_gethookmask(L), ocount = lua_gethookcount(L);
    lua_pushinteger(L, LOAD_BUDGET);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &BUDGET_KEY);
    lua_sethook(L, budget_hook, LUA_MASKCOUNT, 1000);
    Budget b = {0};
    b.f = lua_getallocf(L, &b.ud);
    b.limit = LOAD_MEMORY;
    lua_setallocf(L, budget_alloc, &b);
    int rc = lua_pcall(L, 0, 1, 0);
    lua_setallocf(L, b.f, b.ud);
    lua_sethook(L, old, omask, ocount);
    if (rc != LUA_OK && b.hit) {
        lua_pop(L, 1);
        lua_pushfstring(L, "scenario file exceeded its memory budget of %d MiB", LOAD_MEMORY >> 20);
    }
    return rc;
}

/* The file's stem as a scenario name: cut to the name's 63 bytes (at a
 * UTF-8 boundary), control characters as '_'. */
static const char *basename_noext(lua_State *L, const char *path)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    const char *dot = strrchr(b, '.');
    size_t n = dot && dot > b ? (size_t)(dot - b) : strlen(b);
    char name[sizeof((SjScenario *)0)->name];
    if (n >= sizeof name) {
        n = sizeof name - 1;
        while (n > 0 && ((unsigned char)b[n] & 0xC0) == 0x80) n--; /* b[n] continues a character */
    }
    for (size_t i = 0; i < n; i++) name[i] = (unsigned char)b[i] < 32 || b[i] == 127 ? '_' : b[i];
    return lua_pushlstring(L, name, n);
}

static int load_scenario_file(lua_State *L, const char *path, const char *label)
{
    if (luaL_loadfilex(L, path, "t") != LUA_OK) return lua_error(L);
    if (run_sandboxed(L) != LUA_OK) {
        /* runtime errors carry "path:line:" already; the budgets' do not */
        const char *m = lua_tostring(L, -1);
        if (!m) m = "(error object is not a string)";
        if (strncmp(m, path, strlen(path)) != 0) m = lua_pushfstring(L, "%s: %s", label, m);
        lua_pushstring(L, m);
        return lua_error(L);
    }
    if (!lua_istable(L, -1))
        return luaL_error(L, "%s: a scenario file must return a table (got %s)", label, luaL_typename(L, -1));
    lua_getfield(L, -1, "name");
    int has_name = !lua_isnil(L, -1);
    lua_pop(L, 1);
    if (!has_name) {
        basename_noext(L, path);
        lua_setfield(L, -2, "name");
    }
    if (sjl_toscenario_msg(L, -1, &(SjScenario){0}))
        return luaL_error(L, "%s: %s", label, lua_tostring(L, -1));
    sjl_pushscenario_from(L, -1);
    return 1;
}

static int l_load(lua_State *L)
{
    const char *path = luaL_checkstring(L, 1);
    return load_scenario_file(L, path, path);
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
    return load_scenario_file(L, path, lua_pushfstring(L, "preset %s", name));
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
    sjl_open_plot(L);
    sjl_open_optimize(L);
    lua_newtable(L);
    lua_pushcfunction(L, mod_index);
    lua_setfield(L, -2, "__index");
    lua_setmetatable(L, -2);
    add_lua_path(L);
    return 1;
}

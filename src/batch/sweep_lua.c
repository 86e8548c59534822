#include "sweep_lua.h"

#include <lauxlib.h>
#include <lualib.h>
#include <stdlib.h>
#include <string.h>

#include "lbatch.h"
#include "lsandbox.h"
#include "lskipjet.h"

const char *const sj_plan_sj_names[] = {"simulate", "scenario", "preset", "fields", "atmosphere", "gravity",
                                        "isp", "version", NULL};

/* pushes {sj = ..., skipjet = ...}: the module's harmless functions */
static void push_plan_env(lua_State *L)
{
    lua_createtable(L, 0, 2);
    luaL_requiref(L, "skipjet", luaopen_skipjet, 0);
    lua_createtable(L, 0, 8);
    for (int i = 0; sj_plan_sj_names[i]; i++) {
        lua_getfield(L, -2, sj_plan_sj_names[i]);
        lua_setfield(L, -2, sj_plan_sj_names[i]);
    }
    lua_remove(L, -2);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, "sj");
    lua_setfield(L, -2, "skipjet");
}

int sj_plan_load(lua_State *L, const char *path)
{
    /* a plan is untrusted as a scenario file is: its tables from its folder
     * and below, for the whole run (the plan's scenarios are read later) */
    sjl_table_dir_set(L, path, 1);
    push_plan_env(L);
    int rc = sjl_dofile_sandboxed(L, path, -1);
    lua_remove(L, -2);
    if (rc == LUA_OK && !lua_istable(L, -1)) {
        lua_pushfstring(L, "%s: a plan file must return a table (got %s)", path, luaL_typename(L, -1));
        lua_remove(L, -2);
        return LUA_ERRRUN;
    }
    return rc;
}

/* {==== worker states ====} */

typedef struct Worker {
    lua_State *L;
    int fn;            /* stack index of the run function */
    long left;         /* instructions left for the current call */
    long long mem, mem_limit;
    int mem_hit;
    SjCancelFlag *cancel;
} Worker;

struct SjSweepWorkers {
    const SjPlan *plan; /* the main state's: the same in every state */
    int n;
    Worker *w;
};

static void *worker_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    Worker *w = ud;
    if (nsize == 0) {
        if (ptr) w->mem -= (long long)osize;
        free(ptr);
        return NULL;
    }
    long long delta = (long long)nsize - (ptr ? (long long)osize : 0);
    if (delta > 0 && w->mem + delta > w->mem_limit) {
        w->mem_hit = 1;
        return NULL;
    }
    void *p = realloc(ptr, nsize);
    if (p) w->mem += delta;
    return p;
}

static const char WORKER_KEY = 'w';

static void budget_hook(lua_State *L, lua_Debug *ar)
{
    (void)ar;
    lua_rawgetp(L, LUA_REGISTRYINDEX, &WORKER_KEY);
    Worker *w = lua_touserdata(L, -1);
    lua_pop(L, 1);
    if (w->cancel && *w->cancel) luaL_error(L, "interrupted!");
    w->left -= 10000;
    if (w->left <= 0) luaL_error(L, "the point function exceeded its budget of %d instructions", (int)SJ_POINT_BUDGET);
}

static int worker_open(Worker *w, const char *plan_path, SjCancelFlag *cancel, SjErr *err)
{
    w->mem_limit = SJ_WORKER_MEMORY;
    w->cancel = cancel;
    w->L = lua_newstate(worker_alloc, w);
    if (!w->L) return sj_err(err, SJ_ENOMEM, "cannot create a Lua state for a worker");
    lua_State *L = w->L;
    luaL_openlibs(L);
    lua_pushlightuserdata(L, w);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &WORKER_KEY);
    luaL_requiref(L, "skipjet", luaopen_skipjet, 0);
    lua_pop(L, 1);
    sjl_set_cancel(L, cancel);
    if (sj_plan_load(L, plan_path) != LUA_OK)
        return sj_err(err, SJ_EUSER, "worker: %s", lua_tostring(L, -1));
    if (lua_getfield(L, -1, "run") != LUA_TFUNCTION)
        return sj_err(err, SJ_EUSER, "worker: %s: run is not a function in a second load of the plan", plan_path);
    w->fn = lua_gettop(L);
    lua_sethook(L, budget_hook, LUA_MASKCOUNT, 10000);
    return SJ_OK;
}

SjSweepWorkers *sj_workers_new(const SjPlan *plan, const char *plan_path, int n, SjCancelFlag *cancel, SjErr *err)
{
    SjSweepWorkers *ws = calloc(1, sizeof *ws);
    if (!ws || !(ws->w = calloc((size_t)n, sizeof *ws->w))) {
        free(ws);
        sj_err(err, SJ_ENOMEM, "out of memory for %d workers", n);
        return NULL;
    }
    ws->n = n;
    ws->plan = plan;
    for (int t = 0; t < n; t++) {
        if (worker_open(&ws->w[t], plan_path, cancel, err)) {
            sj_workers_free(ws);
            return NULL;
        }
    }
    return ws;
}

void sj_workers_free(SjSweepWorkers *ws)
{
    if (!ws) return;
    for (int t = 0; t < ws->n; t++)
        if (ws->w[t].L) lua_close(ws->w[t].L);
    free(ws->w);
    free(ws);
}

int sj_workers_point(void *ud, int thread, long i, const SjScenario *sc, const double *x, double *y, SjErr *err)
{
    SjSweepWorkers *ws = ud;
    Worker *w = &ws->w[thread];
    w->left = SJ_POINT_BUDGET;
    w->mem_hit = 0;
    int rc = sjl_plan_call(w->L, w->fn, ws->plan, i, sc, x, y, err);
    if (rc && w->mem_hit)
        sj_err(err, SJ_EUSER, "the point function exceeded its memory budget of %ld MiB", SJ_WORKER_MEMORY >> 20);
    lua_gc(w->L, LUA_GCSTEP, 0);
    return rc;
}

/* sj.optimize's callbacks, called by the core during the run: the Lua
 * objective and constraint functions (from worker threads, serialised by
 * a mutex) and the progress function (on the calling thread). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "loptimize.h"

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
    /* NaN compares false with everything and an objective of -inf beats
     * every real point; an infinite constraint turns its penalty into NaN:
     * each would silently steer the search (an objective of math.huge, a
     * point no one wants, is fine) */
    int is_objective = ref == lo->fn_ref;
    int bad = ok && (isnan(*out) || (is_objective ? *out == -INFINITY : isinf(*out)));
    if (!ok || bad) {
        char msg[96];
        if (!ok) snprintf(msg, sizeof msg, "must return a number (got %s)", luaL_typename(co, -1));
        else if (is_objective)
            snprintf(msg, sizeof msg, "must return a number that is not NaN or -inf (got %s)",
                     isnan(*out) ? "nan" : "-inf");
        else snprintf(msg, sizeof msg, "must return a finite number (got %s)",
                      isnan(*out) ? "nan" : *out > 0 ? "inf" : "-inf");
        set_error(lo, what, msg);
        ok = 0;
    }
    lua_pop(co, 1);
    return ok ? 0 : -1;
}

int lopt_user_fn(void *ud, int thread, const SjSchedule *s, const SjTrajectory *tr, double *phi,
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

/* p.front of a multi-objective run: the schedules of its front so far */
static void push_front(lua_State *L, const LOpt *lo, const SjOptProgress *p)
{
    if (p->nfront <= 0 || !p->front_x) return;
    lua_createtable(L, p->nfront, 0);
    int k = 0;
    for (int i = 0; i < p->nfront; i++) {
        SjSchedule s;
        if (sj_param_to_schedule(&lo->param, p->front_x + (size_t)i * (size_t)lo->param.dim, &s, NULL) <= 0)
            continue;
        sjl_pushschedule(L, &s);
        lua_rawseti(L, -2, ++k);
    }
    lua_setfield(L, -2, "front");
}

/* the table given to opts.progress: the best point so far, and the
 * schedule it stands for (so a view can fly it without knowing the
 * parameterisation) */
static void push_progress(lua_State *L, const LOpt *lo, const SjOptProgress *p)
{
    lua_createtable(L, 0, 9);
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
    lua_createtable(L, lo->param.dim, 0);
    for (int i = 0; i < lo->param.dim; i++) {
        lua_pushnumber(L, p->x[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "x");
    SjSchedule s;
    SjErr err = {0};
    if (sj_param_to_schedule(&lo->param, p->x, &s, &err) > 0) {
        sjl_pushschedule(L, &s);
        lua_setfield(L, -2, "schedule");
    }
    push_front(L, lo, p);
}

/* Always installed: passes the host's Ctrl-C on to the run's own flag
 * (which a callback error also sets), then calls the Lua progress. */
int lopt_progress_fn(void *ud, const SjOptProgress *p)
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
    push_progress(L, lo, p);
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

void lopt_release(lua_State *L, LOpt *lo)
{
    if (lo->fn_ref != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, lo->fn_ref);
    if (lo->progress_ref != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, lo->progress_ref);
    for (int j = 0; j < lo->ncfn; j++) luaL_unref(L, LUA_REGISTRYINDEX, lo->cfn_ref[j]);
    lo->fn_ref = lo->progress_ref = LUA_NOREF;
    lo->ncfn = 0;
}

/* Background optimisation (see tui_optim.h). The run owns a lua_State of
 * its own: nothing of the UI's Lua state is touched from the thread; only
 * strings (Lua source of scenarios) and finished runs cross over. */
#define _POSIX_C_SOURCE 200809L
#include "tui_optim.h"

#include <lauxlib.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "lskipjet.h"
#include "param.h"
#include "schedule_opt.h"
#include "script.h"
#include "sj_clock.h"

static struct {
    pthread_mutex_t mu;
    int wake_fd;
    int state;          /* 0 idle, 1 running, 2 finished */
    int thread_live, joined;
    pthread_t th;
    atomic_int cancel;
    atomic_int stop;
    char *src;          /* the scenario to optimise (Lua source) */
    char opts[512];
    /* progress */
    long evals;
    double best_range;  /* m, NaN if unknown */
    double start_range;
    double t0;
    double elapsed;
    int have_best;      /* best_sched holds the best schedule */
    SjSchedule best_sched;
    TuiRun *best_run;   /* newest best run, not yet taken */
    char err[512];
    int finished;
    /* the parameterisation sj.optimize uses, to fly the best x of a progress call */
    int live;
    int auto_pin;
    SjParam param;
    SjScenario base;
} O = {.mu = PTHREAD_MUTEX_INITIALIZER, .wake_fd = -1};

static void wake(void)
{
    if (O.wake_fd >= 0) {
        char c = 'o';
        ssize_t n = write(O.wake_fd, &c, 1);
        (void)n;
    }
}

void tui_optim_init(int wake_fd)
{
    O.wake_fd = wake_fd;
}

int tui_optim_state(void)
{
    pthread_mutex_lock(&O.mu);
    int s = O.state;
    pthread_mutex_unlock(&O.mu);
    return s;
}

void tui_optim_default_opts(Tui *t, char *buf, size_t n)
{
    lua_State *L = t->L;
    tui_model_push(t);
    lua_getfield(L, -1, "schedule");
    int burns = lua_istable(L, -1) ? (int)luaL_len(L, -1) : 0;
    lua_pop(L, 2);
    if (burns < 1) burns = 15;
    snprintf(buf, n, "burns=%d method=adaptive evals=20000 seed=1", burns);
}

/* the best scenario (index idx of the thread's state): its schedule and its run */
static void publish_best(lua_State *L, int idx, double range)
{
    idx = lua_absindex(L, idx);
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc) return;
    if (sjl_toscenario_msg(L, idx, sc) != 0) {
        lua_pop(L, 1);
        free(sc);
        return;
    }
    TuiRun *r = tui_run_simulate(sc, NULL);
    if (r) snprintf(r->label, sizeof r->label, "optimised");
    pthread_mutex_lock(&O.mu);
    O.best_sched = sc->schedule;
    O.have_best = 1;
    if (r) {
        if (O.best_run) tui_run_unref(O.best_run);
        O.best_run = r;
        if (!isfinite(range) && r->rc >= 0) range = r->tr.sum.range;
    }
    if (isfinite(range)) O.best_range = range;
    pthread_mutex_unlock(&O.mu);
    free(sc);
    wake();
}

/* prepare(sc, opts): the parameterisation of the run (only for the default
 * box: with bounds, horizon or burn limits given, progress shows numbers only) */
static int l_prepare(lua_State *L)
{
    O.live = 0;
    if (sjl_toscenario_msg(L, 1, &O.base) != 0) return 0;
    static const char *const custom[] = {"bounds", "horizon", "burn_max", "burn_min", NULL};
    for (int i = 0; custom[i]; i++) {
        lua_getfield(L, 2, custom[i]);
        int given = !lua_isnil(L, -1);
        lua_pop(L, 1);
        if (given) return 0;
    }
    SjSchedOptions so;
    sj_sched_options_init(&so);
    lua_getfield(L, 2, "burns");
    if (lua_isnumber(L, -1)) so.burns = (int)lua_tointeger(L, -1);
    lua_getfield(L, 2, "param");
    SjErr err = {0};
    if (lua_isstring(L, -1) && sj_param_kind_parse(lua_tostring(L, -1), &so.param, "opts.param", &err) < 0) return 0;
    lua_pop(L, 2);
    if (sj_sched_param(&O.base, &so, &O.param, &err) < 0) return 0;
    O.live = 1;
    return 0;
}

/* flies the best point x of a progress call */
static void fly_x(lua_State *L, int xidx, double range)
{
    if (!O.live || !lua_istable(L, xidx) || (int)luaL_len(L, xidx) != O.param.dim) return;
    double x[SJ_PARAM_MAX_DIM];
    for (int i = 0; i < O.param.dim; i++) {
        lua_rawgeti(L, xidx, i + 1);
        x[i] = lua_tonumber(L, -1);
        lua_pop(L, 1);
    }
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc) return;
    *sc = O.base;
    SjErr err = {0};
    if (sj_param_to_schedule(&O.param, x, &sc->schedule, &err) < 0) {
        free(sc);
        return;
    }
    TuiRun *r = tui_run_simulate(sc, NULL);
    free(sc);
    if (!r) return;
    snprintf(r->label, sizeof r->label, "optimised");
    pthread_mutex_lock(&O.mu);
    if (O.best_run) tui_run_unref(O.best_run);
    O.best_run = r;
    if (isfinite(range)) O.best_range = range;
    pthread_mutex_unlock(&O.mu);
    wake();
}

static double numfield(lua_State *L, int idx, const char *k)
{
    lua_getfield(L, idx, k);
    double v = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
    lua_pop(L, 1);
    return v;
}

/* progress(p): p.evals, p.range / p.best_range / p.summary.range, and the
 * best scenario as p.best_scenario or p.scenario when given. Returns false
 * to stop the run. */
static int l_progress(lua_State *L)
{
    if (lua_istable(L, 1)) {
        double ev = numfield(L, 1, "evals");
        double range = numfield(L, 1, "range");
        if (!isfinite(range)) range = numfield(L, 1, "best_range");
        if (!isfinite(range)) {
            lua_getfield(L, 1, "summary");
            if (lua_istable(L, -1)) range = numfield(L, -1, "range");
            lua_pop(L, 1);
        }
        pthread_mutex_lock(&O.mu);
        if (isfinite(ev)) O.evals = (long)ev;
        int better = isfinite(range) && (!isfinite(O.best_range) || range > O.best_range);
        if (isfinite(range) && !better && !isfinite(O.best_range)) O.best_range = range;
        pthread_mutex_unlock(&O.mu);
        const char *keys[] = {"best_scenario", "scenario"};
        int pushed = 0;
        for (int i = 0; i < 2 && !pushed; i++) {
            lua_getfield(L, 1, keys[i]);
            if (lua_istable(L, -1)) pushed = 1;
            else lua_pop(L, 1);
        }
        if (pushed && (better || !isfinite(range))) publish_best(L, -1, range);
        else if (better) {
            lua_getfield(L, 1, "x");
            fly_x(L, lua_gettop(L), range);
            lua_pop(L, 1);
            pthread_mutex_lock(&O.mu);
            O.best_range = range;
            pthread_mutex_unlock(&O.mu);
        }
        if (pushed) lua_pop(L, 1);
    }
    pthread_mutex_lock(&O.mu);
    O.elapsed = sj_monotonic_s() - O.t0;
    pthread_mutex_unlock(&O.mu);
    wake();
    lua_pushboolean(L, !O.stop);
    return 1;
}

static int msgh(lua_State *L)
{
    const char *m = lua_tostring(L, 1);
    luaL_traceback(L, L, m ? m : "(error object is not a string)", 1);
    return 1;
}

static const char runner[] =
    "local src, opts, progress, prepare = ...\n"
    "local sj = require 'skipjet'\n"
    "local sc = sj.scenario(assert(load(src, '=scenario', 't', {}))())\n"
    "local o = { progress = progress }\n"
    "for k, v in opts:gmatch('([%w_]+)%s*=%s*([^%s]+)') do\n"
    "  o[k] = tonumber(v) or (v == 'true' and true) or (v ~= 'false' and v) or false\n"
    "end\n"
    "prepare(sc, o)\n"
    "local r = sj.optimize(sc, o)\n"
    "local best = r.best_scenario or r.scenario\n"
    "local range = r.trajectory and r.trajectory.summary and r.trajectory.summary.range\n"
    "return best, range, r.evals\n";

/* Esc stops the run through O.cancel; the best so far comes back as the
 * result, and there is nothing of the console's to take back */
static void keep_best(lua_State *L) { (void)L; }

static void *opt_main(void *arg)
{
    (void)arg;
    lua_State *L = sj_script_new();
    if (!L) {
        pthread_mutex_lock(&O.mu);
        snprintf(O.err, sizeof O.err, "out of memory");
        O.finished = 1;
        pthread_mutex_unlock(&O.mu);
        wake();
        return NULL;
    }
    sjl_set_cancel(L, &O.cancel);
    sjl_set_consume(L, keep_best);
    lua_pushcfunction(L, msgh);
    int rc = luaL_loadbuffer(L, runner, sizeof runner - 1, "=optimise");
    if (rc == LUA_OK) {
        lua_pushstring(L, O.src);
        lua_pushstring(L, O.opts);
        lua_pushcfunction(L, l_progress);
        lua_pushcfunction(L, l_prepare);
        rc = lua_pcall(L, 4, 3, 1);
    }
    if (rc != LUA_OK) {
        const char *m = lua_tostring(L, -1);
        pthread_mutex_lock(&O.mu);
        snprintf(O.err, sizeof O.err, "%s", m ? m : "error");
        pthread_mutex_unlock(&O.mu);
    } else {
        double range = lua_isnumber(L, -2) ? lua_tonumber(L, -2) : NAN;
        if (lua_isnumber(L, -1)) {
            pthread_mutex_lock(&O.mu);
            O.evals = (long)lua_tonumber(L, -1);
            pthread_mutex_unlock(&O.mu);
        }
        if (lua_istable(L, -3)) {
            pthread_mutex_lock(&O.mu);
            O.best_range = NAN; /* the final answer replaces the progress */
            pthread_mutex_unlock(&O.mu);
            publish_best(L, -3, range);
        } else {
            pthread_mutex_lock(&O.mu);
            snprintf(O.err, sizeof O.err, "sj.optimize returned no best_scenario");
            pthread_mutex_unlock(&O.mu);
        }
    }
    lua_close(L);
    pthread_mutex_lock(&O.mu);
    O.finished = 1;
    O.elapsed = sj_monotonic_s() - O.t0;
    pthread_mutex_unlock(&O.mu);
    wake();
    return NULL;
}

int tui_optim_start(Tui *t, const char *opts)
{
    if (tui_optim_state() != 0) return -1;
    if (O.thread_live && !O.joined) pthread_join(O.th, NULL), O.joined = 1;
    free(O.src);
    O.src = tui_model_source(t);
    if (!O.src) return -1;
    snprintf(O.opts, sizeof O.opts, "%s", opts);
    O.cancel = O.stop = 0;
    O.evals = 0;
    O.best_range = NAN;
    O.start_range = t->run ? t->run->tr.sum.range : NAN;
    O.t0 = sj_monotonic_s();
    O.elapsed = 0;
    O.err[0] = 0;
    O.finished = 0;
    O.have_best = 0;
    O.state = 1;
    if (pthread_create(&O.th, NULL, opt_main, NULL) != 0) {
        O.state = 0;
        tui_msg(t, 1, "optimise: cannot start a thread");
        return -1;
    }
    O.thread_live = 1;
    O.joined = 0;
    /* the editor's trajectory stays visible under the best one */
    O.auto_pin = 0;
    if (!t->pin && t->run) {
        O.auto_pin = 1;
        t->pin = tui_run_ref(t->run);
        snprintf(t->pin->label, sizeof t->pin->label, "%s", t->name);
    }
    t->msg[0] = 0;
    return 0;
}

void tui_optim_stop(void)
{
    O.stop = 1;
    O.cancel = 1;
}

void tui_optim_poll(Tui *t)
{
    pthread_mutex_lock(&O.mu);
    int fin = O.state == 1 && O.finished;
    if (fin) O.state = 2;
    char err[512];
    snprintf(err, sizeof err, "%s", O.err);
    int have = O.have_best;
    double r = O.best_range;
    pthread_mutex_unlock(&O.mu);
    if (!fin) return;
    pthread_join(O.th, NULL);
    O.joined = 1;
    if (!have) {
        pthread_mutex_lock(&O.mu);
        O.state = 0;
        pthread_mutex_unlock(&O.mu);
        tui_msg(t, 1, "optimise failed: %s", err[0] ? err : "no result");
        return;
    }
    tui_msg(t, 0, "optimised: best range %.1f km (was %.1f). a accepts, d discards", r / 1e3, O.start_range / 1e3);
}

int tui_optim_status(char *buf, size_t n)
{
    pthread_mutex_lock(&O.mu);
    int s = O.state;
    double el = s == 1 ? sj_monotonic_s() - O.t0 : O.elapsed;
    if (s == 1)
        snprintf(buf, n, "optimising: %ld evaluations, best %.1f km, %.1f s  (Esc stops and keeps the best)", O.evals,
                 isfinite(O.best_range) ? O.best_range / 1e3 : 0.0, el);
    else if (s == 2)
        snprintf(buf, n, "optimised: %ld evaluations, best %.1f km (was %.1f), %.1f s  a accept, d discard", O.evals,
                 O.best_range / 1e3, O.start_range / 1e3, el);
    pthread_mutex_unlock(&O.mu);
    return s != 0;
}

TuiRun *tui_optim_take_run(void)
{
    pthread_mutex_lock(&O.mu);
    TuiRun *r = O.best_run;
    O.best_run = NULL;
    pthread_mutex_unlock(&O.mu);
    return r;
}

static void unpin(Tui *t)
{
    if (O.auto_pin && t->pin) {
        tui_run_unref(t->pin);
        t->pin = NULL;
    }
    O.auto_pin = 0;
}

void tui_optim_accept(Tui *t)
{
    unpin(t);
    pthread_mutex_lock(&O.mu);
    int have = O.have_best;
    SjSchedule *s = malloc(sizeof *s);
    if (s) *s = O.best_sched;
    O.have_best = 0;
    O.state = 0;
    pthread_mutex_unlock(&O.mu);
    if (!have || !s) {
        free(s);
        return;
    }
    /* scenario:with{schedule = {...}} */
    lua_State *L = t->L;
    tui_model_push(t);
    lua_getfield(L, -1, "with");
    lua_insert(L, -2);
    lua_createtable(L, 0, 1);
    sjl_pushschedule(L, s);
    lua_setfield(L, -2, "schedule");
    free(s);
    if (lua_pcall(L, 2, 1, 0) == LUA_OK) {
        if (tui_model_accept(t, 1) == 0) tui_msg(t, 0, "optimised schedule accepted (u undoes it)");
    } else {
        tui_msg(t, 1, "optimise: %s", lua_tostring(L, -1));
        lua_pop(L, 1);
    }
}

void tui_optim_discard(Tui *t)
{
    unpin(t);
    pthread_mutex_lock(&O.mu);
    O.have_best = 0;
    O.state = 0;
    pthread_mutex_unlock(&O.mu);
    tui_msg(t, 0, "optimiser result discarded");
    tui_model_simulate(t);
}

void tui_optim_shutdown(void)
{
    if (O.thread_live && !O.joined) {
        tui_optim_stop();
        pthread_join(O.th, NULL);
        O.joined = 1;
    }
    free(O.src);
    O.src = NULL;
    if (O.best_run) tui_run_unref(O.best_run);
    O.best_run = NULL;
}

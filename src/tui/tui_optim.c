/* Background optimisation (see tui_optim.h). The run owns a lua_State of
 * its own: nothing of the UI's Lua state is touched from the thread; only
 * strings (Lua source of scenarios) and finished runs cross over, under
 * the mutex. */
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
#include "script.h"
#include "sj_clock.h"
#include "tui_chunks.h"
#include "tui_draw.h"
#include "tui_front.h"
#include "tui_model.h"

struct TuiOptim {
    pthread_mutex_t mu;
    int wake_fd;
    TuiOptState state;
    int thread_live;        /* th is to be joined */
    pthread_t th;
    atomic_int cancel;      /* the binding's cancel flag for the run */
    atomic_int stop;        /* progress returns false */
    char *src;              /* the scenario to optimise (Lua source) */
    char opts[TUI_LINE_MAX];
    int stale_shown;        /* the result applied to the since-edited scenario was shown */
    /* progress, under mu */
    long evals;
    double best_range;      /* m, NaN if unknown */
    double start_range;
    double t0, elapsed;
    int have_best;          /* best_sched holds the best schedule */
    SjSchedule best_sched;
    TuiRun *best_run;       /* newest best run, not yet taken */
    char err[512];
    int finished;
    int auto_pin;           /* the editor's run was pinned for the run */
    char desc[240];         /* "pagmo:nsga2 (range, Q)": the running or last run's method */
    char typed[TUI_LINE_MAX]; /* options refused or failed: the next prompt shows them */
    /* a multi-objective run's front (under mu), and the UI's cursor on it */
    TuiFront *front;
    int front_sel, front_picked, front_hidden;
};

static void wake(TuiOptim *o)
{
    if (o->wake_fd >= 0) {
        char c = 'o';
        ssize_t n = write(o->wake_fd, &c, 1);
        (void)n;
    }
}

TuiOptim *tui_optim_new(int wake_fd)
{
    TuiOptim *o = calloc(1, sizeof *o);
    if (!o) return NULL;
    pthread_mutex_init(&o->mu, NULL);
    o->wake_fd = wake_fd;
    o->best_range = NAN;
    o->front_sel = o->front_picked = -1;
    return o;
}

TuiOptState tui_optim_state(TuiOptim *o)
{
    pthread_mutex_lock(&o->mu);
    TuiOptState s = o->state;
    pthread_mutex_unlock(&o->mu);
    return s;
}

void tui_optim_default_opts(Tui *t, char *buf, size_t n)
{
    if (t->opt->typed[0]) {
        snprintf(buf, n, "%s", t->opt->typed);
        return;
    }
    int burns = tui_model_burns(t);
    snprintf(buf, n, "burns=%d, method=\"adaptive\", evals=20000, seed=1", burns < 1 ? 15 : burns);
}

/* {==== the optimiser's thread ====} */

static void publish_run(TuiOptim *o, TuiRun *r, double range, const SjSchedule *s)
{
    if (r) snprintf(r->label, sizeof r->label, "optimised");
    pthread_mutex_lock(&o->mu);
    if (s) o->best_sched = *s, o->have_best = 1;
    if (r) {
        if (o->best_run) tui_run_unref(o->best_run);
        o->best_run = r;
        if (!isfinite(range) && r->rc >= 0) range = r->tr.sum.range;
    }
    if (isfinite(range)) o->best_range = range;
    pthread_mutex_unlock(&o->mu);
    wake(o);
}

/* the best scenario (index idx of the thread's state): its schedule and its run */
static void publish_best(TuiOptim *o, lua_State *L, int idx, double range)
{
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc) return;
    if (sjl_toscenario_msg(L, idx, sc) != 0) {
        lua_pop(L, 1);
        free(sc);
        return;
    }
    publish_run(o, tui_run_simulate(sc, NULL), range, &sc->schedule);
    free(sc);
}

/* a newer front replaces the one shown (NULL: keeps it) */
static void publish_front(TuiOptim *o, TuiFront *f)
{
    if (!f) return;
    pthread_mutex_lock(&o->mu);
    TuiFront *old = o->front;
    o->front = f;
    pthread_mutex_unlock(&o->mu);
    tui_front_free(old);
}

static double numfield(lua_State *L, int idx, const char *k)
{
    lua_getfield(L, idx, k);
    double v = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
    lua_pop(L, 1);
    return v;
}

/* show(p, best): the evaluations and the best range so far; the scenario
 * of a new best point, when given, is flown and shown. Returns false to
 * stop the run. */
static int l_show(lua_State *L)
{
    TuiOptim *o = lua_touserdata(L, lua_upvalueindex(1));
    double ev = numfield(L, 1, "evals"), range = numfield(L, 1, "range");
    pthread_mutex_lock(&o->mu);
    if (isfinite(ev)) o->evals = (long)ev;
    if (isfinite(range)) o->best_range = range;
    o->elapsed = sj_monotonic_s() - o->t0;
    pthread_mutex_unlock(&o->mu);
    if (lua_istable(L, 2)) publish_best(o, L, 2, range);
    if (lua_istable(L, 3)) publish_front(o, tui_front_from_lua(L, 3));
    wake(o);
    lua_pushboolean(L, !atomic_load(&o->stop));
    return 1;
}

static int msgh(lua_State *L)
{
    const char *m = lua_tostring(L, 1);
    luaL_traceback(L, L, m ? m : "(error object is not a string)", 1);
    return 1;
}

/* Esc stops the run through o->cancel; the best so far comes back as the
 * result, and there is nothing of the console's to take back */
static void keep_best(lua_State *L) { (void)L; }

static void set_error(TuiOptim *o, const char *m)
{
    pthread_mutex_lock(&o->mu);
    snprintf(o->err, sizeof o->err, "%s", m ? m : "error");
    pthread_mutex_unlock(&o->mu);
}

/* The thread's Lua work, protected (lua.c's pmain): runs tui_optim.lua
 * and publishes its best scenario. */
static int p_run(lua_State *L)
{
    TuiOptim *o = lua_touserdata(L, 1);
    sjl_set_cancel(L, &o->cancel);
    sjl_set_consume(L, keep_best);
    lua_pushcfunction(L, msgh);
    int h = lua_gettop(L);
    if (luaL_loadbufferx(L, tui_optim_lua, tui_optim_lua_len, "=tui_optim.lua", "t") != LUA_OK) return lua_error(L);
    lua_pushstring(L, o->src);
    lua_pushstring(L, o->opts);
    if (luaL_loadbufferx(L, tui_options_lua, tui_options_lua_len, "=tui_options.lua", "t") != LUA_OK)
        return lua_error(L);
    lua_call(L, 0, 1);
    lua_pushlightuserdata(L, o);
    lua_pushcclosure(L, l_show, 1);
    if (lua_pcall(L, 4, 4, h) != LUA_OK) return lua_error(L);
    /* the result's front, re-flown, replaces the live one */
    if (lua_istable(L, -1)) publish_front(o, tui_front_from_lua(L, -1));
    lua_pop(L, 1);
    if (!lua_istable(L, -3)) return luaL_error(L, "sj.optimize returned no best_scenario");
    double range = lua_isnumber(L, -2) ? lua_tonumber(L, -2) : NAN;
    pthread_mutex_lock(&o->mu);
    if (lua_isnumber(L, -1)) o->evals = (long)lua_tonumber(L, -1);
    o->best_range = NAN; /* the final answer replaces the progress */
    pthread_mutex_unlock(&o->mu);
    publish_best(o, L, lua_absindex(L, -3), range);
    return 0;
}

static void *opt_main(void *arg)
{
    TuiOptim *o = arg;
    lua_State *L = sj_script_new();
    if (!L) {
        set_error(o, "out of memory");
    } else {
        lua_pushcfunction(L, p_run);
        lua_pushlightuserdata(L, o);
        if (lua_pcall(L, 1, 0, 0) != LUA_OK) set_error(o, lua_tostring(L, -1));
        lua_close(L);
    }
    pthread_mutex_lock(&o->mu);
    o->finished = 1;
    o->elapsed = sj_monotonic_s() - o->t0;
    pthread_mutex_unlock(&o->mu);
    wake(o);
    return NULL;
}

/* {==== the UI's side ====} */

static void join(TuiOptim *o)
{
    if (o->thread_live) pthread_join(o->th, NULL);
    o->thread_live = 0;
}

int tui_optim_start(Tui *t, const char *opts)
{
    TuiOptim *o = t->opt;
    char desc[sizeof o->desc];
    if (tui_optim_state(o) != OPT_IDLE) return -1;
    /* what is refused stays for the next prompt */
    snprintf(o->typed, sizeof o->typed, "%s", opts);
    if (tui_model_check_options(t, opts) != 0 || tui_optim_describe(t, opts, desc, sizeof desc) != 0)
        return -1;
    o->typed[0] = 0;
    join(o);
    free(o->src);
    o->src = tui_model_source(t);
    if (!o->src) return -1;
    snprintf(o->opts, sizeof o->opts, "%s", opts);
    o->cancel = 0;
    atomic_store(&o->stop, 0);
    o->evals = 0;
    o->best_range = NAN;
    o->start_range = t->run ? t->run->tr.sum.range : NAN;
    o->t0 = sj_monotonic_s();
    o->elapsed = 0;
    o->err[0] = 0;
    o->finished = 0;
    o->have_best = 0;
    o->stale_shown = 0;
    tui_front_free(o->front);
    o->front = NULL;
    o->front_sel = o->front_picked = -1;
    o->front_hidden = 0;
    o->state = OPT_RUNNING;
    snprintf(o->desc, sizeof o->desc, "%s", desc);
    if (pthread_create(&o->th, NULL, opt_main, o) != 0) {
        o->state = OPT_IDLE;
        tui_msg(t, 1, "optimise: cannot start a thread");
        return -1;
    }
    o->thread_live = 1;
    /* the editor's trajectory stays visible under the best one */
    o->auto_pin = 0;
    if (!t->pin && t->run) {
        o->auto_pin = 1;
        t->pin = tui_run_ref(t->run);
        snprintf(t->pin_label, sizeof t->pin_label, "pinned: %.80s before optimising", t->name);
    }
    t->msg[0] = 0;
    return 0;
}

void tui_optim_stop(TuiOptim *o)
{
    atomic_store(&o->stop, 1);
    o->cancel = 1;
}

void tui_optim_poll(Tui *t)
{
    TuiOptim *o = t->opt;
    pthread_mutex_lock(&o->mu);
    int fin = o->state == OPT_RUNNING && o->finished;
    if (fin) o->state = o->have_best ? OPT_DONE : OPT_IDLE;
    char err[512];
    snprintf(err, sizeof err, "%s", o->err);
    int have = o->have_best;
    double r = o->best_range;
    pthread_mutex_unlock(&o->mu);
    if (!fin) return;
    join(o);
    if (!have) snprintf(o->typed, sizeof o->typed, "%s", o->opts);
    if (!have) tui_msg(t, 1, "optimise failed: %s", err[0] ? err : "no result");
    else tui_msg(t, 0, "optimised: best range %.1f km (was %.1f), %s. a accepts, d discards", r / 1e3,
                 o->start_range / 1e3, o->desc);
}

int tui_optim_status(TuiOptim *o, char *buf, size_t n)
{
    pthread_mutex_lock(&o->mu);
    TuiOptState s = o->state;
    double el = s == OPT_RUNNING ? sj_monotonic_s() - o->t0 : o->elapsed;
    if (s == OPT_RUNNING)
        snprintf(buf, n, "optimising: %ld evaluations, best %.1f km, %.1f s, %s  (Esc stops and keeps the best)",
                 o->evals, isfinite(o->best_range) ? o->best_range / 1e3 : 0.0, el, o->desc);
    else if (s == OPT_DONE)
        snprintf(buf, n, "optimised: %ld evaluations, best %.1f km (was %.1f), %.1f s, %s  a accept, d discard",
                 o->evals, o->best_range / 1e3, o->start_range / 1e3, el, o->desc);
    pthread_mutex_unlock(&o->mu);
    return s != OPT_IDLE;
}

int tui_optim_last(TuiOptim *o, char *buf, size_t n)
{
    pthread_mutex_lock(&o->mu);
    int have = o->state == OPT_IDLE && o->desc[0];
    if (have) snprintf(buf, n, "last: %s", o->desc);
    pthread_mutex_unlock(&o->mu);
    return have;
}

TuiRun *tui_optim_take_run(TuiOptim *o)
{
    pthread_mutex_lock(&o->mu);
    TuiRun *r = o->best_run;
    o->best_run = NULL;
    pthread_mutex_unlock(&o->mu);
    return r;
}

static void unpin(Tui *t)
{
    if (t->opt->auto_pin && t->pin) {
        tui_run_unref(t->pin);
        t->pin = NULL;
    }
    t->opt->auto_pin = 0;
}

static int scenario_changed(Tui *t)
{
    char *now = tui_model_source(t);
    int changed = !now || strcmp(now, t->opt->src);
    free(now);
    return changed;
}

/* the best schedule applied to the scenario as it is now: shown, with the
 * range it gives, before a second `a` takes it */
static void show_stale(Tui *t)
{
    TuiOptim *o = t->opt;
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc || tui_model_current(t, sc) != 0) {
        free(sc);
        return;
    }
    pthread_mutex_lock(&o->mu);
    sc->schedule = o->best_sched;
    double found = o->best_range;
    pthread_mutex_unlock(&o->mu);
    TuiRun *r = tui_run_simulate(sc, NULL);
    free(sc);
    if (!r) return;
    snprintf(r->label, sizeof r->label, "optimised, on the edited scenario");
    double now = r->rc >= 0 ? r->tr.sum.range : NAN;
    tui_run_unref(t->run);
    t->run = r;
    tui_request_plot(t);
    o->stale_shown = 1;
    tui_msg(t, 1, "scenario changed since the run started: now %.1f km, found %.1f; a takes it", now / 1e3,
            found / 1e3);
}

void tui_optim_accept(Tui *t)
{
    TuiOptim *o = t->opt;
    if (!o->stale_shown && scenario_changed(t)) {
        show_stale(t);
        return;
    }
    unpin(t);
    SjSchedule *s = malloc(sizeof *s);
    pthread_mutex_lock(&o->mu);
    int have = o->have_best;
    if (s) *s = o->best_sched;
    o->have_best = 0;
    o->state = OPT_IDLE;
    pthread_mutex_unlock(&o->mu);
    if (have && s && tui_model_take_schedule(t, s) == 0)
        tui_msg(t, 0, "optimised schedule accepted (%s; u undoes it)", o->desc);
    free(s);
}

void tui_optim_discard(Tui *t)
{
    TuiOptim *o = t->opt;
    unpin(t);
    pthread_mutex_lock(&o->mu);
    o->have_best = 0;
    o->state = OPT_IDLE;
    pthread_mutex_unlock(&o->mu);
    tui_msg(t, 0, "optimiser result discarded (%s)", o->desc);
    tui_model_simulate(t);
}

void tui_optim_free(TuiOptim *o)
{
    if (!o) return;
    tui_optim_stop(o);
    join(o);
    free(o->src);
    tui_front_free(o->front);
    if (o->best_run) tui_run_unref(o->best_run);
    pthread_mutex_destroy(&o->mu);
    free(o);
}

/* {==== the Pareto front on screen ====} */

static int front_on(const TuiOptim *o) { return o->front && o->state != OPT_IDLE; }

int tui_optim_has_front(TuiOptim *o)
{
    pthread_mutex_lock(&o->mu);
    int on = front_on(o);
    pthread_mutex_unlock(&o->mu);
    return on;
}

int tui_optim_front_shown(TuiOptim *o)
{
    pthread_mutex_lock(&o->mu);
    int on = front_on(o) && !o->front_hidden;
    pthread_mutex_unlock(&o->mu);
    return on;
}

int tui_optim_front_draw(Tui *t, TuiBox b)
{
    TuiOptim *o = t->opt;
    pthread_mutex_lock(&o->mu);
    int on = front_on(o) && !o->front_hidden;
    if (on) {
        /* a newer front may have fewer points than the cursor's */
        if (o->front_sel >= o->front->n) o->front_sel = o->front->n - 1;
        tui_front_draw(t, o->front, o->front_sel, o->front_picked, b);
    }
    pthread_mutex_unlock(&o->mu);
    return on;
}

static void front_move(Tui *t, int d)
{
    TuiOptim *o = t->opt;
    char v0[64], v1[64];
    pthread_mutex_lock(&o->mu);
    int n = o->front ? o->front->n : 0, i = o->front_sel;
    i = i < 0 ? (d > 0 ? 0 : n - 1) : i + d;
    i = i < 0 ? 0 : i >= n ? n - 1 : i;
    o->front_sel = i;
    if (i >= 0) tui_front_value(o->front, i, 0, v0, sizeof v0), tui_front_value(o->front, i, 1, v1, sizeof v1);
    pthread_mutex_unlock(&o->mu);
    o->front_hidden = 0;
    if (i >= 0) tui_msg(t, 0, "front point %d of %d: %s, %s (Enter picks it)", i + 1, n, v0, v1);
}

/* Enter: the point's schedule becomes the result waiting for a or d,
 * flown on the scenario as it is now and shown */
static void front_pick(Tui *t)
{
    TuiOptim *o = t->opt;
    if (tui_optim_state(o) == OPT_RUNNING) {
        tui_msg(t, 0, "the front is still growing: Esc stops the run (keeping it), then Enter picks a point");
        return;
    }
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc || tui_model_current(t, sc) != 0) {
        free(sc);
        return;
    }
    char v0[64] = "", v1[64] = "";
    pthread_mutex_lock(&o->mu);
    int i = o->front_sel, n = o->front ? o->front->n : 0;
    if (i >= 0 && i < n) {
        tui_front_schedule(o->front, i, &sc->schedule);
        tui_front_value(o->front, i, 0, v0, sizeof v0), tui_front_value(o->front, i, 1, v1, sizeof v1);
        o->best_sched = sc->schedule;
        o->have_best = 1;
        o->front_picked = i;
    }
    pthread_mutex_unlock(&o->mu);
    TuiRun *r = i >= 0 && i < n ? tui_run_simulate(sc, NULL) : NULL;
    free(sc);
    if (i < 0 || i >= n) {
        tui_msg(t, 0, "move to a point of the front first (< and >)");
        return;
    }
    if (r) {
        snprintf(r->label, sizeof r->label, "front point %d", i + 1);
        pthread_mutex_lock(&o->mu);
        if (r->rc >= 0) o->best_range = r->tr.sum.range;
        pthread_mutex_unlock(&o->mu);
        tui_run_unref(t->run);
        t->run = r;
        tui_request_plot(t);
    }
    tui_msg(t, 0, "front point %d of %d picked: %s, %s. a accepts its schedule, d discards (f: its trajectory)",
            i + 1, n, v0, v1);
}

void tui_optim_front_key(Tui *t, TuiAction a)
{
    TuiOptim *o = t->opt;
    if (a == ACT_FRONT_PREV || a == ACT_FRONT_NEXT) front_move(t, a == ACT_FRONT_NEXT ? 1 : -1);
    else if (a == ACT_FRONT_PICK) front_pick(t);
    else if (a == ACT_FRONT_TOGGLE) {
        o->front_hidden = !o->front_hidden;
        tui_msg(t, 0, o->front_hidden ? "plot: the trajectory (f: the front again)" : "plot: the Pareto front");
    }
}

/* The TUI's Monte Carlo (see tui_montecarlo.h), on the pattern of the
 * optimiser's run (tui_optim.c): the thread owns a lua_State of its own,
 * only strings cross over (the scenario's Lua source, the settings), and
 * what the UI reads is copied under the mutex. The samples are flown by
 * the batch engine (batch.h) over the plan that sj.montecarlo would make;
 * the statistics are the engine's (plan_stats.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_montecarlo.h"

#include <lauxlib.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "batch.h"
#include "lskipjet.h"
#include "script.h"
#include "sj_clock.h"
#include "tui_chunks.h"
#include "tui_lua.h"
#include "tui_model.h"
#include "tui_prompt.h"

/* statistics are taken again at most this often while samples come in */
#define SNAPSHOT_S 0.1
/* samples a chunk of the engine: the panel follows them in steps this small */
#define CHUNK 16

struct TuiMc {
    pthread_mutex_t mu;
    int wake_fd;
    TuiMcState state;
    int thread_live;          /* th is to be joined */
    pthread_t th;
    SjCancelFlag cancel;      /* Esc: the engine stops handing out samples */
    char *src;                /* the scenario (Lua source) */
    char text[TUI_LINE_MAX];  /* the settings of the run */
    char typed[TUI_LINE_MAX]; /* the settings typed last, shown by the next m */
    /* the thread's own: the engine's statistics (the sink is never called twice at once) */
    SjPlanStats stats;
    const SjPlan *plan;
    double next_snap;
    /* under mu */
    long n, done, failed;
    double *vals;             /* ranges of the samples that did not fail */
    long nvals;
    int have_stats;
    SjOutputStats range;
    int finished, stopped;
    double t0, elapsed;
    char err[256];
};

static void wake(TuiMc *m)
{
    if (m->wake_fd >= 0) {
        char c = 'm';
        ssize_t n = write(m->wake_fd, &c, 1);
        (void)n;
    }
}

TuiMc *tui_mc_new(int wake_fd)
{
    TuiMc *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    pthread_mutex_init(&m->mu, NULL);
    m->wake_fd = wake_fd;
    return m;
}

TuiMcState tui_mc_state(TuiMc *m)
{
    pthread_mutex_lock(&m->mu);
    TuiMcState s = m->state;
    pthread_mutex_unlock(&m->mu);
    return s;
}

/* {==== the Monte Carlo's thread ====} */

typedef struct Run {
    TuiMc *m;
    const SjPlan *p;
    SjPlanWork *work;
} Run;

static int eval(void *ud, int thread, long i, void *rec, SjErr *err)
{
    Run *r = ud;
    int rc = sj_plan_eval(r->p, &r->work[thread], thread, i, rec, &r->m->cancel);
    if (rc == SJ_EINTR) sj_err(err, SJ_EINTR, "stopped");
    return rc;
}

/* the engine's statistics of the range, copied for the UI */
static void snapshot(TuiMc *m)
{
    SjOutputStats o;
    sj_plan_stats_output(&m->stats, 0, &o);
    pthread_mutex_lock(&m->mu);
    m->range = o;
    m->have_stats = o.n > 0;
    pthread_mutex_unlock(&m->mu);
    m->next_snap = sj_monotonic_s() + SNAPSHOT_S;
}

static int sink(void *ud, long first, long count, const void *recs, SjErr *err)
{
    Run *r = ud;
    TuiMc *m = r->m;
    size_t size = sj_plan_record_size(r->p);
    const unsigned char *b = recs;
    for (long k = 0; k < count; k++)
        if (sj_plan_stats_add(&m->stats, r->p, b + (size_t)k * size))
            return sj_err(err, SJ_ENOMEM, "out of memory for the statistics");
    pthread_mutex_lock(&m->mu);
    for (long k = 0; k < count; k++) {
        const void *rec = b + (size_t)k * size;
        if (((const SjPointHead *)rec)->failed) m->failed++;
        else m->vals[m->nvals++] = sj_point_x(rec)[r->p->ninput];
    }
    m->done = first + count;
    m->elapsed = sj_monotonic_s() - m->t0;
    pthread_mutex_unlock(&m->mu);
    if (sj_monotonic_s() >= m->next_snap) snapshot(m);
    wake(m);
    return SJ_OK;
}

/* The samples of plan p over the engine; raises on an error of the run
 * (a stop by Esc is none: what was sunk stays). */
static void fly(lua_State *L, TuiMc *m, const SjPlan *p)
{
    Run r = {m, p, NULL};
    SjBatch b = {.n = p->n, .eval = eval, .sink = sink, .ud = &r, .cancel = &m->cancel, .chunk = CHUNK};
    b.rec_size = sj_plan_record_size(p);
    int nwork = sj_batch_threads(&b);
    r.work = calloc((size_t)nwork, sizeof *r.work);
    double *vals = malloc((size_t)p->n * sizeof *vals);
    if (!r.work || !vals) {
        free(r.work);
        free(vals);
        luaL_error(L, "out of memory for %ld samples", p->n);
    }
    for (int i = 0; i < nwork; i++) sj_plan_work_init(&r.work[i]);
    pthread_mutex_lock(&m->mu);
    m->vals = vals;
    m->n = p->n;
    pthread_mutex_unlock(&m->mu);
    sj_plan_stats_init(&m->stats, p, 0);
    long done = 0;
    SjErr e = {0};
    int rc = sj_batch_run(&b, &done, &e);
    snapshot(m);
    sj_plan_stats_free(&m->stats);
    for (int i = 0; i < nwork; i++) sj_plan_work_free(&r.work[i]);
    free(r.work);
    if (rc == SJ_EINTR) {
        pthread_mutex_lock(&m->mu);
        m->stopped = 1;
        pthread_mutex_unlock(&m->mu);
    } else if (rc) {
        luaL_error(L, "%s", e.msg);
    }
}

/* The thread's Lua work, protected: the plan from tui_montecarlo.lua,
 * read by the batch binding, then flown. */
static int p_run(lua_State *L)
{
    TuiMc *m = lua_touserdata(L, 1);
    sjl_set_cancel(L, &m->cancel);
    if (luaL_loadbufferx(L, tui_montecarlo_lua, tui_montecarlo_lua_len, "=tui_montecarlo.lua", "t") != LUA_OK)
        return lua_error(L);
    lua_call(L, 0, 1);
    int mod = lua_gettop(L);
    lua_getfield(L, mod, "plan");
    lua_pushstring(L, m->src);
    lua_getfield(L, mod, "parse");
    lua_pushstring(L, m->text);
    lua_call(L, 1, 1);
    lua_call(L, 2, 1);
    fly(L, m, sjl_pushplan_from(L, -1));
    return 0;
}

static void *mc_main(void *arg)
{
    TuiMc *m = arg;
    lua_State *L = sj_script_new();
    char err[256] = "";
    if (!L) {
        snprintf(err, sizeof err, "out of memory");
    } else {
        lua_pushcfunction(L, p_run);
        lua_pushlightuserdata(L, m);
        if (lua_pcall(L, 1, 0, 0) != LUA_OK)
            snprintf(err, sizeof err, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "error");
        lua_close(L);
    }
    pthread_mutex_lock(&m->mu);
    snprintf(m->err, sizeof m->err, "%s", err);
    m->finished = 1;
    m->elapsed = sj_monotonic_s() - m->t0;
    pthread_mutex_unlock(&m->mu);
    wake(m);
    return NULL;
}

/* {==== the UI's side ====} */

static void join(TuiMc *m)
{
    if (m->thread_live) pthread_join(m->th, NULL);
    m->thread_live = 0;
}

typedef struct {
    const char *text; /* NULL: the default settings wanted */
    char *out;
} Check;

/* the settings checked by tui_montecarlo.lua in the UI's state */
static int p_check(lua_State *L)
{
    Check *c = lua_touserdata(L, 1);
    if (luaL_loadbufferx(L, tui_montecarlo_lua, tui_montecarlo_lua_len, "=tui_montecarlo.lua", "t") != LUA_OK)
        return lua_error(L);
    lua_call(L, 0, 1);
    if (!c->text) {
        lua_getfield(L, -1, "text");
        snprintf(c->out, TUI_LINE_MAX, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "");
        return 0;
    }
    lua_getfield(L, -1, "parse");
    lua_pushstring(L, c->text);
    lua_call(L, 1, 1);
    return 0;
}

void tui_mc_prompt(Tui *t)
{
    TuiMc *m = t->mc;
    if (tui_mc_state(m) == MC_RUNNING) {
        tui_msg(t, 0, "the Monte Carlo is running (Esc stops it)");
        return;
    }
    if (!m->typed[0]) {
        Check c = {NULL, m->typed};
        if (tui_protect(t, p_check, &c, "montecarlo") != 0) return;
    }
    tui_prompt(t, PR_MONTECARLO, "Monte Carlo (of nominal: normal sd, uniform half-width): ",
               m->typed);
}

static void reset(TuiMc *m)
{
    atomic_store(&m->cancel, 0);
    free(m->vals);
    m->vals = NULL;
    m->n = m->done = m->failed = m->nvals = 0;
    m->have_stats = m->finished = m->stopped = 0;
    m->err[0] = 0;
    m->t0 = sj_monotonic_s();
    m->elapsed = 0;
    m->next_snap = 0;
}

int tui_mc_start(Tui *t, const char *text)
{
    TuiMc *m = t->mc;
    if (tui_mc_state(m) == MC_RUNNING) return -1;
    snprintf(m->typed, sizeof m->typed, "%s", text); /* kept for the next m, right or wrong */
    Check c = {text, NULL};
    if (tui_protect(t, p_check, &c, "montecarlo") != 0) return -1;
    join(m);
    free(m->src);
    m->src = tui_model_source(t);
    if (!m->src) {
        tui_msg(t, 1, "montecarlo: out of memory");
        return -1;
    }
    snprintf(m->text, sizeof m->text, "%s", text);
    pthread_mutex_lock(&m->mu);
    reset(m);
    m->state = MC_RUNNING;
    pthread_mutex_unlock(&m->mu);
    if (pthread_create(&m->th, NULL, mc_main, m) != 0) {
        m->state = MC_IDLE;
        tui_msg(t, 1, "montecarlo: cannot start a thread");
        return -1;
    }
    m->thread_live = 1;
    t->msg[0] = 0;
    return 0;
}

void tui_mc_stop(TuiMc *m) { atomic_store(&m->cancel, 1); }

void tui_mc_close(Tui *t)
{
    TuiMc *m = t->mc;
    pthread_mutex_lock(&m->mu);
    if (m->state == MC_DONE) m->state = MC_IDLE;
    pthread_mutex_unlock(&m->mu);
}

void tui_mc_poll(Tui *t)
{
    TuiMc *m = t->mc;
    pthread_mutex_lock(&m->mu);
    int fin = m->state == MC_RUNNING && m->finished;
    if (fin) m->state = m->err[0] && !m->done ? MC_IDLE : MC_DONE;
    char err[256];
    snprintf(err, sizeof err, "%s", m->err);
    long done = m->done, n = m->n, failed = m->failed;
    int stopped = m->stopped;
    pthread_mutex_unlock(&m->mu);
    if (!fin) return;
    join(m);
    if (err[0]) tui_msg(t, 1, "montecarlo failed: %s", err);
    else tui_msg(t, 0, "Monte Carlo %s: %ld of %ld samples, %ld failed (Esc closes the results)",
                 stopped ? "stopped" : "done", done, n, failed);
}

/* the histogram of the ranges so far, under the lock */
static void bin(const TuiMc *m, int nbins, TuiMcView *v)
{
    v->nbins = nbins < 1 ? 1 : nbins > TUI_MC_BINS ? TUI_MC_BINS : nbins;
    memset(v->bins, 0, sizeof v->bins);
    if (!m->nvals) return;
    v->lo = v->hi = m->vals[0];
    for (long i = 1; i < m->nvals; i++) {
        if (m->vals[i] < v->lo) v->lo = m->vals[i];
        if (m->vals[i] > v->hi) v->hi = m->vals[i];
    }
    double w = (v->hi - v->lo) / v->nbins;
    for (long i = 0; i < m->nvals; i++) {
        int k = w > 0 ? (int)((m->vals[i] - v->lo) / w) : 0;
        v->bins[k >= v->nbins ? v->nbins - 1 : k]++;
    }
}

void tui_mc_view(TuiMc *m, int nbins, TuiMcView *v)
{
    pthread_mutex_lock(&m->mu);
    v->state = m->state;
    v->n = m->n;
    v->done = m->done;
    v->failed = m->failed;
    v->stopped = m->stopped;
    v->have_stats = m->have_stats;
    v->range = m->range;
    v->elapsed = m->state == MC_RUNNING ? sj_monotonic_s() - m->t0 : m->elapsed;
    snprintf(v->err, sizeof v->err, "%s", m->err);
    bin(m, nbins, v);
    pthread_mutex_unlock(&m->mu);
}

void tui_mc_free(TuiMc *m)
{
    if (!m) return;
    tui_mc_stop(m);
    join(m);
    free(m->src);
    free(m->vals);
    pthread_mutex_destroy(&m->mu);
    free(m);
}

/* sj.batch(plan [, opts]): a plan run in this process on the batch
 * engine's threads, the result as a Lua table: the rows (when they fit
 * opts.keep), the statistics per output and the events; opts.csv streams
 * points.csv's rows to a file, written whole or not at all (atomic_file.h:
 * an error or an interrupt leaves the old file). Also the Lua point
 * function's call. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "batch.h"
#include "lbatch.h"
#include "lprogress.h"
#include "plan_csv.h"

#define DEFAULT_KEEP 100000

/* {==== the point function ====} */

static int result_number(lua_State *L, int t, const char *name, double *v)
{
    lua_getfield(L, t, name);
    int ok = lua_type(L, -1) == LUA_TNUMBER;
    if (ok) *v = lua_tonumber(L, -1);
    lua_pop(L, 1);
    return ok;
}

int sjl_plan_call(lua_State *L, int fn_idx, const SjPlan *p, long i, const SjScenario *sc, const double *x,
                  double *y, SjErr *err)
{
    int top = lua_gettop(L);
    lua_pushvalue(L, fn_idx);
    sjl_pushscenario(L, sc);
    lua_createtable(L, 0, p->ninput + 1);
    lua_pushinteger(L, i);
    lua_setfield(L, -2, "index");
    for (int j = 0; j < p->ninput; j++) {
        lua_pushnumber(L, x[j]);
        lua_setfield(L, -2, p->input[j].path);
    }
    if (lua_pcall(L, 2, 1, 0) != LUA_OK) {
        const char *m = lua_tostring(L, -1);
        int intr = m && strstr(m, "interrupted!");
        sj_err(err, intr ? SJ_EINTR : SJ_EUSER, "%s", m ? m : "(error object is not a string)");
        lua_settop(L, top);
        return intr ? SJ_EINTR : -1;
    }
    int rc = 0;
    SjTrajectory *tr = sjl_totrajectory(L, -1);
    if (tr) {
        for (int k = 0; k < p->noutput && !rc; k++) {
            if (p->output[k].in_summary) y[k] = sj_output_get(&p->output[k].out, &tr->sum);
            else rc = sj_err(err, SJ_EUSER, "output \"%s\" is not in a trajectory's summary", p->output[k].name);
        }
    } else if (lua_istable(L, -1)) {
        if (lua_getfield(L, -1, "summary") != LUA_TTABLE) lua_pop(L, 1);
        int t = lua_gettop(L);
        for (int k = 0; k < p->noutput && !rc; k++)
            if (!result_number(L, t, p->output[k].name, &y[k]))
                rc = sj_err(err, SJ_EUSER, "the point function's result has no number \"%s\"", p->output[k].name);
    } else if (lua_type(L, -1) == LUA_TNUMBER && p->noutput == 1) {
        y[0] = lua_tonumber(L, -1);
    } else {
        rc = sj_err(err, SJ_EUSER, "the point function must return a trajectory or a table of outputs (got %s)",
                    luaL_typename(L, -1));
    }
    lua_settop(L, top);
    return rc ? -1 : 0;
}

/* {==== the run ====} */

/* opts.csv: rows through a 64 KiB buffer into an atomic file */
typedef struct BatchCsv {
    SjAtomicFile f;
    int open;  /* f is open: commit or abort it */
    int rc;
    SjErr err;
    size_t len;
    char buf[65536];
} BatchCsv;

static void csv_put(BatchCsv *c, const char *s, size_t n)
{
    if (c->rc != SJ_OK) return;
    if (c->len + n > sizeof c->buf) {
        c->rc = sj_afile_write(&c->f, c->buf, c->len, &c->err);
        c->len = 0;
    }
    if (c->rc == SJ_OK) memcpy(c->buf + c->len, s, n), c->len += n;
}

/* Commits (keep) or drops the file; SJ_OK or the first error (in c->err). */
static int csv_close(BatchCsv *c, int keep)
{
    if (!c->open) return c->rc;
    c->open = 0;
    if (keep && c->rc == SJ_OK && c->len) c->rc = sj_afile_write(&c->f, c->buf, c->len, &c->err);
    if (keep && c->rc == SJ_OK) return c->rc = sj_afile_commit(&c->f, &c->err);
    sj_afile_abort(&c->f);
    return c->rc;
}

typedef struct Run {
    const SjPlan *p;
    lua_State *L; /* for a point function: the calling state, one thread */
    int fn_idx;
    SjCancelFlag *cancel;
    SjPlanWork *work;
    int nwork;
    size_t rec_size;
    unsigned char *kept; /* all records, when n <= keep */
    SjPlanStats stats;
    BatchCsv *csv;
    SjlProgress progress;
} Run;

static int user_point(void *ud, int thread, long i, const SjScenario *sc, const double *x, double *y, SjErr *err)
{
    Run *r = ud;
    (void)thread;
    return sjl_plan_call(r->L, r->fn_idx, r->p, i, sc, x, y, err);
}

static int eval(void *ud, int thread, long i, void *rec, SjErr *err)
{
    Run *r = ud;
    int rc = sj_plan_eval(r->p, &r->work[thread], thread, i, rec, r->cancel);
    if (rc == SJ_EINTR) sj_err(err, SJ_EINTR, "interrupted!");
    return rc;
}

static int sink(void *ud, long first, long count, const void *recs, SjErr *err)
{
    Run *r = ud;
    const unsigned char *b = recs;
    if (r->kept) memcpy(r->kept + (size_t)first * r->rec_size, recs, (size_t)count * r->rec_size);
    for (long k = 0; k < count; k++) {
        if (sj_plan_stats_add(&r->stats, r->p, b + (size_t)k * r->rec_size))
            return sj_err(err, SJ_ENOMEM, "batch: out of memory for the statistics");
        if (r->csv && r->csv->rc == SJ_OK) {
            char line[SJ_PLAN_CSV_LINE];
            size_t len = sj_plan_csv_row(r->p, first + k, b + (size_t)k * r->rec_size, line, sizeof line);
            csv_put(r->csv, line, len);
        }
    }
    return SJ_OK;
}

static void progress(void *ud, long done, long n)
{
    (void)n;
    sjl_progress_update(&((Run *)ud)->progress, done);
}

void sjl_push_output_stats(lua_State *L, SjPlanStats *s, int k)
{
    SjOutputStats o;
    sj_plan_stats_output(s, k, &o);
    lua_createtable(L, 0, 16);
    static const char *const pn[SJ_PLAN_NPCT] = {"p01", "p05", "p50", "p95", "p99"};
    const struct { const char *k; double v; } f[] = {{"mean", o.mean}, {"sd", o.sd}, {"se", o.se}, {"min", o.min},
                                                     {"max", o.max}};
    for (size_t j = 0; j < sizeof f / sizeof f[0]; j++) lua_pushnumber(L, f[j].v), lua_setfield(L, -2, f[j].k);
    for (int j = 0; j < SJ_PLAN_NPCT; j++) lua_pushnumber(L, o.pct[j]), lua_setfield(L, -2, pn[j]);
    lua_pushinteger(L, o.n);
    lua_setfield(L, -2, "n");
    lua_pushinteger(L, o.failed);
    lua_setfield(L, -2, "failed");
    lua_pushboolean(L, o.exact);
    lua_setfield(L, -2, "exact");
}

static void push_row(lua_State *L, const SjPlan *p, long i, const unsigned char *rec)
{
    const SjPointHead *h = (const SjPointHead *)rec;
    const double *x = sj_point_x(rec);
    lua_createtable(L, 0, p->ninput + p->noutput + 3);
    lua_pushinteger(L, i);
    lua_setfield(L, -2, "index");
    for (int j = 0; j < p->ninput; j++) lua_pushnumber(L, x[j]), lua_setfield(L, -2, p->input[j].path);
    if (!h->failed)
        for (int k = 0; k < p->noutput; k++) lua_pushnumber(L, x[p->ninput + k]), lua_setfield(L, -2, p->output[k].name);
    lua_pushboolean(L, !h->failed);
    lua_setfield(L, -2, "ok");
    if (h->failed) lua_pushstring(L, h->msg), lua_setfield(L, -2, "error");
}

static void push_names(lua_State *L, const SjPlan *p)
{
    lua_createtable(L, p->ninput, 0);
    for (int j = 0; j < p->ninput; j++) lua_pushstring(L, p->input[j].path), lua_rawseti(L, -2, j + 1);
    lua_setfield(L, -2, "inputs");
    lua_createtable(L, p->noutput, 0);
    for (int k = 0; k < p->noutput; k++) lua_pushstring(L, p->output[k].name), lua_rawseti(L, -2, k + 1);
    lua_setfield(L, -2, "outputs");
    lua_createtable(L, 0, p->ninput + p->noutput);
    for (int j = 0; j < p->ninput; j++) lua_pushstring(L, p->input[j].in.unit), lua_setfield(L, -2, p->input[j].path);
    for (int k = 0; k < p->noutput; k++)
        lua_pushstring(L, p->output[k].out.unit ? p->output[k].out.unit : ""), lua_setfield(L, -2, p->output[k].name);
    lua_setfield(L, -2, "units");
}

static void push_result(lua_State *L, Run *r, long done, int interrupted, const LPlan *lp)
{
    const SjPlan *p = r->p;
    lua_createtable(L, r->kept ? (int)done : 0, 12);
    for (long i = 0; r->kept && i < done; i++) {
        push_row(L, p, i, r->kept + (size_t)i * r->rec_size);
        lua_rawseti(L, -2, i + 1);
    }
    lua_pushinteger(L, p->n);
    lua_setfield(L, -2, "n");
    lua_pushinteger(L, done);
    lua_setfield(L, -2, "done");
    lua_pushinteger(L, r->stats.failed);
    lua_setfield(L, -2, "failed");
    lua_pushboolean(L, r->kept != NULL);
    lua_setfield(L, -2, "rows_kept");
    lua_pushboolean(L, interrupted);
    lua_setfield(L, -2, "interrupted");
    lua_pushstring(L, lp->hash_hex);
    lua_setfield(L, -2, "plan_hash");
    lua_pushstring(L, p->kind == SJ_PLAN_GRID ? "grid" : p->kind == SJ_PLAN_LIST ? "points" : "design");
    lua_setfield(L, -2, "kind");
    push_names(L, p);
    lua_createtable(L, 0, p->noutput);
    for (int k = 0; k < p->noutput; k++) {
        sjl_push_output_stats(L, &r->stats, k);
        lua_setfield(L, -2, p->output[k].name);
    }
    lua_setfield(L, -2, "stats");
    lua_createtable(L, 0, p->nevent);
    for (int e = 0; e < p->nevent; e++) {
        lua_createtable(L, 0, 3);
        lua_pushnumber(L, sj_plan_stats_event(&r->stats, e));
        lua_setfield(L, -2, "p");
        lua_pushinteger(L, r->stats.event_count[e]);
        lua_setfield(L, -2, "count");
        lua_pushinteger(L, r->stats.n - r->stats.failed);
        lua_setfield(L, -2, "n");
        lua_setfield(L, -2, p->event[e].text);
    }
    lua_setfield(L, -2, "events");
    luaL_setmetatable(L, SJL_BATCH_RESULT);
}

static int opt_int(lua_State *L, int opts, const char *k, long dflt, long lo, long hi)
{
    if (!opts) return (int)dflt;
    lua_getfield(L, opts, k);
    long v = dflt;
    if (!lua_isnil(L, -1)) {
        if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < lo || lua_tointeger(L, -1) > hi)
            luaL_error(L, "batch: opts.%s: an integer in %d .. %d required", k, (int)lo, (int)hi);
        v = (long)lua_tointeger(L, -1);
    }
    lua_pop(L, 1);
    return (int)v;
}

/* Runs under a protected call: arguments plan (LPlan userdata), opts, Run
 * light userdata. Cleaning up is the caller's. */
static int batch_body(lua_State *L)
{
    LPlan *lp = sjl_checkplan(L, 1);
    int opts = lua_istable(L, 2) ? 2 : 0;
    Run *r = lua_touserdata(L, 3);
    const SjPlan *p = &lp->p;
    int threads = opt_int(L, opts, "threads", 0, 0, 256);
    long keep = opts ? (lua_getfield(L, opts, "keep"), lua_isinteger(L, -1) ? (long)lua_tointeger(L, -1) : DEFAULT_KEEP)
                     : DEFAULT_KEEP;
    if (opts) lua_pop(L, 1);
    int prog = -1;
    if (opts) {
        lua_getfield(L, opts, "progress");
        if (lua_isboolean(L, -1)) prog = lua_toboolean(L, -1);
        lua_pop(L, 1);
        lua_getfield(L, opts, "csv");
        if (lua_isstring(L, -1)) {
            r->csv = calloc(1, sizeof *r->csv);
            if (!r->csv) luaL_error(L, "batch: out of memory");
            if (sj_afile_open(&r->csv->f, lua_tostring(L, -1), 0, &r->csv->err))
                luaL_error(L, "batch: %s", r->csv->err.msg);
            r->csv->open = 1;
            char line[SJ_PLAN_CSV_LINE];
            size_t len = sj_plan_csv_header(p, line, sizeof line);
            csv_put(r->csv, line, len);
        }
        lua_pop(L, 1);
    }
    if (p->run == SJ_RUN_USER) {
        /* a Lua function runs in this state: one thread */
        threads = 1;
        sjl_plan_pushfn(L, 1);
        r->fn_idx = lua_gettop(L);
        r->L = L;
        lp->p.user = user_point;
        lp->p.user_ud = r;
    }
    SjBatch b = {.n = p->n, .threads = threads, .eval = eval, .sink = sink, .progress = progress, .ud = r};
    r->p = p;
    r->rec_size = b.rec_size = sj_plan_record_size(p);
    r->cancel = b.cancel = sjl_get_cancel(L);
    r->nwork = sj_batch_threads(&b);
    r->work = calloc((size_t)r->nwork, sizeof *r->work);
    if (!r->work) luaL_error(L, "batch: out of memory");
    for (int t = 0; t < r->nwork; t++) sj_plan_work_init(&r->work[t]);
    if (p->n <= keep) {
        r->kept = malloc((size_t)p->n * r->rec_size);
        if (!r->kept) luaL_error(L, "batch: out of memory for %ld rows (opts.keep smaller?)", p->n);
    }
    sjl_progress_start(&r->progress, "batch", p->n, 0, prog < 0 ? p->n > 1000 : prog);
    long done = 0;
    SjErr e = {0};
    int rc = sj_batch_run(&b, &done, &e);
    sjl_progress_end(&r->progress, done);
    if (rc && rc != SJ_EINTR) luaL_error(L, "batch: %s", e.msg);
    if (rc == SJ_EINTR) return luaL_error(L, "interrupted!");
    if (r->csv && csv_close(r->csv, 1)) luaL_error(L, "batch: opts.csv: %s", r->csv->err.msg);
    push_result(L, r, done, 0, lp);
    return 1;
}

static int l_batch(lua_State *L)
{
    lua_settop(L, 2);
    if (!luaL_testudata(L, 1, SJL_PLAN)) {
        sjl_toplan(L, 1, NULL, 0);
        lua_replace(L, 1);
    }
    Run r;
    memset(&r, 0, sizeof r);
    LPlan *lp = sjl_checkplan(L, 1);
    sj_plan_stats_init(&r.stats, &lp->p, 0);
    lua_pushcfunction(L, batch_body);
    lua_pushvalue(L, 1);
    lua_pushvalue(L, 2);
    lua_pushlightuserdata(L, &r);
    int rc = lua_pcall(L, 3, 1, 0);
    if (r.csv) csv_close(r.csv, 0); /* an error or interrupt: the old file stays */
    free(r.csv);
    for (int t = 0; t < r.nwork; t++) sj_plan_work_free(&r.work[t]);
    free(r.work);
    free(r.kept);
    sj_plan_stats_free(&r.stats);
    lp->p.user = NULL;
    if (rc != LUA_OK) return lua_error(L);
    return 1;
}

/* sj._plan(plan): reads a plan and returns {hash, n, inputs, outputs} (for tests and tools) */
static int l_plan_info(lua_State *L)
{
    LPlan *lp = sjl_toplan(L, 1, NULL, 0);
    lua_createtable(L, 0, 4);
    lua_pushstring(L, lp->hash_hex);
    lua_setfield(L, -2, "hash");
    lua_pushinteger(L, lp->p.n);
    lua_setfield(L, -2, "n");
    push_names(L, &lp->p);
    return 1;
}

/* result:plot(spec), and sj.plot(result, spec): skipjet.batchplot */
static int result_plot(lua_State *L)
{
    lua_settop(L, 2);
    lua_getglobal(L, "require");
    lua_pushliteral(L, "skipjet.batchplot");
    lua_call(L, 1, 1);
    lua_getfield(L, -1, "plot");
    lua_pushvalue(L, 1);
    lua_pushvalue(L, 2);
    lua_call(L, 2, LUA_MULTRET);
    return lua_gettop(L) - 3;
}

/* sj._batch_outputs(): the summary outputs a plan can keep */
static int l_batch_outputs(lua_State *L)
{
    lua_newtable(L);
    int n = 0;
    for (int q = 0; q < sj_summary_nfields; q++)
        if (sj_output_is_numeric(q)) lua_pushstring(L, sj_summary_fields[q].name), lua_rawseti(L, -2, ++n);
    return 1;
}

void sjl_open_plan_type(lua_State *L);

void sjl_open_batch(lua_State *L)
{
    sjl_open_plan_type(L);
    if (luaL_newmetatable(L, SJL_BATCH_RESULT)) {
        lua_createtable(L, 0, 1);
        lua_pushcfunction(L, result_plot);
        lua_setfield(L, -2, "plot");
        lua_setfield(L, -2, "__index");
        lua_pushcfunction(L, result_plot);
        lua_setfield(L, -2, "__plot");
        lua_pushliteral(L, "skipjet.BatchResult");
        lua_setfield(L, -2, "__name");
    }
    lua_pop(L, 1);
    static const luaL_Reg f[] = {{"batch", l_batch}, {"_plan", l_plan_info}, {"_batch_outputs", l_batch_outputs},
                                 {NULL, NULL}};
    luaL_setfuncs(L, f, 0);
}

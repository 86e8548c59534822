#include "minimize.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "optim_internal.h"
#include "pagmo_method.h"
#include "sj_clock.h"

#define SJ_OPT_MAX_THREADS 256
#define SJ_OPT_MAX_BATCH 4096
#define SJ_OPT_MAX_ISLANDS 256
#define SJ_OPT_MAX_POPULATION 100000

const char *sj_opt_stop_name(SjOptStop stop)
{
    switch (stop) {
    case SJ_STOP_NONE: return "none";
    case SJ_STOP_EVALS: return "evals";
    case SJ_STOP_TIME: return "time";
    case SJ_STOP_TARGET: return "target";
    case SJ_STOP_STALL: return "stall";
    case SJ_STOP_CONVERGED: return "converged";
    case SJ_STOP_PROGRESS: return "progress";
    case SJ_STOP_CANCEL: return "cancel";
    }
    return "unknown";
}

void sj_opt_options_init(SjOptOptions *o)
{
    memset(o, 0, sizeof *o);
    o->method = "adaptive";
    o->target = NAN;
    o->stall_tol = 1e-9;
}

int sj_opt_default_threads(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1) return 1;
    return n > SJ_OPT_MAX_THREADS ? SJ_OPT_MAX_THREADS : (int)n;
}

/* {==== methods by name ====} */

int sj_opt_method_check(const char *method, SjErr *err)
{
    if (!method || !*method || strcmp(method, "adaptive") == 0) return SJ_OK;
    if (strncmp(method, "nlopt:", 6) == 0) {
        SjErr e = {0};
        if (sj_opt_nlopt_check(method + 6, NULL, &e) < 0)
            return sj_err(err, SJ_EINVAL, "opts.method: %s", e.msg);
        return SJ_OK;
    }
    if (strncmp(method, "pagmo:", 6) == 0) {
        SjErr e = {0};
        if (sj_opt_pagmo_check(method + 6, NULL, &e) < 0)
            return sj_err(err, SJ_EINVAL, "opts.method: %s", e.msg);
        return SJ_OK;
    }
    return sj_err(err, SJ_EINVAL,
                  "opts.method: unknown method '%s' (adaptive, nlopt:NAME such as "
                  "nlopt:LN_SBPLX, or pagmo:NAME such as pagmo:cmaes)", method);
}

/* the i-th name of a comma-separated list into buf; 0 past its end */
static int list_item(const char *list, int i, char *buf, size_t n)
{
    while (*list && i > 0)
        if (*list++ == ',') i--, list += *list == ' ';
    if (!*list) return 0;
    size_t len = strcspn(list, ",");
    snprintf(buf, n, "pagmo:%.*s", (int)len, list);
    return 1;
}

int sj_opt_method_name(int i, char *buf, size_t n)
{
    if (i == 0) return snprintf(buf, n, "adaptive"), 1;
    const char *nl = NULL;
    int k = 1;
    for (; (nl = sj_opt_nlopt_name(k - 1)); k++)
        if (k == i) return snprintf(buf, n, "nlopt:%s", nl), 1;
    return list_item(sj_opt_pagmo_names(), i - k, buf, n);
}

/* {==== points ====} */

int sj_optpoint_alloc(SjOptPoint *pt, int dim, int ncon)
{
    memset(pt, 0, sizeof *pt);
    pt->x = calloc((size_t)dim, sizeof *pt->x);
    pt->c = calloc((size_t)(ncon > 0 ? ncon : 1), sizeof *pt->c);
    pt->val = HUGE_VAL;
    if (!pt->x || !pt->c) {
        sj_optpoint_free(pt);
        return SJ_ENOMEM;
    }
    return SJ_OK;
}

void sj_optpoint_free(SjOptPoint *pt)
{
    free(pt->x);
    free(pt->c);
    pt->x = pt->c = NULL;
}

void sj_optpoint_copy(SjOptPoint *dst, const SjOptPoint *src, int dim, int ncon)
{
    memcpy(dst->x, src->x, (size_t)dim * sizeof *dst->x);
    if (ncon > 0) memcpy(dst->c, src->c, (size_t)ncon * sizeof *dst->c);
    dst->obj = src->obj;
    dst->val = src->val;
    dst->ok = src->ok;
}

/* {==== run bookkeeping ====} */

double sj_optrun_value(const SjOptRun *r, double obj, const double *c, int ok)
{
    return ok ? sj_penalty_composite(&r->pen, obj, c) : HUGE_VAL;
}

static void history_add(SjOptRun *r)
{
    if (r->nhist == r->caphist) {
        long cap = r->caphist ? 2 * r->caphist : 64;
        SjOptHistory *h = realloc(r->hist, (size_t)cap * sizeof *h);
        if (!h) {
            r->nomem = 1;
            return;
        }
        r->hist = h;
        r->caphist = cap;
    }
    r->hist[r->nhist++] =
        (SjOptHistory){r->evals, r->best.val, r->best.obj, sj_monotonic_s() - r->t_start};
}

static void call_progress(SjOptRun *r)
{
    const SjOptOptions *o = r->o;
    SjOptProgress p = {
        .evals = r->evals,
        .wall_s = sj_monotonic_s() - r->t_start,
        .value = r->best.val,
        .objective = r->best.obj,
        .feasible = r->have_best && sj_penalty_feasible(&r->pen, r->best.c),
        .x = r->best.x,
        .constraints = r->best.c,
        .restarts = r->restarts,
        .nfront = r->front_x ? r->nfront : 0,
        .front_x = r->front_x,
    };
    if (o->progress(o->progress_ud, &p) != 0 && r->stop == SJ_STOP_NONE)
        r->stop = SJ_STOP_PROGRESS;
}

double sj_optrun_record(SjOptRun *r, const double *x, int rc, double obj, const double *c)
{
    const SjOptOptions *o = r->o;
    int ok = rc == 0 && isfinite(obj);
    for (int j = 0; ok && j < r->ncon; j++) ok = isfinite(c[j]);
    double val = sj_optrun_value(r, obj, c, ok);
    if (!isfinite(val)) ok = 0;
    r->evals++;
    if (!ok) r->failed++;

    if (ok) {
        int feasible = sj_penalty_feasible(&r->pen, c);
        SjOptPoint pt = {(double *)x, (double *)c, obj, val, 1};
        if (!r->have_best || val < r->best.val) {
            sj_optpoint_copy(&r->best, &pt, r->dim, r->ncon);
            r->have_best = 1;
            history_add(r);
            if (isinf(r->stall_ref) || val < r->stall_ref - o->stall_tol * fabs(r->stall_ref)) {
                r->stall_ref = val;
                r->stall_at = r->evals;
            }
        }
        if (feasible && (!r->have_feas || val < r->feas.val)) {
            sj_optpoint_copy(&r->feas, &pt, r->dim, r->ncon);
            r->have_feas = 1;
        }
        if (feasible && obj <= o->target && r->stop == SJ_STOP_NONE) r->stop = SJ_STOP_TARGET;
    }
    if (o->stall_evals > 0 && r->evals - r->stall_at >= o->stall_evals &&
        r->stop == SJ_STOP_NONE)
        r->stop = SJ_STOP_STALL;
    if (o->progress && r->evals >= r->next_progress) {
        r->next_progress += r->progress_every;
        if (r->stop == SJ_STOP_NONE) call_progress(r);
    }
    return val;
}

long sj_optrun_remaining(const SjOptRun *r)
{
    return r->max_evals - r->made;
}

SjOptStop sj_optrun_check(SjOptRun *r)
{
    if (r->stop != SJ_STOP_NONE) return r->stop;
    const SjOptOptions *o = r->o;
    if (o->cancel && *o->cancel) r->stop = SJ_STOP_CANCEL;
    else if (r->made >= r->max_evals) r->stop = SJ_STOP_EVALS;
    else if (o->max_time_s > 0 && sj_monotonic_s() - r->t_start >= o->max_time_s)
        r->stop = SJ_STOP_TIME;
    return r->stop;
}

int sj_optrun_raise(SjOptRun *r)
{
    if (r->ncon == 0 || !r->have_best) return 0;
    int changed = sj_penalty_raise(&r->pen, r->best.c);
    if (!changed) return 0;
    r->best.val = sj_optrun_value(r, r->best.obj, r->best.c, 1);
    if (r->have_feas) {
        r->feas.val = sj_optrun_value(r, r->feas.obj, r->feas.c, 1);
        if (r->feas.val <= r->best.val) sj_optpoint_copy(&r->best, &r->feas, r->dim, r->ncon);
    }
    /* the functional changed: stall counting starts again */
    r->stall_ref = r->best.val;
    r->stall_at = r->evals;
    history_add(r);
    return changed;
}

void sj_optrun_clamp(const SjOptRun *r, double *x)
{
    for (int i = 0; i < r->dim; i++) {
        if (x[i] < r->lo[i]) x[i] = r->lo[i];
        else if (x[i] > r->hi[i]) x[i] = r->hi[i];
    }
}

/* {==== options ====} */

/* islands, population, migrate_every: only meaningful for pagmo methods */
static int check_pagmo_options(const SjOptOptions *o, SjErr *err)
{
    if (o->islands < 0 || o->islands > SJ_OPT_MAX_ISLANDS)
        return sj_err(err, SJ_EINVAL, "opts.islands: must be in 1..%d (got %d)",
                      SJ_OPT_MAX_ISLANDS, o->islands);
    if (o->population < 0 || o->population > SJ_OPT_MAX_POPULATION)
        return sj_err(err, SJ_EINVAL, "opts.population: must be in 1..%d (got %d)",
                      SJ_OPT_MAX_POPULATION, o->population);
    if (o->migrate_every < 0 || o->migrate_every > 1000000)
        return sj_err(err, SJ_EINVAL, "opts.migrate_every: must be in 1..1000000 generations "
                      "(got %d)", o->migrate_every);
    int pagmo = o->method && strncmp(o->method, "pagmo:", 6) == 0;
    if (o->polish) {
        SjErr e = {0};
        if (strncmp(o->polish, "nlopt:LN_", 9) != 0 && strncmp(o->polish, "nlopt:ln_", 9) != 0)
            return sj_err(err, SJ_EINVAL, "opts.polish: a local NLopt method such as "
                          "nlopt:LN_BOBYQA or nlopt:LN_SBPLX (got '%s')", o->polish);
        if (sj_opt_nlopt_check(o->polish + 6, NULL, &e) < 0)
            return sj_err(err, SJ_EINVAL, "opts.polish: %s", e.msg);
        if (o->nobj > 1)
            return sj_err(err, SJ_EINVAL, "opts.polish: not for a multi-objective run");
    }
    long budget = o->max_evals > 0 ? o->max_evals : 10000;
    if (o->polish_evals < 0 || o->polish_evals >= budget)
        return sj_err(err, SJ_EINVAL, "opts.polish_evals: must be in 0..%ld, below the budget "
                      "(got %ld)", budget - 1, o->polish_evals);
    if (o->nobj < 0 || o->nobj > SJ_OPT_MAX_OBJECTIVES)
        return sj_err(err, SJ_EINVAL, "opts.objectives: 1..%d objectives (got %d)",
                      SJ_OPT_MAX_OBJECTIVES, o->nobj);
    if (o->nobj >= 2 && !pagmo)
        return sj_err(err, SJ_EINVAL, "opts.objectives: %d objectives need a multi-objective "
                      "method (pagmo:nsga2, pagmo:moead or pagmo:nspso; method is '%s')", o->nobj,
                      o->method ? o->method : "adaptive");
    if (!pagmo && (o->islands > 1 || o->population > 0 || o->migrate_every > 0))
        return sj_err(err, SJ_EINVAL, "opts.%s: only for the pagmo:NAME methods (method is "
                      "'%s')", o->islands > 1 ? "islands" : o->population > 0 ? "population"
                      : "migrate_every", o->method ? o->method : "adaptive");
    return SJ_OK;
}

static int check_options(const SjOptOptions *o, SjErr *err)
{
    if (o->dim < 1)
        return sj_err(err, SJ_EINVAL, "opts.dim: must be >= 1 parameter (got %d)", o->dim);
    if (!o->lower || !o->upper)
        return sj_err(err, SJ_EINVAL, "opts.bounds: lower and upper bounds are required");
    for (int i = 0; i < o->dim; i++) {
        double lo = o->lower[i], hi = o->upper[i];
        if (isnan(lo) || isnan(hi))
            return sj_err(err, SJ_EINVAL, "opts.bounds[%d]: NaN bound (got {%g, %g})", i + 1,
                          lo, hi);
        if (!isfinite(lo) || !isfinite(hi))
            return sj_err(err, SJ_EINVAL, "opts.bounds[%d]: bounds must be finite (got {%g, %g})",
                          i + 1, lo, hi);
        if (lo > hi)
            return sj_err(err, SJ_EINVAL, "opts.bounds[%d]: lower %g > upper %g", i + 1, lo, hi);
    }
    if (o->x0)
        for (int i = 0; i < o->dim; i++)
            if (!isfinite(o->x0[i]))
                return sj_err(err, SJ_EINVAL, "opts.x0[%d]: must be finite (got %g)", i + 1,
                              o->x0[i]);
    if (o->ncon < 0 || o->ncon > SJ_MAX_CONSTRAINTS)
        return sj_err(err, SJ_EINVAL, "opts.constraints: at most %d (got %d)",
                      SJ_MAX_CONSTRAINTS, o->ncon);
    int rc = sj_opt_method_check(o->method, err);
    if (rc < 0) return rc;
    if (o->threads < 0 || o->threads > SJ_OPT_MAX_THREADS)
        return sj_err(err, SJ_EINVAL, "opts.threads: must be in 0..%d, 0 meaning the core count "
                      "(got %d)", SJ_OPT_MAX_THREADS, o->threads);
    if (o->batch < 0 || o->batch > SJ_OPT_MAX_BATCH)
        return sj_err(err, SJ_EINVAL, "opts.batch: must be in 0..%d, 0 meaning 8 (got %d)",
                      SJ_OPT_MAX_BATCH, o->batch);
    if (o->max_evals < 0)
        return sj_err(err, SJ_EINVAL, "opts.evals: must be >= 0, 0 meaning 10000 (got %ld)",
                      o->max_evals);
    if (!(o->max_time_s >= 0))
        return sj_err(err, SJ_EINVAL, "opts.time: must be >= 0 s, 0 meaning no limit (got %g)",
                      o->max_time_s);
    if (o->stall_evals < 0)
        return sj_err(err, SJ_EINVAL, "opts.stall: must be >= 0 evaluations (got %ld)",
                      o->stall_evals);
    if (!(o->stall_tol >= 0))
        return sj_err(err, SJ_EINVAL, "opts.stall_tol: must be >= 0 (got %g)", o->stall_tol);
    if (o->progress_every < 0)
        return sj_err(err, SJ_EINVAL, "opts.progress_every: must be >= 0 evaluations (got %ld)",
                      o->progress_every);
    if (!(o->penalty_raise == 0 || o->penalty_raise > 1) || !isfinite(o->penalty_raise))
        return sj_err(err, SJ_EINVAL, "opts.penalty_raise: must be > 1, 0 meaning 10 (got %g)",
                      o->penalty_raise);
    return check_pagmo_options(o, err);
}

void sj_opt_result_free(SjOptResult *res)
{
    if (!res) return;
    free(res->x);
    free(res->constraints);
    free(res->holds);
    free(res->penalty_k);
    free(res->history);
    free(res->front_x);
    free(res->front_obj);
    free(res->front_c);
    memset(res, 0, sizeof *res);
}

static int fill_result(SjOptRun *r, SjOptResult *res, const char *method, const double *x0)
{
    int dim = r->dim, ncon = r->ncon;
    size_t nc = (size_t)(ncon > 0 ? ncon : 1);
    res->dim = dim;
    res->ncon = ncon;
    res->x = calloc((size_t)dim, sizeof *res->x);
    res->constraints = calloc(nc, sizeof *res->constraints);
    res->holds = calloc(nc, sizeof *res->holds);
    res->penalty_k = calloc(nc, sizeof *res->penalty_k);
    if (!res->x || !res->constraints || !res->holds || !res->penalty_k) return SJ_ENOMEM;
    if (r->have_best) {
        memcpy(res->x, r->best.x, (size_t)dim * sizeof *res->x);
        if (ncon) memcpy(res->constraints, r->best.c, (size_t)ncon * sizeof *res->constraints);
        res->value = r->best.val;
        res->objective = r->best.obj;
        res->found = 1;
    } else {
        memcpy(res->x, x0, (size_t)dim * sizeof *res->x);
        for (int j = 0; j < ncon; j++) res->constraints[j] = NAN;
        res->value = HUGE_VAL;
        res->objective = NAN;
    }
    res->feasible = res->found;
    for (int j = 0; j < ncon; j++) {
        res->holds[j] = res->found && sj_penalty_holds(&r->pen, j, res->constraints[j]);
        if (!res->holds[j]) res->feasible = 0;
        res->penalty_k[j] = r->pen.k[j];
    }
    res->evals = r->made;
    res->failed_evals = r->failed;
    res->wall_s = sj_monotonic_s() - r->t_start;
    res->stop = r->stop == SJ_STOP_NONE ? SJ_STOP_EVALS : r->stop;
    res->restarts = r->restarts;
    res->threads = r->threads;
    res->seed = r->o->seed;
    snprintf(res->method, sizeof res->method, "%s", method);
    res->history = r->hist;
    res->n_history = r->nhist;
    r->hist = NULL;
    res->nobj = r->nobj;
    res->nfront = r->nfront;
    res->front_x = r->front_x;
    res->front_obj = r->front_obj;
    res->front_c = r->front_c;
    r->front_x = r->front_obj = r->front_c = NULL;
    return SJ_OK;
}

/* The local polish after the method: a local NLopt method from the best
 * point with the rest of the budget (total), starting with steps of 1 % of
 * the box. Skipped when the method stopped for a reason that ends the run
 * (cancel, time, target, progress). */
static int run_polish(SjOptRun *r, const SjOptOptions *o, long total, char *method,
                      size_t method_size, long *polish_at, SjErr *err)
{
    SjOptStop why = r->stop;
    r->max_evals = total;
    if (why == SJ_STOP_CANCEL || why == SJ_STOP_TIME || why == SJ_STOP_TARGET ||
        why == SJ_STOP_PROGRESS || !r->have_best || r->made >= total)
        return SJ_OK;
    char canon[32];
    sj_opt_nlopt_check(o->polish + 6, canon, NULL);
    size_t len = strlen(method);
    snprintf(method + len, method_size - len, "+nlopt:%s", canon);
    r->stop = SJ_STOP_NONE;
    r->stall_ref = r->best.val;
    r->stall_at = r->evals;
    r->nlopt_step0 = 0.01;
    *polish_at = r->made;
    double *start = malloc((size_t)r->dim * sizeof *start);
    if (!start) return sj_err(err, SJ_ENOMEM, "opts.polish: out of memory");
    memcpy(start, r->best.x, (size_t)r->dim * sizeof *start);
    int rc = sj_opt_nlopt(r, start, canon, err);
    free(start);
    return rc;
}

int sj_optimize(const SjOptOptions *o, SjOptEvalFn eval, void *ud, SjOptResult *res,
                SjErr *err)
{
    memset(res, 0, sizeof *res);
    if (!o || !eval) return sj_err(err, SJ_EINVAL, "opts: options and evaluation function required");
    int rc = check_options(o, err);
    if (rc < 0) return rc;

    SjOptRun r;
    memset(&r, 0, sizeof r);
    r.o = o;
    r.eval = eval;
    r.ud = ud;
    r.dim = o->dim;
    r.ncon = o->ncon;
    r.lo = o->lower;
    r.hi = o->upper;
    rc = sj_penalty_init(&r.pen, o->ncon, o->con, "opts.constraints", err);
    if (rc < 0) return rc;
    if (o->penalty_raise > 0) r.pen.raise = o->penalty_raise;
    r.max_evals = o->max_evals > 0 ? o->max_evals : 10000;
    r.progress_every = o->progress_every > 0 ? o->progress_every : 100;
    r.next_progress = r.progress_every;
    r.threads = o->threads > 0 ? o->threads : sj_opt_default_threads();
    r.stall_ref = HUGE_VAL;
    r.t_start = sj_monotonic_s();
    r.nobj = o->nobj > 1 ? o->nobj : 1;

    double *x0 = malloc((size_t)o->dim * sizeof *x0);
    if (!x0 || sj_optpoint_alloc(&r.best, r.dim, r.ncon) < 0 ||
        sj_optpoint_alloc(&r.feas, r.dim, r.ncon) < 0) {
        free(x0);
        sj_optpoint_free(&r.best);
        sj_optpoint_free(&r.feas);
        return sj_err(err, SJ_ENOMEM, "opts.dim: out of memory for %d parameters", o->dim);
    }
    for (int i = 0; i < o->dim; i++)
        x0[i] = o->x0 ? o->x0[i] : 0.5 * (o->lower[i] + o->upper[i]);
    sj_optrun_clamp(&r, x0);

    /* a polish keeps its share of the budget from the method */
    long total = r.max_evals, polish_share = 0;
    if (o->polish) {
        polish_share = o->polish_evals > 0 ? o->polish_evals : total / 5;
        r.max_evals = total - polish_share;
    }
    char method[48] = "adaptive";
    if (o->method && strncmp(o->method, "nlopt:", 6) == 0) {
        char canon[32];
        sj_opt_nlopt_check(o->method + 6, canon, NULL);
        snprintf(method, sizeof method, "nlopt:%s", canon);
        r.threads = 1;
        rc = sj_opt_nlopt(&r, x0, canon, err);
    } else if (o->method && strncmp(o->method, "pagmo:", 6) == 0) {
        char canon[32];
        sj_opt_pagmo_check(o->method + 6, canon, NULL);
        snprintf(method, sizeof method, "pagmo:%s", canon);
        rc = sj_opt_pagmo(&r, x0, canon, err);
    } else {
        rc = sj_opt_adaptive(&r, x0, err);
    }
    long polish_at = 0;
    if (rc >= 0 && o->polish) rc = run_polish(&r, o, total, method, sizeof method, &polish_at, err);
    if (rc >= 0 && r.nomem) rc = sj_err(err, SJ_ENOMEM, "opts: out of memory for the history");
    if (rc >= 0) {
        rc = fill_result(&r, res, method, x0);
        if (rc < 0) sj_err(err, rc, "opts: out of memory for the result");
        res->polish_at = polish_at;
    }
    if (rc < 0) sj_opt_result_free(res);
    free(r.hist);
    free(r.front_x);
    free(r.front_obj);
    free(r.front_c);
    free(x0);
    sj_optpoint_free(&r.best);
    sj_optpoint_free(&r.feas);
    return rc;
}

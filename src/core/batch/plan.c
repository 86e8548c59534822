#include "plan.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crng.h"
#include "flight.h"

size_t sj_plan_record_size(const SjPlan *p)
{
    return sizeof(SjPointHead) + sizeof(double) * (size_t)(p->ninput + p->noutput);
}

void sj_plan_init(SjPlan *p, const SjScenario *base)
{
    memset(p, 0, sizeof *p);
    p->base = *base;
    p->kind = SJ_PLAN_GRID;
    p->design = SJ_DESIGN_RANDOM;
    p->run = SJ_RUN_FLIGHT;
    sj_sched_options_init(&p->opt);
}

static int add_input(SjPlan *p, const char *path, SjErr *err, SjPlanInput **out)
{
    if (p->ninput >= SJ_PLAN_MAX_INPUTS)
        return sj_err(err, SJ_EINVAL, "\"%s\": at most %d inputs in a plan", path, SJ_PLAN_MAX_INPUTS);
    if (strlen(path) >= sizeof p->input[0].path) return sj_err(err, SJ_ENOTFOUND, "\"%.60s...\": unknown field path", path);
    for (int j = 0; j < p->ninput; j++)
        if (!strcmp(p->input[j].path, path)) return sj_err(err, SJ_EINVAL, "\"%s\": given twice", path);
    SjPlanInput *in = &p->input[p->ninput];
    memset(in, 0, sizeof *in);
    int rc = sj_input_find(path, &in->in, err);
    if (!rc) rc = sj_input_check_base(&in->in, &p->base, err);
    if (rc) return rc;
    snprintf(in->path, sizeof in->path, "%s", path);
    in->nominal = sj_input_get(&in->in, &p->base);
    *out = in;
    return SJ_OK;
}

int sj_plan_add_axis(SjPlan *p, const char *path, const double *values, long n, SjErr *err)
{
    SjPlanInput *in;
    if (n < 1) return sj_err(err, SJ_EINVAL, "grid axis \"%s\": needs at least one value", path);
    for (long k = 0; k < n; k++)
        if (!isfinite(values[k]))
            return sj_err(err, SJ_EINVAL, "grid axis \"%s\": value %ld is not finite (got %g)", path, k + 1, values[k]);
    int rc = add_input(p, path, err, &in);
    if (rc) return rc;
    in->values = values;
    in->nvalues = n;
    p->ninput++;
    return SJ_OK;
}

int sj_plan_add_dispersion(SjPlan *p, const char *path, const SjDist *d, const char *what, SjErr *err)
{
    SjPlanInput *in;
    char label[128];
    snprintf(label, sizeof label, "%s[\"%s\"]", what, path);
    int rc = sj_dist_check(d, label, err);
    if (rc) return rc;
    if ((rc = add_input(p, path, err, &in))) return rc;
    in->dist = *d;
    p->ninput++;
    return SJ_OK;
}

int sj_plan_add_output(SjPlan *p, const char *name, SjErr *err)
{
    if (p->noutput >= SJ_PLAN_MAX_OUTPUTS)
        return sj_err(err, SJ_EINVAL, "outputs: at most %d", SJ_PLAN_MAX_OUTPUTS);
    SjPlanOutput *o = &p->output[p->noutput];
    if (strlen(name) >= sizeof o->name) return sj_err(err, SJ_ENOTFOUND, "outputs: \"%.40s...\": unknown output", name);
    for (int j = 0; j < p->noutput; j++)
        if (!strcmp(p->output[j].name, name)) return sj_err(err, SJ_EINVAL, "outputs: \"%s\" given twice", name);
    SjErr e = {0};
    o->in_summary = sj_output_find(name, &o->out, &e) == SJ_OK;
    if (!o->in_summary) {
        /* a user function may return outputs of its own (no unit) */
        if (p->run != SJ_RUN_USER) return sj_err(err, e.code, "outputs: %s", e.msg);
        o->out.q = -1;
        o->out.unit = "";
    }
    snprintf(o->name, sizeof o->name, "%s", name);
    p->noutput++;
    return SJ_OK;
}

int sj_plan_add_event(SjPlan *p, const char *text, SjErr *err)
{
    if (p->nevent >= SJ_PLAN_MAX_EVENTS) return sj_err(err, SJ_EINVAL, "events: at most %d", SJ_PLAN_MAX_EVENTS);
    SjPlanEvent *ev = &p->event[p->nevent];
    const char *s = text;
    while (isspace((unsigned char)*s)) s++;
    const char *name = s;
    while (isalnum((unsigned char)*s) || *s == '_') s++;
    size_t len = (size_t)(s - name);
    while (isspace((unsigned char)*s)) s++;
    int cmp;
    if (s[0] == '<') cmp = s[1] == '=' ? SJ_CMP_LE : SJ_CMP_LT;
    else if (s[0] == '>') cmp = s[1] == '=' ? SJ_CMP_GE : SJ_CMP_GT;
    else cmp = -1;
    if (len == 0 || cmp < 0)
        return sj_err(err, SJ_EINVAL, "events: \"%s\": expected \"OUTPUT OP NUMBER\" with OP one of < <= > >=", text);
    s += (cmp == SJ_CMP_LE || cmp == SJ_CMP_GE) ? 2 : 1;
    if (strchr("<>=!", *s))
        return sj_err(err, SJ_EINVAL, "events: \"%s\": expected \"OUTPUT OP NUMBER\" with OP one of < <= > >=", text);
    char *end;
    double bound = strtod(s, &end);
    while (isspace((unsigned char)*end)) end++;
    if (end == s || *end || !isfinite(bound))
        return sj_err(err, SJ_EINVAL, "events: \"%s\": the bound is not a finite number", text);
    ev->output = -1;
    for (int j = 0; j < p->noutput; j++)
        if (strlen(p->output[j].name) == len && !strncmp(p->output[j].name, name, len)) ev->output = j;
    if (ev->output < 0)
        return sj_err(err, SJ_EINVAL, "events: \"%s\": \"%.*s\" is not one of the plan's outputs", text, (int)len, name);
    ev->cmp = cmp;
    ev->bound = bound;
    snprintf(ev->text, sizeof ev->text, "%s", text);
    p->nevent++;
    return SJ_OK;
}

int sj_plan_finish(SjPlan *p, SjErr *err)
{
    if (p->noutput == 0) return sj_err(err, SJ_EINVAL, "outputs: none given");
    if (p->kind == SJ_PLAN_GRID) {
        if (p->ninput == 0) return sj_err(err, SJ_EINVAL, "grid: no axes given");
        double total = 1;
        for (int j = 0; j < p->ninput; j++) total *= (double)p->input[j].nvalues;
        if (total > SJ_PLAN_MAX_POINTS)
            return sj_err(err, SJ_EINVAL, "grid: %.0f points is more than the limit of %ld", total, SJ_PLAN_MAX_POINTS);
        p->n = (long)total;
    }
    if (p->n < 1 || p->n > SJ_PLAN_MAX_POINTS)
        return sj_err(err, SJ_EINVAL, "samples: must be in 1 .. %ld (got %ld)", SJ_PLAN_MAX_POINTS, p->n);
    if (p->kind == SJ_PLAN_LIST && !p->list) return sj_err(err, SJ_EINVAL, "points: no list given");
    if (p->kind == SJ_PLAN_DESIGN && p->design == SJ_DESIGN_SOBOL) {
        if (p->ninput > SJ_SOBOL_MAX_DIM)
            return sj_err(err, SJ_EINVAL, "design sobol: at most %d inputs (got %d)", SJ_SOBOL_MAX_DIM, p->ninput);
        if (p->n > 0xffffffffL) return sj_err(err, SJ_EINVAL, "design sobol: at most 2^32 points");
    }
    SjErr e = {0};
    if (sj_scenario_check(&p->base, &e)) return sj_err(err, e.code, "base: %s", e.msg);
    return SJ_OK;
}

void sj_plan_inputs(const SjPlan *p, long i, double *x)
{
    switch (p->kind) {
    case SJ_PLAN_GRID: {
        long rest = i; /* mixed radix, the last axis fastest */
        for (int j = p->ninput - 1; j >= 0; j--) {
            const SjPlanInput *in = &p->input[j];
            x[j] = in->values[rest % in->nvalues];
            rest /= in->nvalues;
        }
        return;
    }
    case SJ_PLAN_LIST:
        memcpy(x, p->list + (size_t)i * p->ninput, sizeof *x * (size_t)p->ninput);
        return;
    case SJ_PLAN_DESIGN:
        for (int j = 0; j < p->ninput; j++) {
            const SjPlanInput *in = &p->input[j];
            double u = sj_design_u(p->design, p->seed, (uint64_t)p->n, (uint64_t)i, (uint32_t)j);
            x[j] = sj_dist_value(&in->dist, in->nominal, u);
        }
        return;
    }
}

/* the jitter of burn b for input j (the grid and list forms give one
 * value for every burn) */
static double burn_jitter(const SjPlan *p, long i, int j, int b, double x_first)
{
    if (p->kind != SJ_PLAN_DESIGN || b == 0) return x_first;
    double u = sj_crng_uniform(p->seed, (uint64_t)i, 1024u + 256u * (uint32_t)j + (uint32_t)b, 0);
    return sj_dist_value(&p->input[j].dist, 0, u);
}

int sj_plan_scenario(const SjPlan *p, long i, const double *x, SjScenario *sc, SjErr *err)
{
    *sc = p->base;
    for (int j = 0; j < p->ninput; j++) {
        const SjPlanInput *in = &p->input[j];
        switch (in->in.kind) {
        case SJ_INPUT_FIELD:
        case SJ_INPUT_ISP_CONST:
            sj_input_set(&in->in, sc, x[j]);
            break;
        case SJ_INPUT_ISP_SCALE:
            if (!(x[j] > 0) || !isfinite(x[j]))
                return sj_err(err, SJ_EINVAL, "engine.isp_scale: must be > 0 (got %g)", x[j]);
            sj_input_scale_isp(sc, x[j]);
            break;
        case SJ_INPUT_BURN_ON:
        case SJ_INPUT_BURN_OFF:
            for (int b = 0; b < sc->schedule.n; b++) {
                double d = burn_jitter(p, i, j, b, x[j]);
                /* the engine cannot switch before the basic segment starts */
                double *t = in->in.kind == SJ_INPUT_BURN_ON ? &sc->schedule.burn[b].on_s : &sc->schedule.burn[b].off_s;
                *t = fmax(*t + d, 0);
            }
            break;
        }
    }
    return sj_scenario_check(sc, err);
}

void sj_plan_work_init(SjPlanWork *w)
{
    memset(w, 0, sizeof *w);
    sj_traj_init(&w->tr);
}

void sj_plan_work_free(SjPlanWork *w)
{
    sj_traj_free(&w->tr);
}

static void point_fail(SjPointHead *h, double *y, int nout, const char *msg)
{
    h->failed = 1;
    snprintf(h->msg, sizeof h->msg, "%.*s", (int)sizeof h->msg - 1, msg);
    for (int k = 0; k < nout; k++) y[k] = NAN;
}

static int run_optimize(const SjPlan *p, const SjScenario *sc, SjCancelFlag *cancel, SjSummary *sum, SjErr *err)
{
    SjSchedOptions o = p->opt;
    o.opt.threads = 1;
    o.opt.cancel = cancel;
    o.opt.progress = NULL;
    SjSchedResult r;
    memset(&r, 0, sizeof r);
    int rc = sj_sched_optimize(sc, &o, &r, err);
    if (rc == SJ_OK) {
        if (r.opt.stop == SJ_STOP_CANCEL) rc = SJ_EINTR;
        else if (!r.flight_ok) rc = sj_err(err, SJ_EINVAL, "optimize: no schedule found that ends on the ground");
        else *sum = r.trajectory.sum;
    }
    sj_sched_result_free(&r);
    return rc;
}

int sj_plan_eval(const SjPlan *p, SjPlanWork *w, int thread, long i, void *rec, SjCancelFlag *cancel)
{
    SjPointHead *h = rec;
    double *x = (double *)(h + 1), *y = x + p->ninput;
    sj_plan_inputs(p, i, x);
    SjErr err = {0};
    if (sj_plan_scenario(p, i, x, &w->sc, &err)) {
        point_fail(h, y, p->noutput, err.msg);
        return SJ_OK;
    }
    if (p->run == SJ_RUN_USER) {
        for (int k = 0; k < p->noutput; k++) y[k] = NAN;
        int rc = p->user(p->user_ud, thread, i, &w->sc, x, y, &err);
        if (rc == SJ_EINTR) return rc;
        if (rc) point_fail(h, y, p->noutput, err.msg[0] ? err.msg : "the point function failed");
        return SJ_OK;
    }
    const SjSummary *sum = &w->tr.sum;
    SjSummary best;
    int rc;
    if (p->run == SJ_RUN_OPTIMIZE) {
        rc = run_optimize(p, &w->sc, cancel, &best, &err);
        sum = &best;
    } else {
        w->sc.output.dt = 0; /* no rows: the summary is all a point keeps */
        rc = sj_simulate(&w->sc, cancel, &w->tr, &err);
    }
    if (rc == SJ_EINTR) return rc;
    if (rc) {
        point_fail(h, y, p->noutput, err.msg);
        return SJ_OK;
    }
    for (int k = 0; k < p->noutput; k++) y[k] = sj_output_get(&p->output[k].out, sum);
    return SJ_OK;
}

void sj_shard_range(long n, int k, int count, long *first, long *end)
{
    *first = (long)((__int128)n * (k - 1) / count);
    *end = (long)((__int128)n * k / count);
}

#include "plan_stats.h"

#include <math.h>
#include <string.h>

const double sj_plan_pct[SJ_PLAN_NPCT] = {0.01, 0.05, 0.50, 0.95, 0.99};

void sj_plan_stats_init(SjPlanStats *s, const SjPlan *p, long exact_values)
{
    memset(s, 0, sizeof *s);
    s->noutput = p->noutput;
    s->nevent = p->nevent;
    long cap = exact_values == 0 ? SJ_PLAN_EXACT_VALUES : exact_values < 0 ? 0 : exact_values;
    for (int k = 0; k < p->noutput; k++) sj_stat_init(&s->out[k], p->noutput ? cap / p->noutput : 0);
}

void sj_plan_stats_free(SjPlanStats *s)
{
    for (int k = 0; k < s->noutput; k++) sj_stat_free(&s->out[k]);
}

static int holds(const SjPlanEvent *e, double v)
{
    switch (e->cmp) {
    case SJ_CMP_LT: return v < e->bound;
    case SJ_CMP_LE: return v <= e->bound;
    case SJ_CMP_GT: return v > e->bound;
    default: return v >= e->bound;
    }
}

int sj_plan_stats_add(SjPlanStats *s, const SjPlan *p, const void *rec)
{
    const SjPointHead *h = rec;
    const double *y = sj_point_x(rec) + p->ninput;
    s->n++;
    if (h->failed) s->failed++;
    int rc = 0;
    for (int k = 0; k < p->noutput; k++) {
        int r = sj_stat_add(&s->out[k], h->failed ? NAN : y[k]);
        if (r && !rc) rc = r;
    }
    if (!h->failed)
        for (int e = 0; e < p->nevent; e++) s->event_count[e] += holds(&p->event[e], y[p->event[e].output]);
    return rc;
}

void sj_plan_stats_output(SjPlanStats *s, int k, SjOutputStats *o)
{
    SjStat *st = &s->out[k];
    o->n = st->m.n;
    o->failed = st->failed;
    o->mean = st->m.n ? st->m.mean : NAN;
    o->sd = sj_moments_sd(&st->m);
    o->se = sj_moments_se(&st->m);
    o->min = st->m.n ? st->m.min : NAN;
    o->max = st->m.n ? st->m.max : NAN;
    for (int j = 0; j < SJ_PLAN_NPCT; j++) o->pct[j] = sj_stat_quantile(st, sj_plan_pct[j]);
    o->exact = st->exact;
}

double sj_plan_stats_event(const SjPlanStats *s, int e)
{
    long ok = s->n - s->failed;
    return ok > 0 ? (double)s->event_count[e] / (double)ok : NAN;
}

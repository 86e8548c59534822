#include "schedule_front.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "front.h"
#include "schedule_opt.h"

double sj_sched_obj_phi(const SjSchedObjQty *q, double v, double scale)
{
    if (!(scale > 0) || !isfinite(scale)) scale = 1;
    if (q->maximise) return scale / fmax(v, 1e-6 * scale);
    return fmax(v, 0) / scale;
}

void sj_sched_front_free(SjSchedFront *f)
{
    if (!f) return;
    free(f->x);
    free(f->values);
    free(f->summary);
    free(f->schedule);
    f->x = f->values = NULL;
    f->summary = NULL;
    f->schedule = NULL;
    f->n = 0;
}

/* y = the values as minimised (maximised quantities negated) */
static void to_min(const SjSchedFront *f, const double *v, double *y)
{
    for (int k = 0; k < f->nobj; k++) y[k] = f->obj[k].maximise ? -v[k] : v[k];
}

/* drops the points that the re-flown values show dominated (or repeated) */
static void keep_nondominated(SjSchedFront *f)
{
    int m = f->nobj, w = 0;
    double yi[SJ_OPT_MAX_OBJECTIVES], yj[SJ_OPT_MAX_OBJECTIVES];
    for (int i = 0; i < f->n; i++) {
        to_min(f, f->values + i * m, yi);
        int out = 0;
        for (int j = 0; j < f->n && !out; j++) {
            if (j == i) continue;
            to_min(f, f->values + j * m, yj);
            int same = memcmp(yi, yj, (size_t)m * sizeof *yi) == 0;
            out = sj_front_dominates(yj, yi, m) || (same && j < i);
        }
        if (out) continue;
        if (w != i) {
            memcpy(f->x + w * f->dim, f->x + i * f->dim, (size_t)f->dim * sizeof *f->x);
            memcpy(f->values + w * m, f->values + i * m, (size_t)m * sizeof *f->values);
            f->summary[w] = f->summary[i];
            f->schedule[w] = f->schedule[i];
        }
        w++;
    }
    f->n = w;
}

static int fly(const SjScenario *sc, const SjParam *p, const double *x, SjSchedFront *f, int i,
               SjScenario *work, SjTrajectory *tr, SjErr *err)
{
    if (sj_param_to_schedule(p, x, &f->schedule[i], NULL) < 0) f->schedule[i] = sc->schedule;
    *work = *sc;
    work->output.dt = 0;
    work->schedule = f->schedule[i];
    int rc = sj_simulate(work, NULL, tr, err);
    if (rc == SJ_ENOMEM) return rc;
    f->summary[i] = tr->sum;
    for (int k = 0; k < f->nobj; k++)
        f->values[i * f->nobj + k] = sj_summary_value(&tr->sum, f->obj[k].qty);
    return SJ_OK;
}

int sj_sched_front_build(const SjScenario *sc, const SjParam *p, const SjOptResult *opt,
                         int nobj, const SjSchedObjQty *obj, const double *ref,
                         SjSchedFront *f, SjErr *err)
{
    memset(f, 0, sizeof *f);
    f->knee = -1;
    f->nobj = nobj;
    f->dim = p->dim;
    memcpy(f->obj, obj, (size_t)nobj * sizeof *obj);
    int n = opt->nfront, m = nobj;
    size_t nn = (size_t)(n > 0 ? n : 1);
    f->x = malloc(nn * (size_t)p->dim * sizeof *f->x);
    f->values = malloc(nn * (size_t)m * sizeof *f->values);
    f->summary = malloc(nn * sizeof *f->summary);
    f->schedule = malloc(nn * sizeof *f->schedule);
    SjScenario *work = malloc(sizeof *work);
    SjTrajectory tr;
    sj_traj_init(&tr);
    int rc = SJ_OK;
    if (!f->x || !f->values || !f->summary || !f->schedule || !work) {
        rc = sj_err(err, SJ_ENOMEM, "opts.objectives: out of memory for a front of %d", n);
        goto done;
    }
    memcpy(f->x, opt->front_x, (size_t)n * (size_t)p->dim * sizeof *f->x);
    f->n = n;
    for (int i = 0; i < n && rc == SJ_OK; i++)
        rc = fly(sc, p, f->x + i * p->dim, f, i, work, &tr, err);
    if (rc < 0) goto done;
    keep_nondominated(f);
    if (f->n == 0) goto done;

    double *y = malloc((size_t)f->n * (size_t)m * sizeof *y);
    if (!y) {
        rc = sj_err(err, SJ_ENOMEM, "opts.objectives: out of memory for the hypervolume");
        goto done;
    }
    for (int i = 0; i < f->n; i++) to_min(f, f->values + i * m, y + i * m);
    double r[SJ_OPT_MAX_OBJECTIVES];
    if (ref) {
        f->ref_given = 1;
        memcpy(f->ref, ref, (size_t)m * sizeof *ref);
        to_min(f, ref, r);
    } else {
        for (int k = 0; k < m; k++) {
            double lo = HUGE_VAL, hi = -HUGE_VAL;
            for (int i = 0; i < f->n; i++) lo = fmin(lo, y[i * m + k]), hi = fmax(hi, y[i * m + k]);
            double ext = hi > lo ? hi - lo : fabs(hi) > 0 ? fabs(hi) : 1;
            r[k] = hi + 0.1 * ext;
            f->ref[k] = obj[k].maximise ? -r[k] : r[k];
        }
    }
    rc = sj_front_hypervolume(y, f->n, m, r, &f->hypervolume, "opts.ref", err);
    f->knee = sj_front_knee(y, f->n, m);
    free(y);
done:
    sj_traj_free(&tr);
    free(work);
    if (rc < 0) sj_sched_front_free(f);
    return rc;
}

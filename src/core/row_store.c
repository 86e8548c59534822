#include "row_store.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

SjRowStore *sj_rows_begin(SjTrajectory *tr, const SjScenario *sc, int ny)
{
    if (!tr->store && !(tr->store = calloc(1, sizeof *tr->store))) return NULL;
    SjRowStore *st = tr->store;
    if (st->knot && st->ny != ny) { /* another state dimension: the buffers are another stride */
        free(st->knot), free(st->meta);
        st->knot = NULL, st->meta = NULL, st->kcap = 0;
    }
    st->vehicle = sc->vehicle;
    st->engine = sc->engine;
    st->earth = sc->earth;
    st->max_rows = sc->output.max_rows;
    st->ny = ny;
    st->stride = 1 + 2 * ny;
    st->out_t0 = sc->start.t;
    st->out_dt = sc->output.dt > 0 ? sc->output.dt : 0;
    st->out_rows = 0;
    st->nk = st->nm = st->last_state = 0;
    tr->lazy = 1;
    return st;
}

void sj_rows_free(SjRowStore *st)
{
    if (!st) return;
    free(st->knot);
    free(st->meta);
    free(st->model);
    free(st);
}

static int same_model(const SjRowModel *a, const SjRowModel *b)
{
    return a->engine == b->engine && a->lift_on == b->lift_on && a->cruise == b->cruise &&
           a->throttle == b->throttle && a->cruise_H == b->cruise_H && a->cruise_V == b->cruise_V &&
           a->booster_thrust_N == b->booster_thrust_N && a->booster_flow_kgs == b->booster_flow_kgs &&
           a->slide_M == b->slide_M;
}

/* the index of m in the store: the last model when it is the same */
static int model_index(SjRowStore *st, const SjRowModel *m, size_t *index)
{
    if (st->nm && same_model(&st->model[st->nm - 1], m)) {
        *index = st->nm - 1;
        return SJ_OK;
    }
    if (st->nm == st->mcap) {
        size_t cap = st->mcap ? 2 * st->mcap : 16;
        SjRowModel *p = realloc(st->model, cap * sizeof *p);
        if (!p) return SJ_ENOMEM;
        st->model = p;
        st->mcap = cap;
    }
    st->model[st->nm] = *m;
    *index = st->nm++;
    return SJ_OK;
}

int sj_rows_knot(SjRowStore *st, int kind, double t, const double *y, const double *f, const SjRowModel *m)
{
    size_t mi;
    if (model_index(st, m, &mi)) return SJ_ENOMEM;
    if (st->nk == st->kcap) {
        size_t cap = st->kcap ? 2 * st->kcap : 256;
        double *k = realloc(st->knot, cap * (size_t)st->stride * sizeof *k);
        if (k) st->knot = k;
        unsigned *meta = k ? realloc(st->meta, cap * sizeof *meta) : NULL;
        if (!meta) return SJ_ENOMEM;
        st->meta = meta;
        st->kcap = cap;
    }
    double *k = st->knot + st->nk * (size_t)st->stride;
    size_t ny = (size_t)st->ny;
    k[0] = t;
    memcpy(k + 1, y, ny * sizeof *y);
    if (f) memcpy(k + 1 + ny, f, ny * sizeof *f);
    else memset(k + 1 + ny, 0, ny * sizeof *f);
    st->meta[st->nk] = (unsigned)kind | (unsigned)mi << 2;
    st->nk++;
    if (kind != SJ_KNOT_ROW) st->last_state = st->nk;
    return SJ_OK;
}

/* Does the last state knot hold (t, y, f) bit for bit? */
static int continues(const SjRowStore *st, double t, const double *y, const double *f)
{
    if (!st->last_state) return 0;
    const double *k = st->knot + (st->last_state - 1) * (size_t)st->stride;
    size_t ny = (size_t)st->ny;
    if (memcmp(k, &t, sizeof t) != 0) return 0;
    return memcmp(k + 1, y, ny * sizeof *y) == 0 &&
           memcmp(k + 1 + ny, f, ny * sizeof *f) == 0;
}

int sj_rows_step(SjRowStore *st, double t0, const double *y0, const double *f0, double t1, const double *y1,
                 const double *f1, const SjRowModel *m)
{
    if (!(st->out_dt > 0)) return SJ_OK; /* no rows inside steps: only the ROW knots */
    if (!continues(st, t0, y0, f0) && sj_rows_knot(st, SJ_KNOT_FROM, t0, y0, f0, m)) return SJ_ENOMEM;
    return sj_rows_knot(st, SJ_KNOT_STEP, t1, y1, f1, m);
}

/* the instant of index k, as flight_rows.c computes it */
static double instant(const SjRowStore *st, long k) { return st->out_t0 + (double)k * st->out_dt; }

/* the last index from k on whose instant is at or before t (k - 1: none);
 * a guess by division, made exact by the instants' own arithmetic */
static long last_at(const SjRowStore *st, double t, long k)
{
    double g = floor((t - st->out_t0) / st->out_dt);
    long j = g < (double)k ? k - 1 : g > 1e15 ? (long)1e15 : (long)g;
    while (j >= k && instant(st, j) > t) j--;
    while (instant(st, j + 1) <= t) j++;
    return j;
}

long sj_rows_passed(const SjRowStore *st, double t0, double t1, long *k)
{
    if (!(st->out_dt > 0) || instant(st, *k) > t1) return 0; /* most steps at a small output.dt hold none */
    long first = instant(st, *k) > t0 ? *k : last_at(st, t0, *k) + 1; /* the instants after t0 */
    long last = *k;
    if ((t1 - t0) < 8 * st->out_dt) { /* a few: counted as the rows are made */
        while (instant(st, last + 1) <= t1) last++;
    } else {
        last = last_at(st, t1, *k);
    }
    *k = last + 1;
    return last >= first ? last - first + 1 : 0;
}

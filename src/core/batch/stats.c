#include "stats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sj_error.h"

/* {==== moments ====} */

void sj_moments_init(SjMoments *m)
{
    m->n = 0;
    m->mean = m->m2 = 0;
    m->min = INFINITY;
    m->max = -INFINITY;
}

void sj_moments_add(SjMoments *m, double x)
{
    m->n++;
    double d = x - m->mean;
    m->mean += d / (double)m->n;
    m->m2 += d * (x - m->mean);
    if (x < m->min) m->min = x;
    if (x > m->max) m->max = x;
}

void sj_moments_merge(SjMoments *m, const SjMoments *o)
{
    if (o->n == 0) return;
    if (m->n == 0) {
        *m = *o;
        return;
    }
    double n = (double)(m->n + o->n), d = o->mean - m->mean;
    m->mean += d * (double)o->n / n;
    m->m2 += o->m2 + d * d * (double)m->n * (double)o->n / n;
    m->n += o->n;
    if (o->min < m->min) m->min = o->min;
    if (o->max > m->max) m->max = o->max;
}

double sj_moments_sd(const SjMoments *m)
{
    return m->n > 1 ? sqrt(fmax(m->m2, 0) / (double)(m->n - 1)) : NAN;
}

double sj_moments_se(const SjMoments *m)
{
    return m->n > 1 ? sj_moments_sd(m) / sqrt((double)m->n) : NAN;
}

/* {==== the sketch ====} */

void sj_sketch_init(SjSketch *s, double alpha)
{
    memset(s, 0, sizeof *s);
    s->alpha = alpha > 0 && alpha < 1 ? alpha : SJ_SKETCH_ALPHA;
    s->gamma = (1 + s->alpha) / (1 - s->alpha);
    s->log_gamma = log(s->gamma);
    s->min = INFINITY;
    s->max = -INFINITY;
}

void sj_sketch_free(SjSketch *s)
{
    free(s->pos.count);
    free(s->neg.count);
    s->pos.count = s->neg.count = NULL;
    s->pos.n = s->neg.n = 0;
}

/* makes room for buckets k .. k + span - 1 of another store's range, or
 * for one key; folds the lowest buckets when the range would pass the cap */
static int store_cover(SjSketchStore *st, int klo, int khi)
{
    if (st->n > 0) {
        if (st->lo < klo) klo = st->lo;
        if (st->lo + st->n - 1 > khi) khi = st->lo + st->n - 1;
    }
    long want = (long)khi - klo + 1;
    if (want > SJ_SKETCH_MAX_BINS) klo = khi - SJ_SKETCH_MAX_BINS + 1, want = SJ_SKETCH_MAX_BINS;
    if (st->n > 0 && klo == st->lo && want == st->n) return SJ_OK;
    long *c = calloc((size_t)want, sizeof *c);
    if (!c) return SJ_ENOMEM;
    for (int i = 0; i < st->n; i++) {
        long k = (long)st->lo + i - klo;
        c[k < 0 ? 0 : k] += st->count[i];
    }
    free(st->count);
    st->count = c;
    st->lo = klo;
    st->n = (int)want;
    return SJ_OK;
}

static int store_add(SjSketchStore *st, int k, long count)
{
    if (st->n == 0 || k < st->lo || k >= st->lo + st->n) {
        /* grow by at least half again, so that a sweep of rising values
         * does not reallocate for every new bucket */
        int lo = k, hi = k;
        if (st->n > 0) {
            int grow = st->n / 2 + 16;
            if (k < st->lo) lo = k - grow;
            else hi = k + grow;
        }
        int rc = store_cover(st, lo, hi);
        if (rc) return rc;
    }
    long i = (long)k - st->lo;
    st->count[i < 0 ? 0 : i] += count;
    return SJ_OK;
}

static int key_of(const SjSketch *s, double a)
{
    double k = ceil(log(a) / s->log_gamma);
    if (k > 1e9) k = 1e9;
    if (k < -1e9) k = -1e9;
    return (int)k;
}

int sj_sketch_add(SjSketch *s, double x)
{
    if (!isfinite(x)) return SJ_EINVAL;
    int rc = SJ_OK;
    if (fabs(x) < 1e-300) s->zero++;
    else if (x > 0) rc = store_add(&s->pos, key_of(s, x), 1);
    else rc = store_add(&s->neg, key_of(s, -x), 1);
    if (rc) return rc;
    s->n++;
    if (x < s->min) s->min = x;
    if (x > s->max) s->max = x;
    return SJ_OK;
}

static int store_merge(SjSketchStore *st, const SjSketchStore *o)
{
    if (o->n == 0) return SJ_OK;
    int rc = store_cover(st, o->lo, o->lo + o->n - 1);
    if (rc) return rc;
    for (int i = 0; i < o->n; i++)
        if (o->count[i] && (rc = store_add(st, o->lo + i, o->count[i]))) return rc;
    return SJ_OK;
}

int sj_sketch_merge(SjSketch *s, const SjSketch *o)
{
    int rc = store_merge(&s->pos, &o->pos);
    if (!rc) rc = store_merge(&s->neg, &o->neg);
    if (rc) return rc;
    s->zero += o->zero;
    s->n += o->n;
    if (o->min < s->min) s->min = o->min;
    if (o->max > s->max) s->max = o->max;
    return SJ_OK;
}

double sj_sketch_quantile(const SjSketch *s, double p)
{
    if (s->n == 0 || !(p >= 0 && p <= 1)) return NAN;
    if (p == 0) return s->min;
    if (p == 1) return s->max;
    long rank = (long)floor(p * (double)(s->n - 1)), cum = 0;
    double v = s->max;
    int found = 0;
    for (int i = s->neg.n - 1; i >= 0 && !found; i--) {
        cum += s->neg.count[i];
        if (cum > rank) v = -2 * pow(s->gamma, s->neg.lo + i) / (s->gamma + 1), found = 1;
    }
    if (!found && (cum += s->zero) > rank) v = 0, found = 1;
    for (int i = 0; i < s->pos.n && !found; i++) {
        cum += s->pos.count[i];
        if (cum > rank) v = 2 * pow(s->gamma, s->pos.lo + i) / (s->gamma + 1), found = 1;
    }
    return fmin(fmax(v, s->min), s->max);
}

/* {==== values, exact quantiles ====} */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void sj_sort_doubles(double *x, long n)
{
    if (n > 1) qsort(x, (size_t)n, sizeof *x, cmp_double);
}

double sj_quantile_sorted(const double *x, long n, double p)
{
    if (n <= 0 || !(p >= 0 && p <= 1)) return NAN;
    double h = p * (double)(n - 1);
    long lo = (long)floor(h);
    if (lo >= n - 1) return x[n - 1];
    return x[lo] + (h - (double)lo) * (x[lo + 1] - x[lo]);
}

void sj_stat_init(SjStat *st, long exact_cap)
{
    memset(st, 0, sizeof *st);
    sj_moments_init(&st->m);
    sj_sketch_init(&st->sketch, SJ_SKETCH_ALPHA);
    st->exact_cap = exact_cap > 0 ? exact_cap : 0;
    st->exact = 1;
}

void sj_stat_free(SjStat *st)
{
    sj_sketch_free(&st->sketch);
    free(st->values);
    st->values = NULL;
    st->nvalues = st->cap = 0;
}

static void drop_values(SjStat *st)
{
    free(st->values);
    st->values = NULL;
    st->nvalues = st->cap = 0;
    st->exact = 0;
}

static int keep_value(SjStat *st, double x)
{
    if (!st->exact) return SJ_OK;
    if (st->nvalues >= st->exact_cap) {
        drop_values(st);
        return SJ_OK;
    }
    if (st->nvalues == st->cap) {
        long cap = st->cap ? st->cap * 2 : 256;
        if (cap > st->exact_cap) cap = st->exact_cap;
        double *v = realloc(st->values, (size_t)cap * sizeof *v);
        if (!v) {
            drop_values(st);
            return SJ_ENOMEM;
        }
        st->values = v;
        st->cap = cap;
    }
    st->values[st->nvalues++] = x;
    st->sorted = 0;
    return SJ_OK;
}

int sj_stat_add(SjStat *st, double x)
{
    if (!isfinite(x)) {
        st->failed++;
        return SJ_OK;
    }
    sj_moments_add(&st->m, x);
    int rc = sj_sketch_add(&st->sketch, x);
    int rk = keep_value(st, x);
    return rc ? rc : rk;
}

int sj_stat_merge(SjStat *st, const SjStat *o)
{
    sj_moments_merge(&st->m, &o->m);
    st->failed += o->failed;
    int rc = sj_sketch_merge(&st->sketch, &o->sketch);
    if (!o->exact) drop_values(st);
    for (long i = 0; st->exact && i < o->nvalues; i++) {
        int rk = keep_value(st, o->values[i]);
        if (rk && !rc) rc = rk;
    }
    return rc;
}

double sj_stat_quantile(SjStat *st, double p)
{
    if (st->exact && st->nvalues == st->m.n) {
        if (!st->sorted) sj_sort_doubles(st->values, st->nvalues), st->sorted = 1;
        return sj_quantile_sorted(st->values, st->nvalues, p);
    }
    return sj_sketch_quantile(&st->sketch, p);
}

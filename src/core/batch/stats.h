/* Streaming statistics of a batch's outputs, in bounded memory.
 *
 * SjMoments: count, mean and variance by Welford's update (merged by Chan
 *   et al.'s pairwise formula), minimum and maximum.
 * SjSketch: a mergeable quantile sketch with a guaranteed relative error
 *   (DDSketch, Masson, Rim & Lee, VLDB 2019): values are counted in
 *   logarithmic buckets (gamma^(k-1), gamma^k], gamma = (1 + a)/(1 - a),
 *   for positive and negative values apart, zero (|x| < 1e-300) on its
 *   own. A quantile comes back as the bucket's centre 2 gamma^k/(gamma + 1),
 *   within relative error a of the order statistic of rank floor(p (n-1))
 *   (0-based), clamped into [min, max]. Buckets are counts, so the sketch
 *   does not depend on the order of the values, and two sketches merge by
 *   adding counts. At most SJ_SKETCH_MAX_BINS buckets per sign: past that
 *   the lowest buckets are folded into one, which loses the guarantee only
 *   for the quantiles that fall there (a spread of more than 10^28 at the
 *   default a = 0.001).
 * SjStat: both, plus the values themselves while they are at most
 *   exact_cap, for exact quantiles (linear interpolation between order
 *   statistics, h = p (n - 1), "type 7" of Hyndman & Fan, as R and NumPy
 *   do by default). Past exact_cap the values are dropped and the
 *   quantiles come from the sketch. NaN counts as a failed point.
 * Pure core: no I/O; allocation failures are reported (SJ_ENOMEM). */
#ifndef SJ_STATS_H
#define SJ_STATS_H

#include <stdint.h>

#define SJ_SKETCH_ALPHA 0.001
#define SJ_SKETCH_MAX_BINS 32768

typedef struct SjMoments {
    long n;
    double mean, m2, min, max;
} SjMoments;

void sj_moments_init(SjMoments *m);
void sj_moments_add(SjMoments *m, double x);
void sj_moments_merge(SjMoments *m, const SjMoments *o);
/* Sample standard deviation (n - 1; NaN below two values) and the standard
 * error of the mean sd / sqrt(n). */
double sj_moments_sd(const SjMoments *m);
double sj_moments_se(const SjMoments *m);

typedef struct SjSketchStore {
    int lo, n;     /* buckets lo .. lo + n - 1 */
    long *count;
} SjSketchStore;

typedef struct SjSketch {
    double alpha, gamma, log_gamma;
    long n, zero;
    double min, max;
    SjSketchStore pos, neg; /* neg holds |x| of negative values */
} SjSketch;

void sj_sketch_init(SjSketch *s, double alpha);
void sj_sketch_free(SjSketch *s);
int sj_sketch_add(SjSketch *s, double x);
int sj_sketch_merge(SjSketch *s, const SjSketch *o);
/* NaN when empty. */
double sj_sketch_quantile(const SjSketch *s, double p);

typedef struct SjStat {
    SjMoments m;
    long failed;
    SjSketch sketch;
    double *values;
    long nvalues, cap;
    long exact_cap; /* keep the values while there are at most this many (0: never) */
    int exact;      /* the values are all kept */
    int sorted;
} SjStat;

void sj_stat_init(SjStat *st, long exact_cap);
void sj_stat_free(SjStat *st);
/* A value, or NaN for a failed point. SJ_ENOMEM if memory ran out (the
 * stat then falls back to the sketch). */
int sj_stat_add(SjStat *st, double x);
int sj_stat_merge(SjStat *st, const SjStat *o);
/* Quantile p in [0, 1]: exact while the values are kept, else the
 * sketch's. NaN when there is no value. */
double sj_stat_quantile(SjStat *st, double p);

/* Type-7 quantile of n sorted values. */
double sj_quantile_sorted(const double *x, long n, double p);
/* Sorts n doubles in place (ascending, NaN-free input). */
void sj_sort_doubles(double *x, long n);

#endif

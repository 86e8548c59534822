/* Streaming statistics against direct computations: two-pass mean and
 * variance, sorted order statistics, the sketch's stated error bound, and
 * merges that equal one pass over everything. */
#include <math.h>
#include <stdlib.h>

#include "crng.h"
#include "dist.h"
#include "stats.h"
#include "tap.h"

static double value(long i)
{
    /* a skewed, signed sample: lognormal-ish with some negatives */
    double z = sj_norm_ppf(sj_crng_uniform(5, (uint64_t)i, 0, 0));
    return exp(1.5 * z) * 1000 - 300;
}

static void test_moments(void)
{
    const long n = 20000;
    double *x = malloc(sizeof *x * n);
    SjMoments m, a, b;
    sj_moments_init(&m), sj_moments_init(&a), sj_moments_init(&b);
    double s = 0;
    for (long i = 0; i < n; i++) {
        x[i] = value(i);
        s += x[i];
        sj_moments_add(&m, x[i]);
        sj_moments_add(i < 7000 ? &a : &b, x[i]);
    }
    double mean = s / n, ss = 0, lo = INFINITY, hi = -INFINITY;
    for (long i = 0; i < n; i++) ss += (x[i] - mean) * (x[i] - mean), lo = fmin(lo, x[i]), hi = fmax(hi, x[i]);
    double sd = sqrt(ss / (n - 1));
    tap_close(m.mean, mean, 1e-12, "Welford mean against two passes");
    tap_close(sj_moments_sd(&m), sd, 1e-10, "Welford sd against two passes");
    tap_close(sj_moments_se(&m), sd / sqrt((double)n), 1e-10, "standard error sd / sqrt(n)");
    tap_ok(m.min == lo && m.max == hi && m.n == n, "min, max and count");
    sj_moments_merge(&a, &b);
    tap_close(a.mean, mean, 1e-12, "merged mean");
    tap_close(sj_moments_sd(&a), sd, 1e-10, "merged sd");
    SjMoments one;
    sj_moments_init(&one);
    sj_moments_add(&one, 3);
    tap_ok(isnan(sj_moments_sd(&one)) && one.mean == 3, "one value: mean, no sd");
    free(x);
}

static void test_exact_quantiles(void)
{
    /* Hyndman & Fan type 7 on 1..10: p = 0.25 -> 3.25, median 5.5, p = 0.95 -> 9.55 */
    double x[10];
    for (int i = 0; i < 10; i++) x[i] = 10 - i;
    sj_sort_doubles(x, 10);
    tap_close(sj_quantile_sorted(x, 10, 0.25), 3.25, 1e-15, "type-7 quantile p = 0.25 of 1..10");
    tap_close(sj_quantile_sorted(x, 10, 0.5), 5.5, 1e-15, "type-7 median of 1..10");
    tap_close(sj_quantile_sorted(x, 10, 0.95), 9.55, 1e-15, "type-7 quantile p = 0.95 of 1..10");
    tap_ok(sj_quantile_sorted(x, 10, 0) == 1 && sj_quantile_sorted(x, 10, 1) == 10, "p = 0 and 1 are min and max");
}

static void test_sketch(void)
{
    const long n = 50000;
    double *x = malloc(sizeof *x * n);
    SjSketch s, a, b;
    sj_sketch_init(&s, 0.001), sj_sketch_init(&a, 0.001), sj_sketch_init(&b, 0.001);
    for (long i = 0; i < n; i++) {
        x[i] = value(i);
        sj_sketch_add(&s, x[i]);
        sj_sketch_add(i % 3 ? &a : &b, x[i]);
    }
    sj_sketch_add(&s, 0), sj_sketch_add(&a, 0); /* a zero too */
    sj_sketch_merge(&a, &b);
    double *y = malloc(sizeof *y * (n + 1));
    for (long i = 0; i < n; i++) y[i] = x[i];
    y[n] = 0;
    sj_sort_doubles(y, n + 1);
    static const double ps[] = {0.001, 0.01, 0.05, 0.2, 0.5, 0.8, 0.95, 0.99, 0.999};
    double worst = 0;
    int same = 1;
    for (size_t k = 0; k < sizeof ps / sizeof ps[0]; k++) {
        double q = sj_sketch_quantile(&s, ps[k]);
        double want = y[(long)floor(ps[k] * n)];
        worst = fmax(worst, fabs(q - want) / fabs(want));
        same &= q == sj_sketch_quantile(&a, ps[k]);
    }
    tap_ok(worst <= 0.001 * (1 + 1e-9), "sketch quantiles within the stated relative error 0.001 (worst %.2g)", worst);
    tap_ok(same, "a merged sketch answers exactly as one pass over all the values");
    tap_ok(sj_sketch_quantile(&s, 0) == y[0] && sj_sketch_quantile(&s, 1) == y[n], "sketch p = 0, 1: exact min and max");
    sj_sketch_free(&s), sj_sketch_free(&a), sj_sketch_free(&b);
    /* a spread wider than the bucket cap folds the lowest buckets, bounded */
    SjSketch w;
    sj_sketch_init(&w, 0.001);
    int rc = 0;
    for (int e = -250; e <= 250; e++) rc |= sj_sketch_add(&w, pow(10, e));
    tap_ok(!rc && w.pos.n <= SJ_SKETCH_MAX_BINS && w.n == 501 && fabs(sj_sketch_quantile(&w, 0.99) / 1e245 - 1) < 0.002,
           "500 decades: %d buckets (cap %d), the upper 28 decades still within 0.1 %%", w.pos.n, SJ_SKETCH_MAX_BINS);
    sj_sketch_free(&w);
    free(x), free(y);
}

static void test_stat(void)
{
    SjStat a, b, big;
    sj_stat_init(&a, 1000), sj_stat_init(&b, 1000), sj_stat_init(&big, 100);
    for (long i = 0; i < 500; i++) sj_stat_add(i < 200 ? &a : &b, value(i)), sj_stat_add(&big, value(i));
    sj_stat_add(&a, NAN);
    sj_stat_merge(&a, &b);
    double y[500];
    for (long i = 0; i < 500; i++) y[i] = value(i);
    sj_sort_doubles(y, 500);
    tap_ok(a.exact && a.failed == 1 && a.m.n == 500, "stat: 500 values kept exactly, one failure counted");
    tap_close(sj_stat_quantile(&a, 0.05), sj_quantile_sorted(y, 500, 0.05), 1e-15, "exact p05 after a merge");
    tap_close(sj_stat_quantile(&a, 0.99), sj_quantile_sorted(y, 500, 0.99), 1e-15, "exact p99 after a merge");
    tap_ok(!big.exact && big.values == NULL, "past exact_cap the values are dropped");
    double q = sj_stat_quantile(&big, 0.5), want = y[249];
    tap_ok(fabs(q - want) <= 0.001 * fabs(want) * (1 + 1e-9), "then the median comes from the sketch (%.6g vs %.6g)", q, want);
    sj_stat_free(&a), sj_stat_free(&b), sj_stat_free(&big);
}

int main(void)
{
    test_moments();
    test_exact_quantiles();
    test_sketch();
    test_stat();
    return tap_done();
}

/* Optimiser benchmark on the paper's Fig. 7 case (figures, never pass or
 * fail), one key=value line per result, run by scripts/bench-optim:
 *
 *   case=throughput  evaluations (flights) per second of the adaptive
 *                    method with 1 and 2 threads;
 *   case=target      the default method, 15 burns, 20000 evaluations, over
 *                    the seeds: median range, and evaluations and wall time
 *                    until the search first reached 6000 km;
 *   case=compare     every method (the pagmo ones when built with pagmo) for
 *                    5, 10 and 15 burns over the seeds: median best range
 *                    at the budget, evaluations per second, and the median
 *                    evaluations and
 *                    wall time to reach 99 % of the best range any method
 *                    found for that burn count (runs that never reach it
 *                    are counted as not reaching: reached=k/n).
 *
 * Environment: SJ_BENCH_OPTIM_EVALS (budget per comparison run, default
 * 3000), SJ_BENCH_OPTIM_SEEDS (default 5), SJ_BENCH_OPTIM_THREADS (threads
 * of the adaptive method, default 2; NLopt's methods evaluate one point at
 * a time), SJ_BENCH_OPTIM_QUICK=1 (tiny budgets, to check the script). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schedule_opt.h"

static long env_long(const char *name, long def)
{
    const char *v = getenv(name);
    return v && *v ? atol(v) : def;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* median of the finite values (NAN when none) */
static double median(double *v, int n)
{
    double tmp[64];
    int m = 0;
    for (int i = 0; i < n && m < 64; i++)
        if (isfinite(v[i])) tmp[m++] = v[i];
    if (m == 0) return NAN;
    qsort(tmp, (size_t)m, sizeof tmp[0], cmp_double);
    return m % 2 ? tmp[m / 2] : 0.5 * (tmp[m / 2 - 1] + tmp[m / 2]);
}

typedef struct Run {
    double range_m;
    double wall_s;
    long evals;
    long n_hist;
    SjOptHistory *hist; /* owned */
} Run;

static int run_one(const SjScenario *sc, const char *method, int burns, int seed, long evals,
                   int threads, Run *out)
{
    SjSchedOptions o;
    sj_sched_options_init(&o);
    o.burns = burns;
    o.opt.method = method;
    o.opt.seed = (uint64_t)seed;
    o.opt.max_evals = evals;
    o.opt.threads = threads;
    SjSchedResult r;
    SjErr err = {0};
    if (sj_sched_optimize(sc, &o, &r, &err) < 0) {
        printf("bench=optim error=\"%s\" method=%s burns=%d\n", err.msg, method, burns);
        return -1;
    }
    out->range_m = r.flight_ok ? r.trajectory.sum.range : NAN;
    out->wall_s = r.opt.wall_s;
    out->evals = r.opt.evals;
    out->n_hist = r.opt.n_history;
    out->hist = malloc((size_t)(r.opt.n_history > 0 ? r.opt.n_history : 1) * sizeof *out->hist);
    if (out->hist && r.opt.n_history > 0)
        memcpy(out->hist, r.opt.history, (size_t)r.opt.n_history * sizeof *out->hist);
    sj_sched_result_free(&r);
    return 0;
}

/* first history entry whose range (1e6 m / objective) reaches level */
static const SjOptHistory *reach(const Run *r, double level_m)
{
    for (long i = 0; r->hist && i < r->n_hist; i++)
        if (r->hist[i].objective > 0 && 1e6 / r->hist[i].objective >= level_m) return &r->hist[i];
    return NULL;
}

int main(void)
{
    int quick = env_long("SJ_BENCH_OPTIM_QUICK", 0) != 0;
    long evals = env_long("SJ_BENCH_OPTIM_EVALS", quick ? 100 : 3000);
    int seeds = (int)env_long("SJ_BENCH_OPTIM_SEEDS", quick ? 2 : 5);
    int threads = (int)env_long("SJ_BENCH_OPTIM_THREADS", 2);
    if (seeds < 1) seeds = 1;
    if (seeds > 64) seeds = 64;
    SjScenario sc;
    sj_scenario_fig7(&sc);

    /* throughput */
    long tp_evals = quick ? 100 : 2000;
    for (int t = 1; t <= 2; t++) {
        Run r;
        if (run_one(&sc, "adaptive", 15, 1, tp_evals, t, &r) < 0) return 1;
        printf("bench=optim case=throughput method=adaptive burns=15 threads=%d evals=%ld "
               "wall_s=%.3f evals_per_s=%.0f\n", t, r.evals, r.wall_s, (double)r.evals / r.wall_s);
        free(r.hist);
        fflush(stdout);
    }

    /* the target: >= 6000 km in the median of the seeds within 20000 evaluations */
    {
        long te = quick ? 200 : 20000;
        double range[64], ev[64], wall[64];
        int reached = 0;
        for (int s = 0; s < seeds; s++) {
            Run r;
            if (run_one(&sc, "adaptive", 15, s + 1, te, threads, &r) < 0) return 1;
            const SjOptHistory *h = reach(&r, 6000e3);
            range[s] = r.range_m / 1e3;
            ev[s] = h ? (double)h->eval : NAN;
            wall[s] = h ? h->wall_s : NAN;
            reached += h != NULL;
            printf("bench=optim case=target_run method=adaptive burns=15 seed=%d evals=%ld "
                   "range_km=%.1f evals_to_6000km=%.0f wall_to_6000km_s=%.3f wall_s=%.2f\n",
                   s + 1, r.evals, range[s], ev[s], wall[s], r.wall_s);
            free(r.hist);
            fflush(stdout);
        }
        printf("bench=optim case=target method=adaptive burns=15 threads=%d seeds=%d evals=%ld "
               "median_range_km=%.1f reached_6000km=%d/%d median_evals_to_6000km=%.0f "
               "median_wall_to_6000km_s=%.3f\n",
               threads, seeds, te, median(range, seeds), reached, seeds, median(ev, seeds),
               median(wall, seeds));
        fflush(stdout);
    }

    /* method comparison */
    static const char *const all_methods[] = {
        "adaptive", "nlopt:LN_SBPLX", "nlopt:LN_BOBYQA", "nlopt:LN_NELDERMEAD",
        "nlopt:LN_COBYLA", "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:GN_ESCH",
        "nlopt:GN_DIRECT_L", "pagmo:cmaes", "pagmo:xnes", "pagmo:sade", "pagmo:de1220",
        "pagmo:pso_gen", "pagmo:gaco"};
    enum { NM_ALL = sizeof all_methods / sizeof all_methods[0] };
    /* the pagmo methods when skipjet is built with pagmo */
    const char *methods[NM_ALL];
    int NM = 0;
    for (int m = 0; m < NM_ALL; m++)
        if (strncmp(all_methods[m], "pagmo:", 6) != 0 || sj_opt_pagmo_available())
            methods[NM++] = all_methods[m];
    static const int burn_counts[] = {5, 10, 15};
    for (int b = 0; b < 3; b++) {
        int burns = burn_counts[b];
        static Run runs[NM_ALL][64];
        double best_any = 0;
        for (int m = 0; m < NM; m++)
            for (int s = 0; s < seeds; s++) {
                int th = strncmp(methods[m], "nlopt:", 6) == 0 ? 1 : threads;
                if (run_one(&sc, methods[m], burns, s + 1, evals, th, &runs[m][s]) < 0) return 1;
                if (isfinite(runs[m][s].range_m) && runs[m][s].range_m > best_any)
                    best_any = runs[m][s].range_m;
            }
        printf("bench=optim case=compare_ref burns=%d seeds=%d evals=%ld best_any_km=%.1f "
               "level_km=%.1f\n", burns, seeds, evals, best_any / 1e3, 0.99 * best_any / 1e3);
        for (int m = 0; m < NM; m++) {
            double range[64], ev[64], wall[64], tot[64], rate[64];
            int reached = 0;
            for (int s = 0; s < seeds; s++) {
                const Run *r = &runs[m][s];
                const SjOptHistory *h = reach(r, 0.99 * best_any);
                range[s] = r->range_m / 1e3;
                ev[s] = h ? (double)h->eval : NAN;
                wall[s] = h ? h->wall_s : NAN;
                tot[s] = r->wall_s;
                rate[s] = r->wall_s > 0 ? (double)r->evals / r->wall_s : NAN;
                reached += h != NULL;
            }
            printf("bench=optim case=compare burns=%d method=%s threads=%d seeds=%d evals=%ld "
                   "median_best_km=%.1f reached_99pct=%d/%d median_evals_to_99pct=%.0f "
                   "median_wall_to_99pct_s=%.3f median_wall_s=%.2f median_evals_per_s=%.0f\n",
                   burns, methods[m], strncmp(methods[m], "nlopt:", 6) == 0 ? 1 : threads,
                   seeds, evals, median(range, seeds), reached, seeds, median(ev, seeds),
                   median(wall, seeds), median(tot, seeds), median(rate, seeds));
            for (int s = 0; s < seeds; s++) free(runs[m][s].hist);
            fflush(stdout);
        }
    }
    return 0;
}

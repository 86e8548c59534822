/* Statistics of a plan's points, in bounded memory: per output the
 * streaming SjStat (moments, sketch, exact values up to a cap), per event
 * its count, and the failed points. Fed records in any grouping; merges
 * of partial results equal one pass over all the records when fed in
 * index order (moments are summed in order, so feed in index order for
 * bit-identical means). */
#ifndef SJ_PLAN_STATS_H
#define SJ_PLAN_STATS_H

#include "plan.h"
#include "stats.h"

/* Values kept for exact quantiles, all outputs together: 4 Mi doubles
 * (32 MiB); past that the sketch answers. */
#define SJ_PLAN_EXACT_VALUES (4L << 20)

/* The percentiles of stats.csv. */
#define SJ_PLAN_NPCT 5
extern const double sj_plan_pct[SJ_PLAN_NPCT]; /* 0.01 0.05 0.50 0.95 0.99 */

typedef struct SjPlanStats {
    int noutput, nevent;
    long n, failed;
    SjStat out[SJ_PLAN_MAX_OUTPUTS];
    long event_count[SJ_PLAN_MAX_EVENTS];
} SjPlanStats;

/* exact_values: the budget above (0: SJ_PLAN_EXACT_VALUES; < 0: none). */
void sj_plan_stats_init(SjPlanStats *s, const SjPlan *p, long exact_values);
void sj_plan_stats_free(SjPlanStats *s);
int sj_plan_stats_add(SjPlanStats *s, const SjPlan *p, const void *rec);

/* The summary row of output k: mean, sd, se, min, p01, p05, p50, p95,
 * p99, max (NaN where undefined), and the counts. */
typedef struct SjOutputStats {
    double mean, sd, se, min, pct[SJ_PLAN_NPCT], max;
    long n, failed;
    int exact; /* quantiles from all the values (else from the sketch) */
} SjOutputStats;

void sj_plan_stats_output(SjPlanStats *s, int k, SjOutputStats *o);

/* Event e's probability over the points that did not fail (NaN if none). */
double sj_plan_stats_event(const SjPlanStats *s, int e);

#endif

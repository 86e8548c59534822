/* The text forms of a plan's results: points.csv rows (index, the inputs,
 * the outputs in user units, the status "ok" or the quoted error), their
 * header with units ("start.V [m/s]"), the rows read back into records
 * (numbers are written in the shortest form that reads back to the same
 * double, so a record survives the round trip bit for bit), and the
 * stats.csv and events.csv rows. Formatting into caller buffers only: no
 * I/O. */
#ifndef SJ_PLAN_CSV_H
#define SJ_PLAN_CSV_H

#include <stddef.h>

#include "plan.h"
#include "plan_stats.h"

/* Room enough for any header or row of a plan. */
#define SJ_PLAN_CSV_LINE (64 + 48 * (SJ_PLAN_MAX_INPUTS + SJ_PLAN_MAX_OUTPUTS) + 2 * SJ_PLAN_MSG)

/* Shortest "%.Ng" (N <= 17) that reads back to v; "" for NaN, "inf"/"-inf". */
void sj_fmt_shortest(char *buf, size_t n, double v);

/* Each returns the length written (lines end with '\n'). */
size_t sj_plan_csv_header(const SjPlan *p, char *buf, size_t n);
size_t sj_plan_csv_row(const SjPlan *p, long index, const void *rec, char *buf, size_t n);

/* Parses one row (without or with its '\n') into rec and *index;
 * SJ_EINVAL with the reason otherwise. */
int sj_plan_csv_parse(const SjPlan *p, const char *line, size_t len, long *index, void *rec, SjErr *err);

#define SJ_STATS_CSV_HEADER "output,mean,sd,se,min,p01,p05,p50,p95,p99,max,n,failed\n"
size_t sj_plan_csv_stats_row(const SjPlan *p, int k, const SjOutputStats *o, char *buf, size_t n);

#define SJ_EVENTS_CSV_HEADER "event,p,count,n\n"
size_t sj_plan_csv_event_row(const SjPlan *p, const SjPlanStats *s, int e, char *buf, size_t n);

#endif

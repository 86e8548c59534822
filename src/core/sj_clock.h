/* The one monotonic clock of skipjet: time budgets of the optimiser,
 * timeouts of the plot pipes, latency figures of the TUI and the
 * benchmarks. Wall time, never set back; not CPU time. */
#ifndef SJ_CLOCK_H
#define SJ_CLOCK_H

/* Seconds since an arbitrary fixed start (CLOCK_MONOTONIC). */
double sj_monotonic_s(void);

#endif

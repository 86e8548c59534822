/* Engine schedules: a sorted list of engine-on intervals [on, off) in
 * seconds from the start of the basic segment, each at a throttle level
 * (the paper's on/off: full throttle). */
#ifndef SJ_SCHEDULE_H
#define SJ_SCHEDULE_H

#include "sj_error.h"

#define SJ_MAX_BURNS 256

typedef struct SjBurn {
    double on_s;     /* engine switched on */
    double off_s;    /* engine switched off (> on_s) */
    double throttle; /* fuel flow as a fraction of the full rho V A_c / (alpha L0), in (0, 1];
                        0 (a burn made by setting on and off alone) means 1 */
} SjBurn;

/* The throttle level a burn runs at. */
static inline double sj_burn_throttle(const SjBurn *b)
{
    return b->throttle > 0 ? b->throttle : 1.0;
}

typedef struct SjSchedule {
    int n;
    SjBurn burn[SJ_MAX_BURNS];
} SjSchedule;

/* Checks that every interval is finite, non-negative, of positive length,
 * sorted and non-overlapping, and every throttle in [0, 1] (0: full).
 * `field` prefixes the message ("schedule"). */
int sj_schedule_check(const SjSchedule *s, const char *field, SjErr *err);

/* Sorts by on-time and merges intervals that overlap or touch at the same
 * throttle (at different ones the later burn starts where the earlier
 * ends); returns the resulting number of burns. Used where a
 * parameterisation lets burns merge. */
int sj_schedule_normalize(SjSchedule *s);

/* Total engine-on time of the schedule, s. */
double sj_schedule_on_time(const SjSchedule *s);

#endif

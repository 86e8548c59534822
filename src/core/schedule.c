#include "schedule.h"

#include <math.h>
#include <stdlib.h>

int sj_schedule_check(const SjSchedule *s, const char *field, SjErr *err)
{
    if (s->n < 0 || s->n > SJ_MAX_BURNS)
        return sj_err(err, SJ_EINVAL, "%s: at most %d burns (got %d)", field, SJ_MAX_BURNS, s->n);
    for (int i = 0; i < s->n; i++) {
        double on = s->burn[i].on_s, off = s->burn[i].off_s;
        if (!isfinite(on) || !isfinite(off))
            return sj_err(err, SJ_EINVAL, "%s[%d]: times must be finite (got {%g, %g})",
                          field, i + 1, on, off);
        if (on < 0)
            return sj_err(err, SJ_EINVAL, "%s[%d]: on time must be >= 0 (got %g)", field, i + 1, on);
        if (off <= on)
            return sj_err(err, SJ_EINVAL, "%s[%d]: off time must be > on time (got {%g, %g})",
                          field, i + 1, on, off);
        double thr = s->burn[i].throttle;
        if (!(thr >= 0 && thr <= 1))
            return sj_err(err, SJ_EINVAL, "%s[%d].throttle: must be in (0, 1] (got %g)", field, i + 1, thr);
        if (i > 0 && on < s->burn[i - 1].off_s)
            return sj_err(err, SJ_EINVAL,
                          "%s[%d]: intervals must be sorted and must not overlap "
                          "(on %g < previous off %g)", field, i + 1, on, s->burn[i - 1].off_s);
    }
    return SJ_OK;
}

static int cmp_on(const void *a, const void *b)
{
    double x = ((const SjBurn *)a)->on_s, y = ((const SjBurn *)b)->on_s;
    return (x > y) - (x < y);
}

int sj_schedule_normalize(SjSchedule *s)
{
    if (s->n <= 1) return s->n;
    qsort(s->burn, (size_t)s->n, sizeof s->burn[0], cmp_on);
    int k = 0;
    for (int i = 1; i < s->n; i++) {
        SjBurn *a = &s->burn[k], b = s->burn[i];
        if (b.on_s <= a->off_s && sj_burn_throttle(&b) == sj_burn_throttle(a)) {
            if (b.off_s > a->off_s) a->off_s = b.off_s;
        } else if (b.on_s < a->off_s) {
            /* overlapping at another throttle: the later burn starts where the earlier ends */
            if (b.off_s > a->off_s) b.on_s = a->off_s, s->burn[++k] = b;
        } else {
            s->burn[++k] = b;
        }
    }
    s->n = k + 1;
    return s->n;
}

double sj_schedule_on_time(const SjSchedule *s)
{
    double sum = 0;
    for (int i = 0; i < s->n; i++) sum += s->burn[i].off_s - s->burn[i].on_s;
    return sum;
}

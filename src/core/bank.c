#include "bank.h"

#include <math.h>

#include "earth.h"

double sj_bank_at(const SjBankSchedule *b, double tau)
{
    int n = b->n;
    if (!(tau > b->t[0])) return b->sigma[0]; /* NaN too: before the basic segment */
    if (tau >= b->t[n - 1]) return b->sigma[n - 1];
    int lo = 0, hi = n - 1; /* t[lo] < tau < t[hi] */
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (tau < b->t[mid]) hi = mid;
        else lo = mid;
    }
    double s0 = b->sigma[lo], s1 = b->sigma[hi];
    if (s0 == s1) return s0; /* a flat piece is exactly its value */
    return s0 + (s1 - s0) * ((tau - b->t[lo]) / (b->t[hi] - b->t[lo]));
}

/* slope of piece i (between nodes i and i + 1); the ends are flat */
static double slope(const SjBankSchedule *b, int i)
{
    if (i < 0 || i >= b->n - 1) return 0;
    return (b->sigma[i + 1] - b->sigma[i]) / (b->t[i + 1] - b->t[i]);
}

/* Slopes equal but for the rounding of degrees to radians (a node on a
 * straight line) make no kink; a spurious one would only cut a step. */
int sj_bank_kinks(const SjBankSchedule *b, double *t)
{
    int k = 0;
    for (int i = 0; i < b->n; i++) {
        double s0 = slope(b, i - 1), s1 = slope(b, i);
        if (fabs(s1 - s0) > 1e-12 * fmax(fabs(s0), fabs(s1))) t[k++] = b->t[i];
    }
    return k;
}

int sj_bank_nonzero(double c, const SjBankSchedule *b)
{
    if (b->n == 0) return c != 0;
    for (int i = 0; i < b->n; i++)
        if (b->sigma[i] != 0) return 1;
    return 0;
}

int sj_bank_check(const SjBankSchedule *b, const char *field, SjErr *err)
{
    if (b->n < 0 || b->n > SJ_BANK_MAXN)
        return sj_err(err, SJ_EINVAL, "%s: at most %d nodes (got %d)", field, SJ_BANK_MAXN, b->n);
    for (int i = 0; i < b->n; i++) {
        double t = b->t[i], s = b->sigma[i];
        if (!isfinite(t) || t < 0)
            return sj_err(err, SJ_EINVAL, "%s[%d].t: must be a finite time >= 0 s from the basic segment's start "
                                          "(got %g)", field, i + 1, sj_printable(t));
        if (i > 0 && !(t > b->t[i - 1]))
            return sj_err(err, SJ_EINVAL, "%s[%d].t: times must increase (got %g s after %g s)", field, i + 1,
                          t, b->t[i - 1]);
        if (!(fabs(s) < 90 * SJ_DEG)) /* 90 deg as the degrees' conversion gives it */
            return sj_err(err, SJ_EINVAL, "%s[%d]: must be in (-90, 90) deg (got %g)", field, i + 1,
                          sj_printable(s / SJ_DEG));
    }
    return SJ_OK;
}

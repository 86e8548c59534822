#include "front.h"

#include <math.h>

int sj_front_dominates(const double *a, const double *b, int m)
{
    int less = 0;
    for (int k = 0; k < m; k++) {
        if (a[k] > b[k]) return 0;
        if (a[k] < b[k]) less = 1;
    }
    return less;
}

int sj_front_knee(const double *pts, int n, int m)
{
    if (n < 1 || m < 1) return -1;
    double lo[8], hi[8];
    for (int k = 0; k < m && k < 8; k++) lo[k] = HUGE_VAL, hi[k] = -HUGE_VAL;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < m && k < 8; k++) {
            lo[k] = fmin(lo[k], pts[i * m + k]);
            hi[k] = fmax(hi[k], pts[i * m + k]);
        }
    int best = 0;
    double dbest = HUGE_VAL;
    for (int i = 0; i < n; i++) {
        double d = 0;
        for (int k = 0; k < m && k < 8; k++) {
            double t = hi[k] > lo[k] ? (pts[i * m + k] - lo[k]) / (hi[k] - lo[k]) : 0;
            d += t * t;
        }
        if (d < dbest) dbest = d, best = i;
    }
    return best;
}

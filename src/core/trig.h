/* sin and cos of one angle together, for the flight-path angle of the
 * right-hand side: |x| <= pi/4 by Taylor series to x^17 and x^18 (the
 * first neglected terms are below 1e-19 relative there); up to |x| = 1e5
 * by the quadrant of x and a two-part pi/2; libm beyond. Within 2 ulp of
 * libm's sin and cos (tests/core/test_physics.c), at a third of the cost
 * of sincos(). */
#ifndef SJ_TRIG_H
#define SJ_TRIG_H

#include <math.h>

static inline void sj_sincos_kernel(double x, double *s, double *c)
{
    double z = x * x;
    double ps = -1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800
                + z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0)))))));
    double pc = 1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 + z * (1.0 / 479001600
                + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0 + z * (-1.0 / 6402373705728000.0)))))));
    *s = x + x * z * ps;
    *c = 1 - 0.5 * z + z * z * pc;
}

static inline void sj_sincos(double x, double *s, double *c)
{
    if (fabs(x) <= 0.7853981633974483) {
        sj_sincos_kernel(x, s, c);
        return;
    }
    if (!(fabs(x) <= 1e5)) {
        *s = sin(x);
        *c = cos(x);
        return;
    }
    /* x = n pi/2 + r: pi/2 = hi + lo with hi of 33 bits, so n hi is exact */
    const double hi = 1.5707963267341256, lo = 6.077100506506192e-11;
    double n = nearbyint(x * 0.6366197723675814);
    double r = (x - n * hi) - n * lo, sr, cr;
    sj_sincos_kernel(r, &sr, &cr);
    switch ((long)n & 3) {
    case 0: *s = sr, *c = cr; break;
    case 1: *s = cr, *c = -sr; break;
    case 2: *s = -sr, *c = -cr; break;
    default: *s = -cr, *c = sr; break;
    }
}

#endif

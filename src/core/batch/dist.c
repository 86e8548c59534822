#include "dist.h"

#include <math.h>
#include <string.h>

static const char *const dist_names[SJ_DIST_NKINDS] = {"normal", "uniform", "truncnormal"};

int sj_dist_parse(const char *name)
{
    for (int k = 0; k < SJ_DIST_NKINDS; k++)
        if (!strcmp(name, dist_names[k])) return k;
    return -1;
}

const char *sj_dist_name(SjDistKind k)
{
    return (unsigned)k < SJ_DIST_NKINDS ? dist_names[k] : "?";
}

int sj_dist_check(const SjDist *d, const char *what, SjErr *err)
{
    switch (d->kind) {
    case SJ_DIST_NORMAL:
        if (!isfinite(d->sd) || d->sd < 0)
            return sj_err(err, SJ_EINVAL, "%s: normal sd must be finite and >= 0 (got %g)", what, d->sd);
        return SJ_OK;
    case SJ_DIST_UNIFORM:
        if (!isfinite(d->lo) || !isfinite(d->hi))
            return sj_err(err, SJ_EINVAL, "%s: uniform bounds must be finite (got %g, %g)", what, d->lo, d->hi);
        if (d->lo > d->hi)
            return sj_err(err, SJ_EINVAL, "%s: uniform lo must be <= hi (got lo %g > hi %g)", what, d->lo, d->hi);
        return SJ_OK;
    case SJ_DIST_TRUNCNORMAL:
        if (!isfinite(d->sd) || d->sd <= 0)
            return sj_err(err, SJ_EINVAL, "%s: truncnormal sd must be finite and > 0 (got %g)", what, d->sd);
        if (!isfinite(d->lo) || !isfinite(d->hi) || d->lo >= d->hi)
            return sj_err(err, SJ_EINVAL, "%s: truncnormal needs finite lo < hi (got %g, %g)", what, d->lo,
                          d->hi);
        return SJ_OK;
    default:
        return sj_err(err, SJ_EINVAL, "%s: unknown distribution", what);
    }
}

double sj_norm_cdf(double x)
{
    return 0.5 * erfc(-x * M_SQRT1_2);
}

double sj_norm_ppf(double p)
{
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    const double plow = 0.02425;
    if (!(p > 0)) return p == 0 ? -INFINITY : NAN;
    if (!(p < 1)) return p == 1 ? INFINITY : NAN;
    double x;
    if (p < plow) {
        double q = sqrt(-2 * log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else if (p <= 1 - plow) {
        double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    } else {
        double q = sqrt(-2 * log1p(-p));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    /* one Halley step; in the upper tail on the complement, where it is exact */
    double e = x > 0 ? -(0.5 * erfc(x * M_SQRT1_2) - (1 - p)) : 0.5 * erfc(-x * M_SQRT1_2) - p;
    double u = e * sqrt(2 * M_PI) * exp(x * x / 2);
    return x - u / (1 + x * u / 2);
}

/* the parameters in absolute terms */
static void absolute(const SjDist *d, double nominal, double *sd, double *lo, double *hi)
{
    *sd = d->sd;
    *lo = d->lo;
    *hi = d->hi;
    if (!d->relative) return;
    *sd = d->sd * fabs(nominal);
    *lo = nominal * (1 + d->lo);
    *hi = nominal * (1 + d->hi);
    if (*lo > *hi) {
        double t = *lo;
        *lo = *hi;
        *hi = t;
    }
}

double sj_dist_value(const SjDist *d, double nominal, double u)
{
    double sd, lo, hi;
    absolute(d, nominal, &sd, &lo, &hi);
    switch (d->kind) {
    case SJ_DIST_NORMAL:
        return sd == 0 ? nominal : nominal + sd * sj_norm_ppf(u);
    case SJ_DIST_UNIFORM:
        return lo + (hi - lo) * u;
    case SJ_DIST_TRUNCNORMAL: {
        if (sd == 0) return fmin(fmax(nominal, lo), hi);
        double za = (lo - nominal) / sd, zb = (hi - nominal) / sd;
        /* work in the lower tail, where the CDF keeps its precision */
        int flip = za > 0;
        if (flip) {
            double t = -zb;
            zb = -za;
            za = t;
        }
        double pa = sj_norm_cdf(za), pb = sj_norm_cdf(zb);
        double z = sj_norm_ppf(pa + u * (pb - pa));
        if (z < za) z = za;
        if (z > zb) z = zb;
        return nominal + sd * (flip ? -z : z);
    }
    default:
        return NAN;
    }
}

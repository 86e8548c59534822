/* Distributions of the dispersed inputs of a Monte Carlo plan, sampled by
 * inversion: a uniform u in (0, 1) from the plan's design (random, Latin
 * hypercube or Sobol', see design.h) maps to a value through the inverse
 * CDF, so every design serves every distribution and sample i depends on
 * u_i alone. */
#ifndef SJ_DIST_H
#define SJ_DIST_H

#include "sj_error.h"

typedef enum SjDistKind {
    SJ_DIST_NORMAL,      /* nominal + sd z */
    SJ_DIST_UNIFORM,     /* uniform in [lo, hi] */
    SJ_DIST_TRUNCNORMAL, /* nominal + sd z, conditioned on lo <= value <= hi */
    SJ_DIST_NKINDS
} SjDistKind;

/* With relative = 1 the parameters are fractions of the nominal value:
 * sd means sd |nominal|, and the bounds nominal (1 + lo) and nominal (1 + hi)
 * (swapped for a negative nominal). Otherwise sd is in the field's unit
 * and lo, hi are absolute values. */
typedef struct SjDist {
    SjDistKind kind;
    double sd, lo, hi;
    int relative;
} SjDist;

/* "normal", "uniform", "truncnormal"; -1 when unknown. */
int sj_dist_parse(const char *name);
const char *sj_dist_name(SjDistKind k);

/* Checks the parameters: finite, sd >= 0 (> 0 for truncnormal), lo <= hi
 * (lo < hi for truncnormal). `what` names the input in the message. */
int sj_dist_check(const SjDist *d, const char *what, SjErr *err);

/* The value for uniform u in (0, 1) about nominal. */
double sj_dist_value(const SjDist *d, double nominal, double u);

/* Standard normal CDF and its inverse (Acklam's rational approximation
 * refined by one Halley step on erfc: relative error below 1e-15 over
 * (1e-300, 1 - 1e-16)). sj_norm_ppf(0) = -inf, sj_norm_ppf(1) = +inf. */
double sj_norm_cdf(double x);
double sj_norm_ppf(double p);

#endif

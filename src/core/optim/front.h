/* Pareto fronts of multi-objective runs: every objective minimised, n
 * points of m objectives stored row by row (pts[i * m + k]). No I/O. */
#ifndef SJ_FRONT_H
#define SJ_FRONT_H

#include "sj_error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 1 when a dominates b (no worse in every objective, better in one). */
int sj_front_dominates(const double *a, const double *b, int m);

/* The knee: the point nearest the ideal point (every objective at its best
 * over the front) once each objective is scaled to [0, 1] over the front;
 * the first such for ties. -1 when n < 1. */
int sj_front_knee(const double *pts, int n, int m);

/* Hypervolume (area for m = 2, volume for 3) dominated by the points and
 * bounded by ref, exact (pagmo's algorithms). Points that do not dominate
 * ref strictly in every objective add nothing and are left out; when none
 * does, SJ_EINVAL with a message naming field. Needs pagmo (SJ_EINVAL
 * saying so without it). */
int sj_front_hypervolume(const double *pts, int n, int m, const double *ref, double *hv,
                         const char *field, SjErr *err);

#ifdef __cplusplus
}
#endif

#endif

/* Ramjet specific impulse Isp(M, H) in m/s (N s per kg of fuel): from a
 * table (the paper's Table 1 by default) by bilinear or C1 bicubic Hermite
 * interpolation (both pass exactly through the nodes), from a least-squares
 * power-polynomial fit of the table (as the paper did), or a constant.
 * Outside the table an envelope policy applies:
 *   extrapolate  linear continuation of the edge cells, floored at zero;
 *   clamp        the value at the nearest table point;
 *   cutoff       zero (no thrust outside the envelope).
 * H in metres at every interface (the table's axis is stored in metres). */
#ifndef SJ_ISP_H
#define SJ_ISP_H

#include "sj_error.h"

#define SJ_ISP_MAXN 16

/* Physical bounds of a table and of a constant Isp: any air-breathing
 * engine's Isp (m/s) is below SJ_ISP_MAX, and one below SJ_ISP_MIN gives no
 * thrust worth the name (a cruise's fuel flow P / Isp would overflow to
 * inf); the axes are M in [0, 100], H in [0, 1000 km]. */
#define SJ_ISP_MIN 1.0
#define SJ_ISP_MAX 1e5
#define SJ_ISP_M_MAX 100.0
#define SJ_ISP_H_MAX 1e6

typedef enum { SJ_ISP_TABLE, SJ_ISP_FIT, SJ_ISP_CONST } SjIspSource;
typedef enum { SJ_INTERP_CUBIC, SJ_INTERP_LINEAR } SjInterp;
typedef enum { SJ_ENV_EXTRAPOLATE, SJ_ENV_CLAMP, SJ_ENV_CUTOFF } SjEnvelope;

typedef struct SjIspTable {
    int nM, nH;
    double M[SJ_ISP_MAXN];
    double H_m[SJ_ISP_MAXN];
    double isp[SJ_ISP_MAXN][SJ_ISP_MAXN]; /* isp[iM][iH], m/s */
} SjIspTable;

#define SJ_FIT_DEG 3 /* tensor degree in M and in H */

typedef struct SjIspModel {
    SjIspSource source;
    SjInterp interp;
    SjEnvelope envelope;
    double isp_const;
    SjIspTable tab;
    double inv_dM[SJ_ISP_MAXN - 1], inv_dH[SJ_ISP_MAXN - 1]; /* 1 / cell widths */
    double patch[SJ_ISP_MAXN - 1][SJ_ISP_MAXN - 1][16]; /* bicubic coefficients */
    double fit[(SJ_FIT_DEG + 1) * (SJ_FIT_DEG + 1)];
    double fit_max_rel_err; /* of the fit against the table's nodes */
} SjIspModel;

/* The paper's Table 1: M 3.0-6.0, H 2-40 km. */
const SjIspTable *sj_isp_table1(void);

/* Checks a table (sizes, strictly increasing axes, finite positive values). */
int sj_isp_table_check(const SjIspTable *t, SjErr *err);

/* Prepares a model; the table is copied (tab may be NULL for Table 1).
 * Only what the source needs is built: the bicubic patches for a table,
 * the least-squares fit (and fit_max_rel_err, NaN otherwise) for a fit. */
int sj_isp_init(SjIspModel *m, const SjIspTable *tab, SjIspSource src, SjInterp interp,
                SjEnvelope env, double isp_const, SjErr *err);

/* Isp at (M, H). *outside (may be NULL) is set to 1 when (M, H) lies
 * outside the table's envelope, else 0. A constant source is never outside. */
double sj_isp_eval(const SjIspModel *m, double M, double H_m, int *outside);

/* The table cell of the last evaluation: the search for the next one
 * starts there (a flight moves little between calls). Zero-initialised
 * is a valid start. */
typedef struct SjIspCell {
    int i, j;
} SjIspCell;

/* The table's value at (M, H_m) in cell (i, j): its bilinear or bicubic
 * piece (the inline near path and the full search share it). */
static inline double sj_isp_cell_value(const SjIspModel *m, int i, int j, double M, double H_m)
{
    const SjIspTable *t = &m->tab;
    double u = (M - t->M[i]) * m->inv_dM[i];
    double v = (H_m - t->H_m[j]) * m->inv_dH[j];
    if (m->interp == SJ_INTERP_LINEAR) {
        return (1 - u) * (1 - v) * t->isp[i][j] + u * (1 - v) * t->isp[i + 1][j]
               + (1 - u) * v * t->isp[i][j + 1] + u * v * t->isp[i + 1][j + 1];
    }
    const double *c = m->patch[i][j];
    double r[4];
    for (int a = 0; a < 4; a++) r[a] = c[a * 4] + v * (c[a * 4 + 1] + v * (c[a * 4 + 2] + v * c[a * 4 + 3]));
    return r[0] + u * (r[1] + u * (r[2] + u * r[3]));
}

/* sj_isp_eval starting from *cell, which it updates; the same value.
 * Inline where (M, H) lies inside that cell of a table (the right-hand
 * side's usual case, spared the call, the envelope test and the cell
 * search), the rest out of line in sj_isp_eval_far; the same arithmetic
 * either way (tests/core/test_isp.c). */
static inline double sj_isp_eval_near(const SjIspModel *m, double M, double H_m, int *outside,
                                      SjIspCell *cell);
double sj_isp_eval_far(const SjIspModel *m, double M, double H_m, int *outside, SjIspCell *cell);

/* Is (M, H) inside the table's rectangle? */
int sj_isp_inside(const SjIspModel *m, double M, double H_m);

static inline double sj_isp_eval_near(const SjIspModel *m, double M, double H_m, int *outside,
                                      SjIspCell *cell)
{
    const SjIspTable *t = &m->tab;
    int i = cell->i, j = cell->j;
    /* the cell's half-open interior (its upper edges and NaN go the long way) */
    if (m->source != SJ_ISP_TABLE || (unsigned)i >= (unsigned)(t->nM - 1) || (unsigned)j >= (unsigned)(t->nH - 1)
        || !(M >= t->M[i] && M < t->M[i + 1] && H_m >= t->H_m[j] && H_m < t->H_m[j + 1]))
        return sj_isp_eval_far(m, M, H_m, outside, cell);
    if (outside) *outside = 0;
    return sj_isp_cell_value(m, i, j, M, H_m);
}

#endif

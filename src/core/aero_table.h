/* A drag coefficient or lift-to-drag ratio from the user's table: a
 * function of M alone (1-D) or of M and H (2-D), interpolated linearly or
 * by C1 cubic Hermite (node slopes from the parabola through neighbouring
 * nodes, as the Isp table's bicubic; both pass exactly through the nodes
 * and reproduce linear data exactly). Outside the table:
 *   extrapolate  linear continuation of the edge cells, floored at zero;
 *   clamp        the value at the nearest table point.
 * H in metres. */
#ifndef SJ_AERO_TABLE_H
#define SJ_AERO_TABLE_H

#include "isp.h"
#include "table_grid.h"

typedef struct SjAeroTable {
    SjGrid g;
    SjInterp interp;
    SjEnvelope envelope; /* SJ_ENV_EXTRAPOLATE or SJ_ENV_CLAMP */
    /* node derivatives for the cubic: d/dM, d/dH, d2/dMdH */
    double fM[SJ_GRID_MAXN][SJ_GRID_MAXN], fH[SJ_GRID_MAXN][SJ_GRID_MAXN], fMH[SJ_GRID_MAXN][SJ_GRID_MAXN];
} SjAeroTable;

/* Prepares t from the grid g (copied; checked by the caller). */
void sj_aero_table_init(SjAeroTable *t, const SjGrid *g, SjInterp interp, SjEnvelope env);

/* The value at (M, H); *outside (may be NULL) is 1 when (M, H) lies
 * outside the table (a 1-D table: M outside its axis), else 0. */
double sj_aero_table_eval(const SjAeroTable *t, double M, double H_m, int *outside);

#endif

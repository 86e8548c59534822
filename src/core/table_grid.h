/* A user's table of one quantity on a grid: a function of the Mach number
 * M alone (1-D, nH = 0) or of M and the altitude H (2-D). The form in which
 * CSV files and Lua tables reach the core (the Isp table, Cx and K). */
#ifndef SJ_TABLE_GRID_H
#define SJ_TABLE_GRID_H

#include <stddef.h>

#include "sj_error.h"

#define SJ_GRID_MAXN 32          /* nodes per axis */
#define SJ_GRID_FILE_MAX (1 << 20) /* bytes of a table file */

typedef struct SjGrid {
    int nM, nH; /* nH = 0: a function of M alone, v[i][0] */
    double M[SJ_GRID_MAXN];
    double H_m[SJ_GRID_MAXN];
    double v[SJ_GRID_MAXN][SJ_GRID_MAXN]; /* v[iM][iH] */
} SjGrid;

/* Parses CSV text (len bytes) into g. Lines starting with '#' and blank
 * lines are skipped; the first other line is the header:
 *   "M,<name>"               1-D: then rows "M,value";
 *   "M \ H_km,h1,h2,..."     2-D (or H_m for metres): then rows "M,v1,v2,...".
 * Checks the shape (rectangular, 2 to SJ_GRID_MAXN nodes per axis) and
 * that every cell is a number; the messages start with `field: name:line:`
 * (name: the file's name as the user gave it). The values' ranges are the
 * caller's to check (sj_grid_check). */
int sj_grid_parse_csv(const char *text, size_t len, const char *field, const char *name, SjGrid *g,
                      SjErr *err);

/* Checks 2 to SJ_GRID_MAXN nodes per axis (nH 0 for 1-D), M strictly
 * increasing in [0, 100], H strictly increasing in [0, 1000 km], values
 * finite and in [lo, hi]; messages name field.M[i], field.H[j] or
 * field.key[i][j] and the value. */
int sj_grid_check(const SjGrid *g, const char *field, const char *key, double lo, double hi, SjErr *err);

#endif

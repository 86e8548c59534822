/* Aerodynamics of the vehicle: a drag coefficient on the mid-section area
 * and a lift-to-drag ratio K, each a constant (the paper: Cx = 0.3,
 * K = 1.5-3.5) or, when the scenario gives one, a table of M or of M and H
 * (aero_table.h), read only then. SI units. */
#ifndef SJ_AERO_H
#define SJ_AERO_H

#include "aero_table.h"

typedef struct SjAero {
    double S_m2; /* reference (mid-section) area */
    double cx;   /* drag coefficient */
    double K;    /* lift-to-drag ratio Y/X */
    const SjAeroTable *cx_table, *K_table; /* NULL: the constants */
    int tables;  /* 1: cx_table or K_table is set (one test in the right-hand side) */
} SjAero;

/* The tables of a flight (the constants' replacements), kept beside its
 * Isp model. */
typedef struct SjAeroTables {
    SjAeroTable cx, K;
} SjAeroTables;

/* S = pi d^2 / 4 */
double sj_midsection_area(double diameter_m);

static inline double sj_aero_cx(const SjAero *a, double M, double H_m)
{
    return a->cx_table ? sj_aero_table_eval(a->cx_table, M, H_m, NULL) : a->cx;
}

static inline double sj_aero_K(const SjAero *a, double M, double H_m)
{
    return a->K_table ? sj_aero_table_eval(a->K_table, M, H_m, NULL) : a->K;
}

/* sj_aero_forces with a table: out of line (aero_table.c), so that the
 * constants' path inside the right-hand side stays as short as it was. */
void sj_aero_forces_tables(const SjAero *a, double rho, double V, double M, double H_m, int lift_on,
                           double *X_N, double *Y_N);

/* Drag X and lift Y (N) at density rho, speed V, Mach M and altitude H;
 * lift_on = 0 gives Y = 0. */
static inline void sj_aero_forces(const SjAero *a, double rho, double V, double M, double H_m, int lift_on,
                                  double *X_N, double *Y_N)
{
    if (__builtin_expect(a->tables, 0)) {
        sj_aero_forces_tables(a, rho, V, M, H_m, lift_on, X_N, Y_N);
        return;
    }
    double X = a->cx * 0.5 * rho * V * V * a->S_m2;
    *X_N = X;
    *Y_N = lift_on ? a->K * X : 0.0;
}

#endif

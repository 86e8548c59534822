/* Aerodynamics of the vehicle: constant drag coefficient on the
 * mid-section area and a constant lift-to-drag ratio K (paper: Cx = 0.3,
 * K = 1.5-3.5). Kept behind one function so a Cx(M) table can replace the
 * constant. SI units. */
#ifndef SJ_AERO_H
#define SJ_AERO_H

typedef struct SjAero {
    double S_m2; /* reference (mid-section) area */
    double cx;   /* drag coefficient */
    double K;    /* lift-to-drag ratio Y/X */
} SjAero;

/* S = pi d^2 / 4 */
double sj_midsection_area(double diameter_m);

/* Drag X and lift Y (N) at density rho and speed V; lift_on = 0 gives Y = 0. */
static inline void sj_aero_forces(const SjAero *a, double rho, double V, int lift_on,
                                  double *X_N, double *Y_N)
{
    double X = a->cx * 0.5 * rho * V * V * a->S_m2;
    *X_N = X;
    *Y_N = lift_on ? a->K * X : 0.0;
}

#endif

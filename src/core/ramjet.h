/* Kerosene ramjet: captured air flow G_air = rho V A_c, fuel flow
 * G = tau G_air / (alpha L0) (throttle tau in [0, 1], excess-air
 * coefficient alpha, stoichiometric ratio L0), thrust P = Isp(M, H) G. */
#ifndef SJ_RAMJET_H
#define SJ_RAMJET_H

#include "isp.h"

typedef struct SjRamjet {
    const SjIspModel *isp;
    double capture_m2; /* A_c */
    double alpha;      /* excess-air coefficient */
    double L0;         /* stoichiometric air/fuel mass ratio */
    double flow_per_rhoV; /* A_c / (alpha L0), m^2 */
} SjRamjet;

static inline SjRamjet sj_ramjet_make(const SjIspModel *isp, double capture_m2, double alpha, double L0)
{
    return (SjRamjet){isp, capture_m2, alpha, L0, capture_m2 / (alpha * L0)};
}

/* Fuel flow at full throttle, kg/s; no air flows in flying backwards
 * (V < 0, which only a failed boost reaches), so no fuel either. */
static inline double sj_ramjet_full_flow(const SjRamjet *r, double rho, double V)
{
    return rho * (V > 0 ? V : 0.0) * r->flow_per_rhoV;
}

/* Thrust (N) and fuel flow (kg/s) at throttle tau; *outside as sj_isp_eval;
 * cell (may be NULL) as sj_isp_eval_near. */
static inline void sj_ramjet(const SjRamjet *r, double rho, double V, double M, double H_m,
                             double tau, double *P_N, double *G_kgs, int *outside, SjIspCell *cell)
{
    SjIspCell c0 = {0, 0};
    double isp = sj_isp_eval_near(r->isp, M, H_m, outside, cell ? cell : &c0);
    double G = tau * sj_ramjet_full_flow(r, rho, V);
    if (isp <= 0) G = 0; /* cutoff (or an extrapolated zero): the engine does not run */
    *G_kgs = G;
    *P_N = isp * G;
}

#endif

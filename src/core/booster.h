/* Solid booster: constant thrust P = n m0 g0 (n = thrust_ratio, m0 the
 * launch mass), fuel flow P / Isp, burn time fuel / flow. */
#ifndef SJ_BOOSTER_H
#define SJ_BOOSTER_H

typedef struct SjBooster {
    double thrust_N;
    double flow_kgs;
    double burn_s;
} SjBooster;

void sj_booster_init(SjBooster *b, double launch_mass_kg, double thrust_ratio,
                     double isp_mps, double fuel_kg);

#endif

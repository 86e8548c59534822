/* Nose heating: the stagnation-point convective heat flux by Sutton and
 * Graves, q = k sqrt(rho / R_n) V^3 (k for Earth air, SI units), and the
 * radiative-equilibrium wall temperature T_w = (q / (eps sigma))^(1/4),
 * at which the nose radiates away what convection brings in (a cold
 * surroundings, no conduction into the structure). Sources and the
 * model's limits: share/doc/model.md, "Nose heating". */
#ifndef SJ_HEATING_H
#define SJ_HEATING_H

#include <math.h>

/* Sutton & Graves (1971), NASA TR R-376, for air: k = 1.7415e-4
 * kg^(1/2)/m, so q [W/m^2] = k sqrt(rho [kg/m^3] / R_n [m]) V^3 [m/s]. */
#define SJ_SUTTON_GRAVES_K 1.7415e-4

/* Stefan-Boltzmann constant, W/(m^2 K^4) (CODATA 2018, exact in SI). */
#define SJ_STEFAN_BOLTZMANN 5.670374419e-8

/* k / sqrt(R_n): the factor of sqrt(rho) V^3 for a nose radius R_n > 0. */
static inline double sj_nose_factor(double nose_radius_m)
{
    return SJ_SUTTON_GRAVES_K / sqrt(nose_radius_m);
}

/* Stagnation-point heat flux, W/m^2, from sj_nose_factor; no flow, no
 * heating at V <= 0 (a failed boost falling back). */
static inline double sj_nose_flux(double factor, double rho, double V)
{
    return V > 0 ? factor * sqrt(rho) * V * V * V : 0.0;
}

/* Radiative-equilibrium wall temperature, K, for a heat flux q >= 0 and
 * an emissivity eps in (0, 1]. */
static inline double sj_wall_temperature(double q, double eps)
{
    return q > 0 ? sqrt(sqrt(q / (eps * SJ_STEFAN_BOLTZMANN))) : 0.0;
}

#endif

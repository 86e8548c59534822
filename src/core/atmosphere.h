/* U.S. Standard Atmosphere 1976 (identical to ISO 2533 and GOST 4401-81 in
 * this range): the seven layers to 86 km geometric altitude, with the
 * geometric/geopotential conversion (and the standard's molecular-weight
 * correction of temperature from 80 to 86 km). Above 86 km: an exponential
 * extension of density and pressure between the standard's published values
 * (local scale heights from 5.4 km at 86 km to 36 km at 200 km; the last one
 * continues beyond 200 km) with the standard's temperature profile. Below
 * the ground the first layer continues (to -5 km and lower). Inputs are
 * geometric altitudes in m. */
#ifndef SJ_ATMOSPHERE_H
#define SJ_ATMOSPHERE_H

typedef struct SjAtmos {
    double T_K;      /* temperature */
    double p_Pa;     /* pressure */
    double rho_kgm3; /* density */
    double a_mps;    /* speed of sound */
} SjAtmos;

/* Fills *out for geometric altitude z_m. Never fails for finite z_m. */
void sj_atmosphere(double z_m, SjAtmos *out);

/* The air the flight model flies in: density (kg/m^3) and the reciprocal
 * of the speed of sound (s/m) at geometric altitude z_m, from cubic pieces
 * every 50 m' of the layers (-5 to 84.8 km geopotential; the formulae
 * beyond): within 1e-10 relative of sj_atmosphere for the density and
 * 1e-12 for 1/a (2e-11 and 1e-13 measured), at a fraction of the cost. */
void sj_air(double z_m, double *rho_kgm3, double *inv_a_spm);

/* Geopotential altitude (m') for geometric altitude z (m), radius 6356766 m. */
double sj_geopotential(double z_m);

#endif

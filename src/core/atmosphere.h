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

#include <stdatomic.h>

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
 * 1e-12 for 1/a (2e-11 and 1e-13 measured), at a fraction of the cost.
 * Inline: the right-hand side calls it at every stage, and a call's
 * prologue and stores were a fifth of its work. */
static inline void sj_air(double z_m, double *rho_kgm3, double *inv_a_spm);

/* The pieces of sj_air, built once by atmosphere.c (under pthread_once;
 * sj_air_ready says they are): on pieces of SJ_AIR_DZ of geometric altitude
 * from SJ_AIR_Z0, the density and 1/a as cubics in d = z - (the piece's
 * start). A layer base splits its piece in two: below split[k] the piece's
 * own cubic, above it upper[upper_of[k]] in d = z - split[k]. */
#define SJ_AIR_Z0 (-5000.0)
#define SJ_AIR_DZ 50.0
#define SJ_AIR_N 1818 /* to 85 900 m, below the last layer's top */
typedef struct SjAirPieces {
    double piece[SJ_AIR_N][8]; /* rho c0..c3, 1/a c0..c3 */
    double split[SJ_AIR_N];    /* z of a layer base inside piece k, else +inf */
    unsigned char upper_of[SJ_AIR_N];
    double upper[7][8];        /* the pieces above the layer bases */
} SjAirPieces;
/* hidden: the Lua module links the core, and a default-visibility global
 * would be read through the GOT on every call */
extern __attribute__((visibility("hidden"))) SjAirPieces sj_air_pieces;
extern __attribute__((visibility("hidden"))) atomic_int sj_air_ready;

/* sj_air before the pieces are built and outside them (the formulae). */
void sj_air_slow(double z_m, double *rho_kgm3, double *inv_a_spm);

static inline void sj_air(double z_m, double *rho_kgm3, double *inv_a_spm)
{
    double x = (z_m - SJ_AIR_Z0) * (1 / SJ_AIR_DZ);
    if (!(x >= 0 && x < SJ_AIR_N) || !atomic_load_explicit(&sj_air_ready, memory_order_acquire)) {
        sj_air_slow(z_m, rho_kgm3, inv_a_spm);
        return;
    }
    int k = (int)x;
    const double *c = sj_air_pieces.piece[k];
    double d = z_m - (SJ_AIR_Z0 + k * SJ_AIR_DZ);
    if (z_m >= sj_air_pieces.split[k]) {
        c = sj_air_pieces.upper[sj_air_pieces.upper_of[k]];
        d = z_m - sj_air_pieces.split[k];
    }
    *rho_kgm3 = c[0] + d * (c[1] + d * (c[2] + d * c[3]));
    *inv_a_spm = c[4] + d * (c[5] + d * (c[6] + d * c[7]));
}

/* Geopotential altitude (m') for geometric altitude z (m), radius 6356766 m. */
double sj_geopotential(double z_m);

#endif

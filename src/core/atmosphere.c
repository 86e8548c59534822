#include "atmosphere.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>

/* The 1976 standard's constants (NOAA-S/T 76-1562, Tables 2-4). */
#define R0 6356766.0      /* m, effective Earth radius for geopotential */
#define G0 9.80665        /* m/s^2 */
#define RSTAR 8.31432     /* J/(mol K), the standard's gas constant */
#define M0 0.0289644      /* kg/mol, sea-level molar mass */
#define RAIR (RSTAR / M0) /* 287.0531 J/(kg K) */
#define GAMMA 1.4

static const double Hb[8] = {0, 11000, 20000, 32000, 47000, 51000, 71000, 84852.0};
static const double Lb[7] = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002};

/* Per layer, computed once from the layer gradients (hard-coding the
 * rounded published pb would put layers off by ~1e-5): base temperature,
 * pressure and density, and the constants of the density law, so that a
 * call costs one exp (isothermal: rho = rho_b exp(-k dh), k = g0 M0 /
 * (R* Tb)) or one exp and one log (gradient: p = pb (T/Tb)^-k with
 * k = g0 M0 / (R* L), so rho = exp(Ab - (k + 1) ln T)) instead of a pow and
 * a division. Built under pthread_once (the optimiser's threads fly
 * concurrently); `sj_air_ready` spares the call once built. */
static double Tb[8], Pb[8], Rhob[8], Kb[7], Ab[7];
/* above 86 km: ln of the ratio of consecutive nodes */
#define NUP 12
static double lnp_up[NUP - 1], lnr_up[NUP - 1];
static pthread_once_t layers_once = PTHREAD_ONCE_INIT;
atomic_int sj_air_ready;

/* The flight model's air (sj_air, atmosphere.h): the cubics have the
 * formulae's values and slopes at their pieces' ends (Hermite). Geometric
 * pieces spare the call the geopotential's division. The error,
 * max |d4 f/dz4| dz^4 / 384, is at most 2e-11 relative for the density and
 * 1e-13 for 1/a (tests/core/test_atmosphere.c). */
SjAirPieces sj_air_pieces;

/* Above 86 km the standard is no longer a closed form in p and rho; skipjet
 * follows its published values (NOAA-S/T 76-1562, Table I) exponentially
 * between the nodes below (local scale height ln(rho_i/rho_i+1)/dz, 5.4 km
 * at 86 km growing to 36 km at 200 km), and beyond 200 km continues with the
 * last scale height. Temperature above 86 km is the standard's defining
 * profile (isothermal, elliptical, linear, exponential segments). */
static const double zup[NUP] = {86e3, 90e3, 95e3, 100e3, 105e3, 110e3,
                                115e3, 120e3, 130e3, 150e3, 175e3, 200e3};
static const double pup[NUP] = {3.7338e-1, 1.8359e-1, 7.5966e-2, 3.2011e-2,
                                1.4477e-2, 7.1042e-3, 4.0096e-3, 2.5382e-3,
                                1.2505e-3, 4.5422e-4, 1.7936e-4, 8.4736e-5};
static const double rup[NUP] = {6.958e-6, 3.416e-6, 1.393e-6, 5.604e-7,
                                2.325e-7, 9.708e-8, 4.289e-8, 2.222e-8,
                                8.152e-9, 2.076e-9, 6.339e-10, 2.541e-10};

/* Density at geopotential H in layer i, where the temperature is TM. */
static double layer_rho(int i, double H, double TM)
{
    if (Lb[i] == 0.0) return Rhob[i] * exp(-Kb[i] * (H - Hb[i]));
    return exp(Ab[i] - (Kb[i] + 1) * log(TM));
}

static void init_air(void);

static void init_layers(void)
{
    Tb[0] = 288.15;
    Pb[0] = 101325.0;
    for (int i = 0; i < 7; i++) {
        Rhob[i] = Pb[i] / (RAIR * Tb[i]);
        Kb[i] = G0 * M0 / (RSTAR * (Lb[i] == 0.0 ? Tb[i] : Lb[i]));
        Ab[i] = log(Rhob[i]) + (Kb[i] + 1) * log(Tb[i]);
        Tb[i + 1] = Tb[i] + Lb[i] * (Hb[i + 1] - Hb[i]);
        Pb[i + 1] = layer_rho(i, Hb[i + 1], Tb[i + 1]) * RAIR * Tb[i + 1];
    }
    for (int k = 0; k + 1 < NUP; k++) {
        lnp_up[k] = log(pup[k + 1] / pup[k]);
        lnr_up[k] = log(rup[k + 1] / rup[k]);
    }
    init_air();
    atomic_store_explicit(&sj_air_ready, 1, memory_order_release);
}

/* c0..c3 of the cubic in d in [0, h] with values fa, fb and slopes ga, gb
 * at its ends */
static void hermite_cubic(double h, double fa, double fb, double ga, double gb, double *c)
{
    double q = (fb - fa) / h;
    c[0] = fa;
    c[1] = ga;
    c[2] = (3 * q - 2 * ga - gb) / h;
    c[3] = (ga + gb - 2 * q) / (h * h);
}

/* Density and 1/a on [za, zb] in layer i, with their slopes in z
 * (dH/dz = (R0 / (R0 + z))^2). */
static void fit_piece(int i, double za, double zb, double *c)
{
    double z[2] = {za, zb}, r[2], gr[2], ia[2], gi[2];
    for (int e = 0; e < 2; e++) {
        double H = R0 * z[e] / (R0 + z[e]), dHdz = (R0 / (R0 + z[e])) * (R0 / (R0 + z[e]));
        double T = Tb[i] + Lb[i] * (H - Hb[i]);
        r[e] = layer_rho(i, H, T);
        /* d rho / dH = -rho (k + 1) L / T, or -rho k in an isothermal layer */
        gr[e] = (Lb[i] == 0 ? -Kb[i] * r[e] : -r[e] * (Kb[i] + 1) * Lb[i] / T) * dHdz;
        /* 1/a = (gamma R T)^-1/2: d(1/a)/dH = -(1/a) L / (2 T) */
        ia[e] = 1 / sqrt(GAMMA * RAIR * T);
        gi[e] = -ia[e] * Lb[i] / (2 * T) * dHdz;
    }
    hermite_cubic(zb - za, r[0], r[1], gr[0], gr[1], c);
    hermite_cubic(zb - za, ia[0], ia[1], gi[0], gi[1], c + 4);
}

static int layer_at(double z)
{
    double H = R0 * z / (R0 + z);
    int i = 0;
    while (i < 6 && H >= Hb[i + 1]) i++;
    return i;
}

static void init_air(void)
{
    int nu = 0;
    for (int k = 0; k < SJ_AIR_N; k++) {
        double za = SJ_AIR_Z0 + k * SJ_AIR_DZ, zb = za + SJ_AIR_DZ;
        int i = layer_at(za), j = layer_at(zb);
        sj_air_pieces.split[k] = INFINITY;
        if (j == i) {
            fit_piece(i, za, zb, sj_air_pieces.piece[k]);
            continue;
        }
        /* a layer base inside: z of H = Hb[j] */
        double zs = R0 * Hb[j] / (R0 - Hb[j]);
        fit_piece(i, za, zs, sj_air_pieces.piece[k]);
        fit_piece(j, zs, zb, sj_air_pieces.upper[nu]);
        sj_air_pieces.split[k] = zs;
        sj_air_pieces.upper_of[k] = (unsigned char)nu++;
    }
}

/* The layer of the last call, checked first (a flight's calls stay in a
 * layer for many steps). Shared by all threads: relaxed, since any start
 * finds the same layer, and written only when it changes. */
static atomic_int last_layer;
/* the geopotential range of each layer: the first goes on below the
 * ground, the last above its top (to 86 km geometric) */
static const double layer_lo[7] = {-INFINITY, 11000, 20000, 32000, 47000, 51000, 71000};
static const double layer_hi[7] = {11000, 20000, 32000, 47000, 51000, 71000, INFINITY};

/* The layer of geopotential H: the first one whose top is above H (NaN in
 * the first). */
static int layer_of(double H)
{
    int i = atomic_load_explicit(&last_layer, memory_order_relaxed);
    if (H >= layer_lo[i] && H < layer_hi[i]) return i;
    i = 0;
    while (i < 6 && H >= Hb[i + 1]) i++;
    atomic_store_explicit(&last_layer, i, memory_order_relaxed);
    return i;
}

double sj_geopotential(double z_m)
{
    return R0 * z_m / (R0 + z_m);
}

/* Kinetic temperature 80-86 km: T = TM * M/M0 with the standard's molecular
 * weight ratio (Table 8), every 0.5 km from 80 km. p, rho and the speed of
 * sound use the molecular-scale temperature TM, as the standard does. */
static const double mratio[13] = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                  0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                  0.999694, 0.999641, 0.999579};

static double upper_T(double z)
{
    double zk = z / 1000.0;
    if (zk < 91.0) return 186.8673;
    if (zk < 110.0) {
        double u = (zk - 91.0) / -19.9429;
        return 263.1905 - 76.3232 * sqrt(1.0 - u * u);
    }
    if (zk < 120.0) return 240.0 + 12.0 * (zk - 110.0);
    double xi = (zk - 120.0) * (6356.766 + 120.0) / (6356.766 + zk);
    return 1000.0 - 640.0 * exp(-0.01875 * xi);
}

void sj_atmosphere(double z_m, SjAtmos *out)
{
    if (!atomic_load_explicit(&sj_air_ready, memory_order_acquire)) pthread_once(&layers_once, init_layers);
    double T, p, rho, a;
    if (z_m <= 86000.0) {
        double H = sj_geopotential(z_m);
        int i = layer_of(H);
        double TM = Tb[i] + Lb[i] * (H - Hb[i]);
        rho = layer_rho(i, H, TM);
        p = rho * RAIR * TM;
        a = sqrt(GAMMA * RAIR * TM);
        T = TM;
        if (z_m > 80000.0) {
            double s = (z_m - 80000.0) / 500.0;
            int k = (int)s;
            if (k > 11) k = 11;
            double f = s - k;
            T = TM * (mratio[k] + f * (mratio[k + 1] - mratio[k]));
        }
    } else {
        int k = 0;
        while (k < NUP - 2 && z_m > zup[k + 1]) k++;
        double f = (z_m - zup[k]) / (zup[k + 1] - zup[k]);
        p = pup[k] * exp(f * lnp_up[k]);
        rho = rup[k] * exp(f * lnr_up[k]);
        T = upper_T(z_m);
        a = sqrt(GAMMA * p / rho);
    }
    out->T_K = T;
    out->p_Pa = p;
    out->rho_kgm3 = rho;
    out->a_mps = a;
}

void sj_air_slow(double z_m, double *rho, double *inv_a)
{
    if (!atomic_load_explicit(&sj_air_ready, memory_order_acquire)) pthread_once(&layers_once, init_layers);
    double x = (z_m - SJ_AIR_Z0) * (1 / SJ_AIR_DZ);
    if (x >= 0 && x < SJ_AIR_N) {
        sj_air(z_m, rho, inv_a);
        return;
    }
    SjAtmos at;
    sj_atmosphere(z_m, &at);
    *rho = at.rho_kgm3;
    *inv_a = 1 / at.a_mps;
}

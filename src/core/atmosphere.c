#include "atmosphere.h"

#include <math.h>
#include <pthread.h>

/* The 1976 standard's constants (NOAA-S/T 76-1562, Tables 2-4). */
#define R0 6356766.0      /* m, effective Earth radius for geopotential */
#define G0 9.80665        /* m/s^2 */
#define RSTAR 8.31432     /* J/(mol K), the standard's gas constant */
#define M0 0.0289644      /* kg/mol, sea-level molar mass */
#define RAIR (RSTAR / M0) /* 287.0531 J/(kg K) */
#define GAMMA 1.4

static const double Hb[8] = {0, 11000, 20000, 32000, 47000, 51000, 71000, 84852.0};
static const double Lb[7] = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002};
/* Base temperatures and pressures, computed once from the layer gradients
 * (hard-coding the rounded published pb would put layers off by ~1e-5);
 * pthread_once because the optimiser's threads fly concurrently. */
static double Tb[8], Pb[8];
static pthread_once_t layers_once = PTHREAD_ONCE_INIT;

static double layer_p(int i, double H)
{
    double dh = H - Hb[i];
    if (Lb[i] == 0.0) return Pb[i] * exp(-G0 * M0 * dh / (RSTAR * Tb[i]));
    return Pb[i] * pow(Tb[i] / (Tb[i] + Lb[i] * dh), G0 * M0 / (RSTAR * Lb[i]));
}

static void init_layers(void)
{
    Tb[0] = 288.15;
    Pb[0] = 101325.0;
    for (int i = 0; i < 7; i++) {
        Tb[i + 1] = Tb[i] + Lb[i] * (Hb[i + 1] - Hb[i]);
        Pb[i + 1] = layer_p(i, Hb[i + 1]);
    }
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

/* Above 86 km the standard is no longer a closed form in p and rho; skipjet
 * follows its published values (NOAA-S/T 76-1562, Table I) exponentially
 * between the nodes below (local scale height ln(rho_i/rho_i+1)/dz, 5.4 km
 * at 86 km growing to 36 km at 200 km), and beyond 200 km continues with the
 * last scale height. Temperature above 86 km is the standard's defining
 * profile (isothermal, elliptical, linear, exponential segments). */
#define NUP 12
static const double zup[NUP] = {86e3, 90e3, 95e3, 100e3, 105e3, 110e3,
                                115e3, 120e3, 130e3, 150e3, 175e3, 200e3};
static const double pup[NUP] = {3.7338e-1, 1.8359e-1, 7.5966e-2, 3.2011e-2,
                                1.4477e-2, 7.1042e-3, 4.0096e-3, 2.5382e-3,
                                1.2505e-3, 4.5422e-4, 1.7936e-4, 8.4736e-5};
static const double rup[NUP] = {6.958e-6, 3.416e-6, 1.393e-6, 5.604e-7,
                                2.325e-7, 9.708e-8, 4.289e-8, 2.222e-8,
                                8.152e-9, 2.076e-9, 6.339e-10, 2.541e-10};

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
    pthread_once(&layers_once, init_layers);
    double T, p, rho, a;
    if (z_m <= 86000.0) {
        double H = sj_geopotential(z_m);
        int i = 0;
        while (i < 6 && H >= Hb[i + 1]) i++;
        double TM = Tb[i] + Lb[i] * (H - Hb[i]);
        p = layer_p(i, H);
        rho = p / (RAIR * TM);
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
        p = pup[k] * pow(pup[k + 1] / pup[k], f);
        rho = rup[k] * pow(rup[k + 1] / rup[k], f);
        T = upper_T(z_m);
        a = sqrt(GAMMA * p / rho);
    }
    out->T_K = T;
    out->p_Pa = p;
    out->rho_kgm3 = rho;
    out->a_mps = a;
}

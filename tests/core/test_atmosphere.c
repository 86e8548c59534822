/* U.S. Standard Atmosphere 1976 against the standard's published tables
 * (NOAA-S/T 76-1562, Table I), at geometric and geopotential altitudes. */
#include "atmosphere.h"
#include "tap.h"

typedef struct { double z, T, p, rho, a; } Row;

/* geometric altitude z (m); a = 0 where the table gives none */
static const Row geometric[] = {
    {-1000, 294.651, 113929, 1.34700, 344.11},
    {0, 288.150, 101325, 1.22500, 340.29},
    {5000, 255.676, 54048.3, 0.736429, 320.55},
    {10000, 223.252, 26499.9, 0.413510, 299.53},
    {11000, 216.774, 22699.9, 0.364801, 295.15},
    {20000, 216.650, 5529.31, 0.0889097, 295.07},
    {25000, 221.552, 2549.22, 0.0400837, 298.39},
    {30000, 226.509, 1197.03, 0.0184101, 301.71},
    {40000, 250.350, 287.144, 0.00399566, 317.19},
    {50000, 270.650, 79.7791, 0.00102688, 329.80},
    {60000, 247.021, 21.9587, 3.09676e-4, 315.07},
    {70000, 219.585, 5.22091, 8.28283e-5, 297.06},
    {80000, 198.639, 1.05247, 1.84580e-5, 282.54},
    {86000, 186.867, 0.373384, 6.95788e-6, 274.10},
    {100000, 195.08, 0.032011, 5.604e-7, 0},
    {115000, 300.00, 0.0040096, 4.289e-8, 0},
};

/* layer bases at geopotential altitude H (m'), from the standard's layer
 * constants as tabulated (T, p, rho) */
static const Row geopotential[] = {
    {11000, 216.650, 22632.06, 0.36392, 0},
    {20000, 216.650, 5474.889, 0.088035, 0},
    {32000, 228.650, 868.019, 0.013225, 0},
    {47000, 270.650, 110.906, 1.4275e-3, 0},
    {51000, 270.650, 66.939, 8.6160e-4, 0},
    {71000, 214.650, 3.9564, 6.4211e-5, 0},
};

static void check(const Row *r, double z, const char *kind, double H)
{
    SjAtmos a;
    sj_atmosphere(z, &a);
    char what[96];
    snprintf(what, sizeof what, "%s %.0f m: T", kind, H);
    tap_close(a.T_K, r->T, 5e-4, what);
    snprintf(what, sizeof what, "%s %.0f m: p", kind, H);
    tap_close(a.p_Pa, r->p, 5e-4, what);
    snprintf(what, sizeof what, "%s %.0f m: rho", kind, H);
    tap_close(a.rho_kgm3, r->rho, 5e-4, what);
    if (r->a > 0) {
        snprintf(what, sizeof what, "%s %.0f m: a", kind, H);
        tap_close(a.a_mps, r->a, 5e-4, what);
    }
}

int main(void)
{
    for (size_t i = 0; i < sizeof geometric / sizeof geometric[0]; i++)
        check(&geometric[i], geometric[i].z, "geometric", geometric[i].z);
    for (size_t i = 0; i < sizeof geopotential / sizeof geopotential[0]; i++) {
        double H = geopotential[i].z, r0 = 6356766.0;
        double z = r0 * H / (r0 - H);
        tap_close(sj_geopotential(z), H, 1e-12, "geopotential round trip");
        check(&geopotential[i], z, "geopotential", H);
    }
    /* the extension above 86 km joins the layers continuously and falls */
    SjAtmos lo, hi, top;
    sj_atmosphere(86000 - 1e-3, &lo);
    sj_atmosphere(86000 + 1e-3, &hi);
    tap_close(hi.rho_kgm3, lo.rho_kgm3, 1e-4, "density continuous at 86 km");
    tap_close(hi.p_Pa, lo.p_Pa, 1e-4, "pressure continuous at 86 km");
    int falls = 1;
    double prev = lo.rho_kgm3;
    for (double z = 86500; z <= 300000; z += 500) {
        sj_atmosphere(z, &top);
        falls &= top.rho_kgm3 < prev && top.rho_kgm3 > 0;
        prev = top.rho_kgm3;
    }
    tap_ok(falls, "density decreases strictly from 86 to 300 km");
    return tap_done();
}

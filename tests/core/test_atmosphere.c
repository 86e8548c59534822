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
    {15000, 216.650, 12111, 0.19476, 295.07},
    {20000, 216.650, 5529.31, 0.0889097, 295.07},
    {25000, 221.552, 2549.22, 0.0400837, 298.39},
    {30000, 226.509, 1197.03, 0.0184101, 301.71},
    {35000, 236.513, 574.59, 8.4634e-3, 308.30},
    {40000, 250.350, 287.144, 0.00399566, 317.19},
    {45000, 264.164, 149.10, 1.9663e-3, 325.82},
    {50000, 270.650, 79.7791, 0.00102688, 329.80},
    {55000, 260.771, 42.525, 5.6810e-4, 323.72},
    {60000, 247.021, 21.9587, 3.09676e-4, 315.07},
    {65000, 233.292, 10.929, 1.6321e-4, 306.19},
    {70000, 219.585, 5.22091, 8.28283e-5, 297.06},
    {75000, 208.399, 2.3881, 3.9921e-5, 289.40},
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

/* The standard's formulae as written (pow for the gradient layers, a
 * division for the density), to bound what skipjet's per-layer constants
 * change: p = pb (Tb / T)^(g0 M0 / (R* L)), or pb exp(-g0 M0 dh / (R* Tb)). */
static void reference(double z, double *p, double *rho, double *a)
{
    static const double Hb[8] = {0, 11000, 20000, 32000, 47000, 51000, 71000, 84852.0};
    static const double Lb[7] = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002};
    const double g0 = 9.80665, rs = 8.31432, m0 = 0.0289644, rair = rs / m0, r0 = 6356766.0;
    double Tb[8] = {288.15}, Pb[8] = {101325.0};
    for (int i = 0; i < 7; i++) {
        double dh = Hb[i + 1] - Hb[i];
        Tb[i + 1] = Tb[i] + Lb[i] * dh;
        Pb[i + 1] = Lb[i] == 0 ? Pb[i] * exp(-g0 * m0 * dh / (rs * Tb[i]))
                               : Pb[i] * pow(Tb[i] / Tb[i + 1], g0 * m0 / (rs * Lb[i]));
    }
    double H = r0 * z / (r0 + z);
    int i = 0;
    while (i < 6 && H >= Hb[i + 1]) i++;
    double dh = H - Hb[i], T = Tb[i] + Lb[i] * dh;
    *p = Lb[i] == 0 ? Pb[i] * exp(-g0 * m0 * dh / (rs * Tb[i])) : Pb[i] * pow(Tb[i] / T, g0 * m0 / (rs * Lb[i]));
    *rho = *p / (rair * T);
    *a = sqrt(1.4 * rair * T);
}

static double rel(double x, double ref) { return fabs(x - ref) / fabs(ref); }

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
    double worst_p = 0, worst_rho = 0, worst_a = 0, at = 0;
    for (double z = -5000; z <= 86000; z += 0.731) {
        double p, rho, a;
        reference(z, &p, &rho, &a);
        SjAtmos s;
        sj_atmosphere(z, &s);
        if (rel(s.rho_kgm3, rho) > worst_rho) worst_rho = rel(s.rho_kgm3, rho), at = z;
        worst_p = fmax(worst_p, rel(s.p_Pa, p));
        worst_a = fmax(worst_a, rel(s.a_mps, a));
    }
    /* at every layer base and the top of the layers (84 852 m', the layers
     * end at 86 km geometric just above it), just below, on and just above,
     * against the formulae with pow; visited in an order
     * that jumps between far layers and steps to neighbours, so the layer of
     * the last call is in turn right, one off and far off */
    {
        static const double bases[7] = {11000, 20000, 32000, 47000, 51000, 71000, 84852};
        static const double offs[7] = {-1, -1e-3, -1e-9, 0, 1e-9, 1e-3, 1};
        double worst = 0, worst_air = 0;
        int n = 0;
        for (int rep = 0; rep < 2; rep++)
            for (int k = 0; k < 7 * 7; k++) {
                int b = rep ? (k * 3) % 7 : k / 7, o = rep ? (k * 5) % 7 : k % 7;
                double H = bases[b] + offs[o], r0 = 6356766.0, z = r0 * H / (r0 - H);
                if (z > 86000) continue;
                double p, rho, a;
                reference(z, &p, &rho, &a);
                SjAtmos s;
                sj_atmosphere(z, &s);
                worst = fmax(worst, fmax(rel(s.rho_kgm3, rho), fmax(rel(s.p_Pa, p), rel(s.a_mps, a))));
                double r, ia;
                sj_air(z, &r, &ia);
                worst_air = fmax(worst_air, fmax(rel(r, s.rho_kgm3), rel(ia, 1 / s.a_mps)));
                /* a call far away in between: the next one starts from another layer */
                if (k % 2) sj_atmosphere(k % 4 == 1 ? -3000 : 80000, &s);
                n++;
            }
        tap_ok(worst <= 1e-13, "%d points at the layer bases: rho, p and a within %.2g of the formulae with pow",
               n, worst);
        tap_ok(worst_air <= 1e-10, "the flight model's air there within %.2g of sj_atmosphere", worst_air);
    }
    /* the flight model's air: cubic pieces, within their error bound */
    double air_rho = 0, air_ia = 0, air_at = 0;
    for (double z = -5000; z <= 120000; z += 0.377) {
        SjAtmos s;
        sj_atmosphere(z, &s);
        double r, ia;
        sj_air(z, &r, &ia);
        if (rel(r, s.rho_kgm3) > air_rho) air_rho = rel(r, s.rho_kgm3), air_at = z;
        air_ia = fmax(air_ia, rel(ia, 1 / s.a_mps));
    }
    tap_ok(air_rho <= 1e-10 && air_ia <= 1e-12,
           "sj_air, -5 to 120 km: density within %.2g of the formulae (at %.0f m), 1/a within %.2g", air_rho,
           air_at, air_ia);
    tap_ok(worst_rho <= 1e-13 && worst_p <= 1e-13 && worst_a <= 1e-15,
           "-5 to 86 km against the formulae with pow: rho %.2g (at %.0f m), p %.2g, a %.2g relative", worst_rho,
           at, worst_p, worst_a);
    return tap_done();
}

/* The pure parts of the plot module: column display units, quoting of user
 * text for gnuplot, and decimation of live data. No gnuplot, no I/O. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sj_plot.h"

/* {==== Column display units ====} */

typedef struct ColInfo {
    const char *name;
    double scale;        /* SI value * scale = displayed value */
    const char *utf8;    /* axis label for graphic terminals */
    const char *ascii;   /* axis label for the text terminal */
} ColInfo;

#define RAD_TO_DEG (180.0 / 3.14159265358979323846)

static const ColInfo col_info[] = {
    /* trajectory columns */
    {"t", 1, "time t [s]", "t [s]"},
    {"L", 1e-3, "range L [km]", "L [km]"},
    {"H", 1e-3, "altitude H [km]", "H [km]"},
    {"V", 1, "speed V [m/s]", "V [m/s]"},
    {"theta", RAD_TO_DEG, "path angle θ [deg]", "theta [deg]"},
    {"m", 1, "mass m [kg]", "m [kg]"},
    {"M", 1, "Mach number M", "Mach M"},
    {"q", 1e-3, "dynamic pressure q [kPa]", "q [kPa]"},
    {"rho", 1, "air density ρ [kg/m³]", "rho [kg/m^3]"},
    {"P", 1e-3, "thrust P [kN]", "P [kN]"},
    {"X", 1e-3, "drag X [kN]", "X [kN]"},
    {"Y", 1e-3, "lift Y [kN]", "Y [kN]"},
    {"G", 1, "fuel flow G [kg/s]", "G [kg/s]"},
    {"heat_rate", 1e-6, "heat rate ρV³/2 [MW/m²]", "heat rate [MW/m^2]"},
    {"Q", 1e-9, "heat load Q [GJ/m²]", "Q [GJ/m^2]"},
    {"engine", 1, "engine on", "engine"},
    {"lat", RAD_TO_DEG, "latitude [deg]", "lat [deg]"},
    {"lon", RAD_TO_DEG, "longitude [deg]", "lon [deg]"},
    {"heading", RAD_TO_DEG, "heading from north [deg]", "heading [deg]"},
    /* summary fields (sweep tables) */
    {"range", 1e-3, "range [km]", "range [km]"},
    {"range_basic", 1e-3, "range of the basic segment [km]", "basic range [km]"},
    {"range_descent", 1e-3, "range of the descent [km]", "descent range [km]"},
    {"duration", 1, "flight time [s]", "duration [s]"},
    {"burns", 1, "number of burns", "burns"},
    {"burn_time", 1, "engine-on time [s]", "burn time [s]"},
    {"fuel_used", 1, "fuel used [kg]", "fuel used [kg]"},
    {"fuel", 1, "fuel [kg]", "fuel [kg]"},
    {"mean_speed", 1, "mean speed [m/s]", "mean speed [m/s]"},
    {"H_min", 1e-3, "minimum altitude [km]", "H min [km]"},
    {"H_max", 1e-3, "maximum altitude [km]", "H max [km]"},
    {"V_max", 1, "maximum speed [m/s]", "V max [m/s]"},
    {"theta_min", RAD_TO_DEG, "minimum path angle [deg]", "theta min [deg]"},
    {"theta_max", RAD_TO_DEG, "maximum path angle [deg]", "theta max [deg]"},
    {"theta0", RAD_TO_DEG, "launch angle θ₀ [deg]", "theta0 [deg]"},
    {"q_max", 1e-3, "maximum dynamic pressure [kPa]", "q max [kPa]"},
    {"heat_rate_max", 1e-6, "maximum heat rate [MW/m²]", "heat rate max [MW/m^2]"},
    {"K", 1, "lift-to-drag ratio K", "K"},
    {"V0", 1, "initial speed V₀ [m/s]", "V0 [m/s]"},
    {"H0", 1e-3, "initial altitude H₀ [km]", "H0 [km]"},
    /* scenario paths (the axes of sweeps) */
    {"start.V", 1, "initial speed V₀ [m/s]", "V0 [m/s]"},
    {"start.H", 1e-3, "initial altitude H₀ [km]", "H0 [km]"},
    {"start.theta", RAD_TO_DEG, "initial path angle θ₀ [deg]", "theta0 [deg]"},
    {"vehicle.K", 1, "lift-to-drag ratio K", "K"},
    {"vehicle.mass", 1, "initial mass [kg]", "mass [kg]"},
    {"vehicle.fuel", 1, "ramjet fuel [kg]", "fuel [kg]"},
    {"boost.theta0", RAD_TO_DEG, "launch angle θ₀ [deg]", "theta0 [deg]"},
    {"boost.fuel", 1, "booster fuel [kg]", "booster fuel [kg]"},
};

static const ColInfo *lookup(const char *name)
{
    for (size_t i = 0; i < sizeof col_info / sizeof col_info[0]; i++)
        if (strcmp(col_info[i].name, name) == 0) return &col_info[i];
    return NULL;
}

int sj_plot_column_info(const char *name, double *scale, const char **label_utf8,
                        const char **label_ascii)
{
    const ColInfo *c = lookup(name);
    /* "summary.range", "start.V": the units of the last part */
    const char *dot = strrchr(name, '.');
    if (!c && dot && dot[1]) c = lookup(dot + 1);
    if (c) {
        if (scale) *scale = c->scale;
        if (label_utf8) *label_utf8 = c->utf8;
        if (label_ascii) *label_ascii = c->ascii;
        return 1;
    }
    if (scale) *scale = 1;
    if (label_utf8) *label_utf8 = name;
    if (label_ascii) *label_ascii = name;
    return 0;
}

/* {==== Sixel ====} */

int sj_plot_sixel_wanted(const char *da1)
{
    const char *env = getenv("SKIPJET_SIXEL");
    if (env && *env) return strcmp(env, "0") != 0;
    const char *p = da1 ? strstr(da1, "\033[?") : NULL;
    if (!p) return 0;
    for (p += 3; *p && *p != 'c';) {
        char *end;
        long v = strtol(p, &end, 10);
        if (end == p) return 0;
        if (v == 4) return 1;
        p = *end == ';' ? end + 1 : end;
    }
    return 0;
}

/* {==== Quoting ====} */

size_t sj_plot_quote(char *dst, size_t cap, const char *s)
{
    size_t n = 0;
#define PUT(c)                                  \
    do {                                        \
        if (dst && n + 1 < cap) dst[n] = (c);   \
        n++;                                    \
    } while (0)
    const unsigned char *p = (const unsigned char *)(s ? s : "");
    if (!strchr((const char *)p, '\'')) {
        PUT('\'');
        for (; *p; p++) PUT(*p < 0x20 || *p == 0x7f ? ' ' : (char)*p);
        PUT('\'');
    } else {
        /* ('it'."'".'s'): single-quoted runs joined by a double-quoted lone
         * quote, which holds nothing gnuplot could expand */
        int open = 0;
        PUT('(');
        for (const unsigned char *q = p; *q; q++) {
            if (*q == '\'') {
                if (open) PUT('\'');
                open = 0;
                if (q != p) PUT('.');
                PUT('"');
                PUT('\'');
                PUT('"');
            } else {
                if (!open) {
                    if (q != p) PUT('.');
                    PUT('\'');
                    open = 1;
                }
                PUT(*q < 0x20 || *q == 0x7f ? ' ' : (char)*q);
            }
        }
        if (open) PUT('\'');
        PUT(')');
    }
#undef PUT
    if (dst && cap) dst[n < cap ? n : cap - 1] = '\0';
    return n;
}

/* {==== Decimation ====} */

/* Collects the kept rows of bucket [a, b) into k[] (sorted, unique) and
 * returns their number (at most 7). */
static int bucket_rows(const double *x, const double *y, size_t a, size_t b, size_t k[7])
{
    size_t cand[7];
    int nc = 0;
    size_t ixmin = SIZE_MAX, ixmax = SIZE_MAX, iymin = SIZE_MAX, iymax = SIZE_MAX,
           inan = SIZE_MAX;
    for (size_t i = a; i < b; i++) {
        double xi = x[i], yi = y[i];
        if (isnan(xi) || isnan(yi)) {
            if (inan == SIZE_MAX) inan = i;
            continue;
        }
        if (ixmin == SIZE_MAX) {
            ixmin = ixmax = iymin = iymax = i;
            continue;
        }
        if (xi < x[ixmin]) ixmin = i;
        if (xi > x[ixmax]) ixmax = i;
        if (yi < y[iymin]) iymin = i;
        if (yi > y[iymax]) iymax = i;
    }
    cand[nc++] = a;
    cand[nc++] = b - 1;
    if (ixmin != SIZE_MAX) {
        cand[nc++] = ixmin;
        cand[nc++] = ixmax;
        cand[nc++] = iymin;
        cand[nc++] = iymax;
    }
    if (inan != SIZE_MAX) cand[nc++] = inan;
    /* insertion sort + unique */
    for (int i = 1; i < nc; i++) {
        size_t v = cand[i];
        int j = i - 1;
        while (j >= 0 && cand[j] > v) {
            cand[j + 1] = cand[j];
            j--;
        }
        cand[j + 1] = v;
    }
    int nk = 0;
    for (int i = 0; i < nc; i++)
        if (nk == 0 || k[nk - 1] != cand[i]) k[nk++] = cand[i];
    return nk;
}

static size_t decimate_pass(const double *x, const double *y, size_t n, size_t nb, size_t *idx)
{
    size_t count = 0;
    for (size_t bk = 0; bk < nb; bk++) {
        size_t a = (size_t)((double)bk * (double)n / (double)nb);
        size_t b = (size_t)((double)(bk + 1) * (double)n / (double)nb);
        if (bk == nb - 1) b = n;
        if (b <= a) continue;
        size_t k[7];
        int nk = bucket_rows(x, y, a, b, k);
        for (int i = 0; i < nk; i++) {
            if (idx) idx[count] = k[i];
            count++;
        }
    }
    return count;
}

size_t sj_plot_decimate(const double *x, const double *y, size_t n, size_t max_points,
                        size_t *idx)
{
    if (n <= max_points) {
        for (size_t i = 0; i < n; i++) idx[i] = i;
        return n;
    }
    if (max_points < 8) {
        /* Too few for buckets: evenly spaced rows, first and last included. */
        if (max_points == 0) return 0;
        if (max_points == 1) {
            idx[0] = 0;
            return 1;
        }
        for (size_t i = 0; i < max_points; i++)
            idx[i] = (size_t)((double)i * (double)(n - 1) / (double)(max_points - 1));
        return max_points;
    }
    /* A bucket keeps 2 to 7 rows (2 where y is monotonic inside it, 4 at a
     * turning point of a monotonic x): start from 2 a bucket and shrink the
     * bucket count until the rows fit (two or three passes). */
    size_t nb = max_points / 2;
    for (;;) {
        size_t c = decimate_pass(x, y, n, nb, NULL);
        if (c <= max_points || nb <= 1) break;
        size_t nb2 = (size_t)((double)nb * (double)max_points / (double)c);
        nb = nb2 < nb ? nb2 : nb - 1;
        if (nb < 1) nb = 1;
    }
    return decimate_pass(x, y, n, nb, idx);
}

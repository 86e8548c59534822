/* Earth constants and gravity (SI units). */
#ifndef SJ_EARTH_H
#define SJ_EARTH_H

#define SJ_R_EARTH 6371000.0 /* m, mean radius used by the flight model */
#define SJ_G0 9.80665        /* m/s^2, standard gravity */
#define SJ_OMEGA_EARTH 7.292115e-5 /* rad/s, the Earth's rate of rotation (sidereal) */
#define SJ_PI 3.14159265358979323846
#define SJ_DEG (SJ_PI / 180.0)

/* Inverse-square gravity at geometric altitude h_m, m/s^2. */
static inline double sj_gravity(double h_m)
{
    double r = SJ_R_EARTH / (SJ_R_EARTH + h_m);
    return SJ_G0 * r * r;
}

#endif

#include "dynamics_rotating.h"

#include <math.h>
#include <stddef.h>

#include "earth.h"
#include "trig.h"

static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* east and north at longitude lon, latitude lat */
static void local_axes(double lat, double lon, double *east, double *north)
{
    double slat = sin(lat), clat = cos(lat), slon = sin(lon), clon = cos(lon);
    east[0] = -slon, east[1] = clon, east[2] = 0;
    north[0] = -slat * clon, north[1] = -slat * slon, north[2] = clat;
}

void sj_rot_place(double lat, double lon, double azimuth, double *u, double *w)
{
    double e[3], nth[3];
    local_axes(lat, lon, e, nth);
    u[0] = cos(lat) * cos(lon), u[1] = cos(lat) * sin(lon), u[2] = sin(lat);
    double ca = cos(azimuth), sa = sin(azimuth);
    for (int i = 0; i < 3; i++) w[i] = ca * nth[i] + sa * e[i];
}

/* du/dt and dw/dt for a ground speed-over-radius k and turn rate kappa */
static void directions(const double *u, const double *w, double k, double kappa, double *du)
{
    double n[3];
    cross(u, w, n);
    for (int i = 0; i < 3; i++) {
        du[i] = k * w[i];
        du[3 + i] = kappa * n[i] - k * u[i];
    }
}

/* The Coriolis and centrifugal acceleration at position r u with the
 * Earth-fixed velocity v, Omega along z. */
static void rotation_terms(double omega, double r, const double *u, const double *v, double *a)
{
    double w2r = omega * omega * r;
    a[0] = 2 * omega * v[1] + w2r * u[0];
    a[1] = -2 * omega * v[0] + w2r * u[1];
    a[2] = 0;
}

void sj_rot_set_bank(SjRotating *R, double sigma, const SjBankSchedule *b)
{
    R->bank = b && b->n > 0 ? b : NULL;
    R->cos_bank = cos(sigma), R->sin_bank = sin(sigma);
    R->t0 = NAN;
    R->nkink = R->bank ? sj_bank_kinks(b, R->kink) : 0;
}

void sj_rot_bank_start(SjRotating *R, double t) { R->t0 = t; }

int sj_rot_rhs(double t, const double *y, double *dy, void *ud)
{
    const SjRotating *R = ud;
    SjDynamics *d = R->dyn;
    int rc = sj_dyn_rhs(t, y, dy, d); /* the planar terms, and the forces at y */
    if (rc) return rc;
    SjForces local;
    const SjForces *f = sj_dyn_cached(d, y);
    if (!f) sj_dyn_forces(d, y, &local), f = &local;
    const double *u = y + R->iu, *w = u + 3;
    double V = y[SJ_Y_V], s, c;
    sj_sincos(y[SJ_Y_TH], &s, &c);
    double r = SJ_R_EARTH + y[SJ_Y_H], inv_m = 1 / y[SJ_Y_M];
    double vhat[3], l[3], n[3], v[3], a[3];
    for (int i = 0; i < 3; i++) {
        vhat[i] = c * w[i] + s * u[i];
        l[i] = c * u[i] - s * w[i];
        v[i] = V * vhat[i];
    }
    cross(u, w, n);
    rotation_terms(R->omega, r, u, v, a);
    double cb = R->cos_bank, sb = R->sin_bank;
    if (R->bank) {
        double sigma = sj_bank_at(R->bank, t - R->t0);
        cb = cos(sigma), sb = sin(sigma);
    }
    dy[SJ_Y_V] += dot(a, vhat);
    double Vc = V * c, kappa = 0;
    if (!d->hold_theta) {
        dy[SJ_Y_TH] = (f->Y * cb * inv_m - f->g * c) / V + Vc / r + dot(a, l) / V;
        /* the heading is undefined in vertical flight: no turn there */
        if (fabs(Vc) > 1e-9 * fabs(V)) kappa = (dot(a, n) - f->Y * sb * inv_m) / Vc;
    }
    directions(u, w, Vc / r, kappa, dy + R->iu);
    return 0;
}

void sj_rot_great_circle(const SjRotating *R, const double *y, double V, double H, double *dy)
{
    const double *u = y + R->iu;
    directions(u, u + 3, V / (SJ_R_EARTH + H), 0, dy + R->iu);
}

void sj_rot_ground(const double *u, const double *w, double *lat, double *lon, double *heading)
{
    *lat = atan2(u[2], hypot(u[0], u[1]));
    *lon = atan2(u[1], u[0]);
    double e[3], nth[3];
    local_axes(*lat, *lon, e, nth);
    double h = atan2(dot(w, e), dot(w, nth));
    *heading = h < 0 ? h + 2 * SJ_PI : h;
}

double sj_rot_angle(const double *a, const double *b)
{
    double c[3];
    cross(a, b, c);
    return atan2(sqrt(dot(c, c)), dot(a, b));
}

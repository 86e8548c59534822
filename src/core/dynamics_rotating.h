/* Three degrees of freedom over a rotating spherical Earth (Vinh, Busemann
 * & Culp 1980, ch. 2; share/doc/model.md): the paper's planar state (L, H,
 * V, theta, m, Q) keeps its meaning, V the speed relative to the rotating
 * Earth and its air, theta the path angle over the local horizontal, L the
 * distance flown along the ground track. Where the flight is on the globe
 * is two unit vectors in Earth-fixed axes (z along the spin axis, x
 * through latitude 0, longitude 0), integrated as direction cosines so
 * that nothing is singular at the poles:
 *   u  the position's direction,    du/dt = (V cos theta / r) w
 *   w  the velocity's horizontal direction,
 *                                   dw/dt = -(V cos theta / r) u + kappa n
 * with n = u x w (to the left of the track) and kappa the turn rate from
 * the side forces (the lift's bank component and Coriolis). The Earth-fixed
 * acceleration adds the Coriolis -2 Omega x v and centrifugal
 * -Omega x (Omega x r) terms to the paper's forces; lift lies in the plane
 * normal to v, tilted by the bank angle sigma (positive: to the right,
 * turning the flight right):
 *   dV/dt     = (P - X)/m - g sin theta + a_rot . v^
 *   dtheta/dt = (Y cos sigma / m - g cos theta)/V + V cos theta / r + a_rot . l / V
 *   kappa     = (-Y sin sigma / m + a_rot . n) / (V cos theta)
 * where l = -sin theta w + cos theta u is the lift's direction at zero bank.
 * With Omega = 0 and sigma = 0 the planar components' equations are the
 * paper's, term for term. */
#ifndef SJ_DYNAMICS_ROTATING_H
#define SJ_DYNAMICS_ROTATING_H

#include "bank.h"
#include "dynamics.h"

typedef struct SjRotating {
    SjDynamics *dyn;   /* the planar model whose forces this one uses */
    double omega;      /* rad/s, the Earth's rate; 0: a sphere at rest */
    double cos_bank, sin_bank; /* a constant bank */
    /* a scheduled bank instead (NULL: the constant): sigma at t - t0,
     * t0 the basic segment's start (NaN before it: the first node's) */
    const SjBankSchedule *bank;
    double t0;
    int nkink;         /* the schedule's kinks, s from t0 (sj_bank_kinks) */
    double kink[SJ_BANK_MAXN];
    int iu;            /* y[iu .. iu+2]: u; y[iu+3 .. iu+5]: w */
} SjRotating;

/* The bank of R: a constant sigma (rad), or the schedule b (n > 0; kept
 * by the caller, read at every call) with its kinks. */
void sj_rot_set_bank(SjRotating *R, double sigma, const SjBankSchedule *b);

/* The basic segment starts at t: the schedule's clock starts. */
void sj_rot_bank_start(SjRotating *R, double t);

/* u and w at latitude lat, longitude lon, heading azimuth (rad; azimuth
 * clockwise from north). */
void sj_rot_place(double lat, double lon, double azimuth, double *u, double *w);

/* The right-hand side of free flight: ud is an SjRotating. */
int sj_rot_rhs(double t, const double *y, double *dy, void *ud);

/* The direction components of a flight along its great circle at speed V
 * and altitude H, level (a cruise): dy[iu .. iu+5]. */
void sj_rot_great_circle(const SjRotating *R, const double *y, double V, double H, double *dy);

/* Latitude, longitude in (-pi, pi] and heading in [0, 2 pi) (rad) of the
 * directions u, w (normalised here: interpolated states drift off unit
 * length). */
void sj_rot_ground(const double *u, const double *w, double *lat, double *lon, double *heading);

/* The angle between two directions (rad, in [0, pi]); R_EARTH times it is
 * the great-circle distance. */
double sj_rot_angle(const double *a, const double *b);

#endif

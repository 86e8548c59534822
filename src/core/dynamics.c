#include "dynamics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "atmosphere.h"
#include "earth.h"
#include "trig.h"

struct SjDynCache {
    int valid;
    double y[SJ_NY];
    SjForces f;
    SjIspCell cell; /* where the Isp table was read last */
};

/* The flight condition at (H, V): air, Mach, dynamic pressure, gravity
 * (inverse-square: g0 (R / r)^2 with 1/r, which the caller keeps), heat
 * rate. */
static inline __attribute__((always_inline)) double condition(double H, double V, SjForces *f)
{
    double rho, inv_a;
    sj_air(H, &rho, &inv_a);
    double inv_r = 1 / (SJ_R_EARTH + H), Rr = SJ_R_EARTH * inv_r;
    f->rho = rho;
    f->M = V * inv_a;
    f->q = 0.5 * rho * V * V;
    f->g = SJ_G0 * Rr * Rr;
    f->heat_rate = f->q * V;
    return inv_r;
}

/* The forces at y; returns 1/r for the right-hand side. Inline in it (a
 * call cost it spills of everything live across). */
static inline __attribute__((always_inline)) double forces(const SjDynamics *d, const double *y, SjForces *f)
{
    double H = y[SJ_Y_H], V = y[SJ_Y_V];
    double inv_r = condition(H, V, f);
    sj_aero_forces(&d->aero, f->rho, V, f->M, H, d->lift_on, &f->X, &f->Y);
    f->outside = 0;
    f->tau = 0;
    switch (d->engine) {
    case SJ_ENG_RAMJET:
        f->tau = d->throttle;
        sj_ramjet(&d->ramjet, f->rho, V, f->M, H, d->throttle, &f->P, &f->G, &f->outside,
                  d->cache ? &d->cache->cell : NULL);
        break;
    case SJ_ENG_BOOSTER:
        f->P = d->booster_thrust_N;
        f->G = d->booster_flow_kgs;
        break;
    default:
        f->P = f->G = 0;
    }
    return inv_r;
}

void sj_dyn_forces(const SjDynamics *d, const double *y, SjForces *f) { forces(d, y, f); }

void sj_dyn_condition_at(const SjDynamics *d, int cruise, const double *y, SjForces *f)
{
    if (cruise) condition(d->cruise_H, d->cruise_V, f);
    else condition(y[SJ_Y_H], y[SJ_Y_V], f);
}


SjDynCache *sj_dyn_cache_new(void) { return calloc(1, sizeof(SjDynCache)); }

void sj_dyn_cache_free(SjDynCache *c) { free(c); }

/* Where the right-hand side puts the forces at y: in the cache, which
 * then remembers y, or in *local. */
static SjForces *forces_slot(SjDynamics *d, const double *y, SjForces *local)
{
    SjDynCache *c = d->cache;
    if (!c) return local;
    memcpy(c->y, y, sizeof c->y);
    c->valid = 1;
    return &c->f;
}

const SjForces *sj_dyn_cached(const SjDynamics *d, const double *y)
{
    const SjDynCache *c = d->cache;
    if (c && c->valid && memcmp(y, c->y, sizeof c->y) == 0) return &c->f;
    return NULL;
}

void sj_dyn_forget(SjDynamics *d)
{
    if (d->cache) d->cache->valid = 0;
}

void sj_dyn_forces_at(const SjDynamics *d, int cruise, const double *y, SjForces *f)
{
    const SjForces *c = sj_dyn_cached(d, y);
    if (c) *f = *c;
    else if (cruise) sj_cruise_forces(d, y, f);
    else sj_dyn_forces(d, y, f);
}

int sj_dyn_rhs(double t, const double *y, double *dy, void *ud)
{
    (void)t;
    SjDynamics *d = ud;
    SjForces local, *f = forces_slot(d, y, &local);
    double inv_r = forces(d, y, f);
    double V = y[SJ_Y_V], th = y[SJ_Y_TH];
    double inv_m = 1 / y[SJ_Y_M], s, c;
    sj_sincos(th, &s, &c);
    double Vc = V * c;
    dy[SJ_Y_L] = Vc * SJ_R_EARTH * inv_r;
    dy[SJ_Y_H] = V * s;
    dy[SJ_Y_V] = (f->P - f->X) * inv_m - f->g * s;
    dy[SJ_Y_TH] = d->hold_theta ? 0.0 : (f->Y * inv_m - f->g * c) / V + Vc * inv_r;
    dy[SJ_Y_M] = -f->G;
    dy[SJ_Y_Q] = f->heat_rate;
    return 0;
}

void sj_cruise_forces(const SjDynamics *d, const double *y, SjForces *f)
{
    double H = d->cruise_H, V = d->cruise_V, m = y[SJ_Y_M];
    double inv_r = condition(H, V, f);
    double geff = f->g - V * V * inv_r;
    f->Y = m * geff;                       /* lift balances weight less centripetal relief */
    double K = sj_aero_K(&d->aero, f->M, H);
    f->X = K > 0 ? f->Y / K : INFINITY;
    f->P = f->X;                           /* thrust balances drag */
    SjIspCell c0 = {0, 0};
    double isp = sj_isp_eval_near(d->ramjet.isp, f->M, H, &f->outside, d->cache ? &d->cache->cell : &c0);
    f->G = isp > 0 ? f->P / isp : INFINITY;
    double full = sj_ramjet_full_flow(&d->ramjet, f->rho, V);
    f->tau = full > 0 ? f->G / full : INFINITY;
}

int sj_cruise_rhs(double t, const double *y, double *dy, void *ud)
{
    (void)t;
    SjDynamics *d = ud;
    SjForces local, *f = forces_slot(d, y, &local);
    sj_cruise_forces(d, y, f);
    dy[SJ_Y_L] = d->cruise_V * SJ_R_EARTH / (SJ_R_EARTH + d->cruise_H);
    dy[SJ_Y_H] = 0;
    dy[SJ_Y_V] = 0;
    dy[SJ_Y_TH] = 0;
    dy[SJ_Y_M] = -f->G;
    dy[SJ_Y_Q] = f->heat_rate;
    return 0;
}

#include "dynamics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "atmosphere.h"
#include "earth.h"

/* the flight condition at (H, V): air, Mach, dynamic pressure, gravity, heat rate */
static void condition(double H, double V, SjForces *f)
{
    SjAtmos at;
    sj_atmosphere(H, &at);
    f->rho = at.rho_kgm3;
    f->a = at.a_mps;
    f->M = V / at.a_mps;
    f->q = 0.5 * at.rho_kgm3 * V * V;
    f->g = sj_gravity(H);
    f->heat_rate = f->q * V;
}

void sj_dyn_forces(const SjDynamics *d, const double *y, SjForces *f)
{
    double H = y[SJ_Y_H], V = y[SJ_Y_V];
    condition(H, V, f);
    sj_aero_forces(&d->aero, f->rho, V, d->lift_on, &f->X, &f->Y);
    f->outside = 0;
    f->tau = 0;
    switch (d->engine) {
    case SJ_ENG_RAMJET:
        f->tau = d->throttle;
        sj_ramjet(&d->ramjet, f->rho, V, f->M, H, d->throttle, &f->P, &f->G, &f->outside);
        break;
    case SJ_ENG_BOOSTER:
        f->P = d->booster_thrust_N;
        f->G = d->booster_flow_kgs;
        break;
    default:
        f->P = f->G = 0;
    }
}

struct SjDynCache {
    int valid;
    double y[SJ_NY];
    SjForces f;
};

SjDynCache *sj_dyn_cache_new(void) { return calloc(1, sizeof(SjDynCache)); }

void sj_dyn_cache_free(SjDynCache *c) { free(c); }

static void remember(SjDynamics *d, const double *y, const SjForces *f)
{
    SjDynCache *c = d->cache;
    if (!c) return;
    c->f = *f;
    memcpy(c->y, y, sizeof c->y);
    c->valid = 1;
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
    SjForces f;
    sj_dyn_forces(d, y, &f);
    remember(d, y, &f);
    double H = y[SJ_Y_H], V = y[SJ_Y_V], th = y[SJ_Y_TH], m = y[SJ_Y_M];
    double r = SJ_R_EARTH + H;
    double s = sin(th), c = cos(th);
    dy[SJ_Y_L] = V * c * SJ_R_EARTH / r;
    dy[SJ_Y_H] = V * s;
    dy[SJ_Y_V] = (f.P - f.X) / m - f.g * s;
    dy[SJ_Y_TH] = d->hold_theta ? 0.0 : (f.Y / m - f.g * c) / V + V * c / r;
    dy[SJ_Y_M] = -f.G;
    dy[SJ_Y_Q] = f.heat_rate;
    return 0;
}

void sj_cruise_forces(const SjDynamics *d, const double *y, SjForces *f)
{
    double H = d->cruise_H, V = d->cruise_V, m = y[SJ_Y_M];
    condition(H, V, f);
    double geff = f->g - V * V / (SJ_R_EARTH + H);
    f->Y = m * geff;                       /* lift balances weight less centripetal relief */
    f->X = d->aero.K > 0 ? f->Y / d->aero.K : INFINITY;
    f->P = f->X;                           /* thrust balances drag */
    double isp = sj_isp_eval(d->ramjet.isp, f->M, H, &f->outside);
    f->G = isp > 0 ? f->P / isp : INFINITY;
    double full = sj_ramjet_full_flow(&d->ramjet, f->rho, V);
    f->tau = full > 0 ? f->G / full : INFINITY;
}

int sj_cruise_rhs(double t, const double *y, double *dy, void *ud)
{
    (void)t;
    SjDynamics *d = ud;
    SjForces f;
    sj_cruise_forces(d, y, &f);
    remember(d, y, &f);
    dy[SJ_Y_L] = d->cruise_V * SJ_R_EARTH / (SJ_R_EARTH + d->cruise_H);
    dy[SJ_Y_H] = 0;
    dy[SJ_Y_V] = 0;
    dy[SJ_Y_TH] = 0;
    dy[SJ_Y_M] = -f.G;
    dy[SJ_Y_Q] = f.heat_rate;
    return 0;
}

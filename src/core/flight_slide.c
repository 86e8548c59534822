/* The ramjet held on its Isp table's top Mach number (the cutoff policy's
 * sliding mode). With the cutoff policy the thrust stops outside the
 * table; where the running engine pushes the Mach number past the top
 * edge and the unpowered vehicle slows back below it, neither side's
 * right-hand side is the flight: integrated as it stands it switches the
 * engine off and on at every step (Fig. 7 at rtol 1e-8: 922 164 steps).
 * Its limit as the switching gets faster is Filippov's solution: the
 * flight slides along the edge at the share of full throttle that keeps
 * dM/dt = 0. This file gives that right-hand side and the share; when to
 * slide and when to leave is the flight's (flight.c), the events that
 * watch the share are flight_events.c's. */
#include "flight_internal.h"

#include <math.h>
#include <string.h>

#include "atmosphere.h"
#include "ramjet.h"

/* A Mach number off the edge (the integration's own drift) decays with
 * this time constant: slow against the flight's steps, so not stiff. */
#define SLIDE_RELAX_S 10.0

/* d(1/a)/dH at H: the air's own slope, central difference over 1 m */
static double inv_a_slope(double H)
{
    double rho, ia, ib;
    sj_air(H + 1.0, &rho, &ib);
    sj_air(H - 1.0, &rho, &ia);
    return 0.5 * (ib - ia);
}

int sj_slide_eval(SjDynamics *d, SjRhs f, void *ud, double M_edge, double t, const double *y, double *dy,
                  SjForces *fo, double *share)
{
    /* the unpowered field, then the thrust that holds M = V / a(H) */
    SjEngineMode mode = d->engine;
    d->engine = SJ_ENG_OFF;
    int rc = f(t, y, dy, ud);
    SjForces local;
    const SjForces *c = sj_dyn_cached(d, y);
    if (!c) sj_dyn_forces(d, y, &local), c = &local;
    SjForces fv = *c;
    d->engine = mode;
    if (rc) return rc;
    double V = y[SJ_Y_V], H = y[SJ_Y_H], m = y[SJ_Y_M];
    SjIspCell cell = {0, 0};
    double isp = sj_isp_eval_near(d->ramjet.isp, M_edge, H, NULL, &cell);
    double G = isp > 0 ? d->throttle * sj_ramjet_full_flow(&d->ramjet, fv.rho, V) : 0, P = isp * G;
    double inv_a = fv.M / V;
    /* dM/dt = V' / a + V (1/a)' H' = -(M - M_edge) / SLIDE_RELAX_S */
    double V_want = (-(fv.M - M_edge) / SLIDE_RELAX_S - V * inv_a_slope(H) * dy[SJ_Y_H]) / inv_a;
    double a = P > 0 ? (V_want - dy[SJ_Y_V]) * m / P : INFINITY;
    double s = a > 0 ? (a < 1 ? a : 1) : 0;
    dy[SJ_Y_V] += s * P / m;
    dy[SJ_Y_M] -= s * G;
    if (fo) {
        *fo = fv;
        fo->P = s * P;
        fo->G = s * G;
        fo->tau = s * d->throttle;
    }
    *share = a;
    return 0;
}

/* The flight's right-hand side while it slides (ud: the Flight). */
static int slide_rhs(double t, const double *y, double *dy, void *ud)
{
    Flight *F = ud;
    int rc = sj_slide_eval(&F->dyn, F->slide_f, F->slide_ud, F->slide_M, t, y, dy, NULL, &F->slide_a);
    memcpy(F->slide_y, y, (size_t)F->mod.ny * sizeof *y);
    F->slide_have = !rc;
    return rc;
}

double sj_slide_share(Flight *F, double t, const double *y)
{
    /* at a step's end the right-hand side's last call was there */
    if (F->slide_have && memcmp(y, F->slide_y, (size_t)F->mod.ny * sizeof *y) == 0) return F->slide_a;
    double dy[SJ_ODE_MAXDIM];
    F->tr->cost.air_events++;
    return slide_rhs(t, y, dy, F) ? NAN : F->slide_a;
}

int sj_slide_begin(Flight *F, double t, const double *y)
{
    const SjIspModel *isp = F->isp;
    if (F->cruise || F->dyn.engine != SJ_ENG_RAMJET || isp->source != SJ_ISP_TABLE ||
        isp->envelope != SJ_ENV_CUTOFF || !(y[SJ_Y_V] > 0))
        return 0;
    F->slide_f = sj_models_rhs(&F->mod, sj_dyn_rhs, &F->slide_ud);
    F->slide_M = isp->tab.M[isp->tab.nM - 1];
    double dy[SJ_ODE_MAXDIM], a;
    if (sj_slide_eval(&F->dyn, F->slide_f, F->slide_ud, F->slide_M, t, y, dy, NULL, &a) || !(a > 0 && a < 1))
        return 0; /* one side's field leaves the edge: no sliding */
    F->slide = 1;
    F->slide_have = 0;
    sj_ode_set_rhs(F->ode, slide_rhs, F);
    sj_dyn_forget(&F->dyn);
    F->ev.active[E_ENV_MHI] = 0;
    F->ev.active[E_SLIDE_IN] = F->ev.active[E_SLIDE_OUT] = 1;
    return 1;
}

void sj_slide_end(Flight *F)
{
    F->slide = 0;
    F->slide_have = 0;
    F->ev.active[E_ENV_MHI] = 1;
    F->ev.active[E_SLIDE_IN] = F->ev.active[E_SLIDE_OUT] = 0;
    sj_ode_set_rhs(F->ode, F->slide_f, F->slide_ud);
    sj_dyn_forget(&F->dyn);
}

/* The event functions of a flight: the table of events (which stop the
 * flight, which only cut a step at a kink of the right-hand side, in which
 * direction, to what tolerance), their values at a state, and what the
 * roots the integrator reports without stopping record (apogees,
 * perigees, the ramjet's envelope excursions). What the flight does at a
 * stopping root is its phases' business (flight.c). */
#include "flight_internal.h"

#include <math.h>

#include "atmosphere.h"

/* Mach number and altitude at y (fixed in a cruise); at a step's end from
 * the right-hand side's last call, elsewhere (dense output) from the air */
static double mach_at(const Flight *F, const double *y, double *H)
{
    const SjDynamics *d = &F->dyn;
    *H = F->cruise ? d->cruise_H : y[SJ_Y_H];
    const SjForces *last = sj_dyn_cached(d, y);
    if (last) return last->M;
    double V = F->cruise ? d->cruise_V : y[SJ_Y_V], rho, inv_a;
    sj_air(*H, &rho, &inv_a); /* the right-hand side's own air */
    F->tr->cost.air_events++;
    return V * inv_a;
}

/* A continuous function with a simple root at each of the n increasing
 * values x[i] and none elsewhere, alternating in sign between them: the
 * distance to the nearest x[i], signed. Its slope is +-1 at every root,
 * so the root finder's secants hit it at once (a product of the two
 * distances has slopes of the gap's width, and curves: regula falsi took
 * some 20 iterations at the layer bases). */
static double kinks(const double *x, int n, double v)
{
    int i = 0;
    while (i < n && v >= x[i]) i++;
    double g = i == 0 ? x[0] - v : i == n ? v - x[n - 1] : fmin(v - x[i - 1], x[i] - v);
    return i % 2 ? -g : g;
}

/* The geometric altitudes of the atmosphere's layer bases (its
 * geopotential 11, 20, 32, 47, 51 and 71 km, 86 km where the tables take
 * over). */
static const double air_kinks[7] = {
    6356766.0 * 11000 / (6356766.0 - 11000), 6356766.0 * 20000 / (6356766.0 - 20000),
    6356766.0 * 32000 / (6356766.0 - 32000), 6356766.0 * 47000 / (6356766.0 - 47000),
    6356766.0 * 51000 / (6356766.0 - 51000), 6356766.0 * 71000 / (6356766.0 - 71000), 86000.0,
};

/* Event k at y; M, H: the Mach number and altitude there, found on
 * first need (*have_M). The envelope's events are in units of M and m,
 * so they too have slope 1 at their roots. */
static double ev_one(Flight *F, int k, double t, const double *y, double *M, double *H, int *have_M)
{
    const SjScenario *sc = F->sc;
    const SjIspTable *tb = &F->isp->tab;
    if (k >= E_ENV_MLO && k <= E_KINK_H && k != E_KINK_AIR && !*have_M) *M = mach_at(F, y, H), *have_M = 1;
    switch (k) {
    case E_GROUND: return y[SJ_Y_H];
    case E_THETA0: return y[SJ_Y_TH];
    case E_VMIN: return y[SJ_Y_V] - sc->stop.V_min;
    case E_THMAX: return y[SJ_Y_TH] - sc->stop.theta_max;
    case E_THMIN: return y[SJ_Y_TH] + sc->stop.theta_max;
    case E_FUEL: return y[SJ_Y_M] - F->m_fuel_out;
    case E_GUIDE: return y[SJ_Y_V] - sc->boost.guide_speed;
    case E_KINK_AIR: return kinks(air_kinks, 7, F->cruise ? F->dyn.cruise_H : y[SJ_Y_H]);
    case E_ENV_MLO: return *M - tb->M[0];
    case E_ENV_MHI: return *M - tb->M[tb->nM - 1];
    case E_ENV_HLO: return *H - tb->H_m[0];
    case E_ENV_HHI: return *H - tb->H_m[tb->nH - 1];
    case E_KINK_M: return tb->nM > 2 ? kinks(tb->M + 1, tb->nM - 2, *M) : 1;
    case E_KINK_H: return tb->nH > 2 ? kinks(tb->H_m + 1, tb->nH - 2, *H) : 1;
    case E_KINK_BANK: return kinks(F->mod.rot.kink, F->mod.rot.nkink, t - F->mod.rot.t0);
    case E_SLIDE_IN: return 1 - sj_slide_share(F, t, y);
    case E_SLIDE_OUT: return sj_slide_share(F, t, y);
    default: return 1;
    }
}

/* The events ks[0..nk-1] only: the Mach number (the air, off a step's
 * end) is found only when an envelope event asks for it. */
static void ev_eval_some(double t, const double *y, double *g, const int *ks, int nk, void *ud)
{
    double M = 0, H = 0;
    int have_M = 0;
    for (int j = 0; j < nk; j++) g[ks[j]] = ev_one(ud, ks[j], t, y, &M, &H, &have_M);
}

/* Every event (the envelope's when they are active, else 1). */
static void ev_eval(double t, const double *y, double *g, void *ud)
{
    Flight *F = ud;
    int ks[E_COUNT], nk = 0;
    for (int k = 0; k < E_COUNT; k++) {
        if (F->ev.active[k] || k < E_ENV_MLO || k == E_KINK_AIR) ks[nk++] = k;
        else g[k] = 1;
    }
    ev_eval_some(t, y, g, ks, nk, ud);
}

/* Is the state inside the Isp table? At the root of an edge's event
 * (edge >= 0: E_ENV_MLO + edge) the state is on that edge, so the
 * crossing's direction dir says which side it is going to; the other
 * edges are read from the state. An exit's state counts in the envelope's
 * extremes, so an exit always shows in them. */
static int inside_at(Flight *F, const double *y, int running, int edge, int dir)
{
    const SjIspTable *tb = &F->isp->tab;
    double H, M = mach_at(F, y, &H);
    int beyond[4] = {M < tb->M[0], M > tb->M[tb->nM - 1], H < tb->H_m[0], H > tb->H_m[tb->nH - 1]};
    if (edge >= 0) beyond[edge] = edge % 2 == 0 ? dir < 0 : dir > 0; /* out below a low edge, above a high one */
    int in = !(beyond[0] || beyond[1] || beyond[2] || beyond[3]);
    if (running && !in) sj_flight_track_envelope(F, M, H);
    return in;
}

/* The ramjet's envelope state changed (or may have) at t. With the cutoff
 * policy the vehicle can chatter along an edge (thrust off outside, on
 * inside); a re-exit within ENV_MERGE_S of re-entering continues the same
 * excursion, so the report counts excursions, not chatter. */
#define ENV_MERGE_S 1.0

void sj_flight_envelope_update(Flight *F, double t, const double *y, int running, int edge, int dir)
{
    int out = running && !inside_at(F, y, running, edge, dir);
    SjTrajectory *tr = F->tr;
    if (out && !F->env_out) {
        if (F->env_entered && t - F->env_enter_t < ENV_MERGE_S) {
            F->s->envelope_time -= F->env_enter_t - F->env_t;
            if (tr->nev && tr->ev[tr->nev - 1].kind == SJ_EV_ENVELOPE_ENTER) tr->nev--;
        } else {
            F->s->envelope_exits++;
            F->env_t = t;
            sj_flight_add_event(F, SJ_EV_ENVELOPE_EXIT, t, y);
        }
        F->env_entered = 0;
    } else if (!out && F->env_out) {
        F->s->envelope_time += t - F->env_t;
        F->env_enter_t = t;
        F->env_entered = running;
        if (running) sj_flight_add_event(F, SJ_EV_ENVELOPE_ENTER, t, y);
    }
    F->env_out = out;
}

static void ev_report(int k, double t, const double *y, int dir, void *ud)
{
    Flight *F = ud;
    if (k == E_THETA0) {
        SjEventKind kind = dir < 0 ? SJ_EV_APOGEE : SJ_EV_PERIGEE;
        sj_flight_add_event(F, kind, t, y);
        if (kind == SJ_EV_PERIGEE && y[SJ_Y_H] < F->s->H_min) F->s->H_min = y[SJ_Y_H];
        if (kind == SJ_EV_APOGEE && y[SJ_Y_H] > F->s->H_max) F->s->H_max = y[SJ_Y_H];
    } else if (k >= E_ENV_MLO && k <= E_ENV_HHI) {
        sj_flight_envelope_update(F, t, y, 1, k - E_ENV_MLO, dir);
    }
}

/* The event table: which events stop the flight, in which direction, to
 * what tolerance. Only impact is active from the start. */
void sj_flight_setup_events(Flight *F)
{
    SjEvents *ev = &F->ev;
    ev->n = E_COUNT;
    ev->eval = ev_eval;
    ev->eval_some = ev_eval_some;
    ev->report = ev_report;
    ev->ud = F;
    ev->direction[E_GROUND] = -1, ev->terminal[E_GROUND] = 1, ev->gtol[E_GROUND] = 1e-6;
    ev->direction[E_THETA0] = 0;
    ev->direction[E_VMIN] = -1, ev->terminal[E_VMIN] = 1, ev->gtol[E_VMIN] = 1e-6;
    ev->direction[E_THMAX] = 1, ev->terminal[E_THMAX] = 1, ev->gtol[E_THMAX] = 1e-9;
    ev->direction[E_THMIN] = -1, ev->terminal[E_THMIN] = 1, ev->gtol[E_THMIN] = 1e-9;
    ev->direction[E_FUEL] = -1, ev->terminal[E_FUEL] = 1, ev->gtol[E_FUEL] = FUEL_RESOLUTION_KG;
    ev->direction[E_GUIDE] = 1, ev->terminal[E_GUIDE] = 1, ev->gtol[E_GUIDE] = 1e-6;
    /* the table's edges: where the cutoff policy stops the thrust, terminal;
     * elsewhere kinks of the thrust (its slope jumps), cut */
    int cutoff = F->sc->engine.envelope == SJ_ENV_CUTOFF;
    for (int k = E_ENV_MLO; k <= E_ENV_HHI; k++) {
        ev->terminal[k] = cutoff;
        ev->cut[k] = !cutoff;
        ev->gtol[k] = k <= E_ENV_MHI ? 1e-9 : 1e-6;
    }
    ev->cut[E_KINK_AIR] = ev->cut[E_KINK_M] = ev->cut[E_KINK_H] = ev->cut[E_KINK_BANK] = 1;
    for (int k = E_SLIDE_IN; k <= E_SLIDE_OUT; k++) ev->direction[k] = -1, ev->terminal[k] = 1, ev->gtol[k] = 1e-9;
    ev->active[E_GROUND] = ev->active[E_KINK_AIR] = 1;
}

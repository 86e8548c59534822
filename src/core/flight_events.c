/* The event functions of a flight: the table of events (which stop the
 * flight, which only cut a step at a kink of the right-hand side, in which
 * direction, to what tolerance), their values at a state, and what the
 * roots the integrator reports without stopping record (apogees,
 * perigees, the ramjet's envelope excursions). What the flight does at a
 * stopping root is its phases' business (flight.c). */
#include "flight_internal.h"

#include "atmosphere.h"

/* Mach number and altitude at y (fixed in a cruise); at a step's end from
 * the right-hand side's last call, elsewhere (dense output) from the air */
static double mach_at(const Flight *F, const double *y, double *H)
{
    const SjDynamics *d = &F->dyn;
    *H = F->cruise ? d->cruise_H : y[SJ_Y_H];
    const SjForces *last = sj_dyn_cached(d, y);
    if (last) return last->M;
    double V = F->cruise ? d->cruise_V : y[SJ_Y_V];
    SjAtmos at;
    sj_atmosphere(*H, &at);
    F->tr->cost.air_events++;
    return V / at.a_mps;
}

/* A continuous function with a simple root at each of the n increasing
 * values x[i] and none elsewhere, alternating in sign between them:
 * +-(v - x[i-1]) (x[i] - v) in each gap. */
static double kinks(const double *x, int n, double v)
{
    int i = 0;
    while (i < n && v >= x[i]) i++;
    double g = i == 0 ? x[0] - v : i == n ? v - x[n - 1] : (v - x[i - 1]) * (x[i] - v);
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

static void ev_eval(double t, const double *y, double *g, void *ud)
{
    Flight *F = ud;
    const SjScenario *sc = F->sc;
    g[E_GROUND] = y[SJ_Y_H];
    g[E_THETA0] = y[SJ_Y_TH];
    g[E_VMIN] = y[SJ_Y_V] - sc->stop.V_min;
    g[E_THMAX] = y[SJ_Y_TH] - sc->stop.theta_max;
    g[E_THMIN] = y[SJ_Y_TH] + sc->stop.theta_max;
    g[E_FUEL] = y[SJ_Y_M] - F->m_fuel_out;
    g[E_GUIDE] = y[SJ_Y_V] - sc->boost.guide_speed;
    g[E_KINK_AIR] = kinks(air_kinks, 7, F->cruise ? F->dyn.cruise_H : y[SJ_Y_H]);
    g[E_KINK_M] = g[E_KINK_H] = 1;
    const SjRotating *R = &F->mod.rot;
    g[E_KINK_BANK] = F->ev.active[E_KINK_BANK] ? kinks(R->kink, R->nkink, t - R->t0) : 1;
    if (F->ev.active[E_ENV_MLO]) {
        const SjIspTable *tb = &F->isp->tab;
        double H, M = mach_at(F, y, &H);
        g[E_ENV_MLO] = M - tb->M[0];
        g[E_ENV_MHI] = M - tb->M[tb->nM - 1];
        g[E_ENV_HLO] = H - tb->H_m[0];
        g[E_ENV_HHI] = H - tb->H_m[tb->nH - 1];
        if (F->ev.active[E_KINK_M] && tb->nM > 2) g[E_KINK_M] = kinks(tb->M + 1, tb->nM - 2, M);
        if (F->ev.active[E_KINK_H] && tb->nH > 2) g[E_KINK_H] = kinks(tb->H_m + 1, tb->nH - 2, H);
    } else {
        g[E_ENV_MLO] = g[E_ENV_MHI] = g[E_ENV_HLO] = g[E_ENV_HHI] = 1;
    }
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
    ev->active[E_GROUND] = ev->active[E_KINK_AIR] = 1;
}

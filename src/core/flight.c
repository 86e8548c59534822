#include "flight.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero.h"
#include "atmosphere.h"
#include "booster.h"
#include "dynamics.h"
#include "earth.h"
#include "flight_internal.h"
#include "integrate.h"
#include "row_store.h"

static int no_fuel(double mass, double fuel)
{
    return !(fuel > FUEL_RESOLUTION_KG) || mass - fuel == mass;
}

typedef struct Work {
    SjIspModel isp;
    SjAeroTables aero;
} Work;

/* {==== derived quantities and rows ====} */

static void forces(Flight *F, const double *y, SjForces *f)
{
    if (!sj_dyn_cached(&F->dyn, y)) F->tr->cost.forces_rows++;
    sj_dyn_forces_at(&F->dyn, F->cruise, y, f);
}

/* the dynamics' right-hand side inner (free flight or cruise), with the
 * models' components around it */
static void use_rhs(Flight *F, SjRhs inner)
{
    void *ud;
    SjRhs f = sj_models_rhs(&F->mod, inner, &ud);
    sj_ode_set_rhs(F->ode, f, ud);
}

/* the model changed (engine, lift, cruise): cached derivatives and forces go */
static void model_changed(Flight *F)
{
    sj_ode_reset(F->ode);
    sj_dyn_forget(&F->dyn);
}

/* The ramjet's envelope extremes take in every state it runs at, in the
 * hybrid boost too. */
void sj_flight_track_envelope(Flight *F, double M, double H)
{
    SjSummary *s = F->s;
    if (M < s->envelope_M_min) s->envelope_M_min = M;
    if (M > s->envelope_M_max) s->envelope_M_max = M;
    if (H < s->envelope_H_min) s->envelope_H_min = H;
    if (H > s->envelope_H_max) s->envelope_H_max = H;
}

static void track(Flight *F, double t, const double *y, const SjForces *f)
{
    (void)t;
    SjSummary *s = F->s;
    if (F->dyn.engine == SJ_ENG_RAMJET && F->isp->source != SJ_ISP_CONST) sj_flight_track_envelope(F, f->M, y[SJ_Y_H]);
    if (!F->after_boost) return;
    if (y[SJ_Y_H] > s->H_max) s->H_max = y[SJ_Y_H];
    if (y[SJ_Y_V] > s->V_max) s->V_max = y[SJ_Y_V];
    if (y[SJ_Y_TH] > s->theta_max) s->theta_max = y[SJ_Y_TH];
    if (y[SJ_Y_TH] < s->theta_min) s->theta_min = y[SJ_Y_TH];
    if (F->phase == PH_BASIC) {
        if (y[SJ_Y_TH] > s->theta_max_basic) s->theta_max_basic = y[SJ_Y_TH];
        if (y[SJ_Y_TH] < s->theta_min_basic) s->theta_min_basic = y[SJ_Y_TH];
    }
    if (f->q > s->q_max) s->q_max = f->q;
    if (f->heat_rate > s->heat_rate_max) s->heat_rate_max = f->heat_rate;
    sj_models_track(&F->mod, F->cruise ? F->dyn.cruise_V : y[SJ_Y_V], f, s);
}

/* what the forces of a row depend on now */
static SjRowModel row_model(const Flight *F)
{
    const SjDynamics *d = &F->dyn;
    return (SjRowModel){d->engine, d->lift_on, F->cruise, d->throttle, d->cruise_H, d->cruise_V,
                        d->booster_thrust_N, d->booster_flow_kgs, F->slide ? F->slide_M : 0};
}

/* An aerodynamic table's excursion: dt (the step that ends at M, H)
 * counted when M, H lies outside the table. */
static void aero_excursion(double *time, double *M_min, double *M_max, const SjAeroTable *a, double dt, double M,
                           double H)
{
    const SjGrid *g = &a->g;
    int out = M < g->M[0] || M > g->M[g->nM - 1] || (g->nH && (H < g->H_m[0] || H > g->H_m[g->nH - 1]));
    if (out) *time += dt;
    if (M < *M_min) *M_min = M;
    if (M > *M_max) *M_max = M;
}

static void track_aero(Flight *F, double dt, double M, double H)
{
    const SjAero *a = &F->dyn.aero;
    if (!a->tables) return;
    SjSummary *s = F->s;
    if (a->cx_table) aero_excursion(&s->cx_table.outside_time, &s->cx_table.M_min, &s->cx_table.M_max, a->cx_table, dt, M, H);
    if (a->K_table) aero_excursion(&s->K_table.outside_time, &s->K_table.M_min, &s->K_table.M_max, a->K_table, dt, M, H);
}

/* A row at (t, y) (the start, a switch, the end): the summary's extremes
 * take it in, and with rows the knot it is made from is kept. */
static void push_row(Flight *F, double t, const double *y)
{
    SjForces f;
    forces(F, y, &f);
    track(F, t, y, &f);
    track_aero(F, 0, f.M, y[SJ_Y_H]);
    if (!F->rows) return;
    SjRowModel m = row_model(F);
    if (sj_rows_knot(F->st, SJ_KNOT_ROW, t, y, NULL, &m)) F->error = SJ_ENOMEM;
}

void sj_flight_add_event(Flight *F, SjEventKind kind, double t, const double *y)
{
    SjAtmos at;
    sj_atmosphere(y[SJ_Y_H], &at);
    F->tr->cost.air_events++;
    SjEvent e = {.kind = kind, .t = t, .L = y[SJ_Y_L], .H = y[SJ_Y_H], .V = y[SJ_Y_V],
                 .theta = y[SJ_Y_TH], .m = y[SJ_Y_M], .M = y[SJ_Y_V] / at.a_mps};
    if (sj_traj_push_event(F->tr, &e)) F->error = SJ_ENOMEM;
}

/* Step hook: the step kept for rows (and the count of the rows'
 * instants in it, multiples of output.dt), the summary's extremes on the
 * step and at its end, cruise throttle book-keeping. */
static int on_step(void *ud, double t0, const double *y0, const double *f0, double t1,
                   const double *y1, const double *f1)
{
    Flight *F = ud;
    if (F->rows) {
        F->st->out_rows += sj_rows_passed(F->st, t0, t1, &F->out_k);
        SjRowModel m = row_model(F);
        if (sj_rows_step(F->st, t0, y0, f0, t1, y1, f1, &m)) F->error = SJ_ENOMEM;
    }
    SjForces f;
    forces(F, y1, &f);
    sj_flight_track_step(F, t0, y0, f0, t1, y1, f1, &f);
    track(F, t1, y1, &f);
    track_aero(F, t1 - t0, f.M, F->cruise ? F->dyn.cruise_H : y1[SJ_Y_H]);
    if (F->cruise) {
        if (f.tau > F->s->tau_max) F->s->tau_max = f.tau;
        if (f.tau > 1) F->s->thrust_short_time += t1 - t0;
    }
    if (F->error) return F->error;
    return F->cancel && *F->cancel ? SJ_EINTR : 0;
}

/* {==== engine switches ====} */

/* The engine runs in mode from t: the events that watch it follow. */
static void set_engine(Flight *F, SjEngineMode mode, double t, const double *y)
{
    int was = F->dyn.engine == SJ_ENG_RAMJET;
    F->dyn.engine = mode;
    int is = mode == SJ_ENG_RAMJET;
    F->ev.active[E_FUEL] = is;
    int env = is && F->isp->source != SJ_ISP_CONST;
    for (int k = E_ENV_MLO; k <= E_ENV_HHI; k++) F->ev.active[k] = env;
    F->ev.active[E_KINK_M] = F->ev.active[E_KINK_H] =
        env && F->isp->source == SJ_ISP_TABLE && F->isp->interp == SJ_INTERP_LINEAR;
    if (was != is && F->isp->source != SJ_ISP_CONST) sj_flight_envelope_update(F, t, y, is, -1, 0);
    model_changed(F);
}

/* {==== segments ====} */

static void end_flight(Flight *F, SjEndReason why, double t, const double *y);

static void start_descent(Flight *F, double t, const double *y)
{
    F->phase = PH_DESCENT;
    F->s->t_descent = t;
    F->s->L_descent = y[SJ_Y_L];
    F->s->fuel_used = F->m_basic - y[SJ_Y_M];
    sj_flight_add_event(F, SJ_EV_DESCENT, t, y);
}

/* burn F->bi starts, at its throttle */
static void skip_engine_on(Flight *F, double t, const double *y)
{
    F->engine_on = 1;
    F->s->burns++;
    F->dyn.throttle = sj_burn_throttle(&F->sc->schedule.burn[F->bi]);
    set_engine(F, SJ_ENG_RAMJET, t, y);
    sj_flight_add_event(F, SJ_EV_ENGINE_ON, t, y);
}

static void skip_engine_off(Flight *F, double t, const double *y)
{
    F->engine_on = 0;
    set_engine(F, SJ_ENG_OFF, t, y);
    sj_flight_add_event(F, SJ_EV_ENGINE_OFF, t, y);
    push_row(F, t, y);
}

/* The after-boost extremes of the summary start from the basic
 * segment's first state. */
static void start_extremes(SjSummary *s, const double *y)
{
    s->H_min = INFINITY;
    s->H_max = y[SJ_Y_H];
    s->V_max = y[SJ_Y_V];
    s->theta_min = s->theta_max = y[SJ_Y_TH];
    s->theta_min_basic = s->theta_max_basic = y[SJ_Y_TH];
}

/* A cruise at the basic segment's start (H, V): level flight, thrust =
 * drag, where the Isp table gives thrust at all. */
static void start_cruise(Flight *F, double t, double *y)
{
    SjSummary *s = F->s;
    F->cruise = 1;
    F->dyn.cruise_H = y[SJ_Y_H];
    F->dyn.cruise_V = y[SJ_Y_V];
    y[SJ_Y_TH] = 0;
    use_rhs(F, sj_cruise_rhs);
    F->engine_on = 1;
    s->burns = 1;
    set_engine(F, SJ_ENG_RAMJET, t, y);
    sj_flight_add_event(F, SJ_EV_ENGINE_ON, t, y);
    SjForces f;
    sj_cruise_forces(&F->dyn, y, &f);
    s->tau_max = f.tau;
    if (f.tau > 1) sj_flight_add_event(F, SJ_EV_THRUST_SHORT, t, y);
    if (!isfinite(f.G)) {
        /* no Isp here (cutoff outside the table): no cruise at all */
        F->cruise = 0;
        use_rhs(F, sj_dyn_rhs);
        F->engine_on = 0;
        s->burns = 0;
        set_engine(F, SJ_ENG_OFF, t, y);
        sj_flight_add_event(F, SJ_EV_ENGINE_OFF, t, y);
        start_descent(F, t, y);
    }
}

/* Skip flight: the engine state from the schedule at the segment's start. */
static void start_skip(Flight *F, double t, const double *y)
{
    const SjSchedule *sch = &F->sc->schedule;
    F->bi = 0;
    F->engine_on = 0;
    while (F->bi < sch->n && sch->burn[F->bi].off_s <= 0) F->bi++;
    if (F->bi >= sch->n) {
        start_descent(F, t, y);
        return;
    }
    if (sch->burn[F->bi].on_s <= 0) skip_engine_on(F, t, y);
}

static void start_basic(Flight *F, double t, double *y)
{
    const SjScenario *sc = F->sc;
    SjSummary *s = F->s;
    F->after_boost = 1;
    F->phase = PH_BASIC;
    s->t_basic = t;
    s->L_basic = y[SJ_Y_L];
    start_extremes(s, y);
    F->Q_basic = y[SJ_Y_Q];
    sj_models_basic(&F->mod, y);
    sj_models_basic_start(&F->mod, t);
    F->ev.active[E_KINK_BANK] = F->mod.rot.iu >= 0 && F->mod.rot.nkink > 0;
    F->m_basic = y[SJ_Y_M];
    F->m_fuel_out = y[SJ_Y_M] - sc->vehicle.fuel;
    F->dyn.lift_on = 1;
    F->dyn.hold_theta = 0;
    F->ev.active[E_THETA0] = 1;
    F->ev.active[E_VMIN] = 1;
    F->ev.active[E_THMAX] = F->ev.active[E_THMIN] = 1;
    F->ev.active[E_GUIDE] = 0;
    model_changed(F);
    if (fabs(y[SJ_Y_TH]) > sc->stop.theta_max)
        end_flight(F, SJ_END_THETA_MAX, t, y);
    else if (y[SJ_Y_V] < sc->stop.V_min)
        end_flight(F, SJ_END_V_MIN, t, y);
    else if (sc->mode == SJ_MODE_GLIDE || no_fuel(y[SJ_Y_M], sc->vehicle.fuel))
        start_descent(F, t, y);
    else if (sc->mode == SJ_MODE_CRUISE)
        start_cruise(F, t, y);
    else
        start_skip(F, t, y);
}

/* The next instant the flight must land on exactly. */
static double next_time_event(const Flight *F)
{
    const SjScenario *sc = F->sc;
    double te = F->t_limit;
    double tn = INFINITY;
    switch (F->phase) {
    case PH_BOOST: tn = F->t_burnout; break;
    case PH_COAST: tn = F->t_burnout + sc->boost.delay; break;
    case PH_BASIC:
        if (!F->cruise && F->bi < sc->schedule.n) {
            const SjBurn *b = &sc->schedule.burn[F->bi];
            tn = F->s->t_basic + (F->engine_on ? b->off_s : b->on_s);
        }
        break;
    default: break;
    }
    return tn < te ? tn : te;
}

static void end_flight(Flight *F, SjEndReason why, double t, const double *y)
{
    SjSummary *s = F->s;
    if (F->slide) sj_slide_end(F);
    s->end_segment = F->phase == PH_BASIC ? SJ_SEG_BASIC : F->phase == PH_DESCENT ? SJ_SEG_DESCENT : SJ_SEG_BOOST;
    if (F->phase == PH_BASIC) start_descent(F, t, y);
    if (!F->after_boost) {
        /* ended in the boost: the segments after it are this one point */
        F->after_boost = 1;
        s->t_basic = s->t_descent = t;
        s->L_basic = s->L_descent = y[SJ_Y_L];
        start_extremes(s, y);
        s->H_min = y[SJ_Y_H];
        F->Q_basic = y[SJ_Y_Q];
        sj_models_basic(&F->mod, y);
    }
    if (F->env_out) sj_flight_envelope_update(F, t, y, 0, -1, 0);
    s->end_reason = why;
    sj_flight_add_event(F, why == SJ_END_GROUND ? SJ_EV_IMPACT : SJ_EV_STOP, t, y);
    push_row(F, t, y);
    F->phase = PH_DONE;
}

/* the boost is over: record its end state and start the basic segment */
static void end_boost(Flight *F, double t, double *y)
{
    SjSummary *s = F->s;
    s->has_boost = 1;
    s->boost_end.t = t;
    s->boost_end.L = y[SJ_Y_L];
    s->boost_end.H = y[SJ_Y_H];
    s->boost_end.V = y[SJ_Y_V];
    s->boost_end.theta = y[SJ_Y_TH];
    s->boost_end.m = y[SJ_Y_M];
    sj_flight_add_event(F, SJ_EV_BOOST_END, t, y);
    start_basic(F, t, y);
    push_row(F, t, y);
}

static void time_event(Flight *F, double t, double *y)
{
    const SjScenario *sc = F->sc;
    if (F->slide) sj_slide_end(F);
    switch (F->phase) {
    case PH_BOOST:
        y[SJ_Y_M] -= sc->boost.dry_mass;
        sj_flight_add_event(F, SJ_EV_BOOSTER_OUT, t, y);
        if (sc->boost.kind == SJ_BOOST_HYBRID) {
            F->phase = PH_COAST;
            set_engine(F, SJ_ENG_OFF, t, y);
            push_row(F, t, y);
            return;
        }
        set_engine(F, SJ_ENG_OFF, t, y);
        end_boost(F, t, y);
        return;
    case PH_COAST:
        F->phase = PH_HYBRID;
        if (no_fuel(y[SJ_Y_M], sc->boost.ramjet_fuel)) {
            /* nothing to burn: the boost ends as the intake opens */
            sj_flight_add_event(F, SJ_EV_INTAKE_OPEN, t, y);
            sj_flight_add_event(F, SJ_EV_FUEL_OUT, t, y);
            end_boost(F, t, y);
            return;
        }
        F->m_fuel_out = y[SJ_Y_M] - sc->boost.ramjet_fuel;
        set_engine(F, SJ_ENG_RAMJET, t, y);
        F->dyn.throttle = 1;
        sj_flight_add_event(F, SJ_EV_INTAKE_OPEN, t, y);
        push_row(F, t, y);
        return;
    case PH_BASIC:
        if (F->engine_on) {
            skip_engine_off(F, t, y);
            F->bi++;
            if (F->bi >= sc->schedule.n) start_descent(F, t, y);
        } else {
            skip_engine_on(F, t, y);
            push_row(F, t, y);
        }
        return;
    default: return;
    }
}

static void state_event(Flight *F, int k, int dir, double t, double *y)
{
    if (F->slide) sj_slide_end(F); /* whatever happens next starts off the edge's slide */
    switch (k) {
    case E_GROUND: end_flight(F, SJ_END_GROUND, t, y); return;
    case E_VMIN: end_flight(F, SJ_END_V_MIN, t, y); return;
    case E_THMAX:
    case E_THMIN: end_flight(F, SJ_END_THETA_MAX, t, y); return;
    case E_GUIDE:
        F->dyn.hold_theta = 0;
        F->ev.active[E_GUIDE] = 0;
        sj_flight_add_event(F, SJ_EV_GUIDE_CLEAR, t, y);
        model_changed(F);
        return;
    case E_FUEL:
        y[SJ_Y_M] = F->m_fuel_out; /* within gtol; removes the last rounding */
        sj_flight_add_event(F, SJ_EV_FUEL_OUT, t, y);
        if (F->phase == PH_HYBRID) {
            set_engine(F, SJ_ENG_OFF, t, y);
            end_boost(F, t, y);
            return;
        }
        if (F->cruise) {
            /* the cruise ends: engine off, free flight from level at (H, V) */
            y[SJ_Y_H] = F->dyn.cruise_H;
            y[SJ_Y_V] = F->dyn.cruise_V;
            y[SJ_Y_TH] = 0;
            F->engine_on = 0;
            set_engine(F, SJ_ENG_OFF, t, y);
            sj_flight_add_event(F, SJ_EV_ENGINE_OFF, t, y);
            push_row(F, t, y);
            F->cruise = 0;
            use_rhs(F, sj_dyn_rhs);
            model_changed(F);
            start_descent(F, t, y);
            return;
        }
        skip_engine_off(F, t, y);
        F->bi = F->sc->schedule.n;
        start_descent(F, t, y);
        return;
    case E_SLIDE_IN:
    case E_SLIDE_OUT:
        /* off the top Mach edge: inwards the engine runs as before (M
         * falls), outwards it is off outside the table (M rises) */
        F->tr->cost.steps_envelope++;
        if (k == E_SLIDE_OUT) sj_flight_envelope_update(F, t, y, 1, E_ENV_MHI - E_ENV_MLO, 1);
        push_row(F, t, y);
        return;
    default:
        /* an envelope edge with the cutoff policy: thrust switches, or at
         * the top Mach edge the flight slides along it */
        F->tr->cost.steps_envelope++;
        if (k == E_ENV_MHI && dir > 0 && sj_slide_begin(F, t, y)) {
            push_row(F, t, y);
            return;
        }
        sj_flight_envelope_update(F, t, y, 1, k - E_ENV_MLO, dir);
        if (k == E_ENV_MHI && dir < 0 && sj_slide_begin(F, t, y)) {
            push_row(F, t, y);
            return;
        }
        model_changed(F);
        push_row(F, t, y);
        return;
    }
}

/* {==== driver ====} */
size_t sj_flight_work_size(void) { return sizeof(Work); }

static const SjStepType *step_type(SjMethod m)
{
    switch (m) {
    case SJ_METHOD_RK2: return &sj_step_rk2;
    case SJ_METHOD_RK4: return &sj_step_rk4;
    case SJ_METHOD_DOP853: return &sj_step_dop853;
    default: return &sj_step_dopri5;
    }
}

/* Prepares F to fly sc into tr: the Isp model in tr's work space, the
 * dynamics, the integrator and the events. On failure, what was made is
 * released by flight_close. */
static int flight_open(Flight *F, const SjScenario *sc, atomic_int *cancel, SjTrajectory *tr, SjErr *err)
{
    memset(F, 0, sizeof *F);
    F->sc = sc;
    F->tr = tr;
    F->s = &tr->sum;
    F->cancel = cancel;
    if (!tr->work && !(tr->work = malloc(sizeof(Work)))) return sj_err(err, SJ_ENOMEM, "out of memory");
    Work *w = tr->work;
    int rc = sj_flight_dynamics(sc, &w->isp, &w->aero, &F->dyn, err);
    if (rc) return rc;
    F->isp = &w->isp;
    F->dyn.throttle = 1;
    F->s->envelope_M_min = F->s->envelope_H_min = INFINITY;
    F->s->envelope_M_max = F->s->envelope_H_max = -INFINITY;
    F->s->cx_table.M_min = F->s->K_table.M_min = INFINITY;
    F->s->cx_table.M_max = F->s->K_table.M_max = -INFINITY;
    sj_flight_setup_events(F);
    sj_models_init(&F->mod, sc, &F->dyn);
    if (sj_traj_set_columns(tr, F->mod.cols) || !(F->st = sj_rows_begin(tr, sc, F->mod.ny)))
        return sj_err(err, SJ_ENOMEM, "out of memory");
    /* tolerances: component i is controlled to atol*scale[i] + rtol*|y_i| */
    double scale[SJ_ODE_MAXDIM] = {1e4, 1e3, 1e2, 1.0, 1e2, 1e8};
    sj_models_scale(&F->mod, scale);
    /* PI step control with Hairer's weight for dopri5: on these flights it
     * halves the range error for 3 % more right-hand side calls */
    SjOdeSpec spec = {
        .type = step_type(sc->integrator.method), .n = F->mod.ny, .h = sc->integrator.dt,
        .h_max = sc->integrator.dt_max, .rtol = sc->integrator.rtol, .atol = sc->integrator.atol, .pi_beta = 0.04,
        .scale = scale, .max_steps = sc->integrator.max_steps, .events = &F->ev,
        .hook = on_step, .hook_ud = F, .cancel = cancel,
    };
    F->dyn.cache = sj_dyn_cache_new();
    void *ud;
    SjRhs rhs = sj_models_rhs(&F->mod, sj_dyn_rhs, &ud);
    F->ode = sj_ode_new(&spec, rhs, ud);
    if (!F->dyn.cache || !F->ode) return sj_err(err, SJ_ENOMEM, "out of memory");
    return SJ_OK;
}

static void flight_close(Flight *F)
{
    sj_ode_free(F->ode);
    sj_dyn_cache_free(F->dyn.cache);
}

/* The state at the start: on the launcher for a boost, else the
 * scenario's start state (and the basic segment begins). */
static void flight_start(Flight *F, double *t, double *y)
{
    const SjScenario *sc = F->sc;
    *t = sc->start.t;
    y[SJ_Y_L] = sc->start.L;
    y[SJ_Y_M] = sc->vehicle.mass;
    y[SJ_Y_Q] = 0;
    sj_models_start(&F->mod, y);
    if (sc->boost.kind != SJ_BOOST_NONE) {
        y[SJ_Y_H] = 0;
        y[SJ_Y_V] = 0;
        y[SJ_Y_TH] = sc->boost.theta0;
        SjBooster b;
        sj_booster_init(&b, sc->vehicle.mass, sc->boost.thrust_ratio, sc->boost.isp, sc->boost.fuel);
        F->dyn.booster_thrust_N = b.thrust_N;
        F->dyn.booster_flow_kgs = b.flow_kgs;
        F->t_burnout = *t + b.burn_s;
        F->dyn.lift_on = sc->boost.lift;
        F->dyn.hold_theta = 1;
        F->ev.active[E_GUIDE] = 1;
        F->phase = PH_BOOST;
        F->dyn.engine = SJ_ENG_BOOSTER;
    } else {
        y[SJ_Y_H] = sc->start.H;
        y[SJ_Y_V] = sc->start.V;
        y[SJ_Y_TH] = sc->start.theta;
    }
    F->t_limit = *t + sc->stop.t_max;
    F->rows = sc->output.dt > 0;
    F->out_dt = sc->output.dt;
    F->out_t0 = *t;
    F->out_k = 1;
    sj_flight_add_event(F, SJ_EV_LAUNCH, *t, y);
    if (sc->boost.kind == SJ_BOOST_NONE) start_basic(F, *t, y);
    push_row(F, *t, y);
}

/* Integrates from one time or state event to the next and acts on each,
 * until the flight ends. Returns SJ_OK or the error that ended it. */
static int fly(Flight *F, double *t, double *y, SjErr *err)
{
    int result = SJ_OK;
    while (F->phase != PH_DONE) {
        double t_stop = next_time_event(F);
        int k = -1, dir = 0;
        int rc = sj_ode_evolve(F->ode, t, y, t_stop, &k, &dir);
        if (F->error) {
            result = sj_err(err, F->error, "out of memory recording the trajectory");
            end_flight(F, SJ_END_ERROR, *t, y);
        } else if (rc == SJ_ODE_EVENT) {
            state_event(F, k, dir, *t, y);
        } else if (rc == SJ_ODE_REACHED) {
            if (*t >= F->t_limit) end_flight(F, SJ_END_T_MAX, *t, y);
            else time_event(F, *t, y);
        } else if (rc == SJ_EMAXSTEPS) {
            end_flight(F, SJ_END_MAX_STEPS, *t, y);
        } else if (rc == SJ_EINTR) {
            end_flight(F, SJ_END_INTERRUPTED, *t, y);
            result = sj_err(err, SJ_EINTR, "interrupted at t = %g s", *t);
        } else {
            end_flight(F, SJ_END_ERROR, *t, y);
            result = sj_err(err, rc == SJ_EUSER ? SJ_ENONFINITE : rc,
                            "%s at t = %.6g s (H = %g m, V = %g m/s, theta = %g deg, m = %g kg)",
                            rc == SJ_ESTEP ? "step size underflow" : "non-finite state",
                            *t, y[SJ_Y_H], y[SJ_Y_V], y[SJ_Y_TH] / SJ_DEG, y[SJ_Y_M]);
        }
    }
    return result;
}

/* Engine-on time of the basic segment from its engine on/off events. */
static double burn_time(const SjTrajectory *tr, const SjSummary *s)
{
    double on_t = NAN, bt = 0;
    for (size_t i = 0; i < tr->nev; i++) {
        const SjEvent *e = &tr->ev[i];
        if (e->t < s->t_basic) continue;
        if (e->kind == SJ_EV_ENGINE_ON) on_t = e->t;
        if (e->kind == SJ_EV_ENGINE_OFF && isfinite(on_t)) bt += e->t - on_t, on_t = NAN;
    }
    if (isfinite(on_t)) bt += s->t_descent - on_t;
    return bt;
}

/* The summary's totals from the end state (t, y). */
static void finish_summary(Flight *F, double t, const double *y)
{
    SjSummary *s = F->s;
    s->t_end = t;
    s->L_end = y[SJ_Y_L];
    s->H_end = y[SJ_Y_H];
    s->V_end = y[SJ_Y_V];
    s->m_end = y[SJ_Y_M];
    s->range = s->L_end - s->L_basic;
    s->range_basic = s->L_descent - s->L_basic;
    s->range_descent = s->L_end - s->L_descent;
    s->duration = s->t_end - s->t_basic;
    s->mean_speed = s->duration > 0 ? s->range / s->duration : 0;
    s->Q = y[SJ_Y_Q] - F->Q_basic;
    if (!isfinite(s->H_min)) s->H_min = s->H_end;
    if (!isfinite(s->envelope_M_min)) s->envelope_M_min = s->envelope_M_max = NAN;
    if (!isfinite(s->envelope_H_min)) s->envelope_H_min = s->envelope_H_max = NAN;
    if (!isfinite(s->cx_table.M_min)) s->cx_table.M_min = s->cx_table.M_max = NAN;
    if (!isfinite(s->K_table.M_min)) s->K_table.M_min = s->K_table.M_max = NAN;
    s->burn_time = burn_time(F->tr, s);
    sj_models_finish(&F->mod, y, s);
    F->tr->cost.ode = sj_ode_stats(F->ode);
    s->steps = F->tr->cost.ode.steps;
    s->rhs_evals = F->tr->cost.ode.rhs;
}

/* Rows at output.dt over the whole of stop.t_max: at most output.max_rows
 * (the rows at engine switches and at the end come on top). */
static int check_rows(const SjScenario *sc, SjErr *err)
{
    if (!(sc->output.dt > 0)) return SJ_OK;
    double rows = floor(sc->stop.t_max / sc->output.dt) + 1;
    if (rows <= (double)sc->output.max_rows) return SJ_OK;
    SjFlightModels mod;
    sj_models_init(&mod, sc, NULL);
    double mb = (double)sc->output.max_rows * __builtin_popcount(mod.cols) * sizeof(double) / (1 << 20);
    return sj_err(err, SJ_EINVAL,
                  "output.dt: %g s gives up to %.3g rows over stop.t_max = %g s, more than "
                  "output.max_rows = %ld (%.0f MB); raise output.dt or output.max_rows, or lower stop.t_max",
                  sc->output.dt, rows, sc->stop.t_max, sc->output.max_rows, mb);
}

int sj_simulate(const SjScenario *sc, atomic_int *cancel, SjTrajectory *tr, SjErr *err)
{
    int rc = sj_scenario_check(sc, err);
    if (!rc) rc = check_rows(sc, err);
    if (rc) return rc;
    if (sc->mode == SJ_MODE_CRUISE && !(sc->vehicle.K > 0))
        return sj_err(err, SJ_EINVAL, "vehicle.K: must be > 0 for a cruise (got %g)", sc->vehicle.K);
    sj_traj_clear(tr);
    Flight F;
    rc = flight_open(&F, sc, cancel, tr, err);
    if (rc == SJ_OK) {
        double t, y[SJ_ODE_MAXDIM];
        flight_start(&F, &t, y);
        rc = fly(&F, &t, y, err);
        finish_summary(&F, t, y);
    }
    flight_close(&F);
    return rc;
}

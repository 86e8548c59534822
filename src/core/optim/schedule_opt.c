#include "schedule_opt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "earth.h"
#include "flight_models.h"

/* {==== options ====} */

void sj_sched_options_init(SjSchedOptions *o)
{
    memset(o, 0, sizeof *o);
    o->param = SJ_PARAM_PAPER;
    o->from_scenario = 1;
    o->objective = SJ_SOBJ_RANGE;
    sj_opt_options_init(&o->opt);
}

/* Flies sc as it is (no rows) into tr; returns the simulate status. */
static int fly_plain(const SjScenario *sc, SjTrajectory *tr, SjErr *err)
{
    SjScenario *copy = malloc(sizeof *copy);
    if (!copy) return sj_err(err, SJ_ENOMEM, "scenario: out of memory");
    *copy = *sc;
    copy->output.dt = 0;
    int rc = sj_simulate(copy, NULL, tr, err);
    free(copy);
    return rc;
}

/* Burns, horizon and t_d: from the options, else from a flight of the
 * scenario's own schedule (tr, flown by the caller; NULL if none):
 *   T_on    total engine-on time the fuel allows, fuel / (mean fuel flow
 *           of that flight), or at the start conditions' flow without one;
 *   t_d     3 T_on / n (at least 10 s): room for burns three times the
 *           average length;
 *   horizon max(1.5 x the time the fuel ran out, 4 T_on, 1000 s). */
static int derive_param(const SjScenario *sc, const SjSchedOptions *o, const SjTrajectory *tr,
                        SjParam *p, SjErr *err)
{
    int n = o->burns;
    if (n == 0) n = sc->schedule.n > 0 ? sc->schedule.n : 15;
    if (n < 1 || n > SJ_MAX_BURNS)
        return sj_err(err, SJ_EINVAL, "opts.burns: must be in 1..%d (got %d)", SJ_MAX_BURNS,
                      o->burns);
    double T_on = 0, t_fuel = 0;
    if (tr && tr->sum.burn_time > 0 && tr->sum.fuel_used > 0) {
        T_on = sc->vehicle.fuel * tr->sum.burn_time / tr->sum.fuel_used;
        t_fuel = tr->sum.t_descent - tr->sum.t_basic;
    } else {
        /* fuel flow at the start conditions: rho V A_c / (alpha L0), with
         * the standard atmosphere's density roughly as exp(-H / 7 km) */
        double S = SJ_PI * sc->vehicle.diameter * sc->vehicle.diameter / 4;
        double A = sc->engine.capture > 0 ? sc->engine.capture : S;
        double rho = 1.225 * exp(-sc->start.H / 7000.0);
        double G = rho * fmax(sc->start.V, 100) * A / (sc->engine.alpha * sc->engine.L0);
        T_on = G > 0 ? sc->vehicle.fuel / G : 1000;
    }
    if (!(T_on > 0) || !isfinite(T_on)) T_on = 1000;
    double burn_max = o->burn_max_s > 0 ? o->burn_max_s : fmax(3 * T_on / n, 10);
    double horizon = o->horizon_s > 0 ? o->horizon_s : fmax(fmax(1.5 * t_fuel, 4 * T_on), 1000);
    /* a throttled burn spends its fuel more slowly: it may fill its slot */
    if (o->param == SJ_PARAM_DIRECT_THROTTLE && !(o->burn_max_s > 0)) burn_max = fmax(burn_max, 2 * horizon / n);
    if (o->burn_max_s < 0 || !isfinite(o->burn_max_s))
        return sj_err(err, SJ_EINVAL, "opts.burn_max: must be > 0 s, 0 meaning derived (got %g)",
                      o->burn_max_s);
    if (o->horizon_s < 0 || !isfinite(o->horizon_s))
        return sj_err(err, SJ_EINVAL, "opts.horizon: must be > 0 s, 0 meaning derived (got %g)",
                      o->horizon_s);
    SjParamSpec spec = {.kind = o->param, .burns = n, .horizon_s = horizon,
                        .burn_max_s = burn_max, .burn_min_s = o->burn_min_s, .t0_s = 0,
                        .throttle_min = o->throttle_min};
    int rc = sj_param_init(p, &spec, "opts", err);
    if (rc < 0) return rc;
    if (o->lower || o->upper) {
        if (!o->lower || !o->upper)
            return sj_err(err, SJ_EINVAL, "opts.bounds: give both lower and upper bounds");
        memcpy(p->lower, o->lower, (size_t)p->dim * sizeof *p->lower);
        memcpy(p->upper, o->upper, (size_t)p->dim * sizeof *p->upper);
    }
    return sj_param_check_bounds(p, err);
}

static int check_scenario(const SjScenario *sc, SjErr *err)
{
    int rc = sj_scenario_check(sc, err);
    if (rc < 0) return rc;
    if (sc->mode != SJ_MODE_SKIP)
        return sj_err(err, SJ_EINVAL,
                      "scenario.mode: the schedule optimiser needs mode 'skip' (got '%s')",
                      sj_mode_name(sc->mode));
    return SJ_OK;
}

int sj_sched_param(const SjScenario *sc, const SjSchedOptions *o, SjParam *p, SjErr *err)
{
    int rc = check_scenario(sc, err);
    if (rc < 0) return rc;
    SjTrajectory tr;
    sj_traj_init(&tr);
    int flown = 0;
    if (sc->schedule.n > 0 && (o->horizon_s == 0 || o->burn_max_s == 0)) {
        flown = fly_plain(sc, &tr, NULL) == SJ_OK;
    }
    rc = derive_param(sc, o, flown ? &tr : NULL, p, err);
    sj_traj_free(&tr);
    return rc;
}

/* {==== the evaluation ====} */

typedef struct Work {
    SjScenario sc;
    SjTrajectory tr;
} Work;

typedef struct Ctx {
    const SjSchedOptions *o;
    const SjScenario *sc;
    SjParam param;
    int nwork;
    Work *work;
    int ncon;         /* all constraints */
    int fuel_con;     /* index of the range constraint of the fuel objective, or -1 */
    int user_con0;    /* first user constraint */
    double unit;
    atomic_int *cancel;
    double obj_scale[SJ_OPT_MAX_OBJECTIVES]; /* multi-objective: each quantity in the start flight */
} Ctx;

static int eval_flight(void *ud, int thread, const double *x, double *phi, double *c)
{
    Ctx *k = ud;
    if (thread < 0 || thread >= k->nwork) return SJ_EINVAL;
    Work *w = &k->work[thread];
    int n = sj_param_to_schedule(&k->param, x, &w->sc.schedule, NULL);
    if (n < 0) return n;
    int rc = sj_simulate(&w->sc, k->cancel, &w->tr, NULL);
    if (rc == SJ_EINTR || rc == SJ_ENOMEM) return rc;
    const SjSummary *s = &w->tr.sum;
    int landed = rc == SJ_OK && s->end_reason == SJ_END_GROUND;
    const SjSchedOptions *o = k->o;
    for (int j = 0; j < o->ncon; j++) {
        const SjSchedConstraint *q = &o->con[j];
        double v = sj_summary_value(s, q->qty);
        c[j] = q->kind == SJ_SCON_MIN ? q->bound - v : v - q->bound;
    }
    if (k->fuel_con >= 0) c[k->fuel_con] = o->required_range_m - s->range;
    for (int j = 0; j < o->user_ncon; j++) c[k->user_con0 + j] = 0;
    if (o->objective == SJ_SOBJ_USER && !landed) return 1;
    if (o->user && landed) {
        rc = o->user(o->user_ud, thread, &w->sc.schedule, &w->tr,
                     o->objective == SJ_SOBJ_USER ? phi : NULL, c + k->user_con0);
        if (rc != 0) return rc;
    }
    if (o->nobj > 1) {
        for (int q = 0; q < o->nobj; q++)
            phi[q] = sj_sched_obj_phi(&o->objs[q],
                                      sj_summary_value(s, o->objs[q].qty),
                                      k->obj_scale[q]) + (landed ? 0 : 10);
        return 0;
    }
    if (o->objective == SJ_SOBJ_RANGE) *phi = k->unit / fmax(s->range, 1000);
    else if (o->objective == SJ_SOBJ_FUEL) {
        /* the fuel the schedule asks for: what it burnt, plus its burn time
         * left unserved (after the fuel ran out) at the mean flow, so the
         * schedules that run dry are not all equal */
        double unserved = fmax(0, sj_schedule_on_time(&w->sc.schedule) - s->burn_time);
        double flow = s->burn_time > 0 ? s->fuel_used / s->burn_time : 0;
        *phi = (s->fuel_used + flow * unserved) / k->sc->vehicle.fuel;
    }
    if (!landed) *phi += 10;
    return 0;
}

/* {==== the run ====} */

/* A quantity of a model the scenario does not fly (the nose's heat flux
 * without a nose radius) has no value to bound or optimise. */
static int check_model(const SjScenario *sc, int qty, const char *what, int j, SjErr *err)
{
    unsigned need = sj_summary_model(qty);
    if ((sj_models_of(sc) & need) == need) return SJ_OK;
    return sj_err(err, SJ_EINVAL, "opts.%s[%d]: %s needs %s in the scenario", what, j + 1, sj_summary_name(qty),
                  sj_summary_needs(qty));
}

static int build_constraints(Ctx *k, SjSchedResult *res, SjConstraint *con, SjErr *err)
{
    const SjSchedOptions *o = k->o;
    int n = 0;
    if (o->ncon < 0 || (o->ncon > 0 && !o->con))
        return sj_err(err, SJ_EINVAL, "opts.constraints: bad count %d", o->ncon);
    if (o->user_ncon < 0 || (o->user_ncon > 0 && !o->user_con))
        return sj_err(err, SJ_EINVAL, "opts.constraints: bad user count %d", o->user_ncon);
    int total = o->ncon + (o->objective == SJ_SOBJ_FUEL) + o->user_ncon;
    if (total > SJ_MAX_CONSTRAINTS)
        return sj_err(err, SJ_EINVAL, "opts.constraints: at most %d (got %d)", SJ_MAX_CONSTRAINTS,
                      total);
    for (int j = 0; j < o->ncon; j++) {
        const SjSchedConstraint *q = &o->con[j];
        if (!sj_summary_is_quantity(q->qty))
            return sj_err(err, SJ_EINVAL, "opts.constraints[%d]: %s is not a quantity a constraint can bound",
                          j + 1, sj_summary_name(q->qty));
        int rc = check_model(k->sc, q->qty, "constraints", j, err);
        if (rc) return rc;
        if (q->kind != SJ_SCON_MIN && q->kind != SJ_SCON_MAX && q->kind != SJ_SCON_EQ)
            return sj_err(err, SJ_EINVAL, "opts.constraints[%d]: unknown kind %d", j + 1,
                          (int)q->kind);
        if (!isfinite(q->bound))
            return sj_err(err, SJ_EINVAL, "opts.constraints[%d] (%s): bound must be finite (got %g)",
                          j + 1, sj_summary_name(q->qty), q->bound);
        if (q->eps < 0 || !isfinite(q->eps))
            return sj_err(err, SJ_EINVAL, "opts.constraints[%d] (%s): eps must be > 0, 0 meaning "
                          "the default (got %g)", j + 1, sj_summary_name(q->qty), q->eps);
        double eps = q->eps > 0 ? q->eps : fmax(1e-3 * fabs(q->bound), sj_summary_fields[q->qty].eps);
        con[n] = (SjConstraint){q->kind == SJ_SCON_EQ ? SJ_CON_EQ : SJ_CON_LE, eps, q->k0, NULL};
        double shown = sj_summary_is_angle(q->qty) ? q->bound / SJ_DEG : q->bound;
        snprintf(res->con_name[n], sizeof res->con_name[n], "%s %s %g",
                 sj_summary_name(q->qty),
                 q->kind == SJ_SCON_MIN ? ">=" : q->kind == SJ_SCON_MAX ? "<=" : "==", shown);
        n++;
    }
    k->fuel_con = -1;
    if (o->objective == SJ_SOBJ_FUEL) {
        if (!(o->required_range_m > 0) || !isfinite(o->required_range_m))
            return sj_err(err, SJ_EINVAL,
                          "opts.range: the fuel objective needs a required range > 0 m (got %g)",
                          o->required_range_m);
        double eps = o->required_eps_m > 0 ? o->required_eps_m : 1000;
        con[n] = (SjConstraint){SJ_CON_LE, eps, 0, NULL};
        snprintf(res->con_name[n], sizeof res->con_name[n], "range >= %g", o->required_range_m);
        k->fuel_con = n++;
    }
    if (o->objective == SJ_SOBJ_USER && !o->user)
        return sj_err(err, SJ_EINVAL, "opts.objective: 'user' needs a function");
    if (o->user_ncon > 0 && !o->user)
        return sj_err(err, SJ_EINVAL, "opts.constraints: %d user constraints need a function",
                      o->user_ncon);
    k->user_con0 = n;
    for (int j = 0; j < o->user_ncon; j++) {
        con[n] = o->user_con[j];
        snprintf(res->con_name[n], sizeof res->con_name[n], "%s",
                 o->user_con[j].name ? o->user_con[j].name : "user");
        n++;
    }
    for (int j = 0; j < n; j++) con[j].name = res->con_name[j];
    k->ncon = n;
    res->ncon = n;
    return SJ_OK;
}

/* a multi-objective run's objectives, and their scales from the start
 * flight tr0 (NULL if none) */
static int check_objectives(const SjScenario *sc, const SjSchedOptions *o, const SjTrajectory *tr0,
                            double *scale, SjErr *err)
{
    if (o->nobj == 0 || o->nobj == 1) return SJ_OK;
    if (o->nobj < 0 || o->nobj > SJ_OPT_MAX_OBJECTIVES)
        return sj_err(err, SJ_EINVAL, "opts.objectives: give 2 or 3 objectives (got %d)", o->nobj);
    if (o->objective != SJ_SOBJ_RANGE)
        return sj_err(err, SJ_EINVAL, "opts.objectives: replaces opts.objective (give one of them)");
    for (int q = 0; q < o->nobj; q++) {
        if (!sj_summary_is_quantity(o->objs[q].qty))
            return sj_err(err, SJ_EINVAL, "opts.objectives[%d]: %s is not a quantity to optimise", q + 1,
                          sj_summary_name(o->objs[q].qty));
        int rc = check_model(sc, o->objs[q].qty, "objectives", q, err);
        if (rc) return rc;
        for (int p = 0; p < q; p++)
            if (o->objs[p].qty == o->objs[q].qty)
                return sj_err(err, SJ_EINVAL, "opts.objectives[%d]: %s given twice", q + 1,
                              sj_summary_name(o->objs[q].qty));
        double v = tr0 ? fabs(sj_summary_value(&tr0->sum, o->objs[q].qty)) : 0;
        scale[q] = v > 0 && isfinite(v) ? v : 1;
    }
    return SJ_OK;
}

void sj_sched_result_free(SjSchedResult *res)
{
    if (!res) return;
    sj_opt_result_free(&res->opt);
    sj_sched_front_free(&res->front);
    sj_traj_free(&res->trajectory);
    sj_traj_init(&res->trajectory);
}

/* the options that sj_sched_optimize checks itself (the rest are checked
 * where they are used) */
static int check_options(const SjSchedOptions *o, SjErr *err)
{
    if (o->objective != SJ_SOBJ_RANGE && o->objective != SJ_SOBJ_FUEL &&
        o->objective != SJ_SOBJ_USER)
        return sj_err(err, SJ_EINVAL, "opts.objective: unknown objective %d", (int)o->objective);
    double rtol_max = sj_field_find("integrator.rtol")->max;
    if (o->search_rtol < 0 || !(o->search_rtol <= rtol_max))
        return sj_err(err, SJ_EINVAL, "opts.search_rtol: must be in [0, %g] (integrator.rtol's bound), 0 meaning "
                      "the scenario's (got %g)", rtol_max, sj_printable(o->search_rtol));
    if (o->range_unit_m < 0 || !isfinite(o->range_unit_m))
        return sj_err(err, SJ_EINVAL, "opts.range_unit: must be > 0 m (got %g)", o->range_unit_m);
    return SJ_OK;
}

/* the scenario's own schedule, flown once: the reference range and the
 * numbers the default box and the objectives' scales come from */
static int from_start_flight(const SjScenario *sc, const SjSchedOptions *o, Ctx *k,
                             SjSchedResult *res, SjErr *err)
{
    SjTrajectory tr0;
    sj_traj_init(&tr0);
    int flown = sc->schedule.n > 0 && fly_plain(sc, &tr0, NULL) == SJ_OK;
    if (flown && tr0.sum.end_reason == SJ_END_GROUND) res->initial_range_m = tr0.sum.range;
    int rc = check_objectives(sc, o, flown ? &tr0 : NULL, k->obj_scale, err);
    if (rc == SJ_OK) rc = derive_param(sc, o, flown ? &tr0 : NULL, &k->param, err);
    sj_traj_free(&tr0);
    if (rc == SJ_OK) res->param = k->param;
    return rc;
}

/* The components of the scenario's schedule (xs, unclamped) that lie
 * outside the box, named with the bound they were moved to. */
static void clamp_warning(const SjParam *p, const SjSchedule *sch, SjSchedResult *res)
{
    SjParam open = *p; /* the same map without a box: the schedule's own x */
    double raw[SJ_PARAM_MAX_DIM];
    for (int i = 0; i < p->dim; i++) open.lower[i] = -HUGE_VAL, open.upper[i] = HUGE_VAL;
    if (sj_param_from_schedule(&open, sch, raw, NULL) < 0) return;
    size_t len = (size_t)snprintf(res->start_warning, sizeof res->start_warning,
                                  "from_scenario: the scenario's schedule is outside the bounds box; the search "
                                  "starts from it clamped into the box:");
    int shown = 0, first = 1;
    for (int i = 0; i < p->dim && len < sizeof res->start_warning; i++) {
        if (raw[i] >= p->lower[i] && raw[i] <= p->upper[i]) continue;
        char name[32];
        if (shown++ < 4)
            len += (size_t)snprintf(res->start_warning + len, sizeof res->start_warning - len, "%s %s %g -> %g",
                                    first ? "" : ",", sj_param_name(p, i, name, sizeof name), raw[i],
                                    raw[i] < p->lower[i] ? p->lower[i] : p->upper[i]);
        first = 0;
    }
    if (shown == 0) /* only the first on time, replaced by the parameterisation's T_0 */
        snprintf(res->start_warning, sizeof res->start_warning,
                 "from_scenario: the scenario's first burn starts at %g s, the parameterisation's at T_0 = %g s; "
                 "the search starts from the schedule with it moved there", sch->burn[0].on_s, p->t0_s);
    else if (shown > 4 && len < sizeof res->start_warning)
        snprintf(res->start_warning + len, sizeof res->start_warning - len, " and %d more", shown - 4);
}

/* the start point: the middle of the box, or the scenario's schedule
 * (clamped into the box, with a warning in the result when it was not in
 * it) */
static void start_point(const SjScenario *sc, const SjSchedOptions *o, const SjParam *p,
                        double *x0, SjSchedResult *res)
{
    sj_param_center(p, x0);
    if (o->from_scenario && sc->schedule.n == p->burns) {
        double xs[SJ_PARAM_MAX_DIM];
        int adjusted = sj_param_from_schedule(p, &sc->schedule, xs, NULL);
        if (adjusted >= 0) memcpy(x0, xs, sizeof xs);
        if (adjusted > 0) {
            res->start_clamped = adjusted;
            clamp_warning(p, &sc->schedule, res);
        }
    }
}

/* one scenario copy and trajectory per worker thread: no rows, and the
 * search's rtol floor */
static int make_workers(const SjScenario *sc, const SjSchedOptions *o, int threads, Ctx *k,
                        SjErr *err)
{
    if (threads < 0)
        return sj_err(err, SJ_EINVAL, "opts.threads: must be >= 0, 0 meaning the core count "
                      "(got %d)", threads);
    k->nwork = threads > 0 ? threads : sj_opt_default_threads();
    k->work = calloc((size_t)k->nwork, sizeof *k->work);
    if (!k->work) return sj_err(err, SJ_ENOMEM, "opts.threads: out of memory for %d", k->nwork);
    for (int t = 0; t < k->nwork; t++) {
        Work *w = &k->work[t];
        w->sc = *sc;
        w->sc.output.dt = 0;
        int adaptive = w->sc.integrator.method == SJ_METHOD_DOPRI5 || w->sc.integrator.method == SJ_METHOD_DOP853;
        if (adaptive && w->sc.integrator.rtol < o->search_rtol)
            w->sc.integrator.rtol = o->search_rtol;
        sj_traj_init(&w->tr);
    }
    return SJ_OK;
}

static void free_workers(Ctx *k)
{
    for (int t = 0; k->work && t < k->nwork; t++) sj_traj_free(&k->work[t].tr);
    free(k->work);
    k->work = NULL;
    k->nwork = 0;
}

/* the best schedule, flown with the scenario's own settings */
static int fly_best(const SjScenario *sc, const SjParam *p, SjSchedResult *res, SjErr *err)
{
    res->best = *sc;
    if (sj_param_to_schedule(p, res->opt.x, &res->schedule, NULL) < 0)
        res->schedule = sc->schedule;
    res->best.schedule = res->schedule;
    int rc = sj_simulate(&res->best, NULL, &res->trajectory, err);
    if (rc < 0 && rc != SJ_EINTR) return rc;
    res->flight_ok = rc == SJ_OK && res->trajectory.sum.end_reason == SJ_END_GROUND;
    return SJ_OK;
}

/* constraint values of the best flight (the user's: from the search) and
 * whether each holds */
static void judge_best(const SjSchedOptions *o, const Ctx *k, const SjConstraint *con,
                       SjSchedResult *res)
{
    SjPenalty pen;
    sj_penalty_init(&pen, k->ncon, con, NULL, NULL);
    const SjSummary *s = &res->trajectory.sum;
    for (int j = 0; j < k->ncon; j++) {
        double v = res->opt.constraints[j];
        if (j < o->ncon) {
            const SjSchedConstraint *q = &o->con[j];
            double qv = sj_summary_value(s, q->qty);
            v = q->kind == SJ_SCON_MIN ? q->bound - qv : qv - q->bound;
        } else if (j == k->fuel_con) {
            v = o->required_range_m - s->range;
        }
        res->con[j] = con[j];
        res->con_value[j] = v;
        res->con_holds[j] = sj_penalty_holds(&pen, j, v);
    }
    res->feasible = res->flight_ok;
    for (int j = 0; j < k->ncon; j++)
        if (!res->con_holds[j]) res->feasible = 0;
}

int sj_sched_optimize(const SjScenario *sc, const SjSchedOptions *o, SjSchedResult *res,
                      SjErr *err)
{
    memset(res, 0, sizeof *res);
    sj_traj_init(&res->trajectory);
    res->initial_range_m = NAN;
    int rc = check_scenario(sc, err);
    if (rc == SJ_OK) rc = check_options(o, err);
    if (rc < 0) return rc;

    Ctx k = {.o = o, .sc = sc};
    k.unit = o->range_unit_m > 0 ? o->range_unit_m : 1e6;
    k.cancel = o->opt.cancel;
    SjConstraint con[SJ_MAX_CONSTRAINTS];
    rc = from_start_flight(sc, o, &k, res, err);
    if (rc == SJ_OK) rc = build_constraints(&k, res, con, err);
    if (rc < 0) return rc;

    double x0[SJ_PARAM_MAX_DIM];
    start_point(sc, o, &k.param, x0, res);
    SjOptOptions opt = o->opt;
    opt.dim = k.param.dim;
    opt.lower = k.param.lower;
    opt.upper = k.param.upper;
    opt.x0 = x0;
    opt.ncon = k.ncon;
    opt.con = con;
    opt.nobj = o->nobj > 1 ? o->nobj : 0;
    rc = sj_opt_method_check(opt.method, err);
    if (rc == SJ_OK) rc = make_workers(sc, o, opt.threads, &k, err);
    if (rc == SJ_OK) rc = sj_optimize(&opt, eval_flight, &k, &res->opt, err);
    free_workers(&k);
    if (rc < 0) return rc;

    rc = fly_best(sc, &k.param, res, err);
    if (rc == SJ_OK) {
        judge_best(o, &k, con, res);
        if (o->nobj > 1)
            rc = sj_sched_front_build(sc, &k.param, &res->opt, o->nobj, o->objs, o->front_ref,
                                      &res->front, err);
    }
    if (rc < 0) sj_sched_result_free(res);
    return rc;
}

/* Engine-schedule optimisation of a skip flight (the paper's
 * formulation): the schedule of a scenario is parameterised (param.h),
 * each candidate is flown (sj_simulate), and the paper's composite
 * functional of an objective and constraints on the flight's summary is
 * minimised (minimize.h).
 *
 * Objectives:
 *   range  (default) maximise the range for the fuel on board:
 *          Phi = L_unit / L, L_unit = 1000 km, so Phi ~ 0.2 at 5000 km;
 *   fuel   minimise the fuel burnt, Phi = fuel_used / fuel, subject to
 *          range >= required_range (added as a constraint); a schedule
 *          asking for more burn time than the fuel allows also counts its
 *          unserved burn time at its mean fuel flow (otherwise every
 *          schedule that runs dry has Phi = 1 and the search sees a flat
 *          plateau);
 *   user   a caller's function of the flight (e.g. a Lua function), to
 *          minimise; keep it positive and of order one, like the paper's
 *          1/L, since the composite multiplies it by (1 + penalties).
 * A flight that does not end on the ground (V_min or theta guard, t_max,
 * step budget, integration error) counts as very bad: for range and fuel
 * Phi = 10 + (its value as if it had landed), so any complete flight ranks
 * above it and longer failed flights above shorter ones; a user objective
 * is not called for it and the evaluation counts as failed.
 *
 * Constraints are bounds on summary quantities, named as in the summary's
 * schema (sj_summary_fields, trajectory.h): H_min >= 5 km, theta_max <= 10
 * deg, Q <= ..., q_max <= ..., envelope_time <= 0 for staying inside the
 * ramjet's Isp table while it runs, ...; each with an accuracy eps in the
 * quantity's own units (SI, angles in rad).
 *
 * During the search every flight is integrated without output rows, with
 * the scenario's integrator settings unless search_rtol loosens them (a
 * looser dopri5 tolerance is faster, but the optimisers find and exploit
 * its errors: at rtol 1e-6 a schedule of the Fig. 7 case flew 6305 km
 * against 6180 km at 1e-8 and beyond, so the default keeps the scenario's
 * own). The best schedule is then flown again with the scenario's own
 * settings, with output rows, and that flight is what the result
 * reports. Pure core: no I/O, no globals; callbacks as in minimize.h. */
#ifndef SJ_SCHEDULE_OPT_H
#define SJ_SCHEDULE_OPT_H

#include "flight.h"
#include "minimize.h"
#include "param.h"
#include "schedule_front.h"

typedef enum SjSchedObjective {
    SJ_SOBJ_RANGE = 0,
    SJ_SOBJ_FUEL = 1,
    SJ_SOBJ_USER = 2
} SjSchedObjective;

typedef enum SjSchedConKind {
    SJ_SCON_MIN = 0, /* value >= bound:  psi = bound - value */
    SJ_SCON_MAX = 1, /* value <= bound:  psi = value - bound */
    SJ_SCON_EQ = 2   /* value  = bound:  phi = value - bound */
} SjSchedConKind;

typedef struct SjSchedConstraint {
    int qty;      /* the summary quantity: sj_summary_find("H_min") (trajectory.h) */
    SjSchedConKind kind;
    double bound; /* SI units (rad for angles) */
    double eps;   /* accuracy in the same units; 0: 1e-3 |bound| or the quantity's floor
                     (range 1 km, H 10 m, V 1 m/s, theta 0.1 deg, time 1 s, fuel 0.1 kg, ...) */
    double k0;    /* initial penalty coefficient; 0: 1 */
} SjSchedConstraint;

/* A caller's objective and/or extra constraints computed from a complete
 * flight (one that ended on the ground; not called for the others): *phi
 * the objective to minimise (phi is NULL unless objective = user), and
 * c[0..user_ncon) the values of the constraints declared in user_con.
 * Called on the optimiser's worker threads, concurrently; a non-zero
 * return marks a failed evaluation. */
typedef int (*SjSchedUserFn)(void *ud, int thread, const SjSchedule *s, const SjTrajectory *tr,
                             double *phi, double *c);

typedef struct SjSchedOptions {
    SjParamKind param;       /* paper (default), duty, direct, direct_throttle */
    int burns;               /* 0: the scenario schedule's count, or 15 if it has none */
    double horizon_s;        /* 0: derived from a flight of the scenario's own schedule */
    double burn_max_s;       /* 0: derived likewise */
    double burn_min_s;       /* 0: burn_max / 100 */
    double throttle_min;     /* direct_throttle: the lowest throttle; 0: 0.1 */
    const double *lower;     /* optional box (param dim values each), replacing the defaults */
    const double *upper;
    int from_scenario;       /* 1 (default): start from the scenario's schedule when it fits */
    SjSchedObjective objective;
    double range_unit_m;     /* 0: 1e6 m */
    double required_range_m; /* fuel objective: range >= this (> 0 required) */
    double required_eps_m;   /* its accuracy; 0: 1 km */
    int ncon;
    const SjSchedConstraint *con;
    SjSchedUserFn user;      /* objective = user */
    void *user_ud;
    int user_ncon;           /* extra constraints from user() */
    const SjConstraint *user_con;
    double search_rtol;      /* dopri5 rtol floor during the search; 0: the scenario's own */
    int nobj;                /* 2 or 3: a multi-objective run on these quantities (objective
                                must be range, the default; needs a multi-objective method) */
    SjSchedObjQty objs[SJ_OPT_MAX_OBJECTIVES];
    const double *front_ref; /* the front's reference point (nobj values, SI); NULL: default */
    SjOptOptions opt;        /* method, seed, threads, batch, max_evals, max_time_s, target,
                                stall, progress, cancel; dim, bounds, x0 and constraints are
                                filled in by sj_sched_optimize */
} SjSchedOptions;

void sj_sched_options_init(SjSchedOptions *o);

typedef struct SjSchedResult {
    SjOptResult opt;        /* the minimiser's result: x, value, constraint values and holds,
                               evals, wall_s, history, stop, method, seed */
    SjParam param;          /* the parameterisation and its box */
    int ncon;               /* constraints in opt (scenario constraints, then the fuel
                               objective's range constraint, then the user's) */
    char con_name[SJ_MAX_CONSTRAINTS][48]; /* "H_min >= 5000", ... */
    SjConstraint con[SJ_MAX_CONSTRAINTS];  /* as given to the minimiser (eps filled in) */
    double con_value[SJ_MAX_CONSTRAINTS];  /* psi or phi of the final flight (the user's
                                              constraints: their value in the search) */
    int con_holds[SJ_MAX_CONSTRAINTS];     /* holds to its eps in the final flight */
    int feasible;                          /* all hold */
    SjSchedule schedule;    /* the best schedule, merged: direct on/off times */
    SjScenario best;        /* the scenario with that schedule (its own settings) */
    SjTrajectory trajectory; /* the best schedule flown with the scenario's settings */
    double initial_range_m; /* range of the scenario's own schedule (its settings), NAN if none */
    /* from_scenario with a schedule outside the box: the search started from
     * it clamped into the box; start_clamped components were moved and
     * start_warning says which and by how much ("" when none) */
    int start_clamped;
    char start_warning[SJ_ERRMSG_MAX];
    int flight_ok;          /* the best flight ended on the ground */
    SjSchedFront front;     /* multi-objective runs: the Pareto front (n = 0 otherwise) */
} SjSchedResult;

/* Optimises the schedule of sc (mode skip). Returns SJ_OK when a run took
 * place (res->opt.stop says why it ended), or a negative code with err
 * naming the bad option ("opts.burns: must be in 1..256 (got 0)"). On
 * error res is empty but safe to free. */
int sj_sched_optimize(const SjScenario *sc, const SjSchedOptions *o, SjSchedResult *res,
                      SjErr *err);

void sj_sched_result_free(SjSchedResult *res);

/* The parameterisation sj_sched_optimize would use for sc and o (burns,
 * horizon and burn_max derived as documented), for callers that need the
 * box before the run. Flies sc once when something must be derived. */
int sj_sched_param(const SjScenario *sc, const SjSchedOptions *o, SjParam *p, SjErr *err);

#endif

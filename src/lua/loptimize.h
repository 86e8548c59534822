/* sj.optimize's parts (private to src/lua/loptimize*.c): the run's state
 * shared by the option reader, the callbacks the core calls and the
 * result builder. */
#ifndef SJ_LOPTIMIZE_H
#define SJ_LOPTIMIZE_H

#include <pthread.h>

#include "lskipjet.h"
#include "schedule_opt.h"

#define LOPT_MAX_USER SJ_MAX_CONSTRAINTS

typedef struct LOpt {
    lua_State *L;
    pthread_mutex_t mu;
    int nthreads;
    lua_State **co;     /* one Lua thread per worker (anchored in a table) */
    int fn_ref;         /* objective function, or LUA_NOREF */
    int ncfn;
    int cfn_ref[LOPT_MAX_USER];
    char cfn_name[LOPT_MAX_USER][32];
    int progress_ref;
    int errored;
    char errmsg[512];
    atomic_int *host_cancel;   /* the host's Ctrl-C flag (may be NULL) */
    atomic_int stop_flag;      /* the run's cancel flag: Ctrl-C or a callback error; written
                                  only by progress_fn, between batches */
    SjSchedObjective objective;
    double unit;
    SjParam param;      /* the run's parameterisation: x -> schedule for progress tables */
} LOpt;

/* Room for what the options describe; lives in Lua userdata so a Lua
 * error while reading them frees it. */
typedef struct LOptSpace {
    SjSchedConstraint con[SJ_MAX_CONSTRAINTS];
    SjConstraint ucon[SJ_MAX_CONSTRAINTS];
    double lower[SJ_PARAM_MAX_DIM], upper[SJ_PARAM_MAX_DIM];
    double ref[SJ_OPT_MAX_OBJECTIVES];
} LOptSpace;

/* loptimize_opts.c: opts (a table at index `opts`, 0 for none) -> o and
 * lo's references; raises "optimize: opts.NAME: ..." on bad input. */
void lopt_read_options(lua_State *L, int opts, LOpt *lo, SjSchedOptions *o, LOptSpace *sp);
/* The box (defaults for sc, then opts.bounds) and opts.target, which need
 * the objective and the parameterisation; fills lo->param. */
void lopt_read_box(lua_State *L, int opts, const SjScenario *sc, LOpt *lo, SjSchedOptions *o,
                   LOptSpace *sp);

/* loptimize_front.c: opts.objectives and opts.ref (opts a table index);
 * r.front into the result table at R (nothing for a single objective). */
void lopt_read_objectives(lua_State *L, int opts, SjSchedOptions *o, double *ref);
void lopt_push_front(lua_State *L, int R, int sc_idx, const SjSchedFront *f);

/* loptimize_run.c: the callbacks the core calls during the run. */
int lopt_user_fn(void *ud, int thread, const SjSchedule *s, const SjTrajectory *tr, double *phi,
                 double *c);
int lopt_progress_fn(void *ud, const SjOptProgress *p);
/* Drops the registry references of the run's functions. */
void lopt_release(lua_State *L, LOpt *lo);

/* loptimize_result.c: pushes the result table; sc_idx is the scenario. */
void lopt_push_result(lua_State *L, int sc_idx, SjSchedResult *r, const SjSchedOptions *o,
                      const LOpt *lo);

#endif

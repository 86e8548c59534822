/* Lua for `skipjet sweep`: PLAN.lua loaded in the scenario files' sandbox
 * with a restricted `sj` (and `skipjet`) table, and, for a plan whose run
 * is a function, one Lua state per worker thread (as wrk does), each with
 * the plan loaded again and its own budgets: SJ_POINT_BUDGET instructions
 * per call of the point function and SJ_WORKER_MEMORY bytes of memory. */
#ifndef SJ_SWEEP_LUA_H
#define SJ_SWEEP_LUA_H

#include <lua.h>

#include "plan.h"

#define SJ_POINT_BUDGET 1000000000L
#define SJ_WORKER_MEMORY (512L << 20)

/* The names of sj that a plan's code may use. */
extern const char *const sj_plan_sj_names[];

/* Loads the plan file in L's sandbox: LUA_OK with the plan table pushed,
 * or an error code with the message pushed. */
int sj_plan_load(lua_State *L, const char *path);

typedef struct SjSweepWorkers SjSweepWorkers;

/* n states with the run function of the plan file (read into plan by the
 * main state); NULL with err set on failure. */
SjSweepWorkers *sj_workers_new(const SjPlan *plan, const char *plan_path, int n, SjCancelFlag *cancel, SjErr *err);
void sj_workers_free(SjSweepWorkers *w);

/* An SjPlanUserFn: ud is the SjSweepWorkers. */
int sj_workers_point(void *ud, int thread, long i, const SjScenario *sc, const double *x, double *y, SjErr *err);

#endif

/* Batch plans on the Lua side (private to src/lua/lbatch*.c and the
 * `skipjet sweep` command): a plan table (the form PLAN.lua returns)
 * read into the core's SjPlan, its hash, Lua point functions, and
 * sj.batch, which runs a plan in the calling process. */
#ifndef SJ_LBATCH_H
#define SJ_LBATCH_H

#include <stdint.h>

#include "loptimize.h"
#include "lskipjet.h"
#include "plan.h"
#include "plan_stats.h"

#define SJL_PLAN "skipjet.Plan"
/* Results of sj.batch: rows and fields in a table, methods (plot) and
 * __plot (sj.plot draws them with skipjet.batchplot) in this metatable. */
#define SJL_BATCH_RESULT "skipjet.BatchResult"

/* A plan read from Lua, in a userdata (its __gc frees the arrays). */
typedef struct LPlan {
    SjPlan p;
    double *values;     /* grid axes, then point lists */
    size_t nvalues;
    int has_fn;         /* run is a Lua function (kept in the userdata's user value) */
    uint64_t hash;
    char hash_hex[17];
    LOptSpace opt_space; /* what p.opt points into */
} LPlan;

/* Reads the plan table at idx and pushes its LPlan userdata; raises
 * "plan: ..." naming the bad key or value. extra (may be NULL, len
 * bytes) is hashed with the plan (the plan file's text, so that any
 * change to it, code included, changes the hash). */
LPlan *sjl_toplan(lua_State *L, int idx, const char *extra, size_t len);

/* The LPlan userdata at idx, or raises. */
LPlan *sjl_checkplan(lua_State *L, int idx);

/* Pushes the plan's point function (nil when run is not a function). */
void sjl_plan_pushfn(lua_State *L, int plan_idx);

/* Calls the function at fn_idx for point i of the plan: fn(scenario,
 * point), point = {index = i, [path] = value, ...}; the result (a
 * trajectory, a table with a summary, or a table of outputs by name)
 * gives y. Returns 0, or -1 with the message in err (a Lua error of the
 * function, a missing or non-numeric output). SJ_EINTR when the Lua code
 * was interrupted. */
int sjl_plan_call(lua_State *L, int fn_idx, const SjPlan *p, long i, const SjScenario *sc, const double *x,
                  double *y, SjErr *err);

/* Pushes the summary table of output k's statistics. */
void sjl_push_output_stats(lua_State *L, SjPlanStats *s, int k);

/* 64-bit FNV-1a, for plan hashes. */
uint64_t sjl_fnv1a(uint64_t h, const void *data, size_t n);

void sjl_open_batch(lua_State *L);

#endif

/* A batch plan: a base scenario, the inputs varied (a grid, a design of
 * experiments, Monte Carlo dispersions, or an explicit list of points),
 * what each point runs (a flight, a schedule optimisation, or a caller's
 * function) and the outputs kept. Point i is a pure function of the plan
 * and i: its inputs come from the design (design.h) or the counter-based
 * generator (crng.h) keyed by (seed, i), never from shared state, so a
 * plan's results are the same whatever runs them, in whatever order.
 *
 * Grids: the first axis varies slowest. Designs and Monte Carlo: input j
 * takes u = sj_design_u(design, seed, n, i, j) through its distribution
 * (dist.h) about the base scenario's value. The per-burn jitters
 * (schedule.on / schedule.off) draw one normal or uniform deviate per burn
 * from the generator with dimension 1024 + 256 j + burn, whatever the
 * design; their column shows the first burn's jitter. Jittered times are
 * clamped at 0 (the basic segment's start); burns made to overlap fail.
 *
 * Pure core: no I/O, no globals. */
#ifndef SJ_PLAN_H
#define SJ_PLAN_H

#include <stdint.h>

#include "design.h"
#include "dist.h"
#include "plan_field.h"
#include "schedule_opt.h"

#define SJ_PLAN_MAX_INPUTS 32
#define SJ_PLAN_MAX_OUTPUTS 64
#define SJ_PLAN_MAX_EVENTS 16
#define SJ_PLAN_MAX_POINTS 1000000000L
#define SJ_PLAN_MSG 200 /* bytes of a point's error message */

typedef enum SjPlanKind {
    SJ_PLAN_GRID,   /* every combination of the axes' values */
    SJ_PLAN_DESIGN, /* n samples of a design (Monte Carlo: random) */
    SJ_PLAN_LIST    /* explicit points: n rows of input values */
} SjPlanKind;

typedef enum SjPlanRun {
    SJ_RUN_FLIGHT,   /* sj_simulate without output rows */
    SJ_RUN_OPTIMIZE, /* sj_sched_optimize of the point's scenario, one thread */
    SJ_RUN_USER      /* the caller's function */
} SjPlanRun;

typedef struct SjPlanInput {
    char path[48];
    SjInput in;
    double nominal; /* the base scenario's value, user units */
    SjDist dist;    /* SJ_PLAN_DESIGN */
    long nvalues;   /* SJ_PLAN_GRID: the axis */
    const double *values;
} SjPlanInput;

typedef struct SjPlanOutput {
    char name[32];
    SjOutput out;
    int in_summary; /* a summary field (a user function's outputs may be others) */
} SjPlanOutput;

typedef enum SjCmp { SJ_CMP_LT, SJ_CMP_LE, SJ_CMP_GT, SJ_CMP_GE } SjCmp;

/* A named event "output OP bound", e.g. "range < 5500000": its
 * probability over the points that did not fail. */
typedef struct SjPlanEvent {
    char text[64];
    int output; /* index into outputs */
    SjCmp cmp;
    double bound;
} SjPlanEvent;

/* A caller's point function: fills y[0..nout) from the point's scenario
 * and inputs (x). Called concurrently with distinct thread indices. A
 * non-zero return makes the point a failure with err's message. */
typedef int (*SjPlanUserFn)(void *ud, int thread, long i, const SjScenario *sc, const double *x, double *y,
                            SjErr *err);

typedef struct SjPlan {
    SjScenario base;
    SjPlanKind kind;
    SjDesign design;
    long n;
    uint64_t seed;
    int ninput;
    SjPlanInput input[SJ_PLAN_MAX_INPUTS];
    int noutput;
    SjPlanOutput output[SJ_PLAN_MAX_OUTPUTS];
    int nevent;
    SjPlanEvent event[SJ_PLAN_MAX_EVENTS];
    const double *list; /* SJ_PLAN_LIST: n * ninput values, row by row */
    SjPlanRun run;
    SjSchedOptions opt; /* SJ_RUN_OPTIMIZE (threads forced to 1) */
    SjPlanUserFn user;
    void *user_ud;
} SjPlan;

/* The point record: status, message, then ninput inputs and noutput
 * outputs (doubles, user units; NaN for a failed point's outputs). */
typedef struct SjPointHead {
    int32_t failed;
    char msg[SJ_PLAN_MSG];
    int32_t pad;
} SjPointHead;

size_t sj_plan_record_size(const SjPlan *p);
static inline const double *sj_point_x(const void *rec) { return (const double *)((const SjPointHead *)rec + 1); }

/* Empty plan on base: kind grid, no inputs, outputs none, run flight. */
void sj_plan_init(SjPlan *p, const SjScenario *base);

/* Adds an input by path (base value as the nominal). `what` prefixes
 * messages ("montecarlo.dispersions"). Grid axes need n values (owned by
 * the caller, alive as long as the plan); designs a checked distribution. */
int sj_plan_add_axis(SjPlan *p, const char *path, const double *values, long n, SjErr *err);
int sj_plan_add_dispersion(SjPlan *p, const char *path, const SjDist *d, const char *what, SjErr *err);
int sj_plan_add_output(SjPlan *p, const char *name, SjErr *err);
/* Parses "NAME OP NUMBER" (OP one of < <= > >=) over an output already added. */
int sj_plan_add_event(SjPlan *p, const char *text, SjErr *err);

/* Final checks and the point count (grids: the product of the axes;
 * designs and lists: p->n as set). Sobol' needs at most
 * SJ_SOBOL_MAX_DIM inputs and 2^32 points. */
int sj_plan_finish(SjPlan *p, SjErr *err);

/* The inputs of point i (user units). */
void sj_plan_inputs(const SjPlan *p, long i, double *x);

/* The scenario of point i from its inputs, checked (SJ_EINVAL with the
 * scenario's message when the inputs make it invalid). */
int sj_plan_scenario(const SjPlan *p, long i, const double *x, SjScenario *sc, SjErr *err);

/* Per-thread work space of sj_plan_eval. */
typedef struct SjPlanWork {
    SjScenario sc;
    SjTrajectory tr;
} SjPlanWork;

void sj_plan_work_init(SjPlanWork *w);
void sj_plan_work_free(SjPlanWork *w);

/* Evaluates point i into rec (sj_plan_record_size bytes, zeroed): a
 * point that cannot be run or fails is recorded with its message; the
 * return value is non-zero only for SJ_EINTR (cancel). */
int sj_plan_eval(const SjPlan *p, SjPlanWork *w, int thread, long i, void *rec, SjCancelFlag *cancel);

/* Shard k (1-based) of count: points [*first, *end) of n, contiguous
 * blocks as equal as can be. */
void sj_shard_range(long n, int k, int count, long *first, long *end);

#endif

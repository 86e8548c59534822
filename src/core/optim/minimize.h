/* Box-bounded, gradient-free minimisation of the paper's composite
 * penalty functional (penalty.h) of a user objective and constraints.
 *
 * Methods (SjOptOptions.method):
 *   "adaptive"   (default) the paper's kind of random search with
 *                adaptation: Rosenbrock rotating-coordinate probes plus
 *                adaptive random steps, restarts when it stalls. It
 *                evaluates batches of points generated from the seed, in
 *                parallel on `threads` POSIX threads, and processes them in
 *                index order: the same seed gives bit-identical results
 *                whatever the thread count.
 *   "nlopt:NAME" an NLopt derivative-free algorithm (LN_SBPLX, LN_BOBYQA,
 *                LN_NELDERMEAD, LN_COBYLA, LN_PRAXIS, LN_NEWUOA_BOUND,
 *                GN_CRS2_LM, GN_ISRES, GN_ESCH, GN_DIRECT_L, ...), seeded
 *                with nlopt_srand, on the same composite; NLopt evaluates
 *                one point at a time (thread index 0).
 *   "pagmo:NAME" a pagmo2 population-based algorithm (cmaes, xnes, sade,
 *                de1220, pso_gen, gaco, ...; pagmo_method.cpp), when
 *                skipjet is built with pagmo: one or more islands
 *                (populations) evolving in epochs of `migrate_every`
 *                generations with synchronous migration; islands, or the
 *                batches of the algorithms with a batch evaluator, run on
 *                the thread pool, and a seed gives the same result whatever
 *                the thread count.
 *
 * The evaluation callback is called from several threads at once (with
 * distinct `thread` indices in 0..threads-1, so the caller can keep one
 * workspace per thread); it must not touch shared mutable state. A
 * non-zero return, or a non-finite objective or constraint, marks a failed
 * evaluation, which ranks below every successful one.
 *
 * No I/O, no globals. Errors are negative SJ_E* codes with a message. */
#ifndef SJ_MINIMIZE_H
#define SJ_MINIMIZE_H

#include <stddef.h>
#include <stdint.h>

#include "penalty.h"
#include "sj_cancel.h"
#include "sj_error.h"

/* Evaluates the objective Phi(x) and the constraint values (phi_j or
 * psi_j, as declared in SjOptOptions.con) at x (dim values, inside the
 * box). Returns 0 on success; non-zero means a failed evaluation. In a
 * multi-objective run (SjOptOptions.nobj >= 2) `objective` has room for
 * nobj values, each to be minimised. */
typedef int (*SjOptEvalFn)(void *ud, int thread, const double *x, double *objective,
                           double *constraints);

/* Passed to the progress callback (pointers valid during the call only). */
typedef struct SjOptProgress {
    long evals;                /* evaluations processed so far */
    double wall_s;             /* since the start of the run */
    double value;              /* best composite value */
    double objective;          /* its objective Phi */
    int feasible;              /* every constraint holds at the best point */
    const double *x;           /* best point (dim) */
    const double *constraints; /* its constraint values (ncon) */
    int restarts;
    /* a multi-objective run: its front so far (the driver's archive at the
       last generation recorded), nfront points of dim parameters; 0 and
       NULL otherwise. Valid during the call only. */
    int nfront;
    const double *front_x;
} SjOptProgress;

/* Called every progress_every evaluations; a non-zero return stops the run
 * (the result keeps the best so far). */
typedef int (*SjOptProgressFn)(void *ud, const SjOptProgress *p);

typedef enum SjOptStop {
    SJ_STOP_NONE = 0,
    SJ_STOP_EVALS,     /* max_evals reached */
    SJ_STOP_TIME,      /* max_time_s reached */
    SJ_STOP_TARGET,    /* feasible objective <= target */
    SJ_STOP_STALL,     /* no improvement for stall_evals evaluations */
    SJ_STOP_CONVERGED, /* the method converged and restarts gave nothing (NLopt) */
    SJ_STOP_PROGRESS,  /* the progress callback asked to stop */
    SJ_STOP_CANCEL     /* *cancel became non-zero */
} SjOptStop;

/* "evals", "time", "target", "stall", "converged", "progress", "cancel". */
const char *sj_opt_stop_name(SjOptStop stop);

typedef struct SjOptOptions {
    int dim;                  /* number of parameters, >= 1 */
    const double *lower;      /* box, dim values each; finite, lower <= upper */
    const double *upper;
    const double *x0;         /* start point, or NULL for the box centre (clamped into the box) */
    int ncon;                 /* number of constraints (0 .. SJ_MAX_CONSTRAINTS) */
    const SjConstraint *con;  /* their declarations */
    const char *method;       /* NULL or "adaptive", "nlopt:NAME" or "pagmo:NAME" */
    uint64_t seed;
    int threads;              /* 0: the core count */
    int batch;                /* adaptive: points per batch (0: 8); results never depend on threads */
    long max_evals;           /* > 0; 0 means 10000 */
    double max_time_s;        /* wall-time budget; 0: none */
    double target;            /* stop once a feasible point has objective <= target; NaN: none */
    long stall_evals;         /* stop after this many evaluations without a relative
                                 improvement of the best value > stall_tol; 0: never */
    double stall_tol;         /* default 1e-9 */
    SjOptProgressFn progress; /* may be NULL */
    void *progress_ud;
    long progress_every;      /* evaluations between progress calls; 0: 100 */
    SjCancelFlag *cancel;     /* polled between evaluations; may be NULL */
    double penalty_raise;     /* factor for raising penalty coefficients; 0: 10 */
    int islands;              /* pagmo: populations (0: 1) */
    int population;           /* pagmo: individuals per island (0: the algorithm's default) */
    int migrate_every;        /* pagmo: generations between migrations (0: 10) */
    int nobj;                 /* objectives: 0 or 1; 2 or 3 for a multi-objective pagmo method
                                 (nsga2, moead, nspso), which returns a Pareto front */
    const char *polish;       /* NULL, or a local NLopt method ("nlopt:LN_BOBYQA") run from
                                 the best point after the method, inside max_evals */
    long polish_evals;        /* evaluations kept for the polish; 0: a fifth of max_evals */
} SjOptOptions;

/* Fills the defaults (everything zero, method "adaptive", target NaN,
 * stall_tol 1e-9). */
void sj_opt_options_init(SjOptOptions *o);

typedef struct SjOptHistory {
    long eval;        /* evaluation count at which the best improved */
    double value;     /* best composite value then */
    double objective; /* its objective */
    double wall_s;    /* wall time since the start of the run */
} SjOptHistory;

/* Owned by the caller; release with sj_opt_result_free. */
typedef struct SjOptResult {
    int dim, ncon;
    double *x;           /* best point (dim) */
    double value;        /* composite at x with the final coefficients (HUGE_VAL if every
                            evaluation failed) */
    double objective;    /* Phi(x) */
    double *constraints; /* values at x (ncon) */
    int *holds;          /* whether each holds to its epsilon (ncon) */
    double *penalty_k;   /* final penalty coefficients (ncon) */
    int feasible;        /* all hold */
    int found;           /* at least one evaluation succeeded */
    long evals;          /* evaluations made (including any discarded by a stop) */
    long failed_evals;
    double wall_s;
    SjOptStop stop;
    int restarts;
    int threads;         /* threads used */
    uint64_t seed;
    char method[48];     /* canonical name: "adaptive", "nlopt:LN_SBPLX", "pagmo:cmaes", with
                            "+nlopt:LN_BOBYQA" for a polish */
    long polish_at;      /* evaluations when the polish started (0: none) */
    long n_history;
    SjOptHistory *history;
    /* multi-objective runs: the non-dominated feasible points evaluated
     * (in the order found), at most SJ_OPT_MAX_FRONT */
    int nobj;
    int nfront;
    double *front_x;   /* nfront x dim */
    double *front_obj; /* nfront x nobj, the objectives as minimised */
    double *front_c;   /* nfront x ncon */
} SjOptResult;

#define SJ_OPT_MAX_FRONT 200
#define SJ_OPT_MAX_OBJECTIVES 3

/* Runs the minimisation. Returns SJ_OK whenever a run took place, whatever
 * stopped it (res->stop says what; a cancelled or interrupted run keeps the
 * best point so far); SJ_EINVAL for bad options (the message names the
 * field and value: "opts.dim: must be >= 1 (got 0)"), SJ_ENOMEM. On error
 * res is left empty (safe to free). */
int sj_optimize(const SjOptOptions *o, SjOptEvalFn eval, void *ud, SjOptResult *res,
                SjErr *err);

/* Releases the arrays of a result; accepts a zeroed or freed result. */
void sj_opt_result_free(SjOptResult *res);

/* Number of online cores (>= 1). */
int sj_opt_default_threads(void);

/* Checks a method name without running: SJ_OK, or SJ_EINVAL with the
 * known names in the message. */
int sj_opt_method_check(const char *method, SjErr *err);

/* 1 when skipjet was built with pagmo (the pagmo:NAME methods). */
int sj_opt_pagmo_available(void);

/* The pagmo algorithm names, comma-separated ("" without pagmo). */
const char *sj_opt_pagmo_names(void);

/* The i-th method name sj_opt_method_check accepts (i from 0): "adaptive",
 * then "nlopt:NAME" for every derivative-free algorithm of this NLopt, then
 * "pagmo:NAME" when built with pagmo. Writes it to buf and returns 1, or
 * returns 0 past the last. For the TUI's completion. */
int sj_opt_method_name(int i, char *buf, size_t n);

#endif

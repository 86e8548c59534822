/* Shared bookkeeping of one minimisation run (minimize.c) used by the
 * methods (adaptive.c, nlopt_method.c). Not a public header.
 *
 * Every evaluation is "recorded" in a fixed order by the thread that owns
 * the run: the best point, the best feasible point, the history, the
 * progress calls and the stop tests only ever see that order, which is
 * what makes a seeded run reproducible. */
#ifndef SJ_OPTIM_INTERNAL_H
#define SJ_OPTIM_INTERNAL_H

#include "minimize.h"
#include "penalty.h"

/* A stored point: x, its objective, constraints and composite value. */
typedef struct SjOptPoint {
    double *x;
    double *c;
    double obj;
    double val; /* composite with the current coefficients; HUGE_VAL when failed */
    int ok;     /* evaluation succeeded */
} SjOptPoint;

typedef struct SjOptRun {
    const SjOptOptions *o;
    SjOptEvalFn eval;
    void *ud;
    int dim, ncon;
    const double *lo, *hi;
    SjPenalty pen;
    long max_evals;
    long progress_every;
    double t_start;

    long evals;  /* recorded evaluations */
    long failed;
    long made;   /* evaluations made (>= evals: a stop may discard part of a batch) */
    int restarts;
    int threads;

    SjOptPoint best;      /* lowest composite */
    SjOptPoint feas;      /* lowest composite among feasible points */
    int have_best, have_feas;

    double stall_ref;     /* best value at the last significant improvement */
    long stall_at;        /* evaluation count then */
    long next_progress;
    SjOptStop stop;

    SjOptHistory *hist;
    long nhist, caphist;
    int nomem;

    double nlopt_step0;       /* NLopt's first step, fraction of the box (0: 0.1) */
    int nobj;                 /* 1, or 2..3 for a multi-objective run */
    int nfront;               /* its front, filled by the method (malloc'd, moved to the result) */
    double *front_x, *front_obj, *front_c;
} SjOptRun;


/* Allocates x (dim) and c (ncon) of a point; 0 or SJ_ENOMEM. */
int sj_optpoint_alloc(SjOptPoint *pt, int dim, int ncon);
void sj_optpoint_free(SjOptPoint *pt);
void sj_optpoint_copy(SjOptPoint *dst, const SjOptPoint *src, int dim, int ncon);

/* Composite of a stored point with the current coefficients. */
double sj_optrun_value(const SjOptRun *r, double obj, const double *c, int ok);

/* Records one evaluation (status rc from the callback, objective, values)
 * and returns its composite value (HUGE_VAL for a failure). Updates the
 * best points and history, calls the progress callback when due, and sets
 * r->stop for a target, progress or stall stop. */
double sj_optrun_record(SjOptRun *r, const double *x, int rc, double obj, const double *c);

/* Budget tests between evaluations: evals, time, cancel. Sets and returns
 * r->stop (SJ_STOP_NONE to go on). */
SjOptStop sj_optrun_check(SjOptRun *r);

/* Evaluations still allowed. */
long sj_optrun_remaining(const SjOptRun *r);

/* Raises the coefficients of the constraints that do not hold at the best
 * point and rescores the stored best points; returns how many changed. */
int sj_optrun_raise(SjOptRun *r);

/* Clamps x into the box, in place. */
void sj_optrun_clamp(const SjOptRun *r, double *x);

/* The methods, started at x0 (inside the box). They return SJ_OK or a
 * negative error with err set. */
int sj_opt_adaptive(SjOptRun *r, const double *x0, SjErr *err);
int sj_opt_nlopt(SjOptRun *r, const double *x0, const char *name, SjErr *err);

/* NLopt algorithm name check ("LN_SBPLX", any case); SJ_OK or SJ_EINVAL.
 * When canon is not NULL it receives the upper-case name (size >= 32). */
int sj_opt_nlopt_check(const char *name, char *canon, SjErr *err);
/* The i-th NLopt algorithm sj_opt_nlopt_check accepts ("LN_SBPLX"), or NULL past the last. */
const char *sj_opt_nlopt_name(int i);

#endif

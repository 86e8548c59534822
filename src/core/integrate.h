/* ODE integration for skipjet, in the layers of GSL's odeiv2: a system
 * (right-hand side), a stepper type (one step of a method), step control
 * (adaptive methods), events (root functions g(t, y) with a direction) and
 * a driver (sj_ode_evolve) that composes them.
 *
 * Methods: rk2 (Heun's method, the explicit trapezoidal rule: the paper's
 * constant-step second-order Runge-Kutta), rk4 (classical, constant step),
 * dopri5 (Dormand-Prince 5(4), adaptive, FSAL), dop853 (Dormand-Prince
 * 8(5,3) as Hairer wrote it, adaptive, FSAL). Every method keeps the
 * derivative at the end of each step, so each step has a cubic Hermite
 * dense output at no extra cost; events and output rows use it.
 *
 * Time events (engine switch instants) are the caller's: evolve() lands
 * exactly on t_stop, shortening the step that would cross it. State events
 * are located by root finding on the dense output and, when terminal,
 * refined with real steps until |g| <= gtol. */
#ifndef SJ_INTEGRATE_H
#define SJ_INTEGRATE_H

#include <stdatomic.h>

#include "sj_error.h"

#define SJ_ODE_MAXDIM 16
#define SJ_ODE_MAXEV 24

typedef int (*SjRhs)(double t, const double *y, double *dydt, void *ud);

/* A stepper's stages of its last step and the coefficients of its dense
 * output (SjStepType.dense). */
#define SJ_STEP_MAXSTAGES 16
typedef struct SjStepWork {
    double k[SJ_STEP_MAXSTAGES][SJ_ODE_MAXDIM];
    double coef[8][SJ_ODE_MAXDIM];
} SjStepWork;

typedef struct SjStepType {
    const char *name;
    int order;    /* order of the solution */
    int adaptive; /* has an embedded error estimate */
    int err_order; /* adaptive: the error estimate scales as h^err_order */
    int nerr;      /* vectors in the estimate: 1, or 2 (DOP853's 5th- and 3rd-order ones) */
    /* One step from (t, y) with f0 = f(t, y); writes y1, f1 = f(t+h, y1)
     * and, for adaptive types, the error estimate yerr (nerr * n values);
     * the stages go to w (may be NULL) for the dense output. Returns 0 or
     * the first non-zero return of f. */
    int (*step)(SjRhs f, void *ud, int n, double t, const double *y, const double *f0, double h,
                double *y1, double *f1, double *yerr, SjStepWork *w, long *nrhs);
    /* The method's own dense output of the step whose stages are in w
     * (NULL: the cubic Hermite of the step's ends): dense() prepares
     * w->coef (DOP853 makes 3 more stages, counted in *nrhs), dense_at()
     * gives y at t0 + theta h, theta in [0, 1]. */
    int (*dense)(SjRhs f, void *ud, int n, double t, const double *y, double h, const double *y1,
                 const double *f1, SjStepWork *w, long *nrhs);
    void (*dense_at)(int n, const SjStepWork *w, const double *y0, double theta, double *y);
} SjStepType;

extern const SjStepType sj_step_rk2;
extern const SjStepType sj_step_rk4;
extern const SjStepType sj_step_dopri5;
extern const SjStepType sj_step_dop853;

/* Event functions, evaluated together: g[k] = g_k(t, y). The caller owns
 * the table and may switch events on and off between calls of evolve(). */
typedef struct SjEvents {
    int n;
    void (*eval)(double t, const double *y, double *g, void *ud);
    /* Optional: only the nk events ks[0..nk-1] into g[ks[j]] (the active
     * ones at a step's end, one event while its root is located); the
     * others in g are left as they are. NULL: eval gives them all. */
    void (*eval_some)(double t, const double *y, double *g, const int *ks, int nk, void *ud);
    /* +1: rising only, -1: falling only, 0: both. An event with a
     * direction that is exactly 0 where the integration (re)starts counts
     * as on the side it leaves by that direction, so it fires at once if
     * it moves that way. */
    int direction[SJ_ODE_MAXEV];
    int terminal[SJ_ODE_MAXEV];  /* 1: evolve() stops at the root and returns it */
    int active[SJ_ODE_MAXEV];    /* 0: ignored */
    double gtol[SJ_ODE_MAXEV];   /* terminal roots are refined until |g| <= gtol */
    /* 1: the right-hand side has a kink at the roots of this (non-terminal)
     * event; an adaptive method's step that would cross one ends there
     * instead (located on the candidate step's dense output) and the next
     * starts from it, so no step straddles a kink: the error control does
     * not reject steps for it and the method keeps its order. Constant-step
     * methods keep their grid. */
    int cut[SJ_ODE_MAXEV];
    /* Non-terminal roots, in time order: reported with the dense-output
     * state and the crossing's direction (+1 rising, -1 falling);
     * integration goes on. */
    void (*report)(int k, double t, const double *y, int dir, void *ud);
    void *ud; /* passed to eval and report */
} SjEvents;

/* Called after every accepted step with the step's two ends and their
 * derivatives (for dense output). Returns 0 to go on, or an SJ_E* code
 * that stops evolve() after the step (evolve() returns it). */
typedef int (*SjStepHook)(void *ud, double t0, const double *y0, const double *f0, double t1,
                          const double *y1, const double *f1);

/* What an integration needs besides its right-hand side. */
typedef struct SjOdeSpec {
    const SjStepType *type;
    int n;                /* dimension, <= SJ_ODE_MAXDIM */
    double h;             /* fixed step, or the adaptive method's first step (0: automatic) */
    double h_max;         /* 0: no limit */
    double rtol, atol;    /* adaptive error control */
    double pi_beta;       /* PI step control's weight of the last error (0: plain control) */
    const double *scale;  /* component i tolerance: atol*scale[i] + rtol*|y_i|; NULL: all 1 */
    long max_steps;       /* 0: 10 000 000 */
    SjEvents *events;     /* may be NULL */
    SjStepHook hook;      /* may be NULL */
    void *hook_ud;
    atomic_int *cancel;   /* may be NULL; non-zero stops with SJ_EINTR */
} SjOdeSpec;

/* The work of an integration, by cause. */
typedef struct SjOdeStats {
    long steps;    /* accepted */
    long rejected; /* by error control */
    long rhs;      /* right-hand side calls, the sum of: */
    long rhs_steps;    /* stages of the steps error control accepted */
    long rhs_rejected; /* stages of the steps it rejected */
    long rhs_restart;  /* the derivative where the integration (re)starts */
    long rhs_first;    /* the estimate of an adaptive method's first step */
    long rhs_roots;    /* real steps to terminal roots */
    long rhs_cut;      /* stages of candidate steps shortened to end at a kink */
    long rhs_dense;    /* stages of dense outputs (DOP853's extension, for roots) */
    /* accepted steps by what set their length: */
    long steps_control; /* error control (a constant step for rk2, rk4) */
    long steps_hmax;    /* h_max */
    long steps_landing; /* landing on t_stop */
    long steps_root;    /* a terminal root */
    long steps_cut;     /* a kink of the right-hand side (a cut event) */
} SjOdeStats;

/* An integration in progress: its state between calls of evolve() (the
 * step size, the derivative at the current point, the events' signs). */
typedef struct SjOde SjOde;

enum { SJ_ODE_REACHED = 1, SJ_ODE_EVENT = 2 };

/* A new integration of dy/dt = f(t, y; ud); NULL when out of memory. */
SjOde *sj_ode_new(const SjOdeSpec *spec, SjRhs f, void *ud);
void sj_ode_free(SjOde *d);

/* Forget cached derivatives and event signs: call after the right-hand
 * side changes discontinuously (engine switched) or y was modified. */
void sj_ode_reset(SjOde *d);

/* Another right-hand side from now on (and sj_ode_reset). */
void sj_ode_set_rhs(SjOde *d, SjRhs f, void *ud);

/* Advances (*t, y) towards t_stop. Returns SJ_ODE_REACHED with *t == t_stop
 * exactly, SJ_ODE_EVENT with *event and *dir (its crossing's direction;
 * dir may be NULL) set and (*t, y) at the root of a terminal event (within
 * its gtol, on either side), or a negative SJ_E* code (y and *t then hold the last
 * good step): SJ_EMAXSTEPS, SJ_ENONFINITE, SJ_ESTEP, SJ_EUSER, SJ_EINTR,
 * or the step hook's. */
int sj_ode_evolve(SjOde *d, double *t, double *y, double t_stop, int *event, int *dir);

SjOdeStats sj_ode_stats(const SjOde *d);

/* Cubic Hermite interpolation of one step, at t in [t0, t1]. */
void sj_hermite(int n, double t0, const double *y0, const double *f0, double t1, const double *y1,
                const double *f1, double t, double *y);

#endif

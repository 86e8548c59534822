/* Multi-objective schedule optimisation (schedule_opt.h): objectives that
 * are summary quantities with a sense, and the Pareto front of a run with
 * its summaries, schedules, hypervolume and knee. Pure core. */
#ifndef SJ_SCHEDULE_FRONT_H
#define SJ_SCHEDULE_FRONT_H

#include "flight.h"
#include "minimize.h"
#include "param.h"

/* one objective: a summary quantity (trajectory.h) to maximise or minimise */
typedef struct SjSchedObjQty {
    int qty;      /* the quantity: sj_summary_find("range") */
    int maximise; /* 1: larger is better (range); 0: smaller (Q, q_max, fuel_used) */
} SjSchedObjQty;

/* The objective the minimiser sees for a quantity value v: positive, and
 * monotone in v (smaller is better), so dominance is the same as in the
 * quantities: scale / v to maximise, v / scale to minimise, scale being
 * the quantity in the start flight (1 when that is not positive). */
double sj_sched_obj_phi(const SjSchedObjQty *q, double v, double scale);

typedef struct SjSchedFront {
    int nobj;
    SjSchedObjQty obj[SJ_OPT_MAX_OBJECTIVES];
    int n;                 /* points, non-dominated in the re-flown values */
    int dim;
    double *x;             /* n x dim parameters */
    double *values;        /* n x nobj quantities of the re-flown flights, SI */
    SjSummary *summary;    /* n */
    SjSchedule *schedule;  /* n, direct on/off times */
    double ref[SJ_OPT_MAX_OBJECTIVES]; /* reference point, SI */
    int ref_given;         /* from the options (else: the front's worst plus a tenth of its
                              extent in each objective) */
    double hypervolume;    /* of the front against ref, in the product of the units
                              (m x J/m^2 for range and Q) */
    int knee;              /* index of the knee point (sj_front_knee), -1 if n = 0 */
} SjSchedFront;

/* Flies every front point of opt (sc's own settings, no rows), keeps those
 * that stay non-dominated, then the hypervolume against ref (NULL: the
 * default) and the knee. SJ_EINVAL naming opts.ref when no point
 * dominates a given ref. */
int sj_sched_front_build(const SjScenario *sc, const SjParam *p, const SjOptResult *opt,
                         int nobj, const SjSchedObjQty *obj, const double *ref,
                         SjSchedFront *f, SjErr *err);

void sj_sched_front_free(SjSchedFront *f);

#endif

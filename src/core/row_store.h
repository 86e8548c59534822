/* What a trajectory's rows are made from (trajectory.h: rows on demand):
 * the flight's knots in the order it passed them, and the model each was
 * flown under. A knot is
 *   ROW   a row at exactly (t, y): the start, an engine switch, the end
 *         (the state after the switch: a second row at one instant
 *         replaces the first);
 *   FROM  the start (t, y, y') of the steps that follow (after an event
 *         changed the state or the model);
 *   STEP  the end (t, y, y') of an accepted step from the knot before:
 *         the rows at output.dt inside it come from the cubic Hermite of
 *         its ends, as they would have during the flight.
 * The flight appends knots (flight.c), flight_rows.c makes the rows. Only
 * the core sees this. */
#ifndef SJ_ROW_STORE_H
#define SJ_ROW_STORE_H

#include "dynamics.h"
#include "scenario.h"
#include "trajectory.h"

enum { SJ_KNOT_ROW, SJ_KNOT_FROM, SJ_KNOT_STEP };

/* The model a row is computed under: what of the flight's dynamics its
 * forces depend on. */
typedef struct SjRowModel {
    SjEngineMode engine;
    int lift_on, cruise;
    double throttle, cruise_H, cruise_V;
    double booster_thrust_N, booster_flow_kgs;
    double slide_M; /* > 0: held at this Mach number (flight_slide.c) */
} SjRowModel;

typedef struct SjRowStore {
    /* the flight's settings the rows need (the Isp model, the vehicle,
     * the models' columns) */
    __typeof__(((SjScenario *)0)->vehicle) vehicle;
    __typeof__(((SjScenario *)0)->engine) engine;
    __typeof__(((SjScenario *)0)->earth) earth; /* the 3-DOF model's settings (its columns) */
    long max_rows;
    int ny, stride;        /* state components; doubles a knot: t, y[ny], y'[ny] */
    double out_t0, out_dt; /* rows at out_t0 + k out_dt (k >= 1) inside steps; out_dt 0: none */
    long out_rows;         /* the rows at output.dt the flight passed (the count the rows will have) */
    size_t nk, kcap;
    double *knot;          /* nk knots of stride doubles */
    unsigned *meta;        /* kind | model << 2 */
    size_t nm, mcap;
    SjRowModel *model;
    size_t last_state;     /* the last FROM or STEP knot + 1; 0: none yet */
} SjRowStore;

/* The store of tr for a flight of sc with ny components, emptied (made on
 * first use, buffers kept); NULL when out of memory. */
SjRowStore *sj_rows_begin(SjTrajectory *tr, const SjScenario *sc, int ny);

void sj_rows_free(SjRowStore *st);

/* Room for cap rows in every column tr holds (trajectory.c). */
int sj_traj_reserve(SjTrajectory *tr, size_t cap);

/* The Isp model and the dynamics' fixed parts (aero, ramjet) of a flight
 * of sc, with its aerodynamic tables in aero when it has any: the flight
 * and its rows make them alike (flight_rows.c). */
int sj_flight_dynamics(const SjScenario *sc, SjIspModel *isp, SjAeroTables *aero, SjDynamics *dyn, SjErr *err);

/* Appends a knot of kind at (t, y, f) flown under m (f: NULL for a ROW);
 * SJ_ENOMEM on failure. */
int sj_rows_knot(SjRowStore *st, int kind, double t, const double *y, const double *f, const SjRowModel *m);

/* The step (t0, y0, f0) to (t1, y1, f1) was accepted under m: a STEP knot,
 * after a FROM when the step does not start where the last one ended. */
int sj_rows_step(SjRowStore *st, double t0, const double *y0, const double *f0, double t1, const double *y1,
                 const double *f1, const SjRowModel *m);

/* The rows' instants at output.dt in the step (t0, t1]: how many, from
 * the next one's index *k (moved past them), by the same arithmetic the
 * rows are made with (flight_rows.c). */
long sj_rows_passed(const SjRowStore *st, double t0, double t1, long *k);

#endif

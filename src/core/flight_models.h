/* The models a flight may carry besides the paper's, as the flight driver
 * (flight.c) sees them: state components after the planar six, their
 * right-hand side around the dynamics', their columns and their summary
 * quantities. With none asked for (the defaults) the flight is exactly the
 * paper's: six components, the dynamics' own right-hand side, the sixteen
 * columns.
 *
 *   nose heating (vehicle.nose_radius > 0): the stagnation-point heat load
 *   as one more component. It rides along: its error scale is infinite, so
 *   it never shapes a step and the flight's other numbers are those
 *   without it, bit for bit; the steps the flight takes integrate it to
 *   their order.
 *
 *   3-DOF over the sphere (earth.track, earth.rotation, vehicle.bank != 0;
 *   dynamics_rotating.h): the position's and the velocity's directions as
 *   six more components, the rotating model's right-hand side in free flight
 *   (a cruise flies its great circle). Without rotation and bank they do
 *   not act back on the planar six and ride along like the nose load; with
 *   either they do, and shape the steps. */
#ifndef SJ_FLIGHT_MODELS_H
#define SJ_FLIGHT_MODELS_H

#include "dynamics.h"
#include "dynamics_rotating.h"
#include "integrate.h"
#include "scenario.h"
#include "trajectory.h"

typedef struct SjFlightModels {
    int ny;             /* the integrator's dimension, SJ_NY and the models' components */
    unsigned models;    /* SJ_MODEL_* */
    unsigned cols;      /* the trajectory's columns */
    /* nose heating */
    int i_qn;           /* component of the nose heat load; -1: no nose model */
    double nose_factor; /* k / sqrt(R_n) */
    double emissivity;
    double qn_basic;    /* the heat load at the basic segment's start */
    /* 3-DOF over the sphere: rot.iu = -1 without it */
    SjRotating rot;
    int coupled;        /* rotation or bank: the directions act on the flight */
    double lat0, lon0, azimuth;
    double u_basic[3];  /* where the basic segment starts */
    /* the dynamics' right-hand side this one wraps */
    SjRhs inner;
    SjDynamics *dyn;
} SjFlightModels;

/* The models beyond the paper's that sc asks for (SJ_MODEL_*). */
unsigned sj_models_of(const SjScenario *sc);

/* The models sc asks for; dyn is the flight's dynamics (with its cache). */
void sj_models_init(SjFlightModels *m, const SjScenario *sc, SjDynamics *dyn);

/* Error scales of the models' components (scale[SJ_NY .. ny-1]). */
void sj_models_scale(const SjFlightModels *m, double *scale);

/* The right-hand side to integrate for the dynamics' inner one
 * (sj_dyn_rhs, sj_cruise_rhs), with the user data to pass it: inner
 * itself when no model adds a component. */
SjRhs sj_models_rhs(SjFlightModels *m, SjRhs inner, void **ud);

/* The models' components at the flight's start. */
void sj_models_start(const SjFlightModels *m, double *y);

/* The basic segment starts at y: the after-boost integrals start here. */
void sj_models_basic(SjFlightModels *m, const double *y);

/* The basic segment starts at t: a scheduled bank's clock starts. */
void sj_models_basic_start(SjFlightModels *m, double t);

/* The models' columns of a row at y (speed V) with the forces f. */
void sj_models_row(const SjFlightModels *m, const double *y, double V, const SjForces *f, double *row);

/* After-boost extremes of the models' quantities at y. */
void sj_models_track(const SjFlightModels *m, double V, const SjForces *f, SjSummary *s);

/* The models' totals from the end state y. */
void sj_models_finish(const SjFlightModels *m, const double *y, SjSummary *s);

#endif

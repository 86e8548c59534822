/* Internal to the flight driver, not installed: the state of one flight
 * (Flight), shared by the driver and its phases (flight.c) and the flight's
 * event functions (flight_events.c), and what each of the two files offers
 * the other. */
#ifndef SJ_FLIGHT_INTERNAL_H
#define SJ_FLIGHT_INTERNAL_H

#include "dynamics.h"
#include "flight_models.h"
#include "flight_slide.h"
#include "integrate.h"
#include "isp.h"
#include "scenario.h"
#include "trajectory.h"

/* Event functions of a flight (indices into SjEvents). */
enum {
    E_GROUND,   /* H = 0, falling: impact */
    E_THETA0,   /* theta = 0: apogee (falling) / perigee (rising) */
    E_VMIN,     /* V = V_min, falling */
    E_THMAX,    /* theta = +theta_max, rising */
    E_THMIN,    /* theta = -theta_max, falling */
    E_FUEL,     /* m = fuel-out mass, falling */
    E_GUIDE,    /* V = guide speed, rising: leaves the launch guide */
    E_ENV_MLO, E_ENV_MHI, E_ENV_HLO, E_ENV_HHI, /* Isp table edges */
    /* kinks of the right-hand side where steps end (cut events): the
     * atmosphere's layer bases (the density's slope jumps there), and the
     * bilinear table's inner grid lines, a scheduled bank's nodes */
    E_KINK_AIR, E_KINK_M, E_KINK_H, E_KINK_BANK,
    /* sliding along the top Mach edge (cutoff policy, flight_slide.c):
     * the share of full throttle that holds M reaches 1 (the engine
     * cannot: the flight leaves inwards) or 0 (even unpowered M rises:
     * it leaves outwards) */
    E_SLIDE_IN, E_SLIDE_OUT,
    E_COUNT
};

/* Fuel is resolved to this: the fuel-out event's tolerance. Less fuel
 * than this, or less than a subtraction from the mass can see, is none. */
#define FUEL_RESOLUTION_KG 1e-10

/* The air at the last step's end, for the next step's extremes
 * (flight_track.c). */
typedef struct SjTrackEnd {
    int valid;
    double H, rho, inv_a;
} SjTrackEnd;

typedef enum { PH_BOOST, PH_COAST, PH_HYBRID, PH_BASIC, PH_DESCENT, PH_DONE } Phase;

typedef struct Flight {
    const SjScenario *sc;
    SjTrajectory *tr;
    SjSummary *s;
    SjDynamics dyn;
    SjFlightModels mod;   /* the models beyond the paper's (components, columns) */
    SjOde *ode;
    SjEvents ev;
    const SjIspModel *isp;
    Phase phase;
    int cruise;
    double t_limit;       /* absolute t_max */
    double t_burnout;     /* booster burn-out (absolute) */
    double m_fuel_out;    /* mass at which the running ramjet's fuel is spent */
    int bi;               /* skip: index of the next/current burn */
    int engine_on;        /* ramjet on in the basic segment */
    int after_boost;
    double Q_basic;       /* Q at the basic segment's start */
    double m_basic;
    /* rows: the knots they are made from (row_store.h) */
    int rows;
    struct SjRowStore *st;
    double out_t0, out_dt;
    long out_k;
    SjTrackEnd track_end;
    /* envelope */
    int env_out, env_entered;
    double env_t, env_enter_t;
    /* sliding along the top Mach edge: the edge, the flight's own
     * right-hand side (the slide's wraps it), and the share of full
     * throttle at the slide's last call and its state */
    int slide, slide_have;
    double slide_M, slide_a, slide_y[SJ_ODE_MAXDIM];
    SjRhs slide_f;
    void *slide_ud;
    int error;
    atomic_int *cancel;
} Flight;

/* {==== flight.c ====} */

/* An event of kind at (t, y) into the trajectory's event list. */
void sj_flight_add_event(Flight *F, SjEventKind kind, double t, const double *y);

/* The ramjet's envelope extremes take in the state (M, H). */
void sj_flight_track_envelope(Flight *F, double M, double H);

/* {==== flight_track.c ====} */

/* The summary's extremes take in the step's dense output between its
 * ends (force1: the forces at y1). */
void sj_flight_track_step(Flight *F, double t0, const double *y0, const double *f0, double t1, const double *y1,
                          const double *f1, const SjForces *force1);

/* {==== flight_slide.c ====} */

/* The running ramjet at the top Mach edge at (t, y) slides along it when
 * the powered field leaves the table and the unpowered one returns (the
 * share is inside (0, 1)): the slide's right-hand side and events then
 * take over; returns 1, else 0 (nothing changed). */
int sj_slide_begin(Flight *F, double t, const double *y);

/* The slide is over: the flight's own right-hand side and events again. */
void sj_slide_end(Flight *F);

/* The unclamped share at (t, y) while sliding. */
double sj_slide_share(Flight *F, double t, const double *y);

/* {==== flight_events.c ====} */

/* The event table of F (F->ev): evaluation, report, directions,
 * tolerances; only impact and the air's kinks active. */
void sj_flight_setup_events(Flight *F);

/* The ramjet's envelope state at t after a change of the engine (running:
 * the ramjet runs now) or at the root of an edge's event (edge >= 0:
 * E_ENV_MLO + edge, crossed in direction dir; else edge = -1, dir = 0). */
void sj_flight_envelope_update(Flight *F, double t, const double *y, int running, int edge, int dir);

#endif

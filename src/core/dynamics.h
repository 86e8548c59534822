/* Equations of motion in the vertical plane over a spherical Earth, the
 * paper's (1)-(3) with alpha = phi_eng = 0 (thrust along the velocity):
 *   m dV/dt       = P - X - m g sin(theta)
 *   m V dtheta/dt = Y - m g cos(theta) + m V^2 cos(theta) / (R + H)
 *   dL/dt = V cos(theta) R / (R + H),   dH/dt = V sin(theta)
 *   dm/dt = -G,                        dQ/dt = rho V^3 / 2
 * P thrust, X drag, Y = K X lift, G fuel flow, Q the heat-load bound.
 * Constant-parameter cruise has its own right-hand side: H, V, theta fixed,
 * lift = weight less the centripetal relief, thrust = drag. */
#ifndef SJ_DYNAMICS_H
#define SJ_DYNAMICS_H

#include "aero.h"
#include "isp.h"
#include "ramjet.h"

enum { SJ_Y_L, SJ_Y_H, SJ_Y_V, SJ_Y_TH, SJ_Y_M, SJ_Y_Q, SJ_NY };

typedef enum { SJ_ENG_OFF, SJ_ENG_RAMJET, SJ_ENG_BOOSTER } SjEngineMode;

typedef struct SjForces SjForces;

typedef struct SjDynamics {
    SjAero aero;
    SjRamjet ramjet;      /* ramjet.isp points at the caller's model */
    double booster_thrust_N, booster_flow_kgs;
    SjEngineMode engine;
    double throttle;      /* ramjet throttle in skip flight (1: flow follows air flow) */
    int lift_on;
    int hold_theta;       /* launch guide: dtheta/dt = 0 */
    double cruise_H, cruise_V; /* cruise RHS */
    /* The right-hand side remembers the forces of its last call, which
     * every stepper makes at the step's end: the flight driver reads them
     * there (sj_dyn_cached) instead of computing them again. NULL: no
     * memory. */
    struct SjDynCache *cache;
} SjDynamics;

/* Everything the views show at one state: derived quantities. */
struct SjForces {
    double rho, M, q, g;
    double P, X, Y, G;
    double heat_rate; /* rho V^3 / 2, W/m^2 */
    double tau;       /* throttle in use (cruise: the required one, may exceed 1) */
    int outside;      /* the ramjet runs outside its Isp table */
};

typedef struct SjDynCache SjDynCache;

/* The memory of the right-hand side's last call; NULL when out of memory. */
SjDynCache *sj_dyn_cache_new(void);
void sj_dyn_cache_free(SjDynCache *c);

/* The forces of the right-hand side's last call when that call was at y
 * under the current model, else NULL. */
const SjForces *sj_dyn_cached(const SjDynamics *d, const double *y);

/* The model changed (engine, lift, cruise): the remembered forces go. */
void sj_dyn_forget(SjDynamics *d);

/* The forces at y for the model d describes (cruise or free flight), from
 * the right-hand side's last call when that was at y. */
void sj_dyn_forces_at(const SjDynamics *d, int cruise, const double *y, SjForces *f);

/* The flight condition alone at y (cruise: at the cruise's H, V): rho, M,
 * q, g and heat_rate as the forces have them; the rest of f is not set. */
void sj_dyn_condition_at(const SjDynamics *d, int cruise, const double *y, SjForces *f);

void sj_dyn_forces(const SjDynamics *d, const double *y, SjForces *f);
int sj_dyn_rhs(double t, const double *y, double *dydt, void *ud);

/* Cruise at fixed (H, V): forces at mass y[SJ_Y_M]; the throttle is the
 * one that makes thrust equal drag (f->tau, may exceed 1). Where the Isp is
 * zero (the cutoff policy outside the table) G and tau are infinite: the
 * flight driver then flies no cruise. */
void sj_cruise_forces(const SjDynamics *d, const double *y, SjForces *f);
int sj_cruise_rhs(double t, const double *y, double *dydt, void *ud);

#endif

/* A scenario: everything a flight needs, in SI units with angles in
 * radians (the Lua binding converts degrees at the interface). A plain
 * value type: copy it freely (the optimiser keeps one per thread). */
#ifndef SJ_SCENARIO_H
#define SJ_SCENARIO_H

#include "isp.h"
#include "schedule.h"
#include "sj_error.h"

typedef enum { SJ_MODE_SKIP, SJ_MODE_CRUISE, SJ_MODE_GLIDE } SjMode;
typedef enum { SJ_BOOST_NONE, SJ_BOOST_SOLID, SJ_BOOST_HYBRID } SjBoostKind;
typedef enum { SJ_METHOD_RK2, SJ_METHOD_RK4, SJ_METHOD_DOPRI5 } SjMethod;

typedef struct SjScenario {
    char name[64];
    struct {
        double mass;     /* kg, at the start of the flight (launch mass with a boost) */
        double fuel;     /* kg, ramjet fuel for the basic segment */
        double diameter; /* m */
        double cx;       /* drag coefficient */
        double K;        /* lift-to-drag ratio */
    } vehicle;
    struct {
        SjIspSource isp;      /* table | fit | constant */
        double isp_const;     /* m/s, when isp = constant */
        SjInterp interp;      /* cubic | linear */
        SjEnvelope envelope;  /* extrapolate | clamp | cutoff */
        double L0;            /* stoichiometric ratio, kerosene 14.7 */
        double alpha;         /* excess-air coefficient */
        double capture;       /* m^2 capture area; 0 means the mid-section S */
        int has_table;        /* 1: use `table` instead of the paper's Table 1 */
        SjIspTable table;
    } engine;
    struct {
        SjBoostKind kind;
        double fuel;         /* kg, booster propellant */
        double theta0;       /* rad, launch angle */
        double thrust_ratio; /* booster thrust / launch weight */
        double isp;          /* m/s, booster */
        double delay;        /* s, burn-out to intake opening (hybrid) */
        double ramjet_fuel;  /* kg, ramjet fuel burnt during a hybrid boost */
        double guide_speed;  /* m/s, theta held at theta0 below this speed */
        double dry_mass;     /* kg, booster case dropped at burn-out */
        int lift;            /* 1: lift during the boost (default 0: gravity turn) */
    } boost;
    struct {
        double H, V, theta, L, t; /* m, m/s, rad, m, s */
    } start;
    SjMode mode;
    SjSchedule schedule; /* skip mode: engine on intervals from the basic segment's start */
    struct {
        SjMethod method;
        double dt;    /* s, fixed step (rk2, rk4) or initial step (dopri5, 0 = auto) */
        double rtol;  /* dopri5 */
        double atol;  /* dopri5, scaled per component (see integrate.h) */
        double dt_max; /* s, largest step of dopri5 (0 = no limit) */
        long max_steps;
    } integrator;
    struct {
        double t_max;     /* s, flight time limit */
        double V_min;     /* m/s, after the boost */
        double theta_max; /* rad, |theta| limit after the boost */
    } stop;
    struct {
        double dt;     /* s between trajectory rows; 0: no rows (summary and events only) */
        long max_rows; /* rows at output.dt over stop.t_max are refused beyond this */
    } output;
} SjScenario;

/* The defaults of DESIGN §1: the paper's Fig. 7 case with a fixed
 * 15-burn schedule (on 85 s every 280 s from t = 0). */
void sj_scenario_default(SjScenario *sc);

/* Checks every parameter; the message names the field and its value
 * (user-facing names, angles reported in degrees). */
int sj_scenario_check(const SjScenario *sc, SjErr *err);

const char *sj_mode_name(SjMode m);
const char *sj_method_name(SjMethod m);
const char *sj_boost_name(SjBoostKind k);
const char *sj_isp_source_name(SjIspSource s);
const char *sj_interp_name(SjInterp i);
const char *sj_envelope_name(SjEnvelope e);
/* Name -> enum; return -1 when unknown. */
int sj_mode_parse(const char *s);
int sj_method_parse(const char *s);
int sj_boost_parse(const char *s);
int sj_interp_parse(const char *s);
int sj_envelope_parse(const char *s);

#endif

/* A scenario: everything a flight needs, in SI units with angles in
 * radians (the Lua binding converts degrees at the interface). A plain
 * value type: copy it freely (the optimiser keeps one per thread). */
#ifndef SJ_SCENARIO_H
#define SJ_SCENARIO_H

#include <stddef.h>

#include "bank.h"
#include "isp.h"
#include "table_grid.h"
#include "schedule.h"
#include "sj_error.h"

typedef enum { SJ_MODE_SKIP, SJ_MODE_CRUISE, SJ_MODE_GLIDE } SjMode;
typedef enum { SJ_BOOST_NONE, SJ_BOOST_SOLID, SJ_BOOST_HYBRID } SjBoostKind;
typedef enum { SJ_METHOD_RK2, SJ_METHOD_RK4, SJ_METHOD_DOPRI5, SJ_METHOD_DOP853 } SjMethod;

typedef struct SjScenario {
    char name[64];
    struct {
        double mass;     /* kg, at the start of the flight (launch mass with a boost) */
        double fuel;     /* kg, ramjet fuel for the basic segment */
        double diameter; /* m */
        double cx;       /* drag coefficient */
        double K;        /* lift-to-drag ratio */
        double nose_radius; /* m, of the nose-heating model; 0: no such model */
        double emissivity;  /* of the nose, for its radiative-equilibrium temperature */
        double bank;        /* rad, constant bank angle (positive: lift to the right) */
        SjBankSchedule bank_nodes; /* a scheduled bank instead (n > 0; bank.h) */
        /* tables replacing cx and K (has_*: given); interpolation and envelope as the Isp table's */
        int has_cx_table, has_K_table;
        SjInterp cx_interp, K_interp;
        SjEnvelope cx_envelope, K_envelope; /* extrapolate | clamp */
        SjGrid cx_table, K_table;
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
    struct {
        int track;      /* 1: three degrees of freedom over the sphere, with a ground track */
        int rotation;   /* 1: the sphere turns (Coriolis and centrifugal terms) */
        double lat0, lon0, azimuth; /* rad, where the flight starts and its heading (from north) */
    } earth;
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

/* {==== the schema: one row per field (scenario_fields.c) ====}
 *
 * Everything about a field that is not physics lives in its row: where it
 * is in SjScenario, its type, default, bounds, unit, enum names and a
 * one-line doc. sj_scenario_default, the range checks of
 * sj_scenario_check, the enum names, the Lua binding's conversions,
 * sj.fields(), tostring(sc), the TUI's editor and the field table of
 * share/doc/lua-api.md are all derived from the rows. */

typedef enum SjFieldType {
    SJ_FT_NUMBER,    /* double */
    SJ_FT_INTEGER,   /* long */
    SJ_FT_BOOLEAN,   /* int, 0 or 1 */
    SJ_FT_STRING,    /* char[size], no control characters */
    SJ_FT_ENUM,      /* int, an index into names */
    SJ_FT_ISP,       /* a name of names but the last, or a number: then the last name's
                        index, and the number (bounded by min, max) at aux */
    SJ_FT_ISP_TABLE, /* an SjIspTable; aux: its int "given" flag (absent: Table 1) */
    SJ_FT_SCHEDULE,  /* an SjSchedule (checked by sj_schedule_check) */
    SJ_FT_BANK,      /* a number (bounded by min, max; open bounds by flags), or an SjBankSchedule
                        at aux (n > 0) */
    SJ_FT_AERO_TABLE, /* an SjGrid of M or of M and H, values in [min, max]; aux: its int "given"
                         flag (absent: the constant of the field named as the path without
                         "_table") */
    SJ_FT_COUNT
} SjFieldType;

enum { /* SjField.flags */
    SJ_FF_MIN_OPEN = 1 << 0, /* min itself is out of range */
    SJ_FF_MAX_OPEN = 1 << 1, /* max itself is out of range */
    SJ_FF_INTERVAL = 1 << 2, /* messages state the whole interval, not the bound crossed */
    SJ_FF_SWITCH = 1 << 3,   /* an enum whose first name means "the group is absent"
                                (boost.kind: no boost); the group's other fields are
                                checked only when it is present */
    SJ_FF_ZERO = 1 << 4      /* 0 is allowed besides [min, max]: it means what the hint
                                says (integrator.dt_max: 0, no limit) */
};

typedef struct SjField {
    const char *path;          /* "vehicle.mass"; top-level fields have no dot */
    SjFieldType type;
    size_t offset;             /* of the member in SjScenario */
    size_t size;               /* of the member (a string's buffer) */
    size_t aux;                /* see SJ_FT_ISP, SJ_FT_ISP_TABLE, SJ_FT_AERO_TABLE */
    double def;                /* default of a number, integer or boolean (user units) */
    const char *sdef;          /* default of a string or enum (a name) */
    double min, max;           /* bounds of numbers and integers (user units) */
    unsigned flags;            /* SJ_FF_* */
    double scale;              /* core value = user value * scale (SJ_DEG for degrees) */
    const char *unit;          /* at the user interface: "kg", "deg", "-" dimensionless */
    const char *const *names;  /* enum names, NULL-terminated */
    const char *hint;          /* appended to a range message: "0: no rows" */
    const char *doc;           /* one line, for sj.fields() and lua-api.md */
} SjField;

extern const SjField sj_fields[];
extern const int sj_nfields;

/* The row of a path ("vehicle.mass", "mode"), or NULL. */
const SjField *sj_field_find(const char *path);
/* The row of key in group (group_len bytes of group; 0: top level), or NULL. */
const SjField *sj_field_lookup(const char *group, size_t group_len, const char *key);
/* The part of the path after the dot (the whole path at the top level). */
const char *sj_field_key(const SjField *f);
/* Length of the group part of the path (0 at the top level). */
size_t sj_field_group_len(const SjField *f);
/* Number of enum names (for SJ_FT_ISP: the names before the number's). */
int sj_field_nnames(const SjField *f);

/* The member of f in sc, and its value in user units. */
void *sj_field_ptr(const SjField *f, SjScenario *sc);
const void *sj_field_cptr(const SjField *f, const SjScenario *sc);

/* Sets f in sc to its default. */
void sj_field_default(const SjField *f, SjScenario *sc);

/* Is the field in use in sc (a field of an absent group is not)? */
int sj_field_active(const SjField *f, const SjScenario *sc);

/* Checks f's value in sc against its row: finite, within bounds, a known
 * enum index, a string without control characters. The message names the
 * field and the value in user units. */
int sj_field_check(const SjField *f, const SjScenario *sc, SjErr *err);

/* Checks a string for a text field (len bytes, which may hold NULs): it
 * fits the field and has no control characters. */
int sj_field_check_text(const SjField *f, const char *s, size_t len, SjErr *err);

/* The schema's defaults: the Lua binding's `sj.scenario{}` (named
 * "unnamed", an empty schedule, no boost). */
void sj_scenario_default(SjScenario *sc);

/* The paper's Fig. 7 case as share/skipjet/scenarios/fig7.lua has it: the
 * defaults, named "fig7", with 15 burns of 85 s every 280 s from t = 0. */
void sj_scenario_fig7(SjScenario *sc);

/* Checks every parameter; the message names the field and its value
 * (user-facing names, angles reported in degrees). Each field against its
 * row, then the rules between fields (fuel below the mass, ...). */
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

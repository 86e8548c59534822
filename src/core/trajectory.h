/* A flight's result: rows of state and derived quantities stored column by
 * column (SI units; theta in radians), the list of events, and the
 * summary. Owned by the caller; sj_traj_clear() keeps the buffers so one
 * trajectory can be reused across many runs (the optimiser does).
 *
 * Rows on demand: a flight keeps its accepted steps (t, y and y' at each
 * end, the cubic Hermite dense output), not rows; sj_traj_rows() makes the
 * rows from them when they are first asked for (flight_rows.c), with the
 * same values a row recorder in the flight would have (the same
 * interpolant at the same instants, the same force functions). Until then
 * n is 0 and col[] hold nothing. Memory: O(steps) until the rows are made.
 * The columns share one block (row_block.h); a freed trajectory's block
 * is kept for the next one (one spare block in the process).
 *
 * Threads: a trajectory is not shared. Making its rows writes to it, so
 * one trajectory is read or materialised by one thread at a time (the
 * optimiser's and the batch engine's workers each fly their own). */
#ifndef SJ_TRAJECTORY_H
#define SJ_TRAJECTORY_H

#include <stddef.h>

#include "integrate.h"
#include "sj_error.h"

typedef enum {
    SJ_COL_T, SJ_COL_L, SJ_COL_H, SJ_COL_V, SJ_COL_THETA, SJ_COL_M, SJ_COL_MACH, SJ_COL_QDYN,
    SJ_COL_RHO, SJ_COL_P, SJ_COL_X, SJ_COL_Y, SJ_COL_G, SJ_COL_HEAT, SJ_COL_Q, SJ_COL_ENGINE,
    /* with a nose-heating model (vehicle.nose_radius > 0) */
    SJ_COL_Q_NOSE, SJ_COL_QN, SJ_COL_T_WALL,
    /* with the 3-DOF model over the sphere (earth.track, earth.rotation, vehicle.bank) */
    SJ_COL_LAT, SJ_COL_LON, SJ_COL_HEADING,
    SJ_NCOLS
} SjColumn;

/* Which columns a trajectory holds: bit c for column c. The paper's model
 * has the first sixteen; a model that asks for more adds its own. */
#define SJ_COLS_PAPER ((1u << (SJ_COL_ENGINE + 1)) - 1)
#define SJ_COLS_NOSE ((1u << SJ_COL_Q_NOSE) | (1u << SJ_COL_QN) | (1u << SJ_COL_T_WALL))
#define SJ_COLS_EARTH ((1u << SJ_COL_LAT) | (1u << SJ_COL_LON) | (1u << SJ_COL_HEADING))

/* what brings the 3-DOF model's columns and quantities, as messages say it */
#define SJ_EARTH_NEEDS "earth.track, earth.rotation or vehicle.bank"

typedef struct SjColumnInfo {
    const char *name;  /* "t", "L", ... (the Lua and CSV names) */
    const char *unit;  /* SI unit at the user interface ("deg" for theta) */
    const char *what;  /* one-line description */
    int is_angle;      /* stored in rad, shown in deg */
    const char *needs; /* the scenario setting that brings the column; NULL: always there */
} SjColumnInfo;

extern const SjColumnInfo sj_columns[SJ_NCOLS];
/* Column index by name, -1 if unknown. */
int sj_column_find(const char *name);

typedef enum {
    SJ_EV_LAUNCH, SJ_EV_GUIDE_CLEAR, SJ_EV_BOOSTER_OUT, SJ_EV_INTAKE_OPEN, SJ_EV_BOOST_END,
    SJ_EV_ENGINE_ON, SJ_EV_ENGINE_OFF, SJ_EV_FUEL_OUT, SJ_EV_APOGEE, SJ_EV_PERIGEE,
    SJ_EV_ENVELOPE_EXIT, SJ_EV_ENVELOPE_ENTER, SJ_EV_THRUST_SHORT, SJ_EV_DESCENT,
    SJ_EV_IMPACT, SJ_EV_STOP,
    SJ_NEVKINDS
} SjEventKind;

extern const char *const sj_event_names[SJ_NEVKINDS];

typedef struct SjEvent {
    SjEventKind kind;
    double t, L, H, V, theta, m, M; /* state at the event */
} SjEvent;

typedef enum {
    SJ_END_GROUND,      /* impact: the normal end */
    SJ_END_T_MAX,       /* stop.t_max reached */
    SJ_END_V_MIN,       /* speed fell below stop.V_min after the boost */
    SJ_END_THETA_MAX,   /* |theta| exceeded stop.theta_max after the boost */
    SJ_END_MAX_STEPS,   /* integrator.max_steps exhausted */
    SJ_END_INTERRUPTED, /* cancelled */
    SJ_END_ERROR,       /* non-finite state or step failure */
    SJ_NENDS
} SjEndReason;

extern const char *const sj_end_names[SJ_NENDS];

/* The segments of a flight (flight.h) */
typedef enum { SJ_SEG_BOOST, SJ_SEG_BASIC, SJ_SEG_DESCENT, SJ_NSEGS } SjSegment;

extern const char *const sj_segment_names[SJ_NSEGS];

enum { /* SjSummary.models */
    SJ_MODEL_NOSE = 1 << 0, /* nose heating: vehicle.nose_radius > 0 */
    SJ_MODEL_EARTH = 1 << 1, /* 3-DOF over the sphere: earth.track, earth.rotation or vehicle.bank */
    SJ_MODEL_CX_TABLE = 1 << 2, /* vehicle.cx_table */
    SJ_MODEL_K_TABLE = 1 << 3   /* vehicle.K_table */
};

typedef struct SjSummary {
    double range;         /* m, ground range of basic + descent segments */
    double range_basic;   /* m, basic segment */
    double range_descent; /* m, descent segment (engine off to the ground) */
    double duration;      /* s, basic + descent */
    int burns;            /* engine actuations in the basic segment */
    double burn_time;     /* s, engine-on time in the basic segment */
    double fuel_used;     /* kg, ramjet fuel burnt in the basic segment */
    double mean_speed;    /* m/s, range / duration */
    double H_min;         /* m, lowest dip (perigee) after the boost; the end altitude if none */
    double H_max, V_max;  /* after the boost */
    double theta_min, theta_max;             /* rad, after the boost */
    double theta_min_basic, theta_max_basic; /* rad, basic segment only */
    double Q;             /* J/m^2, heat-load bound: integral of rho V^3/2 after the boost */
    double q_max;         /* Pa, dynamic pressure, after the boost */
    double heat_rate_max; /* W/m^2 */
    /* The models the flight carried besides the paper's (SJ_MODEL_*); the
     * quantities of a model are only meaningful with it. */
    unsigned models;
    /* nose heating (SJ_MODEL_NOSE), after the boost as Q and the maxima */
    double q_nose_max;    /* W/m^2, stagnation-point heat flux */
    double T_wall_max;    /* K, radiative-equilibrium nose temperature */
    double Q_nose;        /* J/m^2, stagnation-point heat load */
    /* 3-DOF over the sphere (SJ_MODEL_EARTH): range is along the track */
    double downrange;     /* m, great-circle distance from the basic segment's start to the end */
    double lat_end, lon_end, heading_end; /* rad, at the end */
    SjEndReason end_reason;
    SjSegment end_segment; /* the segment the flight ended in */
    /* The state at the boost's end; has_boost = 0 when there was no boost
     * or the flight ended during it (end_segment = SJ_SEG_BOOST). A flight
     * that ends in its boost has no range: its after-boost quantities are
     * those of the end state. */
    int has_boost;
    struct { double t, L, H, V, theta, m; } boost_end;
    double t_basic, L_basic;     /* start of the basic segment */
    double t_descent, L_descent; /* start of the descent segment */
    double t_end, L_end, H_end, V_end, m_end;
    /* the ramjet outside its Isp table while running (in a hybrid boost
     * too); the extremes are of every state it ran at, NaN if it never ran
     * on a table */
    int envelope_exits;
    double envelope_time; /* s */
    double envelope_M_min, envelope_M_max, envelope_H_min, envelope_H_max; /* while on */
    /* an aerodynamic table's excursions (SJ_MODEL_CX_TABLE, _K_TABLE): the
     * time flown outside it (steps whose end lies outside: to within a
     * step) and the Mach range flown (the step ends and the start) */
    struct { double outside_time, M_min, M_max; } cx_table, K_table;
    /* cruise: the throttle needed (> 1 means the ramjet cannot supply it) */
    double tau_max;
    double thrust_short_time; /* s with tau > 1 */
    long steps, rhs_evals;
} SjSummary;

/* {==== the summary's schema: one row per quantity (summary_fields.c) ====}
 *
 * What the Lua summary table holds, sj.summary_fields(), the optimiser's
 * constraint quantities (by name), the columns of sweeps and reports and the
 * summary table of lua-api.md all come from these rows: a new quantity is a
 * member of SjSummary that the flight fills in, plus one row. */

typedef enum SjSummaryType {
    SJ_SUM_REAL,  /* double */
    SJ_SUM_COUNT, /* int */
    SJ_SUM_LONG,  /* long */
    SJ_SUM_NAME   /* an enum (SjEndReason, SjSegment) shown by its name in names */
} SjSummaryType;

enum { /* SjSummaryField.flags */
    SJ_SUMF_ANGLE = 1 << 0, /* rad in the core, deg at the user interface */
    SJ_SUMF_BOOST = 1 << 1, /* only when the flight got past a boost (has_boost) */
    SJ_SUMF_MAIN = 1 << 2,  /* in sweeps' CSV files by default */
    SJ_SUMF_NOSE = 1 << 3,  /* only with a nose-heating model (SJ_MODEL_NOSE) */
    SJ_SUMF_EARTH = 1 << 4, /* only with the 3-DOF model over the sphere (SJ_MODEL_EARTH) */
    SJ_SUMF_CX = 1 << 5,    /* only with a Cx table (SJ_MODEL_CX_TABLE) */
    SJ_SUMF_K = 1 << 6      /* only with a K table (SJ_MODEL_K_TABLE) */
};

typedef struct SjSummaryField {
    const char *name;  /* unique: "range", "envelope_time" (group "envelope", key "time") */
    const char *group; /* NULL, or the table of the Lua summary it sits in; name = group_key */
    SjSummaryType type;
    size_t offset;     /* of the member in SjSummary */
    const char *unit;  /* at the user interface ("deg" for angles, "-" dimensionless, "" none) */
    double eps;        /* a constraint's default accuracy floor, SI; 0: not a constraint quantity */
    unsigned flags;    /* SJ_SUMF_* */
    const char *doc;   /* one line */
    const char *const *names; /* SJ_SUM_NAME: the enum's names */
} SjSummaryField;

extern const SjSummaryField sj_summary_fields[];
extern const int sj_summary_nfields;

/* Row index of a quantity by name ("envelope_time"; "envelope.time" too),
 * -1 if unknown. */
int sj_summary_find(const char *name);
/* Its key in its group's table ("time"); the name at the top level. */
const char *sj_summary_key(const SjSummaryField *f);
/* The quantity q of a summary as a double, SI units (rad for angles). */
double sj_summary_value(const SjSummary *s, int q);
/* Does the summary have quantity q (a boost's only after a boost, a
 * model's only with the model)? */
int sj_summary_present(const SjSummary *s, int q);
/* The model a quantity needs (SJ_MODEL_*), 0 for the paper's, and the
 * scenario setting that brings it ("vehicle.nose_radius > 0"; NULL). */
unsigned sj_summary_model(int q);
const char *sj_summary_needs(int q);
/* 1 when q is an angle; 1 when a constraint can bound q. */
int sj_summary_is_angle(int q);
int sj_summary_is_quantity(int q);
/* "range", or "?" for an index out of range. */
const char *sj_summary_name(int q);

/* The work a flight took, by cause (for benchmarks; the summary has the
 * totals). */
typedef struct SjFlightWork {
    SjOdeStats ode;      /* steps and right-hand side calls */
    long steps_envelope; /* steps cut at an envelope edge (the cutoff policy) */
    long forces_rows;    /* force evaluations for rows (beyond the right-hand side's) */
    long air_events;     /* atmosphere evaluations for events and event records */
} SjFlightWork;

struct SjRowStore; /* the steps and knots rows are made from (row_store.h) */

typedef struct SjTrajectory {
    size_t n, cap;         /* rows made (0 until sj_traj_rows while lazy) */
    unsigned cols;         /* the columns held (SJ_COLS_*); the others are NULL or stale */
    double *col[SJ_NCOLS]; /* cap rows each, in one block (row_block.h) */
    double *block;
    size_t block_bytes;
    size_t nev, evcap;
    SjEvent *ev;
    SjSummary sum;
    SjFlightWork cost;
    void *work; /* reusable work space of the flight driver */
    struct SjRowStore *store; /* what the rows are made from; NULL: none */
    int lazy;                 /* 1: the rows are still in the store (sj_traj_rows makes them) */
} SjTrajectory;

void sj_traj_init(SjTrajectory *tr);
void sj_traj_free(SjTrajectory *tr); /* frees its buffers and leaves it as sj_traj_init does */
/* Empties tr, keeping the buffers. */
void sj_traj_clear(SjTrajectory *tr);
/* The columns the next rows hold (SJ_COLS_PAPER and the models' sets);
 * SJ_ENOMEM when a new column's buffer cannot be had. */
int sj_traj_set_columns(SjTrajectory *tr, unsigned cols);
/* Does tr hold column c? */
static inline int sj_traj_has(const SjTrajectory *tr, int c)
{
    return c >= 0 && c < SJ_NCOLS && (tr->cols >> c & 1u);
}
/* Appends a row (SJ_NCOLS values, of which the columns held are stored)
 * or an event; return SJ_ENOMEM on failure. */
int sj_traj_push_row(SjTrajectory *tr, const double *row);
int sj_traj_push_event(SjTrajectory *tr, const SjEvent *e);

/* Makes the rows of a flown trajectory from its steps, once (then n and
 * col[] hold them); SJ_OK at once when they are made already or tr has no
 * store. SJ_EINVAL when they would be more than the flight's
 * output.max_rows, SJ_ENOMEM when their buffers cannot be had (err names
 * the count); tr keeps its summary and events either way. */
int sj_traj_rows(SjTrajectory *tr, SjErr *err);

/* The bytes tr holds: rows, events, the step store (for benchmarks). */
size_t sj_traj_bytes(const SjTrajectory *tr);

#endif

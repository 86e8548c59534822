/* The summary's schema: one row per quantity of SjSummary that a user sees
 * (see trajectory.h for what is derived from the rows).
 *
 * Adding a quantity, e.g. the highest Mach number:
 *   1. the member in SjSummary (trajectory.h), SI units, angles in rad;
 *   2. the flight fills it in (flight.c);
 *   3. one row here, in the place it should have in listings:
 *          REAL("M_max", NULL, M_max, "-", 1e-3, 0, "the highest Mach number after the boost"),
 *   4. `build/src/skipjet run tools/doc_fields.lua --write` for lua-api.md.
 * The Lua summary table, sj.summary_fields(), optimiser constraints on it by
 * name, sweeps and reports then have it. eps is the smallest default accuracy
 * of a constraint on the quantity, in SI units (0: it cannot be bounded). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "earth.h"
#include "trajectory.h"

#define AT(m) offsetof(SjSummary, m)
#define ROW(n, g, t, m, u, e, fl, d) \
    {.name = n, .group = g, .type = t, .offset = AT(m), .unit = u, .eps = e, .flags = fl, .doc = d}
#define REAL(n, g, m, u, e, fl, d) ROW(n, g, SJ_SUM_REAL, m, u, e, fl, d)
#define COUNT(n, g, m, e, fl, d) ROW(n, g, SJ_SUM_COUNT, m, "", e, fl, d)
#define ANGLE(n, g, m, fl, d) ROW(n, g, SJ_SUM_REAL, m, "deg", 0.1 * SJ_DEG, (fl) | SJ_SUMF_ANGLE, d)
#define NAMES(n, m, fl, d, names_) \
    {.name = n, .type = SJ_SUM_NAME, .offset = AT(m), .unit = "", .flags = fl, .doc = d, .names = names_}

/* enums are read as int */
_Static_assert(sizeof(SjEndReason) == sizeof(int) && sizeof(SjSegment) == sizeof(int), "enum size");
#define MAIN SJ_SUMF_MAIN
#define BOOST SJ_SUMF_BOOST
#define NOSE SJ_SUMF_NOSE
#define EARTH SJ_SUMF_EARTH

const SjSummaryField sj_summary_fields[] = {
    REAL("range", NULL, range, "m", 1000, MAIN,
         "ground range of the basic and descent segments (the boost is not counted)"),
    REAL("range_basic", NULL, range_basic, "m", 1000, MAIN, "range of the basic segment"),
    REAL("range_descent", NULL, range_descent, "m", 1000, MAIN,
         "range of the descent segment (engine off, to the ground)"),
    REAL("duration", NULL, duration, "s", 1, MAIN, "time of the basic and descent segments"),
    COUNT("burns", NULL, burns, 0.5, MAIN, "engine actuations in the basic segment"),
    REAL("burn_time", NULL, burn_time, "s", 1, MAIN, "engine-on time in the basic segment"),
    REAL("fuel_used", NULL, fuel_used, "kg", 0.1, MAIN, "ramjet fuel burnt in the basic segment"),
    REAL("mean_speed", NULL, mean_speed, "m/s", 1, MAIN, "range / duration"),
    REAL("H_min", NULL, H_min, "m", 10, MAIN,
         "the lowest dip (perigee) after the boost; the end altitude if there is none"),
    REAL("H_max", NULL, H_max, "m", 10, MAIN, "the highest altitude after the boost"),
    REAL("V_max", NULL, V_max, "m/s", 1, MAIN, "the highest speed after the boost"),
    ANGLE("theta_min", NULL, theta_min, MAIN, "the lowest flight-path angle after the boost (the descent included)"),
    ANGLE("theta_max", NULL, theta_max, MAIN, "the highest flight-path angle after the boost (the descent included)"),
    ANGLE("theta_min_basic", NULL, theta_min_basic, 0, "the lowest flight-path angle of the basic segment"),
    ANGLE("theta_max_basic", NULL, theta_max_basic, 0, "the highest flight-path angle of the basic segment"),
    REAL("Q", NULL, Q, "J/m^2", 1, MAIN, "heat load after the boost: the integral of ρV³/2"),
    REAL("q_max", NULL, q_max, "Pa", 10, MAIN, "the highest dynamic pressure after the boost"),
    REAL("heat_rate_max", NULL, heat_rate_max, "W/m^2", 1, MAIN, "the highest heat rate ρV³/2 after the boost"),
    REAL("q_nose_max", NULL, q_nose_max, "W/m^2", 1, NOSE,
         "the highest stagnation-point heat flux after the boost (Sutton–Graves; with `vehicle.nose_radius`)"),
    REAL("T_wall_max", NULL, T_wall_max, "K", 1, NOSE,
         "the highest radiative-equilibrium nose temperature after the boost (with `vehicle.nose_radius`)"),
    REAL("Q_nose", NULL, Q_nose, "J/m^2", 1, NOSE,
         "stagnation-point heat load after the boost: the integral of `q_nose` (with `vehicle.nose_radius`)"),
    REAL("downrange", NULL, downrange, "m", 1000, EARTH,
         "great-circle distance from the basic segment's start to the end (3-DOF model; `range` is along the "
         "track)"),
    ANGLE("lat_end", NULL, lat_end, EARTH, "latitude at the end (3-DOF model)"),
    ANGLE("lon_end", NULL, lon_end, EARTH, "longitude at the end, in (-180, 180] (3-DOF model)"),
    ANGLE("heading_end", NULL, heading_end, EARTH, "heading at the end, clockwise from north (3-DOF model)"),
    NAMES("end_reason", end_reason, MAIN,
          "why the flight ended: `ground`, `t_max`, `V_min`, `theta_max`, `max_steps`, `interrupted`, `error`",
          sj_end_names),
    NAMES("end_segment", end_segment, 0,
          "the segment the flight ended in: `boost`, `basic` or `descent` (a flight that ends in its boost has "
          "no range, no `boost_end`, and after-boost extremes of its end state)",
          sj_segment_names),
    REAL("t_end", NULL, t_end, "s", 1, 0, "time at the end"),
    REAL("H_end", NULL, H_end, "m", 10, 0, "altitude at the end"),
    REAL("V_end", NULL, V_end, "m/s", 1, 0, "speed at the end"),
    REAL("m_end", NULL, m_end, "kg", 0.1, 0, "mass at the end"),
    REAL("t_basic", NULL, t_basic, "s", 1, 0, "time at the start of the basic segment"),
    REAL("t_descent", NULL, t_descent, "s", 1, 0, "time at the start of the descent segment"),
    REAL("boost_end_t", "boost_end", boost_end.t, "s", 1, BOOST, "time at the end of the boost (when the flight got past it)"),
    REAL("boost_end_L", "boost_end", boost_end.L, "m", 1000, BOOST, "range at the end of the boost"),
    REAL("boost_end_H", "boost_end", boost_end.H, "m", 10, BOOST, "altitude at the end of the boost"),
    REAL("boost_end_V", "boost_end", boost_end.V, "m/s", 1, BOOST, "speed at the end of the boost"),
    ANGLE("boost_end_theta", "boost_end", boost_end.theta, BOOST, "flight-path angle at the end of the boost"),
    REAL("boost_end_m", "boost_end", boost_end.m, "kg", 0.1, BOOST, "mass at the end of the boost"),
    COUNT("envelope_exits", "envelope", envelope_exits, 0.5, 0,
          "times the running ramjet (a hybrid boost's included) left its Isp table"),
    REAL("envelope_time", "envelope", envelope_time, "s", 0.5, 0,
         "time the running ramjet spent outside its Isp table"),
    REAL("envelope_M_min", "envelope", envelope_M_min, "-", 1e-3, 0,
         "the lowest Mach number the ramjet ran at, an exit's included (NaN if it never ran on a table)"),
    REAL("envelope_M_max", "envelope", envelope_M_max, "-", 1e-3, 0, "the highest Mach number while the ramjet ran"),
    REAL("envelope_H_min", "envelope", envelope_H_min, "m", 10, 0, "the lowest altitude while the ramjet ran"),
    REAL("envelope_H_max", "envelope", envelope_H_max, "m", 10, 0, "the highest altitude while the ramjet ran"),
    REAL("cx_table_outside_time", "cx_table", cx_table.outside_time, "s", 0.5, SJ_SUMF_CX,
         "time flown outside `vehicle.cx_table` (its envelope policy in force), to within a step"),
    REAL("cx_table_M_min", "cx_table", cx_table.M_min, "-", 1e-3, SJ_SUMF_CX,
         "the lowest Mach number flown, against `cx_table`'s first M"),
    REAL("cx_table_M_max", "cx_table", cx_table.M_max, "-", 1e-3, SJ_SUMF_CX,
         "the highest Mach number flown, against `cx_table`'s last M"),
    REAL("K_table_outside_time", "K_table", K_table.outside_time, "s", 0.5, SJ_SUMF_K,
         "time flown outside `vehicle.K_table`, to within a step"),
    REAL("K_table_M_min", "K_table", K_table.M_min, "-", 1e-3, SJ_SUMF_K, "the lowest Mach number flown"),
    REAL("K_table_M_max", "K_table", K_table.M_max, "-", 1e-3, SJ_SUMF_K, "the highest Mach number flown"),
    REAL("tau_max", NULL, tau_max, "-", 1e-3, 0,
         "cruise: the highest throttle needed (> 1: the ramjet cannot hold the cruise; inf: no thrust at "
         "the start, so no cruise was flown)"),
    REAL("thrust_short_time", NULL, thrust_short_time, "s", 0.5, 0, "cruise: time with a throttle above 1"),
    ROW("steps", NULL, SJ_SUM_LONG, steps, "", 0, 0, "integrator steps"),
    ROW("rhs_evals", NULL, SJ_SUM_LONG, rhs_evals, "", 0, 0, "evaluations of the right-hand side"),
};
const int sj_summary_nfields = (int)(sizeof sj_summary_fields / sizeof sj_summary_fields[0]);

const char *sj_summary_key(const SjSummaryField *f)
{
    return f->group ? f->name + strlen(f->group) + 1 : f->name;
}

int sj_summary_find(const char *name)
{
    if (!name) return -1;
    const char *dot = strchr(name, '.');
    for (int q = 0; q < sj_summary_nfields; q++) {
        const SjSummaryField *f = &sj_summary_fields[q];
        if (!strcmp(name, f->name)) return q;
        if (dot && f->group && strlen(f->group) == (size_t)(dot - name) &&
            !strncmp(name, f->group, (size_t)(dot - name)) && !strcmp(dot + 1, sj_summary_key(f)))
            return q;
    }
    return -1;
}

double sj_summary_value(const SjSummary *s, int q)
{
    if (q < 0 || q >= sj_summary_nfields) return NAN;
    const SjSummaryField *f = &sj_summary_fields[q];
    const char *p = (const char *)s + f->offset;
    switch (f->type) {
    case SJ_SUM_REAL: return *(const double *)p;
    case SJ_SUM_COUNT: return *(const int *)p;
    case SJ_SUM_LONG: return (double)*(const long *)p;
    case SJ_SUM_NAME: return (double)*(const int *)p;
    }
    return NAN;
}

unsigned sj_summary_model(int q)
{
    if (q < 0 || q >= sj_summary_nfields) return 0;
    unsigned fl = sj_summary_fields[q].flags;
    return (fl & SJ_SUMF_NOSE ? SJ_MODEL_NOSE : 0) | (fl & SJ_SUMF_EARTH ? SJ_MODEL_EARTH : 0) |
           (fl & SJ_SUMF_CX ? SJ_MODEL_CX_TABLE : 0) | (fl & SJ_SUMF_K ? SJ_MODEL_K_TABLE : 0);
}

const char *sj_summary_needs(int q)
{
    unsigned m = sj_summary_model(q);
    return m & SJ_MODEL_NOSE    ? "vehicle.nose_radius > 0"
           : m & SJ_MODEL_EARTH ? SJ_EARTH_NEEDS
           : m & SJ_MODEL_CX_TABLE ? "a vehicle.cx_table"
           : m & SJ_MODEL_K_TABLE  ? "a vehicle.K_table"
                                   : NULL;
}

int sj_summary_present(const SjSummary *s, int q)
{
    if (q < 0 || q >= sj_summary_nfields) return 0;
    if ((sj_summary_fields[q].flags & SJ_SUMF_BOOST) && !s->has_boost) return 0;
    unsigned need = sj_summary_model(q);
    return (s->models & need) == need;
}

int sj_summary_is_angle(int q)
{
    return q >= 0 && q < sj_summary_nfields && (sj_summary_fields[q].flags & SJ_SUMF_ANGLE);
}

int sj_summary_is_quantity(int q)
{
    return q >= 0 && q < sj_summary_nfields && sj_summary_fields[q].eps > 0;
}

const char *sj_summary_name(int q)
{
    return q >= 0 && q < sj_summary_nfields ? sj_summary_fields[q].name : "?";
}

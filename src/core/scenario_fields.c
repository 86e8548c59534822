/* The scenario schema: one row per field of SjScenario (see scenario.h for
 * what each column means and what is derived from the rows).
 *
 * Adding a field, e.g. a nose radius for a heating model:
 *   1. the member in SjScenario (scenario.h), in core units:
 *          double nose_radius; (m)   in the vehicle struct;
 *   2. one row here, in its group's place (the order is the order of
 *      tostring(sc), sj.fields() and the TUI's editor):
 *          NUM("vehicle.nose_radius", vehicle.nose_radius, 0.1, 0, 10, SJ_FF_MIN_OPEN, "m",
 *              NULL, "nose radius of the heating model"),
 *   3. `build/src/skipjet run tools/doc_fields.lua --write` to regenerate the
 *      field table of share/doc/lua-api.md (a test compares the two);
 *   4. its physics, reading sc->vehicle.nose_radius.
 * The default, the range check, the Lua conversion both ways, tostring(sc),
 * sc:with, sj.fields() and the TUI's editor row follow from the row. Rules
 * between fields (fuel below the mass, ...) are written out in scenario.c.
 *
 * Bounds are in user units (degrees for angles); min and max are closed
 * unless SJ_FF_MIN_OPEN / SJ_FF_MAX_OPEN says otherwise. They are the
 * physical range of each field, wide enough for any vehicle the model can
 * stand for and narrow enough that each field alone, anywhere in its range,
 * gives a flight or a message naming it (tests/lua/test_scenario_input.lua
 * flies every number at both ends); a combination of extremes can still
 * fail numerically, with the time and the state in the message. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "earth.h"
#include "scenario.h"

static const char *const mode_names[] = {"skip", "cruise", "glide", NULL};
static const char *const method_names[] = {"rk2", "rk4", "dopri5", "dop853", NULL};
static const char *const boost_names[] = {"none", "solid", "hybrid", NULL};
static const char *const source_names[] = {"table", "fit", "constant", NULL};
static const char *const interp_names[] = {"cubic", "linear", NULL};
static const char *const env_names[] = {"extrapolate", "clamp", "cutoff", NULL};
static const char *const aero_env_names[] = {"extrapolate", "clamp", NULL}; /* no drag, no lift: no policy */

#define MEMBER(m) .offset = offsetof(SjScenario, m), .size = sizeof(((SjScenario *)0)->m)
#define NUM(p, m, d, lo, hi, fl, u, h, doc_) \
    {.path = p, .type = SJ_FT_NUMBER, MEMBER(m), .def = d, .min = lo, .max = hi, .flags = fl, .scale = 1, \
     .unit = u, .hint = h, .doc = doc_}
#define DEG(p, m, d, lo, hi, fl, doc_) \
    {.path = p, .type = SJ_FT_NUMBER, MEMBER(m), .def = d, .min = lo, .max = hi, \
     .flags = (fl) | SJ_FF_INTERVAL, .scale = SJ_DEG, .unit = "deg", .doc = doc_}
#define INT(p, m, d, lo, hi, doc_) \
    {.path = p, .type = SJ_FT_INTEGER, MEMBER(m), .def = d, .min = lo, .max = hi, .scale = 1, .unit = "", \
     .doc = doc_}
#define BOOL(p, m, d, doc_) \
    {.path = p, .type = SJ_FT_BOOLEAN, MEMBER(m), .def = d, .max = 1, .scale = 1, .unit = "", .doc = doc_}
#define AERO_TABLE(p, m, has, hi, doc_) \
    {.path = p, .type = SJ_FT_AERO_TABLE, MEMBER(m), .aux = offsetof(SjScenario, has), .min = 0, .max = hi, \
     .scale = 1, .unit = "", .doc = doc_}
#define ENUM(p, m, n, d, fl, doc_) \
    {.path = p, .type = SJ_FT_ENUM, MEMBER(m), .sdef = d, .flags = fl, .scale = 1, .unit = "", .names = n, \
     .doc = doc_}

const SjField sj_fields[] = {
    {.path = "name", .type = SJ_FT_STRING, MEMBER(name), .sdef = "unnamed", .scale = 1, .unit = "",
     .doc = "a label (at most 63 bytes, no control characters)"},
    ENUM("mode", mode, mode_names, "skip", 0,
         "`\"skip\"` (engine schedule), `\"cruise\"` (constant H and V), `\"glide\"` (engine off)"),

    NUM("vehicle.mass", vehicle.mass, 600, 0, 1e7, SJ_FF_MIN_OPEN, "kg", NULL,
        "mass at the start of the flight (the launch mass when there is a boost)"),
    NUM("vehicle.fuel", vehicle.fuel, 360, 0, 1e7, 0, "kg", NULL, "ramjet fuel for the basic segment"),
    NUM("vehicle.diameter", vehicle.diameter, 0.5, 0, 100, SJ_FF_MIN_OPEN, "m", NULL,
        "mid-section diameter; S = π d²/4"),
    NUM("vehicle.cx", vehicle.cx, 0.3, 0, 10, 0, "-", NULL, "drag coefficient on S"),
    NUM("vehicle.K", vehicle.K, 3.5, 0, 100, 0, "-", NULL, "lift-to-drag ratio Y/X"),
    NUM("vehicle.nose_radius", vehicle.nose_radius, 0, 0, 100, 0, "m", "0: no nose-heating model",
        "nose radius of the stagnation-point heating model (Sutton–Graves); 0: no such model, no `q_nose`, "
        "`Q_nose`, `T_wall`"),
    NUM("vehicle.emissivity", vehicle.emissivity, 0.8, 0, 1, SJ_FF_MIN_OPEN | SJ_FF_INTERVAL, "-", NULL,
        "emissivity of the nose, for its radiative-equilibrium temperature `T_wall`"),
    {.path = "vehicle.bank", .type = SJ_FT_BANK, MEMBER(vehicle.bank), .aux = offsetof(SjScenario, vehicle.bank_nodes),
     .def = 0, .min = -90, .max = 90, .flags = SJ_FF_MIN_OPEN | SJ_FF_MAX_OPEN | SJ_FF_INTERVAL, .scale = SJ_DEG,
     .unit = "deg",
     .doc = "bank angle: the lift tilted out of the vertical plane, positive to the right (turns the flight "
            "right); a number, or a schedule `{ {t = 0, 0}, {t = 600, 20}, ... }` (deg at s from the basic "
            "segment's start, linear between nodes, held at the ends, at most 32 nodes); not 0 flies the 3-DOF "
            "model over the sphere (`earth`), with or without rotation"},
    AERO_TABLE("vehicle.cx_table", vehicle.cx_table, vehicle.has_cx_table, 10,
               "Cx of M `{M = {...}, cx = {...}}` or of M and H `{M = {...}, H = {...} (m), cx = {{...}, ...}}`, "
               "or a CSV file's name (see Table files); absent: the constant `cx`"),
    ENUM("vehicle.cx_interp", vehicle.cx_interp, interp_names, "cubic", 0,
         "`cx_table` between its nodes: `\"cubic\"` (C1 Hermite) or `\"linear\"`"),
    ENUM("vehicle.cx_envelope", vehicle.cx_envelope, aero_env_names, "clamp", 0,
         "outside `cx_table`: `\"clamp\"` (edge value) or `\"extrapolate\"` (linear continuation, floored at 0)"),
    AERO_TABLE("vehicle.K_table", vehicle.K_table, vehicle.has_K_table, 100,
               "K of M `{M = {...}, K = {...}}` or of M and H `{M = {...}, H = {...} (m), K = {{...}, ...}}`, "
               "or a CSV file's name; absent: the constant `K`"),
    ENUM("vehicle.K_interp", vehicle.K_interp, interp_names, "cubic", 0,
         "`K_table` between its nodes: `\"cubic\"` or `\"linear\"`"),
    ENUM("vehicle.K_envelope", vehicle.K_envelope, aero_env_names, "clamp", 0,
         "outside `K_table`: `\"clamp\"` or `\"extrapolate\"`"),

    {.path = "engine.isp", .type = SJ_FT_ISP, MEMBER(engine.isp), .aux = offsetof(SjScenario, engine.isp_const),
     .def = 10000, .sdef = "table", .min = SJ_ISP_MIN, .max = SJ_ISP_MAX, .scale = 1,
     .unit = "m/s", .names = source_names,
     .doc = "`\"table\"` (Table 1 interpolated), `\"fit\"` (polynomial fit), or a constant in m/s"},
    ENUM("engine.interp", engine.interp, interp_names, "cubic", 0,
         "`\"cubic\"` (C1 bicubic) or `\"linear\"` (bilinear)"),
    ENUM("engine.envelope", engine.envelope, env_names, "extrapolate", 0,
         "outside the table: `\"extrapolate\"` (linear continuation, floored at 0), `\"clamp\"` (edge value), "
         "`\"cutoff\"` (no thrust)"),
    NUM("engine.L0", engine.L0, 14.7, 1, 100, 0, "-", NULL,
        "stoichiometric air/fuel ratio (kerosene)"),
    NUM("engine.alpha", engine.alpha, 1, 0.1, 100, 0, "-", NULL, "excess-air coefficient"),
    NUM("engine.capture", engine.capture, 0, 0, 1e4, 0, "m^2", "0: the mid-section area",
        "intake capture area; 0 means the mid-section area S"),
    {.path = "engine.isp_table", .type = SJ_FT_ISP_TABLE, MEMBER(engine.table),
     .aux = offsetof(SjScenario, engine.has_table), .scale = 1, .unit = "",
     .doc = "your own table: `{M = {...}, H = {...} (m), isp = {{...}, ...} (one row per M)}` or a CSV file's name "
            "(see Table files); absent: Table 1"},

    ENUM("boost.kind", boost.kind, boost_names, "none", SJ_FF_SWITCH,
         "no `boost` table: start at `start`; a table adds a boost from the ground, `\"solid\"` (the "
         "booster alone, the default) or `\"hybrid\"` (booster, then the ramjet)"),
    NUM("boost.fuel", boost.fuel, 400, 0, 1e7, SJ_FF_MIN_OPEN, "kg", NULL, "booster propellant"),
    DEG("boost.theta0", boost.theta0, 60, 0, 90, SJ_FF_MIN_OPEN, "launch angle"),
    NUM("boost.thrust_ratio", boost.thrust_ratio, 10, 1, 1000, SJ_FF_MIN_OPEN, "-",
        "thrust must exceed the weight", "booster thrust / launch weight"),
    NUM("boost.isp", boost.isp, 2200, SJ_ISP_MIN, SJ_ISP_MAX, 0, "m/s", NULL, "booster specific impulse"),
    NUM("boost.delay", boost.delay, 1, 0, 1e4, 0, "s", NULL, "hybrid: burn-out to intake opening"),
    NUM("boost.ramjet_fuel", boost.ramjet_fuel, 0, 0, 1e7, 0, "kg", NULL,
        "hybrid: ramjet fuel burnt during the boost (> 0 for a hybrid)"),
    NUM("boost.guide_speed", boost.guide_speed, 10, 0, 1e4, SJ_FF_MIN_OPEN, "m/s", NULL,
        "theta is held at theta0 below this speed (the launch guide)"),
    NUM("boost.dry_mass", boost.dry_mass, 0, 0, 1e7, 0, "kg", NULL, "booster case dropped at burn-out"),
    BOOL("boost.lift", boost.lift, 0, "lift during the boost (default: a gravity turn)"),

    NUM("start.H", start.H, 20000, 0, 1e6, 0, "m", NULL,
        "altitude at the start of the basic segment (no boost)"),
    NUM("start.V", start.V, 1000, 0, 2e4, 0, "m/s", NULL, "speed (> 0 without a boost)"),
    DEG("start.theta", start.theta, 0, -90, 90, SJ_FF_MIN_OPEN | SJ_FF_MAX_OPEN, "flight-path angle"),
    NUM("start.L", start.L, 0, -1e9, 1e9, 0, "m", NULL, "range at the start"),
    NUM("start.t", start.t, 0, -1e7, 1e7, 0, "s", NULL, "time at the start"),

    BOOL("earth.track", earth.track, 0,
         "fly three degrees of freedom over the sphere from `lat0`, `lon0` along `azimuth`, with the columns "
         "`lat`, `lon`, `heading` (on by itself with `rotation` or a `vehicle.bank`)"),
    BOOL("earth.rotation", earth.rotation, 0,
         "the Earth turns at 7.292115e-5 rad/s: Coriolis and centrifugal terms (skip and glide flights)"),
    DEG("earth.lat0", earth.lat0, 0, -90, 90, 0, "latitude at the start (3-DOF model)"),
    DEG("earth.lon0", earth.lon0, 0, -180, 180, 0, "longitude at the start (3-DOF model)"),
    DEG("earth.azimuth", earth.azimuth, 90, 0, 360, 0,
        "heading at the start, clockwise from north (90: due east, 270: due west)"),

    {.path = "schedule", .type = SJ_FT_SCHEDULE, MEMBER(schedule), .scale = 1, .unit = "s",
     .doc = "engine-on intervals `{ {on, off}, {on, off, throttle = 0.6}, ... }` from the start of the basic "
            "segment; sorted, not overlapping; a throttle in (0, 1] scales the burn's fuel flow and thrust (default "
            "1: the paper's on/off)"},

    ENUM("integrator.method", integrator.method, method_names, "dopri5", 0,
         "`\"rk2\"` (Heun, constant step: the paper's method), `\"rk4\"` (constant step), `\"dopri5\"` "
         "(adaptive Dormand–Prince 5(4)), `\"dop853\"` (adaptive Dormand–Prince 8(5,3), fewer steps at tight "
         "tolerances)"),
    NUM("integrator.dt", integrator.dt, 0.1, 0, 10, 0, "s", "0: automatic first step",
        "the constant step (rk2, rk4; > 0), or dopri5's first step (0: automatic)"),
    NUM("integrator.rtol", integrator.rtol, 1e-8, 1e-13, 1e-2, SJ_FF_INTERVAL, "-",
        NULL, "dopri5's relative tolerance"),
    NUM("integrator.atol", integrator.atol, 1e-8, 1e-15, 1, 0, "-", NULL,
        "dopri5's absolute tolerance; component i is held to `atol·scale_i + rtol·|y_i|` with scales L 10 km, "
        "H 1 km, V 100 m/s, θ 1 rad, m 100 kg, Q 1e8 J/m²"),
    NUM("integrator.dt_max", integrator.dt_max, 0, 1e-6, 1e4, SJ_FF_ZERO, "s", "no limit",
        "dopri5's largest step (0: none)"),
    INT("integrator.max_steps", integrator.max_steps, 5000000, 1, 1e9, "step budget (a run never hangs)"),

    NUM("stop.t_max", stop.t_max, 30000, 0, 1e7, SJ_FF_MIN_OPEN, "s", NULL, "flight-time limit"),
    NUM("stop.V_min", stop.V_min, 50, 0, 1e4, 0, "m/s", NULL, "after the boost the flight ends below this speed"),
    DEG("stop.theta_max", stop.theta_max, 85, 0, 90, SJ_FF_MIN_OPEN,
        "after the boost the flight ends beyond this |θ|"),

    NUM("output.dt", output.dt, 1, 0, 1e6, 0, "s", "0: no rows",
        "seconds between trajectory rows; 0: no rows (summary and events only, fastest)"),
    INT("output.max_rows", output.max_rows, 500000, 1, 1e12,
        "the most rows `output.dt` may give over `stop.t_max` (128 bytes each: 64 MB); a scenario asking for more "
        "is refused"),
};
const int sj_nfields = (int)(sizeof sj_fields / sizeof sj_fields[0]);

const char *sj_field_key(const SjField *f)
{
    const char *dot = strchr(f->path, '.');
    return dot ? dot + 1 : f->path;
}

size_t sj_field_group_len(const SjField *f)
{
    const char *dot = strchr(f->path, '.');
    return dot ? (size_t)(dot - f->path) : 0;
}

const SjField *sj_field_lookup(const char *group, size_t group_len, const char *key)
{
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *f = &sj_fields[i];
        if (sj_field_group_len(f) != group_len || strncmp(f->path, group, group_len)) continue;
        if (!strcmp(sj_field_key(f), key)) return f;
    }
    return NULL;
}

const SjField *sj_field_find(const char *path)
{
    const char *dot = strchr(path, '.');
    return dot ? sj_field_lookup(path, (size_t)(dot - path), dot + 1) : sj_field_lookup("", 0, path);
}

int sj_field_nnames(const SjField *f)
{
    int n = 0;
    if (f->names)
        while (f->names[n]) n++;
    return f->type == SJ_FT_ISP ? n - 1 : n;
}

void *sj_field_ptr(const SjField *f, SjScenario *sc) { return (char *)sc + f->offset; }
const void *sj_field_cptr(const SjField *f, const SjScenario *sc) { return (const char *)sc + f->offset; }

static int name_index(const SjField *f, const char *name)
{
    for (int i = 0; f->names && f->names[i]; i++)
        if (!strcmp(f->names[i], name)) return i;
    return -1;
}

void sj_field_default(const SjField *f, SjScenario *sc)
{
    void *p = sj_field_ptr(f, sc);
    switch (f->type) {
    case SJ_FT_NUMBER: *(double *)p = f->def * f->scale; break;
    case SJ_FT_INTEGER: *(long *)p = (long)f->def; break;
    case SJ_FT_BOOLEAN: *(int *)p = f->def != 0; break;
    case SJ_FT_STRING:
        memset(p, 0, f->size);
        strncpy(p, f->sdef, f->size - 1);
        break;
    case SJ_FT_ENUM: *(int *)p = name_index(f, f->sdef); break;
    case SJ_FT_ISP:
        *(int *)p = name_index(f, f->sdef);
        *(double *)((char *)sc + f->aux) = f->def * f->scale;
        break;
    case SJ_FT_ISP_TABLE:
        memset(p, 0, f->size);
        *(int *)((char *)sc + f->aux) = 0;
        break;
    case SJ_FT_AERO_TABLE:
        memset(p, 0, f->size);
        *(int *)((char *)sc + f->aux) = 0;
        break;
    case SJ_FT_SCHEDULE: memset(p, 0, f->size); break;
    case SJ_FT_BANK:
        *(double *)p = f->def * f->scale;
        memset((char *)sc + f->aux, 0, sizeof(SjBankSchedule));
        break;
    case SJ_FT_COUNT: break;
    }
}

int sj_field_active(const SjField *f, const SjScenario *sc)
{
    size_t g = sj_field_group_len(f);
    if (g == 0 || (f->flags & SJ_FF_SWITCH)) return 1;
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *s = &sj_fields[i];
        if ((s->flags & SJ_FF_SWITCH) && sj_field_group_len(s) == g && !strncmp(s->path, f->path, g))
            return *(const int *)sj_field_cptr(s, sc) != 0;
    }
    return 1;
}

/* " kg" after a bound, or nothing for a dimensionless or unitless field */
static const char *unit_suffix(const SjField *f, char *buf, size_t n)
{
    if (!f->unit[0] || !strcmp(f->unit, "-")) return "";
    snprintf(buf, n, " %s", f->unit);
    return buf;
}

/* v as messages print it: %g, integers in full */
static const char *shown(const SjField *f, double v, char *buf, size_t n)
{
    snprintf(buf, n, f->type == SJ_FT_INTEGER && fabs(v) < 1e17 ? "%.0f" : "%g", sj_printable(v));
    return buf;
}

/* the message of a number v (user units) outside f's bounds */
static int range_error(const SjField *f, double v, SjErr *err)
{
    char u[16], hint[96] = "", got[32], lo[32], hi[32];
    const char *unit = unit_suffix(f, u, sizeof u);
    shown(f, v, got, sizeof got), shown(f, f->min, lo, sizeof lo), shown(f, f->max, hi, sizeof hi);
    if (!isfinite(v)) return sj_err(err, SJ_EINVAL, "%s: must be a finite number (got %s)", f->path, got);
    if (f->flags & (SJ_FF_INTERVAL | SJ_FF_ZERO)) {
        if (f->flags & SJ_FF_ZERO) snprintf(hint, sizeof hint, "0 (%s) or ", f->hint ? f->hint : "none");
        return sj_err(err, SJ_EINVAL, "%s: must be %sin %c%s, %s%c%s (got %s)", f->path, hint,
                      f->flags & SJ_FF_MIN_OPEN ? '(' : '[', lo, hi, f->flags & SJ_FF_MAX_OPEN ? ')' : ']',
                      unit, got);
    }
    if (f->hint) snprintf(hint, sizeof hint, " (%s)", f->hint);
    if (v <= f->min)
        return sj_err(err, SJ_EINVAL, "%s: must be %s %s%s (got %s)", f->path,
                      f->flags & SJ_FF_MIN_OPEN ? ">" : ">=", lo, hint, got);
    return sj_err(err, SJ_EINVAL, "%s: must be %s %s%s (got %s)", f->path,
                  f->flags & SJ_FF_MAX_OPEN ? "<" : "<=", hi, unit, got);
}

/* Is the core value x (user value * scale) within f's bounds? Closed
 * bounds of scaled fields allow 1e-12 for the rounding of the conversion
 * (90 deg given as pi/2). */
static int in_range(const SjField *f, double x)
{
    double slack = f->scale != 1 ? 1e-12 : 0;
    double lo = f->min * f->scale, hi = f->max * f->scale;
    if (!isfinite(x)) return 0;
    if ((f->flags & SJ_FF_ZERO) && x == 0) return 1;
    if (f->flags & SJ_FF_MIN_OPEN ? !(x > lo) : !(x >= lo - slack)) return 0;
    if (f->flags & SJ_FF_MAX_OPEN ? !(x < hi) : !(x <= hi + slack)) return 0;
    return 1;
}

static int check_number(const SjField *f, double x, SjErr *err)
{
    return in_range(f, x) ? SJ_OK : range_error(f, x / f->scale, err);
}

static int check_enum(const SjField *f, int v, SjErr *err)
{
    int n = 0;
    while (f->names[n]) n++;
    if (v >= 0 && v < n) return SJ_OK;
    char list[160] = "";
    size_t len = 0;
    for (int i = 0; i < n && len < sizeof list; i++)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", i == 0 ? "" : i == n - 1 ? " or " : ", ",
                                f->names[i]);
    return sj_err(err, SJ_EINVAL, "%s: unknown value %d (expected %s)", f->path, v, list);
}

int sj_field_check_text(const SjField *f, const char *s, size_t len, SjErr *err)
{
    if (len >= f->size)
        return sj_err(err, SJ_EINVAL, "%s: at most %d characters (got %d)", f->path, (int)f->size - 1,
                      (int)len);
    for (size_t i = 0; i < len; i++)
        if ((unsigned char)s[i] < 32 || s[i] == 127)
            return sj_err(err, SJ_EINVAL, "%s: must not contain control characters (byte %d at position %d)",
                          f->path, (unsigned char)s[i], (int)i + 1);
    return SJ_OK;
}

int sj_field_check(const SjField *f, const SjScenario *sc, SjErr *err)
{
    const void *p = sj_field_cptr(f, sc);
    switch (f->type) {
    case SJ_FT_NUMBER: return check_number(f, *(const double *)p, err);
    case SJ_FT_INTEGER: {
        double v = (double)*(const long *)p;
        return v >= f->min && v <= f->max ? SJ_OK : range_error(f, v, err);
    }
    case SJ_FT_BOOLEAN: return SJ_OK;
    case SJ_FT_STRING: return sj_field_check_text(f, p, strnlen(p, f->size), err);
    case SJ_FT_ENUM: return check_enum(f, *(const int *)p, err);
    case SJ_FT_ISP: {
        int rc = check_enum(f, *(const int *)p, err);
        if (rc || *(const int *)p != sj_field_nnames(f)) return rc;
        return check_number(f, *(const double *)((const char *)sc + f->aux), err);
    }
    case SJ_FT_ISP_TABLE:
        return *(const int *)((const char *)sc + f->aux) ? sj_isp_table_check(p, err) : SJ_OK;
    case SJ_FT_AERO_TABLE: {
        if (!*(const int *)((const char *)sc + f->aux)) return SJ_OK;
        char key[16]; /* the value's name: the key without "_table" */
        snprintf(key, sizeof key, "%.*s", (int)strlen(sj_field_key(f)) - 6, sj_field_key(f));
        return sj_grid_check(p, f->path, key, f->min, f->max, err);
    }
    case SJ_FT_SCHEDULE: return sj_schedule_check(p, f->path, err);
    case SJ_FT_BANK: {
        const SjBankSchedule *b = (const void *)((const char *)sc + f->aux);
        return b->n ? sj_bank_check(b, f->path, err) : check_number(f, *(const double *)p, err);
    }
    case SJ_FT_COUNT: break;
    }
    return SJ_OK;
}

/* {==== enum names ====} */

static const char *name_of(const char *const *names, int v)
{
    int n = 0;
    while (names[n]) n++;
    return v >= 0 && v < n ? names[v] : "?";
}

static int parse_name(const char *const *names, const char *s)
{
    for (int i = 0; s && names[i]; i++)
        if (!strcmp(names[i], s)) return i;
    return -1;
}

const char *sj_mode_name(SjMode m) { return name_of(mode_names, (int)m); }
const char *sj_method_name(SjMethod m) { return name_of(method_names, (int)m); }
const char *sj_boost_name(SjBoostKind k) { return name_of(boost_names, (int)k); }
const char *sj_isp_source_name(SjIspSource s) { return name_of(source_names, (int)s); }
const char *sj_interp_name(SjInterp i) { return name_of(interp_names, (int)i); }
const char *sj_envelope_name(SjEnvelope e) { return name_of(env_names, (int)e); }
int sj_mode_parse(const char *s) { return parse_name(mode_names, s); }
int sj_method_parse(const char *s) { return parse_name(method_names, s); }
int sj_boost_parse(const char *s) { return parse_name(boost_names, s); }
int sj_interp_parse(const char *s) { return parse_name(interp_names, s); }
int sj_envelope_parse(const char *s) { return parse_name(env_names, s); }

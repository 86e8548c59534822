/* Scenarios on the Lua side: the schema of the scenario table (names,
 * types, units, defaults in user units), strict conversion into the core's
 * SjScenario, the normalised scenario object, tostring() as Lua source and
 * sc:with{...}. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "earth.h"
#include "lskipjet.h"

enum { T_NUM, T_INT, T_BOOL, T_STR, T_ENUM, T_ISP, T_ISPTABLE };

static const char *const mode_names[] = {"skip", "cruise", "glide", NULL};
static const char *const interp_names[] = {"cubic", "linear", NULL};
static const char *const env_names[] = {"extrapolate", "clamp", "cutoff", NULL};
static const char *const kind_names[] = {"none", "solid", "hybrid", NULL};
static const char *const method_names[] = {"rk2", "rk4", "dopri5", NULL};

typedef struct Field {
    const char *group; /* NULL: top level */
    const char *key;
    int type;
    size_t off;
    double scale; /* user value * scale = core value (SJ_DEG for angles) */
    double def;   /* default, user units */
    const char *sdef;
    const char *const *names;
    const char *unit; /* for documentation and the TUI */
} Field;

#define O(f) offsetof(SjScenario, f)
static const Field fields[] = {
    {NULL, "name", T_STR, O(name), 1, 0, "unnamed", NULL, ""},
    {NULL, "mode", T_ENUM, O(mode), 1, 0, "skip", mode_names, ""},
    {"vehicle", "mass", T_NUM, O(vehicle.mass), 1, 600, NULL, NULL, "kg"},
    {"vehicle", "fuel", T_NUM, O(vehicle.fuel), 1, 360, NULL, NULL, "kg"},
    {"vehicle", "diameter", T_NUM, O(vehicle.diameter), 1, 0.5, NULL, NULL, "m"},
    {"vehicle", "cx", T_NUM, O(vehicle.cx), 1, 0.3, NULL, NULL, "-"},
    {"vehicle", "K", T_NUM, O(vehicle.K), 1, 3.5, NULL, NULL, "-"},
    {"engine", "isp", T_ISP, 0, 1, 0, "table", NULL, "m/s"},
    {"engine", "interp", T_ENUM, O(engine.interp), 1, 0, "cubic", interp_names, ""},
    {"engine", "envelope", T_ENUM, O(engine.envelope), 1, 0, "extrapolate", env_names, ""},
    {"engine", "L0", T_NUM, O(engine.L0), 1, 14.7, NULL, NULL, "-"},
    {"engine", "alpha", T_NUM, O(engine.alpha), 1, 1.0, NULL, NULL, "-"},
    {"engine", "capture", T_NUM, O(engine.capture), 1, 0, NULL, NULL, "m^2"},
    {"engine", "isp_table", T_ISPTABLE, 0, 1, 0, NULL, NULL, ""},
    {"boost", "kind", T_ENUM, O(boost.kind), 1, 0, "solid", kind_names, ""},
    {"boost", "fuel", T_NUM, O(boost.fuel), 1, 400, NULL, NULL, "kg"},
    {"boost", "theta0", T_NUM, O(boost.theta0), SJ_DEG, 60, NULL, NULL, "deg"},
    {"boost", "thrust_ratio", T_NUM, O(boost.thrust_ratio), 1, 10, NULL, NULL, "-"},
    {"boost", "isp", T_NUM, O(boost.isp), 1, 2200, NULL, NULL, "m/s"},
    {"boost", "delay", T_NUM, O(boost.delay), 1, 1, NULL, NULL, "s"},
    {"boost", "ramjet_fuel", T_NUM, O(boost.ramjet_fuel), 1, 0, NULL, NULL, "kg"},
    {"boost", "guide_speed", T_NUM, O(boost.guide_speed), 1, 10, NULL, NULL, "m/s"},
    {"boost", "dry_mass", T_NUM, O(boost.dry_mass), 1, 0, NULL, NULL, "kg"},
    {"boost", "lift", T_BOOL, O(boost.lift), 1, 0, NULL, NULL, ""},
    {"start", "H", T_NUM, O(start.H), 1, 20000, NULL, NULL, "m"},
    {"start", "V", T_NUM, O(start.V), 1, 1000, NULL, NULL, "m/s"},
    {"start", "theta", T_NUM, O(start.theta), SJ_DEG, 0, NULL, NULL, "deg"},
    {"start", "L", T_NUM, O(start.L), 1, 0, NULL, NULL, "m"},
    {"start", "t", T_NUM, O(start.t), 1, 0, NULL, NULL, "s"},
    {"integrator", "method", T_ENUM, O(integrator.method), 1, 0, "dopri5", method_names, ""},
    {"integrator", "dt", T_NUM, O(integrator.dt), 1, 0.1, NULL, NULL, "s"},
    {"integrator", "rtol", T_NUM, O(integrator.rtol), 1, 1e-8, NULL, NULL, "-"},
    {"integrator", "atol", T_NUM, O(integrator.atol), 1, 1e-8, NULL, NULL, "-"},
    {"integrator", "dt_max", T_NUM, O(integrator.dt_max), 1, 0, NULL, NULL, "s"},
    {"integrator", "max_steps", T_INT, O(integrator.max_steps), 1, 5000000, NULL, NULL, ""},
    {"stop", "t_max", T_NUM, O(stop.t_max), 1, 30000, NULL, NULL, "s"},
    {"stop", "V_min", T_NUM, O(stop.V_min), 1, 50, NULL, NULL, "m/s"},
    {"stop", "theta_max", T_NUM, O(stop.theta_max), SJ_DEG, 85, NULL, NULL, "deg"},
    {"output", "dt", T_NUM, O(output.dt), 1, 1, NULL, NULL, "s"},
    {"output", "max_rows", T_INT, O(output.max_rows), 1, 500000, NULL, NULL, ""},
};
#define NFIELDS (sizeof fields / sizeof fields[0])

static const char *const groups[] = {"name", "mode", "vehicle", "engine", "boost", "start",
                                     "schedule", "integrator", "stop", "output", NULL};

/* {==== messages ====} */

static size_t lev(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b), d[64];
    if (la > 60 || lb > 60) return 99;
    for (size_t j = 0; j <= lb; j++) d[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t prev = d[0];
        d[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t cur = d[j];
            int ca = a[i - 1], cb = b[j - 1];
            if (ca >= 'A' && ca <= 'Z') ca += 32;
            if (cb >= 'A' && cb <= 'Z') cb += 32;
            size_t sub = prev + (ca != cb);
            size_t m = d[j] + 1 < d[j - 1] + 1 ? d[j] + 1 : d[j - 1] + 1;
            d[j] = sub < m ? sub : m;
            prev = cur;
        }
    }
    return d[lb];
}

/* pushes "path: unknown field (did you mean X?)" */
static int unknown(lua_State *L, const char *group, const char *key)
{
    const char *best = NULL;
    size_t bd = 99;
    if (group) {
        for (size_t i = 0; i < NFIELDS; i++)
            if (fields[i].group && !strcmp(fields[i].group, group)) {
                size_t d = lev(key, fields[i].key);
                if (d < bd) bd = d, best = fields[i].key;
            }
    } else {
        for (int i = 0; groups[i]; i++) {
            size_t d = lev(key, groups[i]);
            if (d < bd) bd = d, best = groups[i];
        }
    }
    size_t len = strlen(key);
    if (best && (bd <= 2 || bd * 2 <= len))
        lua_pushfstring(L, "%s%s%s: unknown field (did you mean %s?)", group ? group : "", group ? "." : "",
                        key, best);
    else
        lua_pushfstring(L, "%s%s%s: unknown field", group ? group : "", group ? "." : "", key);
    return -1;
}

/* pushes a short description of the value at idx and returns it */
static const char *describe(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    int t = lua_type(L, idx);
    if (t == LUA_TSTRING) return lua_pushfstring(L, "string \"%s\"", lua_tostring(L, idx));
    if (t == LUA_TNUMBER) {
        char b[40];
        sjl_fmt_number(b, sizeof b, lua_tonumber(L, idx));
        return lua_pushstring(L, b);
    }
    if (t == LUA_TBOOLEAN) return lua_pushstring(L, lua_toboolean(L, idx) ? "true" : "false");
    return lua_pushstring(L, luaL_typename(L, idx));
}

static int type_error(lua_State *L, const char *path, const char *want, int idx)
{
    const char *got = describe(L, idx);
    lua_pushfstring(L, "%s: expected %s (got %s)", path, want, got);
    lua_remove(L, -2);
    return -1;
}

/* {==== table -> SjScenario ====} */

static const Field *find_field(const char *group, const char *key)
{
    for (size_t i = 0; i < NFIELDS; i++) {
        const Field *f = &fields[i];
        if ((group == NULL) != (f->group == NULL)) continue;
        if (group && (group[0] != f->group[0] || strcmp(group, f->group))) continue;
        if (key[0] != f->key[0]) continue;
        if (!strcmp(key, f->key)) return f;
    }
    return NULL;
}

static int parse_enum(lua_State *L, const Field *f, const char *path, int idx, int *out)
{
    if (lua_type(L, idx) != LUA_TSTRING) return type_error(L, path, "a string", idx);
    const char *s = lua_tostring(L, idx);
    for (int i = 0; f->names[i]; i++)
        if (!strcmp(s, f->names[i]) && !(f->names == kind_names && i == 0)) {
            *out = i;
            return 0;
        }
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    lua_pushfstring(L, "%s: unknown value \"%s\" (expected ", path, s);
    luaL_addvalue(&b);
    int first = f->names == kind_names ? 1 : 0, n = 0;
    while (f->names[first + n]) n++;
    for (int i = 0; i < n; i++) {
        luaL_addstring(&b, f->names[first + i]);
        luaL_addstring(&b, i == n - 1 ? ")" : i == n - 2 ? " or " : ", ");
    }
    luaL_pushresult(&b);
    return -1;
}

static int parse_isp_table(lua_State *L, int idx, SjIspTable *t)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx)) return type_error(L, "engine.isp_table", "a table {M=, H=, isp=}", idx);
    memset(t, 0, sizeof *t);
    const char *axes[2] = {"M", "H"};
    int *nn[2] = {&t->nM, &t->nH};
    double *vals[2] = {t->M, t->H_m};
    for (int a = 0; a < 2; a++) {
        lua_getfield(L, idx, axes[a]);
        if (!lua_istable(L, -1)) {
            lua_pushfstring(L, "engine.isp_table.%s: expected a list of numbers", axes[a]);
            return -1;
        }
        int n = (int)luaL_len(L, -1);
        if (n < 2 || n > SJ_ISP_MAXN) {
            lua_pushfstring(L, "engine.isp_table.%s: needs 2 to %d values (got %d)", axes[a], SJ_ISP_MAXN, n);
            return -1;
        }
        *nn[a] = n;
        for (int i = 1; i <= n; i++) {
            lua_rawgeti(L, -1, i);
            if (!lua_isnumber(L, -1)) {
                lua_pushfstring(L, "engine.isp_table.%s[%d]: expected a number", axes[a], i);
                return -1;
            }
            vals[a][i - 1] = lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
    lua_getfield(L, idx, "isp");
    if (!lua_istable(L, -1) || (int)luaL_len(L, -1) != t->nM) {
        lua_pushfstring(L, "engine.isp_table.isp: expected %d rows (one per M)", t->nM);
        return -1;
    }
    for (int i = 1; i <= t->nM; i++) {
        lua_rawgeti(L, -1, i);
        if (!lua_istable(L, -1) || (int)luaL_len(L, -1) != t->nH) {
            lua_pushfstring(L, "engine.isp_table.isp[%d]: expected %d values (one per H)", i, t->nH);
            return -1;
        }
        for (int j = 1; j <= t->nH; j++) {
            lua_rawgeti(L, -1, j);
            if (!lua_isnumber(L, -1)) {
                lua_pushfstring(L, "engine.isp_table.isp[%d][%d]: expected a number", i, j);
                return -1;
            }
            t->isp[i - 1][j - 1] = lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return 0;
}

static int set_field(lua_State *L, const Field *f, const char *path, int idx, SjScenario *sc)
{
    char *base = (char *)sc;
    switch (f->type) {
    case T_NUM:
        if (lua_type(L, idx) != LUA_TNUMBER) return type_error(L, path, "a number", idx);
        *(double *)(base + f->off) = lua_tonumber(L, idx) * f->scale;
        return 0;
    case T_INT:
        if (!lua_isinteger(L, idx)) {
            if (lua_type(L, idx) == LUA_TNUMBER) {
                double v = lua_tonumber(L, idx);
                if (v == floor(v) && fabs(v) < 9e15) {
                    *(long *)(base + f->off) = (long)v;
                    return 0;
                }
            }
            return type_error(L, path, "an integer", idx);
        }
        *(long *)(base + f->off) = (long)lua_tointeger(L, idx);
        return 0;
    case T_BOOL:
        if (!lua_isboolean(L, idx)) return type_error(L, path, "a boolean", idx);
        *(int *)(base + f->off) = lua_toboolean(L, idx);
        return 0;
    case T_STR: {
        if (lua_type(L, idx) != LUA_TSTRING) return type_error(L, path, "a string", idx);
        size_t len;
        const char *s = lua_tolstring(L, idx, &len);
        if (len >= sizeof sc->name) {
            lua_pushfstring(L, "%s: at most %d characters (got %d)", path, (int)sizeof sc->name - 1, (int)len);
            return -1;
        }
        memcpy(base + f->off, s, len + 1);
        return 0;
    }
    case T_ENUM: {
        int v;
        if (parse_enum(L, f, path, idx, &v)) return -1;
        *(int *)(base + f->off) = v;
        return 0;
    }
    case T_ISP:
        if (lua_type(L, idx) == LUA_TNUMBER) {
            sc->engine.isp = SJ_ISP_CONST;
            sc->engine.isp_const = lua_tonumber(L, idx);
            return 0;
        }
        if (lua_type(L, idx) == LUA_TSTRING) {
            const char *s = lua_tostring(L, idx);
            if (!strcmp(s, "table")) { sc->engine.isp = SJ_ISP_TABLE; return 0; }
            if (!strcmp(s, "fit")) { sc->engine.isp = SJ_ISP_FIT; return 0; }
            lua_pushfstring(L, "%s: unknown value \"%s\" (expected \"table\", \"fit\" or a number in m/s)", path, s);
            return -1;
        }
        return type_error(L, path, "\"table\", \"fit\" or a number", idx);
    case T_ISPTABLE:
        if (lua_isnil(L, idx)) return 0;
        if (parse_isp_table(L, idx, &sc->engine.table)) return -1;
        sc->engine.has_table = 1;
        return 0;
    }
    return 0;
}

static int parse_schedule(lua_State *L, int idx, SjSchedule *s)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx)) return type_error(L, "schedule", "a list of {on, off} pairs", idx);
    lua_Integer n = luaL_len(L, idx);
    if (n > SJ_MAX_BURNS) {
        lua_pushfstring(L, "schedule: at most %d burns (got %d)", SJ_MAX_BURNS, (int)n);
        return -1;
    }
    /* no stray keys: a hash key in a list is a typo */
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > n) {
            const char *k = describe(L, -1);
            lua_pushfstring(L, "schedule: unexpected key %s (expected a list of {on, off} pairs)", k);
            return -1;
        }
    }
    s->n = (int)n;
    for (int i = 1; i <= n; i++) {
        lua_rawgeti(L, idx, i);
        char path[32];
        snprintf(path, sizeof path, "schedule[%d]", i);
        if (!lua_istable(L, -1) || luaL_len(L, -1) != 2) return type_error(L, path, "{on, off}", -1);
        for (int j = 1; j <= 2; j++) {
            lua_rawgeti(L, -1, j);
            if (lua_type(L, -1) != LUA_TNUMBER) {
                snprintf(path, sizeof path, "schedule[%d][%d]", i, j);
                return type_error(L, path, "a number (s)", -1);
            }
            double v = lua_tonumber(L, -1);
            if (j == 1) s->burn[i - 1].on_s = v; else s->burn[i - 1].off_s = v;
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
    return 0;
}

static int parse_group(lua_State *L, const char *group, int idx, SjScenario *sc)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx)) return type_error(L, group, "a table", idx);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        if (lua_type(L, -2) != LUA_TSTRING) {
            const char *k = describe(L, -2);
            lua_pushfstring(L, "%s: field names must be strings (got %s)", group, k);
            return -1;
        }
        const char *key = lua_tostring(L, -2);
        const Field *f = find_field(group, key);
        if (!f) return unknown(L, group, key);
        char path[64];
        size_t gl = strlen(group), kl = strlen(key);
        if (gl + kl + 2 > sizeof path) kl = sizeof path - gl - 2;
        memcpy(path, group, gl);
        path[gl] = '.';
        memcpy(path + gl + 1, key, kl);
        path[gl + 1 + kl] = 0;
        if (set_field(L, f, path, -1, sc)) return -1;
        lua_pop(L, 1);
    }
    return 0;
}

/* the binding's defaults, in core units */
static void defaults(SjScenario *sc)
{
    sj_scenario_default(sc);
    strcpy(sc->name, "unnamed");
    sc->schedule.n = 0;
    for (size_t i = 0; i < NFIELDS; i++) {
        const Field *f = &fields[i];
        if (f->type == T_NUM) *(double *)((char *)sc + f->off) = f->def * f->scale;
    }
}

int sjl_toscenario_msg(lua_State *L, int idx, SjScenario *sc)
{
    idx = lua_absindex(L, idx);
    int top = lua_gettop(L);
    defaults(sc);
    if (!lua_istable(L, idx)) {
        type_error(L, "scenario", "a table", idx);
        goto fail;
    }
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        if (lua_type(L, -2) != LUA_TSTRING) {
            const char *k = describe(L, -2);
            lua_pushfstring(L, "scenario: field names must be strings (got %s)", k);
            goto fail;
        }
        const char *key = lua_tostring(L, -2);
        int rc;
        if (!strcmp(key, "name") || !strcmp(key, "mode"))
            rc = set_field(L, find_field(NULL, key), key, -1, sc);
        else if (!strcmp(key, "schedule"))
            rc = parse_schedule(L, -1, &sc->schedule);
        else if (!strcmp(key, "boost")) {
            if (lua_isnil(L, -1) || (lua_isboolean(L, -1) && !lua_toboolean(L, -1))) {
                sc->boost.kind = SJ_BOOST_NONE;
                rc = 0;
            } else {
                sc->boost.kind = SJ_BOOST_SOLID;
                rc = parse_group(L, "boost", -1, sc);
            }
        } else if (find_field(key, "") || !strcmp(key, "vehicle") || !strcmp(key, "engine") ||
                   !strcmp(key, "start") || !strcmp(key, "integrator") || !strcmp(key, "stop") ||
                   !strcmp(key, "output"))
            rc = parse_group(L, key, -1, sc);
        else
            rc = unknown(L, NULL, key);
        if (rc) goto fail;
        lua_pop(L, 1);
    }
    SjErr err = {0};
    if (sj_scenario_check(sc, &err)) {
        lua_settop(L, top);
        lua_pushstring(L, err.msg);
        return -1;
    }
    lua_settop(L, top);
    return 0;
fail:
    lua_replace(L, top + 1);
    lua_settop(L, top + 1);
    return -1;
}

void sjl_toscenario(lua_State *L, int idx, SjScenario *out)
{
    if (sjl_toscenario_msg(L, idx, out)) lua_error(L);
}

/* {==== the scenario object ====} */

void sjl_fmt_number(char *buf, size_t n, double v)
{
    for (int p = 15; p <= 17; p++) {
        snprintf(buf, n, "%.*g", p, v);
        if (strtod(buf, NULL) == v) return;
    }
}

static void push_field_value(lua_State *L, const Field *f, const SjScenario *sc)
{
    const char *base = (const char *)sc;
    switch (f->type) {
    case T_NUM: {
        double v = *(const double *)(base + f->off) / f->scale;
        /* angles: prefer the decimal the user would have typed */
        char b[32];
        snprintf(b, sizeof b, "%.12g", v);
        double r = strtod(b, NULL);
        if (f->scale != 1 && r * f->scale == *(const double *)(base + f->off)) v = r;
        lua_pushnumber(L, v);
        break;
    }
    case T_INT: lua_pushinteger(L, *(const long *)(base + f->off)); break;
    case T_BOOL: lua_pushboolean(L, *(const int *)(base + f->off)); break;
    case T_STR: lua_pushstring(L, base + f->off); break;
    case T_ENUM: lua_pushstring(L, f->names[*(const int *)(base + f->off)]); break;
    case T_ISP:
        if (sc->engine.isp == SJ_ISP_CONST) lua_pushnumber(L, sc->engine.isp_const);
        else lua_pushstring(L, sc->engine.isp == SJ_ISP_FIT ? "fit" : "table");
        break;
    default: lua_pushnil(L);
    }
}

static void push_isp_table(lua_State *L, const SjIspTable *t)
{
    lua_createtable(L, 0, 3);
    lua_createtable(L, t->nM, 0);
    for (int i = 0; i < t->nM; i++) lua_pushnumber(L, t->M[i]), lua_rawseti(L, -2, i + 1);
    lua_setfield(L, -2, "M");
    lua_createtable(L, t->nH, 0);
    for (int j = 0; j < t->nH; j++) lua_pushnumber(L, t->H_m[j]), lua_rawseti(L, -2, j + 1);
    lua_setfield(L, -2, "H");
    lua_createtable(L, t->nM, 0);
    for (int i = 0; i < t->nM; i++) {
        lua_createtable(L, t->nH, 0);
        for (int j = 0; j < t->nH; j++) lua_pushnumber(L, t->isp[i][j]), lua_rawseti(L, -2, j + 1);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "isp");
}

void sjl_pushschedule(lua_State *L, const SjSchedule *s)
{
    lua_createtable(L, s->n, 0);
    for (int i = 0; i < s->n; i++) {
        lua_createtable(L, 2, 0);
        lua_pushnumber(L, s->burn[i].on_s);
        lua_rawseti(L, -2, 1);
        lua_pushnumber(L, s->burn[i].off_s);
        lua_rawseti(L, -2, 2);
        lua_rawseti(L, -2, i + 1);
    }
}

void sjl_pushscenario(lua_State *L, const SjScenario *sc)
{
    lua_createtable(L, 0, 10);
    const char *group = "";
    for (size_t i = 0; i < NFIELDS; i++) {
        const Field *f = &fields[i];
        if (f->group == NULL) {
            push_field_value(L, f, sc);
            lua_setfield(L, -2, f->key);
            continue;
        }
        if (!strcmp(f->group, "boost") && sc->boost.kind == SJ_BOOST_NONE) continue;
        if (strcmp(group, f->group)) {
            if (*group) lua_setfield(L, -2, group);
            group = f->group;
            lua_newtable(L);
        }
        if (f->type == T_ISPTABLE) {
            if (sc->engine.has_table) push_isp_table(L, &sc->engine.table), lua_setfield(L, -2, f->key);
            continue;
        }
        push_field_value(L, f, sc);
        lua_setfield(L, -2, f->key);
    }
    if (*group) lua_setfield(L, -2, group);
    sjl_pushschedule(L, &sc->schedule);
    lua_setfield(L, -2, "schedule");
    luaL_setmetatable(L, SJL_SCENARIO);
}

/* copies v (any Lua value) deeply; tables only (no cycles in scenarios) */
static void deep_copy(lua_State *L, int idx, int depth)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx) || depth > 8) {
        lua_pushvalue(L, idx);
        return;
    }
    lua_newtable(L);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pushvalue(L, -2);
        deep_copy(L, -2, depth + 1);
        lua_rawset(L, -5);
        lua_pop(L, 1);
    }
}

void sjl_pushscenario_from(lua_State *L, int idx)
{
    SjScenario sc;
    idx = lua_absindex(L, idx);
    sjl_toscenario(L, idx, &sc);
    /* normalised: every field present; the values the user gave are kept
     * as given (so tostring() shows 85, not 85.00000000000001) */
    lua_createtable(L, 0, 10);
    int R = lua_gettop(L);
    for (size_t i = 0; i < NFIELDS;) {
        const Field *f = &fields[i];
        if (!f->group) {
            lua_getfield(L, idx, f->key);
            if (lua_isnil(L, -1)) lua_pop(L, 1), push_field_value(L, f, &sc);
            lua_setfield(L, R, f->key);
            i++;
            continue;
        }
        const char *g = f->group;
        size_t j = i;
        while (j < NFIELDS && fields[j].group && !strcmp(fields[j].group, g)) j++;
        if (!strcmp(g, "boost") && sc.boost.kind == SJ_BOOST_NONE) {
            i = j;
            continue;
        }
        lua_getfield(L, idx, g);
        int U = lua_gettop(L);
        lua_newtable(L);
        int N = lua_gettop(L);
        for (size_t k = i; k < j; k++) {
            const Field *fk = &fields[k];
            int have = 0;
            if (lua_istable(L, U)) {
                lua_getfield(L, U, fk->key);
                have = !lua_isnil(L, -1);
                if (have) deep_copy(L, -1, 0), lua_remove(L, -2);
                else lua_pop(L, 1);
            }
            if (!have) {
                if (fk->type == T_ISPTABLE) continue;
                push_field_value(L, fk, &sc);
            }
            lua_setfield(L, N, fk->key);
        }
        lua_setfield(L, R, g);
        lua_pop(L, 1);
        i = j;
    }
    lua_getfield(L, idx, "schedule");
    if (lua_isnil(L, -1)) {
        lua_pop(L, 1);
        lua_newtable(L);
    } else {
        deep_copy(L, -1, 0);
        lua_remove(L, -2);
    }
    lua_setfield(L, R, "schedule");
    luaL_setmetatable(L, SJL_SCENARIO);
}

/* {==== tostring, with ====} */

/* The source is built as a list of pieces in a Lua table and joined at
 * the end: a luaL_Buffer may not be used while other values come and go
 * on the stack, and reading the scenario needs the stack. */
typedef struct Out {
    lua_State *L;
    int t; /* the pieces table */
    int n;
} Out;

static void out_add(Out *o, const char *s, size_t len)
{
    lua_pushlstring(o->L, s, len);
    lua_rawseti(o->L, o->t, ++o->n);
}

static void out_str(Out *o, const char *s) { out_add(o, s, strlen(s)); }

static void put_key(Out *o, const char *k)
{
    out_str(o, k);
    out_str(o, " = ");
}

static void put_value(Out *o, int idx)
{
    lua_State *L = o->L;
    idx = lua_absindex(L, idx);
    char num[40];
    switch (lua_type(L, idx)) {
    case LUA_TNUMBER:
        if (lua_isinteger(L, idx))
            snprintf(num, sizeof num, "%lld", (long long)lua_tointeger(L, idx));
        else
            sjl_fmt_number(num, sizeof num, lua_tonumber(L, idx));
        out_str(o, num);
        break;
    case LUA_TBOOLEAN: out_str(o, lua_toboolean(L, idx) ? "true" : "false"); break;
    case LUA_TSTRING: {
        size_t len;
        const char *s = lua_tolstring(L, idx, &len);
        out_str(o, "\"");
        size_t run = 0; /* bytes that need no escape, written in one piece */
        for (size_t i = 0; i <= len; i++) {
            unsigned char c = i < len ? (unsigned char)s[i] : 0;
            int esc = i < len && (c == '"' || c == '\\' || c < 32 || c == 127);
            if (i == len || esc) {
                if (i > run) out_add(o, s + run, i - run);
                if (esc) {
                    if (c == '"' || c == '\\') snprintf(num, sizeof num, "\\%c", c);
                    else snprintf(num, sizeof num, "\\%03d", c);
                    out_str(o, num);
                }
                run = i + 1;
            }
        }
        out_str(o, "\"");
        break;
    }
    case LUA_TTABLE: {
        lua_Integer n = luaL_len(L, idx);
        out_str(o, "{");
        if (n > 0) {
            for (lua_Integer i = 1; i <= n; i++) {
                lua_rawgeti(L, idx, i);
                if (i > 1) out_str(o, ", ");
                put_value(o, -1);
                lua_pop(L, 1);
            }
        } else {
            int first = 1;
            lua_pushnil(L);
            while (lua_next(L, idx)) {
                if (lua_type(L, -2) == LUA_TSTRING) {
                    out_str(o, first ? " " : ", ");
                    put_key(o, lua_tostring(L, -2));
                    put_value(o, -1);
                    first = 0;
                }
                lua_pop(L, 1);
            }
            if (!first) out_str(o, " ");
        }
        out_str(o, "}");
        break;
    }
    default: out_str(o, "nil");
    }
}

/* Lua source that loads back to an equal scenario; fields in schema order */
static int sc_tostring(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    lua_newtable(L);
    Out o = {L, lua_gettop(L), 0};
    out_str(&o, "return {\n");
    for (int g = 0; groups[g]; g++) {
        lua_getfield(L, 1, groups[g]);
        if (lua_isnil(L, -1)) {
            lua_pop(L, 1);
            continue;
        }
        out_str(&o, "  ");
        put_key(&o, groups[g]);
        if (lua_istable(L, -1) && strcmp(groups[g], "schedule")) {
            /* a group: its fields in schema order */
            int t = lua_gettop(L), first = 1;
            out_str(&o, "{");
            for (size_t i = 0; i < NFIELDS; i++) {
                if (!fields[i].group || strcmp(fields[i].group, groups[g])) continue;
                lua_getfield(L, t, fields[i].key);
                if (!lua_isnil(L, -1)) {
                    out_str(&o, first ? " " : ", ");
                    put_key(&o, fields[i].key);
                    put_value(&o, -1);
                    first = 0;
                }
                lua_pop(L, 1);
            }
            out_str(&o, first ? "}" : " }");
        } else {
            put_value(&o, -1);
        }
        out_str(&o, ",\n");
        lua_pop(L, 1);
    }
    out_str(&o, "}\n");
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 1; i <= o.n; i++) {
        lua_rawgeti(L, o.t, i);
        luaL_addvalue(&b);
    }
    luaL_pushresult(&b);
    return 1;
}

/* sc:with{...}: a modified copy; groups merge key by key, "group.key"
 * paths set one field, schedule is replaced, boost = false removes it. */
static int sc_with(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, 2, LUA_TTABLE);
    deep_copy(L, 1, 0);
    int C = lua_gettop(L);
    lua_pushnil(L);
    while (lua_next(L, 2)) {
        if (lua_type(L, -2) != LUA_TSTRING) return luaL_error(L, "with: field names must be strings");
        const char *key = lua_tostring(L, -2);
        const char *dot = strchr(key, '.');
        if (dot) {
            lua_pushlstring(L, key, (size_t)(dot - key));
            lua_rawget(L, C);
            if (!lua_istable(L, -1)) {
                lua_pop(L, 1);
                lua_newtable(L);
                lua_pushlstring(L, key, (size_t)(dot - key));
                lua_pushvalue(L, -2);
                lua_rawset(L, C);
            }
            deep_copy(L, -2, 0);
            lua_setfield(L, -2, dot + 1);
            lua_pop(L, 1);
        } else if (lua_istable(L, -1) && strcmp(key, "schedule") && find_field(key, "") == NULL &&
                   (!strcmp(key, "vehicle") || !strcmp(key, "engine") || !strcmp(key, "boost") ||
                    !strcmp(key, "start") || !strcmp(key, "integrator") || !strcmp(key, "stop") ||
                    !strcmp(key, "output"))) {
            lua_getfield(L, C, key);
            if (!lua_istable(L, -1)) {
                lua_pop(L, 1);
                lua_newtable(L);
                lua_pushvalue(L, -1);
                lua_setfield(L, C, key);
            }
            int G = lua_gettop(L);
            lua_pushnil(L);
            while (lua_next(L, G - 1)) {
                lua_pushvalue(L, -2);
                deep_copy(L, -2, 0);
                lua_rawset(L, G);
                lua_pop(L, 1);
            }
            lua_pop(L, 1);
        } else {
            lua_pushvalue(L, -2);
            if (lua_isboolean(L, -2) && !lua_toboolean(L, -2) && !strcmp(key, "boost"))
                lua_pushnil(L);
            else
                deep_copy(L, -2, 0);
            lua_rawset(L, C);
        }
        lua_pop(L, 1);
    }
    /* a default boost comes back as "solid": drop its stale fields only if removed */
    sjl_pushscenario_from(L, C);
    return 1;
}

static int sc_copy(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    sjl_pushscenario_from(L, 1);
    return 1;
}

static int l_scenario(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    sjl_pushscenario_from(L, 1);
    return 1;
}

/* sj.fields(): the schema, for the TUI and documentation */
static int l_fields(lua_State *L)
{
    lua_createtable(L, (int)NFIELDS, 0);
    for (size_t i = 0; i < NFIELDS; i++) {
        const Field *f = &fields[i];
        lua_createtable(L, 0, 6);
        if (f->group) {
            lua_pushfstring(L, "%s.%s", f->group, f->key);
            lua_setfield(L, -2, "path");
            lua_pushstring(L, f->group);
        } else {
            lua_pushstring(L, f->key);
            lua_setfield(L, -2, "path");
            lua_pushstring(L, "");
        }
        lua_setfield(L, -2, "group");
        lua_pushstring(L, f->key);
        lua_setfield(L, -2, "key");
        static const char *const tn[] = {"number", "integer", "boolean", "string", "enum", "isp", "isp_table"};
        lua_pushstring(L, tn[f->type]);
        lua_setfield(L, -2, "type");
        lua_pushstring(L, f->unit);
        lua_setfield(L, -2, "unit");
        if (f->type == T_NUM) lua_pushnumber(L, f->def);
        else if (f->sdef) lua_pushstring(L, f->sdef);
        else if (f->type == T_INT) lua_pushinteger(L, (lua_Integer)f->def);
        else if (f->type == T_BOOL) lua_pushboolean(L, 0);
        else lua_pushnil(L);
        lua_setfield(L, -2, "default");
        if (f->names) {
            lua_newtable(L);
            int n = 0;
            for (int k = f->names == kind_names ? 1 : 0; f->names[k]; k++) {
                lua_pushstring(L, f->names[k]);
                lua_rawseti(L, -2, ++n);
            }
            lua_setfield(L, -2, "values");
        }
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
}

void sjl_open_scenario(lua_State *L)
{
    if (luaL_newmetatable(L, SJL_SCENARIO)) {
        static const luaL_Reg m[] = {{"with", sc_with}, {"copy", sc_copy}, {NULL, NULL}};
        lua_newtable(L);
        luaL_setfuncs(L, m, 0);
        lua_setfield(L, -2, "__index");
        lua_pushcfunction(L, sc_tostring);
        lua_setfield(L, -2, "__tostring");
        lua_pushliteral(L, "skipjet.Scenario");
        lua_setfield(L, -2, "__name");
    }
    lua_pop(L, 1);
    static const luaL_Reg f[] = {{"scenario", l_scenario}, {"fields", l_fields}, {NULL, NULL}};
    luaL_setfuncs(L, f, 0);
}

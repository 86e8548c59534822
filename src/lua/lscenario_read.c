/* A scenario table -> SjScenario, strictly: every key must be a field of
 * the schema (at any depth: lists hold only their items), every value of
 * its row's type; then the core checks bounds and the rules between
 * fields. Each failure pushes one message naming the full path. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lscenario.h"

/* {==== messages ====} */

const char *sjl_printable(const char *s, size_t len, char *buf, size_t n)
{
    size_t k = 0, max = n - 4 < 40 ? n - 4 : 40;
    for (size_t i = 0; i < len && k < max; i++)
        buf[k++] = (unsigned char)s[i] < 32 || s[i] == 127 ? '?' : s[i];
    if (len > max) memcpy(buf + k, "...", 3), k += 3;
    buf[k] = 0;
    return buf;
}

const char *sjl_describe(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    char b[64];
    switch (lua_type(L, idx)) {
    case LUA_TSTRING: {
        size_t len;
        const char *s = lua_tolstring(L, idx, &len);
        return lua_pushfstring(L, "string \"%s\"", sjl_printable(s, len, b, sizeof b));
    }
    case LUA_TNUMBER: sjl_fmt_number(b, sizeof b, lua_tonumber(L, idx)); return lua_pushstring(L, b);
    case LUA_TBOOLEAN: return lua_pushstring(L, lua_toboolean(L, idx) ? "true" : "false");
    default: return lua_pushstring(L, luaL_typename(L, idx));
    }
}

int sjl_type_error(lua_State *L, const char *path, const char *want, int idx)
{
    const char *got = sjl_describe(L, idx);
    lua_pushfstring(L, "%s: expected %s (got %s)", path, want, got);
    lua_remove(L, -2);
    return -1;
}

/* edit distance, case-insensitive, for "did you mean" */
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

/* Copies into best the name nearest to key: a key of the group, or at the
 * top level (glen 0) a top-level field or a group; returns the distance. */
static size_t nearest(const char *group, size_t glen, const char *key, char *best, size_t n)
{
    size_t dist = 99;
    best[0] = 0;
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *f = &sj_fields[i];
        size_t g = sj_field_group_len(f);
        char name[32];
        if (glen && (g != glen || strncmp(f->path, group, glen))) continue;
        if (glen || !g) snprintf(name, sizeof name, "%s", sj_field_key(f));
        else snprintf(name, sizeof name, "%.*s", (int)g, f->path);
        size_t d = lev(key, name);
        if (d < dist) dist = d, snprintf(best, n, "%s", name);
    }
    return dist;
}

/* pushes "path: unknown field (did you mean X?)" */
static int unknown(lua_State *L, const char *group, size_t glen, const char *key, size_t klen)
{
    char k[64], best[32];
    sjl_printable(key, klen, k, sizeof k);
    size_t d = nearest(group, glen, k, best, sizeof best);
    const char *sep = glen ? "." : "";
    if (best[0] && (d <= 2 || d * 2 <= strlen(k)))
        lua_pushfstring(L, "%s%s%s: unknown field (did you mean %s?)", glen ? group : "", sep, k, best);
    else
        lua_pushfstring(L, "%s%s%s: unknown field", glen ? group : "", sep, k);
    return -1;
}

/* {==== lists and values ====} */

/* Every key of the table at idx is an integer 1..n (a list holds only its
 * items: a hash key there is a typo or junk). */
static int check_list(lua_State *L, int idx, lua_Integer n, const char *path, const char *what)
{
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > n) {
            const char *k = sjl_describe(L, -1);
            lua_pushfstring(L, "%s: unexpected key %s (expected %s)", path, k, what);
            return -1;
        }
    }
    return 0;
}

/* list item i of the table at idx, a number (not a numeric string) */
static int list_number(lua_State *L, int idx, lua_Integer i, const char *path, const char *want, double *out)
{
    lua_rawgeti(L, idx, i);
    if (lua_type(L, -1) != LUA_TNUMBER) return sjl_type_error(L, path, want, -1);
    *out = lua_tonumber(L, -1);
    lua_pop(L, 1);
    return 0;
}

/* a list of 2..SJ_ISP_MAXN numbers at field `axis` of the Isp table at idx */
static int isp_axis(lua_State *L, int idx, const char *axis, double *vals, int *n)
{
    char path[48];
    snprintf(path, sizeof path, "engine.isp_table.%s", axis);
    lua_pushstring(L, axis);
    if (lua_rawget(L, idx) != LUA_TTABLE) return sjl_type_error(L, path, "a list of numbers", -1);
    int t = lua_gettop(L);
    lua_Integer len = (lua_Integer)lua_rawlen(L, t);
    if (len < 2 || len > SJ_ISP_MAXN) {
        lua_pushfstring(L, "%s: needs 2 to %d values (got %d)", path, SJ_ISP_MAXN, (int)len);
        return -1;
    }
    if (check_list(L, t, len, path, "a list of numbers")) return -1;
    *n = (int)len;
    for (int i = 1; i <= *n; i++) {
        char ipath[64];
        snprintf(ipath, sizeof ipath, "%s[%d]", path, i);
        if (list_number(L, t, i, ipath, "a number", &vals[i - 1])) return -1;
    }
    lua_pop(L, 1);
    return 0;
}

/* the isp rows of the Isp table at idx: nM lists of nH numbers */
static int isp_values(lua_State *L, int idx, SjIspTable *t)
{
    char path[48];
    lua_pushliteral(L, "isp");
    lua_rawget(L, idx);
    int v = lua_gettop(L);
    if (!lua_istable(L, v) || (int)lua_rawlen(L, v) != t->nM) {
        lua_pushfstring(L, "engine.isp_table.isp: expected %d rows (one per M)", t->nM);
        return -1;
    }
    if (check_list(L, v, t->nM, "engine.isp_table.isp", "one row per M")) return -1;
    for (int i = 1; i <= t->nM; i++) {
        snprintf(path, sizeof path, "engine.isp_table.isp[%d]", i);
        lua_rawgeti(L, v, i);
        int row = lua_gettop(L);
        if (!lua_istable(L, row) || (int)lua_rawlen(L, row) != t->nH) {
            lua_pushfstring(L, "%s: expected %d values (one per H)", path, t->nH);
            return -1;
        }
        if (check_list(L, row, t->nH, path, "one value per H")) return -1;
        for (int j = 1; j <= t->nH; j++) {
            char jpath[64];
            snprintf(jpath, sizeof jpath, "%s[%d]", path, j);
            if (list_number(L, row, j, jpath, "a number", &t->isp[i - 1][j - 1])) return -1;
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return 0;
}

static int parse_isp_table(lua_State *L, int idx, SjIspTable *t)
{
    if (!lua_istable(L, idx)) return sjl_type_error(L, "engine.isp_table", "a table {M=, H=, isp=} or a file name", idx);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
        if (!k || (strcmp(k, "M") && strcmp(k, "H") && strcmp(k, "isp")) || lua_rawlen(L, -1) != strlen(k)) {
            const char *d = sjl_describe(L, -1);
            lua_pushfstring(L, "engine.isp_table: unexpected key %s (expected M, H and isp)", d);
            return -1;
        }
    }
    memset(t, 0, sizeof *t);
    if (isp_axis(L, idx, "M", t->M, &t->nM) || isp_axis(L, idx, "H", t->H_m, &t->nH)) return -1;
    return isp_values(L, idx, t);
}

/* engine.isp_table = "file.csv": a grid of M and H of at most
 * SJ_ISP_MAXN nodes per axis, checked here so that the message names the
 * file */
static int isp_table_file(lua_State *L, int idx, SjIspTable *t)
{
    SjGrid g;
    if (sjl_table_file(L, "engine.isp_table", idx, &g)) return -1;
    size_t len;
    const char *path = lua_tolstring(L, idx, &len);
    char shown[64];
    sjl_printable(path, len, shown, sizeof shown);
    if (g.nH == 0) {
        lua_pushfstring(L, "engine.isp_table: \"%s\": expected a grid of M and H (header \"M \\ H_km,...\")", shown);
        return -1;
    }
    if (g.nM > SJ_ISP_MAXN || g.nH > SJ_ISP_MAXN) {
        lua_pushfstring(L, "engine.isp_table: \"%s\": needs 2 to %d Mach numbers and altitudes (got %d x %d)", shown,
                        SJ_ISP_MAXN, g.nM, g.nH);
        return -1;
    }
    memset(t, 0, sizeof *t);
    t->nM = g.nM, t->nH = g.nH;
    memcpy(t->M, g.M, sizeof t->M);
    memcpy(t->H_m, g.H_m, sizeof t->H_m);
    for (int i = 0; i < g.nM; i++) memcpy(t->isp[i], g.v[i], sizeof t->isp[i]);
    SjErr err;
    if (sj_isp_table_check(t, &err)) {
        lua_pushfstring(L, "%s (in \"%s\")", err.msg, shown);
        return -1;
    }
    return 0;
}

/* {==== aerodynamic tables: {M =, cx =} or {M =, H =, cx = {{...}}} ====} */

/* a list of 2..SJ_GRID_MAXN numbers at key of the table at idx */
static int grid_axis(lua_State *L, int idx, const char *field, const char *key, double *vals, int *n)
{
    char path[64];
    snprintf(path, sizeof path, "%s.%s", field, key);
    lua_pushstring(L, key);
    if (lua_rawget(L, idx) != LUA_TTABLE) return sjl_type_error(L, path, "a list of numbers", -1);
    int t = lua_gettop(L);
    lua_Integer len = (lua_Integer)lua_rawlen(L, t);
    if (len < 2 || len > SJ_GRID_MAXN) {
        lua_pushfstring(L, "%s: needs 2 to %d values (got %d)", path, SJ_GRID_MAXN, (int)len);
        return -1;
    }
    if (check_list(L, t, len, path, "a list of numbers")) return -1;
    *n = (int)len;
    for (int i = 1; i <= *n; i++) {
        char ipath[80];
        snprintf(ipath, sizeof ipath, "%s[%d]", path, i);
        if (list_number(L, t, i, ipath, "a number", &vals[i - 1])) return -1;
    }
    lua_pop(L, 1);
    return 0;
}

/* the values at key: nM numbers (1-D) or nM rows of nH numbers */
static int grid_values(lua_State *L, int idx, const char *field, const char *key, SjGrid *g)
{
    char path[64], ipath[80], jpath[96];
    snprintf(path, sizeof path, "%s.%s", field, key);
    lua_pushstring(L, key);
    lua_rawget(L, idx);
    int v = lua_gettop(L);
    if (!lua_istable(L, v) || (int)lua_rawlen(L, v) != g->nM) {
        lua_pushfstring(L, "%s: expected %d %s (one per M)", path, g->nM, g->nH ? "rows" : "values");
        return -1;
    }
    if (check_list(L, v, g->nM, path, "one entry per M")) return -1;
    for (int i = 1; i <= g->nM; i++) {
        snprintf(ipath, sizeof ipath, "%s[%d]", path, i);
        if (!g->nH) {
            if (list_number(L, v, i, ipath, "a number", &g->v[i - 1][0])) return -1;
            continue;
        }
        lua_rawgeti(L, v, i);
        int row = lua_gettop(L);
        if (!lua_istable(L, row) || (int)lua_rawlen(L, row) != g->nH) {
            lua_pushfstring(L, "%s: expected %d values (one per H)", ipath, g->nH);
            return -1;
        }
        if (check_list(L, row, g->nH, ipath, "one value per H")) return -1;
        for (int j = 1; j <= g->nH; j++) {
            snprintf(jpath, sizeof jpath, "%s[%d]", ipath, j);
            if (list_number(L, row, j, jpath, "a number", &g->v[i - 1][j - 1])) return -1;
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return 0;
}

static int parse_aero_table(lua_State *L, const SjField *f, int idx, SjGrid *g)
{
    char key[16], want[96];
    snprintf(key, sizeof key, "%.*s", (int)strlen(sj_field_key(f)) - 6, sj_field_key(f));
    if (lua_type(L, idx) == LUA_TSTRING) return sjl_table_file(L, f->path, idx, g);
    snprintf(want, sizeof want, "a table {M=, %s=} or {M=, H=, %s=}, or a file name", key, key);
    if (!lua_istable(L, idx)) return sjl_type_error(L, f->path, want, idx);
    int has_H = 0;
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
        if (!k || (strcmp(k, "M") && strcmp(k, "H") && strcmp(k, key)) || lua_rawlen(L, -1) != strlen(k)) {
            const char *d = sjl_describe(L, -1);
            lua_pushfstring(L, "%s: unexpected key %s (expected M, %s and optionally H)", f->path, d, key);
            return -1;
        }
        has_H |= !strcmp(k, "H");
    }
    memset(g, 0, sizeof *g);
    if (grid_axis(L, idx, f->path, "M", g->M, &g->nM)) return -1;
    if (has_H && grid_axis(L, idx, f->path, "H", g->H_m, &g->nH)) return -1;
    return grid_values(L, idx, f->path, key, g);
}

/* the keys of burn b: 1, 2 and optionally "throttle" */
static int check_burn_keys(lua_State *L, int b, const char *path)
{
    lua_pushnil(L);
    while (lua_next(L, b)) {
        lua_pop(L, 1);
        int ok = lua_isinteger(L, -1) ? lua_tointeger(L, -1) == 1 || lua_tointeger(L, -1) == 2
                                      : lua_type(L, -1) == LUA_TSTRING && lua_rawlen(L, -1) == 8 &&
                                            !strcmp(lua_tostring(L, -1), "throttle");
        if (!ok) {
            const char *k = sjl_describe(L, -1);
            lua_pushfstring(L, "%s: unexpected key %s (expected {on, off} or {on, off, throttle = x})", path, k);
            return -1;
        }
    }
    return 0;
}

/* burn i's throttle, when given: a number in (0, 1] */
static int burn_throttle(lua_State *L, int b, const char *path, double *out)
{
    *out = 0; /* not given: full */
    lua_pushliteral(L, "throttle");
    if (lua_rawget(L, b) == LUA_TNIL) {
        lua_pop(L, 1);
        return 0;
    }
    char tpath[48];
    snprintf(tpath, sizeof tpath, "%s.throttle", path);
    if (lua_type(L, -1) != LUA_TNUMBER) return sjl_type_error(L, tpath, "a number in (0, 1]", -1);
    double v = lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!(v > 0 && v <= 1)) {
        char got[32];
        snprintf(got, sizeof got, "%g", sj_printable(v));
        lua_pushfstring(L, "%s: must be in (0, 1] (got %s)", tpath, got);
        return -1;
    }
    *out = v;
    return 0;
}

static int parse_schedule(lua_State *L, int idx, SjSchedule *s)
{
    if (!lua_istable(L, idx)) return sjl_type_error(L, "schedule", "a list of {on, off} pairs", idx);
    lua_Integer n = (lua_Integer)lua_rawlen(L, idx);
    if (n > SJ_MAX_BURNS) {
        lua_pushfstring(L, "schedule: at most %d burns (got %d)", SJ_MAX_BURNS, (int)n);
        return -1;
    }
    if (check_list(L, idx, n, "schedule", "a list of {on, off} pairs")) return -1;
    s->n = (int)n;
    for (int i = 1; i <= n; i++) {
        char path[32], ipath[40];
        snprintf(path, sizeof path, "schedule[%d]", i);
        lua_rawgeti(L, idx, i);
        int b = lua_gettop(L);
        if (!lua_istable(L, b) || lua_rawlen(L, b) != 2) return sjl_type_error(L, path, "{on, off}", b);
        if (check_burn_keys(L, b, path)) return -1;
        if (burn_throttle(L, b, path, &s->burn[i - 1].throttle)) return -1;
        snprintf(ipath, sizeof ipath, "%s[1]", path);
        if (list_number(L, b, 1, ipath, "a number (s)", &s->burn[i - 1].on_s)) return -1;
        snprintf(ipath, sizeof ipath, "%s[2]", path);
        if (list_number(L, b, 2, ipath, "a number (s)", &s->burn[i - 1].off_s)) return -1;
        lua_pop(L, 1);
    }
    return 0;
}

/* the keys of bank node i: 1 and "t" */
static int check_node_keys(lua_State *L, int b, const char *path)
{
    lua_pushnil(L);
    while (lua_next(L, b)) {
        lua_pop(L, 1);
        int ok = lua_isinteger(L, -1) ? lua_tointeger(L, -1) == 1
                                      : lua_type(L, -1) == LUA_TSTRING && lua_rawlen(L, -1) == 1 &&
                                            !strcmp(lua_tostring(L, -1), "t");
        if (!ok) {
            const char *k = sjl_describe(L, -1);
            lua_pushfstring(L, "%s: unexpected key %s (expected {t = s, deg})", path, k);
            return -1;
        }
    }
    return 0;
}

/* vehicle.bank as a schedule { {t = s, deg}, ... } (the core checks the values) */
static int parse_bank(lua_State *L, const SjField *f, int idx, SjBankSchedule *b)
{
    lua_Integer n = (lua_Integer)lua_rawlen(L, idx);
    if (n < 1 || n > SJ_BANK_MAXN) {
        lua_pushfstring(L, "%s: a schedule has 1 to %d nodes (got %d)", f->path, SJ_BANK_MAXN, (int)n);
        return -1;
    }
    if (check_list(L, idx, n, f->path, "a list of {t = s, deg} nodes")) return -1;
    b->n = (int)n;
    for (int i = 1; i <= n; i++) {
        char path[40], ipath[48];
        snprintf(path, sizeof path, "%s[%d]", f->path, i);
        lua_rawgeti(L, idx, i);
        int node = lua_gettop(L);
        if (!lua_istable(L, node)) return sjl_type_error(L, path, "{t = s, deg}", node);
        if (check_node_keys(L, node, path)) return -1;
        lua_pushliteral(L, "t");
        lua_rawget(L, node);
        snprintf(ipath, sizeof ipath, "%s.t", path);
        if (lua_type(L, -1) != LUA_TNUMBER) return sjl_type_error(L, ipath, "a time in s", -1);
        b->t[i - 1] = lua_tonumber(L, -1);
        lua_pop(L, 1);
        snprintf(ipath, sizeof ipath, "%s[1]", path);
        if (list_number(L, node, 1, ipath, "a bank angle in deg", &b->sigma[i - 1])) return -1;
        b->sigma[i - 1] *= f->scale;
        lua_pop(L, 1);
    }
    return 0;
}

/* {==== one field ====} */

static int parse_enum(lua_State *L, const SjField *f, int idx, int *out)
{
    if (lua_type(L, idx) != LUA_TSTRING) return sjl_type_error(L, f->path, "a string", idx);
    size_t len;
    const char *s = lua_tolstring(L, idx, &len);
    int first = f->flags & SJ_FF_SWITCH ? 1 : 0, n = sj_field_nnames(f);
    for (int i = first; i < n; i++)
        if (len == strlen(f->names[i]) && !strcmp(s, f->names[i])) {
            *out = i;
            return 0;
        }
    /* "(expected a, b or c)"; an Isp source may also be a number */
    char list[160] = "", b[64];
    size_t k = 0;
    int items = n - first + (f->type == SJ_FT_ISP);
    for (int i = 0; i < items && k < sizeof list; i++) {
        const char *item = i < n - first ? f->names[first + i] : "a number in m/s";
        k += (size_t)snprintf(list + k, sizeof list - k, "%s%s", i == 0 ? "" : i == items - 1 ? " or " : ", ",
                              item);
    }
    lua_pushfstring(L, "%s: unknown value \"%s\" (expected %s)", f->path, sjl_printable(s, len, b, sizeof b),
                    list);
    return -1;
}

static int set_integer(lua_State *L, const SjField *f, int idx, long *out)
{
    if (lua_isinteger(L, idx)) {
        *out = (long)lua_tointeger(L, idx);
        return 0;
    }
    double v = lua_type(L, idx) == LUA_TNUMBER ? lua_tonumber(L, idx) : 0.5; /* 0.5: not one */
    if (v != floor(v) || !(fabs(v) < 9e15)) return sjl_type_error(L, f->path, "an integer", idx);
    *out = (long)v;
    return 0;
}

static int set_string(lua_State *L, const SjField *f, int idx, char *out)
{
    if (lua_type(L, idx) != LUA_TSTRING) return sjl_type_error(L, f->path, "a string", idx);
    size_t len;
    const char *s = lua_tolstring(L, idx, &len);
    SjErr err;
    if (sj_field_check_text(f, s, len, &err)) {
        lua_pushstring(L, err.msg);
        return -1;
    }
    memcpy(out, s, len + 1);
    return 0;
}

static int set_isp(lua_State *L, const SjField *f, int idx, SjScenario *sc)
{
    int *src = sj_field_ptr(f, sc);
    if (lua_type(L, idx) == LUA_TNUMBER) {
        *src = sj_field_nnames(f);
        *(double *)((char *)sc + f->aux) = lua_tonumber(L, idx) * f->scale;
        return 0;
    }
    if (lua_type(L, idx) != LUA_TSTRING)
        return sjl_type_error(L, f->path, "\"table\", \"fit\" or a number", idx);
    return parse_enum(L, f, idx, src);
}

static int set_field(lua_State *L, const SjField *f, int idx, SjScenario *sc)
{
    void *p = sj_field_ptr(f, sc);
    switch (f->type) {
    case SJ_FT_NUMBER:
        if (lua_type(L, idx) != LUA_TNUMBER) return sjl_type_error(L, f->path, "a number", idx);
        *(double *)p = lua_tonumber(L, idx) * f->scale;
        return 0;
    case SJ_FT_INTEGER: return set_integer(L, f, idx, p);
    case SJ_FT_BOOLEAN:
        if (!lua_isboolean(L, idx)) return sjl_type_error(L, f->path, "a boolean", idx);
        *(int *)p = lua_toboolean(L, idx);
        return 0;
    case SJ_FT_STRING: return set_string(L, f, idx, p);
    case SJ_FT_ENUM: return parse_enum(L, f, idx, p);
    case SJ_FT_ISP: return set_isp(L, f, idx, sc);
    case SJ_FT_ISP_TABLE:
        if (lua_type(L, idx) == LUA_TSTRING ? isp_table_file(L, idx, p) : parse_isp_table(L, idx, p)) return -1;
        *(int *)((char *)sc + f->aux) = 1;
        return 0;
    case SJ_FT_AERO_TABLE:
        if (parse_aero_table(L, f, idx, p)) return -1;
        *(int *)((char *)sc + f->aux) = 1;
        return 0;
    case SJ_FT_SCHEDULE: return parse_schedule(L, idx, p);
    case SJ_FT_BANK: {
        SjBankSchedule *b = (void *)((char *)sc + f->aux);
        b->n = 0;
        *(double *)p = 0;
        if (lua_type(L, idx) == LUA_TNUMBER) {
            *(double *)p = lua_tonumber(L, idx) * f->scale;
            return 0;
        }
        if (!lua_istable(L, idx)) return sjl_type_error(L, f->path, "a number or a schedule { {t = s, deg}, ... }", idx);
        return parse_bank(L, f, idx, b);
    }
    case SJ_FT_COUNT: break;
    }
    return 0;
}

/* {==== groups and the whole table ====} */

/* the key at -2 of a lua_next loop, if it is a string without NULs */
static const char *string_key(lua_State *L, size_t *len)
{
    if (lua_type(L, -2) != LUA_TSTRING) return NULL;
    const char *k = lua_tolstring(L, -2, len);
    return strlen(k) == *len ? k : NULL;
}

static int parse_group(lua_State *L, const char *group, size_t glen, int idx, SjScenario *sc)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx)) return sjl_type_error(L, group, "a table", idx);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        size_t klen;
        const char *key = string_key(L, &klen);
        if (!key && lua_type(L, -2) != LUA_TSTRING) {
            const char *k = sjl_describe(L, -2);
            lua_pushfstring(L, "%s: field names must be strings (got %s)", group, k);
            return -1;
        }
        const SjField *f = key ? sj_field_lookup(group, glen, key) : NULL;
        if (!f) return unknown(L, group, glen, lua_tostring(L, -2), lua_rawlen(L, -2));
        if (set_field(L, f, lua_gettop(L), sc)) return -1;
        lua_pop(L, 1);
    }
    return 0;
}

/* the top-level key at -2 with its value at -1 */
static int parse_top(lua_State *L, SjScenario *sc)
{
    size_t len;
    const char *key = string_key(L, &len);
    if (!key) {
        if (lua_type(L, -2) == LUA_TSTRING) return unknown(L, "", 0, lua_tostring(L, -2), lua_rawlen(L, -2));
        const char *k = sjl_describe(L, -2);
        lua_pushfstring(L, "scenario: field names must be strings (got %s)", k);
        return -1;
    }
    const SjField *f = sj_field_lookup("", 0, key);
    if (f) return set_field(L, f, lua_gettop(L), sc);
    if (!sjl_is_group(key, len)) return unknown(L, "", 0, key, len);
    const SjField *sw = sjl_group_switch(key, len);
    if (sw) {
        int *on = sj_field_ptr(sw, sc);
        if (lua_isboolean(L, -1) && !lua_toboolean(L, -1)) {
            *on = 0; /* boost = false: none */
            return 0;
        }
        *on = 1; /* a table: present, of the first kind unless it says otherwise */
    }
    return parse_group(L, key, len, -1, sc);
}

int sjl_toscenario_msg(lua_State *L, int idx, SjScenario *sc)
{
    idx = lua_absindex(L, idx);
    int top = lua_gettop(L);
    luaL_checkstack(L, 24, "scenario");
    sj_scenario_default(sc);
    if (!lua_istable(L, idx)) {
        sjl_type_error(L, "scenario", "a table", idx);
        goto fail;
    }
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        if (parse_top(L, sc)) goto fail;
        lua_settop(L, top + 1); /* the key */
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

void sjl_checkscenario(lua_State *L, int idx, SjScenario *out)
{
    if (sjl_toscenario_msg(L, idx, out)) lua_error(L);
}

/* Trajectories on the Lua side: a userdata that owns the core's columnar
 * trajectory; columns are views (no copy per access), the summary and the
 * events are tables built once, csv() writes whole files or nothing. */
#define _GNU_SOURCE
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "atomic_file.h"
#include "earth.h"
#include "lskipjet.h"

typedef struct LTraj {
    SjTrajectory tr;
    char name[64]; /* the scenario's, for tostring */
} LTraj;

/* A column reads its trajectory's rows at each access, never a copy of
 * their pointer: the trajectory's __gc, called by hand, empties it and
 * the column with it instead of leaving a dangling pointer. */
typedef struct LColumn {
    const LTraj *t; /* the trajectory (kept alive by the uservalue) */
    int col;
    double scale;
} LColumn;

/* The collector counts only what Lua allocates, and a trajectory's rows
 * (their steps, and the rows once made: a megabyte for a full flight) are
 * not: each new trajectory, and its rows when they are made, add their
 * bytes to its debt, so that dropped ones are collected as fast as new ones
 * come. Without it a loop of 300 simulations of a preset held 80 MB of dropped
 * rows behind a Lua heap of 200 kB. Not while the collector is stopped
 * (a sandbox stops it; a step would restart it). */
static void count_external(lua_State *L, size_t bytes)
{
    size_t kb = bytes >> 10;
    if (kb && lua_gc(L, LUA_GCISRUNNING)) lua_gc(L, LUA_GCSTEP, kb > INT_MAX ? INT_MAX : (int)kb);
}

/* The trajectory at idx with its rows made (they are made on the first
 * access that needs them: trajectory.h). */
static LTraj *check_rows(lua_State *L, int idx)
{
    LTraj *t = luaL_checkudata(L, idx, SJL_TRAJECTORY);
    if (!t->tr.lazy) return t;
    SjErr err = {0};
    size_t before = sj_traj_bytes(&t->tr);
    if (sj_traj_rows(&t->tr, &err)) luaL_error(L, "trajectory rows: %s", err.msg);
    size_t after = sj_traj_bytes(&t->tr);
    if (after > before) count_external(L, after - before);
    return t;
}

SjTrajectory *sjl_rows(lua_State *L, int idx)
{
    return &check_rows(L, idx)->tr;
}

static size_t col_n(const LColumn *c)
{
    return c->t->tr.col[c->col] ? c->t->tr.n : 0;
}

enum { UV_SCENARIO = 1, UV_SUMMARY, UV_EVENTS, UV_COUNT = 3 };

SjTrajectory *sjl_totrajectory(lua_State *L, int idx)
{
    LTraj *t = luaL_testudata(L, idx, SJL_TRAJECTORY);
    return t ? &t->tr : NULL;
}

SjTrajectory *sjl_checktrajectory(lua_State *L, int idx)
{
    return &((LTraj *)luaL_checkudata(L, idx, SJL_TRAJECTORY))->tr;
}

void sjl_pushtrajectory(lua_State *L, SjTrajectory *tr, const SjScenario *sc, int scenario_idx)
{
    if (scenario_idx) scenario_idx = lua_absindex(L, scenario_idx);
    LTraj *t = lua_newuserdatauv(L, sizeof *t, UV_COUNT);
    t->tr = *tr;
    snprintf(t->name, sizeof t->name, "%s", sc->name);
    sj_traj_init(tr);
    luaL_setmetatable(L, SJL_TRAJECTORY);
    /* the scenario as given (a plain table is normalised on first access) */
    if (scenario_idx) lua_pushvalue(L, scenario_idx);
    else sjl_pushscenario(L, sc);
    lua_setiuservalue(L, -2, UV_SCENARIO);
    count_external(L, sj_traj_bytes(&t->tr));
}

static int setnum(lua_State *L, const char *k, double v)
{
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k);
    return 0;
}

static void setstr(lua_State *L, const char *k, const char *v)
{
    lua_pushstring(L, v);
    lua_setfield(L, -2, k);
}

static void setbool(lua_State *L, const char *k, int v)
{
    lua_pushboolean(L, v != 0);
    lua_setfield(L, -2, k);
}

/* one quantity in user units: degrees for angles, integers as integers,
 * enums by name */
static void push_quantity(lua_State *L, const SjSummary *s, const SjSummaryField *f)
{
    const char *p = (const char *)s + f->offset;
    switch (f->type) {
    case SJ_SUM_REAL:
        lua_pushnumber(L, f->flags & SJ_SUMF_ANGLE ? *(const double *)p * (1 / SJ_DEG) : *(const double *)p);
        break;
    case SJ_SUM_COUNT: lua_pushinteger(L, *(const int *)p); break;
    case SJ_SUM_LONG: lua_pushinteger(L, *(const long *)p); break;
    case SJ_SUM_NAME: lua_pushstring(L, f->names[*(const int *)p]); break;
    }
}

/* the summary table: one entry per row of the summary's schema, grouped
 * ones in their subtable (boost_end only with a boost, a model's
 * quantities only with the model) */
void sjl_pushsummary(lua_State *L, const SjTrajectory *tr)
{
    const SjSummary *s = &tr->sum;
    luaL_checkstack(L, 4, "summary");
    lua_createtable(L, 0, 32);
    for (int q = 0; q < sj_summary_nfields; q++) {
        const SjSummaryField *f = &sj_summary_fields[q];
        if (!sj_summary_present(s, q)) continue;
        if (f->group) {
            if (lua_getfield(L, -1, f->group) != LUA_TTABLE) {
                lua_pop(L, 1);
                lua_createtable(L, 0, 6);
                lua_pushvalue(L, -1);
                lua_setfield(L, -3, f->group);
            }
        }
        push_quantity(L, s, f);
        lua_setfield(L, -2, sj_summary_key(f));
        if (f->group) lua_pop(L, 1);
    }
}

static void push_events(lua_State *L, const SjTrajectory *tr)
{
    lua_createtable(L, (int)tr->nev, 0);
    for (size_t i = 0; i < tr->nev; i++) {
        const SjEvent *e = &tr->ev[i];
        lua_createtable(L, 0, 8);
        lua_pushstring(L, sj_event_names[e->kind]);
        lua_setfield(L, -2, "kind");
        setnum(L, "t", e->t);
        setnum(L, "L", e->L);
        setnum(L, "H", e->H);
        setnum(L, "V", e->V);
        setnum(L, "theta", e->theta / SJ_DEG);
        setnum(L, "m", e->m);
        setnum(L, "M", e->M);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
}

/* the column named at arg, which tr holds */
static int col_index_of(lua_State *L, const SjTrajectory *tr, int arg)
{
    const char *name = luaL_checkstring(L, arg);
    int c = sj_column_find(name);
    if (c >= 0 && !sj_traj_has(tr, c))
        return luaL_error(L, "column: this trajectory has no column \"%s\" (it needs %s)", name,
                          sj_columns[c].needs ? sj_columns[c].needs : "another model");
    if (c < 0) {
        luaL_Buffer b;
        luaL_buffinit(L, &b);
        for (int i = 0; i < SJ_NCOLS; i++) {
            luaL_addstring(&b, sj_columns[i].name);
            if (i + 1 < SJ_NCOLS) luaL_addstring(&b, ", ");
        }
        luaL_pushresult(&b);
        return luaL_error(L, "column: unknown column \"%s\" (columns: %s)", name, lua_tostring(L, -1));
    }
    return c;
}

static int tr_column(lua_State *L)
{
    LTraj *t = luaL_checkudata(L, 1, SJL_TRAJECTORY);
    col_index_of(L, &t->tr, 2); /* a bad name is an error before any rows are made */
    check_rows(L, 1);
    int c = col_index_of(L, &t->tr, 2);
    LColumn *col = lua_newuserdatauv(L, sizeof *col, 1);
    col->t = t;
    col->col = c;
    col->scale = sj_columns[c].is_angle ? 1 / SJ_DEG : 1;
    lua_pushvalue(L, 1);
    lua_setiuservalue(L, -2, 1);
    luaL_setmetatable(L, SJL_COLUMN);
    return 1;
}

static void push_row(lua_State *L, const LTraj *t, size_t i)
{
    lua_createtable(L, 0, SJ_NCOLS);
    for (int c = 0; c < SJ_NCOLS; c++) {
        if (!sj_traj_has(&t->tr, c)) continue;
        lua_pushnumber(L, t->tr.col[c][i] * (sj_columns[c].is_angle ? 1 / SJ_DEG : 1));
        lua_setfield(L, -2, sj_columns[c].name);
    }
}

static int rows_iter(lua_State *L)
{
    LTraj *t = luaL_checkudata(L, lua_upvalueindex(1), SJL_TRAJECTORY);
    lua_Integer i = lua_tointeger(L, lua_upvalueindex(2));
    if ((size_t)i >= t->tr.n) return 0;
    lua_pushinteger(L, i + 1);
    lua_replace(L, lua_upvalueindex(2));
    push_row(L, t, (size_t)i);
    return 1;
}

static int tr_rows(lua_State *L)
{
    check_rows(L, 1);
    lua_pushvalue(L, 1);
    lua_pushinteger(L, 0);
    lua_pushcclosure(L, rows_iter, 2);
    return 1;
}

/* Rows go through a 64 KiB buffer into an atomic file (atomic_file.h):
 * the CSV is written whole or not at all, with the modes and symlink
 * handling of every file skipjet writes. No Lua error is raised between
 * open and commit, so the temporary file cannot be left behind. */
typedef struct CsvOut {
    SjAtomicFile f;
    char buf[65536];
    size_t len;
    int rc;
    SjErr err;
} CsvOut;

static void csv_put(CsvOut *o, const char *s, size_t n)
{
    if (o->rc != SJ_OK) return;
    if (o->len + n > sizeof o->buf) {
        o->rc = sj_afile_write(&o->f, o->buf, o->len, &o->err);
        o->len = 0;
        if (n > sizeof o->buf) {
            if (o->rc == SJ_OK) o->rc = sj_afile_write(&o->f, s, n, &o->err);
            return;
        }
    }
    memcpy(o->buf + o->len, s, n);
    o->len += n;
}

static int tr_csv(lua_State *L)
{
    LTraj *t = check_rows(L, 1);
    const char *path = luaL_checkstring(L, 2);
    CsvOut *o = malloc(sizeof *o);
    if (!o) return luaL_error(L, "csv: out of memory");
    o->len = 0;
    o->rc = sj_afile_open(&o->f, path, 0, &o->err);
    char cell[80];
    for (int c = 0, first = 1; o->rc == SJ_OK && c < SJ_NCOLS; c++) {
        if (!sj_traj_has(&t->tr, c)) continue; /* only the columns the flight's models bring */
        int n = snprintf(cell, sizeof cell, "%s%s [%s]", first ? "" : ",", sj_columns[c].name,
                         sj_columns[c].unit);
        csv_put(o, cell, (size_t)n);
        first = 0;
    }
    csv_put(o, "\n", 1);
    for (size_t i = 0; o->rc == SJ_OK && i < t->tr.n; i++) {
        for (int c = 0, first = 1; c < SJ_NCOLS; c++) {
            if (!sj_traj_has(&t->tr, c)) continue;
            double v = t->tr.col[c][i] * (sj_columns[c].is_angle ? 1 / SJ_DEG : 1);
            int n = snprintf(cell, sizeof cell, "%s%.10g", first ? "" : ",", v);
            csv_put(o, cell, (size_t)n);
            first = 0;
        }
        csv_put(o, "\n", 1);
    }
    if (o->rc == SJ_OK && o->len) o->rc = sj_afile_write(&o->f, o->buf, o->len, &o->err);
    if (o->rc == SJ_OK) o->rc = sj_afile_commit(&o->f, &o->err);
    else sj_afile_abort(&o->f); /* also safe after a failed open */
    int rc = o->rc;
    char msg[SJ_ERRMSG_MAX];
    memcpy(msg, o->err.msg, sizeof msg);
    free(o);
    if (rc != SJ_OK) return luaL_error(L, "csv: %s", msg);
    lua_pushinteger(L, (lua_Integer)t->tr.n);
    return 1;
}

static int tr_index(lua_State *L)
{
    LTraj *t = luaL_checkudata(L, 1, SJL_TRAJECTORY);
    if (lua_type(L, 2) == LUA_TNUMBER) {
        lua_Integer i = lua_tointeger(L, 2);
        check_rows(L, 1);
        if (i < 1 || (size_t)i > t->tr.n) return 0;
        push_row(L, t, (size_t)i - 1);
        return 1;
    }
    const char *k = luaL_checkstring(L, 2);
    if (!strcmp(k, "summary") || !strcmp(k, "events")) {
        int uv = k[0] == 's' ? UV_SUMMARY : UV_EVENTS;
        if (lua_getiuservalue(L, 1, uv) != LUA_TTABLE) {
            lua_pop(L, 1);
            if (uv == UV_SUMMARY) sjl_pushsummary(L, &t->tr);
            else push_events(L, &t->tr);
            lua_pushvalue(L, -1);
            lua_setiuservalue(L, 1, uv);
        }
        return 1;
    }
    if (!strcmp(k, "scenario")) {
        lua_getiuservalue(L, 1, UV_SCENARIO);
        if (luaL_getmetafield(L, -1, "__name") == LUA_TNIL) {
            sjl_pushscenario_from(L, -1); /* a plain table: validated when it was flown */
            lua_pushvalue(L, -1);
            lua_setiuservalue(L, 1, UV_SCENARIO);
        } else {
            lua_pop(L, 1);
        }
        return 1;
    }
    if (!strcmp(k, "n")) {
        check_rows(L, 1);
        lua_pushinteger(L, (lua_Integer)t->tr.n);
        return 1;
    }
    luaL_getmetafield(L, 1, "methods");
    lua_getfield(L, -1, k);
    return 1;
}

static int tr_len(lua_State *L)
{
    LTraj *t = check_rows(L, 1);
    lua_pushinteger(L, (lua_Integer)t->tr.n);
    return 1;
}

static int tr_gc(lua_State *L)
{
    LTraj *t = luaL_checkudata(L, 1, SJL_TRAJECTORY);
    sj_traj_free(&t->tr); /* leaves it empty: n = 0, no rows */
    return 0;
}

static int tr_tostring(lua_State *L)
{
    LTraj *t = check_rows(L, 1);
    lua_pushfstring(L, "skipjet.Trajectory(%s: %d rows, range %f km, end %s)", t->name, (int)t->tr.n,
                    t->tr.sum.range / 1e3, sj_end_names[t->tr.sum.end_reason]);
    return 1;
}

/* {==== columns ====} */

static int col_index(lua_State *L)
{
    LColumn *c = luaL_checkudata(L, 1, SJL_COLUMN);
    if (lua_type(L, 2) == LUA_TNUMBER) {
        lua_Integer i = lua_tointeger(L, 2);
        if (i < 1 || (size_t)i > col_n(c)) return 0;
        lua_pushnumber(L, c->t->tr.col[c->col][i - 1] * c->scale);
        return 1;
    }
    const char *k = luaL_checkstring(L, 2);
    if (!strcmp(k, "name")) return lua_pushstring(L, sj_columns[c->col].name), 1;
    if (!strcmp(k, "unit")) return lua_pushstring(L, sj_columns[c->col].unit), 1;
    luaL_getmetafield(L, 1, "methods");
    lua_getfield(L, -1, k);
    return 1;
}

static int col_len(lua_State *L)
{
    LColumn *c = luaL_checkudata(L, 1, SJL_COLUMN);
    lua_pushinteger(L, (lua_Integer)col_n(c));
    return 1;
}

static int col_table(lua_State *L)
{
    LColumn *c = luaL_checkudata(L, 1, SJL_COLUMN);
    size_t n = col_n(c);
    const double *v = c->t->tr.col[c->col];
    lua_createtable(L, n < INT_MAX ? (int)n : 0, 0);
    for (size_t i = 0; i < n; i++) {
        lua_pushnumber(L, v[i] * c->scale);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
}

static int col_minmax(lua_State *L)
{
    LColumn *c = luaL_checkudata(L, 1, SJL_COLUMN);
    size_t n = col_n(c);
    const double *v = c->t->tr.col[c->col];
    if (n == 0) return 0;
    double lo = INFINITY, hi = -INFINITY;
    size_t ilo = 0, ihi = 0;
    for (size_t i = 0; i < n; i++) {
        if (v[i] < lo) lo = v[i], ilo = i;
        if (v[i] > hi) hi = v[i], ihi = i;
    }
    int want_max = lua_toboolean(L, lua_upvalueindex(1));
    lua_pushnumber(L, (want_max ? hi : lo) * c->scale);
    lua_pushinteger(L, (lua_Integer)(want_max ? ihi : ilo) + 1);
    return 2;
}

static int col_tostring(lua_State *L)
{
    LColumn *c = luaL_checkudata(L, 1, SJL_COLUMN);
    lua_pushfstring(L, "skipjet.Column(%s [%s], %d values)", sj_columns[c->col].name, sj_columns[c->col].unit,
                    (int)col_n(c));
    return 1;
}

static int l_columns(lua_State *L)
{
    lua_createtable(L, SJ_NCOLS, 0);
    for (int i = 0; i < SJ_NCOLS; i++) {
        lua_createtable(L, 0, 3);
        lua_pushstring(L, sj_columns[i].name);
        lua_setfield(L, -2, "name");
        lua_pushstring(L, sj_columns[i].unit);
        lua_setfield(L, -2, "unit");
        lua_pushstring(L, sj_columns[i].what);
        lua_setfield(L, -2, "what");
        if (sj_columns[i].needs) {
            lua_pushstring(L, sj_columns[i].needs);
            lua_setfield(L, -2, "needs");
        }
        lua_rawseti(L, -2, i + 1);
    }
    return 1;
}

/* sj.summary_fields(): the summary's schema, for CSV headers and reports */
static int l_summary_fields(lua_State *L)
{
    static const char *const types[] = {"number", "integer", "integer", "string"};
    lua_createtable(L, sj_summary_nfields, 0);
    for (int q = 0; q < sj_summary_nfields; q++) {
        const SjSummaryField *f = &sj_summary_fields[q];
        lua_createtable(L, 0, 10);
        setstr(L, "name", f->name);
        if (f->group) lua_pushfstring(L, "%s.%s", f->group, sj_summary_key(f));
        else lua_pushstring(L, f->name);
        lua_setfield(L, -2, "path");
        setstr(L, "group", f->group ? f->group : "");
        setstr(L, "key", sj_summary_key(f));
        setstr(L, "type", types[f->type]);
        setstr(L, "unit", f->unit);
        setstr(L, "doc", f->doc);
        setbool(L, "main", f->flags & SJ_SUMF_MAIN);
        setbool(L, "boost", f->flags & SJ_SUMF_BOOST);
        if (sj_summary_needs(q)) setstr(L, "needs", sj_summary_needs(q));
        setbool(L, "quantity", sj_summary_is_quantity(q));
        lua_rawseti(L, -2, q + 1);
    }
    return 1;
}

void sjl_open_trajectory(lua_State *L)
{
    if (luaL_newmetatable(L, SJL_TRAJECTORY)) {
        static const luaL_Reg mm[] = {{"__index", tr_index}, {"__len", tr_len}, {"__gc", tr_gc},
                                      {"__tostring", tr_tostring}, {NULL, NULL}};
        luaL_setfuncs(L, mm, 0);
        static const luaL_Reg m[] = {{"column", tr_column}, {"rows", tr_rows}, {"csv", tr_csv}, {NULL, NULL}};
        lua_newtable(L);
        luaL_setfuncs(L, m, 0);
        lua_setfield(L, -2, "methods");
        /* getmetatable gives this, setmetatable refuses: Lua code cannot
         * reach __gc or swap the methods */
        lua_pushliteral(L, SJL_TRAJECTORY);
        lua_setfield(L, -2, "__metatable");
    }
    lua_pop(L, 1);
    if (luaL_newmetatable(L, SJL_COLUMN)) {
        static const luaL_Reg mm[] = {{"__index", col_index}, {"__len", col_len}, {"__tostring", col_tostring},
                                      {NULL, NULL}};
        luaL_setfuncs(L, mm, 0);
        lua_newtable(L);
        lua_pushcfunction(L, col_table);
        lua_setfield(L, -2, "table");
        lua_pushboolean(L, 0);
        lua_pushcclosure(L, col_minmax, 1);
        lua_setfield(L, -2, "min");
        lua_pushboolean(L, 1);
        lua_pushcclosure(L, col_minmax, 1);
        lua_setfield(L, -2, "max");
        lua_setfield(L, -2, "methods");
        lua_pushliteral(L, SJL_COLUMN);
        lua_setfield(L, -2, "__metatable");
    }
    lua_pop(L, 1);
    lua_pushcfunction(L, l_columns);
    lua_setfield(L, -2, "columns");
    lua_pushcfunction(L, l_summary_fields);
    lua_setfield(L, -2, "summary_fields");
}

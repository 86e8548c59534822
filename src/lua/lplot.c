/* sj.plot and sj.gnuplot: the Lua side of the plot module (src/plot). One
 * plotter (one gnuplot process, started on first use) per Lua state. Data
 * crosses without copies for trajectories; Lua tables are copied into
 * GC-owned buffers, so a Lua error never leaks C memory. */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "earth.h"
#include "lskipjet.h"
#include "lplot_spec.h"
#include "sj_plot.h"

#define PLOTTER_KEY "skipjet.plotter"
#define MAX_SERIES 64
#define MAX_COLS 64

/* {==== The plotter of this Lua state ====} */

typedef struct PlotterBox {
    SjPlotter *p;
} PlotterBox;

#define PLOTTER_BOX "skipjet.PlotterBox"

static int box_gc(lua_State *L)
{
    PlotterBox *b = luaL_checkudata(L, 1, PLOTTER_BOX);
    sj_plotter_free(b->p);
    b->p = NULL;
    return 0;
}

static SjPlotter *plotter(lua_State *L)
{
    if (lua_getfield(L, LUA_REGISTRYINDEX, PLOTTER_KEY) == LUA_TUSERDATA) {
        PlotterBox *b = lua_touserdata(L, -1);
        lua_pop(L, 1);
        return b->p;
    }
    lua_pop(L, 1);
    PlotterBox *b = lua_newuserdatauv(L, sizeof *b, 0); /* box */
    b->p = NULL;
    if (luaL_newmetatable(L, PLOTTER_BOX)) {
        lua_pushcfunction(L, box_gc);
        lua_setfield(L, -2, "__gc");
        lua_pushliteral(L, PLOTTER_BOX);
        lua_setfield(L, -2, "__metatable");
    }
    lua_setmetatable(L, -2);
    b->p = sj_plotter_new();
    if (!b->p) luaL_error(L, "plot: out of memory");
    lua_setfield(L, LUA_REGISTRYINDEX, PLOTTER_KEY); /* (empty) */
    return b->p;
}

/* {==== Reading the data ====} */

typedef struct Data {
    lua_State *L;
    int anchor;     /* a table that keeps temporary buffers alive */
    int nanchor;
    int ns;
    SjPlotSeries ser[MAX_SERIES];
    SjPlotColumn *cols[MAX_SERIES];
    int traj[MAX_SERIES]; /* 1: columns point into a trajectory (angles in rad) */
    /* a table (rows or one column table) for sj_plot_table */
    int is_table;
    const char **group_labels;
} Data;

static void *tmp(Data *d, size_t n)
{
    void *p = lua_newuserdatauv(d->L, n ? n : 1, 0);
    lua_rawseti(d->L, d->anchor, ++d->nanchor);
    return p;
}

/* A string kept alive by the anchor table. */
static const char *keep_string(Data *d, int idx)
{
    lua_pushvalue(d->L, idx);
    const char *s = lua_tostring(d->L, -1);
    lua_rawseti(d->L, d->anchor, ++d->nanchor);
    return s;
}

static int is_sequence_like(lua_State *L, int idx)
{
    int t = lua_type(L, idx);
    if (t == LUA_TTABLE) return 1;
    return t == LUA_TUSERDATA && luaL_getmetafield(L, idx, "__len") != LUA_TNIL &&
           (lua_pop(L, 1), 1);
}

/* Copies a sequence (a table or a trajectory column) of numbers; true and
 * false count as 1 and 0 (an engine column), nil as a gap (NaN). */
static double *read_numbers(Data *d, int idx, const char *name, size_t *n)
{
    lua_State *L = d->L;
    idx = lua_absindex(L, idx);
    lua_Integer len = luaL_len(L, idx);
    if (len < 0) len = 0;
    double *v = tmp(d, (size_t)len * sizeof *v);
    for (lua_Integer i = 1; i <= len; i++) {
        int t = lua_geti(L, idx, i);
        if (t == LUA_TNUMBER) v[i - 1] = lua_tonumber(L, -1);
        else if (t == LUA_TBOOLEAN) v[i - 1] = lua_toboolean(L, -1);
        else if (t == LUA_TNIL) v[i - 1] = NAN;
        else
            luaL_error(L, "plot: column '%s' [%d]: expected a number (got %s)", name, (int)i,
                       luaL_typename(L, -1));
        lua_pop(L, 1);
    }
    *n = (size_t)len;
    return v;
}

/* Lua-side angles are degrees: a column whose name has degree units gets
 * scale 1 (the plot would otherwise convert it from radians). */
static double lua_scale(const char *name)
{
    double sc;
    sj_plot_column_info(name, &sc, NULL, NULL);
    return fabs(sc - 1 / SJ_DEG) < 1e-9 ? 1.0 : 0.0;
}

static void add_trajectory(Data *d, int idx, SjTrajectory *tr)
{
    lua_State *L = d->L;
    if (d->ns >= MAX_SERIES) luaL_error(L, "plot: at most %d series", MAX_SERIES);
    sjl_rows(L, idx); /* made now if not yet */
    SjPlotColumn *c = tmp(d, SJ_NCOLS * sizeof *c);
    int nc = 0; /* the columns the trajectory holds */
    for (int k = 0; k < SJ_NCOLS; k++)
        if (sj_traj_has(tr, k)) c[nc++] = (SjPlotColumn){sj_columns[k].name, tr->col[k], 0, NULL};
    const char *label = NULL;
    lua_getfield(L, idx, "scenario"); /* scenario */
    if (lua_type(L, -1) == LUA_TTABLE) {
        lua_getfield(L, -1, "name");
        if (lua_type(L, -1) == LUA_TSTRING) label = keep_string(d, -1);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    d->cols[d->ns] = c;
    d->traj[d->ns] = 1;
    d->ser[d->ns++] = (SjPlotSeries){.label = label, .n = tr->n, .ncols = nc, .cols = c};
}

/* A table of columns {V = {...}, range = {...}, label = "..."}. */
static void add_columns(Data *d, int idx)
{
    lua_State *L = d->L;
    idx = lua_absindex(L, idx);
    if (d->ns >= MAX_SERIES) luaL_error(L, "plot: at most %d series", MAX_SERIES);
    SjPlotColumn *c = tmp(d, MAX_COLS * sizeof *c);
    int nc = 0;
    size_t n = 0;
    const char *label = NULL, *first = NULL;
    lua_pushnil(L);
    while (lua_next(L, idx)) { /* key value */
        if (lua_type(L, -2) != LUA_TSTRING) {
            lua_pop(L, 1);
            continue;
        }
        const char *k = lua_tostring(L, -2);
        if ((!strcmp(k, "label") || !strcmp(k, "name")) && lua_type(L, -1) == LUA_TSTRING) {
            label = keep_string(d, -1);
        } else if (is_sequence_like(L, -1)) {
            if (nc >= MAX_COLS) luaL_error(L, "plot: at most %d columns", MAX_COLS);
            const char *name = keep_string(d, -2);
            size_t len;
            double *v = read_numbers(d, -1, name, &len);
            if (nc > 0 && len != n)
                luaL_error(L, "plot: columns '%s' (%d rows) and '%s' (%d rows) differ in length",
                           first, (int)n, name, (int)len);
            if (nc == 0) first = name, n = len;
            c[nc++] = (SjPlotColumn){name, v, lua_scale(name), NULL};
        }
        lua_pop(L, 1); /* key */
    }
    if (nc == 0) luaL_error(L, "plot: a table of columns needs columns, e.g. {V = {...}, range = {...}}");
    d->cols[d->ns] = c;
    d->traj[d->ns] = 0;
    d->ser[d->ns++] = (SjPlotSeries){.label = label, .n = n, .ncols = nc, .cols = c};
}

/* A list of rows {{V = 500, range = 1.2e6, ...}, ...} (what skipjet.sweep
 * returns) becomes one column table; a string field named by `group`
 * becomes the group labels. */
static void add_rows(Data *d, int idx, const char *group)
{
    lua_State *L = d->L;
    idx = lua_absindex(L, idx);
    lua_Integer nrows = luaL_len(L, idx);
    SjPlotColumn *c = tmp(d, MAX_COLS * sizeof *c);
    int nc = 0, string_group = 0;
    /* the union of the numeric fields, in order of first appearance */
    for (lua_Integer r = 1; r <= nrows; r++) {
        if (lua_geti(L, idx, r) != LUA_TTABLE) luaL_error(L, "plot: row %d is not a table", (int)r);
        lua_pushnil(L);
        while (lua_next(L, -2)) {
            if (lua_type(L, -2) == LUA_TSTRING) {
                const char *k = lua_tostring(L, -2);
                int num = lua_type(L, -1) == LUA_TNUMBER;
                if (!num && group && !strcmp(k, group) && lua_type(L, -1) == LUA_TSTRING)
                    string_group = 1;
                int have = 0;
                for (int j = 0; j < nc && !have; j++) have = !strcmp(c[j].name, k);
                if (num && !have) {
                    if (nc >= MAX_COLS) luaL_error(L, "plot: at most %d columns", MAX_COLS);
                    c[nc].name = keep_string(d, -2);
                    c[nc].v = NULL;
                    c[nc].scale = lua_scale(k);
                    c[nc].label = NULL;
                    nc++;
                }
            }
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
    for (int j = 0; j < nc; j++) {
        double *v = tmp(d, (size_t)nrows * sizeof *v);
        for (lua_Integer r = 1; r <= nrows; r++) {
            lua_geti(L, idx, r);
            lua_getfield(L, -1, c[j].name);
            v[r - 1] = lua_type(L, -1) == LUA_TNUMBER ? lua_tonumber(L, -1) : NAN;
            lua_pop(L, 2);
        }
        c[j].v = v;
    }
    if (string_group) {
        d->group_labels = tmp(d, (size_t)nrows * sizeof *d->group_labels);
        for (lua_Integer r = 1; r <= nrows; r++) {
            lua_geti(L, idx, r);
            lua_getfield(L, -1, group);
            d->group_labels[r - 1] = lua_type(L, -1) == LUA_TSTRING ? keep_string(d, -1) : "";
            lua_pop(L, 2);
        }
    }
    if (nc == 0) luaL_error(L, "plot: the rows have no numeric fields");
    d->cols[0] = c;
    d->ser[0] = (SjPlotSeries){.n = (size_t)nrows, .ncols = nc, .cols = c};
    d->ns = 1;
    d->is_table = 1;
}

/* Is the table at idx a row ({V = 500, range = ...}: numbers, strings)? */
static int is_row(lua_State *L, int idx)
{
    if (lua_type(L, idx) != LUA_TTABLE || sjl_totrajectory(L, idx)) return 0;
    int row = 1, any = 0;
    lua_pushnil(L);
    while (lua_next(L, idx < 0 ? idx - 1 : idx)) {
        int t = lua_type(L, -1);
        any = 1;
        if (t == LUA_TTABLE || t == LUA_TUSERDATA) row = 0;
        lua_pop(L, 1);
    }
    return row && any;
}

static void read_data(Data *d, int idx, const char *group)
{
    lua_State *L = d->L;
    SjTrajectory *tr = sjl_totrajectory(L, idx);
    if (tr) {
        add_trajectory(d, idx, tr);
        return;
    }
    luaL_argexpected(L, lua_type(L, idx) == LUA_TTABLE, idx,
                     "a trajectory, a list of trajectories, a table of columns or a list of rows");
    if (lua_rawlen(L, idx) == 0) {
        add_columns(d, idx);
        d->is_table = 1;
        return;
    }
    lua_geti(L, idx, 1);
    int rows = is_row(L, -1);
    lua_pop(L, 1);
    if (rows) {
        add_rows(d, idx, group);
        return;
    }
    lua_Integer n = (lua_Integer)lua_rawlen(L, idx);
    for (lua_Integer i = 1; i <= n; i++) {
        lua_geti(L, idx, i);
        SjTrajectory *t = sjl_totrajectory(L, -1);
        if (t) add_trajectory(d, lua_gettop(L), t);
        else if (lua_type(L, -1) == LUA_TTABLE) add_columns(d, -1);
        else
            luaL_error(L, "plot: item %d: expected a trajectory or a table of columns (got %s)",
                       (int)i, luaL_typename(L, -1));
        lua_pop(L, 1);
    }
}

/* {==== sj.plot / sj.gnuplot ====} */

static int push_result(lua_State *L, const SjPlotResult *r)
{
    if (r->term == SJ_PLOT_TEXT || r->term == SJ_PLOT_BRAILLE) {
        lua_createtable(L, r->nlines, 0);
        for (int i = 0; i < r->nlines; i++) {
            lua_pushstring(L, r->lines[i]);
            lua_rawseti(L, -2, i + 1);
        }
    } else if (r->term == SJ_PLOT_SIXEL) {
        lua_pushstring(L, r->output ? r->output : "");
    } else if (r->path) {
        lua_pushstring(L, r->path);
    } else {
        lua_pushboolean(L, 1);
    }
    lua_pushstring(L, r->log ? r->log : "");
    return 2;
}

/* A table without panels: name its columns in the error. */
static int table_needs_panels(lua_State *L, const Data *d)
{
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 0; i < d->ser[0].ncols; i++) {
        luaL_addstring(&b, d->ser[0].cols[i].name);
        if (i + 1 < d->ser[0].ncols) luaL_addstring(&b, ", ");
    }
    luaL_pushresult(&b);
    return luaL_error(L, "plot.panels: a table needs its panels, e.g. panels = {\"%s:%s\"} (columns: %s)",
                      d->ser[0].cols[0].name, d->ser[0].ncols > 1 ? d->ser[0].cols[1].name : "y",
                      lua_tostring(L, -1));
}

/* Legend labels from spec.labels; one flight alone gets no legend line
 * unless asked. Leaves the labels table on the stack. */
static void read_labels(lua_State *L, int spec, Data *d)
{
    int labels = lua_type(L, spec) == LUA_TTABLE ? lua_getfield(L, spec, "labels") : LUA_TNIL;
    if (labels == LUA_TTABLE) {
        for (int i = 0; i < d->ns; i++) {
            if (lua_geti(L, -1, i + 1) == LUA_TSTRING) d->ser[i].label = keep_string(d, -1);
            else if (!lua_isnil(L, -1)) luaL_error(L, "plot.labels[%d]: expected a string", i + 1);
            lua_pop(L, 1);
        }
    } else if (labels != LUA_TNIL) {
        luaL_error(L, "plot.labels: expected a list of strings");
    } else if (d->ns == 1 && d->traj[0]) {
        d->ser[0].label = NULL;
    }
}

/* Reference lines on angle columns: degrees in Lua, radians in a
 * trajectory's data. */
static void refs_to_data_units(const Data *d, SjlPlotSpec *sp)
{
    for (int r = 0; r < sp->s.nrefs; r++) {
        SjPlotRef *rf = &sp->refs[r];
        if (lua_scale(rf->column) != 1.0) continue;
        for (int i = 0; i < d->ns; i++) {
            int has = 0;
            for (int c = 0; c < d->ser[i].ncols && !has; c++) has = !strcmp(d->ser[i].cols[c].name, rf->column);
            if (!has) continue;
            if (d->traj[i]) rf->value *= SJ_DEG;
            break;
        }
    }
}

static int draw(SjPlotter *p, const Data *d, const SjlPlotSpec *sp, SjPlotResult *res,
                SjErr *err)
{
    if (!(d->is_table && d->ns == 1)) return sj_plot(p, d->ser, d->ns, &sp->s, res, err);
    SjPlotTable t = {d->ser[0].n, d->ser[0].ncols, d->ser[0].cols, NULL, NULL, d->ser[0].label};
    if (sp->group) {
        int found = 0;
        for (int c = 0; c < t.ncols && !found; c++) found = !strcmp(t.cols[c].name, sp->group);
        if (found) t.group = sp->group;
        else if (d->group_labels) t.group_labels = d->group_labels;
        else t.group = sp->group; /* the plot names the missing column */
    }
    return sj_plot_table(p, &t, &sp->s, res, err);
}

/***
 * Draws trajectories or tables with gnuplot.
 * @function plot
 * @param data a trajectory; a list of trajectories (and/or tables of
 *   columns), overlaid with a legend; a table of columns {V = {...},
 *   range = {...}}; or a list of rows as skipjet.sweep returns them.
 *   Values in SI units (angles in degrees), drawn in km, m/s, deg, ...
 * @param spec (optional)
 *   panels     "x:y" or a list of them: {"t:H", "t:V", "t:theta"} stacks
 *              three panels over a shared t axis (the paper's Fig. 8).
 *              Default "L:H" for trajectories; tables must name theirs.
 *   title      the page title
 *   png, svg, pdf  write that file (whole or not at all); path: by extension
 *   size       {width, height} in pixels (default 1200 x 800)
 *   text       true or {w = columns, h = lines, color = "ansi"|"ansi256"|"ansirgb",
 *              braille = false}: returns the plot as a list of h strings of
 *              w characters (braille dots in a UTF-8 locale without NO_COLOR)
 *   window     true: a gnuplot window when $DISPLAY is set (else text)
 *   labels     legend entries, one per series (default: scenario names
 *              when there are several trajectories)
 *   refs       reference lines {{"H", 20000, "H min"}, ...}: horizontal on
 *              panels whose y is the column, vertical where it is x
 *   group      tables: the column whose values split the rows into curves
 *   style      "lines" | "points" | "linespoints" (tables default to it),
 *              or a list of them, one per series
 *   points     true (markers on lines) or a marker per series ("circle", ...)
 *   logscale   "x" | "y" | "xy";  xrange, yrange {min, max} (axis units)
 *   xlabel, ylabel, grid = true|false, key = false | "top left" | ...
 *   layout     panels per row;  font, font_size;  max_points;
 *   engine = false (no engine-on shading)
 * @return the lines (text), the file name, or true (window); then
 *   gnuplot's warnings ("" when none). Errors (no gnuplot, gnuplot's own
 *   messages, a file that cannot be written) are raised.
 * @usage sj.plot(tr, {panels = {"t:H", "t:V", "t:theta"}, png = "out/fig8.png"})
 */
static int l_plot(lua_State *L)
{
    luaL_checkany(L, 1);
    lua_settop(L, 2);
    /* data that draws itself (batch results: skipjet.batchplot), unless
     * panels ask for its rows as a table */
    int panels = lua_type(L, 2) == LUA_TTABLE && lua_getfield(L, 2, "panels") != LUA_TNIL;
    if (lua_type(L, 2) == LUA_TTABLE) lua_pop(L, 1);
    if (!panels && luaL_getmetafield(L, 1, "__plot") != LUA_TNIL) {
        lua_insert(L, 1);
        lua_call(L, 2, LUA_MULTRET);
        return lua_gettop(L);
    }
    /* an object that knows how to be drawn (an optimiser's Pareto front)
     * turns itself into data and spec */
    if (luaL_getmetafield(L, 1, "__sjplot") != LUA_TNIL) {
        lua_pushvalue(L, 1);
        lua_pushvalue(L, 2);
        lua_call(L, 2, 2);
        lua_replace(L, 2);
        lua_replace(L, 1);
    }
    lua_newtable(L); /* 3: anchor */
    Data *d = lua_newuserdatauv(L, sizeof *d, 0); /* 4 */
    memset(d, 0, sizeof *d);
    d->L = L;
    d->anchor = 3;
    /* the group name is needed to read rows */
    const char *group = NULL;
    if (lua_type(L, 2) == LUA_TTABLE) {
        if (lua_getfield(L, 2, "group") == LUA_TSTRING) group = lua_tostring(L, -1);
        lua_pop(L, 1);
    }
    read_data(d, 1, group);
    SjlPlotSpec *sp = lua_newuserdatauv(L, sizeof *sp, 0); /* 5 */
    sjl_plot_read_spec(L, 2, sp, d->is_table);
    if (d->is_table && sp->s.npanels == 0) return table_needs_panels(L, d);
    read_labels(L, 2, d);
    lua_settop(L, 5);
    refs_to_data_units(d, sp);
    SjPlotResult res;
    SjErr err = {0};
    if (draw(plotter(L), d, sp, &res, &err) < 0) return luaL_error(L, "%s", err.msg);
    return push_result(L, &res);
}

/***
 * RAW gnuplot: sends the commands as they are, with no escaping and no
 * checks (they can do anything gnuplot can, system() included), to the
 * same gnuplot that sj.plot uses.
 * @function gnuplot
 * @param cmds a string, or a list of command lines
 * @return what gnuplot printed (print commands, the dumb terminal), then its
 *   warnings; gnuplot's first error is raised as a Lua error.
 * @usage sj.gnuplot("set term dumb 60,20\nplot sin(x)")
 */
static int l_gnuplot(lua_State *L)
{
    const char *cmds;
    if (lua_type(L, 1) == LUA_TTABLE) {
        luaL_Buffer b;
        luaL_buffinit(L, &b);
        lua_Integer n = luaL_len(L, 1);
        for (lua_Integer i = 1; i <= n; i++) {
            lua_geti(L, 1, i);
            if (!lua_isstring(L, -1)) return luaL_error(L, "gnuplot: line %d: expected a string", (int)i);
            luaL_addvalue(&b);
            luaL_addchar(&b, '\n');
        }
        luaL_pushresult(&b);
        cmds = lua_tostring(L, -1);
    } else {
        cmds = luaL_checkstring(L, 1);
    }
    SjPlotter *p = plotter(L);
    SjPlotResult res;
    SjErr err = {0};
    if (sj_plotter_raw(p, cmds, &res, &err) < 0) return luaL_error(L, "%s", err.msg);
    lua_pushstring(L, res.output ? res.output : "");
    lua_pushstring(L, res.log ? res.log : "");
    return 2;
}

void sjl_open_plot(lua_State *L)
{
    static const luaL_Reg f[] = {{"plot", l_plot}, {"gnuplot", l_gnuplot}, {NULL, NULL}};
    luaL_setfuncs(L, f, 0);
}

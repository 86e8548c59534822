/* sj.plot's spec table: every field checked by type and range before it
 * reaches the plot module, with an error that names the field and shows
 * the value (a double is range-checked before it becomes a C int). */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lplot_spec.h"

static const char *const spec_fields[] = {
    "panels", "title", "png", "svg", "pdf", "path", "size", "text", "window", "labels",
    "refs", "style", "layout", "font", "font_size", "max_points", "engine", "key", "group",
    NULL};

/* {==== Field helpers ====} */

static void check_fields(lua_State *L, int idx)
{
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        int ok = 0;
        if (lua_type(L, -1) == LUA_TSTRING)
            for (int i = 0; spec_fields[i] && !ok; i++) ok = !strcmp(lua_tostring(L, -1), spec_fields[i]);
        if (!ok) {
            luaL_Buffer b;
            lua_pushvalue(L, -1);
            const char *k = luaL_tolstring(L, -1, NULL);
            luaL_buffinit(L, &b);
            for (int i = 0; spec_fields[i]; i++) {
                luaL_addstring(&b, spec_fields[i]);
                if (spec_fields[i + 1]) luaL_addstring(&b, ", ");
            }
            luaL_pushresult(&b);
            luaL_error(L, "plot.%s: unknown field (fields: %s)", k, lua_tostring(L, -1));
        }
    }
}

/* The number at idx as the message shows it: integers exactly, NaN as
 * "nan" (printf would write "-nan" for 0/0). */
static const char *show_number(lua_State *L, int idx, char *buf, size_t cap)
{
    if (lua_isinteger(L, idx)) {
        snprintf(buf, cap, "%lld", (long long)lua_tointeger(L, idx));
    } else {
        double v = lua_tonumber(L, idx);
        if (isnan(v)) snprintf(buf, cap, "nan");
        else snprintf(buf, cap, "%.14g", v);
    }
    return buf;
}

/* The number at idx as an int in [lo, hi]: a whole number, checked before
 * the conversion. `what` names it in the error ("plot.layout: 1e+300 ..."). */
static int check_int(lua_State *L, int idx, const char *what, long lo, long hi, const char *unit)
{
    lua_Integer v = 0;
    int whole = lua_isinteger(L, idx) ? (v = lua_tointeger(L, idx), 1)
                                      : (lua_numbertointeger(lua_tonumber(L, idx), &v) &&
                                         (double)v == lua_tonumber(L, idx));
    if (!whole || v < lo || v > hi) {
        char num[48], msg[256];
        snprintf(msg, sizeof msg, "%s %s must be a whole number from %ld to %ld%s", what,
                 show_number(L, idx, num, sizeof num), lo, hi, unit);
        luaL_error(L, "%s", msg);
    }
    return (int)v;
}

static const char *opt_string(lua_State *L, int spec, const char *k)
{
    int t = lua_getfield(L, spec, k);
    const char *s = NULL;
    if (t == LUA_TSTRING) s = lua_tostring(L, -1); /* stays alive: referenced by spec */
    else if (t != LUA_TNIL)
        luaL_error(L, "plot.%s: expected a string (got %s)", k, luaL_typename(L, -1));
    lua_pop(L, 1);
    return s;
}

/* An optional whole number field in [lo, hi]. */
static int opt_int(lua_State *L, int spec, const char *k, long lo, long hi, const char *unit)
{
    int t = lua_getfield(L, spec, k);
    int v = 0;
    if (t == LUA_TNUMBER) {
        char what[48];
        snprintf(what, sizeof what, "plot.%s:", k);
        v = check_int(L, -1, what, lo, hi, unit);
    } else if (t != LUA_TNIL) {
        luaL_error(L, "plot.%s: expected a number (got %s)", k, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    return v;
}

/* An optional finite number field in [lo, hi]. */
static double opt_number(lua_State *L, int spec, const char *k, double lo, double hi,
                         const char *unit)
{
    int t = lua_getfield(L, spec, k);
    double v = 0;
    if (t == LUA_TNUMBER) {
        v = lua_tonumber(L, -1);
        if (!(v >= lo && v <= hi)) {
            char num[48], msg[256];
            snprintf(msg, sizeof msg, "plot.%s: %s must be a number from %g to %g%s", k,
                     show_number(L, -1, num, sizeof num), lo, hi, unit);
            luaL_error(L, "%s", msg);
        }
    } else if (t != LUA_TNIL) {
        luaL_error(L, "plot.%s: expected a number (got %s)", k, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    return v;
}

/* {==== Panels, outputs, sizes ====} */

/* panels: "L:H" or {"t:H", "t:V", ...} */
static void read_panels(lua_State *L, int idx, SjlPlotSpec *sp)
{
    int t = lua_getfield(L, idx, "panels");
    if (t == LUA_TSTRING) {
        sp->panels[0] = lua_tostring(L, -1);
        sp->s.npanels = 1;
    } else if (t == LUA_TTABLE) {
        int n = (int)lua_rawlen(L, -1);
        if (n > SJL_PLOT_MAX_PANELS)
            luaL_error(L, "plot.panels: at most %d panels (got %d)", SJL_PLOT_MAX_PANELS, n);
        for (int i = 0; i < n; i++) {
            if (lua_geti(L, -1, i + 1) != LUA_TSTRING)
                luaL_error(L, "plot.panels[%d]: expected \"x:y\" (got %s)", i + 1, luaL_typename(L, -1));
            sp->panels[i] = lua_tostring(L, -1); /* referenced by the spec table */
            lua_pop(L, 1);
        }
        sp->s.npanels = n;
    } else if (t != LUA_TNIL) {
        luaL_error(L, "plot.panels: expected a list of \"x:y\" strings (got %s)", luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    sp->s.panels = sp->panels;
}

/* png, svg, pdf or path (format from the extension): how many were given */
static int read_outputs(lua_State *L, int idx, SjPlotSpec *s)
{
    const char *png = opt_string(L, idx, "png"), *svg = opt_string(L, idx, "svg"),
               *pdf = opt_string(L, idx, "pdf"), *path = opt_string(L, idx, "path");
    int nfiles = !!png + !!svg + !!pdf + !!path;
    if (nfiles > 1) luaL_error(L, "plot: give one of png, svg, pdf or path");
    if (png) s->term = SJ_PLOT_PNG, s->path = png;
    if (svg) s->term = SJ_PLOT_SVG, s->path = svg;
    if (pdf) s->term = SJ_PLOT_PDF, s->path = pdf;
    if (path) s->path = path;
    return nfiles;
}

/* One dimension of a size: a whole number, 1 to 100000 (the plot module
 * checks the range of each terminal). */
static void size_part(lua_State *L, const char *field, const char *what, int *dst)
{
    if (lua_type(L, -1) == LUA_TNUMBER) {
        char label[48];
        snprintf(label, sizeof label, "plot.%s: %s", field, what);
        *dst = check_int(L, -1, label, 1, 100000, "");
    }
    lua_pop(L, 1);
}

/* {w, h}, {width =, height =} or {w =, h =} at the top of the stack */
static void read_size(lua_State *L, const char *field, int *w, int *h)
{
    static const char *const kw[] = {"width", "w", NULL}, *const kh[] = {"height", "h", NULL};
    lua_geti(L, -1, 1);
    size_part(L, field, "width", w);
    lua_geti(L, -1, 2);
    size_part(L, field, "height", h);
    for (int i = 0; kw[i]; i++) {
        lua_getfield(L, -1, kw[i]);
        size_part(L, field, "width", w);
        lua_getfield(L, -1, kh[i]);
        size_part(L, field, "height", h);
    }
    if (*w <= 0 || *h <= 0)
        luaL_error(L, "plot.%s: expected {width, height} with positive numbers", field);
}

/* text = {color = ...} at the top of the stack */
static SjPlotColor read_text_color(lua_State *L)
{
    SjPlotColor color = SJ_PLOT_MONO;
    int ct = lua_getfield(L, -1, "color");
    if (ct == LUA_TBOOLEAN) {
        color = lua_toboolean(L, -1) ? SJ_PLOT_ANSI : SJ_PLOT_MONO;
    } else if (ct == LUA_TSTRING) {
        const char *c = lua_tostring(L, -1);
        if (!strcmp(c, "ansi")) color = SJ_PLOT_ANSI;
        else if (!strcmp(c, "ansi256")) color = SJ_PLOT_ANSI256;
        else if (!strcmp(c, "ansirgb")) color = SJ_PLOT_ANSIRGB;
        else if (!strcmp(c, "mono")) color = SJ_PLOT_MONO;
        else luaL_error(L, "plot.text.color: unknown value \"%s\" (expected mono, ansi, ansi256 or ansirgb)", c);
    } else if (ct != LUA_TNIL) {
        luaL_error(L, "plot.text.color: expected a string or a boolean");
    }
    lua_pop(L, 1);
    return color;
}

/* text = true or {w, h, color}; window = true */
static void read_text_window(lua_State *L, int idx, SjlPlotSpec *sp, int nfiles)
{
    SjPlotSpec *s = &sp->s;
    int t = lua_getfield(L, idx, "text");
    if (t == LUA_TTABLE || (t == LUA_TBOOLEAN && lua_toboolean(L, -1))) {
        if (nfiles) luaL_error(L, "plot.text: a text plot writes no file (drop png/svg/pdf/path)");
        sp->text = 1;
        s->term = sj_plot_braille_ok() ? SJ_PLOT_BRAILLE : SJ_PLOT_TEXT;
        s->width = 80;
        s->height = 24;
        if (t == LUA_TTABLE) {
            lua_geti(L, -1, 1), lua_geti(L, -2, 2);
            int pos = lua_isnumber(L, -1) && lua_isnumber(L, -2);
            lua_pop(L, 2);
            lua_getfield(L, -1, "w"), lua_getfield(L, -2, "h");
            int named = lua_isnumber(L, -1) || lua_isnumber(L, -2);
            lua_pop(L, 2);
            if (pos || named) read_size(L, "text", &s->width, &s->height);
            s->color = read_text_color(L);
            int bt = lua_getfield(L, -1, "braille");
            if (bt == LUA_TBOOLEAN) s->term = lua_toboolean(L, -1) ? SJ_PLOT_BRAILLE : SJ_PLOT_TEXT;
            else if (bt != LUA_TNIL) luaL_error(L, "plot.text.braille: expected a boolean (got %s)", luaL_typename(L, -1));
            lua_pop(L, 1);
        }
    } else if (t != LUA_TNIL && t != LUA_TBOOLEAN) {
        luaL_error(L, "plot.text: expected true or {w = columns, h = lines, color = ..., braille = false} (got %s)", luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    if (lua_getfield(L, idx, "window"), lua_toboolean(L, -1)) {
        if (nfiles || sp->text) luaL_error(L, "plot.window: cannot be combined with a file or text");
        sp->window = 1;
        s->term = SJ_PLOT_WINDOW;
    }
    lua_pop(L, 1);
}

/* {==== Reference lines, style, the rest ====} */

/* One field of a reference line: positional index i or the name k. */
static int ref_field(lua_State *L, int i, const char *k)
{
    if (lua_geti(L, -1, i) == LUA_TNIL) {
        lua_pop(L, 1);
        lua_getfield(L, -1, k);
    }
    return lua_type(L, -1);
}

/* refs = {{"H", 20000, "H min"}, {column = "t", value = 600, label = "..."}} */
static void read_refs(lua_State *L, int idx, SjlPlotSpec *sp)
{
    int t = lua_getfield(L, idx, "refs");
    if (t == LUA_TTABLE) {
        int n = (int)lua_rawlen(L, -1);
        if (n > SJL_PLOT_MAX_REFS)
            luaL_error(L, "plot.refs: at most %d lines (got %d)", SJL_PLOT_MAX_REFS, n);
        for (int i = 0; i < n; i++) {
            if (lua_geti(L, -1, i + 1) != LUA_TTABLE)
                luaL_error(L, "plot.refs[%d]: expected {column, value, label}", i + 1);
            SjPlotRef *r = &sp->refs[i];
            if (ref_field(L, 1, "column") != LUA_TSTRING)
                luaL_error(L, "plot.refs[%d].column: expected a column name", i + 1);
            r->column = lua_tostring(L, -1);
            lua_pop(L, 1);
            if (ref_field(L, 2, "value") != LUA_TNUMBER)
                luaL_error(L, "plot.refs[%d].value: expected a number", i + 1);
            r->value = lua_tonumber(L, -1);
            lua_pop(L, 1);
            int lt = ref_field(L, 3, "label");
            if (lt == LUA_TSTRING) r->label = lua_tostring(L, -1);
            else if (lt != LUA_TNIL) luaL_error(L, "plot.refs[%d].label: expected a string", i + 1);
            lua_pop(L, 2); /* label, ref */
        }
        sp->s.nrefs = n;
        sp->s.refs = sp->refs;
    } else if (t != LUA_TNIL) {
        luaL_error(L, "plot.refs: expected a list of {column, value, label}");
    }
    lua_pop(L, 1);
}

static SjPlotStyle read_style(lua_State *L, int idx)
{
    const char *style = opt_string(L, idx, "style");
    if (!style) return SJ_PLOT_STYLE_AUTO;
    if (!strcmp(style, "lines")) return SJ_PLOT_LINES;
    if (!strcmp(style, "points")) return SJ_PLOT_POINTS;
    if (!strcmp(style, "linespoints")) return SJ_PLOT_LINESPOINTS;
    return luaL_error(L, "plot.style: unknown value \"%s\" (expected lines, points or linespoints)", style);
}

static int is_false(lua_State *L, int idx, const char *k)
{
    int off = lua_getfield(L, idx, k) == LUA_TBOOLEAN && !lua_toboolean(L, -1);
    lua_pop(L, 1);
    return off;
}

void sjl_plot_read_spec(lua_State *L, int idx, SjlPlotSpec *sp, int is_table)
{
    memset(sp, 0, sizeof *sp);
    if (lua_isnoneornil(L, idx)) return;
    luaL_checktype(L, idx, LUA_TTABLE);
    check_fields(L, idx);
    SjPlotSpec *s = &sp->s;
    read_panels(L, idx, sp);
    s->title = opt_string(L, idx, "title");
    int nfiles = read_outputs(L, idx, s);
    if (lua_getfield(L, idx, "size") == LUA_TTABLE) read_size(L, "size", &s->width, &s->height);
    else if (!lua_isnil(L, -1))
        luaL_error(L, "plot.size: expected {width, height} (got %s)", luaL_typename(L, -1));
    lua_pop(L, 1);
    read_text_window(L, idx, sp, nfiles);
    read_refs(L, idx, sp);
    s->style = read_style(L, idx);
    s->layout_cols = opt_int(L, idx, "layout", 0, SJL_PLOT_MAX_PANELS, " (panels per row)");
    s->font = opt_string(L, idx, "font");
    s->font_size = opt_number(L, idx, "font_size", 0, 500, " (points; 0: from the size)");
    s->max_points = opt_int(L, idx, "max_points", -1000000000, 1000000000,
                            " (0: the default, negative: every point)");
    s->no_engine = is_false(L, idx, "engine");
    s->no_key = is_false(L, idx, "key");
    sp->group = opt_string(L, idx, "group");
    if (sp->group && !is_table) luaL_error(L, "plot.group: only for tables and rows, not trajectories");
}

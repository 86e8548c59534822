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
    "logscale", "xrange", "yrange", "xlabel", "ylabel", "points", "grid", "colors", "sixel",
    NULL};

/* {==== Field helpers ====} */

static int plot_rgb_ok(const char *c)
{
    if (!c || c[0] != '#' || strlen(c) != 7) return 0;
    for (int i = 1; i < 7; i++)
        if (!strchr("0123456789abcdefABCDEF", c[i])) return 0;
    return 1;
}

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
    t = lua_getfield(L, idx, "sixel");
    if (t == LUA_TTABLE || (t == LUA_TBOOLEAN && lua_toboolean(L, -1))) {
        if (nfiles || sp->text) luaL_error(L, "plot.sixel: cannot be combined with a file or text");
        s->term = SJ_PLOT_SIXEL;
        if (t == LUA_TTABLE) read_size(L, "sixel", &s->width, &s->height);
        else s->width = 800, s->height = 480;
    } else if (t != LUA_TNIL && t != LUA_TBOOLEAN) {
        luaL_error(L, "plot.sixel: expected true or {width, height} in pixels (got %s)", luaL_typename(L, -1));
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

/* One of names[] (NULL-terminated) at the top of the stack: its index. */
static int pick(lua_State *L, const char *const *names, const char *field)
{
    const char *v = lua_tostring(L, -1);
    for (int i = 0; names[i]; i++)
        if (!strcmp(v, names[i])) return i;
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 0; names[i]; i++) {
        if (i) luaL_addstring(&b, ", ");
        luaL_addstring(&b, names[i]);
    }
    luaL_pushresult(&b);
    return luaL_error(L, "%s: unknown value \"%s\" (expected %s)", field, v, lua_tostring(L, -1));
}

/* A string, or a list of strings one per series (which may stop early),
 * each one of names[]: returns the single value (or -1 for a list, whose
 * values go to per[]), or def when the field is absent. */
static int one_or_list(lua_State *L, int idx, const char *k, const char *const *names, int *per,
                       int *nper, int def)
{
    char field[64];
    int t = lua_getfield(L, idx, k), v = def;
    if (t == LUA_TSTRING) {
        snprintf(field, sizeof field, "plot.%s", k);
        v = pick(L, names, field);
    } else if (t == LUA_TTABLE) {
        int n = (int)lua_rawlen(L, -1);
        if (n > SJL_PLOT_MAX_SERIES)
            luaL_error(L, "plot.%s: at most %d entries (got %d)", k, SJL_PLOT_MAX_SERIES, n);
        for (int i = 0; i < n; i++) {
            snprintf(field, sizeof field, "plot.%s[%d]", k, i + 1);
            if (lua_geti(L, -1, i + 1) != LUA_TSTRING)
                luaL_error(L, "%s: expected a string (got %s)", field, luaL_typename(L, -1));
            per[i] = pick(L, names, field);
            lua_pop(L, 1);
        }
        *nper = n;
        v = -1;
    } else if (t != LUA_TNIL && !(t == LUA_TBOOLEAN && !strcmp(k, "points"))) {
        luaL_error(L, "plot.%s: expected a string or a list of strings (got %s)", k, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    return v;
}

static const char *const style_names[] = {"lines", "points", "linespoints", NULL};
static const char *const marker_names[] = {"circle", "square", "triangle", "diamond", "down",
                                           "cross", "plus", "star", "open circle", "open square",
                                           "open triangle", "open diamond", NULL};

/* colors = {"#0072B2", "#D55E00", ...}: one per series (false: the palette's) */
static int read_colors(lua_State *L, int idx, SjlPlotSpec *sp)
{
    int t = lua_getfield(L, idx, "colors"), n = 0;
    if (t == LUA_TTABLE) {
        n = (int)lua_rawlen(L, -1);
        if (n > SJL_PLOT_MAX_SERIES)
            luaL_error(L, "plot.colors: at most %d entries (got %d)", SJL_PLOT_MAX_SERIES, n);
        for (int i = 0; i < n; i++) {
            int ct = lua_geti(L, -1, i + 1);
            if (ct == LUA_TSTRING && plot_rgb_ok(lua_tostring(L, -1))) sp->colors[i] = lua_tostring(L, -1);
            else if (!(ct == LUA_TBOOLEAN && !lua_toboolean(L, -1)))
                luaL_error(L, "plot.colors[%d]: expected \"#rrggbb\" or false", i + 1);
            lua_pop(L, 1);
        }
        sp->s.series_color = sp->colors;
    } else if (t != LUA_TNIL) {
        luaL_error(L, "plot.colors: expected a list of \"#rrggbb\" (got %s)", luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    return n;
}

/* style = "lines" or {"lines", "points", ...}; points = true or
 * {"circle", "square", ...}: markers per series */
static void read_styles(lua_State *L, int idx, SjlPlotSpec *sp)
{
    SjPlotSpec *s = &sp->s;
    int per[SJL_PLOT_MAX_SERIES], nstyle = 0, nmark = 0;
    int v = one_or_list(L, idx, "style", style_names, per, &nstyle, -2);
    if (v >= 0) s->style = (SjPlotStyle)(SJ_PLOT_LINES + v);
    for (int i = 0; i < nstyle; i++) sp->styles[i] = (SjPlotStyle)(SJ_PLOT_LINES + per[i]);
    if (lua_getfield(L, idx, "points") == LUA_TBOOLEAN) s->points = lua_toboolean(L, -1);
    lua_pop(L, 1);
    v = one_or_list(L, idx, "points", marker_names, per, &nmark, -2);
    if (v >= 0) {
        s->points = 1;
        for (int i = 0; i < SJL_PLOT_MAX_SERIES; i++) sp->markers[i] = (SjPlotMarker)(v + 1);
        nmark = SJL_PLOT_MAX_SERIES;
    } else {
        for (int i = 0; i < nmark; i++) sp->markers[i] = (SjPlotMarker)(per[i] + 1);
        if (nmark) s->points = 1;
    }
    int ncol = read_colors(L, idx, sp);
    s->nseries_style = nstyle > nmark ? nstyle : nmark;
    if (ncol > s->nseries_style) s->nseries_style = ncol;
    s->series_style = sp->styles;
    s->series_marker = sp->markers;
}

/* xrange = {min, max} or {min = , max = }; either may be nil */
static void read_range(lua_State *L, int idx, const char *k, SjPlotRange *r)
{
    int t = lua_getfield(L, idx, k);
    if (t == LUA_TTABLE) {
        static const char *const names[2] = {"min", "max"};
        for (int i = 0; i < 2; i++) {
            if (lua_geti(L, -1, i + 1) == LUA_TNIL) lua_pop(L, 1), lua_getfield(L, -1, names[i]);
            if (lua_type(L, -1) == LUA_TNUMBER) {
                double v = lua_tonumber(L, -1);
                if (!isfinite(v)) luaL_error(L, "plot.%s.%s: must be a finite number", k, names[i]);
                if (i == 0) r->has_min = 1, r->min = v;
                else r->has_max = 1, r->max = v;
            } else if (!lua_isnil(L, -1)) {
                luaL_error(L, "plot.%s.%s: expected a number or nil (got %s)", k, names[i],
                           luaL_typename(L, -1));
            }
            lua_pop(L, 1);
        }
        if (r->has_min && r->has_max && !(r->min < r->max))
            luaL_error(L, "plot.%s: the minimum must be below the maximum", k);
    } else if (t != LUA_TNIL) {
        luaL_error(L, "plot.%s: expected {min, max} (got %s)", k, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
}

/* logscale = "x", "y" or "xy"; grid = true/false; key = false or where */
static void read_axes(lua_State *L, int idx, SjPlotSpec *s)
{
    const char *log = opt_string(L, idx, "logscale");
    if (log) {
        if (!strcmp(log, "x")) s->logx = 1;
        else if (!strcmp(log, "y")) s->logy = 1;
        else if (!strcmp(log, "xy") || !strcmp(log, "yx")) s->logx = s->logy = 1;
        else luaL_error(L, "plot.logscale: unknown value \"%s\" (expected x, y or xy)", log);
    }
    read_range(L, idx, "xrange", &s->xrange);
    read_range(L, idx, "yrange", &s->yrange);
    s->xlabel = opt_string(L, idx, "xlabel");
    s->ylabel = opt_string(L, idx, "ylabel");
    int t = lua_getfield(L, idx, "grid");
    if (t == LUA_TBOOLEAN) s->grid = lua_toboolean(L, -1) ? 1 : -1;
    else if (t != LUA_TNIL) luaL_error(L, "plot.grid: expected a boolean (got %s)", luaL_typename(L, -1));
    lua_pop(L, 1);
    static const char *const where[] = {"top right", "top left", "bottom right", "bottom left",
                                        "below", NULL};
    t = lua_getfield(L, idx, "key");
    if (t == LUA_TSTRING) s->key_pos = (SjPlotKeyPos)pick(L, where, "plot.key");
    else if (t == LUA_TBOOLEAN) s->no_key = !lua_toboolean(L, -1);
    else if (t != LUA_TNIL)
        luaL_error(L, "plot.key: expected false or a position such as \"top left\" (got %s)",
                   luaL_typename(L, -1));
    lua_pop(L, 1);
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
    read_styles(L, idx, sp);
    read_axes(L, idx, s);
    s->layout_cols = opt_int(L, idx, "layout", 0, SJL_PLOT_MAX_PANELS, " (panels per row)");
    s->font = opt_string(L, idx, "font");
    s->font_size = opt_number(L, idx, "font_size", 0, 500, " (points; 0: from the size)");
    s->max_points = opt_int(L, idx, "max_points", -1000000000, 1000000000,
                            " (0: the default, negative: every point)");
    s->no_engine = is_false(L, idx, "engine");
    sp->group = opt_string(L, idx, "group");
    if (sp->group && !is_table) luaL_error(L, "plot.group: only for tables and rows, not trajectories");
}

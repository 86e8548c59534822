/* The Lua console (see tui_console.h). The user's code runs under
 * sj_script_pcall (a traceback on error, Ctrl-C interrupts it); the TUI's
 * work around it (setting `scenario` and `traj`, taking a changed
 * `scenario` back) runs protected. */
#define _POSIX_C_SOURCE 200809L
#include "tui_console.h"

#include <lauxlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lskipjet.h"
#include "script.h"
#include "tui_draw.h"
#include "tui_lua.h"
#include "tui_model.h"

const char *const tui_console_help[] = {
    "The Lua console",
    "  The same API as mission scripts (skipjet run): sj = require \"skipjet\" (also the",
    "  globals sj and skipjet). `scenario` is the editor's scenario (a copy: change it or",
    "  assign scenario = ... and the editor takes it after validation); `traj` is the",
    "  trajectory on screen: traj.summary.range, traj:column(\"H\"), traj.events, traj:csv(path).",
    "  sc:with{[\"vehicle.K\"] = 2.5}, sj.fields(), sj.simulate(sc), sj.preset(\"fig5\").",
    "  print and io.write show here; errors show with a traceback; Ctrl-C stops a",
    "  long command. :run FILE runs a script, :clear clears the output, ? shows this.",
    "  Lua API reference: share/doc/lua-api.md.",
    NULL,
};

/* {==== the output buffer ====} */

static void con_push(Tui *t, const char *s, size_t n, int kind)
{
    TuiConsole *c = &t->con;
    char *d = malloc(n + 1);
    if (!d) return;
    memcpy(d, s, n);
    d[n] = 0;
    for (char *p = d; *p; p++)
        if (*p == '\t') *p = ' ';
        else if ((unsigned char)*p < 32) *p = '?';
    int idx;
    if (c->n < TUI_CON_KEEP) {
        idx = (c->first + c->n++) % TUI_CON_KEEP;
    } else {
        idx = c->first;
        free(c->line[idx].text);
        c->first = (c->first + 1) % TUI_CON_KEEP;
    }
    c->line[idx].text = d;
    c->line[idx].kind = kind;
    c->scroll = 0;
}

void tui_console_append(Tui *t, const char *s, size_t n, int kind)
{
    char *partial = t->con.partial;
    for (size_t i = 0; i < n; i++) {
        size_t pl = strlen(partial);
        if (s[i] == '\n' || pl + 1 >= sizeof t->con.partial) {
            con_push(t, partial, pl, kind);
            partial[0] = 0;
            if (s[i] == '\n') continue;
            pl = 0;
        }
        if (s[i] == '\r') continue;
        partial[pl] = s[i];
        partial[pl + 1] = 0;
    }
}

void tui_console_flush(Tui *t, int kind)
{
    if (t->con.partial[0]) {
        con_push(t, t->con.partial, strlen(t->con.partial), kind);
        t->con.partial[0] = 0;
    }
}

void tui_console_line(Tui *t, const char *s, int kind)
{
    tui_console_flush(t, CL_OUT);
    tui_console_append(t, s, strlen(s), kind);
    tui_console_append(t, "\n", 1, kind);
}

void tui_console_clear(Tui *t)
{
    TuiConsole *c = &t->con;
    for (int i = 0; i < c->n; i++) free(c->line[(c->first + i) % TUI_CON_KEEP].text);
    c->n = c->first = 0;
}

/* {==== the editor's globals ====} */

/* `scenario` (a copy, so that a change in place is seen) and `traj` */
static void set_globals(lua_State *L, Tui *t)
{
    tui_model_push(L, t);
    tui_lua_helper(L, t, "copy", 1, 1);
    lua_setglobal(L, "scenario");
    tui_lua_get(L, t, "traj");
    lua_setglobal(L, "traj");
}

typedef struct {
    Tui *t;
    int changed, taken;
} Sync;

/* a `scenario` that differs from the editor's goes to the editor */
static int p_sync(lua_State *L)
{
    Sync *c = lua_touserdata(L, 1);
    lua_getglobal(L, "scenario");
    luaL_getmetatable(L, SJL_SCENARIO);
    int is_object = lua_getmetatable(L, -2) && lua_rawequal(L, -1, -2);
    lua_settop(L, 2);
    if (is_object) {
        tui_lua_helper(L, c->t, "source", 1, 1);
        tui_lua_get(L, c->t, "source");
        c->changed = !lua_rawequal(L, -1, -2);
        lua_pop(L, 2);
        if (!c->changed) return 0;
        lua_getglobal(L, "scenario");
    }
    c->changed = 1;
    tui_model_accept_top(L, c->t, ACCEPT_EDIT);
    c->taken = 1;
    return 0;
}

static void sync_scenario(Tui *t)
{
    Sync c = {t, 0, 0};
    if (tui_protect(t, p_sync, &c, "") == 0 && !c.changed) return;
    if (c.taken) {
        tui_console_line(t, "-- scenario accepted into the editor", CL_INFO);
        tui_msg(t, 0, "scenario from the console accepted");
    } else {
        tui_console_line(t, t->msg, CL_ERR);
        tui_console_line(t, "-- scenario not accepted; the editor keeps its own", CL_INFO);
    }
}

/* {==== evaluation ====} */

/* the values above base, tab-separated as lua.c prints them, tables
 * readably (their __tostring may raise: this runs protected) */
static void print_results(lua_State *L, Tui *t, int base)
{
    int nr = lua_gettop(L) - base;
    if (nr <= 0) return;
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 1; i <= nr; i++) {
        if (i > 1) luaL_addchar(&b, '\t');
        lua_pushvalue(L, base + i);
        tui_lua_helper(L, t, "repr", 1, 1);
        luaL_addvalue(&b);
    }
    luaL_pushresult(&b);
    tui_console_line(t, lua_tostring(L, -1), CL_OUT);
}

/* lua.c's test: a syntax error at the end of the input means the chunk
 * goes on in the next line */
static int incomplete(lua_State *L, int rc)
{
    size_t n;
    const char *m = lua_tolstring(L, -1, &n);
    return rc == LUA_ERRSYNTAX && m && n >= 5 && !strcmp(m + n - 5, "<eof>");
}

/* a chunk as an expression first (its values printed), else as statements;
 * one that is not complete yet waits for the next line (*more) */
static int run_chunk(lua_State *L, Tui *t, const char *line, int *more)
{
    size_t n = strlen(line);
    lua_pushfstring(L, "return %s", line);
    int rc = luaL_loadbuffer(L, lua_tostring(L, -1), lua_rawlen(L, -1), "=console");
    lua_remove(L, -2);
    if (rc != LUA_OK) {
        lua_pop(L, 1);
        rc = luaL_loadbuffer(L, line, n, "=console");
    }
    if (rc != LUA_OK && incomplete(L, rc)) {
        *more = 1;
        return LUA_OK;
    }
    if (rc != LUA_OK) return rc;
    int base = lua_gettop(L) - 1;
    rc = sj_script_pcall(L, 0, LUA_MULTRET);
    if (rc == LUA_OK) print_results(L, t, base);
    return rc;
}

static int run_file(lua_State *L, Tui *t, const char *p)
{
    while (*p == ' ') p++;
    if (!*p) {
        tui_console_line(t, ":run needs a file: :run FILE.lua", CL_ERR);
        return LUA_OK;
    }
    char *argv[1] = {(char *)p};
    return sj_script_run_file(L, p, 1, argv, 0);
}

typedef struct {
    Tui *t;
    const char *line;
    int is_run, more;
} Eval;

static int p_eval(lua_State *L)
{
    Eval *e = lua_touserdata(L, 1);
    Tui *t = e->t;
    set_globals(L, t);
    t->lua_busy = 1;
    int rc = e->is_run ? run_file(L, t, e->line + 4) : run_chunk(L, t, e->line, &e->more);
    t->lua_busy = 0;
    if (rc != LUA_OK) {
        const char *m = lua_tostring(L, -1);
        tui_console_line(t, m ? m : "(error without a message)", CL_ERR);
    }
    return 0;
}

/* the line, after the lines of a chunk that is not complete yet */
static const char *chunk_of(Tui *t, const char *line, char *buf, size_t n)
{
    if (!t->con.more) return line;
    snprintf(buf, n, "%s\n%s", t->con.chunk, line);
    return buf;
}

void tui_console_eval(Tui *t, const char *typed)
{
    static char joined[TUI_CHUNK_MAX + TUI_LINE_MAX + 2]; /* scratch, too big for the stack */
    tui_console_flush(t, CL_OUT);
    const char *line = chunk_of(t, typed, joined, sizeof joined);
    t->con.more = 0;
    while (*line == ' ') line++;
    if (!*line) return;
    if (!strcmp(line, ":clear")) {
        tui_console_clear(t);
        return;
    }
    if (!strcmp(line, "?") || !strcmp(line, ":help")) {
        for (int i = 0; tui_console_help[i]; i++) tui_console_line(t, tui_console_help[i], CL_INFO);
        return;
    }
    Eval e = {t, line, !strncmp(line, ":run", 4) && (line[4] == ' ' || !line[4]), 0};
    if (line[0] == ':' && !e.is_run) {
        tui_console_line(t, "console commands: :run FILE, :clear, :help or ? (anything else is Lua)", CL_ERR);
        return;
    }
    char keep[sizeof t->msg];
    snprintf(keep, sizeof keep, "%s", t->msg);
    if (tui_protect(t, p_eval, &e, "") != 0) {
        tui_console_line(t, t->msg, CL_ERR);
        snprintf(t->msg, sizeof t->msg, "%s", keep);
    }
    if (e.more && strlen(line) < TUI_CHUNK_MAX) {
        snprintf(t->con.chunk, sizeof t->con.chunk, "%s", line);
        t->con.more = 1;
        return;
    }
    if (e.more) tui_console_line(t, "(the chunk is too long: it was dropped)", CL_ERR);
    t->lua_busy = 0;
    if (sj_script_interrupted()) sj_script_clear_interrupt();
    lua_sethook(t->L, NULL, 0, 0);
    fflush(stdout);
    fflush(stderr);
    tui_console_flush(t, CL_OUT);
    sync_scenario(t);
}

void tui_console_submit(Tui *t)
{
    char text[TUI_LINE_MAX];
    snprintf(text, sizeof text, "%s", t->con.input.buf);
    tui_history_add(&t->con.hist, text);
    tui_line_set(&t->con.input, "");
    char echo[TUI_LINE_MAX + 4];
    snprintf(echo, sizeof echo, "%s %s", t->con.more ? ">>" : ">", text);
    tui_console_line(t, echo, CL_IN);
    tui_msg(t, 0, "running... (Ctrl-C stops)");
    tui_draw(t);
    tui_console_eval(t, text);
    if (!strcmp(t->msg, "running... (Ctrl-C stops)")) t->msg[0] = 0;
}

int tui_console_drop_chunk(Tui *t)
{
    if (!t->con.more) return 0;
    t->con.more = 0;
    tui_console_line(t, "-- chunk dropped", CL_INFO);
    return 1;
}

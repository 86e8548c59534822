/* The TUI's model (see tui_model.h). The Lua values live in the model
 * table (tui_lua.h): T (the helpers of tui_model.lua), scenario (the
 * current scenario object), source (its tostring), saved and saved_source
 * (the state of the file or preset it came from), undo (earlier
 * scenarios) and traj (the console's trajectory). */
#define _POSIX_C_SOURCE 200809L
#include "tui_model.h"

#include <errno.h>
#include <lauxlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "lskipjet.h"
#include "sj_clock.h"
#include "tui_lua.h"

void tui_model_push(lua_State *L, Tui *t) { tui_lua_get(L, t, "scenario"); }

/* {==== rows of the editor ====} */

static void row_str(lua_State *L, const char *key, char *dst, size_t n)
{
    lua_getfield(L, -1, key);
    if (lua_type(L, -1) == LUA_TSTRING) snprintf(dst, n, "%s", lua_tostring(L, -1));
    lua_pop(L, 1);
}

static void read_row(lua_State *L, TuiRow *r)
{
    char kind[16] = "";
    row_str(L, "kind", kind, sizeof kind);
    r->kind = !strcmp(kind, "group") ? ROW_GROUP : !strcmp(kind, "burn") ? ROW_BURN
            : !strcmp(kind, "add")   ? ROW_ADD : ROW_FIELD;
    row_str(L, "path", r->path, sizeof r->path);
    row_str(L, "label", r->label, sizeof r->label);
    row_str(L, "value", r->value, sizeof r->value);
    row_str(L, "on", r->on, sizeof r->on);
    row_str(L, "off", r->off, sizeof r->off);
    row_str(L, "unit", r->unit, sizeof r->unit);
    row_str(L, "type", r->type, sizeof r->type);
    lua_getfield(L, -1, "burn");
    r->burn = (int)lua_tointeger(L, -1);
    lua_getfield(L, -2, "modified");
    r->modified = lua_toboolean(L, -1);
    lua_getfield(L, -3, "top");
    r->top = lua_toboolean(L, -1);
    lua_pop(L, 3);
}

/* the rows of the current scenario, built in a userdata (collected if
 * anything raises) and copied out once complete */
static void refresh_rows(lua_State *L, Tui *t)
{
    tui_model_push(L, t);
    tui_lua_get(L, t, "saved");
    tui_lua_helper(L, t, "rows", 2, 1);
    int n = (int)luaL_len(L, -1);
    size_t size = (size_t)(n > 0 ? n : 1) * sizeof(TuiRow);
    TuiRow *tmp = lua_newuserdatauv(L, size, 0);
    memset(tmp, 0, size);
    for (int i = 0; i < n; i++) {
        lua_rawgeti(L, -2, i + 1);
        read_row(L, &tmp[i]);
        lua_pop(L, 1);
    }
    TuiRow *rows = malloc(size);
    if (!rows) luaL_error(L, "out of memory");
    memcpy(rows, tmp, size);
    lua_pop(L, 2);
    free(t->rows);
    t->rows = rows;
    t->nrows = n;
    if (t->sel >= n) t->sel = n - 1;
    if (t->sel < 0) t->sel = 0;
}

static void refresh_name(lua_State *L, Tui *t)
{
    tui_model_push(L, t);
    lua_getfield(L, -1, "name");
    snprintf(t->name, sizeof t->name, "%s", lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "scenario");
    lua_pop(L, 2);
}

static void refresh_dirty(lua_State *L, Tui *t)
{
    tui_lua_get(L, t, "source");
    tui_lua_get(L, t, "saved_source");
    t->dirty = !lua_rawequal(L, -1, -2);
    lua_pop(L, 2);
}

/* the pinned curve's legend: what differs in the pinned scenario */
static void refresh_pin_label(lua_State *L, Tui *t)
{
    tui_lua_get(L, t, "pinned");
    if (lua_isnil(L, -1)) {
        lua_pop(L, 1);
        return;
    }
    tui_model_push(L, t);
    tui_lua_helper(L, t, "diff", 2, 1);
    const char *d = lua_tostring(L, -1);
    snprintf(t->pin_label, sizeof t->pin_label, "pinned: %s", d && *d ? d : "the same scenario");
    lua_pop(L, 1);
}

static int p_pin(lua_State *L)
{
    Tui *t = lua_touserdata(L, 1);
    if (t->pin) tui_model_push(L, t);
    else lua_pushnil(L);
    tui_lua_set(L, t, "pinned");
    refresh_pin_label(L, t);
    return 0;
}

void tui_model_pin(Tui *t) { tui_protect(t, p_pin, t, "pin"); }

/* {==== simulation ====} */

static void simulate(lua_State *L, Tui *t)
{
    tui_model_push(L, t);
    sjl_checkscenario(L, -1, t->scbuf);
    t->req_ms = 1e3 * sj_monotonic_s();
    tui_sim_request(t->work, t->scbuf, ++t->gen);
}

static int p_simulate(lua_State *L)
{
    simulate(L, lua_touserdata(L, 1));
    return 0;
}

void tui_model_simulate(Tui *t) { tui_protect(t, p_simulate, t, ""); }

/* {==== accepting a new scenario ====} */

/* the current scenario onto the undo (or redo) list, the oldest dropped
 * beyond TUI_UNDO_KEEP */
static void list_push(lua_State *L, Tui *t, const char *list)
{
    tui_lua_get(L, t, list);
    tui_model_push(L, t);
    lua_Integer n = (lua_Integer)lua_rawlen(L, -2) + 1;
    lua_rawseti(L, -2, n);
    for (; n > TUI_UNDO_KEEP; n--) {
        for (lua_Integer i = 1; i < n; i++) lua_rawgeti(L, -1, i + 1), lua_rawseti(L, -2, i);
        lua_pushnil(L);
        lua_rawseti(L, -2, n);
    }
    lua_pop(L, 1);
}

int tui_model_accept_top(lua_State *L, Tui *t, TuiAccept how)
{
    tui_lua_helper(L, t, "accept", 1, 2); /* sc, source */
    tui_lua_get(L, t, "source");
    int same = lua_rawequal(L, -1, -2);
    lua_pop(L, 1);
    if (same && how != ACCEPT_FILE) {
        lua_pop(L, 2);
        return 0;
    }
    list_push(L, t, how == ACCEPT_UNDO ? "redo" : "undo");
    if (how == ACCEPT_EDIT || how == ACCEPT_FILE) {
        lua_newtable(L);
        tui_lua_set(L, t, "redo");
    }
    t->changes++;
    tui_lua_set(L, t, "source");
    tui_lua_set(L, t, "scenario");
    if (how == ACCEPT_FILE) tui_model_mark_saved(L, t);
    refresh_dirty(L, t);
    refresh_name(L, t);
    refresh_rows(L, t);
    refresh_pin_label(L, t);
    simulate(L, t);
    return 1;
}

void tui_model_mark_saved(lua_State *L, Tui *t)
{
    tui_model_push(L, t);
    tui_lua_set(L, t, "saved");
    tui_lua_get(L, t, "source");
    tui_lua_set(L, t, "saved_source");
    t->dirty = 0;
    refresh_rows(L, t);
}

/* {==== operations ====} */

static const char *const op_names[] = {"edit", "nudge", "cycle", "default", "burn_add", "burn_del", "burn_shift"};

typedef struct {
    Tui *t;
    const TuiOp *op;
} OpCall;

static int p_op(lua_State *L)
{
    OpCall *c = lua_touserdata(L, 1);
    const TuiOp *op = c->op;
    tui_model_push(L, c->t);
    lua_createtable(L, 0, 5);
    if (op->path) lua_pushstring(L, op->path), lua_setfield(L, -2, "path");
    if (op->text) lua_pushstring(L, op->text), lua_setfield(L, -2, "text");
    lua_pushinteger(L, op->burn);
    lua_setfield(L, -2, "burn");
    lua_pushinteger(L, op->col);
    lua_setfield(L, -2, "col");
    lua_pushinteger(L, op->dir);
    lua_setfield(L, -2, "dir");
    tui_lua_helper(L, c->t, op_names[op->kind], 2, 2);
    if (lua_type(L, -1) == LUA_TSTRING) snprintf(c->t->op_note, sizeof c->t->op_note, "%s", lua_tostring(L, -1));
    lua_pop(L, 1);
    tui_model_accept_top(L, c->t, ACCEPT_EDIT);
    return 0;
}

int tui_model_op(Tui *t, const TuiOp *op)
{
    OpCall c = {t, op};
    t->op_note[0] = 0;
    return tui_protect(t, p_op, &c, "");
}

typedef struct {
    Tui *t;
    int redo;
    lua_Integer left;
} UndoCall;

/* the newest scenario of the undo (or redo) list becomes the current one */
static int p_undo(lua_State *L)
{
    UndoCall *c = lua_touserdata(L, 1);
    tui_lua_get(L, c->t, c->redo ? "redo" : "undo");
    lua_Integer n = (lua_Integer)lua_rawlen(L, -1);
    c->left = n - 1;
    if (n == 0) return 0;
    lua_rawgeti(L, -1, n);
    lua_pushnil(L);
    lua_rawseti(L, -3, n);
    tui_model_accept_top(L, c->t, c->redo ? ACCEPT_REDO : ACCEPT_UNDO);
    return 0;
}

static int undo_redo(Tui *t, int redo)
{
    UndoCall c = {t, redo, 0};
    if (tui_protect(t, p_undo, &c, redo ? "redo" : "undo") != 0) return -1;
    if (c.left < 0) tui_msg(t, 0, "nothing to %s", redo ? "redo" : "undo");
    else tui_msg(t, 0, "%s (%lld more)", redo ? "redone" : "undone", (long long)c.left);
    return c.left < 0 ? -1 : 0;
}

int tui_model_undo(Tui *t) { return undo_redo(t, 0); }
int tui_model_redo(Tui *t) { return undo_redo(t, 1); }

/* {==== what other modules read ====} */

typedef struct {
    Tui *t;
    const TuiRow *r;
    int col;
    char *buf;
    size_t n;
} EditText;

static int p_edit_text(lua_State *L)
{
    EditText *c = lua_touserdata(L, 1);
    tui_model_push(L, c->t);
    lua_createtable(L, 0, 3);
    lua_pushstring(L, c->r->path);
    lua_setfield(L, -2, "path");
    lua_pushinteger(L, c->r->burn);
    lua_setfield(L, -2, "burn");
    lua_pushinteger(L, c->col);
    lua_setfield(L, -2, "col");
    tui_lua_helper(L, c->t, "edit_text", 2, 1);
    if (lua_type(L, -1) == LUA_TSTRING) snprintf(c->buf, c->n, "%s", lua_tostring(L, -1));
    return 0;
}

void tui_model_edit_text(Tui *t, const TuiRow *r, int col, char *buf, size_t n)
{
    EditText c = {t, r, col, buf, n};
    buf[0] = 0;
    tui_protect(t, p_edit_text, &c, NULL);
}

static int trajbuf_gc(lua_State *L)
{
    sj_traj_free(lua_touserdata(L, 1));
    return 0;
}

/* The trajectory object gets its own copy of the run's rows (the run is
 * shared with the plot worker). The copy is made in a userdata whose __gc
 * frees it if anything raises before it moves into the object. */
static int p_set_traj(lua_State *L)
{
    Tui *t = lua_touserdata(L, 1);
    SjTrajectory *c = lua_newuserdatauv(L, sizeof *c, 0);
    sj_traj_init(c);
    if (luaL_newmetatable(L, "skipjet.tui.trajbuf")) {
        lua_pushcfunction(L, trajbuf_gc);
        lua_setfield(L, -2, "__gc");
    }
    lua_setmetatable(L, -2);
    const SjTrajectory *s = &t->run->tr;
    double row[SJ_NCOLS] = {0};
    int rc = sj_traj_set_columns(c, s->cols); /* the columns the run's models bring */
    for (size_t i = 0; i < s->n && rc == SJ_OK; i++) {
        for (int k = 0; k < SJ_NCOLS; k++)
            if (sj_traj_has(s, k)) row[k] = s->col[k][i];
        rc = sj_traj_push_row(c, row);
    }
    for (size_t i = 0; i < s->nev && rc == SJ_OK; i++) rc = sj_traj_push_event(c, &s->ev[i]);
    if (rc != SJ_OK) return luaL_error(L, "out of memory");
    c->sum = s->sum;
    int have_sc = t->run->gen == t->gen;
    if (have_sc) tui_model_push(L, t);
    sjl_pushtrajectory(L, c, &t->run->sc, have_sc ? -1 : 0);
    tui_lua_set(L, t, "traj");
    return 0;
}

void tui_model_set_traj(Tui *t)
{
    if (t->run) tui_protect(t, p_set_traj, t, NULL);
}

typedef struct {
    Tui *t;
    char *src;
    int burns, can;
} Query;

static int p_query(lua_State *L)
{
    Query *q = lua_touserdata(L, 1);
    tui_model_push(L, q->t);
    tui_lua_helper(L, q->t, "burns", 1, 1);
    q->burns = (int)lua_tointeger(L, -1);
    tui_lua_get(L, q->t, "T");
    lua_getfield(L, -1, "can_optimize");
    q->can = lua_toboolean(L, -1);
    tui_lua_get(L, q->t, "source");
    size_t n;
    const char *s = lua_tolstring(L, -1, &n);
    if (s && (q->src = malloc(n + 1))) memcpy(q->src, s, n + 1);
    return 0;
}

static Query query(Tui *t)
{
    Query q = {t, NULL, 0, 0};
    tui_protect(t, p_query, &q, NULL);
    return q;
}

char *tui_model_source(Tui *t) { return query(t).src; }

int tui_model_burns(Tui *t)
{
    Query q = query(t);
    free(q.src);
    return q.burns;
}

int tui_model_can_optimize(Tui *t)
{
    Query q = query(t);
    free(q.src);
    return q.can;
}

typedef struct {
    Tui *t;
    const SjSchedule *s;
} TakeSchedule;

static int p_take_schedule(lua_State *L)
{
    TakeSchedule *c = lua_touserdata(L, 1);
    tui_model_push(L, c->t);
    lua_getfield(L, -1, "with");
    lua_insert(L, -2);
    lua_createtable(L, 0, 1);
    sjl_pushschedule(L, c->s);
    lua_setfield(L, -2, "schedule");
    lua_call(L, 2, 1);
    tui_model_accept_top(L, c->t, ACCEPT_EDIT);
    return 0;
}

int tui_model_take_schedule(Tui *t, const SjSchedule *s)
{
    TakeSchedule c = {t, s};
    return tui_protect(t, p_take_schedule, &c, "optimise");
}

typedef struct {
    Tui *t;
    SjScenario *out;
} Current;

static int p_current(lua_State *L)
{
    Current *c = lua_touserdata(L, 1);
    tui_model_push(L, c->t);
    sjl_checkscenario(L, -1, c->out);
    return 0;
}

int tui_model_current(Tui *t, SjScenario *out)
{
    Current c = {t, out};
    return tui_protect(t, p_current, &c, "");
}

typedef struct {
    Tui *t;
    const char *text;
} Options;

static int p_check_options(lua_State *L)
{
    Options *c = lua_touserdata(L, 1);
    tui_lua_get(L, c->t, "options");
    lua_pushstring(L, c->text);
    lua_call(L, 1, 1);
    return 0;
}

int tui_model_check_options(Tui *t, const char *text)
{
    Options c = {t, text};
    return tui_protect(t, p_check_options, &c, "optimise");
}

typedef struct {
    Tui *t;
    const char *path;
    TuiAccept how;
} Load;

static int p_load(lua_State *L)
{
    Load *c = lua_touserdata(L, 1);
    lua_pushstring(L, c->path);
    tui_lua_helper(L, c->t, "load", 1, 1);
    tui_model_accept_top(L, c->t, c->how);
    return 0;
}

int tui_model_load(Tui *t, const char *path, TuiAccept how, const char *what)
{
    Load c = {t, path, how};
    return tui_protect(t, p_load, &c, what);
}

/* {==== setup ====} */

typedef struct {
    Tui *t;
    const char *file;
} Init;

static int p_init(lua_State *L)
{
    Init *c = lua_touserdata(L, 1);
    lua_pushstring(L, c->file ? c->file : "fig7");
    tui_lua_helper(L, c->t, c->file ? (c->t->file_new ? "new" : "load") : "preset", 1, 1);
    tui_lua_helper(L, c->t, "accept", 1, 2);
    tui_lua_set(L, c->t, "source");
    tui_lua_set(L, c->t, "scenario");
    tui_model_mark_saved(L, c->t);
    refresh_name(L, c->t);
    return 0;
}

int tui_model_init(Tui *t, const char *file, char *err, size_t n)
{
    t->scbuf = malloc(sizeof *t->scbuf);
    if (!t->scbuf) {
        snprintf(err, n, "out of memory");
        return -1;
    }
    if (tui_lua_open(t, err, n) != 0) return -1;
    struct stat st;
    t->file_new = file && stat(file, &st) != 0 && errno == ENOENT; /* vim's habit: a new file */
    Init c = {t, file};
    if (tui_protect(t, p_init, &c, "") != 0) {
        snprintf(err, n, "%s", t->msg);
        return -1;
    }
    if (file) snprintf(t->file, sizeof t->file, "%s", file);
    if (t->file_new) tui_msg(t, 0, "%s: a new file (Ctrl-S writes it)", file);
    return 0;
}

void tui_model_free(Tui *t)
{
    if (t->L) lua_close(t->L);
    t->L = NULL;
    free(t->rows);
    t->rows = NULL;
    free(t->scbuf);
    t->scbuf = NULL;
}

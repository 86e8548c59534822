/* The TUI's model: the current scenario as a Lua scenario object in the
 * TUI's Lua state (every change goes through the binding's validation),
 * its undo stack, the saved state, files, and the Lua console. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <lauxlib.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "lskipjet.h"
#include "script.h"
#include "sj_clock.h"
#include "tui_app.h"
#include "tui_model.lua.h"

static char *cur_src, *saved_src; /* tostring() of the current and the saved scenario */

void tui_msg(Tui *t, int err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(t->msg, sizeof t->msg, fmt, ap);
    va_end(ap);
    /* one line: the first line of a multi-line message */
    t->msg[strcspn(t->msg, "\n")] = 0;
    t->msg_err = err;
}

/* {==== console output ====} */

static void con_push(Tui *t, const char *s, size_t n, int kind)
{
    char *d = malloc(n + 1);
    if (!d) return;
    memcpy(d, s, n);
    d[n] = 0;
    for (char *p = d; *p; p++)
        if (*p == '\t') *p = ' ';
        else if ((unsigned char)*p < 32) *p = '?';
    int idx;
    if (t->ncon < TUI_CON_KEEP) idx = (t->con_first + t->ncon++) % TUI_CON_KEEP;
    else {
        idx = t->con_first;
        free(t->con[idx].text);
        t->con_first = (t->con_first + 1) % TUI_CON_KEEP;
    }
    t->con[idx].text = d;
    t->con[idx].kind = kind;
    t->con_scroll = 0;
}

void tui_console_append(Tui *t, const char *s, size_t n, int kind)
{
    for (size_t i = 0; i < n; i++) {
        size_t pl = strlen(t->partial);
        if (s[i] == '\n' || pl + 1 >= sizeof t->partial) {
            con_push(t, t->partial, pl, kind);
            t->partial[0] = 0;
            if (s[i] == '\n') continue;
            pl = 0;
        }
        if (s[i] == '\r') continue;
        t->partial[pl] = s[i];
        t->partial[pl + 1] = 0;
    }
}

void tui_console_flush(Tui *t, int kind)
{
    if (t->partial[0]) {
        con_push(t, t->partial, strlen(t->partial), kind);
        t->partial[0] = 0;
    }
}

static void con_lines(Tui *t, const char *s, int kind)
{
    tui_console_flush(t, CL_OUT);
    tui_console_append(t, s, strlen(s), kind);
    tui_console_append(t, "\n", 1, kind);
}

static int l_print(lua_State *L)
{
    Tui *t = lua_touserdata(L, lua_upvalueindex(1));
    int n = lua_gettop(L);
    for (int i = 1; i <= n; i++) {
        size_t len;
        const char *s = luaL_tolstring(L, i, &len);
        if (i > 1) tui_console_append(t, "\t", 1, CL_OUT);
        tui_console_append(t, s, len, CL_OUT);
        lua_pop(L, 1);
    }
    tui_console_append(t, "\n", 1, CL_OUT);
    return 0;
}

static int l_write(lua_State *L)
{
    Tui *t = lua_touserdata(L, lua_upvalueindex(1));
    int n = lua_gettop(L);
    for (int i = 1; i <= n; i++) {
        size_t len;
        const char *s = luaL_checklstring(L, i, &len);
        tui_console_append(t, s, len, CL_OUT);
    }
    lua_getglobal(L, "io");
    lua_getfield(L, -1, "stdout");
    return 1;
}

/* {==== model ====} */

static void push_T(Tui *t) { lua_rawgeti(t->L, LUA_REGISTRYINDEX, t->helpers_ref); }
void tui_model_push(Tui *t) { lua_rawgeti(t->L, LUA_REGISTRYINDEX, t->scenario_ref); }

/* Lua source of the scenario at idx (T.source: the same text as
 * tostring(sc)), malloc'd; NULL on failure */
static Tui *src_tui;
static char *src_of(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    lua_rawgeti(L, LUA_REGISTRYINDEX, src_tui->helpers_ref);
    lua_getfield(L, -1, "source");
    lua_remove(L, -2);
    lua_pushvalue(L, idx);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK || !lua_isstring(L, -1)) {
        lua_pop(L, 1);
        return NULL;
    }
    size_t n;
    const char *s = lua_tolstring(L, -1, &n);
    char *d = malloc(n + 1);
    if (d) memcpy(d, s, n + 1);
    lua_pop(L, 1);
    return d;
}

char *tui_model_source(Tui *t)
{
    tui_model_push(t);
    char *s = src_of(t->L, -1);
    lua_pop(t->L, 1);
    return s;
}

static void set_saved_current(Tui *t)
{
    lua_State *L = t->L;
    tui_model_push(t);
    lua_setfield(L, LUA_REGISTRYINDEX, "skipjet.tui.saved");
    free(saved_src);
    saved_src = cur_src ? strdup(cur_src) : NULL;
    t->dirty = 0;
}

static void update_name(Tui *t)
{
    tui_model_push(t);
    lua_getfield(t->L, -1, "name");
    snprintf(t->name, sizeof t->name, "%s", lua_isstring(t->L, -1) ? lua_tostring(t->L, -1) : "scenario");
    lua_pop(t->L, 2);
}

void tui_model_rows(Tui *t)
{
    lua_State *L = t->L;
    int top = lua_gettop(L);
    push_T(t);
    lua_getfield(L, -1, "rows");
    tui_model_push(t);
    lua_getfield(L, LUA_REGISTRYINDEX, "skipjet.tui.saved");
    if (lua_pcall(L, 2, 1, 0) != LUA_OK) {
        tui_msg(t, 1, "editor: %s", lua_tostring(L, -1));
        lua_settop(L, top);
        return;
    }
    int n = (int)luaL_len(L, -1);
    TuiRow *rows = calloc((size_t)(n > 0 ? n : 1), sizeof *rows);
    if (!rows) {
        lua_settop(L, top);
        return;
    }
    for (int i = 0; i < n; i++) {
        TuiRow *r = &rows[i];
        lua_rawgeti(L, -1, i + 1);
        lua_getfield(L, -1, "kind");
        const char *k = lua_tostring(L, -1);
        r->kind = !strcmp(k, "group") ? ROW_GROUP : !strcmp(k, "burn") ? ROW_BURN : !strcmp(k, "add") ? ROW_ADD : ROW_FIELD;
        lua_pop(L, 1);
#define STR(f)                                                        \
    lua_getfield(L, -1, #f);                                          \
    if (lua_isstring(L, -1)) snprintf(r->f, sizeof r->f, "%s", lua_tostring(L, -1)); \
    lua_pop(L, 1)
        STR(path);
        STR(label);
        STR(value);
        STR(on);
        STR(off);
        STR(unit);
        STR(type);
#undef STR
        lua_getfield(L, -1, "burn");
        r->burn = (int)lua_tointeger(L, -1);
        lua_getfield(L, -2, "modified");
        r->modified = lua_toboolean(L, -1);
        lua_getfield(L, -3, "top");
        r->top = lua_toboolean(L, -1);
        lua_pop(L, 4);
    }
    lua_settop(L, top);
    free(t->rows);
    t->rows = rows;
    t->nrows = n;
    if (t->sel >= n) t->sel = n - 1;
    if (t->sel < 0) t->sel = 0;
}

void tui_model_simulate(Tui *t)
{
    lua_State *L = t->L;
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc) return;
    tui_model_push(t);
    if (sjl_toscenario_msg(L, -1, sc) != 0) {
        tui_msg(t, 1, "%s", lua_tostring(L, -1));
        lua_pop(L, 1);
        t->sim_error = 1;
    } else {
        t->sim_error = 0;
        t->req_ms = 1e3 * sj_monotonic_s();
        tui_sim_request(sc, ++t->gen);
    }
    lua_pop(L, 1);
    free(sc);
}

/* the candidate at the top: validated into a scenario object, made current */
int tui_model_accept(Tui *t, int push_undo)
{
    lua_State *L = t->L;
    int top = lua_gettop(L) - 1;
    lua_getglobal(L, "skipjet");
    lua_getfield(L, -1, "scenario");
    lua_remove(L, -2);
    lua_pushvalue(L, -2);
    if (!lua_istable(L, -1)) {
        tui_msg(t, 1, "scenario: expected a scenario (got %s)", luaL_typename(L, -1));
        lua_settop(L, top);
        return -1;
    }
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        tui_msg(t, 1, "%s", lua_tostring(L, -1));
        lua_settop(L, top);
        return -1;
    }
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc) {
        lua_settop(L, top);
        return -1;
    }
    if (sjl_toscenario_msg(L, -1, sc) != 0) {
        tui_msg(t, 1, "%s", lua_tostring(L, -1));
        free(sc);
        lua_settop(L, top);
        return -1;
    }
    free(sc);
    char *src = src_of(L, -1);
    if (src && cur_src && !strcmp(src, cur_src)) { /* nothing changed */
        free(src);
        lua_settop(L, top);
        return 0;
    }
    if (push_undo) {
        lua_rawgeti(L, LUA_REGISTRYINDEX, t->undo_ref);
        tui_model_push(t);
        lua_rawseti(L, -2, (lua_Integer)luaL_len(L, -2) + 1);
        lua_pop(L, 1);
    }
    luaL_unref(L, LUA_REGISTRYINDEX, t->scenario_ref);
    t->scenario_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    free(cur_src);
    cur_src = src;
    t->dirty = !(cur_src && saved_src && !strcmp(cur_src, saved_src));
    lua_settop(L, top);
    update_name(t);
    tui_model_rows(t);
    tui_model_simulate(t);
    return 0;
}

int tui_model_undo(Tui *t)
{
    lua_State *L = t->L;
    lua_rawgeti(L, LUA_REGISTRYINDEX, t->undo_ref);
    lua_Integer n = luaL_len(L, -1);
    if (n == 0) {
        lua_pop(L, 1);
        tui_msg(t, 0, "nothing to undo");
        return -1;
    }
    lua_rawgeti(L, -1, n);
    lua_pushnil(L);
    lua_rawseti(L, -3, n);
    lua_remove(L, -2);
    int rc = tui_model_accept(t, 0);
    if (rc == 0) tui_msg(t, 0, "undone (%lld more)", (long long)(n - 1));
    return rc;
}

int tui_model_op(Tui *t, const char *op, const char *path, const char *text, int burn, int col, int dir)
{
    lua_State *L = t->L;
    int top = lua_gettop(L);
    push_T(t);
    lua_getfield(L, -1, op);
    lua_remove(L, -2);
    tui_model_push(t);
    int n = 1;
    if (!strcmp(op, "edit")) {
        lua_pushstring(L, path);
        lua_pushstring(L, text);
        lua_pushinteger(L, burn);
        lua_pushinteger(L, col);
        n += 4;
    } else if (!strcmp(op, "nudge")) {
        lua_pushstring(L, path);
        lua_pushinteger(L, dir);
        lua_pushinteger(L, burn);
        lua_pushinteger(L, col);
        n += 4;
    } else if (!strcmp(op, "cycle")) {
        lua_pushstring(L, path);
        lua_pushinteger(L, dir);
        n += 2;
    } else if (!strcmp(op, "default")) {
        lua_pushstring(L, path);
        n += 1;
    } else { /* burn_add, burn_del */
        lua_pushinteger(L, burn);
        n += 1;
    }
    if (lua_pcall(L, n, 1, 0) != LUA_OK) {
        tui_msg(t, 1, "%s", lua_tostring(L, -1));
        lua_settop(L, top);
        return -1;
    }
    int rc = tui_model_accept(t, 1);
    lua_settop(L, top);
    return rc;
}

void tui_model_edit_text(Tui *t, const TuiRow *r, int col, char *buf, size_t n)
{
    lua_State *L = t->L;
    push_T(t);
    lua_getfield(L, -1, "edit_text");
    tui_model_push(t);
    lua_pushstring(L, r->path);
    lua_pushinteger(L, r->burn);
    lua_pushinteger(L, col);
    if (lua_pcall(L, 4, 1, 0) == LUA_OK && lua_isstring(L, -1)) snprintf(buf, n, "%s", lua_tostring(L, -1));
    else buf[0] = 0;
    lua_pop(L, 2);
}

/* {==== trajectory for the console ====} */

void tui_model_set_traj(Tui *t)
{
    lua_State *L = t->L;
    if (!t->run) return;
    SjTrajectory c;
    sj_traj_init(&c);
    double row[SJ_NCOLS];
    const SjTrajectory *s = &t->run->tr;
    for (size_t i = 0; i < s->n; i++) {
        for (int k = 0; k < SJ_NCOLS; k++) row[k] = s->col[k][i];
        if (sj_traj_push_row(&c, row) != SJ_OK) break;
    }
    for (size_t i = 0; i < s->nev; i++)
        if (sj_traj_push_event(&c, &s->ev[i]) != SJ_OK) break;
    c.sum = s->sum;
    int have_sc = t->run->gen == t->gen;
    if (have_sc) tui_model_push(t);
    sjl_pushtrajectory(L, &c, &t->run->sc, have_sc ? -1 : 0);
    if (have_sc) lua_remove(L, -2);
    sj_traj_free(&c);
    luaL_unref(L, LUA_REGISTRYINDEX, t->traj_ref);
    t->traj_ref = luaL_ref(L, LUA_REGISTRYINDEX);
}

/* {==== files ====} */

int tui_model_open(Tui *t, const char *path)
{
    lua_State *L = t->L;
    int top = lua_gettop(L);
    lua_getglobal(L, "skipjet");
    lua_getfield(L, -1, "load");
    lua_remove(L, -2);
    lua_pushstring(L, path);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        tui_msg(t, 1, "open: %s", lua_tostring(L, -1));
        lua_settop(L, top);
        return -1;
    }
    if (tui_model_accept(t, 1) != 0) {
        lua_settop(L, top);
        return -1;
    }
    set_saved_current(t);
    snprintf(t->file, sizeof t->file, "%s", path);
    tui_model_rows(t);
    tui_msg(t, 0, "opened %s", path);
    return 0;
}

int tui_model_save(Tui *t, const char *path)
{
    lua_State *L = t->L;
    tui_model_push(t);
    char *src = src_of(L, -1);
    lua_pop(L, 1);
    if (!src) return -1;
    /* temporary file in the same folder, renamed over the target */
    char tmp[1100];
    const char *slash = strrchr(path, '/');
    if (slash) snprintf(tmp, sizeof tmp, "%.*s/.%s.XXXXXX", (int)(slash - path), path, slash + 1);
    else snprintf(tmp, sizeof tmp, ".%s.XXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        tui_msg(t, 1, "save: cannot write '%s': %s", path, strerror(errno));
        free(src);
        return -1;
    }
    fchmod(fd, 0644);
    FILE *f = fdopen(fd, "w");
    int ok = f != NULL;
    if (ok) {
        ok = fprintf(f, "-- skipjet scenario \"%s\" (saved from the TUI; load with sj.load)\n%s", t->name, src) > 0;
        ok = fflush(f) == 0 && ok;
        ok = fsync(fd) == 0 && ok;
        ok = fclose(f) == 0 && ok;
    } else {
        close(fd);
    }
    int e = errno;
    free(src);
    if (!ok || rename(tmp, path) != 0) {
        if (ok) e = errno;
        unlink(tmp);
        tui_msg(t, 1, "save: cannot write '%s': %s", path, strerror(e));
        return -1;
    }
    snprintf(t->file, sizeof t->file, "%s", path);
    set_saved_current(t);
    tui_model_rows(t);
    tui_msg(t, 0, "saved %s", path);
    return 0;
}

int tui_model_csv(Tui *t, const char *path)
{
    lua_State *L = t->L;
    if (t->traj_ref == LUA_NOREF || t->traj_ref == LUA_REFNIL) {
        tui_msg(t, 1, "csv: no trajectory yet");
        return -1;
    }
    lua_rawgeti(L, LUA_REGISTRYINDEX, t->traj_ref);
    lua_getfield(L, -1, "csv");
    lua_insert(L, -2);
    lua_pushstring(L, path);
    if (lua_pcall(L, 2, 0, 0) != LUA_OK) {
        tui_msg(t, 1, "%s", lua_tostring(L, -1));
        lua_pop(L, 1);
        return -1;
    }
    tui_msg(t, 0, "wrote %s (%zu rows)", path, t->run ? t->run->tr.n : (size_t)0);
    return 0;
}

int tui_optimize_available(Tui *t)
{
    lua_getglobal(t->L, "skipjet");
    int ok = lua_istable(t->L, -1);
    if (ok) {
        lua_getfield(t->L, -1, "optimize");
        ok = lua_isfunction(t->L, -1);
        lua_pop(t->L, 1);
    }
    lua_pop(t->L, 1);
    return ok;
}

/* {==== console ====} */

static void set_console_globals(Tui *t)
{
    lua_State *L = t->L;
    /* a copy, so that changing it in place is seen as a change */
    tui_model_push(t);
    lua_getfield(L, -1, "copy");
    lua_insert(L, -2);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        lua_pop(L, 1);
        tui_model_push(t);
    }
    lua_setglobal(L, "scenario");
    if (t->traj_ref != LUA_NOREF) lua_rawgeti(L, LUA_REGISTRYINDEX, t->traj_ref);
    else lua_pushnil(L);
    lua_setglobal(L, "traj");
}

static void sync_console_scenario(Tui *t)
{
    lua_State *L = t->L;
    lua_getglobal(L, "scenario");
    int changed = 1;
    if (luaL_getmetafield(L, -1, "__name") != LUA_TNIL) {
        lua_pop(L, 1);
        char *s = src_of(L, -1);
        changed = !(s && cur_src && !strcmp(s, cur_src));
        free(s);
    } else if (lua_istable(L, -1)) {
        changed = 1;
    }
    if (!changed) {
        lua_pop(L, 1);
        return;
    }
    if (tui_model_accept(t, 1) == 0) {
        con_lines(t, "-- scenario accepted into the editor", CL_INFO);
        tui_msg(t, 0, "scenario from the console accepted");
    } else {
        con_lines(t, t->msg, CL_ERR);
        con_lines(t, "-- scenario not accepted; the editor keeps its own", CL_INFO);
    }
}

static void report(Tui *t, int rc)
{
    lua_State *L = t->L;
    if (rc == LUA_OK) return;
    const char *m = lua_tostring(L, -1);
    con_lines(t, m ? m : "(error without a message)", CL_ERR);
    lua_pop(L, 1);
}

void tui_console_eval(Tui *t, const char *line)
{
    lua_State *L = t->L;
    int top = lua_gettop(L);
    tui_console_flush(t, CL_OUT);
    while (*line == ' ') line++;
    if (!*line) return;
    if (!strcmp(line, ":clear")) {
        for (int i = 0; i < t->ncon; i++) free(t->con[(t->con_first + i) % TUI_CON_KEEP].text);
        t->ncon = t->con_first = 0;
        return;
    }
    set_console_globals(t);
    int rc;
    t->lua_busy = 1;
    if (!strncmp(line, ":run", 4) && (line[4] == ' ' || !line[4])) {
        const char *p = line + 4;
        while (*p == ' ') p++;
        if (!*p) {
            t->lua_busy = 0;
            con_lines(t, ":run needs a file: :run FILE.lua", CL_ERR);
            return;
        }
        char *argv[1] = {(char *)p};
        rc = sj_script_run_file(L, p, 1, argv, 0);
        t->lua_busy = 0;
        report(t, rc);
    } else if (line[0] == ':') {
        t->lua_busy = 0;
        con_lines(t, "console commands: :run FILE, :clear (anything else is Lua)", CL_ERR);
        return;
    } else {
        size_t n = strlen(line);
        char *ret = malloc(n + 8);
        if (!ret) {
            t->lua_busy = 0;
            return;
        }
        snprintf(ret, n + 8, "return %s", line);
        rc = luaL_loadbuffer(L, ret, strlen(ret), "=console");
        free(ret);
        if (rc != LUA_OK) {
            lua_pop(L, 1);
            rc = luaL_loadbuffer(L, line, n, "=console");
        }
        if (rc == LUA_OK) {
            int base = lua_gettop(L);
            rc = sj_script_pcall(L, 0, LUA_MULTRET);
            t->lua_busy = 0;
            if (rc == LUA_OK) {
                int nr = lua_gettop(L) - base + 1;
                if (nr > 0) {
                    luaL_Buffer b;
                    luaL_buffinit(L, &b);
                    for (int i = 0; i < nr; i++) {
                        if (i) luaL_addchar(&b, '\t');
                        luaL_tolstring(L, base + i, NULL);
                        luaL_addvalue(&b);
                    }
                    luaL_pushresult(&b);
                    tui_console_flush(t, CL_OUT);
                    const char *s = lua_tostring(L, -1);
                    tui_console_append(t, s, strlen(s), CL_OUT);
                    tui_console_append(t, "\n", 1, CL_OUT);
                }
            }
        }
        t->lua_busy = 0;
        report(t, rc);
    }
    if (sj_script_interrupted()) sj_script_clear_interrupt();
    lua_sethook(L, NULL, 0, 0);
    fflush(stdout);
    fflush(stderr);
    tui_console_flush(t, CL_OUT);
    lua_settop(L, top);
    sync_console_scenario(t);
    lua_settop(L, top);
}

/* {==== setup ====} */

int tui_model_init(Tui *t, const char *file, char *err, size_t n)
{
    lua_State *L = sj_script_new();
    if (!L) {
        snprintf(err, n, "cannot create a Lua state (out of memory)");
        return -1;
    }
    t->L = L;
    t->traj_ref = LUA_NOREF;
    t->scenario_ref = LUA_NOREF;
    /* print and io.write go to the console */
    lua_pushlightuserdata(L, t);
    lua_pushcclosure(L, l_print, 1);
    lua_setglobal(L, "print");
    lua_getglobal(L, "io");
    lua_pushlightuserdata(L, t);
    lua_pushcclosure(L, l_write, 1);
    lua_setfield(L, -2, "write");
    lua_pop(L, 1);
    lua_newtable(L);
    t->undo_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    if (luaL_loadbuffer(L, tui_model_lua, sizeof tui_model_lua - 1, "=tui_model") != LUA_OK) {
        snprintf(err, n, "%s", lua_tostring(L, -1));
        return -1;
    }
    lua_getglobal(L, "skipjet");
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        snprintf(err, n, "%s", lua_tostring(L, -1));
        return -1;
    }
    t->helpers_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    src_tui = t;
    lua_getglobal(L, "skipjet");
    lua_getfield(L, -1, file ? "load" : "preset");
    lua_remove(L, -2);
    lua_pushstring(L, file ? file : "fig7");
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        snprintf(err, n, "%s", lua_tostring(L, -1));
        return -1;
    }
    cur_src = src_of(L, -1);
    t->scenario_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    set_saved_current(t);
    if (file) snprintf(t->file, sizeof t->file, "%s", file);
    update_name(t);
    tui_model_rows(t);
    return 0;
}

void tui_model_free(Tui *t)
{
    if (t->L) lua_close(t->L);
    t->L = NULL;
    free(t->rows);
    t->rows = NULL;
    for (int i = 0; i < t->ncon; i++) free(t->con[(t->con_first + i) % TUI_CON_KEEP].text);
    t->ncon = 0;
    free(cur_src);
    free(saved_src);
    cur_src = saved_src = NULL;
}

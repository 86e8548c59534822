/* The TUI's protected Lua entry point and its Lua state (see tui_lua.h). */
#include "tui_lua.h"

#include <lauxlib.h>
#include <stdio.h>
#include <string.h>

#include "lskipjet.h"
#include "script.h"
#include "tui_chunks.h"
#include "tui_console.h"

int tui_protect(Tui *t, lua_CFunction fn, void *ud, const char *what)
{
    lua_State *L = t->L;
    int top = lua_gettop(L);
    if (!lua_checkstack(L, 8)) {
        tui_msg(t, 1, "%s%sout of memory", what ? what : "", what ? ": " : "");
        return -1;
    }
    lua_pushcfunction(L, fn);
    lua_pushlightuserdata(L, ud);
    int rc = lua_pcall(L, 1, 0, 0);
    if (rc != LUA_OK && what) {
        const char *m = lua_tostring(L, -1);
        tui_msg(t, 1, "%s%s%s", what, what[0] ? ": " : "", m ? m : "(error object is not a string)");
    }
    lua_settop(L, top);
    return rc == LUA_OK ? 0 : -1;
}

void tui_lua_get(lua_State *L, Tui *t, const char *key)
{
    lua_rawgeti(L, LUA_REGISTRYINDEX, t->model_ref);
    lua_getfield(L, -1, key);
    lua_remove(L, -2);
}

void tui_lua_set(lua_State *L, Tui *t, const char *key)
{
    lua_rawgeti(L, LUA_REGISTRYINDEX, t->model_ref);
    lua_insert(L, -2);
    lua_setfield(L, -2, key);
    lua_pop(L, 1);
}

void tui_lua_helper(lua_State *L, Tui *t, const char *name, int nargs, int nres)
{
    tui_lua_get(L, t, "T");
    lua_getfield(L, -1, name);
    lua_remove(L, -2);
    lua_insert(L, -nargs - 1);
    lua_call(L, nargs, nres);
}

/* {==== print and io.write into the console ====} */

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

/* io.write returns the file it wrote to: io.stdout, kept as an upvalue */
static int l_write(lua_State *L)
{
    Tui *t = lua_touserdata(L, lua_upvalueindex(1));
    int n = lua_gettop(L);
    for (int i = 1; i <= n; i++) {
        size_t len;
        const char *s = luaL_checklstring(L, i, &len);
        tui_console_append(t, s, len, CL_OUT);
    }
    lua_pushvalue(L, lua_upvalueindex(2));
    return 1;
}

/* {==== the state ====} */

/* the console's print, io.write and stdin, and the model table with its
 * helpers: a fresh state made the editor's */
static int p_setup(lua_State *L)
{
    Tui *t = lua_touserdata(L, 1);
    lua_pushlightuserdata(L, t);
    lua_pushcclosure(L, l_print, 1);
    lua_setglobal(L, "print");
    lua_getglobal(L, "io");
    lua_pushlightuserdata(L, t);
    lua_getfield(L, -2, "stdout");
    lua_pushcclosure(L, l_write, 2);
    lua_setfield(L, -2, "write");
    /* the terminal is the TUI's: reading it would block the screen, so the
     * console's standard input is /dev/null (io.read() gives nil) */
    lua_getfield(L, -1, "open");
    lua_pushliteral(L, "/dev/null");
    lua_call(L, 1, 1);
    if (!lua_isnil(L, -1)) {
        lua_pushvalue(L, -1);
        lua_setfield(L, -3, "stdin");
        lua_getfield(L, -2, "input");
        lua_insert(L, -2);
        lua_call(L, 1, 0);
    } else {
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    /* the model table: the helpers, the scenario and its history */
    lua_newtable(L);
    lua_newtable(L);
    lua_setfield(L, -2, "undo");
    lua_newtable(L);
    lua_setfield(L, -2, "redo");
    if (luaL_loadbufferx(L, tui_model_lua, tui_model_lua_len, "=tui_model.lua", "t") != LUA_OK) lua_error(L);
    luaL_requiref(L, "skipjet", luaopen_skipjet, 0);
    lua_call(L, 1, 1);
    lua_setfield(L, -2, "T");
    if (luaL_loadbufferx(L, tui_options_lua, tui_options_lua_len, "=tui_options.lua", "t") != LUA_OK) lua_error(L);
    lua_call(L, 0, 1);
    lua_setfield(L, -2, "options");
    /* the console's names for the module, as in mission scripts */
    luaL_requiref(L, "skipjet", luaopen_skipjet, 0);
    lua_setglobal(L, "sj");
    t->model_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    return 0;
}

int tui_lua_open(Tui *t, char *err, size_t n)
{
    t->model_ref = LUA_NOREF;
    t->L = sj_script_new();
    if (!t->L) {
        snprintf(err, n, "cannot create a Lua state (out of memory)");
        return -1;
    }
    lua_State *L = t->L;
    lua_pushcfunction(L, p_setup);
    lua_pushlightuserdata(L, t);
    if (lua_pcall(L, 1, 0, 0) != LUA_OK) {
        snprintf(err, n, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot load the editor's helpers");
        lua_pop(L, 1);
        return -1;
    }
    return 0;
}

/* The TUI's own Lua work, through one protected entry point (lua.c's
 * pmain pattern): every call from the TUI's C code into its Lua state runs
 * inside tui_protect, where the work function may raise (bad input, out of
 * memory) without taking the program down. The work never reads globals,
 * which belong to the console's user: the helpers (tui_model.lua) keep the
 * functions they need from the moment they were loaded, and the TUI's own
 * values live in one registry table (Tui.model_ref). */
#ifndef SJ_TUI_LUA_H
#define SJ_TUI_LUA_H

#include <lua.h>

#include "tui_app.h"

/* Runs fn(L) under lua_pcall with ud as its one argument (a light
 * userdata). Returns 0, or -1 with the error in the status line, prefixed
 * by "what: " when what is not NULL. The stack is left as it was. */
int tui_protect(Tui *t, lua_CFunction fn, void *ud, const char *what);

/* The pieces of the model table, inside protected work (they may raise). */
void tui_lua_get(lua_State *L, Tui *t, const char *key); /* pushes model[key] */
void tui_lua_set(lua_State *L, Tui *t, const char *key); /* model[key] = pop() */
/* Calls helper T[name] with the nargs values at the top; leaves nres results. */
void tui_lua_helper(lua_State *L, Tui *t, const char *name, int nargs, int nres);

/* A new Lua state for the TUI: the skipjet API, print and io.write into
 * the console, the helpers loaded, the console's `sj` and `skipjet`. 0 or -1
 * with the message in err. */
int tui_lua_open(Tui *t, char *err, size_t n);

#endif

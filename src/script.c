#define _POSIX_C_SOURCE 200809L
#include "script.h"

#include <lauxlib.h>
#include <lualib.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>

#include "lskipjet.h"

static atomic_int cancel_flag;
static int sigint_armed;
static lua_State *volatile active_L;

static void stop_hook(lua_State *L, lua_Debug *ar)
{
    (void)ar;
    lua_sethook(L, NULL, 0, 0);
    luaL_error(L, "interrupted!");
}

void sj_script_interrupt(void)
{
    cancel_flag = 1;
    /* lua.c's trick: setting a hook is the only async-signal-safe way in */
    if (active_L) lua_sethook(active_L, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

void sj_script_clear_interrupt(void)
{
    cancel_flag = 0;
}

int sj_script_interrupted(void)
{
    return cancel_flag;
}

static void on_sigint(int sig)
{
    signal(sig, SIG_DFL); /* a second Ctrl-C ends the program */
    sj_script_interrupt();
}

/* sj.optimize stopped on Ctrl-C and keeps its result: take the interrupt
 * back so the script goes on, and let a later Ctrl-C work again */
static void consume(lua_State *L)
{
    (void)L;
    cancel_flag = 0;
    if (active_L) lua_sethook(active_L, NULL, 0, 0);
    if (sigint_armed) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_sigint;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, NULL);
    }
}

void sj_script_catch_sigint(lua_State *L)
{
    active_L = L;
    sigint_armed = 1;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
}

static int msghandler(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (msg == NULL) {
        if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
        msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    }
    luaL_traceback(L, L, msg, 1);
    return 1;
}

int sj_script_pcall(lua_State *L, int nargs, int nres)
{
    int base = lua_gettop(L) - nargs;
    lua_pushcfunction(L, msghandler);
    lua_insert(L, base);
    lua_State *prev = active_L;
    active_L = L;
    int rc = lua_pcall(L, nargs, nres, base);
    active_L = prev;
    lua_remove(L, base);
    return rc;
}

lua_State *sj_script_new(void)
{
    lua_State *L = luaL_newstate();
    if (!L) return NULL;
    luaL_openlibs(L);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
    lua_pushcfunction(L, luaopen_skipjet);
    lua_setfield(L, -2, "skipjet");
    lua_pop(L, 1);
    sjl_set_cancel(L, &cancel_flag);
    sjl_set_consume(L, consume);
    /* preloaded and also global, so a script may start with or without require */
    luaL_requiref(L, "skipjet", luaopen_skipjet, 0);
    lua_setglobal(L, "skipjet");
    return L;
}

/* Puts the script's folder first on package.path, so that a script
 * requires the modules beside it with no preamble. */
static void add_script_dir(lua_State *L, const char *path)
{
    const char *slash = strrchr(path, '/');
    /* "a/b/x.lua" -> "a/b/", "/x.lua" -> "/", "x.lua" -> "./" */
    int dl = slash ? (int)(slash - path) + 1 : 0;
    lua_getglobal(L, "package");
    if (!lua_istable(L, -1)) {
        lua_pop(L, 1);
        return;
    }
    lua_getfield(L, -1, "path");
    const char *old = lua_tostring(L, -1);
    char dir[4096];
    if (dl) snprintf(dir, sizeof dir, "%.*s", dl, path);
    else snprintf(dir, sizeof dir, "./");
    lua_pushfstring(L, "%s?.lua;%s?/init.lua;%s", dir, dir, old ? old : "");
    lua_setfield(L, -3, "path");
    lua_pop(L, 2);
}

int sj_script_run_file(lua_State *L, const char *path, int argc, char **argv, int script_index)
{
    lua_createtable(L, argc - script_index - 1, script_index + 1);
    for (int i = 0; i < argc; i++) {
        lua_pushstring(L, argv[i]);
        lua_rawseti(L, -2, i - script_index);
    }
    lua_setglobal(L, "arg");
    if (strcmp(path, "-") != 0) add_script_dir(L, path);
    int rc = luaL_loadfile(L, strcmp(path, "-") ? path : NULL);
    if (rc != LUA_OK) return rc;
    int n = argc - script_index - 1;
    luaL_checkstack(L, n + 3, "too many arguments to script");
    for (int i = script_index + 1; i < argc; i++) lua_pushstring(L, argv[i]);
    return sj_script_pcall(L, n, 0);
}

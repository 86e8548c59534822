/* The sanitizer build links a Lua built with LUA_USE_APICHECK: a misuse of
 * the Lua stack must abort there, or the suite would not catch the
 * binding's stack bugs. scripts/test sets SKIPJET_LUA_APICHECK=1 for that
 * build; elsewhere the check is skipped. */
#include <lauxlib.h>
#include <lua.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tap.h"

/* pushes one value more than the stack has room for (no lua_checkstack) */
static void overflow_stack(void)
{
    lua_State *L = luaL_newstate();
    for (int i = 0; i < LUA_MINSTACK + 1; i++) lua_pushinteger(L, i);
    lua_close(L);
}

/* pops from an empty stack */
static void pop_empty(void)
{
    lua_State *L = luaL_newstate();
    lua_pop(L, 1);
    lua_close(L);
}

static int aborts(void (*fn)(void))
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        /* the assertion's message is expected: keep it out of the TAP */
        if (!freopen("/dev/null", "w", stderr)) _exit(2);
        fn();
        _exit(0);
    }
    int st = 0;
    if (pid < 0 || waitpid(pid, &st, 0) != pid) return 0;
    return WIFSIGNALED(st) && WTERMSIG(st) == SIGABRT;
}

int main(void)
{
    const char *on = getenv("SKIPJET_LUA_APICHECK");
    if (!on || strcmp(on, "1") != 0) {
        printf("ok 1 # SKIP not the API-checked build\n1..1\n");
        return 0;
    }
    tap_ok(aborts(overflow_stack), "pushing past LUA_MINSTACK without lua_checkstack aborts");
    tap_ok(aborts(pop_empty), "lua_pop on an empty stack aborts");
    return tap_done();
}

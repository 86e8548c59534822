/* sjl_load_isolated: a scenario file loaded in a lua_State of its own, from
 * another thread, as a TUI does to stay responsive; the host's cancel flag
 * stops it, and its result becomes an equal scenario in the host's state. */
#define _GNU_SOURCE
#include <lauxlib.h>
#include <lualib.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "lsandbox.h"
#include "lskipjet.h"
#include "tap.h"

static char dir[] = "/tmp/skipjet-isolated-XXXXXX";

static const char *write_file(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) return NULL;
    fputs(text, f);
    fclose(f);
    return path;
}

typedef struct Job {
    const char *path;
    SjlBudgets b;
    atomic_int cancel;
    int rc;
    char *src;
    SjErr err;
} Job;

static void *run(void *arg)
{
    Job *j = arg;
    j->rc = sjl_load_isolated(j->path, &j->b, &j->cancel, &j->src, &j->err);
    return NULL;
}

int main(void)
{
    if (!mkdtemp(dir)) return 1;
    /* a good file, loaded from a thread */
    Job ok = {.path = strdup(write_file("mine.lua", "return { mode = 'glide', vehicle = { K = 2.5, fuel = 0 } }"))};
    pthread_t th;
    pthread_create(&th, NULL, run, &ok);
    pthread_join(th, NULL);
    tap_ok(ok.rc == SJ_OK && ok.src && strstr(ok.src, "K = 2.5"), "a scenario file loads in a thread: %s",
           ok.rc ? ok.err.msg : "ok");
    lua_State *L = luaL_newstate();
    luaL_openlibs(L);
    luaL_requiref(L, "skipjet", luaopen_skipjet, 1);
    lua_pop(L, 1);
    if (ok.src) {
        lua_getglobal(L, "skipjet");
        lua_getfield(L, -1, "load");
        lua_pushstring(L, ok.path);
        lua_call(L, 1, 1); /* the same file loaded in the host's state */
        sjl_load_source(L, ok.src, strlen(ok.src), "mine", NULL);
        /* equal scenarios have equal sources */
        const char *a = luaL_tolstring(L, -2, NULL);
        const char *b = luaL_tolstring(L, -2, NULL);
        tap_ok(strcmp(a, b) == 0 && strcmp(a, ok.src) == 0,
               "its source becomes the same scenario in the host's state");
        lua_settop(L, 0);
    }
    free(ok.src);

    /* an endless file under a huge budget: the cancel flag stops it */
    Job spin = {.path = strdup(write_file("spin.lua", "while true do pcall(function() while true do end end) end")),
                .b = {.instructions = 1LL << 60, .seconds = 1e6}};
    pthread_create(&th, NULL, run, &spin);
    struct timespec ms50 = {0, 50000000};
    nanosleep(&ms50, NULL);
    atomic_store(&spin.cancel, 1);
    pthread_join(th, NULL);
    tap_ok(spin.rc == SJ_EINTR && !spin.src && strstr(spin.err.msg, "interrupted"),
           "the cancel flag stops a file that catches every error: %s", spin.err.msg);

    /* the budgets hold in the fresh state too */
    Job big = {.path = strdup(write_file("big.lua", "local s = 'x' for i = 1, 40 do s = s .. s end return {}")),
               .b = {.seconds = 1e6}};
    run(&big);
    tap_ok(big.rc != SJ_OK && strstr(big.err.msg, "exceeded its memory budget of 64 MiB"), "memory budget: %s",
           big.err.msg);
    Job bad = {.path = strdup(write_file("bad.lua", "return { vehicle = { mass = 0 } }"))};
    run(&bad);
    tap_ok(bad.rc == SJ_EINVAL && strstr(bad.err.msg, "vehicle.mass"), "a bad field is named: %s", bad.err.msg);
    Job none = {.path = "/nonexistent/x.lua"};
    run(&none);
    tap_ok(none.rc != SJ_OK && strstr(none.err.msg, "cannot open"), "a missing file: %s", none.err.msg);

    lua_close(L);
    free((void *)ok.path);
    free((void *)spin.path);
    free((void *)big.path);
    free((void *)bad.path);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) tap_diag("could not remove %s", dir);
    return tap_done();
}

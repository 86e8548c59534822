/* Hosting Lua in the skipjet program (after lua.c): a state with the
 * standard libraries and `skipjet` preloaded, one protected-call entry
 * point whose message handler appends a traceback, and an interrupt that
 * is safe to raise from a signal handler. */
#ifndef SJ_SCRIPT_H
#define SJ_SCRIPT_H

#include <lua.h>

/* A new state: standard libraries, package.preload.skipjet, the global
 * `skipjet` table, and the interrupt flag wired to long core runs. */
lua_State *sj_script_new(void);

/* lua_pcall with a traceback-adding message handler. */
int sj_script_pcall(lua_State *L, int nargs, int nres);

/* Runs a mission script: arg table as the lua interpreter builds it
 * (arg[0] = script, arg[1..] = args), the args also passed as `...`.
 * Returns LUA_OK or an error code with the message (and traceback) on the
 * stack. */
int sj_script_run_file(lua_State *L, const char *path, int argc, char **argv, int script_index);

/* Async-signal-safe: stops the running Lua code ("interrupted!") and any
 * core run that polls the flag. */
void sj_script_interrupt(void);
/* Clears the flag after the interruption was handled. */
void sj_script_clear_interrupt(void);
int sj_script_interrupted(void);

/* Installs SIGINT -> sj_script_interrupt (a second Ctrl-C kills, as lua.c). */
void sj_script_catch_sigint(lua_State *L);

#endif

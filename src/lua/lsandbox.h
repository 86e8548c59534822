/* Untrusted Lua chunks (scenario files) run as data: a sandbox environment
 * with a short list of pure functions, and three budgets that the chunk
 * cannot catch or escape - instructions, memory and wall-clock time.
 * share/doc/lua-api.md ("Scenario files") lists what a file may use. */
#ifndef SJ_LSANDBOX_H
#define SJ_LSANDBOX_H

#include <lua.h>
#include <stdatomic.h>

#include "sj_error.h"

#define SJL_SANDBOX_INSTRUCTIONS 10000000LL /* VM instructions */
#define SJL_SANDBOX_MEMORY (64LL << 20)     /* bytes allocated beyond what the state held */
#define SJL_SANDBOX_SECONDS 2.0             /* wall-clock time, s */
#define SJL_SANDBOX_SOURCE_MAX (4 << 20)    /* bytes of source a scenario file may have */

typedef struct SjlBudgets {
    long long instructions; /* <= 0: the default above */
    long long memory;       /* <= 0: the default above */
    double seconds;         /* <= 0: the default above */
} SjlBudgets;

/* Runs the function on top of the stack (a chunk loaded with mode "t")
 * with the sandbox as its _ENV under the budgets b (NULL: defaults),
 * leaving one result in its place. Returns LUA_OK, or an error status with
 * the message on the stack; a spent budget's message names it ("exceeded
 * its budget of 2 s of wall-clock time"). Also stops, with "interrupted!",
 * when the state's cancel flag (sjl_set_cancel) is set. Never raises. */
int sjl_run_sandboxed(lua_State *L, const SjlBudgets *b);

/* Reads the scenario file at path (a regular file of at most
 * SJL_SANDBOX_SOURCE_MAX bytes), runs it in the sandbox, validates it, and
 * pushes the scenario object (named after the file's stem when it sets no
 * name). Errors are raised and start with `label` or the path. */
int sjl_load_scenario_file(lua_State *L, const char *path, const char *label, const SjlBudgets *b);

/* Where the tables a scenario names as files are found (ltable_file.c):
 * while a scenario file is validated, from its folder (the folder of
 * `file`; NULL: the current directory) and, sandboxed, only there and
 * below; for a sweep's plan, from the plan's folder, sandboxed, for the
 * whole run. save pushes the state's setting (two values) and restore
 * (given the index of the first) puts it back. */
void sjl_table_dir_save(lua_State *L);
void sjl_table_dir_restore(lua_State *L, int saved);
void sjl_table_dir_set(lua_State *L, const char *file, int sandboxed);

/* For hosts that load untrusted files away from their interactive thread:
 * loads the scenario file at path in a fresh lua_State of its own, under
 * the budgets b (NULL: defaults), and returns its canonical source
 * (tostring of the scenario, malloc'd, in *src) or -1 with err set. Safe to
 * call from any thread; cancel (may be NULL), when set to non-zero by
 * another thread or a signal handler, stops it within a few milliseconds.
 * The caller turns the source into a scenario object of its own state with
 * sjl_load_source, which takes microseconds. */
int sjl_load_isolated(const char *path, const SjlBudgets *b, atomic_int *cancel, char **src,
                      SjErr *err);

/* Runs Lua source that returns a scenario table (a file's text, or what
 * sjl_load_isolated returned) in the sandbox and pushes the validated
 * scenario object; label names it in messages. Raises on errors. */
int sjl_load_source(lua_State *L, const char *src, size_t len, const char *label,
                    const SjlBudgets *b);

/* Runs the Lua file at path in the scenario files' sandbox (the same
 * functions and budgets), the fields of the table
 * at extra (0: none) added to its environment. Returns LUA_OK with the
 * file's first result pushed, or an error code with the message (naming
 * the file) pushed. For `skipjet sweep` plans. */
int sjl_dofile_sandboxed(lua_State *L, const char *path, int extra);

#endif

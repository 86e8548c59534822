/* The Lua binding of skipjet: `require "skipjet"` (luaopen_skipjet). One
 * set of sources builds both into the program and as the C module
 * skipjet.so for a stock lua5.4.
 *
 * Registration convention for the binding's parts: each part is a file
 * src/lua/l<part>.c defining `void sjl_open_<part>(lua_State *L)`, which
 * adds its functions to the module table at the top of the stack (use
 * luaL_setfuncs(L, funcs, 0)), listed in src/lua/meson.build and called
 * by luaopen_skipjet.
 *
 * Helpers for the parts (and the TUI) are below: scenarios and
 * trajectories cross the boundary only through them. Angles are degrees on
 * the Lua side, radians in the core. */
#ifndef SJ_LSKIPJET_H
#define SJ_LSKIPJET_H

#include <lauxlib.h>
#include <lua.h>
#include <stdatomic.h>

#include "flight.h"
#include "plan.h"
#include "scenario.h"
#include "trajectory.h"

#define SJL_SCENARIO "skipjet.Scenario"
#define SJL_TRAJECTORY "skipjet.Trajectory"
#define SJL_COLUMN "skipjet.Column"

int luaopen_skipjet(lua_State *L);

/* Converts the scenario (a scenario object or a plain table) at idx into
 * *out, validating every field; raises a Lua error naming the field (like
 * luaL_check*; sjl_toscenario_msg below, like lua_to*, never raises). */
void sjl_checkscenario(lua_State *L, int idx, SjScenario *out);

/* Same, but returns 0 and pushes nothing on success, or pushes the error
 * message and returns -1 (never raises for bad input). */
int sjl_toscenario_msg(lua_State *L, int idx, SjScenario *out);

/* Validates the table at idx and pushes the normalised scenario object
 * (every field present, the given values kept exactly). Raises on errors. */
void sjl_pushscenario_from(lua_State *L, int idx);

/* Pushes a schedule as a list of {on, off} pairs (s). */
void sjl_pushschedule(lua_State *L, const SjSchedule *s);

/* Pushes a scenario object for a C scenario (angles converted to degrees). */
void sjl_pushscenario(lua_State *L, const SjScenario *sc);

/* Pushes a new trajectory object that owns *tr (moved: *tr is left
 * initialised and empty) and a copy of sc; the scenario object at
 * scenario_idx (0: none) is kept as tr.scenario. */
void sjl_pushtrajectory(lua_State *L, SjTrajectory *tr, const SjScenario *sc, int scenario_idx);

/* The trajectory object at idx (raises if it is not one). */
SjTrajectory *sjl_checktrajectory(lua_State *L, int idx);
SjTrajectory *sjl_totrajectory(lua_State *L, int idx); /* NULL if not one */
/* The trajectory at idx with its rows made; a Lua error when they cannot be. */
SjTrajectory *sjl_rows(lua_State *L, int idx);

/* Pushes the summary of tr as a Lua table (SI units, angles in degrees). */
void sjl_pushsummary(lua_State *L, const SjTrajectory *tr);

/* Reads the batch plan table at idx (what a PLAN.lua returns, sj.batch's
 * argument: share/doc/lua-api.md) and pushes the plan object made of it;
 * returns the core's plan, for the batch engine (batch.h), valid while
 * that object lives (keep it on the stack). Raises "plan: ..." naming the
 * bad key or value. A plan whose run is a Lua function flies only through
 * sj.batch: the returned plan's points cannot call it. */
const SjPlan *sjl_pushplan_from(lua_State *L, int idx);

/* The cancel flag the binding hands to long runs (set by the host's SIGINT
 * handler or the TUI's Esc); NULL when the host has none. */
void sjl_set_cancel(lua_State *L, atomic_int *flag);
atomic_int *sjl_get_cancel(lua_State *L);

/* A run that stops on Ctrl-C and returns its best so far (sj.optimize)
 * consumes the interrupt: the host's function clears the flag and any
 * pending interrupt of the Lua code, and re-arms the handler, so the script
 * goes on with the result. sjl_consume_interrupt returns 1 when the host
 * took the interrupt back (0: no such host; the interrupt stands). */
typedef void (*SjlConsumeFn)(lua_State *L);
void sjl_set_consume(lua_State *L, SjlConsumeFn fn);
int sjl_consume_interrupt(lua_State *L);

/* Shipped files (lpaths.c): the path of `rel` under $SKIPJET_DATA, else
 * the source tree's share/skipjet when running from a build tree, else the
 * installed data folder; sjl_find_lua the same for the Lua modules
 * ($SKIPJET_LUA, lua/, the installed folder). 0 when found (path in buf). */
int sjl_find_data(const char *rel, char *buf, size_t n);
int sjl_find_lua(const char *rel, char *buf, size_t n);

/* Parts of the module. */
void sjl_open_scenario(lua_State *L);
void sjl_open_trajectory(lua_State *L);
void sjl_open_files(lua_State *L);
void sjl_open_plot(lua_State *L);
void sjl_open_optimize(lua_State *L);
void sjl_open_batch(lua_State *L);

/* Shortest "%.Ng" that reads back to the same double. */
void sjl_fmt_number(char *buf, size_t n, double v);

#endif

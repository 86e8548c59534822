/* Internal to the scenario part of the binding: lscenario.c (the object,
 * sc:with, sj.fields), lscenario_read.c (table -> SjScenario),
 * lscenario_push.c (SjScenario and validated tables -> scenario objects),
 * lscenario_source.c (tostring(sc) as Lua source). Every field comes from
 * the core's schema (sj_fields, scenario.h). All table reads are raw:
 * metatables (__index, __len, __pairs) of a user's table are never run and
 * never let a value past the validation. */
#ifndef SJ_LSCENARIO_H
#define SJ_LSCENARIO_H

#include "lskipjet.h"
#include "table_grid.h"

/* Deepest nesting a scenario value may have (a schedule is 2, an Isp table
 * 3); deeper tables are refused wherever a scenario is read or written. */
#define SJL_MAX_DEPTH 8

/* Pushes a short, printable description of the value at idx (strings
 * quoted, cut at 40 bytes, control characters shown as '?') and returns it. */
const char *sjl_describe(lua_State *L, int idx);

/* Pushes "path: expected WANT (got DESCRIPTION)" and returns -1. */
int sjl_type_error(lua_State *L, const char *path, const char *want, int idx);

/* Writes s (len bytes) into buf for a message: at most 40 bytes, control
 * characters as '?'. */
const char *sjl_printable(const char *s, size_t len, char *buf, size_t n);

/* Is key (len bytes) a group of the schema ("vehicle", "boost", ...)? */
int sjl_is_group(const char *key, size_t len);

/* The switch row of a group (boost.kind for "boost"), or NULL. */
const SjField *sjl_group_switch(const char *group, size_t len);

/* Pushes the value of field f of sc as the Lua side shows it (degrees,
 * names); nil for an Isp table that is not given. */
void sjl_push_field(lua_State *L, const SjField *f, const SjScenario *sc);

/* Pushes a copy of the value at idx, tables copied deeply (raw). Only for
 * values the validation has accepted: raises beyond SJL_MAX_DEPTH. */
void sjl_deep_copy(lua_State *L, int idx);

/* Is f a table that may be given as a file name (its value then the
 * table read, not the name)? */
int sjl_is_table_field(const SjField *f);

/* {==== table files (ltable_file.c) ====} */

/* Reads the CSV file named by the string at idx for field (a table of
 * M or of M and H) into g: found as the state's table folder says (see
 * sjl_table_dir_set). Returns 0, or -1 with the message pushed (naming the
 * field and the file). */
int sjl_table_file(lua_State *L, const char *field, int idx, SjGrid *g);

/* tostring(sc) */
int sjl_scenario_source(lua_State *L);

#endif

/* The scenario object on the Lua side: sj.scenario(t), sc:with{...},
 * sc:copy(), tostring(sc) and sj.fields() (the schema, for the TUI and the
 * documentation). The fields themselves are the core's schema rows. */
#include <math.h>
#include <string.h>

#include "lscenario.h"

/* {==== with ====} */

/* t[key] = a fresh shallow copy of t[key] when that is a table (so a patch
 * never writes into the scenario it was given), and pushes it; else
 * pushes a new empty table stored there */
static void own_group(lua_State *L, int t, const char *key, size_t len)
{
    lua_pushlstring(L, key, len);
    if (lua_rawget(L, t) == LUA_TTABLE) {
        int src = lua_gettop(L);
        lua_createtable(L, 0, 8);
        lua_pushnil(L);
        while (lua_next(L, src)) {
            lua_pushvalue(L, -2);
            lua_insert(L, -2);
            lua_rawset(L, -4);
        }
        lua_remove(L, src);
    } else {
        lua_pop(L, 1);
        lua_newtable(L);
    }
    lua_pushlstring(L, key, len);
    lua_pushvalue(L, -2);
    lua_rawset(L, t);
}

/* the patch entry key (at -2) = value (at -1) into the merged table C */
static void merge_entry(lua_State *L, int C)
{
    size_t len;
    if (lua_type(L, -2) != LUA_TSTRING) luaL_error(L, "with: field names must be strings");
    const char *key = lua_tolstring(L, -2, &len);
    const char *dot = memchr(key, '.', len);
    if (dot) { /* "group.key": one field */
        own_group(L, C, key, (size_t)(dot - key));
        lua_pushlstring(L, dot + 1, len - (size_t)(dot - key) - 1);
        lua_pushvalue(L, -3);
        lua_rawset(L, -3);
        lua_pop(L, 1);
    } else if (lua_istable(L, -1) && sjl_is_group(key, len)) { /* a group: merged key by key */
        own_group(L, C, key, len);
        lua_pushnil(L);
        while (lua_next(L, -3)) {
            lua_pushvalue(L, -2);
            lua_insert(L, -2);
            lua_rawset(L, -4);
        }
        lua_pop(L, 1);
    } else { /* a top-level field, the schedule (replaced whole), boost = false */
        const SjField *sw = sjl_group_switch(key, len);
        lua_pushvalue(L, -2);
        if (sw && lua_isboolean(L, -2) && !lua_toboolean(L, -2)) lua_pushnil(L);
        else lua_pushvalue(L, -2);
        lua_rawset(L, C);
    }
}

/* sc:with{...}: a modified copy; groups merge key by key, "group.key"
 * paths set one field, schedule is replaced, boost = false removes it.
 * The merge is shallow and reads raw; sjl_pushscenario_from then
 * validates it and copies what it keeps. */
static int sc_with(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, 2, LUA_TTABLE);
    lua_settop(L, 2);
    luaL_checkstack(L, 12, "with");
    lua_newtable(L);
    int C = 3;
    lua_pushnil(L);
    while (lua_next(L, 1)) {
        lua_pushvalue(L, -2);
        lua_insert(L, -2);
        lua_rawset(L, C);
    }
    lua_pushnil(L);
    while (lua_next(L, 2)) {
        merge_entry(L, C);
        lua_settop(L, C + 1); /* the key */
    }
    sjl_pushscenario_from(L, C);
    return 1;
}

static int sc_copy(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    sjl_pushscenario_from(L, 1);
    return 1;
}

static int l_scenario(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    sjl_pushscenario_from(L, 1);
    return 1;
}

/* {==== sj.fields() ====} */

static void set_string(lua_State *L, const char *k, const char *v)
{
    lua_pushstring(L, v);
    lua_setfield(L, -2, k);
}

static void set_bound(lua_State *L, const SjField *f, const char *k, double v)
{
    if (f->type == SJ_FT_INTEGER) lua_pushinteger(L, (lua_Integer)v);
    else lua_pushnumber(L, v);
    lua_setfield(L, -2, k);
}

/* the enum names a user may give (a switch's first name is spelt by
 * leaving the group out) */
static void push_names(lua_State *L, const SjField *f)
{
    int first = f->flags & SJ_FF_SWITCH ? 1 : 0, n = sj_field_nnames(f);
    lua_createtable(L, n - first, 0);
    for (int k = first; k < n; k++) {
        lua_pushstring(L, f->names[k]);
        lua_rawseti(L, -2, k - first + 1);
    }
}

/* the default a user sees: in user units, a name for an enum (a switch's:
 * the kind the group has when it is given) */
static void push_default(lua_State *L, const SjField *f)
{
    switch (f->type) {
    case SJ_FT_NUMBER:
    case SJ_FT_BANK: lua_pushnumber(L, f->def); break;
    case SJ_FT_INTEGER: lua_pushinteger(L, (lua_Integer)f->def); break;
    case SJ_FT_BOOLEAN: lua_pushboolean(L, f->def != 0); break;
    case SJ_FT_STRING:
    case SJ_FT_ISP: lua_pushstring(L, f->sdef); break;
    case SJ_FT_ENUM: lua_pushstring(L, f->flags & SJ_FF_SWITCH ? f->names[1] : f->sdef); break;
    default: lua_pushnil(L);
    }
}

static void push_field_info(lua_State *L, const SjField *f)
{
    static const char *const type_names[SJ_FT_COUNT] = {"number", "integer", "boolean", "string",
                                                        "enum",   "isp",     "isp_table", "schedule", "bank",
                                                        "aero_table"};
    size_t g = sj_field_group_len(f);
    lua_createtable(L, 0, 12);
    set_string(L, "path", f->path);
    lua_pushlstring(L, f->path, g);
    lua_setfield(L, -2, "group");
    set_string(L, "key", sj_field_key(f));
    set_string(L, "type", type_names[f->type]);
    set_string(L, "unit", f->unit);
    set_string(L, "doc", f->doc);
    push_default(L, f);
    lua_setfield(L, -2, "default");
    if (f->names) {
        push_names(L, f);
        lua_setfield(L, -2, "values");
    }
    if (f->type == SJ_FT_NUMBER || f->type == SJ_FT_INTEGER || f->type == SJ_FT_ISP || f->type == SJ_FT_BANK) {
        set_bound(L, f, "min", f->min);
        set_bound(L, f, "max", f->max);
        lua_pushboolean(L, (f->flags & SJ_FF_MIN_OPEN) != 0);
        lua_setfield(L, -2, "min_open");
        lua_pushboolean(L, (f->flags & SJ_FF_MAX_OPEN) != 0);
        lua_setfield(L, -2, "max_open");
        lua_pushboolean(L, (f->flags & SJ_FF_ZERO) != 0);
        lua_setfield(L, -2, "zero"); /* 0 is allowed besides [min, max] */
    }
}

static int l_fields(lua_State *L)
{
    lua_createtable(L, sj_nfields, 0);
    for (int i = 0; i < sj_nfields; i++) {
        push_field_info(L, &sj_fields[i]);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
}

void sjl_open_scenario(lua_State *L)
{
    if (luaL_newmetatable(L, SJL_SCENARIO)) {
        static const luaL_Reg m[] = {{"with", sc_with}, {"copy", sc_copy}, {NULL, NULL}};
        lua_newtable(L);
        luaL_setfuncs(L, m, 0);
        lua_setfield(L, -2, "__index");
        lua_pushcfunction(L, sjl_scenario_source);
        lua_setfield(L, -2, "__tostring");
        lua_pushliteral(L, "skipjet.Scenario");
        lua_setfield(L, -2, "__name");
    }
    lua_pop(L, 1);
    static const luaL_Reg f[] = {{"scenario", l_scenario}, {"fields", l_fields}, {NULL, NULL}};
    luaL_setfuncs(L, f, 0);
}

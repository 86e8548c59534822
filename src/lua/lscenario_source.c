/* tostring(sc): Lua source `return { ... }` that loads back to an equal
 * scenario, fields in schema order. What reaches the file is data only:
 * strings are quoted with every control character, quote and backslash
 * escaped; keys are identifiers or ["quoted"]; a table that holds itself
 * or nests deeper than SJL_MAX_DEPTH is refused, not followed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lscenario.h"

/* The source is built as a list of pieces in a Lua table and joined at
 * the end: a luaL_Buffer may not be used while other values come and go
 * on the stack, and reading the scenario needs the stack. */
typedef struct Out {
    lua_State *L;
    int t;    /* the pieces table */
    int seen; /* tables being written: a table met again inside itself is a cycle */
    int n;
} Out;

static void out_add(Out *o, const char *s, size_t len)
{
    lua_pushlstring(o->L, s, len);
    lua_rawseti(o->L, o->t, ++o->n);
}

static void out_str(Out *o, const char *s) { out_add(o, s, strlen(s)); }

static void put_string(Out *o, const char *s, size_t len)
{
    char esc[8];
    out_str(o, "\"");
    size_t run = 0; /* bytes that need no escape, written in one piece */
    for (size_t i = 0; i <= len; i++) {
        unsigned char c = i < len ? (unsigned char)s[i] : 0;
        int special = i < len && (c == '"' || c == '\\' || c < 32 || c == 127);
        if (i == len || special) {
            if (i > run) out_add(o, s + run, i - run);
            if (special) {
                if (c == '"' || c == '\\') snprintf(esc, sizeof esc, "\\%c", c);
                else snprintf(esc, sizeof esc, "\\%03d", c); /* three digits: a digit after it stays */
                out_str(o, esc);
            }
            run = i + 1;
        }
    }
    out_str(o, "\"");
}

static int is_identifier(const char *s, size_t len)
{
    static const char *const reserved[] = {
        "and", "break", "do", "else", "elseif", "end", "false", "for", "function", "goto", "if", "in",
        "local", "nil", "not", "or", "repeat", "return", "then", "true", "until", "while", NULL};
    if (len == 0 || (s[0] >= '0' && s[0] <= '9')) return 0;
    for (size_t i = 0; i < len; i++) {
        char c = s[i];
        if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) return 0;
    }
    for (int i = 0; reserved[i]; i++)
        if (strlen(reserved[i]) == len && !strncmp(s, reserved[i], len)) return 0;
    return 1;
}

/* `key = ` as an identifier, else `["key"] = ` */
static void put_key(Out *o, const char *k, size_t len)
{
    if (is_identifier(k, len)) {
        out_add(o, k, len);
    } else {
        out_str(o, "[");
        put_string(o, k, len);
        out_str(o, "]");
    }
    out_str(o, " = ");
}

static void put_number(Out *o, int idx)
{
    lua_State *L = o->L;
    char num[48];
    if (lua_isinteger(L, idx)) {
        lua_Integer i = lua_tointeger(L, idx);
        /* the smallest integer has no decimal literal (its negation overflows) */
        if (i == LUA_MININTEGER) snprintf(num, sizeof num, "math.mininteger");
        else snprintf(num, sizeof num, "%lld", (long long)i);
    } else {
        double v = lua_tonumber(L, idx);
        if (v != v) snprintf(num, sizeof num, "(0/0)");
        else if (v == HUGE_VAL) snprintf(num, sizeof num, "(1/0)");
        else if (v == -HUGE_VAL) snprintf(num, sizeof num, "(-1/0)");
        else sjl_fmt_number(num, sizeof num, v);
    }
    out_str(o, num);
}

static void put_value(Out *o, int idx, int depth);

/* a table: its list part, then its string keys (a burn's throttle) */
static void put_table(Out *o, int idx, int depth)
{
    lua_State *L = o->L;
    if (depth >= SJL_MAX_DEPTH) luaL_error(L, "tostring: tables nested deeper than %d", SJL_MAX_DEPTH);
    lua_pushvalue(L, idx);
    if (lua_rawget(L, o->seen) != LUA_TNIL) luaL_error(L, "tostring: a table of the scenario holds itself");
    lua_pop(L, 1);
    lua_pushvalue(L, idx);
    lua_pushboolean(L, 1);
    lua_rawset(L, o->seen);
    lua_Integer n = (lua_Integer)lua_rawlen(L, idx);
    out_str(o, "{");
    for (lua_Integer i = 1; i <= n; i++) {
        lua_rawgeti(L, idx, i);
        if (i > 1) out_str(o, ", ");
        put_value(o, -1, depth + 1);
        lua_pop(L, 1);
    }
    int first = 1;
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        if (lua_type(L, -2) == LUA_TSTRING) {
            size_t len;
            const char *k = lua_tolstring(L, -2, &len);
            out_str(o, n > 0 ? ", " : first ? " " : ", ");
            put_key(o, k, len);
            put_value(o, -1, depth + 1);
            first = 0;
        }
        lua_pop(L, 1);
    }
    out_str(o, first || n > 0 ? "}" : " }");
    lua_pushvalue(L, idx);
    lua_pushnil(L);
    lua_rawset(L, o->seen);
}

static void put_value(Out *o, int idx, int depth)
{
    lua_State *L = o->L;
    idx = lua_absindex(L, idx);
    luaL_checkstack(L, 6, "tostring");
    switch (lua_type(L, idx)) {
    case LUA_TNUMBER: put_number(o, idx); break;
    case LUA_TBOOLEAN: out_str(o, lua_toboolean(L, idx) ? "true" : "false"); break;
    case LUA_TSTRING: {
        size_t len;
        const char *s = lua_tolstring(L, idx, &len);
        put_string(o, s, len);
        break;
    }
    case LUA_TTABLE: put_table(o, idx, depth); break;
    default: out_str(o, "nil");
    }
}

/* the group of rows [i, end) whose table is at idx: its fields in schema order */
static void put_group(Out *o, int idx, int i, int end)
{
    lua_State *L = o->L;
    int first = 1;
    out_str(o, "{");
    for (int k = i; k < end; k++) {
        const char *key = sj_field_key(&sj_fields[k]);
        lua_pushstring(L, key);
        if (lua_rawget(L, idx) != LUA_TNIL) {
            out_str(o, first ? " " : ", ");
            put_key(o, key, strlen(key));
            put_value(o, -1, 1);
            first = 0;
        }
        lua_pop(L, 1);
    }
    out_str(o, first ? "}" : " }");
}

int sjl_scenario_source(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checkstack(L, 12, "tostring");
    lua_settop(L, 1);
    lua_newtable(L);
    lua_newtable(L);
    Out o = {L, 2, 3, 0};
    out_str(&o, "return {\n");
    for (int i = 0; i < sj_nfields;) {
        const SjField *f = &sj_fields[i];
        size_t g = sj_field_group_len(f);
        int end = i + 1;
        while (g && end < sj_nfields && sj_field_group_len(&sj_fields[end]) == g &&
               !strncmp(sj_fields[end].path, f->path, g))
            end++;
        lua_pushlstring(L, f->path, g ? g : strlen(f->path));
        if (lua_rawget(L, 1) != LUA_TNIL) {
            out_str(&o, "  ");
            put_key(&o, f->path, g ? g : strlen(f->path));
            if (g && lua_istable(L, -1)) put_group(&o, lua_gettop(L), i, end);
            else put_value(&o, -1, 0);
            out_str(&o, ",\n");
        }
        lua_pop(L, 1);
        i = end;
    }
    out_str(&o, "}\n");
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 1; i <= o.n; i++) {
        lua_rawgeti(L, o.t, i);
        luaL_addvalue(&b);
    }
    luaL_pushresult(&b);
    return 1;
}

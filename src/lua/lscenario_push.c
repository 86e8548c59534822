/* Scenario objects: built from a C scenario (sjl_pushscenario) or from a
 * validated table (sjl_pushscenario_from: every field present, the values
 * the user gave kept exactly as given, so tostring() shows 85, not
 * 85.00000000000001). Fields in schema order; a group whose switch is off
 * (no boost) is left out. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lscenario.h"

void sjl_fmt_number(char *buf, size_t n, double v)
{
    /* "-0" would read back as the integer 0, losing the sign */
    if (v == 0 && signbit(v)) {
        snprintf(buf, n, "-0.0");
        return;
    }
    for (int p = 15; p <= 17; p++) {
        snprintf(buf, n, "%.*g", p, v);
        if (strtod(buf, NULL) == v) return;
    }
}

int sjl_is_group(const char *key, size_t len)
{
    for (int i = 0; i < sj_nfields; i++)
        if (sj_field_group_len(&sj_fields[i]) == len && !strncmp(sj_fields[i].path, key, len)) return 1;
    return 0;
}

const SjField *sjl_group_switch(const char *group, size_t len)
{
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *f = &sj_fields[i];
        if ((f->flags & SJ_FF_SWITCH) && sj_field_group_len(f) == len && !strncmp(f->path, group, len)) return f;
    }
    return NULL;
}

int sjl_is_table_field(const SjField *f) { return f->type == SJ_FT_ISP_TABLE || f->type == SJ_FT_AERO_TABLE; }

static void push_list(lua_State *L, const double *v, int n)
{
    lua_createtable(L, n, 0);
    for (int i = 0; i < n; i++) lua_pushnumber(L, v[i]), lua_rawseti(L, -2, i + 1);
}

/* {M =, cx =} or {M =, H =, cx = {{...}}}: the value named as the key
 * without "_table" */
static void push_aero_table(lua_State *L, const SjField *f, const SjGrid *g)
{
    luaL_checkstack(L, 4, "scenario");
    lua_createtable(L, 0, 3);
    push_list(L, g->M, g->nM);
    lua_setfield(L, -2, "M");
    if (g->nH) {
        push_list(L, g->H_m, g->nH);
        lua_setfield(L, -2, "H");
        lua_createtable(L, g->nM, 0);
        for (int i = 0; i < g->nM; i++) push_list(L, g->v[i], g->nH), lua_rawseti(L, -2, i + 1);
    } else {
        lua_createtable(L, g->nM, 0);
        for (int i = 0; i < g->nM; i++) lua_pushnumber(L, g->v[i][0]), lua_rawseti(L, -2, i + 1);
    }
    lua_pushlstring(L, sj_field_key(f), strlen(sj_field_key(f)) - 6);
    lua_insert(L, -2);
    lua_rawset(L, -3);
}

static void push_isp_table(lua_State *L, const SjIspTable *t)
{
    lua_createtable(L, 0, 3);
    lua_createtable(L, t->nM, 0);
    for (int i = 0; i < t->nM; i++) lua_pushnumber(L, t->M[i]), lua_rawseti(L, -2, i + 1);
    lua_setfield(L, -2, "M");
    lua_createtable(L, t->nH, 0);
    for (int j = 0; j < t->nH; j++) lua_pushnumber(L, t->H_m[j]), lua_rawseti(L, -2, j + 1);
    lua_setfield(L, -2, "H");
    lua_createtable(L, t->nM, 0);
    for (int i = 0; i < t->nM; i++) {
        lua_createtable(L, t->nH, 0);
        for (int j = 0; j < t->nH; j++) lua_pushnumber(L, t->isp[i][j]), lua_rawseti(L, -2, j + 1);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "isp");
}

void sjl_pushschedule(lua_State *L, const SjSchedule *s)
{
    luaL_checkstack(L, 3, "schedule");
    lua_createtable(L, s->n, 0);
    for (int i = 0; i < s->n; i++) {
        double thr = sj_burn_throttle(&s->burn[i]);
        lua_createtable(L, 2, thr != 1);
        lua_pushnumber(L, s->burn[i].on_s);
        lua_rawseti(L, -2, 1);
        lua_pushnumber(L, s->burn[i].off_s);
        lua_rawseti(L, -2, 2);
        if (thr != 1) {
            lua_pushnumber(L, thr);
            lua_setfield(L, -2, "throttle");
        }
        lua_rawseti(L, -2, i + 1);
    }
}

/* a number in user units; angles as the decimal the user would have typed */
static void push_number(lua_State *L, const SjField *f, double core)
{
    double v = core / f->scale;
    char b[32];
    snprintf(b, sizeof b, "%.12g", v);
    double r = strtod(b, NULL);
    if (f->scale != 1 && r * f->scale == core) v = r;
    lua_pushnumber(L, v);
}

/* a bank schedule as its nodes { {t = s, deg}, ... } */
static void push_bank(lua_State *L, const SjField *f, const SjBankSchedule *b)
{
    lua_createtable(L, b->n, 0);
    for (int i = 0; i < b->n; i++) {
        lua_createtable(L, 1, 1);
        lua_pushnumber(L, b->t[i]);
        lua_setfield(L, -2, "t");
        push_number(L, f, b->sigma[i]);
        lua_rawseti(L, -2, 1);
        lua_rawseti(L, -2, i + 1);
    }
}

void sjl_push_field(lua_State *L, const SjField *f, const SjScenario *sc)
{
    luaL_checkstack(L, 4, "scenario");
    const void *p = sj_field_cptr(f, sc);
    switch (f->type) {
    case SJ_FT_NUMBER: push_number(L, f, *(const double *)p); break;
    case SJ_FT_INTEGER: lua_pushinteger(L, *(const long *)p); break;
    case SJ_FT_BOOLEAN: lua_pushboolean(L, *(const int *)p); break;
    case SJ_FT_STRING: lua_pushstring(L, p); break;
    case SJ_FT_ENUM: lua_pushstring(L, f->names[*(const int *)p]); break;
    case SJ_FT_ISP:
        if (*(const int *)p == sj_field_nnames(f)) push_number(L, f, *(const double *)((const char *)sc + f->aux));
        else lua_pushstring(L, f->names[*(const int *)p]);
        break;
    case SJ_FT_ISP_TABLE:
        if (*(const int *)((const char *)sc + f->aux)) push_isp_table(L, p);
        else lua_pushnil(L);
        break;
    case SJ_FT_AERO_TABLE:
        if (*(const int *)((const char *)sc + f->aux)) push_aero_table(L, f, p);
        else lua_pushnil(L);
        break;
    case SJ_FT_SCHEDULE: sjl_pushschedule(L, p); break;
    case SJ_FT_BANK: {
        const SjBankSchedule *b = (const void *)((const char *)sc + f->aux);
        if (b->n) push_bank(L, f, b);
        else push_number(L, f, *(const double *)p);
        break;
    }
    case SJ_FT_COUNT: lua_pushnil(L); break;
    }
}

/* the rows [i, *end) of the group of row i */
static size_t group_end(size_t i)
{
    size_t g = sj_field_group_len(&sj_fields[i]), j = i;
    while (j < (size_t)sj_nfields && sj_field_group_len(&sj_fields[j]) == g &&
           !strncmp(sj_fields[j].path, sj_fields[i].path, g))
        j++;
    return j;
}

static int group_present(const SjField *f, const SjScenario *sc)
{
    const SjField *sw = sjl_group_switch(f->path, sj_field_group_len(f));
    return !sw || *(const int *)sj_field_cptr(sw, sc) != 0;
}

void sjl_pushscenario(lua_State *L, const SjScenario *sc)
{
    luaL_checkstack(L, 6, "scenario");
    lua_createtable(L, 0, 10);
    for (size_t i = 0; i < (size_t)sj_nfields;) {
        const SjField *f = &sj_fields[i];
        size_t g = sj_field_group_len(f), end = g ? group_end(i) : i + 1;
        if (!g) {
            sjl_push_field(L, f, sc);
            lua_setfield(L, -2, f->path);
        } else if (group_present(f, sc)) {
            lua_createtable(L, 0, (int)(end - i));
            for (size_t k = i; k < end; k++) {
                sjl_push_field(L, &sj_fields[k], sc);
                lua_setfield(L, -2, sj_field_key(&sj_fields[k]));
            }
            lua_pushlstring(L, f->path, g);
            lua_insert(L, -2);
            lua_rawset(L, -3);
        }
        i = end;
    }
    luaL_setmetatable(L, SJL_SCENARIO);
}

static void deep_copy(lua_State *L, int idx, int depth)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx)) {
        lua_pushvalue(L, idx);
        return;
    }
    if (depth >= SJL_MAX_DEPTH) luaL_error(L, "scenario: tables nested deeper than %d", SJL_MAX_DEPTH);
    luaL_checkstack(L, 4, "scenario");
    lua_createtable(L, (int)lua_rawlen(L, idx), 0);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pushvalue(L, -2);
        deep_copy(L, -2, depth + 1);
        lua_rawset(L, -5);
        lua_pop(L, 1);
    }
}

void sjl_deep_copy(lua_State *L, int idx) { deep_copy(L, idx, 0); }

/* pushes the user's value of f from the table at U (raw; deep copy), or
 * the converted scenario's; returns 0 when there is none (an Isp table
 * not given) and pushes nothing */
static int push_given(lua_State *L, int U, const SjField *f, const SjScenario *sc)
{
    if (U && lua_istable(L, U)) {
        lua_pushstring(L, sj_field_key(f));
        int t = lua_rawget(L, U);
        if (t == LUA_TSTRING && sjl_is_table_field(f)) {
            lua_pop(L, 1); /* a table file: the scenario holds what was read */
        } else if (t != LUA_TNIL) {
            sjl_deep_copy(L, -1);
            lua_remove(L, -2);
            return 1;
        } else {
            lua_pop(L, 1);
        }
    }
    sjl_push_field(L, f, sc);
    if (!lua_isnil(L, -1)) return 1;
    lua_pop(L, 1);
    return 0;
}

/* the group of rows [i, end) into the object at R, from the user's table
 * at idx */
static void normalise_group(lua_State *L, int idx, int R, size_t i, size_t end, const SjScenario *sc)
{
    const SjField *f = &sj_fields[i];
    size_t g = sj_field_group_len(f);
    lua_pushlstring(L, f->path, g);
    lua_pushvalue(L, -1);
    lua_rawget(L, idx);
    int U = lua_gettop(L);
    lua_createtable(L, 0, (int)(end - i));
    for (size_t k = i; k < end; k++)
        if (push_given(L, U, &sj_fields[k], sc)) lua_setfield(L, -2, sj_field_key(&sj_fields[k]));
    lua_remove(L, U);
    lua_rawset(L, R);
}

void sjl_pushscenario_from(lua_State *L, int idx)
{
    SjScenario c, *sc = &c;
    idx = lua_absindex(L, idx);
    luaL_checkstack(L, 8, "scenario");
    sjl_checkscenario(L, idx, sc);
    lua_createtable(L, 0, 10);
    int R = lua_gettop(L);
    for (size_t i = 0; i < (size_t)sj_nfields;) {
        const SjField *f = &sj_fields[i];
        size_t g = sj_field_group_len(f), end = g ? group_end(i) : i + 1;
        if (!g) {
            if (push_given(L, idx, f, sc)) lua_setfield(L, R, f->path);
        } else if (group_present(f, sc)) {
            normalise_group(L, idx, R, i, end, sc);
        }
        i = end;
    }
    luaL_setmetatable(L, SJL_SCENARIO);
}

/* The optimise prompt's method (see tui_optim.h): Tab completes and
 * cycles the method names from the list sj.optimize checks against
 * (sj_opt_method_name), and a method it would refuse is refused here,
 * before a thread starts, with the known names. */
#define _POSIX_C_SOURCE 200809L
#include "tui_optim.h"

#include <ctype.h>
#include <lauxlib.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "minimize.h"
#include "tui_lua.h"

#define NAME_MAX_LEN 48

/* {==== the method in the typed line ====} */

/* Where the method's name is in the line: [*b, *e) inside its quotes
 * (*e at the closing quote or the end). 0 when there is no method = "...". */
static int find_method(const char *s, size_t *b, size_t *e)
{
    for (const char *p = s; (p = strstr(p, "method")); p += 6) {
        if (p > s && (p[-1] == '_' || (p[-1] >= 'a' && p[-1] <= 'z'))) continue;
        const char *q = p + 6;
        while (*q == ' ') q++;
        if (*q++ != '=') continue;
        while (*q == ' ') q++;
        if (*q != '"' && *q != '\'') continue;
        char quote = *q++;
        const char *end = strchr(q, quote);
        *b = (size_t)(q - s);
        *e = end ? (size_t)(end - s) : strlen(s);
        return 1;
    }
    return 0;
}

/* the known names starting with prefix (any case): how many; the first
 * max of them into names */
static int matching(const char *prefix, char names[][NAME_MAX_LEN], int max)
{
    char nm[NAME_MAX_LEN];
    int n = 0;
    for (int i = 0; sj_opt_method_name(i, nm, sizeof nm); i++) {
        if (strncasecmp(nm, prefix, strlen(prefix))) continue;
        if (n < max) snprintf(names[n], NAME_MAX_LEN, "%s", nm);
        n++;
    }
    return n;
}

/* the line with [b, e) replaced by name, the cursor after the name */
static void put_name(Tui *t, size_t b, size_t e, const char *name)
{
    char out[TUI_LINE_MAX];
    const char *s = t->pline.buf;
    int closed = s[e] == '"' || s[e] == '\'';
    snprintf(out, sizeof out, "%.*s%s%s%s", (int)b, s, name, closed ? "" : "\"", s + e);
    tui_line_set(&t->pline, out);
    size_t want = b + strlen(name) + 1; /* after the closing quote */
    if (want <= t->pline.len) t->pline.cur = want;
}

/* Tab on a name already whole: the next one of those sharing the prefix
 * that was typed before the cycling began */
static char cycle_prefix[NAME_MAX_LEN];
static char cycle_last[NAME_MAX_LEN];

static void cycle(Tui *t, size_t b, size_t e)
{
    char names[128][NAME_MAX_LEN];
    int n = matching(cycle_prefix, names, 128);
    if (n > 128) n = 128;
    int at = 0;
    for (int i = 0; i < n; i++)
        if (!strcmp(names[i], cycle_last)) at = (i + 1) % n;
    snprintf(cycle_last, sizeof cycle_last, "%.47s", names[at]);
    put_name(t, b, e, names[at]);
    tui_msg(t, 0, "method %d of %d: %s (Tab: the next)", at + 1, n, names[at]);
}

static void list_matches(Tui *t, char names[][NAME_MAX_LEN], int n, int shown)
{
    char list[600] = "";
    for (int i = 0; i < shown; i++)
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%.47s", i ? "  " : "", names[i]);
    tui_msg(t, 0, "%d methods: %s%s", n, list, n > shown ? " ..." : "");
}

void tui_optim_complete(Tui *t)
{
    size_t b, e;
    if (!find_method(t->pline.buf, &b, &e)) {
        /* no method yet: offer the first */
        char out[TUI_LINE_MAX];
        const char *s = t->pline.buf;
        snprintf(out, sizeof out, "%.*s%smethod=\"adaptive\"", (int)sizeof out - 24, s, *s ? ", " : "");
        tui_line_set(&t->pline, out);
        snprintf(cycle_prefix, sizeof cycle_prefix, "%s", "");
        snprintf(cycle_last, sizeof cycle_last, "%s", "adaptive");
        return;
    }
    char typed[NAME_MAX_LEN];
    snprintf(typed, sizeof typed, "%.*s", (int)(e - b), t->pline.buf + b);
    if (typed[0] && !strcmp(typed, cycle_last)) {
        cycle(t, b, e);
        return;
    }
    char names[24][NAME_MAX_LEN];
    int n = matching(typed, names, 24), shown = n < 24 ? n : 24;
    if (n == 0) {
        tui_msg(t, 1, "no method starts with '%s' (Tab on an empty name lists them all)", typed);
        return;
    }
    size_t common = strlen(names[0]);
    for (int i = 1; i < shown; i++)
        for (size_t k = 0; k < common; k++)
            if (tolower((unsigned char)names[i][k]) != tolower((unsigned char)names[0][k])) common = k;
    snprintf(cycle_prefix, sizeof cycle_prefix, "%s", typed);
    if (n == 1 || common <= strlen(typed)) {
        /* nothing more to add: cycle through the matches */
        cycle_last[0] = 0;
        cycle(t, b, e);
        return;
    }
    char done[NAME_MAX_LEN];
    snprintf(done, sizeof done, "%.*s", (int)common, names[0]);
    put_name(t, b, e, done);
    list_matches(t, names, n, shown);
}

/* {==== the method checked before a run ====} */

typedef struct {
    Tui *t;
    const char *text;
    char *desc;
    size_t n;
} Describe;

/* the objectives as "range, Q" (opts.objectives, else opts.objective) */
static void objectives(lua_State *L, int o, char *buf, size_t n)
{
    buf[0] = 0;
    if (lua_getfield(L, o, "objectives") == LUA_TTABLE) {
        for (lua_Integer i = 1; i <= (lua_Integer)lua_rawlen(L, -1); i++) {
            if (lua_rawgeti(L, -1, i) == LUA_TTABLE) lua_rawgeti(L, -1, 1), lua_remove(L, -2);
            const char *q = lua_isstring(L, -1) ? lua_tostring(L, -1) : "?";
            snprintf(buf + strlen(buf), n - strlen(buf), "%s%s", i > 1 ? ", " : "", q);
            lua_pop(L, 1);
        }
    } else if (lua_getfield(L, o, "objective") != LUA_TNIL) {
        snprintf(buf, n, "%s", lua_isstring(L, -1) ? lua_tostring(L, -1) : "a function");
        lua_pop(L, 1);
    } else {
        lua_pop(L, 1);
        snprintf(buf, n, "range");
    }
    lua_pop(L, 1);
}

static int p_describe(lua_State *L)
{
    Describe *c = lua_touserdata(L, 1);
    tui_lua_get(L, c->t, "options");
    lua_pushstring(L, c->text);
    lua_call(L, 1, 1);
    int o = lua_gettop(L);
    lua_getfield(L, o, "method");
    const char *m = lua_isnil(L, -1) ? "adaptive" : lua_tostring(L, -1);
    if (!m) return luaL_error(L, "opts.method: expected a string (got %s)", luaL_typename(L, -1));
    SjErr err = {0};
    if (sj_opt_method_check(m, &err) != SJ_OK) {
        luaL_Buffer b;
        luaL_buffinit(L, &b);
        luaL_addstring(&b, err.msg);
        luaL_addstring(&b, ". Known methods (Tab completes them):");
        char nm[NAME_MAX_LEN];
        for (int i = 0; sj_opt_method_name(i, nm, sizeof nm); i++) {
            luaL_addstring(&b, i ? ", " : " ");
            luaL_addstring(&b, nm);
        }
        luaL_pushresult(&b);
        return lua_error(L);
    }
    char obj[160];
    objectives(L, o, obj, sizeof obj);
    snprintf(c->desc, c->n, "%.60s (%s)", m, obj);
    return 0;
}

int tui_optim_describe(Tui *t, const char *text, char *desc, size_t n)
{
    Describe c = {t, text, desc, n};
    return tui_protect(t, p_describe, &c, "optimise");
}

/* The Pareto front's points (see tui_front.h). */
#include "tui_front.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double num_at(lua_State *L, int t, lua_Integer i, double dflt)
{
    lua_rawgeti(L, t, i);
    double v = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : dflt;
    lua_pop(L, 1);
    return v;
}

/* the schedule at the top, {{on, off [, throttle = x]}, ...} */
static int read_burns(lua_State *L, TuiFrontPt *p)
{
    int t = lua_gettop(L);
    lua_Integer nb = lua_istable(L, t) ? (lua_Integer)lua_rawlen(L, t) : 0;
    if (nb > SJ_MAX_BURNS) nb = SJ_MAX_BURNS;
    p->nb = 0;
    p->burns = malloc(sizeof *p->burns * 3 * (size_t)(nb > 0 ? nb : 1));
    if (!p->burns) return -1;
    for (lua_Integer j = 1; j <= nb; j++) {
        if (lua_rawgeti(L, t, j) != LUA_TTABLE) {
            lua_pop(L, 1);
            continue;
        }
        double *b = p->burns + 3 * p->nb++;
        b[0] = num_at(L, -1, 1, 0);
        b[1] = num_at(L, -1, 2, 0);
        lua_getfield(L, -1, "throttle");
        b[2] = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : 0;
        lua_pop(L, 2);
    }
    return 0;
}

static void read_names(lua_State *L, int idx, TuiFront *f)
{
    lua_getfield(L, idx, "names");
    for (int k = 0; k < TUI_FRONT_NOBJ && lua_istable(L, -1); k++) {
        lua_rawgeti(L, -1, k + 1);
        if (lua_isstring(L, -1)) snprintf(f->names[k], sizeof f->names[k], "%s", lua_tostring(L, -1)), f->nobj = k + 1;
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    lua_getfield(L, idx, "maximise");
    for (int k = 0; k < f->nobj && lua_istable(L, -1); k++) {
        lua_rawgeti(L, -1, k + 1);
        f->maximise[k] = lua_toboolean(L, -1);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    lua_getfield(L, idx, "final");
    f->final = lua_toboolean(L, -1);
    lua_pop(L, 1);
}

TuiFront *tui_front_from_lua(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    if (!lua_istable(L, idx) || !lua_checkstack(L, 8)) return NULL;
    lua_Integer n = (lua_Integer)lua_rawlen(L, idx);
    if (n > TUI_FRONT_MAX) n = TUI_FRONT_MAX;
    TuiFront *f = calloc(1, sizeof *f);
    if (!f || n < 1 || !(f->pt = calloc((size_t)n, sizeof *f->pt))) {
        free(f);
        return NULL;
    }
    read_names(L, idx, f);
    for (lua_Integer i = 1; i <= n; i++) {
        lua_rawgeti(L, idx, i);
        TuiFrontPt *p = &f->pt[f->n];
        lua_getfield(L, -1, "v");
        for (int k = 0; k < f->nobj; k++) p->v[k] = lua_istable(L, -1) ? num_at(L, -1, k + 1, 0) : 0;
        lua_getfield(L, -2, "schedule");
        int bad = read_burns(L, p);
        lua_pop(L, 3);
        if (bad) break;
        f->n++;
    }
    if (f->n < 1 || f->nobj < 2) {
        tui_front_free(f);
        return NULL;
    }
    return f;
}

void tui_front_free(TuiFront *f)
{
    if (!f) return;
    for (int i = 0; i < f->n; i++) free(f->pt[i].burns);
    free(f->pt);
    free(f);
}

int tui_front_best(const TuiFront *f, int k)
{
    int best = -1;
    for (int i = 0; f && k < f->nobj && i < f->n; i++) {
        double v = f->pt[i].v[k], b = best < 0 ? 0 : f->pt[best].v[k];
        if (best < 0 || (f->maximise[k] ? v > b : v < b)) best = i;
    }
    return best;
}

void tui_front_schedule(const TuiFront *f, int i, SjSchedule *s)
{
    memset(s, 0, sizeof *s);
    const TuiFrontPt *p = &f->pt[i];
    s->n = p->nb;
    for (int j = 0; j < p->nb; j++)
        s->burn[j] = (SjBurn){p->burns[3 * j], p->burns[3 * j + 1], p->burns[3 * j + 2]};
}

void tui_front_value(const TuiFront *f, int i, int k, char *buf, size_t n)
{
    double v = f->pt[i].v[k];
    if (!strncmp(f->names[k], "range", 5)) snprintf(buf, n, "%s %.1f km", f->names[k], v / 1e3);
    else snprintf(buf, n, "%s %.4g", f->names[k], v);
}

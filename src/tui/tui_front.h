/* A multi-objective run's Pareto front in the TUI: the points (their
 * objective values and schedules) as the optimiser's thread hands them
 * over, live and at the end, and what the pane draws of them
 * (tui_front_draw.c). The model holds no curses. */
#ifndef SJ_TUI_FRONT_H
#define SJ_TUI_FRONT_H

#include <lua.h>

#include "schedule.h"
#include "tui_app.h"

#define TUI_FRONT_MAX 512
#define TUI_FRONT_NOBJ 3

typedef struct TuiFrontPt {
    double v[TUI_FRONT_NOBJ]; /* the objectives' values, SI (range in m) */
    int nb;                   /* burns */
    double *burns;            /* nb x (on, off, throttle) */
} TuiFrontPt;

typedef struct TuiFront {
    int n, nobj;
    int final;                          /* the result's front (re-flown), else the live one */
    char names[TUI_FRONT_NOBJ][24];     /* "range", "Q" */
    int maximise[TUI_FRONT_NOBJ];
    TuiFrontPt *pt;                     /* n, by the first objective, ascending */
} TuiFront;

/* The front of the Lua table at idx: {names = {..}, maximise = {..},
 * final = bool, {v = {..}, schedule = {{on, off}, ...}}, ...}; NULL when
 * it has no point or memory runs out. Does not raise. */
TuiFront *tui_front_from_lua(lua_State *L, int idx);
void tui_front_free(TuiFront *f);
/* The point best in objective k (largest when maximised), -1 if none. */
int tui_front_best(const TuiFront *f, int k);
/* Point i's schedule. */
void tui_front_schedule(const TuiFront *f, int i, SjSchedule *s);
/* "range 6100.2 km" or "Q 8.12e+10": objective k of point i */
void tui_front_value(const TuiFront *f, int i, int k, char *buf, size_t n);

/* Draws the front into box b (tui_front_draw.c): braille dots or text,
 * the best point of each of the first two objectives marked, sel the
 * point under the cursor and picked the one proposed (-1: none). */
void tui_front_draw(Tui *t, const TuiFront *f, int sel, int picked, TuiBox b);

#endif

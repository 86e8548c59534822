/* Background optimisation from the TUI: sj.optimize (when the Lua module
 * has it) runs on a copy of the scenario in a separate Lua state on its own
 * thread (tui_optim.lua); progress and the best trajectory so far come back
 * to the UI. */
#ifndef SJ_TUI_OPTIM_H
#define SJ_TUI_OPTIM_H

#include <stddef.h>

#include "tui_app.h"
#include "tui_keys.h"

typedef enum {
    OPT_IDLE,    /* nothing running, nothing waiting */
    OPT_RUNNING,
    OPT_DONE     /* finished: the result waits for accept or discard */
} TuiOptState;

/* NULL when out of memory. */
TuiOptim *tui_optim_new(int wake_fd);
/* Stops a run (keeping nothing) and frees. */
void tui_optim_free(TuiOptim *o);
TuiOptState tui_optim_state(TuiOptim *o);
/* 'burns=15, method="adaptive", evals=20000, seed=1' for the current scenario */
void tui_optim_default_opts(Tui *t, char *buf, size_t n);
/* Starts a run with the options typed at the prompt: the inside of a Lua
 * table constructor, as sj.optimize takes them. */
int tui_optim_start(Tui *t, const char *opts);
/* Esc: stops the run, keeping the best so far. */
void tui_optim_stop(TuiOptim *o);
/* Called by the loop: notices the end of a run. */
void tui_optim_poll(Tui *t);
/* One status line while running or finished; 0 when idle. */
int tui_optim_status(TuiOptim *o, char *buf, size_t n);
/* Idle after a run: "last: METHOD (OBJECTIVES)"; 0 before any. */
int tui_optim_last(TuiOptim *o, char *buf, size_t n);
/* A multi-objective run's front: there is one (running or waiting), and
 * it is in the plot pane (f has not switched it to the trajectory). */
int tui_optim_has_front(TuiOptim *o);
int tui_optim_front_shown(TuiOptim *o);
/* Draws the front into the plot pane when it is shown: 1, else 0. */
int tui_optim_front_draw(Tui *t, TuiBox b);
/* The front's keys: previous/next point, pick (its schedule becomes the
 * result for a or d), the pane between the front and the trajectory. */
void tui_optim_front_key(Tui *t, TuiAction a);
/* A newer best run to show (a reference), or NULL. */
TuiRun *tui_optim_take_run(TuiOptim *o);
void tui_optim_accept(Tui *t);
/* Tab at the optimise prompt: completes the method name typed in
 * method = "..." (adds method = "adaptive" when there is none), or cycles
 * through the names that start as typed (tui_optim_prompt.c). */
void tui_optim_complete(Tui *t);
/* The options typed: parsed, the method checked against the names
 * sj.optimize knows, and "METHOD (OBJECTIVES)" into desc. 0, or -1 with
 * the error (and every known method) in the status line. */
int tui_optim_describe(Tui *t, const char *text, char *desc, size_t n);
void tui_optim_discard(Tui *t);

#endif

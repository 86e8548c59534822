/* A Monte Carlo of the current scenario from the TUI (key m): the batch
 * engine flies the dispersed samples of a copy of the scenario on a thread
 * of its own (with a Lua state of its own that builds the plan, from
 * tui_montecarlo.lua); the counts, the range's statistics and its
 * histogram come back to the UI as the samples are sunk. Esc stops the run
 * and keeps what is done. */
#ifndef SJ_TUI_MONTECARLO_H
#define SJ_TUI_MONTECARLO_H

#include "plan_stats.h"
#include "tui_app.h"

typedef enum {
    MC_IDLE,    /* nothing to show */
    MC_RUNNING,
    MC_DONE     /* finished or stopped: its results stay on screen */
} TuiMcState;

/* NULL when out of memory. */
TuiMc *tui_mc_new(int wake_fd);
/* Stops a run and frees. */
void tui_mc_free(TuiMc *m);
TuiMcState tui_mc_state(TuiMc *m);
/* m: the settings prompt (what was typed last time, else the defaults). */
void tui_mc_prompt(Tui *t);
/* Checks the settings (an error names the bad one, in the status line)
 * and starts the run. 0 or -1. */
int tui_mc_start(Tui *t, const char *text);
/* Esc: stops the run, keeping the samples done. */
void tui_mc_stop(TuiMc *m);
/* Closes the results of a finished run. */
void tui_mc_close(Tui *t);
/* Called by the loop: notices the end of a run. */
void tui_mc_poll(Tui *t);

/* What the panel shows, copied under the lock. */
#define TUI_MC_BINS 200
typedef struct TuiMcView {
    TuiMcState state;
    long n, done, failed;   /* samples planned, sunk, failed */
    int stopped;            /* Esc stopped it */
    int have_stats;
    SjOutputStats range;    /* m; from the batch engine's statistics */
    double lo, hi;          /* the histogram's range, m */
    int nbins;
    long bins[TUI_MC_BINS];
    double elapsed;         /* s */
    char err[256];
} TuiMcView;
/* nbins (1 .. TUI_MC_BINS) bins over the ranges so far. */
void tui_mc_view(TuiMc *m, int nbins, TuiMcView *v);

/* tui_montecarlo_draw.c: the panel in box b (the results' place); 0 when
 * there is nothing to show (then the results are drawn). */
int tui_mc_draw(Tui *t, TuiBox b);

#endif

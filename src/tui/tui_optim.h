/* Background optimisation from the TUI: sj.optimize (when the Lua module
 * has it) runs on a copy of the scenario in a separate Lua state on its own
 * thread; progress and the best trajectory so far come back to the UI. */
#ifndef SJ_TUI_OPTIM_H
#define SJ_TUI_OPTIM_H

#include <stddef.h>

#include "tui_app.h"

void tui_optim_init(int wake_fd);
/* 0 idle, 1 running, 2 finished (waiting for accept or discard) */
int tui_optim_state(void);
/* "burns=15 method=adaptive evals=20000 seed=1" for the current scenario */
void tui_optim_default_opts(Tui *t, char *buf, size_t n);
/* Starts a run with the options typed at the prompt (key=value ...). */
int tui_optim_start(Tui *t, const char *opts);
/* Esc: stops the run, keeping the best so far. */
void tui_optim_stop(void);
/* Called by the loop: notices the end of a run. */
void tui_optim_poll(Tui *t);
/* One status line while running or finished; 0 when idle. */
int tui_optim_status(char *buf, size_t n);
/* A newer best run to show (a reference), or NULL. */
TuiRun *tui_optim_take_run(void);
void tui_optim_accept(Tui *t);
void tui_optim_discard(Tui *t);
void tui_optim_shutdown(void);

#endif

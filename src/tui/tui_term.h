/* The terminal under the TUI: curses set up and torn down (the terminal is
 * restored on every exit, crashes included), colours, stdout and stderr
 * captured into the console while curses runs, the wake-up pipe of the
 * main loop, and the signals (SIGINT stops the console's code or the
 * optimiser; SIGTERM and SIGHUP end the session). */
#ifndef SJ_TUI_TERM_H
#define SJ_TUI_TERM_H

#include "tui_app.h"

/* colour pairs */
enum { C_HEAD = 1, C_SEL, C_GROUP, C_ERR, C_OK, C_DIM, C_CURVE1, C_CURVE2, C_WARN, C_MOD, C_IN,
       C_CELL0 /* + SJ_PLOT_CELL_*: a braille plot's cells */ };
#define C_NCELL (SJ_PLOT_CELL_SERIES + SJ_PLOT_CELL_NSERIES)

/* The wake-up pipe (before the workers start). 0 or -1. */
int tui_term_pipe(Tui *t);
/* curses on the terminal, stdout and stderr into the capture pipe. 0 or -1. */
int tui_term_start(Tui *t);
void tui_term_stop(Tui *t);
/* SIGINT, SIGTERM, SIGHUP and the crash signals for this session. */
void tui_term_signals(Tui *t);
void tui_term_close(Tui *t);

/* An attribute: the colour pair where there are colours, else plain. */
unsigned long tui_attr(const Tui *t, int pair, unsigned long plain);

/* What the signal handlers wrote into the wake pipe. */
enum { WAKE_INTERRUPT = 'i', WAKE_QUIT = 'q' };

#endif

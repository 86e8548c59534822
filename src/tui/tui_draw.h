/* The TUI's screen: the layout of its panes for the terminal's size, the
 * drawing of each pane (only these files draw), and the plot requests that
 * follow a change of size or view. */
#ifndef SJ_TUI_DRAW_H
#define SJ_TUI_DRAW_H

#include "tui_app.h"

/* Lays the panes out for the terminal's size and the modes (t->lay). */
void tui_layout(Tui *t);
/* Redraws the whole screen. */
void tui_draw(Tui *t);
/* The rows the plot would have zoomed (z), at the terminal's size. */
int tui_zoomed_plot_rows(const Tui *t);
/* Asks the plot worker for the plot pane's text plot at its current size. */
void tui_request_plot(Tui *t);

/* tui_help.c: the help screen, drawn from the key table (and
 * tui_montecarlo_draw.c: the Monte Carlo's panel) */
void tui_draw_help(Tui *t);

/* The `!` lines of a run's results (at most max, TUI_WARN_W bytes each): a
 * failed run, a flight that ended in its boost or stopped before the
 * ground, the ramjet off its Isp table, a cruise short of thrust. */
#define TUI_WARN_MAX 4
#define TUI_WARN_W 320
int tui_result_warnings(const TuiRun *r, char (*w)[TUI_WARN_W], int max);

/* drawing helpers shared by tui_draw.c and tui_help.c */
void tui_put_clip(int y, int x, int w, unsigned long attr, const char *s);

#endif

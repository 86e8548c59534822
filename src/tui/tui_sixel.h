/* Sixel images in the plot pane: whether the terminal shows them (asked
 * once at start-up with the primary device attributes query, or told by
 * SKIPJET_SIXEL), the size of a character cell in pixels, and the image
 * written straight to the terminal over the pane after curses' refresh
 * (curses keeps the pane blank underneath). */
#ifndef SJ_TUI_SIXEL_H
#define SJ_TUI_SIXEL_H

#include "tui_app.h"

/* the cell size when the terminal does not say (TIOCGWINSZ's pixels are 0) */
enum { TUI_SIXEL_CELL_W = 10, TUI_SIXEL_CELL_H = 20, TUI_DA1_TIMEOUT_MS = 100 };

/* Before curses starts: 1 when sixel images are to be drawn. Without
 * SKIPJET_SIXEL it asks the terminal on fds 0 and 1 (ESC [ c), waiting at
 * most TUI_DA1_TIMEOUT_MS for the answer; bytes read that are not the
 * answer (keys typed meanwhile) go to keys (up to cap), *nkeys of them, to
 * be given back to curses. */
int tui_sixel_detect(unsigned char *keys, int cap, int *nkeys);

/* The pixels of one character cell of the terminal on fd. */
void tui_sixel_cell(int fd, int *cw, int *ch);

/* Around curses' refresh of a frame: before, a full repaint when the image
 * on screen is to go or move; after, the pane's image where it is due. */
void tui_sixel_before_refresh(Tui *t);
void tui_sixel_after_refresh(Tui *t);

#endif

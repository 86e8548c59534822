/* A small line editor (UTF-8 aware, no curses) and the console history
 * kept in $XDG_STATE_HOME/skipjet/history (~/.local/state/skipjet/history). */
#ifndef SJ_TUI_LINE_H
#define SJ_TUI_LINE_H

#include <stddef.h>

#include "tui_keys.h"

#define TUI_LINE_MAX 2048

typedef struct TuiLine {
    char buf[TUI_LINE_MAX];
    size_t len, cur; /* bytes */
} TuiLine;

void tui_line_set(TuiLine *l, const char *s);
/* Inserts the UTF-8 bytes s (a typed character or a paste). */
void tui_line_insert(TuiLine *l, const char *s, size_t n);
/* Applies an editing action; returns 1 if it was one. */
int tui_line_edit(TuiLine *l, TuiAction a);
/* Display columns of the first n bytes (one per code point). */
int tui_line_cols(const char *s, size_t n);

typedef struct TuiHistory {
    char **item;
    int n, cap;
    int pos;                 /* browsing position: n = the line being typed */
    char draft[TUI_LINE_MAX];
    char path[1024];         /* "" when there is no place to keep it */
} TuiHistory;

/* Loads the history file (creating its folder); a missing file is fine. */
void tui_history_load(TuiHistory *h);
/* Adds a line (not blank, not a repeat of the last) and appends it to the file. */
void tui_history_add(TuiHistory *h, const char *line);
/* Up (dir -1) / Down (+1) through the history into l. */
void tui_history_move(TuiHistory *h, TuiLine *l, int dir);
void tui_history_reset(TuiHistory *h);
void tui_history_free(TuiHistory *h);

#endif

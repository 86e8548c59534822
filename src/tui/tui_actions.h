/* Key dispatch: a key is looked up in the key table (tui_keys.c) in the
 * contexts that apply now, most specific first, and its action runs as a
 * small handler (htop's Action.c style) that says what to redo. */
#ifndef SJ_TUI_ACTIONS_H
#define SJ_TUI_ACTIONS_H

#include <wchar.h>

#include "tui_app.h"

/* One key from get_wch: fn is 1 for a key code (KEY_*), 0 for a character. */
void tui_key(Tui *t, int fn, wint_t wc);
/* Selects the next (dir 1) or previous (-1) row matching t->search. */
void tui_search(Tui *t, int dir);

#endif

/* The Lua console: its output buffer (a ring of lines) and the evaluation
 * of a typed line, with the editor's scenario as the global `scenario` and
 * the trajectory on screen as `traj`. */
#ifndef SJ_TUI_CONSOLE_H
#define SJ_TUI_CONSOLE_H

#include <stddef.h>

#include "tui_app.h"

/* Appends output (split into lines at '\n'; a partial line waits). */
void tui_console_append(Tui *t, const char *s, size_t n, int kind);
/* Ends a partial line. */
void tui_console_flush(Tui *t, int kind);
/* One whole line of the given kind. */
void tui_console_line(Tui *t, const char *s, int kind);
void tui_console_clear(Tui *t);
/* The console's help (NULL-terminated lines): `?` in the console and the
 * help screen show it. */
extern const char *const tui_console_help[];
/* Evaluates a typed line (an expression, a statement, :run FILE, :clear);
 * a changed `scenario` goes to the editor after validation. */
void tui_console_eval(Tui *t, const char *line);
/* The line typed, echoed and run (Enter in the console). A chunk that is
 * not complete (an open `function`, `do`, string, ...) goes on in the next
 * line, as in lua.c. */
void tui_console_submit(Tui *t);
/* Esc on an unfinished chunk drops it; returns 1 when there was one. */
int tui_console_drop_chunk(Tui *t);

#endif

/* The skipjet terminal UI (ncursesw): parameter editor, live plots,
 * results, Lua console and background optimisation. See share/doc/tui.md. */
#ifndef SJ_TUI_H
#define SJ_TUI_H

/* Runs the TUI on the scenario file `file`, or on the fig7 preset when
 * NULL. Returns the program's exit status: 0 after a normal quit, 1 when
 * the scenario cannot be loaded, 2 when stdin or stdout is not a terminal
 * (with a one-line message on stderr pointing to `skipjet run`), 128 + the
 * signal after SIGTERM or SIGHUP. */
int sj_tui_main(const char *file);

#endif

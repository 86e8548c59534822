/* The recovery file of the current scenario (vim's swap file): written a
 * moment after each change while there are unsaved changes, removed once
 * they are saved or undone and on a clean exit, written at once when
 * SIGTERM or SIGHUP ends the session, and offered at the next start for
 * the same file (or preset). One file per scenario file in
 * $XDG_STATE_HOME/skipjet/recovery/ (~/.local/state/skipjet/recovery/):
 * the file's absolute path with '/' written as '%', as vim's undodir. */
#ifndef SJ_TUI_RECOVER_H
#define SJ_TUI_RECOVER_H

#include "tui_app.h"

/* How long after a change the file is written (s). */
#define TUI_RECOVER_DELAY 1.0

/* Finds the recovery file of the session's scenario (at the start, and
 * when another file is opened or the scenario saved under a new name; the
 * file of the one before is removed). With offer, when one from an earlier
 * session exists, asks whether to recover it. */
void tui_recover_start(Tui *t, int offer);
/* From the loop: writes or removes the file as the changes require.
 * Returns the ms until the next write is due, or -1. */
int tui_recover_tick(Tui *t);
/* At the end of the session: kept (written now) after a terminating
 * signal with unsaved changes, removed otherwise. */
void tui_recover_finish(Tui *t);
/* The answer to the start's question. */
void tui_recover_answer(Tui *t, int yes);

#endif

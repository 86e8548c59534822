/* The TUI's model: the current scenario as a Lua scenario object in the
 * TUI's Lua state (every change goes through the binding's validation),
 * its undo stack, the saved state it is compared with, and the rows of the
 * parameter editor. Each call returns 0, or -1 with the message in the
 * status line (the old scenario stays). */
#ifndef SJ_TUI_MODEL_H
#define SJ_TUI_MODEL_H

#include <lua.h>
#include <stddef.h>

#include "tui_app.h"

/* Sets up the Lua state and loads `file` (or the fig7 preset). */
int tui_model_init(Tui *t, const char *file, char *err, size_t n);
void tui_model_free(Tui *t);

/* The editor's operations on the selected row (see tui_model.lua). */
typedef enum { OP_EDIT, OP_NUDGE, OP_CYCLE, OP_DEFAULT, OP_BURN_ADD, OP_BURN_DEL, OP_BURN_SHIFT } TuiOpKind;
typedef struct TuiOp {
    TuiOpKind kind;
    const char *path;
    const char *text; /* OP_EDIT */
    int burn, col, dir;
} TuiOp;
/* A note on what else changed goes to t->op_note. */
int tui_model_op(Tui *t, const TuiOp *op);
/* The undo list keeps the last TUI_UNDO_KEEP changes (each holds a whole
 * scenario, about 9 kB), the oldest dropped first; redo holds at most as
 * many, being filled from undo. */
#define TUI_UNDO_KEEP 100
int tui_model_undo(Tui *t);
int tui_model_redo(Tui *t);
/* The text an edit prompt starts with ("" when there is none). */
void tui_model_edit_text(Tui *t, const TuiRow *r, int col, char *buf, size_t n);
/* The current scenario is the pinned one (t->pin set), or none is: the
 * pinned curve's legend follows the changes (t->pin_label). */
void tui_model_pin(Tui *t);
/* Re-simulates the current scenario in the background. */
void tui_model_simulate(Tui *t);
/* The console's `traj`: the run on screen as a trajectory object. */
void tui_model_set_traj(Tui *t);
/* Lua source of the current scenario (malloc'd), NULL on failure. */
char *tui_model_source(Tui *t);
int tui_model_burns(Tui *t);
int tui_model_can_optimize(Tui *t);
/* Takes the schedule into the current scenario (an accepted optimum). */
int tui_model_take_schedule(Tui *t, const SjSchedule *s);
/* The current scenario as the core's struct. */
int tui_model_current(Tui *t, SjScenario *out);
typedef enum {
    ACCEPT_EDIT, /* a new change: the old scenario goes on the undo list, redo is emptied */
    ACCEPT_UNDO, /* the scenario back from the undo list: the old one goes on redo */
    ACCEPT_REDO, /* the scenario back from the redo list: the old one goes on undo */
    ACCEPT_FILE  /* opened from a file: undoable, and the new saved state */
} TuiAccept;
/* Loads the scenario file at path (sandboxed, as tui_model.lua's load
 * reads it) and makes it current as how says: ACCEPT_FILE for a file
 * opened, ACCEPT_EDIT for a recovery file taken as a change. what names
 * the work in an error. 0, or -1 with the error shown. */
int tui_model_load(Tui *t, const char *path, TuiAccept how, const char *what);
/* Checks the optimiser's options as typed (tui_options.lua). */
int tui_model_check_options(Tui *t, const char *text);

/* {==== inside protected work (tui_protect): these may raise ====} */

/* Validates the candidate at the top (popped) and makes it current: new
 * rows, name and simulation. Returns 0 when it equals the current one. */
int tui_model_accept_top(lua_State *L, Tui *t, TuiAccept how);
/* The current state is the saved one (after a save). */
void tui_model_mark_saved(lua_State *L, Tui *t);
void tui_model_push(lua_State *L, Tui *t);

#endif

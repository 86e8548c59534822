/* The TUI's key table: every key, the action it triggers and its help
 * text, in one place. The dispatcher, the help screen and share/doc/tui.md
 * (checked by tests/tui) are all generated from it, so they cannot drift.
 * Pure data: no curses calls (only its KEY_* codes). */
#ifndef SJ_TUI_KEYS_H
#define SJ_TUI_KEYS_H

#include <stdio.h>

typedef enum TuiCtx {
    TUI_CTX_MAIN,    /* parameter editor and the whole screen */
    TUI_CTX_SCHED,   /* on a schedule row of the editor */
    TUI_CTX_CONSOLE, /* the Lua console has the focus */
    TUI_CTX_LINE,    /* any line being typed: console, field edit, prompts */
    TUI_CTX_OPTIM_RUN,  /* an optimisation is running */
    TUI_CTX_OPTIM_DONE, /* an optimisation has finished: its result waits */
    TUI_CTX_OPTIM_FRONT, /* a multi-objective run's Pareto front is there (running or waiting) */
    TUI_CTX_MC_RUN,  /* a Monte Carlo is running */
    TUI_CTX_MC_DONE, /* a Monte Carlo's results are shown */
    TUI_CTX_HELP,    /* the help screen */
    TUI_NCTX
} TuiCtx;

typedef enum TuiAction {
    ACT_NONE = 0,
    ACT_DOWN, ACT_UP, ACT_PGDN, ACT_PGUP, ACT_TOP, ACT_BOTTOM, ACT_GROUP_NEXT, ACT_GROUP_PREV,
    ACT_EDIT, ACT_INC, ACT_DEC, ACT_UNDO, ACT_REDO, ACT_DEFAULT,
    ACT_SEARCH, ACT_SEARCH_NEXT, ACT_SEARCH_PREV, ACT_MESSAGES,
    ACT_COL_LEFT, ACT_COL_RIGHT, ACT_BURN_ADD, ACT_BURN_DEL, ACT_BURN_EARLIER, ACT_BURN_LATER,
    ACT_VIEW_NEXT, ACT_VIEW_PREV, ACT_PIN, ACT_BARS, ACT_BRAILLE, ACT_WINDOW, ACT_ZOOM,
    ACT_OPTIMIZE, ACT_MONTECARLO, ACT_CONSOLE, ACT_OPEN, ACT_SAVE, ACT_PNG, ACT_CSV,
    ACT_HELP, ACT_QUIT, ACT_REDRAW, ACT_ESC,
    /* console */
    ACT_CON_LEAVE, ACT_CON_GROW, ACT_CON_SCROLL_UP, ACT_CON_SCROLL_DOWN, ACT_CON_INTERRUPT,
    /* line editing */
    ACT_LE_LEFT, ACT_LE_RIGHT, ACT_LE_HOME, ACT_LE_END, ACT_LE_BS, ACT_LE_DEL,
    ACT_LE_WORD, ACT_LE_KILL_START, ACT_LE_KILL_END, ACT_LE_PREV, ACT_LE_NEXT, ACT_LE_COMPLETE,
    ACT_LE_ACCEPT, ACT_LE_CANCEL,
    /* optimiser */
    ACT_OPT_STOP, ACT_OPT_ACCEPT, ACT_OPT_DISCARD,
    ACT_FRONT_PREV, ACT_FRONT_NEXT, ACT_FRONT_PICK, ACT_FRONT_TOGGLE,
    /* Monte Carlo */
    ACT_MC_STOP, ACT_MC_CLOSE,
    /* help */
    ACT_HELP_DOWN, ACT_HELP_UP, ACT_HELP_PGDN, ACT_HELP_PGUP, ACT_HELP_CLOSE,
    ACT_COUNT
} TuiAction;

#define TUI_MAX_KEYS 4

typedef struct TuiKey {
    TuiCtx ctx;
    int keys[TUI_MAX_KEYS]; /* curses key codes; 0 ends the list */
    TuiAction act;
    const char *label;      /* how the keys are written in help */
    const char *help;
} TuiKey;

extern const TuiKey tui_keys[];
extern const int tui_nkeys;
extern const char *const tui_ctx_title[TUI_NCTX];

/* The action bound to key in ctx, or ACT_NONE. */
TuiAction tui_key_lookup(TuiCtx ctx, int key);

/* The keys as markdown tables, one per context (the section of tui.md
 * between the "keys:begin" and "keys:end" markers). */
void tui_keys_markdown(FILE *out);

#endif

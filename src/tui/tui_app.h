/* The TUI's application state, shared by its modules: the model (the Lua
 * state holding the current scenario and its undo stack), the view state
 * (layout, focus, plot, console) and the modes. Only tui.c draws. */
#ifndef SJ_TUI_APP_H
#define SJ_TUI_APP_H

#include <lua.h>
#include <signal.h>

#include "tui_keys.h"
#include "tui_line.h"
#include "tui_work.h"

/* {==== model: rows of the parameter editor ====} */

typedef enum { ROW_GROUP, ROW_FIELD, ROW_BURN, ROW_ADD } TuiRowKind;

typedef struct TuiRow {
    TuiRowKind kind;
    char path[48];   /* field path, "schedule" for burns */
    char label[40];
    char value[64];  /* display text */
    char on[24], off[24]; /* burns */
    char unit[12];
    char type[12];   /* number, integer, boolean, string, enum, isp, isp_table */
    int burn;        /* 1-based burn index */
    int modified;    /* differs from the saved scenario */
    int top;         /* a top-level field (name, mode) */
} TuiRow;

/* {==== the console ====} */

enum { CL_OUT, CL_ERR, CL_IN, CL_INFO };

typedef struct TuiConLine {
    char *text;
    int kind;
} TuiConLine;

#define TUI_CON_KEEP 2000

typedef enum { MODE_NORMAL, MODE_CONSOLE, MODE_PROMPT, MODE_HELP } TuiMode;

typedef enum {
    PR_EDIT, PR_OPEN, PR_SAVE, PR_SAVE_OVERWRITE, PR_PNG, PR_PNG_OVERWRITE, PR_CSV,
    PR_CSV_OVERWRITE, PR_QUIT, PR_OPEN_DISCARD, PR_OPTIM
} TuiPrompt;

typedef struct Tui {
    lua_State *L;
    int scenario_ref;      /* registry: current scenario object */
    int helpers_ref;       /* registry: the helper table T */
    int undo_ref;          /* registry: list of earlier scenarios */
    int traj_ref;          /* registry: the Lua trajectory of the current run */
    char saved_src[1];     /* unused */
    int dirty;
    char file[1024];       /* the scenario file, "" for a preset */
    char name[64];

    TuiRow *rows;
    int nrows, sel, col, top; /* col: 0 on, 1 off in burn rows */

    /* runs */
    unsigned long gen;     /* newest request */
    TuiRun *run;           /* the run on screen */
    TuiRun *pin;           /* pinned for overlay */
    int sim_error;         /* the newest scenario could not be converted */
    double req_ms;         /* when the newest run was requested */
    double latency_ms;     /* request -> results and plot on screen, last edit */

    /* plot */
    int view, bars, zoom;
    TuiPlotOut *plot;      /* last text plot */
    int plot_w, plot_h;    /* size requested */
    int plot_dirty;

    /* console */
    TuiConLine con[TUI_CON_KEEP];
    int ncon, con_first;   /* ring buffer */
    char partial[TUI_LINE_MAX];
    int con_scroll, con_big, con_open;
    TuiLine line;          /* console input */
    TuiHistory hist;
    volatile sig_atomic_t lua_busy;

    /* modes */
    TuiMode mode, back_mode;
    TuiPrompt prompt;
    char prompt_label[160];
    TuiLine pline;         /* prompt input */
    char pending_path[1024];
    int help_top;

    /* status line */
    char msg[512];
    int msg_err;

    /* terminal */
    int color, quit;
    int W, H;

    /* optimiser */
    int opt_state;         /* 0 none, 1 running, 2 finished */
} Tui;

/* {==== tui_model.c ====} */

/* Sets up the helpers and loads `file` (or the fig7 preset); 0 or -1 with
 * the message in err. */
int tui_model_init(Tui *t, const char *file, char *err, size_t n);
void tui_model_free(Tui *t);
/* Rebuilds t->rows from the current scenario. */
void tui_model_rows(Tui *t);
/* Lua source of the current scenario (malloc'd), NULL on failure. */
char *tui_model_source(Tui *t);
/* Pushes the current scenario. */
void tui_model_push(Tui *t);
/* Runs helper op(args...) on the current scenario; when it returns a new
 * scenario it is accepted (undo, dirty, re-simulation). Returns 0, or -1
 * with the message in the status line (the old value stays). */
int tui_model_op(Tui *t, const char *op, const char *path, const char *text, int burn, int col, int dir);
/* Accepts the scenario object (or table) at the top of the stack (pops it)
 * after validation; 0 or -1 with the message in the status line. */
int tui_model_accept(Tui *t, int push_undo);
int tui_model_undo(Tui *t);
/* Re-simulates the current scenario. */
void tui_model_simulate(Tui *t);
/* The value of the field to prefill an edit prompt. */
void tui_model_edit_text(Tui *t, const TuiRow *r, int col, char *buf, size_t n);
/* Files. Each returns 0 or -1 with the message in the status line. */
int tui_model_open(Tui *t, const char *path);
int tui_model_save(Tui *t, const char *path);
int tui_model_csv(Tui *t, const char *path);
/* Sets the console's `traj` from the run on screen. */
void tui_model_set_traj(Tui *t);
/* The console: evaluates a line (or :run FILE). */
void tui_console_eval(Tui *t, const char *line);
void tui_console_append(Tui *t, const char *s, size_t n, int kind);
void tui_console_flush(Tui *t, int kind);
int tui_optimize_available(Tui *t);

/* status line message (printf-like) */
void tui_msg(Tui *t, int err, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif

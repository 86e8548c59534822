/* The TUI's application state, shared by its modules: the model (the Lua
 * state holding the current scenario and its undo stack), the view state
 * (layout, focus, plot, console), the modes and the terminal. One Tui
 * value holds all of it; the modules get a pointer to it. */
#ifndef SJ_TUI_APP_H
#define SJ_TUI_APP_H

#include <lua.h>
#include <signal.h>
#include <stddef.h>

#include "tui_keys.h"
#include "tui_line.h"
#include "tui_work.h"

typedef struct TuiOptim TuiOptim;
typedef struct TuiMc TuiMc;

/* {==== rows of the parameter editor ====} */

typedef enum { ROW_GROUP, ROW_FIELD, ROW_BURN, ROW_ADD } TuiRowKind;

typedef struct TuiRow {
    TuiRowKind kind;
    char path[48];        /* field path, "schedule" for burns */
    char label[40];
    char value[64];       /* display text */
    char on[24], off[24]; /* burns */
    char unit[12];
    char type[12];        /* number, integer, boolean, string, enum, isp, isp_table, aero_table */
    int burn;             /* 1-based burn index */
    int modified;         /* differs from the saved scenario */
    int top;              /* a top-level field (name, mode) */
} TuiRow;

/* {==== the console ====} */

enum { CL_OUT, CL_ERR, CL_IN, CL_INFO };

typedef struct TuiConLine {
    char *text;
    int kind;
} TuiConLine;

#define TUI_CON_KEEP 2000
#define TUI_CHUNK_MAX 16384 /* bytes of a chunk typed over several lines */

typedef struct TuiConsole {
    TuiConLine line[TUI_CON_KEEP];
    int n, first;            /* ring buffer */
    char partial[TUI_LINE_MAX];
    int scroll, big, open;
    int more;                /* chunk holds the lines of an unfinished chunk */
    char chunk[TUI_CHUNK_MAX];
    TuiLine input;
    TuiHistory hist;
} TuiConsole;

/* the message log: every status message in full (vim's :messages) */
#define TUI_LOG_KEEP 500
typedef struct TuiLog {
    char *line[TUI_LOG_KEEP];
    int n, first; /* ring buffer */
} TuiLog;

/* {==== modes, prompts, layout ====} */

typedef enum { MODE_NORMAL, MODE_CONSOLE, MODE_PROMPT, MODE_HELP } TuiMode;

/* What a prompt's answer is for. Yes/no questions end in _CONFIRM. */
typedef enum {
    PR_EDIT, PR_OPEN, PR_SAVE, PR_PNG, PR_CSV, PR_OPTIM, PR_MONTECARLO, PR_SEARCH,
    PR_OVERWRITE_CONFIRM, PR_QUIT_CONFIRM, PR_OPEN_CONFIRM, PR_RECOVER_CONFIRM
} TuiPrompt;

typedef struct TuiBox {
    int y, x, h, w;
} TuiBox;

typedef struct TuiLayout {
    int small; /* below the minimum size: only a notice is drawn */
    TuiBox head, edit, plot, res, con, status;
} TuiLayout;

/* the recovery file (tui_recover.c) */
typedef struct TuiRecover {
    char path[8192];       /* "" when there is none for this session */
    double due;            /* monotonic s of the next write, 0: none */
    unsigned long written; /* Tui.changes when it was last written */
    int exists;            /* written (or found) and not removed since */
} TuiRecover;

/* {==== the terminal ====} */

/* the sixel image on screen: its plot and where it went */
typedef struct TuiSixelShown {
    const void *plot;         /* the TuiPlotOut drawn, NULL: none */
    int y, x, h, w, W, H;     /* the pane and the terminal then */
    int repaint;              /* curses repaints the whole screen this frame */
} TuiSixelShown;

typedef struct TuiTerm {
    void *screen;             /* SCREEN * */
    volatile sig_atomic_t on; /* curses owns the terminal */
    int color;
    int wake[2];              /* workers and signal handlers wake the loop */
    int cap[2];               /* stdout and stderr while curses runs */
    int saved_out, saved_err; /* the real stdout and stderr */
    int tty;                  /* curses' output: sixel images go there too */
    int sixel;                /* the terminal shows sixel images */
    TuiSixelShown sixel_shown;
} TuiTerm;

typedef struct Tui {
    /* model (tui_model.c): everything of Lua lives in one registry table */
    lua_State *L;
    int model_ref;          /* registry: {T, scenario, source, saved, ...} */
    SjScenario *scbuf;      /* scratch for conversions to the C scenario */
    int dirty;
    unsigned long changes;  /* accepted changes of the scenario so far */
    char file[1024];        /* the scenario file, "" for a preset */
    int file_new;           /* the file is not there yet */
    char name[64];
    TuiRow *rows;
    int nrows, sel, col, top; /* col: 0 on, 1 off in burn rows */
    char op_note[160];      /* what the last operation changed besides its field */

    /* runs */
    TuiWork *work;
    TuiOptim *opt;
    TuiMc *mc;              /* the Monte Carlo (m) */
    unsigned long gen;      /* newest simulation request */
    TuiRun *run;            /* the run on screen */
    TuiRun *pin;            /* pinned for overlay */
    char pin_label[96];     /* its legend: what differs from the current scenario */
    double req_ms;          /* when the newest run was requested */
    double latency_ms;      /* request -> results and plot on screen, last edit */

    /* plot */
    int view, bars, zoom;
    int braille;            /* the plot pane in braille dots (t toggles; off: gnuplot's text) */
    int window;             /* gnuplot's window follows the runs: 1 asked for, 2 open */
    int window_zoomed;      /* its last replot kept the user's zoom */
    TuiPlotOut *plot;       /* last text plot */

    TuiConsole con;
    volatile sig_atomic_t lua_busy; /* the console runs user code */

    /* modes */
    TuiMode mode, back_mode;
    TuiPrompt prompt;
    TuiPrompt confirm_for;  /* the prompt an overwrite confirmation finishes */
    char prompt_label[160];
    TuiLine pline;          /* prompt input */
    char pending_path[TUI_LINE_MAX];
    int help_top;
    int help_log;           /* the help screen shows the message log */
    char search[TUI_LINE_MAX]; /* the last / search */

    /* status line */
    char msg[512];
    int msg_err;
    TuiLog log;

    TuiRecover recover;
    TuiTerm term;
    TuiLayout lay;
    int W, H;               /* the size the layout was made for */
    volatile sig_atomic_t quit;        /* the loop ends */
    volatile sig_atomic_t quit_signal; /* SIGTERM or SIGHUP ended it */
} Tui;

/* Status line message (printf-like): its first line shows, all of it goes
 * to the message log. */
void tui_msg(Tui *t, int err, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void tui_log_free(Tui *t);

#endif

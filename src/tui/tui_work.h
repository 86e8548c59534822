/* Background work of the TUI: the simulation worker (one run at a time, a
 * newer request cancels an older run) and the plot worker (owns the gnuplot
 * plotter; text plots for the pane and PNG exports). Both wake the UI by
 * writing a byte to a pipe; results are taken with the *_take calls. */
#ifndef SJ_TUI_WORK_H
#define SJ_TUI_WORK_H

#include <stdatomic.h>

#include "flight.h"
#include "sj_plot.h"

/* A finished run, shared read-only between threads by reference count. */
typedef struct TuiRun {
    atomic_int refs;
    unsigned long gen;   /* request number (newer is larger) */
    SjScenario sc;
    SjTrajectory tr;
    int rc;              /* sj_simulate's status */
    char err[SJ_ERRMSG_MAX];
    double ms;           /* wall time of the run */
    char label[80];      /* legend label */
} TuiRun;

TuiRun *tui_run_ref(TuiRun *r);
void tui_run_unref(TuiRun *r);
/* Simulates synchronously (used by the optimiser thread). NULL on ENOMEM. */
TuiRun *tui_run_simulate(const SjScenario *sc, atomic_int *cancel);

/* The views of the plot pane. */
enum { TUI_VIEW_HL, TUI_VIEW_VT, TUI_VIEW_THT, TUI_VIEW_MT, TUI_VIEW_QT, TUI_VIEW_FIG8, TUI_VIEW_TRACK, TUI_NVIEWS };
extern const char *const tui_view_names[TUI_NVIEWS]; /* "H-L", ... */
extern const char *const tui_view_files[TUI_NVIEWS]; /* "HL", ... for file names */

/* {==== workers ====} */

typedef struct TuiWork TuiWork;

/* Starts both workers; NULL when they cannot start. */
TuiWork *tui_work_new(int wake_fd);
/* Stops and joins them, dropping what was not taken. */
void tui_work_free(TuiWork *w);

/* Simulation: the newest request wins. */
void tui_sim_request(TuiWork *w, const SjScenario *sc, unsigned long gen);
/* The newest finished run not taken yet (a reference), or NULL. */
TuiRun *tui_sim_take(TuiWork *w);
int tui_sim_busy(TuiWork *w);

/* Plot: a sixel image, braille or text for the pane (w x h cells), gnuplot's window (qt
 * or x11, following every run while it is open) or a file (PNG, SVG, PDF). */
typedef enum { TUI_PLOT_PANE, TUI_PLOT_WINDOW, TUI_PLOT_FILE, TUI_PLOT_NKINDS } TuiPlotKind;
typedef struct TuiPlotReq {
    TuiPlotKind kind;
    TuiRun *run, *pin; /* references taken by the request */
    int view, w, h;
    int bars;          /* engine-on shading */
    int braille;       /* the pane: braille dots (else gnuplot's dumb text) */
    const char *file;  /* TUI_PLOT_FILE: the path */
    SjPlotTerm term;   /* the file's terminal */
    char pin_label[96]; /* the pinned curve's legend ("pinned: K 3.5") */
    int sixel_w, sixel_h; /* the pane as a sixel image of these pixels (0: cells) */
} TuiPlotReq;
void tui_plot_request(TuiWork *w, const TuiPlotReq *rq);

typedef struct TuiPlotOut {
    TuiPlotKind kind;
    SjPlotTerm term;       /* the terminal used (a window asked for may be text: none there) */
    int rc;
    char msg[SJ_ERRMSG_MAX + 64];
    char path[1024];
    int nlines;
    char **lines;          /* text: nlines lines */
    int ncols;             /* braille: nlines x ncols cells, row by row */
    SjPlotCell *cells;
    char *sixel;           /* sixel: the image's bytes (ESC P ... ESC \\) */
    int no_sixel;          /* sixel asked for but gnuplot has no sixelgd: braille */
    unsigned long run_gen; /* gen of the run drawn */
    int nseries;           /* 2: pinned ('*') and current ('#') */
    int zoomed;            /* window: the user's zoom kept, at range (x, y min and max) */
    double range[4];
} TuiPlotOut;
/* A finished plot (caller frees with tui_plot_out_free), or NULL. */
TuiPlotOut *tui_plot_take(TuiWork *w);
void tui_plot_out_free(TuiPlotOut *o);
int tui_plot_busy(TuiWork *w);

#endif

/* Internal to src/plot: the plotter's state and the pieces a plot is built
 * from. One file per step of a plot:
 *   plot_tmpfiles.c  private data folders and exports (atomic_file.h), removed
 *                    at exit and on SIGTERM/SIGHUP
 *   plot_terminal.c  which gnuplot terminal (text, PNG, SVG, PDF, window)
 *   plot_axes.c      "x:y" panels, their columns, data ranges, tic steps
 *   plot_datafile.c  the binary data files gnuplot reads (curves, engine bands)
 *   plot_panel.c     the commands of one panel
 *   plot_layout.c    the page: one panel, or a multiplot grid with margins
 *   plot_textframe.c gnuplot's dumb output cut into lines of exact width
 *   plot_braille.c   braille plots: a pbm image per panel mapped to dots,
 *                    with the axes' labels drawn as text around it
 *   plot_table.c     tables split into one series per group
 *   plot.c           the plotter: lifecycle, running a batch, results */
#ifndef SJ_PLOT_INTERNAL_H
#define SJ_PLOT_INTERNAL_H

#include <string.h>
#include <sys/types.h>

#include "atomic_file.h"
#include "gp_proc.h"
#include "plot_buf.h"
#include "sj_plot.h"

#define DEFAULT_FONT "DejaVu Sans"
#define LIVE_POINTS 2000
#define MAX_PANELS 16

/* Series colours (Okabe-Ito, readable for colour-blind readers). */
extern const char *const plot_palette[8];
#define PLOT_PALETTE_N 8
#define ENGINE_COLOR "#E69F00"
#define REF_COLOR "#555555"

/* {==== Temporary files (plot_tmpfiles.c) ====} */

/* A plotter's temporary paths, published in tmp_registry.h (SIGTERM,
 * SIGHUP and exit remove them), so that a killed export leaves nothing. */
typedef struct PlotTmp {
    char dir[512];        /* private folder for data files, "" until needed */
    pid_t owner;          /* the process that made dir */
    int dir_slot;         /* dir's slot in the registry, -1 when not published */
    SjAtomicFile out;     /* the export while a file plot runs: gnuplot writes out.tmp */
    int out_open;
    struct PlotTmp *next; /* registry for the exit cleanup */
} PlotTmp;

void plot_tmp_init(PlotTmp *t);
void plot_tmp_register(PlotTmp *t);
void plot_tmp_unregister(PlotTmp *t);
/* Creates the data folder if it is missing (in $TMPDIR, else /tmp). */
int plot_tmp_dir(PlotTmp *t, SjErr *err);
/* Prepares the export to path: t->out.tmp is where gnuplot writes. */
int plot_tmp_output(PlotTmp *t, const char *path, SjErr *err);
/* Puts the export in place when rc is ok (checking gnuplot wrote
 * something), else drops it. Returns rc, or the commit's error. */
int plot_tmp_finish_output(PlotTmp *t, const char *path, int rc, SjErr *err);
/* Removes the data folder and any temporary output. */
void plot_tmp_remove(PlotTmp *t);

/* {==== The plotter (plot.c) ====} */

struct SjPlotter {
    GpProc gp;
    PlotBuf cmds;        /* the last batch */
    PlotTmp tmp;
    char **lines;        /* text result */
    int nlines;
    SjPlotCell *cells;   /* braille result: nlines x ncols */
    int ncols;
    char *path;          /* file result */
};

/* {==== Terminals (plot_terminal.c) ====} */

typedef struct Target {
    SjPlotTerm term;
    int chars;          /* a character grid: text or braille */
    const char *win;    /* window terminal name */
    int w, h;           /* pixels or characters */
    double fs;          /* font size, points */
    const char *font;
    const char *tmp;    /* temporary output file for file terminals */
} Target;

int plot_is_file_term(SjPlotTerm t);
/* The window terminal gnuplot has ("qt", "wxt", "x11"), NULL without one
 * or without $DISPLAY. */
const char *plot_window_term(GpProc *gp);
int plot_choose_target(GpProc *gp, const SjPlotSpec *sp, Target *tg, SjErr *err);
/* set term ... (and set output for files) */
void plot_emit_term(PlotBuf *b, const Target *tg, const SjPlotSpec *sp);

/* {==== Panels and their axes (plot_axes.c) ====} */

typedef struct Axis {
    char name[64];
    double scale;
    const char *label; /* NULL: from the column table */
} Axis;

typedef struct Panel {
    Axis x, y;
} Panel;

const SjPlotColumn *plot_find_col(const SjPlotSeries *s, const char *name);
int plot_parse_panels(const SjPlotSpec *sp, const SjPlotSeries *s, int ns, int ascii,
                      Panel *pan, int *npan, SjErr *err);

/* A braille panel: where it sits in the character grid and what its
 * image turned out to show. */
typedef struct BraillePanel {
    int x0, y0, pw, ph;       /* the plot area, in cells */
    int box_x, box_w;         /* the panel's column band */
    int label_row;            /* the y label */
    int xtic_row, xlabel_row; /* -1: none (a shared x axis shows them once) */
    double xstep, ystep;      /* the tic steps sent (0: gnuplot's own) */
    int logx, logy;           /* logarithmic axes: tics at powers of ten */
    double xmin, xmax, ymin, ymax; /* the ranges gnuplot used (read back) */
    int nclauses;
    unsigned char sem[16];    /* cell colour of each plot clause, in order */
} BraillePanel;

/* Everything one plot's commands are built from. */
typedef struct Build {
    SjPlotter *p;
    const SjPlotSeries *s;
    int ns;
    const SjPlotSpec *sp;
    const Target *tg;
    Panel pan[MAX_PANELS];
    int npan;
    long max_points;
    SjPlotStyle style;
    int key_top;        /* graphic multi-panel: legend in the top margin */
    double pw, ph;      /* plot area of one panel, in character cells */
    double key_y;       /* its centre, screen coordinates */
    int key_rows;       /* its rows */
    BraillePanel bp[MAX_PANELS]; /* braille only */
} Build;

/* The data range of panel k in display units over every series and the
 * horizontal reference lines; NaN when there is no data. */
void plot_data_range(const Build *B, int k, double *xlo, double *xhi, double *ylo, double *yhi);
/* A 1-2-5 step giving about `count` intervals over `range` (0: none). */
double plot_tic_step(double range, double count);
/* The widest y tic label of panel k, in characters. */
int plot_ytic_chars(const Build *B, int k);
/* The grid of B's panels: *cols per row (layout_cols, else 1 for up to
 * three panels and 2 for more), *rows; 1 when they share one x axis (one
 * column of panels over the same x, as in the paper's Fig. 8). */
int plot_grid(const Build *B, int *rows, int *cols);

/* {==== A window's zoom (plot_zoom.c) ====} */

/* The batch's parts that keep a mouse zoom: at the start (after the page
 * setup), before the panel's plot command, after the plot. */
void plot_zoom_begin(Build *B);
void plot_zoom_apply(Build *B);
void plot_zoom_end(Build *B);
/* The zoom state the batch printed, into res->zoomed and res->range. */
void plot_zoom_take(const char *out, SjPlotResult *res);

/* {==== Data files (plot_datafile.c) ====} */

/* (x, y) pairs of one series in display units, decimated to max_points when
 * > 0: the number of pairs written, or a negative code. */
long plot_write_xy(const char *path, const SjPlotColumn *cx, const SjPlotColumn *cy, double sx,
                   double sy, size_t n, long max_points, SjErr *err);
/* The engine-on intervals as a step curve between lo and hi over x (which
 * must not decrease): the number of intervals (0: no file), or a negative
 * code. */
long plot_write_engine(const char *path, const SjPlotColumn *cx, const SjPlotColumn *ce,
                       double sx, size_t n, double lo, double hi, SjErr *err);

/* A ground track (x longitude, y latitude, display units): the (x, y)
 * pairs with a break (a NaN pair) where the longitude jumps (the date
 * line, a pole); with an engine column ce, only the burns' stretches, each
 * ended by a break. The number of pairs written (0: none, no file), or a
 * negative code. */
long plot_write_track(const char *path, const SjPlotColumn *cx, const SjPlotColumn *cy,
                      const SjPlotColumn *ce, double sx, double sy, size_t n, long max_points,
                      SjErr *err);
/* Row i of a series as one (x, y) pair: 1, or a negative code. */
long plot_write_point(const char *path, const SjPlotColumn *cx, const SjPlotColumn *cy, double sx,
                      double sy, size_t i, SjErr *err);
/* Is panel pa a ground track (lon:lat)? */
static inline int plot_is_track(const Panel *pa)
{
    return !strcmp(pa->x.name, "lon") && !strcmp(pa->y.name, "lat");
}

/* {==== Commands (plot_panel.c, plot_layout.c) ====} */

static inline int plot_has_label(const SjPlotSeries *s) { return s->label && s->label[0]; }

/* 1 for "#rrggbb" (the only colour text that reaches gnuplot) */
static inline int plot_is_rgb(const char *c)
{
    if (!c || c[0] != '#') return 0;
    for (int i = 1; i < 7; i++)
        if (!((c[i] >= '0' && c[i] <= '9') || (c[i] >= 'a' && c[i] <= 'f') ||
              (c[i] >= 'A' && c[i] <= 'F')))
            return 0;
    return c[7] == '\0';
}

/* One panel: data files, axes, reference lines, the plot command.
 * full_key: the legend lists the series and the engine shading (first
 * panel); otherwise only this panel's reference lines. */
int plot_emit_panel(Build *B, int k, int full_key, int show_xlabel, SjErr *err);
/* The whole batch: terminal, page settings, every panel. */
int plot_build(Build *B, SjErr *err);

/* {==== Text (plot_textframe.c) ====} */

/* Cuts the last page of gnuplot's dumb output into exactly h lines of w
 * cells (malloc'd, h + 1 pointers, NULL-terminated). */
int plot_take_text(const char *out, int w, int h, int color, char ***lines, SjErr *err);

/* {==== Braille (plot_braille.c) ====} */

/* The batch: one pbm image per panel into the data folder, each followed
 * by the ranges gnuplot used. */
int plot_braille_build(Build *B, SjErr *err);
/* Reads the images back into B->p->cells and lines. */
int plot_braille_take(Build *B, const char *out, SjErr *err);

/* {==== Shared by sj_plot and sj_plot_table (plot.c) ====} */

int plot_draw(SjPlotter *p, const SjPlotSeries *s, int ns, const SjPlotSpec *spec,
              SjPlotStyle def_style, SjPlotResult *res, SjErr *err);

#endif

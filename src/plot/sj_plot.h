/* skipjet plots through gnuplot: one gnuplot process per plotter (a plot
 * target: the TUI pane, the Lua sj.plot, an export), driven over three pipes.
 * Only commands go down the pipe; data goes through temporary binary files.
 * Independent of the flight core: a plot reads named columns of doubles in
 * SI units (angles in radians) and draws them in user units (km, deg, ...).
 * This module never writes to the terminal: gnuplot's errors come back in
 * the SjErr, its warnings in SjPlotResult.log.
 *
 * For a terminal UI's plot pane: sj_plot with term = SJ_PLOT_BRAILLE and
 * the pane's size in cells (when sj_plot_braille_ok(), else SJ_PLOT_TEXT)
 * returns res.cells, nlines x ncols SjPlotCell (a code point and a colour
 * kind); draw each with the colour pair of sj_plot_cell_rgb/ansi(kind). */
#ifndef SJ_PLOT_H
#define SJ_PLOT_H

#include <stddef.h>

#include "sj_error.h"

/* {==== Data model ====} */

/* One named column of n doubles (n is the owner's row count). Values are SI
 * (m, s, kg, Pa, N, rad); the plot converts known names to display units
 * (see sj_plot_column_info). `scale`, when non-zero, replaces that
 * conversion (display = value * scale): the Lua binding passes 1 for angles
 * that are already in degrees. `label`, when not NULL, replaces the axis
 * label. The plot never keeps the pointer after the call returns. */
typedef struct SjPlotColumn {
    const char *name;
    const double *v;
    double scale;
    const char *label;
} SjPlotColumn;

/* A series: a set of columns of equal length n plus a legend label (NULL or
 * "" for none). A trajectory is one series whose columns are named
 * t, L, H, V, theta, m, M, q, rho, P, X, Y, G, heat_rate, Q, engine; an
 * `engine` column (0 off, non-zero on) shades the engine-on intervals. */
typedef enum SjPlotStyle {
    SJ_PLOT_STYLE_AUTO = 0, /* lines for series, linespoints for tables */
    SJ_PLOT_LINES,
    SJ_PLOT_POINTS,
    SJ_PLOT_LINESPOINTS
} SjPlotStyle;

/* Point markers (gnuplot point types of the same shape in every terminal). */
typedef enum SjPlotMarker {
    SJ_PLOT_MARKER_AUTO = 0, /* circle, triangle, diamond by series */
    SJ_PLOT_MARKER_CIRCLE,
    SJ_PLOT_MARKER_SQUARE,
    SJ_PLOT_MARKER_TRIANGLE,
    SJ_PLOT_MARKER_DIAMOND,
    SJ_PLOT_MARKER_DOWN,     /* a triangle pointing down */
    SJ_PLOT_MARKER_CROSS,
    SJ_PLOT_MARKER_PLUS,
    SJ_PLOT_MARKER_STAR,
    SJ_PLOT_MARKER_OPEN_CIRCLE,
    SJ_PLOT_MARKER_OPEN_SQUARE,
    SJ_PLOT_MARKER_OPEN_TRIANGLE,
    SJ_PLOT_MARKER_OPEN_DIAMOND
} SjPlotMarker;

typedef struct SjPlotSeries {
    const char *label;
    size_t n;
    int ncols;
    const SjPlotColumn *cols;
} SjPlotSeries;

/* A plain table (a sweep summary, e.g. range against V for three K): the
 * rows are split into one curve per distinct value of the column named
 * `group` (legend "K = 3.5"), or per distinct string of `group_labels`
 * (n strings, one a row), or drawn as one curve when both are NULL. The
 * rows keep their order inside each group. */
typedef struct SjPlotTable {
    size_t n;
    int ncols;
    const SjPlotColumn *cols;
    const char *group;
    const char *const *group_labels;
    const char *label; /* legend of the single curve when ungrouped */
} SjPlotTable;

/* Display conversion of a known column name: scale (SI -> display unit) and
 * the axis label (UTF-8 for the graphic terminals, ASCII for text). A dotted
 * name ("start.V", a sweep axis) not in the table takes the units of its
 * last part. Unknown names get scale 1 and the name as label. Returns 1 if
 * the name is known. */
int sj_plot_column_info(const char *name, double *scale, const char **label_utf8,
                        const char **label_ascii);

/* {==== Plot specification ====} */

typedef enum SjPlotTerm {
    SJ_PLOT_AUTO = 0, /* from the path's extension; else a window if $DISPLAY
                         is set and gnuplot has one; else text */
    SJ_PLOT_TEXT,     /* gnuplot's dumb terminal, returned as lines */
    SJ_PLOT_PNG,      /* pngcairo */
    SJ_PLOT_SVG,
    SJ_PLOT_PDF,      /* pdfcairo */
    SJ_PLOT_WINDOW,   /* qt, wxt or x11; text when there is none */
    SJ_PLOT_BRAILLE,  /* text of braille dots (U+2800-U+28FF, 2 x 4 dots a
                         cell) from gnuplot's pbm terminal, with axes, tic
                         labels, titles and legend as text: lines and cells */
    SJ_PLOT_SIXEL     /* a sixel image (gnuplot's sixelgd) of width x height
                         pixels, as the bytes to write to the terminal */
} SjPlotTerm;

typedef enum SjPlotColor {
    SJ_PLOT_MONO = 0, /* text: plain characters, no escape sequences */
    SJ_PLOT_ANSI,     /* text: 8-colour SGR escapes */
    SJ_PLOT_ANSI256,
    SJ_PLOT_ANSIRGB
} SjPlotColor;

/* A reference line at a value of a column, in the column's SI units: drawn
 * horizontally on every panel whose y is that column and vertically on every
 * panel whose x is; its label goes into the legend. E.g. {"H", 20000,
 * "H min"} draws a dashed line at 20 km on an L:H or t:H panel. */
typedef struct SjPlotRef {
    const char *column;
    double value;
    const char *label;
} SjPlotRef;

/* Axis limits: either may be left open (gnuplot's autoscale). */
typedef struct SjPlotRange {
    int has_min, has_max;
    double min, max;
} SjPlotRange;

typedef enum SjPlotKeyPos {
    SJ_PLOT_KEY_TOP_RIGHT = 0, /* inside the panel (text: on the top line) */
    SJ_PLOT_KEY_TOP_LEFT,
    SJ_PLOT_KEY_BOTTOM_RIGHT,
    SJ_PLOT_KEY_BOTTOM_LEFT,
    SJ_PLOT_KEY_BELOW          /* under the plot, outside it */
} SjPlotKeyPos;

/* Every field may be left zero (SjPlotSpec spec = {0};) for the default. */
typedef struct SjPlotSpec {
    int npanels;               /* 0: one panel "L:H" */
    const char *const *panels; /* "x:y" column pairs, e.g. "t:V" */
    int layout_cols;           /* panels per row; 0: 1 for <= 3 panels, else 2 */
    const char *title;         /* NULL: none */
    SjPlotTerm term;
    const char *path;          /* file terminals: the file to write */
    int width, height;         /* pixels (files, window; default 1200 x 800;
                                  PDF at 72 px per inch) or characters (text,
                                  default 80 x 24) */
    SjPlotColor color;         /* text terminal only */
    const char *font;          /* family, default "DejaVu Sans" */
    double font_size;          /* points; 0: from the size */
    int max_points;            /* points kept per series and panel: 0 = 2000
                                  for text/window, all for files; < 0 all */
    SjPlotStyle style;
    int no_engine;             /* 1: no engine-on shading */
    int nrefs;
    const SjPlotRef *refs;
    int no_key;                /* 1: no legend */
    int logx, logy;            /* 1: a logarithmic axis (values <= 0 are left out) */
    SjPlotRange xrange, yrange;/* axis limits, in the units the axis shows (km for H) */
    const char *xlabel, *ylabel; /* replace the axis labels of every panel */
    int grid;                  /* 0: default (files and windows on, text off),
                                  1: on, -1: off */
    SjPlotKeyPos key_pos;      /* where the legend goes */
    int points;                /* 1: markers on every line (linespoints) */
    int nseries_style;         /* entries of the two lists below */
    const SjPlotStyle *series_style;   /* per series (or table group): AUTO
                                          is the spec's style; NULL: all AUTO */
    const SjPlotMarker *series_marker; /* per series: the marker; NULL: AUTO */
    const char *const *series_color;   /* per series: "#rrggbb", NULL or ""
                                          for the palette's; NULL: all */
} SjPlotSpec;

/* One character cell of a braille plot: a Unicode code point and what it
 * shows, for the caller to colour (a TUI maps it to a colour pair). */
typedef struct SjPlotCell {
    unsigned int ch;          /* code point: braille, or a label's character */
    unsigned char color;      /* SJ_PLOT_CELL_* */
} SjPlotCell;

enum {
    SJ_PLOT_CELL_TEXT = 0,    /* labels, titles: the default colour */
    SJ_PLOT_CELL_AXIS,        /* the axes and their tic marks */
    SJ_PLOT_CELL_ENGINE,      /* the engine-on band */
    SJ_PLOT_CELL_REF,         /* reference lines */
    SJ_PLOT_CELL_SERIES       /* + i: series i (i < 6; more reuse the colours) */
};
#define SJ_PLOT_CELL_NSERIES 6

/* The colour of a cell kind: "#rrggbb" (the PNG palette) and the SGR
 * foreground code of the nearest of the 8 ANSI colours (39: default). */
const char *sj_plot_cell_rgb(int color);
int sj_plot_cell_ansi(int color);

/* 1 when braille plots can be shown: the locale (LC_ALL, LC_CTYPE or LANG,
 * the first that is set) is UTF-8 and NO_COLOR is not set. */
int sj_plot_braille_ok(void);

/* Whether to draw sixel images: SKIPJET_SIXEL=1 says yes, =0 no; else yes
 * when the terminal's answer to the primary device attributes query
 * (ESC [ c; the answer is ESC [ ? 62 ; 4 ; ... c) lists 4, sixel graphics.
 * da1 may be NULL (no answer). The query itself is the caller's. */
int sj_plot_sixel_wanted(const char *da1);

/* What a plot call produced; the pointers belong to the plotter and stay
 * valid until its next call or sj_plotter_free. */
typedef struct SjPlotResult {
    SjPlotTerm term;          /* the terminal actually used */
    int nlines;               /* text: exactly the requested height */
    const char *const *lines; /* text: NUL-terminated lines, each exactly the
                                 requested width in character cells (escape
                                 sequences only when colour was asked) */
    int ncols;                /* braille: the width in cells */
    const SjPlotCell *cells;  /* braille: nlines x ncols cells, row by row */
    const char *output;       /* raw: what gnuplot printed on stdout; sixel:
                                 the image's bytes (ESC P ... ESC \\) */
    const char *path;         /* files: the file written */
    const char *log;          /* gnuplot's warnings (stderr), "" when none */
    int zoomed;               /* window: the user's zoom was kept (one panel) */
    double range[4];          /* window: x min, x max, y min, y max shown */
} SjPlotResult;

/* {==== The plotter ====} */

typedef struct SjPlotter SjPlotter;

/* A plotter owns one gnuplot process (started on first use, restarted on the
 * next call when it died) and a private temporary folder for data files,
 * removed as soon as gnuplot has read them (a window's at the next plot, by
 * sj_plotter_free or at exit; SKIPJET_PLOT_KEEP=1 keeps them for debugging). The executable is $SKIPJET_GNUPLOT
 * if set, else "gnuplot" on PATH. NULL when out of memory. Not thread-safe:
 * use one plotter per thread. Leaves SIGPIPE's action alone: writes to
 * gnuplot block it for their duration, so a dead gnuplot is an EPIPE. */
SjPlotter *sj_plotter_new(void);
void sj_plotter_free(SjPlotter *p);

/* Draws nseries series per spec. On success fills res (may be NULL) and
 * returns SJ_OK; otherwise returns a negative code with the message in err:
 * SJ_ENOTFOUND when gnuplot is not installed (the message says how to
 * install it), SJ_EINVAL for a bad spec (unknown column, bad size...),
 * SJ_EIO for gnuplot's own error messages, a dead gnuplot or a file that
 * cannot be written. A file is written whole or not at all (a temporary name
 * in the same folder, renamed on success).
 *
 *     double t[N], H[N], eng[N];            // SI units
 *     SjPlotColumn c[] = {{"t", t}, {"H", H}, {"engine", eng}};
 *     SjPlotSeries s = {.label = "fig7", .n = N, .ncols = 3, .cols = c};
 *     const char *pan[] = {"t:H"};
 *     SjPlotSpec sp = {.npanels = 1, .panels = pan, .path = "h.png"};
 *     if (sj_plot(p, &s, 1, &sp, NULL, &err) < 0) show(err.msg);
 */
int sj_plot(SjPlotter *p, const SjPlotSeries *series, int nseries,
            const SjPlotSpec *spec, SjPlotResult *res, SjErr *err);

/* The same for a table; spec->style defaults to linespoints and the default
 * panel is the table's first two columns. */
int sj_plot_table(SjPlotter *p, const SjPlotTable *table, const SjPlotSpec *spec,
                  SjPlotResult *res, SjErr *err);

/* RAW gnuplot: sends cmds as they are (no escaping, no checks: they can do
 * anything gnuplot can, including system()), then waits for gnuplot. Its
 * stdout comes back in res->output, its first error as SJ_EIO in err. For
 * users who want gnuplot itself (sj.gnuplot in Lua). */
int sj_plotter_raw(SjPlotter *p, const char *cmds, SjPlotResult *res, SjErr *err);

/* Starts gnuplot if needed: SJ_OK if it answers, else the message of
 * sj_plot. Cheap once running. */
int sj_plotter_check(SjPlotter *p, SjErr *err);

/* 1 if gnuplot has a window terminal and $DISPLAY is set (starts gnuplot). */
int sj_plotter_has_window(SjPlotter *p);

/* The process id of the running gnuplot, or -1 (for tests). */
long sj_plotter_pid(const SjPlotter *p);

/* The commands of the last call (for debugging and tests). */
const char *sj_plotter_last_commands(const SjPlotter *p);

/* Time gnuplot may take to answer one call, ms (default 60000); after it the
 * process is killed and the call fails. */
void sj_plotter_set_timeout(SjPlotter *p, int ms);

/* {==== Pure helpers (no gnuplot) ====} */

/* Writes s as an inert gnuplot string: single-quoted, every control byte
 * (< 0x20 or 0x7f: newline, tab, escape...) replaced by a space. Inside
 * single quotes gnuplot expands nothing (no backquotes, no \ escapes, no
 * macros). A string with a ' becomes a parenthesised concatenation,
 * ('it'."'".'s'), since gnuplot 5.4 misreads doubled quotes ('''' for a
 * lone '); every place skipjet puts a string takes such an expression.
 * Like snprintf: writes at most cap bytes (NUL included) and returns the
 * length the whole quoted string needs. */
size_t sj_plot_quote(char *dst, size_t cap, const char *s);

/* Chooses at most max_points (>= 8) of n rows so that the curve y(x) keeps
 * its shape: the rows are cut into consecutive buckets and each keeps its
 * first and last row and the rows of the minimum and maximum of x and of y
 * (so apogees, perigees and the global extremes survive), plus the first
 * NaN row (so gaps survive). Writes the kept row indices, ascending, to idx
 * (room for max_points) and returns their number; n <= max_points keeps
 * all rows. */
size_t sj_plot_decimate(const double *x, const double *y, size_t n, size_t max_points,
                        size_t *idx);

/* Removes the temporary files of every plotter (also run at exit). */
void sj_plot_cleanup(void);

/* The message every plot call returns when gnuplot cannot be started. */
#define SJ_PLOT_NO_GNUPLOT_HINT \
    "install it with 'apt-get install gnuplot-nox' (Debian/Ubuntu; 'gnuplot' elsewhere)"

#endif

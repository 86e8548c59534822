/* The commands of one panel, in the order gnuplot needs them: axis
 * labels, then the plot clauses (engine shading first so the curves are
 * drawn over it, the series, the reference lines), the legend, the ranges
 * and tics, and the plot command itself. */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot_internal.h"

const char *const plot_palette[PLOT_PALETTE_N] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                  "#E69F00", "#56B4E9", "#000000", "#F0E442"};

#define BAR_H 0.035 /* engine bars of several series, fraction of the panel */

/* The plot command of a panel while it is built. */
typedef struct Clauses {
    PlotBuf cl;         /* the plot clauses */
    PlotBuf ekey;       /* the engine's legend entry, after the series' */
    int n;              /* clauses so far */
    int nkey;           /* legend entries of series and engine */
    int nref_key;       /* legend entries of reference lines */
    int any_data;
    double bottom_room; /* fraction of the panel under the data (engine bars) */
} Clauses;

/* A new plot clause. `sem` is what it draws (SJ_PLOT_CELL_*): gnuplot's pbm
 * terminal colours clauses by their order, so braille panels map colours
 * back to clauses. */
static void add_clause(Build *B, int k, Clauses *c, int sem)
{
    BraillePanel *bp = &B->bp[k];
    if (bp->nclauses < (int)sizeof bp->sem) bp->sem[bp->nclauses++] = (unsigned char)sem;
    plot_buf_puts(&c->cl, c->n++ ? ", \\\n  " : "plot ");
}

static void add_title(PlotBuf *b, const char *title)
{
    plot_buf_puts(b, " title ");
    plot_buf_quote(b, title);
    plot_buf_puts(b, " noenhanced");
}

/* gnuplot point types of the markers (filled where there is a filled one) */
static int marker_pt(SjPlotMarker m, int i)
{
    static const int pt[] = {0, 7, 5, 9, 13, 11, 2, 1, 3, 6, 4, 8, 12};
    if (m > SJ_PLOT_MARKER_AUTO && m <= SJ_PLOT_MARKER_OPEN_DIAMOND) return pt[m];
    return 7 + 2 * (i % 3);
}

/* Line style of series i: its own style, else the plot's; spec.points
 * puts markers on lines. */
static void emit_style(PlotBuf *b, const Build *B, int i)
{
    const SjPlotSpec *sp = B->sp;
    int text = B->tg->chars, own = i < sp->nseries_style;
    SjPlotStyle st = own && sp->series_style && sp->series_style[i] != SJ_PLOT_STYLE_AUTO
                         ? sp->series_style[i]
                         : B->style;
    SjPlotMarker mk = own && sp->series_marker ? sp->series_marker[i] : SJ_PLOT_MARKER_AUTO;
    if (B->sp->points && st == SJ_PLOT_LINES) st = SJ_PLOT_LINESPOINTS;
    const char *col = plot_palette[i % PLOT_PALETTE_N];
    if (own && sp->series_color && plot_is_rgb(sp->series_color[i])) col = sp->series_color[i];
    const char *with = st == SJ_PLOT_POINTS ? "points" : st == SJ_PLOT_LINESPOINTS ? "linespoints"
                                                                                  : "lines";
    plot_buf_printf(b, " with %s lc rgb '%s'", with, col);
    if (!text) plot_buf_printf(b, " lw %s", st == SJ_PLOT_POINTS ? "1" : "2");
    if (st != SJ_PLOT_LINES)
        plot_buf_printf(b, " pt %d ps %s", marker_pt(mk, i), text ? "1" : "1.5");
}

static void emit_axis_labels(Build *B, const Panel *pa, int show_xlabel)
{
    PlotBuf *b = &B->p->cmds;
    if (B->tg->term == SJ_PLOT_BRAILLE) {
        /* labels and tic labels are drawn as text around the image */
        plot_buf_puts(b, "unset arrow\nunset label\nunset object\nunset xlabel\nunset ylabel\n"
                         "set format x ''\nset format y ''\n");
        return;
    }
    plot_buf_puts(b, "unset arrow\nunset label\nunset object\nset xlabel ");
    plot_buf_quote(b, show_xlabel ? pa->x.label : "");
    plot_buf_puts(b, " noenhanced\n");
    if (B->tg->term == SJ_PLOT_TEXT) {
        /* dumb cannot rotate text: the y label goes inside the top left
         * corner, in the head room kept free below. */
        plot_buf_puts(b, "unset ylabel\nset label 1 ");
        plot_buf_quote(b, pa->y.label);
        plot_buf_puts(b, " at graph 0, graph 1 left offset 1, -1 front noenhanced\n");
    } else {
        plot_buf_puts(b, "set ylabel ");
        plot_buf_quote(b, pa->y.label);
        plot_buf_puts(b, " noenhanced\n");
    }
    plot_buf_puts(b, show_xlabel ? "set format x '% h'\n" : "set format x ''\n");
}

/* The engine's legend entry; it comes after the series' (keyentry) while
 * the shading itself is drawn first. */
static void engine_key(const Build *B, int bars, Clauses *c)
{
    if (bars) /* the swatch of the first flight's bars */
        plot_buf_printf(&c->ekey, ", \\\n  keyentry with filledcurves fs transparent solid 0.6 "
                                  "noborder lc rgb '%s' title 'engine on (bars, each in its flight colour)'",
                        plot_palette[0]);
    else if (B->tg->term == SJ_PLOT_TEXT) /* dumb draws no sample for a fill: name the mark */
        plot_buf_printf(&c->ekey, ", \\\n  keyentry with points pt 0 lc rgb '%s' "
                                  "title 'engine on: X'", ENGINE_COLOR);
    else
        plot_buf_printf(&c->ekey, ", \\\n  keyentry with filledcurves fs transparent "
                                  "solid 0.22 noborder lc rgb '%s' title 'engine on'",
                        B->ns == 1 ? ENGINE_COLOR : plot_palette[0]);
    c->nkey++;
}

/* Engine shading. One series: translucent bands over the whole height, as
 * in the paper's Fig. 8 (in text, an X band along the bottom). Several: a
 * bar per series along the bottom, in the series' colour. */
static int emit_engine(Build *B, int k, int full_key, Clauses *c, SjErr *err)
{
    const Panel *pa = &B->pan[k];
    int text = B->tg->chars;
    int nengine = 0, bars = !text && B->ns > 1;
    char path[1100];
    for (int i = 0; i < B->ns; i++) {
        const SjPlotSeries *s = &B->s[i];
        const SjPlotColumn *cx = plot_find_col(s, pa->x.name), *ce = plot_find_col(s, "engine");
        if (!cx || !ce || !cx->v || !ce->v || !plot_find_col(s, pa->y.name) || !s->n) continue;
        if (text && nengine > 0) break; /* one band in the text terminal */
        double lo = bars ? nengine * BAR_H * 1.25 : 0;
        double hi = bars ? lo + BAR_H : text ? 0.06 : 1.0;
        snprintf(path, sizeof path, "%s/e%d_%d.bin", B->p->tmp.dir, i, k);
        long ni = plot_write_engine(path, cx, ce, pa->x.scale, s->n, lo, hi, err);
        if (ni < 0) return (int)ni;
        if (ni == 0) continue;
        const char *col = B->ns == 1 ? ENGINE_COLOR : plot_palette[i % PLOT_PALETTE_N];
        add_clause(B, k, c, SJ_PLOT_CELL_ENGINE);
        plot_buf_quote(&c->cl, path);
        plot_buf_printf(&c->cl, " binary format='%%2double' using 1:2 axes x1y2 with "
                                "filledcurves y2=%g fs %s noborder lc rgb '%s'",
                        lo, text ? "solid 1" : bars ? "transparent solid 0.6" : "transparent solid 0.22",
                        col);
        plot_buf_puts(&c->cl, " notitle");
        nengine++;
    }
    if (nengine) plot_buf_puts(&B->p->cmds, "set y2range [0:1]\nunset y2tics\n");
    /* The bars sit in a strip at the bottom of the data area (y2 is the
     * panel's height, 0 to 1): they never extend the data's axes. */
    if (nengine && full_key && !B->sp->no_key) engine_key(B, bars, c);
    return SJ_OK;
}

static int emit_series(Build *B, int k, int full_key, Clauses *c, SjErr *err)
{
    const Panel *pa = &B->pan[k];
    char path[1100];
    for (int i = 0; i < B->ns; i++) {
        const SjPlotSeries *s = &B->s[i];
        const SjPlotColumn *cx = plot_find_col(s, pa->x.name), *cy = plot_find_col(s, pa->y.name);
        if (!cx || !cy || !s->n) continue;
        if (!cx->v || !cy->v)
            return sj_err(err, SJ_EINVAL, "plot: column '%s' of series %d has no data",
                          cx->v ? cy->name : cx->name, i + 1);
        snprintf(path, sizeof path, "%s/d%d_%d.bin", B->p->tmp.dir, i, k);
        double sx = cx->scale ? cx->scale : pa->x.scale, sy = cy->scale ? cy->scale : pa->y.scale;
        long nw = plot_is_track(pa) ? plot_write_track(path, cx, cy, NULL, sx, sy, s->n, B->max_points, err)
                                    : plot_write_xy(path, cx, cy, sx, sy, s->n, B->max_points, err);
        if (nw < 0) return (int)nw;
        c->any_data = 1;
        add_clause(B, k, c, SJ_PLOT_CELL_SERIES + i % SJ_PLOT_CELL_NSERIES);
        plot_buf_quote(&c->cl, path);
        plot_buf_puts(&c->cl, " binary format='%2double' using 1:2");
        emit_style(&c->cl, B, i);
        if (full_key && !B->sp->no_key && plot_has_label(s)) {
            add_title(&c->cl, s->label);
            c->nkey++;
        } else {
            plot_buf_puts(&c->cl, " notitle");
        }
    }
    return SJ_OK;
}

/* One clause of a ground track's marks: the file of series i, drawn
 * `with`, with a legend entry `title` on the first series of the first
 * panel. */
static void track_clause(Build *B, int k, Clauses *c, const char *path, int sem, const char *with,
                         const char *title, int keyed)
{
    add_clause(B, k, c, sem);
    plot_buf_quote(&c->cl, path);
    plot_buf_printf(&c->cl, " binary format='%%2double' using 1:2 with %s", with);
    if (keyed && !B->sp->no_key) {
        add_title(&c->cl, title);
        c->nkey++;
    } else {
        plot_buf_puts(&c->cl, " notitle");
    }
}

/* A ground track's marks over its line: the burns in the engine's colour
 * (unless the engine is off the plot), the start and the end. */
static int emit_track_marks(Build *B, int k, int full_key, Clauses *c, SjErr *err)
{
    const Panel *pa = &B->pan[k];
    int text = B->tg->chars, burns_keyed = 0;
    char path[1100], with[160];
    for (int i = 0; i < B->ns; i++) {
        const SjPlotSeries *s = &B->s[i];
        const SjPlotColumn *cx = plot_find_col(s, pa->x.name), *cy = plot_find_col(s, pa->y.name);
        const SjPlotColumn *ce = plot_find_col(s, "engine");
        if (!cx || !cy || !cx->v || !cy->v || !s->n) continue;
        double sx = cx->scale ? cx->scale : pa->x.scale, sy = cy->scale ? cy->scale : pa->y.scale;
        if (ce && ce->v && !B->sp->no_engine) {
            snprintf(path, sizeof path, "%s/b%d_%d.bin", B->p->tmp.dir, i, k);
            long nb = plot_write_track(path, cx, cy, ce, sx, sy, s->n, 0, err);
            if (nb < 0) return (int)nb;
            snprintf(with, sizeof with, "lines lc rgb '%s' lw %s", ENGINE_COLOR, text ? "1" : "5");
            if (nb > 0) track_clause(B, k, c, path, SJ_PLOT_CELL_ENGINE, with, "burns", full_key && !burns_keyed++);
        }
        static const char *const what[2] = {"start", "end"};
        for (int e = 0; e < 2; e++) {
            snprintf(path, sizeof path, "%s/%c%d_%d.bin", B->p->tmp.dir, what[e][0], i, k);
            long np = plot_write_point(path, cx, cy, sx, sy, e ? s->n - 1 : 0, err);
            if (np < 0) return (int)np;
            snprintf(with, sizeof with, "points pt %d ps %s lc rgb '%s'", e ? 5 : 7, text ? "1" : "2",
                     e ? REF_COLOR : plot_palette[i % PLOT_PALETTE_N]);
            track_clause(B, k, c, path, SJ_PLOT_CELL_REF, with, what[e], full_key && i == 0);
        }
    }
    return SJ_OK;
}

/* Reference lines: horizontal ones as constant functions (autoscale keeps
 * them in view), vertical ones as arrows with a legend entry. */
static void emit_refs(Build *B, int k, Clauses *c)
{
    const Panel *pa = &B->pan[k];
    PlotBuf *b = &B->p->cmds;
    for (int r = 0; r < B->sp->nrefs; r++) {
        const SjPlotRef *rf = &B->sp->refs[r];
        if (!rf->column || !isfinite(rf->value)) continue;
        int hor = strcmp(rf->column, pa->y.name) == 0;
        int ver = strcmp(rf->column, pa->x.name) == 0;
        if (!hor && !ver) continue;
        add_clause(B, k, c, SJ_PLOT_CELL_REF);
        if (hor) {
            plot_buf_num(&c->cl, rf->value * pa->y.scale);
        } else {
            plot_buf_puts(b, "set arrow from first ");
            plot_buf_num(b, rf->value * pa->x.scale);
            plot_buf_puts(b, ", graph 0 to first ");
            plot_buf_num(b, rf->value * pa->x.scale);
            plot_buf_printf(b, ", graph 1 nohead dt 2 lw 1.5 lc rgb '%s' front\n", REF_COLOR);
            plot_buf_puts(&c->cl, "NaN");
        }
        plot_buf_printf(&c->cl, " with lines dt 2 lw %s lc rgb '%s'",
                        B->tg->chars ? "1" : "1.5", REF_COLOR);
        if (!B->sp->no_key && rf->label && rf->label[0]) {
            add_title(&c->cl, rf->label);
            c->nref_key++;
        } else {
            plot_buf_puts(&c->cl, " notitle");
        }
    }
}

/* Where the legend goes: text, inside top right on one line; several
 * graphic panels, the first panel's legend in the top margin (the others
 * list their reference lines inside); one panel, inside top right, with
 * head room above the data so it covers no curve. Returns 1 when it is in
 * the top margin. */
static int emit_key(Build *B, int full_key, int nkey)
{
    static const char *const where[] = {"inside top right", "inside top left",
                                        "inside bottom right", "inside bottom left",
                                        "below center"};
    PlotBuf *b = &B->p->cmds;
    int top = B->key_top && full_key;
    SjPlotKeyPos pos = B->sp->key_pos;
    const char *at = where[pos >= SJ_PLOT_KEY_TOP_RIGHT && pos <= SJ_PLOT_KEY_BELOW ? pos : 0];
    if (nkey == 0 || B->tg->term == SJ_PLOT_BRAILLE) { /* braille: a text line */
        plot_buf_puts(b, "unset key\n");
    } else if (B->tg->term == SJ_PLOT_TEXT) {
        plot_buf_printf(b, "set key %s horizontal noenhanced\n", at);
    } else if (top) {
        plot_buf_printf(b, "set key at screen 0.5, screen %.4f center center horizontal "
                           "maxrows %d samplen 2.5 width 2 noenhanced\n", B->key_y,
                        B->key_rows > 2 ? B->key_rows : 2);
    } else {
        plot_buf_printf(b, "set key %s%s opaque box lc rgb '#bbbbbb' samplen 2.5 "
                           "spacing 1.1 noenhanced\n", at, pos == SJ_PLOT_KEY_BELOW ? " horizontal" : "");
    }
    return top;
}

/* "[lo:hi]" of an axis: the user's limits where given, else * (or 0 for
 * a minimum that is zero but for rounding). */
static void emit_range(PlotBuf *b, const char *axis, const SjPlotRange *r, int snap0)
{
    plot_buf_printf(b, "set %srange [", axis);
    if (r->has_min) plot_buf_num(b, r->min);
    else plot_buf_puts(b, snap0 ? "0" : "*");
    plot_buf_puts(b, ":");
    if (r->has_max) plot_buf_num(b, r->max);
    else plot_buf_puts(b, "*");
    plot_buf_puts(b, "]\n");
}

/* Offsets for the legend and the engine bars, the y range, and tic steps
 * for the size of the panel (gnuplot picks them from the range alone,
 * which crowds small panels with labels). */
static void emit_ranges(Build *B, int k, int nkey, int key_top, double bottom_room)
{
    PlotBuf *b = &B->p->cmds;
    const SjPlotSpec *sp = B->sp;
    int text = B->tg->chars;
    /* room for the legend inside the panel, above the data or below it */
    double room = B->tg->term == SJ_PLOT_BRAILLE ? 0.03
                  : text                      ? 0.15
                  : nkey && !key_top          ? 0.06 + 0.06 * nkey
                                              : 0.0;
    int key_low = sp->key_pos == SJ_PLOT_KEY_BOTTOM_LEFT || sp->key_pos == SJ_PLOT_KEY_BOTTOM_RIGHT;
    if (sp->key_pos == SJ_PLOT_KEY_BELOW && B->tg->term != SJ_PLOT_BRAILLE) room = 0;
    double head = key_low ? 0 : room, foot = bottom_room + (key_low ? room : 0);
    /* Tables: the end points are markers, keep them off the axes. */
    double side = B->style != SJ_PLOT_LINES && !text ? 0.03 : 0.0;
    plot_buf_printf(b, "set offsets graph %.2f, graph %.2f, graph %.3f, graph %.3f\n", side, side,
                    head, foot);
    double xlo, xhi, ylo, yhi;
    plot_data_range(B, k, &xlo, &xhi, &ylo, &yhi);
    if (sp->xrange.has_min) xlo = sp->xrange.min;
    if (sp->xrange.has_max) xhi = sp->xrange.max;
    if (sp->yrange.has_min) ylo = sp->yrange.min;
    if (sp->yrange.has_max) yhi = sp->yrange.max;
    double ystep = plot_tic_step((yhi - ylo) * (1 + head + foot), B->ph / 3.0);
    double xstep = plot_tic_step((xhi - xlo) * (1 + 2 * side), B->pw / (text ? 9.0 : 12.0));
    /* A value that is zero but for rounding (H = -5e-8 m at impact) would
     * make gnuplot extend the axis by a whole tic: start the axis at 0. */
    int ysnap = !sp->logy && ylo < 0 && -ylo < 1e-6 * (yhi - ylo);
    /* a log axis takes gnuplot's powers of ten, not a linear step */
    if (sp->logx) plot_buf_puts(b, "set logscale x\n"), xstep = 0;
    if (sp->logy) plot_buf_puts(b, "set logscale y\n"), ystep = 0;
    emit_range(b, "y", &sp->yrange, ysnap);
    if (sp->xrange.has_min || sp->xrange.has_max) emit_range(b, "x", &sp->xrange, 0);
    if (ystep > 0) plot_buf_printf(b, "set ytics %.10g\n", ystep);
    else plot_buf_puts(b, "set ytics autofreq\n");
    if (xstep > 0) plot_buf_printf(b, "set xtics %.10g\n", xstep);
    else plot_buf_puts(b, "set xtics autofreq\n");
    B->bp[k].xstep = xstep;
    B->bp[k].ystep = ystep;
}

int plot_emit_panel(Build *B, int k, int full_key, int show_xlabel, SjErr *err)
{
    PlotBuf *b = &B->p->cmds;
    Clauses c = {0};
    emit_axis_labels(B, &B->pan[k], show_xlabel);
    /* a ground track marks its burns along it: no bands over longitude */
    int track = plot_is_track(&B->pan[k]);
    int rc = B->sp->no_engine || track ? SJ_OK : emit_engine(B, k, full_key, &c, err);
    if (rc == SJ_OK) rc = emit_series(B, k, full_key, &c, err);
    if (rc == SJ_OK && track && c.any_data) rc = emit_track_marks(B, k, full_key, &c, err);
    if (rc < 0) goto out;
    if (c.ekey.len && c.n) plot_buf_add(&c.cl, c.ekey.s, c.ekey.len);
    emit_refs(B, k, &c);
    if (!c.any_data) {
        plot_buf_puts(b, "unset key\nset label 'no data' at graph 0.5, graph 0.5 center\n"
                         "plot [0:1] [0:1] NaN notitle\n");
        goto out;
    }
    int nkey = c.nkey + c.nref_key;
    int top = emit_key(B, full_key, nkey);
    emit_ranges(B, k, nkey, top, c.bottom_room);
    plot_zoom_apply(B);
    if (c.cl.oom || c.ekey.oom) {
        rc = sj_err(err, SJ_ENOMEM, "plot: out of memory");
        goto out;
    }
    plot_buf_add(b, c.cl.s, c.cl.len);
    plot_buf_puts(b, "\n");
out:
    plot_buf_free(&c.cl);
    plot_buf_free(&c.ekey);
    return rc;
}

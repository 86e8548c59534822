/* The page: the settings every plot starts from, then one panel, or a
 * multiplot grid whose fixed margins line the panels' axes up (sharing the
 * x axis when one column of panels has the same x, as in the paper's
 * Fig. 8) and keep room for the legend in the top margin. */
#define _GNU_SOURCE
#include <stdio.h>
#include <string.h>

#include "plot_internal.h"

/* Leaves whatever state a failed or raw batch left (a half-done multiplot,
 * an open output file, odd settings), then the terminal and the look. */
static void emit_page_setup(Build *B)
{
    PlotBuf *b = &B->p->cmds;
    plot_buf_puts(b, "unset multiplot\nset output\nreset\nset encoding utf8\n");
    plot_emit_term(b, B->tg, B->sp);
    plot_buf_puts(b, "set autoscale xfix\nset key noautotitle\n");
    if (B->tg->term == SJ_PLOT_TEXT) {
        plot_buf_puts(b, "set tics nomirror\n");
        if (B->sp->grid > 0) plot_buf_puts(b, "set grid\n");
    } else {
        plot_buf_puts(b, "set tics out nomirror\nset border 3 lw 1.2\n");
        if (B->sp->grid >= 0) plot_buf_puts(b, "set grid lc rgb '#e0e0e0' lw 1 dt 1\n");
    }
}

/* " title '...' font ',16.8' noenhanced" (font only for graphic terminals) */
static void emit_title(Build *B, const char *prefix)
{
    PlotBuf *b = &B->p->cmds;
    plot_buf_puts(b, prefix);
    plot_buf_quote(b, B->sp->title);
    if (B->tg->term != SJ_PLOT_TEXT) {
        char title_font[32];
        snprintf(title_font, sizeof title_font, ",%.1f", B->tg->fs * 1.2);
        plot_buf_puts(b, " font ");
        plot_buf_quote(b, title_font);
    }
    plot_buf_puts(b, " noenhanced");
}

static int has_title(const Build *B)
{
    return B->sp->title && B->sp->title[0];
}

static int single_panel(Build *B, SjErr *err)
{
    PlotBuf *b = &B->p->cmds;
    const Target *tg = B->tg;
    int text = tg->term == SJ_PLOT_TEXT, titled = has_title(B);
    if (titled) {
        emit_title(B, "set title ");
        plot_buf_puts(b, "\n");
    }
    if (!text) plot_buf_puts(b, "set rmargin 4\n"); /* room for the last x tic label */
    /* the plot area in character cells, roughly */
    if (text) {
        B->pw = tg->w - 14;
        B->ph = tg->h - 4 - (titled ? 1 : 0);
    } else {
        B->pw = tg->w / (0.62 * tg->fs) - 16;
        B->ph = tg->h / (1.55 * tg->fs) - 4.5 - (titled ? 1.5 : 0);
    }
    return plot_emit_panel(B, 0, 1, 1, err);
}

/* The legend entries of the first panel (series, engine, its reference
 * lines): in a multiplot they go on one or two lines in the top margin. */
static int first_panel_entries(const Build *B, int *widest)
{
    const SjPlotSpec *sp = B->sp;
    *widest = 0;
    if (sp->no_key) return 0;
    int entries = 0, engine = 0;
    for (int i = 0; i < B->ns; i++) {
        if (plot_has_label(&B->s[i])) {
            entries++;
            int w = (int)strlen(B->s[i].label);
            if (w > *widest) *widest = w;
        }
        if (!sp->no_engine && plot_find_col(&B->s[i], "engine")) engine = 1;
    }
    entries += engine;
    for (int r = 0; r < sp->nrefs; r++)
        if (sp->refs[r].column && sp->refs[r].label && sp->refs[r].label[0] &&
            (strcmp(sp->refs[r].column, B->pan[0].x.name) == 0 ||
             strcmp(sp->refs[r].column, B->pan[0].y.name) == 0))
            entries++;
    return entries;
}

/* Fixed page margins, in character cells for text and estimated from the
 * font size otherwise, so that the panels' axes line up. */
static void multiplot_margins(Build *B, int rows, int cols, int shared, double m[6])
{
    const Target *tg = B->tg;
    int text = tg->term == SJ_PLOT_TEXT, titled = has_title(B);
    double chx, chy; /* one character, as a fraction of the page */
    if (text) {
        chx = 1.0 / tg->w;
        chy = 1.0 / tg->h;
    } else {
        chx = 0.62 * tg->fs / tg->w;
        chy = 1.55 * tg->fs / tg->h;
    }
    int widest;
    int entries = first_panel_entries(B, &widest);
    /* gnuplot packs a horizontal legend into as many columns as fit; keep
     * room for two rows when there are more than two entries, more when
     * long labels leave fewer columns (an entry: its label, the sample and
     * gaps, about 8 characters). */
    int key_rows = entries == 0 ? 0 : entries <= 2 ? 1 : 2;
    int fit = (int)(1.0 / chx / (widest * 1.3 + 8));
    if (entries && fit >= 1 && (entries + fit - 1) / fit > key_rows) key_rows = (entries + fit - 1) / fit;
    if (key_rows > 8) key_rows = 8;
    B->key_rows = key_rows;
    double rm = 1.0 - (text ? 3 : 4) * chx;
    double bm = (text ? 3 : 3.6) * chy;
    double tm = 1.0 - (titled ? (text ? 2 : 2.4) : (text ? 1 : 0.8)) * chy;
    if (!text && key_rows) {
        B->key_top = 1;
        B->key_y = tm - 0.6 * chy * key_rows;
        tm -= (0.5 + 1.1 * key_rows) * chy;
    }
    double vs = shared ? (text ? 1.4 : 1.5) * chy : (text ? 2 : 3.8) * chy;
    B->ph = ((tm - bm) - (rows - 1) * vs) / rows / chy;
    /* The left margin holds the widest tic labels and the y label; gnuplot
     * places the label from its own (generous) estimate of their width, so
     * too small a margin pushes the label off the page. */
    int tw = 3;
    for (int k = 0; k < B->npan; k++) {
        int w = plot_ytic_chars(B, k);
        if (w > tw) tw = w;
    }
    double lm = text ? (tw + 3 > 10 ? tw + 3 : 10) * chx : (tw * 1.4 + 8.5) * chx;
    double hs = text ? (tw + 5 > 12 ? tw + 5 : 12) * chx : (tw * 1.4 + 11) * chx;
    B->pw = ((rm - lm) - (cols - 1) * hs) / cols / chx;
    m[0] = lm, m[1] = rm, m[2] = bm, m[3] = tm, m[4] = hs, m[5] = vs;
}

int plot_grid(const Build *B, int *rows, int *cols)
{
    int n = B->npan;
    int c = B->sp->layout_cols > 0 ? B->sp->layout_cols : n <= 3 ? 1 : 2;
    if (c > n) c = n;
    *cols = c;
    *rows = (n + c - 1) / c;
    int shared = c == 1 && n > 1;
    for (int k = 1; k < n && shared; k++)
        if (strcmp(B->pan[k].x.name, B->pan[0].x.name) != 0) shared = 0;
    return shared;
}

static int multiplot(Build *B, SjErr *err)
{
    PlotBuf *b = &B->p->cmds;
    int n = B->npan;
    int rows, cols;
    /* a shared x axis: its labels only under the last panel */
    int shared = plot_grid(B, &rows, &cols);
    double m[6];
    multiplot_margins(B, rows, cols, shared, m);
    plot_buf_printf(b, "set multiplot layout %d,%d rowsfirst margins %.4f,%.4f,%.4f,%.4f "
                       "spacing %.4f,%.4f",
                    rows, cols, m[0], m[1], m[2], m[3], m[4], m[5]);
    if (has_title(B)) emit_title(B, " title ");
    plot_buf_puts(b, "\n");
    for (int k = 0; k < n; k++) {
        int last_row = k / cols == rows - 1 || k + cols >= n;
        int rc = plot_emit_panel(B, k, k == 0, !shared || last_row, err);
        if (rc < 0) return rc;
    }
    plot_buf_puts(b, "unset multiplot\n");
    return SJ_OK;
}

int plot_build(Build *B, SjErr *err)
{
    emit_page_setup(B);
    plot_zoom_begin(B);
    int rc = B->npan == 1 ? single_panel(B, err) : multiplot(B, err);
    if (rc == SJ_OK) plot_zoom_end(B);
    return rc;
}

/* Which gnuplot terminal a plot goes to, at what size and font, and the
 * `set term` command for it. */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "plot_internal.h"

int plot_is_file_term(SjPlotTerm t)
{
    return t == SJ_PLOT_PNG || t == SJ_PLOT_SVG || t == SJ_PLOT_PDF;
}

static SjPlotTerm term_from_ext(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash)) return SJ_PLOT_AUTO;
    if (strcasecmp(dot, ".png") == 0) return SJ_PLOT_PNG;
    if (strcasecmp(dot, ".svg") == 0) return SJ_PLOT_SVG;
    if (strcasecmp(dot, ".pdf") == 0) return SJ_PLOT_PDF;
    return SJ_PLOT_AUTO;
}

/* A local display (":N" or ":N.S") must have its socket: a stale $DISPLAY
 * gives text, not a window that fails. Others are taken on trust. */
static int display_reachable(const char *d)
{
    if (d[0] != ':') return 1;
    char path[64];
    snprintf(path, sizeof path, "/tmp/.X11-unix/X%d", atoi(d + 1));
    return access(path, F_OK) == 0;
}

const char *plot_window_term(GpProc *gp)
{
    const char *d = getenv("DISPLAY");
    if (!d || !*d || !display_reachable(d)) return NULL;
    if (gp_ensure(gp, NULL) < 0) return NULL;
    static const char *const wins[] = {"qt", "wxt", "x11"};
    for (int i = 0; i < 3; i++)
        if (gp_has_terminal(gp, wins[i])) return wins[i];
    return NULL;
}

static int text_size(const SjPlotSpec *sp, Target *tg, SjErr *err)
{
    tg->w = sp->width > 0 ? sp->width : 80;
    tg->h = sp->height > 0 ? sp->height : 24;
    if (tg->w < 10 || tg->w > 4000)
        return sj_err(err, SJ_EINVAL, "plot.text.w: must be 10 to 4000 characters (got %d)",
                      tg->w);
    if (tg->h < 4 || tg->h > 2000)
        return sj_err(err, SJ_EINVAL, "plot.text.h: must be 4 to 2000 lines (got %d)", tg->h);
    return SJ_OK;
}

static int graphic_size(const SjPlotSpec *sp, Target *tg, SjErr *err)
{
    int dw = tg->term == SJ_PLOT_WINDOW ? 960 : 1200;
    int dh = tg->term == SJ_PLOT_WINDOW ? 640 : 800;
    tg->w = sp->width > 0 ? sp->width : dw;
    tg->h = sp->height > 0 ? sp->height : dh;
    if (tg->w < 50 || tg->w > 20000 || tg->h < 50 || tg->h > 20000)
        return sj_err(err, SJ_EINVAL,
                      "plot.size: width and height must be 50 to 20000 pixels (got %d x %d)",
                      tg->w, tg->h);
    /* 14 pt at 1200 x 800, growing with the square root of the area. */
    tg->fs = sp->font_size > 0 ? sp->font_size
                               : 14.0 * sqrt((double)tg->w * tg->h / (1200.0 * 800.0));
    if (sp->font_size <= 0 && tg->fs < 8) tg->fs = 8;
    tg->font = sp->font && *sp->font ? sp->font : DEFAULT_FONT;
    return SJ_OK;
}

int plot_choose_target(GpProc *gp, const SjPlotSpec *sp, Target *tg, SjErr *err)
{
    memset(tg, 0, sizeof *tg);
    tg->term = sp->term;
    if (tg->term == SJ_PLOT_AUTO && sp->path) {
        tg->term = term_from_ext(sp->path);
        if (tg->term == SJ_PLOT_AUTO)
            return sj_err(err, SJ_EINVAL,
                          "plot.path: cannot tell the format of '%.120s' from its extension "
                          "(use .png, .svg or .pdf, or choose the terminal)", sp->path);
    }
    if (plot_is_file_term(tg->term) && (!sp->path || !*sp->path))
        return sj_err(err, SJ_EINVAL, "plot.path: a file name is needed for %s output",
                      tg->term == SJ_PLOT_PNG ? "PNG" : tg->term == SJ_PLOT_SVG ? "SVG" : "PDF");
    if (tg->term < SJ_PLOT_AUTO || tg->term > SJ_PLOT_SIXEL)
        return sj_err(err, SJ_EINVAL, "plot.term: unknown terminal %d", (int)tg->term);
    if (tg->term == SJ_PLOT_AUTO || tg->term == SJ_PLOT_WINDOW) {
        tg->win = plot_window_term(gp);
        tg->term = tg->win ? SJ_PLOT_WINDOW : SJ_PLOT_TEXT;
    }
    tg->chars = tg->term == SJ_PLOT_TEXT || tg->term == SJ_PLOT_BRAILLE;
    int rc = tg->chars ? text_size(sp, tg, err) : graphic_size(sp, tg, err);
    if (rc < 0) return rc;
    if (sp->width < 0 || sp->height < 0)
        return sj_err(err, SJ_EINVAL, "plot.size: must be positive (got %d x %d)", sp->width,
                      sp->height);
    return SJ_OK;
}

void plot_emit_term(PlotBuf *b, const Target *tg, const SjPlotSpec *sp)
{
    switch (tg->term) {
    case SJ_PLOT_TEXT: {
        static const char *const modes[] = {"mono", "ansi", "ansi256", "ansirgb"};
        int c = sp->color >= SJ_PLOT_MONO && sp->color <= SJ_PLOT_ANSIRGB ? (int)sp->color : 0;
        plot_buf_printf(b, "set term dumb size %d,%d %s feed noenhanced\nset output\n", tg->w,
                        tg->h, modes[c]);
        break;
    }
    case SJ_PLOT_PNG:
        plot_buf_printf(b, "set term pngcairo size %d,%d noenhanced color linewidth 1 font ",
                        tg->w, tg->h);
        break;
    case SJ_PLOT_SVG:
        plot_buf_printf(b, "set term svg size %d,%d noenhanced linewidth 1 background "
                           "rgb 'white' font ", tg->w, tg->h);
        break;
    case SJ_PLOT_PDF:
        /* 150 px per inch; font and lines scaled so the page looks like the
         * PNG of the same size (pdfcairo's own defaults halve both). */
        plot_buf_printf(b, "set term pdfcairo size %.3fin,%.3fin noenhanced color fontscale 1 "
                           "linewidth %.3f font ", tg->w / 150.0, tg->h / 150.0, 72.0 / 150.0 * 2);
        break;
    case SJ_PLOT_SIXEL: /* to stdout, read back as the result */
        plot_buf_printf(b, "set term sixelgd size %d,%d truecolor noenhanced font ", tg->w, tg->h);
        break;
    case SJ_PLOT_WINDOW:
        if (strcmp(tg->win, "x11") == 0)
            plot_buf_printf(b, "set term x11 0 noraise persist noenhanced size %d,%d", tg->w, tg->h);
        else
            plot_buf_printf(b, "set term %s 0 noraise persist noenhanced size %d,%d font ",
                            tg->win, tg->w, tg->h);
        break;
    default: break;
    }
    if (plot_is_file_term(tg->term) || tg->term == SJ_PLOT_SIXEL ||
        (tg->term == SJ_PLOT_WINDOW && strcmp(tg->win, "x11") != 0)) {
        char f[200];
        double fs = tg->term == SJ_PLOT_PDF ? tg->fs * 72.0 / 150.0 : tg->fs;
        snprintf(f, sizeof f, "%s,%.1f", tg->font, fs);
        plot_buf_quote(b, f);
    }
    if (tg->term != SJ_PLOT_TEXT) plot_buf_puts(b, "\n");
    if (tg->term == SJ_PLOT_SIXEL) plot_buf_puts(b, "set output\n");
    if (plot_is_file_term(tg->term)) {
        plot_buf_puts(b, "set output ");
        plot_buf_quote(b, tg->tmp);
        plot_buf_puts(b, "\n");
    }
}

/* A window keeps the user's zoom across replots. Every batch starts with
 * `reset`, which would throw a mouse zoom away, so the window's gnuplot
 * remembers (in variables of its own, which `reset` keeps) the ranges it
 * showed after the last batch (_sj_p*) and the x range of the last whole
 * view (_sj_a*). At the next batch, ranges that differ from _sj_p* mean
 * the mouse moved the view: a zoom, unless they cover the whole view's x
 * range again (`u` or `a` in the window, or a zoom out), which goes back
 * to autoscaling. A zoom is kept for one panel with the same axes only
 * (gnuplot does not zoom a multiplot); the batch prints the state on a
 * line of its own (plot_zoom_take reads it). */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

#define ZOOM_TAG "__sjzoom "

static int zooms(const Build *B)
{
    return B->tg->term == SJ_PLOT_WINDOW;
}

/* what the zoom belongs to: the panel's axes */
static void emit_axes_key(Build *B)
{
    char key[160];
    snprintf(key, sizeof key, "%s %s", B->pan[0].x.name, B->pan[0].y.name);
    plot_buf_puts(&B->p->cmds, "_sj_key = ");
    plot_buf_quote(&B->p->cmds, B->npan == 1 ? key : "");
    plot_buf_puts(&B->p->cmds, "\n");
}

void plot_zoom_begin(Build *B)
{
    if (!zooms(B)) return;
    PlotBuf *b = &B->p->cmds;
    plot_buf_puts(b, "if (!exists('_sj_zoom')) _sj_zoom = 0; _sj_oldkey = ''\n"
                     "if (exists('_sj_key')) _sj_oldkey = _sj_key\n"
                     "if (exists('_sj_px0') && (GPVAL_X_MIN != _sj_px0 || GPVAL_X_MAX != _sj_px1 || "
                     "GPVAL_Y_MIN != _sj_py0 || GPVAL_Y_MAX != _sj_py1)) { "
                     "_sj_tol = 1e-9 * abs(_sj_ax1 - _sj_ax0); "
                     "_sj_zoom = !(GPVAL_X_MIN <= _sj_ax0 + _sj_tol && GPVAL_X_MAX >= _sj_ax1 - _sj_tol); "
                     "_sj_zx0 = GPVAL_X_MIN; _sj_zx1 = GPVAL_X_MAX; "
                     "_sj_zy0 = GPVAL_Y_MIN; _sj_zy1 = GPVAL_Y_MAX }\n");
    emit_axes_key(B);
    /* a multiplot, or other axes than the zoomed ones: no zoom */
    plot_buf_puts(b, "if (_sj_key ne _sj_oldkey || _sj_key eq '') _sj_zoom = 0\n");
}

void plot_zoom_apply(Build *B)
{
    if (!zooms(B) || B->npan != 1) return;
    plot_buf_puts(&B->p->cmds, "if (_sj_zoom) { set xrange [_sj_zx0:_sj_zx1]; set yrange [_sj_zy0:_sj_zy1] }\n");
}

void plot_zoom_end(Build *B)
{
    if (!zooms(B)) return;
    plot_buf_puts(&B->p->cmds,
                  "_sj_px0 = GPVAL_X_MIN; _sj_px1 = GPVAL_X_MAX; _sj_py0 = GPVAL_Y_MIN; _sj_py1 = GPVAL_Y_MAX\n"
                  "if (!_sj_zoom) { _sj_ax0 = GPVAL_X_MIN; _sj_ax1 = GPVAL_X_MAX }\n"
                  "print sprintf('" ZOOM_TAG "%d %.17g %.17g %.17g %.17g', _sj_zoom, "
                  "GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX)\n");
}

void plot_zoom_take(const char *out, SjPlotResult *res)
{
    const char *z = strstr(out ? out : "", ZOOM_TAG);
    if (!z) return;
    int on = 0;
    double r[4];
    if (sscanf(z + strlen(ZOOM_TAG), "%d %lf %lf %lf %lf", &on, &r[0], &r[1], &r[2], &r[3]) != 5) return;
    res->zoomed = on != 0;
    memcpy(res->range, r, sizeof r);
}

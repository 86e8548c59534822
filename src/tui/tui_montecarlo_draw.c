/* The Monte Carlo's panel (see tui_montecarlo.h), in the place of the
 * results: the counts, the range's mean, sd and percentiles from the batch
 * engine's statistics, and a histogram of the ranges in block characters
 * (eighths of a cell in a UTF-8 terminal, # otherwise). */
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "tui_draw.h"
#include "tui_montecarlo.h"
#include "tui_term.h"

#define A(pair, plain) ((attr_t)tui_attr(t, pair, plain))

static void title(Tui *t, TuiBox b, const TuiMcView *v)
{
    move(b.y, b.x);
    for (int i = 0; i < b.w; i++) addch(ACS_HLINE);
    const char *what = v->state == MC_RUNNING ? "running: Esc stops"
                       : v->stopped           ? "stopped: Esc closes"
                                              : "done: Esc closes";
    char buf[160];
    snprintf(buf, sizeof buf, " Monte Carlo (%s) ", what);
    tui_put_clip(b.y, b.x + 1, b.w - 2, A(C_OK, A_BOLD) | A_BOLD, buf);
}

/* the counts, then the engine's mean, sd and percentiles of the range */
static void figures(Tui *t, TuiBox b, const TuiMcView *v)
{
    char buf[256];
    snprintf(buf, sizeof buf, "samples %ld/%ld  failed %ld  %.1f s", v->done, v->n, v->failed, v->elapsed);
    tui_put_clip(b.y + 1, b.x + 1, b.w - 1, A(C_OK, A_BOLD) | A_BOLD, buf);
    const SjOutputStats *r = &v->range;
    if (b.h < 3) return;
    if (!v->have_stats) {
        tui_put_clip(b.y + 2, b.x + 1, b.w - 1, A(C_DIM, A_DIM), "range: no sample flown yet");
        return;
    }
    snprintf(buf, sizeof buf, "range mean %.1f km  sd %.1f km", r->mean / 1e3, r->sd / 1e3);
    tui_put_clip(b.y + 2, b.x + 1, b.w - 1, A_BOLD, buf);
    if (b.h < 4) return;
    snprintf(buf, sizeof buf, "p5 %.1f  p50 %.1f  p95 %.1f km", r->pct[1] / 1e3, r->pct[2] / 1e3, r->pct[3] / 1e3);
    tui_put_clip(b.y + 3, b.x + 1, b.w - 1, A_BOLD, buf);
}

/* the bins as columns of rows cells from row y up, one column a bin */
static void histogram(Tui *t, int y, int x, int rows, const TuiMcView *v)
{
    static const char *const eighth[8] = {" ", "\u2581", "\u2582", "\u2583", "\u2584", "\u2585", "\u2586", "\u2587"};
    long max = 0;
    for (int k = 0; k < v->nbins; k++)
        if (v->bins[k] > max) max = v->bins[k];
    if (!max) return;
    attr_t a = A(C_CURVE1, A_BOLD);
    attron(a);
    for (int k = 0; k < v->nbins; k++) {
        long h8 = (v->bins[k] * rows * 8 + max - 1) / max; /* eighths of a cell, at least one for a count */
        for (int row = 0; row < rows; row++) {
            long left = h8 - row * 8L;
            if (left <= 0) break;
            if (!t->braille) mvaddch(y - row, x + k, '#');
            else mvaddstr(y - row, x + k, left >= 8 ? "\u2588" : eighth[left]);
        }
    }
    attroff(a);
}

int tui_mc_draw(Tui *t, TuiBox b)
{
    if (b.h <= 0 || tui_mc_state(t->mc) == MC_IDLE) return 0;
    TuiMcView v;
    tui_mc_view(t->mc, b.w - 2, &v);
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, b.x, ' ', b.w);
    title(t, b, &v);
    if (b.h >= 2) figures(t, b, &v);
    int rows = b.h - 5; /* under the title, the counts, the figures; over the axis */
    if (rows < 1 || !v.done) return 1;
    histogram(t, b.y + 3 + rows, b.x + 1, rows, &v);
    char lo[32], hi[32];
    snprintf(lo, sizeof lo, "%.1f km", v.lo / 1e3);
    snprintf(hi, sizeof hi, "%.1f km", v.hi / 1e3);
    int y = b.y + b.h - 1, hw = (int)strlen(hi);
    tui_put_clip(y, b.x + 1, b.w - 1, A(C_DIM, A_DIM), lo);
    if (v.nbins - hw > (int)strlen(lo) + 1) tui_put_clip(y, b.x + 1 + v.nbins - hw, hw, A(C_DIM, A_DIM), hi);
    return 1;
}

/* The Pareto front in the plot pane (see tui_front.h): the first
 * objective across, the second up, each point a braille dot (or a `*`
 * in text), the best point of each objective marked with the first
 * letter of its name, the point under the cursor in reverse video. */
#include <curses.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui_draw.h"
#include "tui_front.h"
#include "tui_term.h"

#define A(pair, plain) ((attr_t)tui_attr(t, pair, plain))
#define LABEL_W 10

typedef struct {
    double lo[2], hi[2];
    int x0, y0, w, h; /* the dots' area, in cells */
} Frame;

/* an axis value as drawn: ranges in km */
static double shown(const TuiFront *f, int k, double v) { return strncmp(f->names[k], "range", 5) ? v : v / 1e3; }

static void extent(const TuiFront *f, Frame *fr)
{
    for (int k = 0; k < 2; k++) {
        fr->lo[k] = fr->hi[k] = f->pt[0].v[k];
        for (int i = 1; i < f->n; i++) {
            fr->lo[k] = fmin(fr->lo[k], f->pt[i].v[k]);
            fr->hi[k] = fmax(fr->hi[k], f->pt[i].v[k]);
        }
        /* the axes' ends are the extreme points (labelled so); one value: a span around it */
        if (!(fr->hi[k] > fr->lo[k])) {
            double pad = fabs(fr->lo[k]) * 0.01 + 1e-9;
            fr->lo[k] -= pad, fr->hi[k] += pad;
        }
    }
}

/* point i in dots (2 x 4 a cell) from the area's top left */
static void dot(const Frame *fr, const TuiFrontPt *p, int *dx, int *dy)
{
    double u = (p->v[0] - fr->lo[0]) / (fr->hi[0] - fr->lo[0]);
    double v = (p->v[1] - fr->lo[1]) / (fr->hi[1] - fr->lo[1]);
    *dx = (int)lround(u * (2 * fr->w - 1));
    *dy = (int)lround((1 - v) * (4 * fr->h - 1));
}

static void draw_dots(Tui *t, const TuiFront *f, const Frame *fr)
{
    static const unsigned char bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};
    unsigned char cells[200][400];
    int w = fr->w < 400 ? fr->w : 400, h = fr->h < 200 ? fr->h : 200;
    memset(cells, 0, sizeof cells);
    for (int i = 0; i < f->n; i++) {
        int dx, dy;
        dot(fr, &f->pt[i], &dx, &dy);
        if (dx / 2 < w && dy / 4 < h && dx >= 0 && dy >= 0) cells[dy / 4][dx / 2] |= bit[dy % 4][dx % 2];
    }
    attron(A(C_CURVE1, A_BOLD));
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            if (!cells[y][x]) continue;
            if (t->braille) {
                unsigned c = 0x2800u + cells[y][x];
                char u8[4] = {(char)(0xe0 | (c >> 12)), (char)(0x80 | ((c >> 6) & 0x3f)), (char)(0x80 | (c & 0x3f)), 0};
                mvaddstr(fr->y0 + y, fr->x0 + x, u8);
            } else {
                mvaddch(fr->y0 + y, fr->x0 + x, '*');
            }
        }
    attroff(A(C_CURVE1, A_BOLD));
}

static void mark(Tui *t, const Frame *fr, const TuiFrontPt *p, int ch, attr_t a)
{
    int dx, dy;
    dot(fr, p, &dx, &dy);
    attron(a);
    mvaddch(fr->y0 + dy / 4, fr->x0 + dx / 2, (chtype)ch);
    attroff(a);
    (void)t;
}

static void axes(Tui *t, const TuiFront *f, const Frame *fr, TuiBox b)
{
    char s[64];
    for (int y = 0; y < fr->h; y++) mvaddch(fr->y0 + y, fr->x0 - 1, '|');
    snprintf(s, sizeof s, "%9.4g", shown(f, 1, fr->hi[1]));
    tui_put_clip(fr->y0, b.x, LABEL_W - 1, A(C_DIM, 0), s);
    snprintf(s, sizeof s, "%9.4g", shown(f, 1, fr->lo[1]));
    tui_put_clip(fr->y0 + fr->h - 1, b.x, LABEL_W - 1, A(C_DIM, 0), s);
    int yb = fr->y0 + fr->h;
    mvhline(yb, fr->x0, '-', fr->w);
    snprintf(s, sizeof s, "%.5g", shown(f, 0, fr->lo[0]));
    tui_put_clip(yb + 1, fr->x0, fr->w / 2, A(C_DIM, 0), s);
    snprintf(s, sizeof s, "%.5g", shown(f, 0, fr->hi[0]));
    int l = (int)strlen(s);
    tui_put_clip(yb + 1, fr->x0 + fr->w - l, l, A(C_DIM, 0), s);
    snprintf(s, sizeof s, "%s%s", f->names[0], strncmp(f->names[0], "range", 5) ? "" : " [km]");
    l = (int)strlen(s);
    tui_put_clip(yb + 1, fr->x0 + (fr->w - l) / 2, l, A(C_DIM, 0), s);
}

/* the title, and under the plot what the marks and the cursor stand for */
static void legend(Tui *t, const TuiFront *f, int sel, int picked, TuiBox b)
{
    char s[320], v0[64], v1[64];
    snprintf(s, sizeof s, "Pareto front %s: %d points, %s against %s%s", f->final ? "(final)" : "(so far)", f->n,
             f->names[1], f->names[0], picked >= 0 ? "; the picked point is proposed (a/d)" : "");
    tui_put_clip(b.y, b.x + 1, b.w - 1, A(C_OK, A_BOLD), s);
    int n = 0;
    s[0] = 0;
    for (int k = 0; k < 2; k++) {
        int i = tui_front_best(f, k);
        tui_front_value(f, i, k, v0, sizeof v0);
        n += snprintf(s + n, sizeof s - (size_t)n, "%c: %s %s   ", toupper((unsigned char)f->names[k][0]),
                      f->maximise[k] ? "best" : "least", v0);
    }
    /* the cursor's point when it fits (the status line says it too) */
    if (sel >= 0 && sel < f->n) {
        char at[160];
        tui_front_value(f, sel, 0, v0, sizeof v0);
        tui_front_value(f, sel, 1, v1, sizeof v1);
        int m = snprintf(at, sizeof at, "@ %d/%d: %s, %s", sel + 1, f->n, v0, v1);
        if (n + m < b.w - 1) snprintf(s + n, sizeof s - (size_t)n, "%s", at);
    }
    tui_put_clip(b.y + b.h - 1, b.x + 1, b.w - 1, 0, s);
}

void tui_front_draw(Tui *t, const TuiFront *f, int sel, int picked, TuiBox b)
{
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, b.x, ' ', b.w);
    if (!f || b.h < 6 || b.w < LABEL_W + 10) return;
    Frame fr = {.x0 = b.x + LABEL_W, .y0 = b.y + 1, .w = b.w - LABEL_W - 1, .h = b.h - 4};
    extent(f, &fr);
    axes(t, f, &fr, b);
    draw_dots(t, f, &fr);
    for (int k = 1; k >= 0; k--)
        mark(t, &fr, &f->pt[tui_front_best(f, k)], toupper((unsigned char)f->names[k][0]), A(C_WARN, A_BOLD) | A_BOLD);
    if (picked >= 0 && picked < f->n) mark(t, &fr, &f->pt[picked], '*', A(C_OK, A_BOLD) | A_BOLD);
    if (sel >= 0 && sel < f->n) mark(t, &fr, &f->pt[sel], '@', A_REVERSE | A_BOLD);
    legend(t, f, sel, picked, b);
}

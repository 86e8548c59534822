/* Braille plots: 8 dots a character cell. Each panel is drawn by gnuplot's
 * pbm terminal (colour mode) as an image of 2 x 4 pixels a cell covering
 * exactly its plot area; each 2 x 4 block becomes one braille character
 * (U+2800 + dot bits), coloured by the clause that owns most of its dots.
 * The axes' tic labels, the axis labels, the title and the legend are text
 * around the images, placed from the ranges gnuplot reports after each
 * panel (GPVAL_X_MIN...), so dots and labels line up. */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

/* pbm colours plot clauses by their order, in this cycle (whatever colour
 * the clause asks for); the border and tics are black. */
static const unsigned pbm_cycle[8] = {0xff5555, 0x55ff55, 0x5555ff, 0xff55ff,
                                      0x55ffff, 0xffff55, 0xaa0000, 0x00aa00};

/* {==== Cell colours ====} */

const char *sj_plot_cell_rgb(int color)
{
    if (color >= SJ_PLOT_CELL_SERIES)
        return plot_palette[(color - SJ_PLOT_CELL_SERIES) % SJ_PLOT_CELL_NSERIES];
    if (color == SJ_PLOT_CELL_ENGINE) return ENGINE_COLOR;
    if (color == SJ_PLOT_CELL_REF) return REF_COLOR;
    return "#000000";
}

int sj_plot_cell_ansi(int color)
{
    /* blue, red (vermilion), green, magenta, yellow (orange), cyan */
    static const int series[SJ_PLOT_CELL_NSERIES] = {34, 31, 32, 35, 33, 36};
    if (color >= SJ_PLOT_CELL_SERIES)
        return series[(color - SJ_PLOT_CELL_SERIES) % SJ_PLOT_CELL_NSERIES];
    if (color == SJ_PLOT_CELL_ENGINE) return 33;
    if (color == SJ_PLOT_CELL_REF) return 37;
    return 39;
}

int sj_plot_braille_ok(void)
{
    const char *nc = getenv("NO_COLOR");
    if (nc && *nc) return 0;
    const char *vars[] = {"LC_ALL", "LC_CTYPE", "LANG"};
    for (int i = 0; i < 3; i++) {
        const char *v = getenv(vars[i]);
        if (!v || !*v) continue;
        return strcasestr(v, "utf-8") || strcasestr(v, "utf8");
    }
    return 0;
}

/* {==== Layout ====} */

static int has_title(const Build *B) { return B->sp->title && B->sp->title[0]; }

/* Legend entries: labelled series, the engine band, labelled refs shown
 * on some panel (the same rules as the graphic legend). */
typedef struct KeyEntry {
    const char *label;
    int color;
} KeyEntry;

static int key_entries(const Build *B, KeyEntry *e, int cap)
{
    const SjPlotSpec *sp = B->sp;
    int n = 0, engine = 0;
    if (sp->no_key) return 0;
    for (int i = 0; i < B->ns && n < cap; i++) {
        if (plot_has_label(&B->s[i]))
            e[n++] = (KeyEntry){B->s[i].label, SJ_PLOT_CELL_SERIES + i % SJ_PLOT_CELL_NSERIES};
        if (!sp->no_engine && plot_find_col(&B->s[i], "engine")) engine = 1;
    }
    if (engine && n < cap) e[n++] = (KeyEntry){"engine on", SJ_PLOT_CELL_ENGINE};
    for (int r = 0; r < sp->nrefs && n < cap; r++) {
        const SjPlotRef *rf = &sp->refs[r];
        if (!rf->column || !rf->label || !rf->label[0]) continue;
        for (int k = 0; k < B->npan; k++)
            if (!strcmp(rf->column, B->pan[k].x.name) || !strcmp(rf->column, B->pan[k].y.name)) {
                e[n++] = (KeyEntry){rf->label, SJ_PLOT_CELL_REF};
                break;
            }
    }
    return n;
}

static int top_rows(const Build *B)
{
    KeyEntry e[1];
    return has_title(B) + (key_entries(B, e, 1) > 0);
}

/* Boxes of a grid of panels; a column of panels over the same x shares
 * one row of x tic labels and the x label at the bottom. */
static void layout(Build *B)
{
    int W = B->tg->w, H = B->tg->h, n = B->npan;
    int rows, cols;
    int shared = plot_grid(B, &rows, &cols);
    int top = top_rows(B);
    int box_h = (H - top - (shared ? 2 : 0)) / rows, box_w = W / cols;
    for (int k = 0; k < n; k++) {
        BraillePanel *bp = &B->bp[k];
        int own_x = !shared, last = k == n - 1;
        bp->box_x = (k % cols) * box_w;
        bp->box_w = box_w;
        bp->label_row = top + (k / cols) * box_h;
        bp->ph = (box_h - 1 - (own_x ? 2 : 0)) & ~1;
        if (bp->ph < 2) bp->ph = 2;
        B->ph = bp->ph;
        int lm = plot_ytic_chars(B, k) + 1;
        bp->pw = (box_w - lm - 2) & ~3;
        if (bp->pw < 4) bp->pw = 4;
        bp->x0 = bp->box_x + lm;
        bp->y0 = bp->label_row + 1;
        bp->xtic_row = own_x || last ? bp->y0 + bp->ph : -1;
        bp->xlabel_row = bp->xtic_row >= 0 ? bp->xtic_row + 1 : -1;
        bp->logx = B->sp->logx;
        bp->logy = B->sp->logy;
    }
}

/* {==== Commands ====} */

int plot_braille_build(Build *B, SjErr *err)
{
    PlotBuf *b = &B->p->cmds;
    plot_buf_puts(b, "unset multiplot\nset output\nreset\nset encoding utf8\n"
                     "set autoscale xfix\nset key noautotitle\nset tics in nomirror\n"
                     "set border 3\nset lmargin at screen 0\nset rmargin at screen 1\n"
                     "set bmargin at screen 0\nset tmargin at screen 1\n");
    if (B->sp->grid > 0) plot_buf_puts(b, "set grid\n");
    layout(B);
    char path[1100];
    for (int k = 0; k < B->npan; k++) {
        BraillePanel *bp = &B->bp[k];
        B->pw = bp->pw;
        B->ph = bp->ph;
        bp->nclauses = 0;
        snprintf(path, sizeof path, "%s/b%d.ppm", B->p->tmp.dir, k);
        plot_buf_printf(b, "set term pbm color size %d,%d\nset output ", 2 * bp->pw, 4 * bp->ph);
        plot_buf_quote(b, path);
        plot_buf_puts(b, "\n");
        int rc = plot_emit_panel(B, k, k == 0, 1, err);
        if (rc < 0) return rc;
        plot_buf_printf(b, "set output\nprint sprintf('sjrange %d %%.17g %%.17g %%.17g %%.17g', "
                           "GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX)\n", k);
    }
    return SJ_OK;
}

/* {==== The grid ====} */

typedef struct Grid {
    int w, h;
    SjPlotCell *c;
} Grid;

/* Writes UTF-8 text from cell (x, y) on, one cell a code point; control
 * bytes and broken sequences become spaces. Returns the cells written. */
static int put_text(Grid *g, int x, int y, const char *s, int color)
{
    if (y < 0 || y >= g->h || !s) return 0;
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p;) {
        unsigned cp = *p++;
        if (cp >= 0x80) {
            int extra = cp >= 0xf0 ? 3 : cp >= 0xe0 ? 2 : cp >= 0xc0 ? 1 : -1;
            cp &= extra == 3 ? 0x07 : extra == 2 ? 0x0f : 0x1f;
            for (int i = 0; i < extra && (*p & 0xc0) == 0x80; i++) cp = cp << 6 | (*p++ & 0x3f);
            while ((*p & 0xc0) == 0x80) p++, extra = -1; /* overlong tail */
            if (extra < 0) cp = ' ';
        }
        if (cp < 0x20 || cp == 0x7f) cp = ' ';
        if (x + n >= 0 && x + n < g->w) g->c[y * g->w + x + n] = (SjPlotCell){cp, (unsigned char)color};
        n++;
    }
    return n;
}

static int text_cells(const char *s)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++)
        if ((*p & 0xc0) != 0x80) n++;
    return n;
}

/* Reads a binary PPM (P6, maxval 255) of w x h pixels into rgb. */
static unsigned char *read_ppm(const char *path, int w, int h)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    int fw = 0, fh = 0, mx = 0;
    unsigned char *px = NULL;
    if (fscanf(f, "P6 %d %d %d", &fw, &fh, &mx) == 3 && fgetc(f) != EOF && fw == w && fh == h &&
        mx == 255) {
        px = malloc((size_t)w * (size_t)h * 3);
        if (px && fread(px, 3, (size_t)w * (size_t)h, f) != (size_t)w * (size_t)h) {
            free(px);
            px = NULL;
        }
    }
    fclose(f);
    return px;
}

/* What a pixel shows: a clause's cell colour, the axis, or nothing (-1). */
static int pixel_sem(const BraillePanel *bp, const unsigned char *p)
{
    unsigned rgb = (unsigned)p[0] << 16 | (unsigned)p[1] << 8 | p[2];
    if (rgb == 0xffffff) return -1;
    for (int j = 0; j < bp->nclauses; j++)
        if (pbm_cycle[j % 8] == rgb) return bp->sem[j];
    return SJ_PLOT_CELL_AXIS;
}

/* One cell from its 2 x 4 pixels: the dot bits, and the colour of most of
 * its dots (the axis only when nothing else is there). */
static SjPlotCell braille_cell(const BraillePanel *bp, const unsigned char *px, int W, int cx,
                               int cy)
{
    static const int bit[4][2] = {{0, 3}, {1, 4}, {2, 5}, {6, 7}};
    int count[SJ_PLOT_CELL_SERIES + SJ_PLOT_CELL_NSERIES] = {0};
    unsigned bits = 0;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 2; c++) {
            int sem = pixel_sem(bp, px + ((size_t)(4 * cy + r) * (size_t)W + (size_t)(2 * cx + c)) * 3);
            if (sem < 0) continue;
            bits |= 1u << bit[r][c];
            count[sem]++;
        }
    int best = SJ_PLOT_CELL_AXIS, most = 0;
    for (int s = SJ_PLOT_CELL_ENGINE; s < (int)(sizeof count / sizeof count[0]); s++)
        if (count[s] > most) most = count[s], best = s;
    return (SjPlotCell){0x2800 + bits, (unsigned char)(bits ? best : SJ_PLOT_CELL_TEXT)};
}

static int draw_image(Grid *g, const BraillePanel *bp, const char *path)
{
    int W = 2 * bp->pw, H = 4 * bp->ph;
    unsigned char *px = read_ppm(path, W, H);
    if (!px) return -1;
    for (int cy = 0; cy < bp->ph; cy++)
        for (int cx = 0; cx < bp->pw; cx++) {
            int x = bp->x0 + cx, y = bp->y0 + cy;
            if (x < g->w && y < g->h) g->c[y * g->w + x] = braille_cell(bp, px, W, cx, cy);
        }
    free(px);
    return 0;
}

/* The tic values of [lo, hi] at multiples of step (from the range when
 * gnuplot chose the step). */
static double first_tic(double lo, double hi, double *step, double count)
{
    if (!(*step > 0)) *step = plot_tic_step(hi - lo, count);
    if (!(*step > 0)) return NAN;
    return ceil(lo / *step - 1e-9) * *step;
}

/* Where v sits between lo and hi, 0 to 1, on a linear or log axis. */
static double axis_frac(double v, double lo, double hi, int log)
{
    if (log) return (log10(v) - log10(lo)) / (log10(hi) - log10(lo));
    return (v - lo) / (hi - lo);
}

/* The tics of an axis: multiples of a step, or the powers of ten of a log
 * axis (with 2 and 5 times them when it spans less than three decades).
 * Returns how many were written to v (at most cap). */
static int axis_tics(double lo, double hi, int log, double step, double count, double *v, int cap)
{
    int n = 0;
    if (!(hi > lo)) return 0;
    if (log) {
        if (!(lo > 0)) return 0;
        int fine = log10(hi / lo) < 3;
        for (double d = pow(10, floor(log10(lo))); d <= hi * (1 + 1e-9) && n < cap; d *= 10)
            for (int m = 1; m <= 5 && n < cap; m += m == 1 ? 1 : 3) {
                if (m > 1 && !fine) break;
                double t = d * m;
                if (t >= lo * (1 - 1e-9) && t <= hi * (1 + 1e-9)) v[n++] = t;
            }
        return n;
    }
    double first = first_tic(lo, hi, &step, count);
    for (double t = first; !isnan(first) && t <= hi + 1e-9 * step && n < cap; t += step)
        v[n++] = fabs(t) < 1e-9 * step ? 0 : t;
    return n;
}

static void draw_ytics(Grid *g, const BraillePanel *bp)
{
    double v[200];
    int n = axis_tics(bp->ymin, bp->ymax, bp->logy, bp->ystep, bp->ph / 3.0, v, 200);
    int last_row = -1;
    char buf[32];
    for (int i = 0; i < n; i++) {
        double prow = (1 - axis_frac(v[i], bp->ymin, bp->ymax, bp->logy)) * (4 * bp->ph - 1);
        int row = bp->y0 + (int)(prow / 4);
        if (row == last_row) continue;
        snprintf(buf, sizeof buf, "%g", v[i]);
        put_text(g, bp->x0 - (int)strlen(buf), row, buf, SJ_PLOT_CELL_TEXT);
        last_row = row;
    }
}

static void draw_xtics(Grid *g, const BraillePanel *bp)
{
    if (bp->xtic_row < 0) return;
    double v[400];
    int n = axis_tics(bp->xmin, bp->xmax, bp->logx, bp->xstep, bp->pw / 9.0, v, 400);
    int end = -1;
    char buf[32];
    for (int i = 0; i < n; i++) {
        int col = bp->x0 + (int)(axis_frac(v[i], bp->xmin, bp->xmax, bp->logx) * (2 * bp->pw - 1) / 2);
        snprintf(buf, sizeof buf, "%g", v[i]);
        int len = (int)strlen(buf), x = col - (len - 1) / 2;
        if (x <= end || x + len > bp->box_x + bp->box_w) continue;
        put_text(g, x, bp->xtic_row, buf, SJ_PLOT_CELL_TEXT);
        end = x + len;
    }
}

/* The title centred in the top row, the legend right-aligned under it:
 * "── label" with the swatch in the entry's colour. */
static void draw_top(Grid *g, const Build *B)
{
    int row = 0;
    if (has_title(B)) {
        int n = text_cells(B->sp->title);
        put_text(g, n < g->w ? (g->w - n) / 2 : 0, row++, B->sp->title, SJ_PLOT_CELL_TEXT);
    }
    KeyEntry e[80];
    int ne = key_entries(B, e, 80);
    if (!ne) return;
    int width = 0;
    for (int i = 0; i < ne; i++) width += 3 + text_cells(e[i].label) + (i ? 2 : 0);
    SjPlotKeyPos pos = B->sp->key_pos;
    int left = pos == SJ_PLOT_KEY_TOP_LEFT || pos == SJ_PLOT_KEY_BOTTOM_LEFT;
    int x = left || width >= g->w ? 0 : g->w - width;
    for (int i = 0; i < ne; i++) {
        if (i) x += 2;
        put_text(g, x, row, "\xe2\x94\x80\xe2\x94\x80 ", e[i].color);
        x += 3;
        x += put_text(g, x, row, e[i].label, SJ_PLOT_CELL_TEXT);
    }
}

/* {==== Output ====} */

/* Reads "sjrange K xmin xmax ymin ymax" lines of the batch's stdout. */
static void read_ranges(Build *B, const char *out)
{
    for (const char *s = strstr(out, "sjrange "); s; s = strstr(s + 1, "sjrange ")) {
        int k;
        double a, b, c, d;
        if (sscanf(s, "sjrange %d %lf %lf %lf %lf", &k, &a, &b, &c, &d) != 5) continue;
        if (k < 0 || k >= B->npan) continue;
        B->bp[k].xmin = a, B->bp[k].xmax = b, B->bp[k].ymin = c, B->bp[k].ymax = d;
    }
}

static void put_utf8(PlotBuf *b, unsigned cp)
{
    char u[4];
    int n;
    if (cp < 0x80) u[0] = (char)cp, n = 1;
    else if (cp < 0x800) u[0] = (char)(0xc0 | cp >> 6), u[1] = (char)(0x80 | (cp & 0x3f)), n = 2;
    else if (cp < 0x10000)
        u[0] = (char)(0xe0 | cp >> 12), u[1] = (char)(0x80 | (cp >> 6 & 0x3f)),
        u[2] = (char)(0x80 | (cp & 0x3f)), n = 3;
    else
        u[0] = (char)(0xf0 | cp >> 18), u[1] = (char)(0x80 | (cp >> 12 & 0x3f)),
        u[2] = (char)(0x80 | (cp >> 6 & 0x3f)), u[3] = (char)(0x80 | (cp & 0x3f)), n = 4;
    plot_buf_add(b, u, (size_t)n);
}

/* One line of the grid as UTF-8, with SGR colours when asked. */
static char *grid_line(const Grid *g, int y, int color)
{
    PlotBuf b = {0};
    plot_buf_reset(&b);
    int cur = 39;
    for (int x = 0; x < g->w; x++) {
        const SjPlotCell *c = &g->c[y * g->w + x];
        int want = color ? sj_plot_cell_ansi(c->color) : 39;
        if (want != cur) plot_buf_printf(&b, "\033[%dm", want), cur = want;
        put_utf8(&b, c->ch);
    }
    if (cur != 39) plot_buf_puts(&b, "\033[0m");
    if (b.oom) {
        plot_buf_free(&b);
        return NULL;
    }
    return b.s;
}

static int grid_lines(SjPlotter *p, const Grid *g, int color, SjErr *err)
{
    p->lines = calloc((size_t)g->h + 1, sizeof *p->lines);
    if (!p->lines) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    p->nlines = g->h;
    for (int y = 0; y < g->h; y++)
        if (!(p->lines[y] = grid_line(g, y, color)))
            return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    return SJ_OK;
}

int plot_braille_take(Build *B, const char *out, SjErr *err)
{
    SjPlotter *p = B->p;
    Grid g = {B->tg->w, B->tg->h, calloc((size_t)B->tg->w * (size_t)B->tg->h, sizeof *g.c)};
    if (!g.c) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    for (int i = 0; i < g.w * g.h; i++) g.c[i] = (SjPlotCell){' ', SJ_PLOT_CELL_TEXT};
    read_ranges(B, out);
    char path[1100];
    for (int k = 0; k < B->npan; k++) {
        BraillePanel *bp = &B->bp[k];
        snprintf(path, sizeof path, "%s/b%d.ppm", p->tmp.dir, k);
        if (draw_image(&g, bp, path) < 0) {
            free(g.c);
            return sj_err(err, SJ_EIO, "plot: gnuplot's pbm image of panel %d is missing or "
                                       "not %d x %d", k + 1, 2 * bp->pw, 4 * bp->ph);
        }
        draw_ytics(&g, bp);
        draw_xtics(&g, bp);
        put_text(&g, bp->box_x, bp->label_row, B->pan[k].y.label, SJ_PLOT_CELL_TEXT);
        if (bp->xlabel_row >= 0) {
            int n = text_cells(B->pan[k].x.label);
            put_text(&g, bp->x0 + (bp->pw - n) / 2, bp->xlabel_row, B->pan[k].x.label,
                     SJ_PLOT_CELL_TEXT);
        }
    }
    draw_top(&g, B);
    p->cells = g.c;
    p->ncols = g.w;
    return grid_lines(p, &g, B->sp->color != SJ_PLOT_MONO, err);
}

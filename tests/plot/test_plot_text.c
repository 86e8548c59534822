/* The text terminal: exact size, colour only when asked, decimation of
 * live data, several panels and series. Needs gnuplot. */
#include "plot_test.h"

static int no_controls(const SjPlotResult *r)
{
    for (int i = 0; i < r->nlines; i++)
        for (const unsigned char *c = (const unsigned char *)r->lines[i]; *c; c++)
            if (*c < 0x20 || *c == 0x7f) return 0;
    return 1;
}

/* Width in cells: UTF-8 code points, SGR escapes excluded. */
static int cells(const char *s)
{
    int n = 0;
    for (const unsigned char *c = (const unsigned char *)s; *c;) {
        if (*c == 0x1b && c[1] == '[') {
            c += 2;
            while (*c && (*c < 0x40 || *c > 0x7e)) c++;
            if (*c) c++;
            continue;
        }
        if ((*c & 0xc0) != 0x80) n++;
        c++;
    }
    return n;
}

static int exact_size(const SjPlotResult *r, int w, int h)
{
    if (r->nlines != h || !r->lines) return 0;
    for (int i = 0; i < h; i++)
        if (!r->lines[i] || cells(r->lines[i]) != w) return 0;
    return r->lines[h] == NULL;
}

static int text_has(const SjPlotResult *r, const char *needle)
{
    for (int i = 0; i < r->nlines; i++)
        if (strstr(r->lines[i], needle)) return 1;
    return 0;
}

int main(void)
{
    if (!have_gnuplot()) {
        return tap_skip_all("no gnuplot");
    }
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    SjPlotResult r;
    TestTraj tr;
    test_traj_make(&tr, 4201, 0, "skip");

    /* sizes, including odd and small ones */
    int sizes[][2] = {{80, 24}, {100, 30}, {57, 13}, {200, 60}, {30, 8}};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        int w = sizes[i][0], h = sizes[i][1];
        const char *pan[] = {"L:H"};
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = w, .height = h, .npanels = 1,
                         .panels = pan, .title = "size test"};
        int rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
        tap_ok(rc == SJ_OK && exact_size(&r, w, h) && no_controls(&r),
               "text %dx%d: exactly %d lines of %d cells, no control characters%s%s", w, h, h, w,
               rc ? ": " : "", rc ? e.msg : "");
    }

    /* the drawing is a plot: axis labels in user units and the frame */
    {
        const char *pan[] = {"L:H"};
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 100, .height = 30, .npanels = 1,
                         .panels = pan};
        int rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
        tap_ok(rc == SJ_OK && text_has(&r, "L [km]") && text_has(&r, "6000") &&
                   text_has(&r, "40") && text_has(&r, "+----"),
               "L:H in km (x up to 6000 km, y up to 40 km), labelled");
        tap_ok(rc == SJ_OK && text_has(&r, "XXX"), "engine-on intervals shaded (X band)");
        tap_ok(r.term == SJ_PLOT_TEXT, "the result says text");
        for (int i = 0; i < r.nlines && rc == SJ_OK; i++) tap_diag("%s", r.lines[i]);
    }

    /* Fig. 8 layout: H, V, theta over t, three series, a reference line */
    {
        TestTraj b, c;
        test_traj_make(&b, 3000, 0.7, "K = 2.5");
        test_traj_make(&c, 2000, 1.4, "K = 1.5");
        SjPlotSeries ss[3] = {tr.s, b.s, c.s};
        const char *pan[] = {"t:H", "t:V", "t:theta"};
        SjPlotRef ref = {"H", 20000, "H min"};
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 120, .height = 45, .npanels = 3,
                         .panels = pan, .refs = &ref, .nrefs = 1, .title = "fig 8"};
        int rc = sj_plot(p, ss, 3, &sp, &r, &e);
        tap_ok(rc == SJ_OK && exact_size(&r, 120, 45), "3 panels x 3 series: exact size%s%s",
               rc ? ": " : "", rc ? e.msg : "");
        tap_ok(rc == SJ_OK && text_has(&r, "theta [deg]") && text_has(&r, "V [m/s]") &&
                   text_has(&r, "H [km]") && text_has(&r, "t [s]"),
               "every panel labelled with its unit, theta in degrees");
        tap_ok(rc == SJ_OK && text_has(&r, "K = 2.5") && text_has(&r, "H min"),
               "legend carries the series labels and the reference line");
        for (int i = 0; i < r.nlines && rc == SJ_OK; i++) tap_diag("%s", r.lines[i]);
        test_traj_free(&b);
        test_traj_free(&c);
    }

    /* colour: SGR escapes only when asked, size still exact */
    {
        const char *pan[] = {"t:V"};
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 90, .height = 25, .npanels = 1,
                         .panels = pan, .color = SJ_PLOT_ANSI256};
        int rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
        int esc = 0;
        for (int i = 0; rc == SJ_OK && i < r.nlines; i++)
            if (strchr(r.lines[i], 0x1b)) esc = 1;
        tap_ok(rc == SJ_OK && esc && exact_size(&r, 90, 25),
               "ansi256: escapes present, 25 lines of 90 cells");
    }

    /* live decimation: 40 000 rows become <= 2000 points a series */
    {
        TestTraj big;
        test_traj_make(&big, 40000, 0, "big");
        const char *pan[] = {"L:H"};
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 100, .height = 30, .npanels = 1,
                         .panels = pan};
        setenv("SKIPJET_PLOT_KEEP", "1", 1); /* keep the data files to measure them */
        int rc = sj_plot(p, &big.s, 1, &sp, &r, &e);
        unsetenv("SKIPJET_PLOT_KEEP");
        /* the data file of series 0, panel 0 holds (x, y) pairs of doubles */
        const char *cmds = sj_plotter_last_commands(p);
        const char *q = strstr(cmds, "d0_0.bin");
        long sz = -1;
        if (q) {
            const char *a = q;
            while (a > cmds && a[-1] != '\'') a--;
            char path[1024];
            snprintf(path, sizeof path, "%.*s", (int)(q - a + 8), a);
            sz = file_size(path);
        }
        tap_ok(rc == SJ_OK && sz > 0 && sz / 16 <= 2000 && sz / 16 >= 1000,
               "text plot of 40000 rows sends %ld points (<= 2000)", sz / 16);
        SjPlotSpec all = sp;
        all.max_points = -1;
        rc = sj_plot(p, &big.s, 1, &all, &r, &e);
        q = strstr(sj_plotter_last_commands(p), "d0_0.bin");
        tap_ok(rc == SJ_OK && q, "max_points < 0 plots all rows");
        test_traj_free(&big);
    }

    /* empty data still draws a frame of the right size */
    {
        SjPlotSeries empty = tr.s;
        empty.n = 0;
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 60, .height = 20};
        int rc = sj_plot(p, &empty, 1, &sp, &r, &e);
        tap_ok(rc == SJ_OK && exact_size(&r, 60, 20) && text_has(&r, "no data"),
               "an empty series draws 'no data' at the right size%s%s", rc ? ": " : "",
               rc ? e.msg : "");
    }

    /* bad specs are refused with a message naming the field */
    {
        const char *pan[] = {"L:Hx"};
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .npanels = 1, .panels = pan};
        int rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
        tap_ok(rc == SJ_EINVAL && strstr(e.msg, "'Hx'"), "unknown column: %s", e.msg);
        const char *pan2[] = {"LH"};
        sp.panels = pan2;
        rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
        tap_ok(rc == SJ_EINVAL && strstr(e.msg, "x:y"), "panel without colon: %s", e.msg);
        SjPlotSpec sz = {.term = SJ_PLOT_TEXT, .width = 3, .height = 20};
        rc = sj_plot(p, &tr.s, 1, &sz, &r, &e);
        tap_ok(rc == SJ_EINVAL && strstr(e.msg, "text.w"), "too narrow: %s", e.msg);
    }

    /* a window is asked for but there is no display / no window terminal */
    {
        char *disp = getenv("DISPLAY") ? strdup(getenv("DISPLAY")) : NULL;
        setenv("DISPLAY", ":99", 1);
        SjPlotter *w = sj_plotter_new();
        SjPlotSpec sp = {.term = SJ_PLOT_WINDOW, .width = 70, .height = 20};
        int rc = 0;
        if (!sj_plotter_has_window(w)) {
            rc = sj_plot(w, &tr.s, 1, &sp, &r, &e);
            tap_ok(rc == SJ_OK && r.term == SJ_PLOT_TEXT && exact_size(&r, 70, 20),
                   "no window terminal: falls back to text");
        } else {
            tap_skip("no window terminal: falls back to text", "gnuplot has a window terminal here");
        }
        unsetenv("DISPLAY");
        rc = sj_plot(w, &tr.s, 1, &(SjPlotSpec){.width = 70, .height = 20}, &r, &e);
        tap_ok(rc == SJ_OK && r.term == SJ_PLOT_TEXT, "no $DISPLAY: the default is text");
        if (disp) setenv("DISPLAY", disp, 1);
        free(disp);
        sj_plotter_free(w);
    }

    test_traj_free(&tr);
    sj_plotter_free(p);
    return tap_done();
}

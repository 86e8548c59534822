/* Braille plots: exact size in cells, dots where the data is (the labels
 * drawn from gnuplot's own ranges line up with the dots), colours by
 * series, and when braille is available. Needs gnuplot (with pbm). */
#include "plot_test.h"

static int cell_is(const SjPlotResult *r, int x, int y, int color)
{
    if (x < 0 || y < 0 || x >= r->ncols || y >= r->nlines) return 0;
    return r->cells[y * r->ncols + x].color == color;
}

/* The row and centre column of a text label made of ASCII characters
 * (the first match, searching rows from `from`). */
static int find_label(const SjPlotResult *r, const char *s, int from, int *row, int *col)
{
    int n = (int)strlen(s);
    for (int y = from; y < r->nlines; y++)
        for (int x = 0; x + n <= r->ncols; x++) {
            int k = 0;
            while (k < n && r->cells[y * r->ncols + x + k].ch == (unsigned char)s[k]) k++;
            /* a whole number: not part of a longer one */
            int before = x > 0 ? (int)r->cells[y * r->ncols + x - 1].ch : ' ';
            int after = x + n < r->ncols ? (int)r->cells[y * r->ncols + x + n].ch : ' ';
            if (k == n && !(before >= '0' && before <= '9') && !(after >= '0' && after <= '9')) {
                *row = y;
                *col = x + (n - 1) / 2;
                return 1;
            }
        }
    return 0;
}

static size_t utf8_cells(const char *s)
{
    size_t n = 0;
    for (; *s; s++)
        if (((unsigned char)*s & 0xc0) != 0x80) n++;
    return n;
}

static void test_line(SjPlotter *p)
{
    /* w = u over [0, 100]: the dots at u = 50 must be in the row of the
     * y tic label "50", below the x tic label "50" */
    enum { N = 1001 };
    static double u[N], w[N];
    for (int i = 0; i < N; i++) u[i] = w[i] = 100.0 * i / (N - 1);
    SjPlotColumn c[2] = {{"u", u, 0, NULL}, {"w", w, 0, NULL}};
    SjPlotSeries s = {.label = "line", .n = N, .ncols = 2, .cols = c};
    const char *pan[] = {"u:w"};
    SjPlotSpec sp = {.term = SJ_PLOT_BRAILLE, .width = 100, .height = 30, .npanels = 1,
                     .panels = pan};
    SjPlotResult r;
    SjErr e = {0};
    int rc = sj_plot(p, &s, 1, &sp, &r, &e);
    tap_ok(rc == SJ_OK && r.term == SJ_PLOT_BRAILLE && r.nlines == 30 && r.ncols == 100 &&
               r.cells, "a braille plot of 100 x 30 cells%s%s", rc ? ": " : "", rc ? e.msg : "");
    if (rc) return;
    int ok = 1;
    for (int i = 0; i < r.nlines; i++)
        if (utf8_cells(r.lines[i]) != 100) ok = 0;
    tap_ok(ok, "every line is 100 cells");
    int xr, xc, yr, yc, x0r, x0c, x100r, x100c;
    int found = find_label(&r, "50", 0, &yr, &yc);
    /* the x tic labels are on the row under the plot area: search from
     * the row of the y label 0 */
    int y0r, y0c;
    found = found && find_label(&r, "0", 0, &y0r, &y0c) &&
            find_label(&r, "50", y0r + 1, &xr, &xc) && find_label(&r, "0", y0r + 1, &x0r, &x0c) &&
            find_label(&r, "100", y0r + 1, &x100r, &x100c);
    tap_ok(found, "tic labels 0, 50 and 100 on both axes");
    if (!found) return;
    int hit = 0;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) hit |= cell_is(&r, xc + dx, yr + dy, SJ_PLOT_CELL_SERIES);
    tap_ok(hit, "the dots of (50, 50) are where the labels say (column %d, row %d)", xc, yr);
    /* nothing of the line far from the diagonal */
    int stray = 0;
    for (int dy = -8; dy <= 8; dy += 16)
        stray |= cell_is(&r, xc, yr + dy, SJ_PLOT_CELL_SERIES);
    tap_ok(!stray, "and none 8 rows above or below");
    /* the range gnuplot used is the data's (autoscale xfix): 0 at the
     * first column of the plot area, 100 at its last */
    int first = -1;
    for (int x = 0; x < r.ncols; x++)
        if (cell_is(&r, x, y0r, SJ_PLOT_CELL_SERIES) || cell_is(&r, x, y0r - 1, SJ_PLOT_CELL_SERIES)) {
            if (first < 0) first = x;
        }
    tap_ok(abs(first - x0c) <= 1, "x = 0 under its label (dots from column %d, label at %d)", first,
           x0c);
    int right = -1;
    for (int y = 0; y < r.nlines; y++)
        for (int x = 0; x < r.ncols; x++)
            if (cell_is(&r, x, y, SJ_PLOT_CELL_SERIES) && x > right) right = x;
    tap_ok(abs(right - x100c) <= 1, "x = 100 under its label (dots up to column %d, label at %d)",
           right, x100c);
}

static void test_trajectories(SjPlotter *p)
{
    TestTraj a, b;
    test_traj_make(&a, 3001, 0, "first");
    test_traj_make(&b, 3001, 1.5, "second");
    SjPlotSeries ss[2] = {a.s, b.s};
    const char *f8[] = {"t:H", "t:V", "t:theta"};
    static const int sizes[2][2] = {{120, 40}, {80, 24}};
    for (int i = 0; i < 2; i++) {
        SjPlotSpec sp = {.term = SJ_PLOT_BRAILLE, .width = sizes[i][0], .height = sizes[i][1],
                         .npanels = 3, .panels = f8, .title = "Fig. 8 view"};
        SjPlotResult r;
        SjErr e = {0};
        int rc = sj_plot(p, ss, 2, &sp, &r, &e);
        int n0 = 0, n1 = 0, eng = 0, dots = 0;
        for (int k = 0; rc == SJ_OK && k < r.nlines * r.ncols; k++) {
            n0 += r.cells[k].color == SJ_PLOT_CELL_SERIES;
            n1 += r.cells[k].color == SJ_PLOT_CELL_SERIES + 1;
            eng += r.cells[k].color == SJ_PLOT_CELL_ENGINE;
            dots += r.cells[k].ch > 0x2800 && r.cells[k].ch <= 0x28ff;
        }
        tap_ok(rc == SJ_OK && r.nlines == sizes[i][1] && n0 > 20 && n1 > 20 && eng > 0,
               "Fig. 8 view at %dx%d: %d dotted cells, %d and %d of each series, %d of the "
               "engine band%s%s", sizes[i][0], sizes[i][1], dots, n0, n1, eng, rc ? ": " : "",
               rc ? e.msg : "");
        if (rc) continue;
        char all[20000] = "";
        for (int l = 0; l < r.nlines; l++) {
            strncat(all, r.lines[l], sizeof all - strlen(all) - 2);
            strcat(all, "\n");
        }
        tap_ok(strstr(all, "Fig. 8 view") && strstr(all, "first") && strstr(all, "second") &&
                   strstr(all, "altitude H [km]") && strstr(all, "time t [s]"),
               "title, legend and axis labels are text");
    }
    /* colour asked: SGR escapes of the series' colours */
    const char *lh[] = {"L:H"};
    SjPlotSpec sp = {.term = SJ_PLOT_BRAILLE, .width = 80, .height = 24, .npanels = 1,
                     .panels = lh, .color = SJ_PLOT_ANSI};
    SjPlotResult r;
    SjErr e = {0};
    int rc = sj_plot(p, ss, 2, &sp, &r, &e);
    int blue = 0, red = 0;
    for (int l = 0; rc == SJ_OK && l < r.nlines; l++) {
        blue |= strstr(r.lines[l], "\033[34m") != NULL;
        red |= strstr(r.lines[l], "\033[31m") != NULL;
    }
    tap_ok(blue && red, "in colour: the first series blue, the second red");
    test_traj_free(&a);
    test_traj_free(&b);
}

static void test_available(void)
{
    const char *keep[4] = {getenv("LC_ALL"), getenv("LC_CTYPE"), getenv("LANG"), getenv("NO_COLOR")};
    char saved[4][128];
    for (int i = 0; i < 4; i++) snprintf(saved[i], sizeof saved[i], "%s", keep[i] ? keep[i] : "");
    unsetenv("LC_ALL");
    unsetenv("LC_CTYPE");
    unsetenv("NO_COLOR");
    setenv("LANG", "C.UTF-8", 1);
    int utf8 = sj_plot_braille_ok();
    setenv("LANG", "C", 1);
    int c = sj_plot_braille_ok();
    setenv("LANG", "en_US.utf8", 1);
    setenv("LC_ALL", "POSIX", 1);
    int lcall = sj_plot_braille_ok();
    unsetenv("LC_ALL");
    setenv("NO_COLOR", "1", 1);
    int nocolor = sj_plot_braille_ok();
    tap_ok(utf8 && !c && !lcall && !nocolor,
           "braille in a UTF-8 locale (%d), not with LANG=C (%d), LC_ALL=POSIX (%d) or "
           "NO_COLOR (%d)", utf8, c, lcall, nocolor);
    const char *names[4] = {"LC_ALL", "LC_CTYPE", "LANG", "NO_COLOR"};
    for (int i = 0; i < 4; i++) {
        if (keep[i]) setenv(names[i], saved[i], 1);
        else unsetenv(names[i]);
    }
}

int main(void)
{
    test_available();
    if (!have_gnuplot()) {
        printf("1..1 # SKIP no gnuplot\n");
        return 0;
    }
    SjPlotter *p = sj_plotter_new();
    test_line(p);
    test_trajectories(p);
    sj_plotter_free(p);
    return tap_done();
}

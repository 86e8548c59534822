/* File terminals: PNG of the requested size (IHDR), SVG and PDF signatures,
 * the extension or an option choosing the format, files written whole or
 * not at all, a Fig. 8-style multi-panel export. Needs gnuplot. */
#include "plot_test.h"

static unsigned be32(const unsigned char *p)
{
    return (unsigned)p[0] << 24 | (unsigned)p[1] << 16 | (unsigned)p[2] << 8 | p[3];
}

/* 1 if path is a PNG of w x h pixels. */
static int png_ok(const char *path, unsigned w, unsigned h, unsigned *gw, unsigned *gh)
{
    unsigned char b[32];
    *gw = *gh = 0;
    if (file_head(path, b, sizeof b) < 24) return 0;
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (memcmp(b, sig, 8) != 0 || memcmp(b + 12, "IHDR", 4) != 0) return 0;
    *gw = be32(b + 16);
    *gh = be32(b + 20);
    return *gw == w && *gh == h;
}

static int file_has(const char *path, const char *needle)
{
    long n = file_size(path);
    if (n <= 0) return 0;
    unsigned char *buf = malloc((size_t)n);
    size_t got = buf ? file_head(path, buf, (size_t)n) : 0;
    int found = got && memmem(buf, got, needle, strlen(needle)) != NULL;
    free(buf);
    return found;
}

int main(void)
{
    if (!have_gnuplot()) {
        return tap_skip_all("no gnuplot");
    }
    char dir[512], path[1024];
    test_outdir(dir, sizeof dir, "files");
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    SjPlotResult r;
    TestTraj tr;
    test_traj_make(&tr, 42001, 0, "synthetic skip");
    unsigned gw = 0, gh = 0;

    /* PNG: default size, chosen by the extension, full data */
    snprintf(path, sizeof path, "%s/lh.png", dir);
    const char *lh[] = {"L:H"};
    SjPlotRef ref = {"H", 22000, "constraint H = 22 km"};
    SjPlotSpec sp = {.path = path, .npanels = 1, .panels = lh, .title = "skip trajectory",
                     .refs = &ref, .nrefs = 1};
    setenv("SKIPJET_PLOT_KEEP", "1", 1); /* keep the data files to measure them */
    int rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
    unsetenv("SKIPJET_PLOT_KEEP");
    int png = png_ok(path, 1200, 800, &gw, &gh);
    tap_ok(rc == SJ_OK && png && r.term == SJ_PLOT_PNG,
           "PNG by extension, default 1200x800 (got %ux%u)%s%s", gw, gh, rc ? ": " : "",
           rc ? e.msg : "");
    tap_ok(rc == SJ_OK && r.path && strcmp(r.path, path) == 0, "the result names the file");
    tap_ok(dir_count(dir) == 1, "no temporary file left beside it");
    {
        /* files are not decimated: the data file has every row */
        const char *q = strstr(sj_plotter_last_commands(p), "d0_0.bin");
        char dpath[1024] = "";
        if (q) {
            const char *a = q;
            while (a[-1] != '\'') a--;
            snprintf(dpath, sizeof dpath, "%.*s", (int)(q - a + 8), a);
        }
        tap_ok(file_size(dpath) == 42001L * 16, "file plots use the full data (%ld rows)",
               file_size(dpath) / 16);
    }

    /* PNG of a requested size */
    snprintf(path, sizeof path, "%s/small.png", dir);
    SjPlotSpec sp2 = {.path = path, .width = 640, .height = 480};
    rc = sj_plot(p, &tr.s, 1, &sp2, &r, &e);
    png = png_ok(path, 640, 480, &gw, &gh);
    tap_ok(rc == SJ_OK && png, "PNG 640x480 (got %ux%u)", gw, gh);

    /* SVG */
    snprintf(path, sizeof path, "%s/fig.svg", dir);
    const char *tv[] = {"t:V", "t:theta"};
    SjPlotSpec sp3 = {.path = path, .npanels = 2, .panels = tv, .width = 900, .height = 700};
    rc = sj_plot(p, &tr.s, 1, &sp3, &r, &e);
    unsigned char head[64] = {0};
    file_head(path, head, sizeof head - 1);
    tap_ok(rc == SJ_OK && (strstr((char *)head, "<?xml") || strstr((char *)head, "<svg")) &&
               file_has(path, "</svg>") && r.term == SJ_PLOT_SVG,
           "SVG: XML header and a closed <svg>%s%s", rc ? ": " : "", rc ? e.msg : "");
    tap_ok(file_has(path, "width=\"900\"") && file_has(path, "height=\"700\""),
           "SVG carries the requested size");

    /* PDF */
    snprintf(path, sizeof path, "%s/fig.pdf", dir);
    sp3.path = path;
    rc = sj_plot(p, &tr.s, 1, &sp3, &r, &e);
    memset(head, 0, sizeof head);
    file_head(path, head, 8);
    tap_ok(rc == SJ_OK && memcmp(head, "%PDF-", 5) == 0 && file_has(path, "%%EOF") &&
               r.term == SJ_PLOT_PDF,
           "PDF: %%PDF- signature and %%%%EOF%s%s", rc ? ": " : "", rc ? e.msg : "");

    /* the option wins over the extension */
    snprintf(path, sizeof path, "%s/really-svg.png", dir);
    SjPlotSpec sp4 = {.path = path, .term = SJ_PLOT_SVG};
    rc = sj_plot(p, &tr.s, 1, &sp4, &r, &e);
    memset(head, 0, sizeof head);
    file_head(path, head, sizeof head - 1);
    tap_ok(rc == SJ_OK && (strstr((char *)head, "<?xml") || strstr((char *)head, "<svg")),
           "term SVG with a .png name writes SVG");

    /* an unknown extension is refused */
    snprintf(path, sizeof path, "%s/fig.jpg", dir);
    SjPlotSpec sp5 = {.path = path};
    rc = sj_plot(p, &tr.s, 1, &sp5, &r, &e);
    tap_ok(rc == SJ_EINVAL && strstr(e.msg, ".png") && !file_exists(path),
           "unknown extension: %s", e.msg);

    /* a missing folder fails cleanly and leaves nothing */
    snprintf(path, sizeof path, "%s/missing/sub/fig.png", dir);
    int before = dir_count(dir);
    rc = sj_plot(p, &tr.s, 1, &sp5, &r, &e);
    sp5.path = path;
    rc = sj_plot(p, &tr.s, 1, &sp5, &r, &e);
    tap_ok(rc == SJ_EIO && strstr(e.msg, "missing/sub/fig.png") &&
               strstr(e.msg, "No such file"),
           "missing folder: %s", e.msg);
    tap_ok(dir_count(dir) == before, "missing folder: nothing written anywhere");

    /* a gnuplot error during a file plot leaves no file, not even a part:
     * an existing file stays as it was */
    snprintf(path, sizeof path, "%s/keep.png", dir);
    SjPlotSpec ok = {.path = path, .width = 300, .height = 200};
    rc = sj_plot(p, &tr.s, 1, &ok, &r, &e);
    long sz0 = file_size(path);
    before = dir_count(dir);
    SjPlotSpec bad = {.path = path, .width = 300, .height = 200, .font = "x', system('true'), '"};
    SjPlotColumn nan[2] = {{"t", tr.c[TC_T], 0, NULL}, {"H", NULL, 0, NULL}};
    SjPlotSeries sbad = {.label = "bad", .n = tr.n, .ncols = 2, .cols = nan};
    const char *th[] = {"t:H"};
    bad.npanels = 1;
    bad.panels = th;
    rc = sj_plot(p, &sbad, 1, &bad, &r, &e);
    tap_ok(rc < 0 && file_size(path) == sz0 && dir_count(dir) == before,
           "a failed plot keeps the old file and leaves no temporary (%s)", e.msg);

    /* Fig. 8: H, V, theta over t, stacked, engine shading, two series */
    {
        TestTraj b;
        test_traj_make(&b, 30001, 0.9, "second flight");
        SjPlotSeries ss[2] = {tr.s, b.s};
        snprintf(path, sizeof path, "%s/fig8.png", dir);
        const char *f8[] = {"t:H", "t:V", "t:theta"};
        SjPlotRef r20 = {"H", 20000, "H min"};
        SjPlotSpec s8 = {.path = path, .npanels = 3, .panels = f8, .height = 1000,
                         .title = "Fig. 8: altitude, speed and path angle", .refs = &r20,
                         .nrefs = 1};
        rc = sj_plot(p, ss, 2, &s8, &r, &e);
        tap_ok(rc == SJ_OK && png_ok(path, 1200, 1000, &gw, &gh), "Fig. 8 stack: PNG%s%s",
               rc ? ": " : "", rc ? e.msg : "");
        test_traj_free(&b);
    }

    /* a sweep table grouped by K (Fig. 6 style) */
    {
        double V[15], range[15], K[15];
        for (int i = 0; i < 15; i++) {
            K[i] = 1.5 + (i / 5);
            V[i] = 500 + 500 * (i % 5);
            range[i] = K[i] * 2.0e6 * sin(V[i] / 3000.0 * 3.14159);
        }
        SjPlotColumn tc[3] = {{"V", V, 0, NULL}, {"range", range, 0, NULL}, {"K", K, 0, NULL}};
        SjPlotTable t = {15, 3, tc, "K", NULL, NULL};
        snprintf(path, sizeof path, "%s/sweep.png", dir);
        SjPlotSpec st = {.path = path, .title = "range against cruise speed"};
        rc = sj_plot_table(p, &t, &st, &r, &e);
        tap_ok(rc == SJ_OK && png_ok(path, 1200, 800, &gw, &gh), "sweep table grouped by K%s%s",
               rc ? ": " : "", rc ? e.msg : "");
        const char *c = sj_plotter_last_commands(p);
        tap_ok(strstr(c, "'K = 1.5'") && strstr(c, "'K = 2.5'") && strstr(c, "'K = 3.5'") &&
                   strstr(c, "linespoints"),
               "three curves K = 1.5, 2.5, 3.5 with points");
        const char *labels[15];
        for (int i = 0; i < 15; i++) labels[i] = i < 7 ? "36 % fuel" : "48 % fuel";
        SjPlotTable t2 = {15, 2, tc, NULL, labels, NULL};
        SjPlotSpec st2 = {.term = SJ_PLOT_TEXT, .width = 80, .height = 24};
        rc = sj_plot_table(p, &t2, &st2, &r, &e);
        c = sj_plotter_last_commands(p);
        tap_ok(rc == SJ_OK && strstr(c, "'36 % fuel'") && strstr(c, "'48 % fuel'"),
               "grouping by row labels");
        SjPlotTable t3 = {15, 3, tc, "nope", NULL, NULL};
        rc = sj_plot_table(p, &t3, &st2, &r, &e);
        tap_ok(rc == SJ_EINVAL && strstr(e.msg, "'nope'"), "unknown group column: %s", e.msg);
    }

    if (!getenv("SKIPJET_KEEP_PLOTS")) rm_rf_flat(dir);
    else tap_diag("plots kept in %s", dir);
    test_traj_free(&tr);
    sj_plotter_free(p);
    return tap_done();
}

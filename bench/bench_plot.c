/* Benchmark of the plot module (run by scripts/bench plot): the Fig. 7
 * trajectory (the default scenario) as a live text frame (gnuplot's dumb
 * terminal and braille, at the TUI's 120 x 40 pane), and as a full-data
 * PNG. Prints key=value lines; figures, never pass/fail. Wall-clock times,
 * the median of several runs. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "flight.h"
#include "scenario.h"
#include "sj_clock.h"
#include "sj_plot.h"
#include "trajectory.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Median time of n plots (one warm-up first); -1 on failure. */
static double time_plot(SjPlotter *p, const SjPlotSeries *s, const SjPlotSpec *sp, int n,
                        SjErr *e)
{
    double t[64];
    if (n > 64) n = 64;
    if (sj_plot(p, s, 1, sp, NULL, e) < 0) return -1;
    for (int i = 0; i < n; i++) {
        double t0 = (1e3 * sj_monotonic_s());
        if (sj_plot(p, s, 1, sp, NULL, e) < 0) return -1;
        t[i] = (1e3 * sj_monotonic_s()) - t0;
    }
    qsort(t, (size_t)n, sizeof *t, cmp);
    return t[n / 2];
}

static int run(double out_dt, SjPlotter *p, const char *dir)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.output.dt = out_dt;
    SjTrajectory tr;
    sj_traj_init(&tr);
    SjErr e = {0};
    if (sj_simulate(&sc, NULL, &tr, &e) < 0 || sj_traj_rows(&tr, &e)) {
        fprintf(stderr, "bench_plot: simulate: %s\n", e.msg);
        sj_traj_free(&tr);
        return 1;
    }
    SjPlotColumn cols[SJ_NCOLS];
    for (int c = 0; c < SJ_NCOLS; c++) cols[c] = (SjPlotColumn){sj_columns[c].name, tr.col[c], 0, NULL};
    SjPlotSeries s = {.label = "fig7", .n = tr.n, .ncols = SJ_NCOLS, .cols = cols};
    const char *lh[] = {"L:H"};
    const char *f8[] = {"t:H", "t:V", "t:theta"};
    char png[1024];
    snprintf(png, sizeof png, "%s/bench.png", dir);

    SjPlotSpec text1 = {.term = SJ_PLOT_TEXT, .width = 100, .height = 30, .npanels = 1, .panels = lh};
    SjPlotSpec text3 = {.term = SJ_PLOT_TEXT, .width = 120, .height = 45, .npanels = 3, .panels = f8};
    /* the TUI's pane at 120 x 40: dumb and braille, H-L and Fig. 8 */
    SjPlotSpec dumb120 = {.term = SJ_PLOT_TEXT, .width = 120, .height = 40, .npanels = 1, .panels = lh};
    SjPlotSpec dumb120f8 = {.term = SJ_PLOT_TEXT, .width = 120, .height = 40, .npanels = 3, .panels = f8};
    SjPlotSpec br120 = {.term = SJ_PLOT_BRAILLE, .width = 120, .height = 40, .npanels = 1, .panels = lh};
    SjPlotSpec br120f8 = {.term = SJ_PLOT_BRAILLE, .width = 120, .height = 40, .npanels = 3, .panels = f8};
    SjPlotSpec png1 = {.path = png, .npanels = 1, .panels = lh};
    SjPlotSpec png3 = {.path = png, .npanels = 3, .panels = f8};
    struct {
        const char *name;
        SjPlotSpec *sp;
        int n;
        double target;
    } cases[] = {
        {"text_100x30_LH", &text1, 30, 50},
        {"text_120x45_fig8", &text3, 30, 50},
        {"dumb_120x40_LH", &dumb120, 30, 15},
        {"dumb_120x40_fig8", &dumb120f8, 30, 30},
        {"braille_120x40_LH", &br120, 30, 15},
        {"braille_120x40_fig8", &br120f8, 30, 30},
        {"png_1200x800_LH", &png1, 7, 500},
        {"png_1200x800_fig8", &png3, 7, 500},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double ms = time_plot(p, &s, cases[i].sp, cases[i].n, &e);
        if (ms < 0) {
            printf("case=%s rows=%zu error=\"%s\"\n", cases[i].name, tr.n, e.msg);
            continue;
        }
        int text = cases[i].sp->term == SJ_PLOT_TEXT || cases[i].sp->term == SJ_PLOT_BRAILLE;
        printf("case=%s rows=%zu points_per_series=%zu ms_per_frame=%.1f target_ms=%.0f\n",
               cases[i].name, tr.n, text && tr.n > 2000 ? (size_t)2000 : tr.n, ms,
               cases[i].target);
        fflush(stdout);
    }
    unlink(png);
    sj_traj_free(&tr);
    return 0;
}

int main(void)
{
    char dir[512];
    const char *base = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/skipjet-bench-XXXXXX", base && *base ? base : "/tmp");
    if (!mkdtemp(dir)) {
        perror("bench_plot: mkdtemp");
        return 1;
    }
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    double t0 = (1e3 * sj_monotonic_s());
    if (sj_plotter_check(p, &e) < 0) {
        printf("case=plot skipped=\"%s\"\n", e.msg);
        sj_plotter_free(p);
        rmdir(dir);
        return 0;
    }
    printf("case=gnuplot_start ms=%.1f\n", (1e3 * sj_monotonic_s()) - t0);
    int rc = run(1.0, p, dir);   /* the preset's 1 s rows */
    if (!rc) rc = run(0.1, p, dir); /* 0.1 s rows: ~43 000 */
    sj_plotter_free(p);
    rmdir(dir);
    return rc;
}

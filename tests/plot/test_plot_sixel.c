/* Sixel images: gnuplot's sixelgd terminal gives one DCS sequence sized to
 * the request (checked in the byte stream, since no test terminal shows
 * sixel), and when a terminal is taken to show sixel. Needs gnuplot with
 * sixelgd for the image (gnuplot-x11 has it), none for the decision. */
#include "plot_test.h"

static void test_wanted(void)
{
    unsetenv("SKIPJET_SIXEL");
    tap_ok(sj_plot_sixel_wanted("\033[?62;4;6;22c"), "DA1 with 4: sixel");
    tap_ok(sj_plot_sixel_wanted("\033[?64;1;2;4c"), "4 last: sixel");
    tap_ok(!sj_plot_sixel_wanted("\033[?62;22c"), "DA1 without 4: no sixel");
    tap_ok(!sj_plot_sixel_wanted("\033[?1;2c"), "a VT100 answer: no sixel");
    tap_ok(!sj_plot_sixel_wanted("\033[?62;44c") && !sj_plot_sixel_wanted("\033[?14c"),
           "44 and 14 are not 4");
    tap_ok(!sj_plot_sixel_wanted(NULL) && !sj_plot_sixel_wanted(""), "no answer: no sixel");
    setenv("SKIPJET_SIXEL", "1", 1);
    tap_ok(sj_plot_sixel_wanted(NULL), "SKIPJET_SIXEL=1: sixel without asking");
    setenv("SKIPJET_SIXEL", "0", 1);
    tap_ok(!sj_plot_sixel_wanted("\033[?62;4c"), "SKIPJET_SIXEL=0: never");
    unsetenv("SKIPJET_SIXEL");
}

/* The raster attributes of the first image: "Pan;Pad;Ph;Pv after ESC P ... q */
static int raster(const char *s, int *w, int *h)
{
    const char *q = strchr(s, 'q');
    if (!q || q[1] != '"') return 0;
    int a, b;
    return sscanf(q + 2, "%d;%d;%d;%d", &a, &b, w, h) == 4;
}

int main(void)
{
    test_wanted();
    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    if (!p || sj_plotter_check(p, &e) < 0) {
        sj_plotter_free(p);
        printf("# no gnuplot: the image tests skip\n");
        return tap_done();
    }
    TestTraj tr;
    test_traj_make(&tr, 3001, 0, "skip");
    const char *pan[] = {"L:H"};
    SjPlotSpec sp = {.term = SJ_PLOT_SIXEL, .width = 640, .height = 400, .npanels = 1,
                     .panels = pan, .title = "sixel"};
    SjPlotResult r;
    int rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
    if (rc == SJ_ENOTFOUND && strstr(e.msg, "sixelgd")) {
        printf("# %s: the image tests skip\n", e.msg);
    } else {
        const char *s = r.output ? r.output : "";
        size_t n = strlen(s);
        int w = 0, h = 0;
        tap_ok(rc == SJ_OK && r.term == SJ_PLOT_SIXEL && n > 1000, "a sixel image of %zu bytes%s%s",
               n, rc ? ": " : "", rc ? e.msg : "");
        tap_ok(n > 4 && s[0] == '\033' && s[1] == 'P' && strchr(s, 'q'),
               "it starts a DCS sixel sequence (ESC P ... q)");
        tap_ok(n > 4 && s[n - 2] == '\033' && s[n - 1] == '\\', "and ends it (ESC \\)");
        int sized = raster(s, &w, &h) && w == 640 && h == 400;
        tap_ok(sized, "sized to the request: %d x %d", w, h);
        int sixels = 0, bad = 0;
        const char *q = strchr(s, 'q');
        for (const char *c = q ? q + 1 : s; c < s + n - 2; c++) {
            if (*c >= '?' && *c <= '~') sixels++;
            else if (!strchr("\"#!;$-0123456789\r\n", *c)) bad++;
        }
        tap_ok(sixels > 1000 && !bad, "only sixel data inside (%d sixels, %d stray bytes)", sixels,
               bad);
        sp.width = 320;
        sp.height = 200;
        rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
        w = h = 0;
        sized = rc == SJ_OK && raster(r.output, &w, &h) && w == 320 && h == 200;
        tap_ok(sized, "a smaller pane, a smaller image (%d x %d)", w, h);
    }
    test_traj_free(&tr);
    sj_plotter_free(p);
    return tap_done();
}

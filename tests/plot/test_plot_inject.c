/* User text cannot run gnuplot commands: titles, legend labels, axis
 * labels, reference labels, font and file names with quotes, newlines and
 * backquotes are drawn as text through a real gnuplot, and no file that
 * such a payload tries to create appears. Needs gnuplot. */
#include "plot_test.h"

static char dir[512];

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
    test_outdir(dir, sizeof dir, "inject");
    char pwned[600];
    snprintf(pwned, sizeof pwned, "%s/pwned", dir);
    /* payloads, each trying to create the file "pwned" */
    char pay[6][1200];
    snprintf(pay[0], sizeof pay[0], "x'; system(\"touch %s\"); '", pwned);
    snprintf(pay[1], sizeof pay[1], "x\"; system(\"touch %s\"); print \"", pwned);
    snprintf(pay[2], sizeof pay[2], "x`touch %s`y", pwned);
    snprintf(pay[3], sizeof pay[3], "a\nsystem(\"touch %s\")\n", pwned);
    snprintf(pay[4], sizeof pay[4], "x' noenhanced\nsystem('touch %s')\nprint '", pwned);
    snprintf(pay[5], sizeof pay[5], "\\'; system('touch %s') #", pwned);
    const char *shown[6] = {"x'; system(", "x\"; system(", "x`touch", "a system(", "noenhanced",
                            "\\'; system("};

    SjPlotter *p = sj_plotter_new();
    SjErr e = {0};
    SjPlotResult r;
    TestTraj tr;
    test_traj_make(&tr, 1001, 0, "skip");
    for (int i = 0; i < 6; i++) {
        unlink(pwned);
        /* as the title, a series label, a reference label and an axis label */
        TestTraj t2;
        test_traj_make(&t2, 1001, 0.5, pay[i]);
        t2.cols[TC_H].label = pay[i];
        SjPlotSeries ss[2] = {tr.s, t2.s};
        SjPlotRef ref = {"H", 25000, pay[i]};
        const char *pan[] = {"L:H"};
        SjPlotSpec sp = {.term = SJ_PLOT_TEXT, .width = 200, .height = 40, .title = pay[i],
                         .npanels = 1, .panels = pan, .refs = &ref, .nrefs = 1,
                         .xlabel = pay[i], .ylabel = pay[i]};
        int rc = sj_plot(p, ss, 2, &sp, &r, &e);
        tap_ok(rc == SJ_OK && !file_exists(pwned),
               "payload %d in title, labels and legend runs nothing%s%s", i + 1, rc ? ": " : "",
               rc ? e.msg : "");
        tap_ok(rc == SJ_OK && text_has(&r, shown[i]), "payload %d is drawn as text ('%s')", i + 1,
               shown[i]);
        if (i == 0)
            for (int k = 0; k < 4 && rc == SJ_OK; k++) tap_diag("%s", r.lines[k]);
        /* and in a PNG, with the payload in the font name */
        char path[1024];
        snprintf(path, sizeof path, "%s/inject%d.png", dir, i);
        SjPlotSpec sp2 = sp;
        sp2.term = SJ_PLOT_AUTO;
        sp2.path = path;
        sp2.width = 500;
        sp2.height = 300;
        sp2.font = pay[i];
        rc = sj_plot(p, ss, 2, &sp2, &r, &e);
        tap_ok(!file_exists(pwned), "payload %d in a PNG (and its font) runs nothing (%s)", i + 1,
               rc ? e.msg : "ok");
        test_traj_free(&t2);
    }

    /* a file name with a quote, a backquote and a space is written as named */
    char path[1200];
    snprintf(path, sizeof path, "%s/it's a `plot`.png", dir);
    unlink(pwned);
    SjPlotSpec sp = {.path = path, .width = 300, .height = 200};
    int rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
    tap_ok(rc == SJ_OK && file_size(path) > 0 && !file_exists(pwned),
           "a file name with ' ` and a space is written as named%s%s", rc ? ": " : "",
           rc ? e.msg : "");
    snprintf(path, sizeof path, "%s/x'; system('touch %s'); '.png", dir, pwned);
    rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
    sp.path = path;
    rc = sj_plot(p, &tr.s, 1, &sp, &r, &e);
    tap_ok(!file_exists(pwned), "a file name payload runs nothing");

    /* Quotes in every string gnuplot gets: gnuplot 5.4 rejects some
     * spellings of a doubled quote ('''' for a lone '), so each string must
     * be drawn as given, whatever its quotes. */
    static const char *const quoted[] = {"'", "''", "it''s", "'''x", "a'", "''x''", "\"'\"",
                                         "x\\'"};
    for (int i = 0; i < (int)(sizeof quoted / sizeof quoted[0]); i++) {
        const char *q = quoted[i];
        char title[64], legend[64], reflabel[64], ylab[64], colname[64];
        snprintf(title, sizeof title, "T%s", q);
        snprintf(legend, sizeof legend, "S%s", q);
        snprintf(reflabel, sizeof reflabel, "R%s", q);
        snprintf(ylab, sizeof ylab, "Y%s", q);
        snprintf(colname, sizeof colname, "%s", q);
        TestTraj t2;
        test_traj_make(&t2, 501, 0.5, legend);
        t2.cols[TC_H].label = ylab;
        t2.cols[TC_M].name = colname; /* an unknown column, labelled by its name */
        SjPlotSeries ss[2] = {t2.s, tr.s}; /* the first series labels the axes */
        SjPlotRef ref = {"H", 25000, reflabel};
        char pq[80];
        snprintf(pq, sizeof pq, "t:%s", colname);
        const char *pan2[] = {"L:H", pq};
        SjPlotSpec sq = {.term = SJ_PLOT_TEXT, .width = 160, .height = 50, .title = title,
                         .npanels = 1, .panels = pan2, .refs = &ref, .nrefs = 1};
        rc = sj_plot(p, ss, 2, &sq, &r, &e);
        int shown_all = rc == SJ_OK && text_has(&r, title) && text_has(&r, legend) &&
                        text_has(&r, reflabel) && text_has(&r, ylab);
        tap_ok(shown_all, "[%s] in a title, legend, reference and axis label is drawn as is%s%s",
               q, rc ? ": " : "", rc ? e.msg : "");
        sq.npanels = 2;
        sq.panels = pan2;
        rc = sj_plot(p, ss, 2, &sq, &r, &e);
        tap_ok(rc == SJ_OK && text_has(&r, colname), "[%s] as a column name labels its axis%s%s",
               q, rc ? ": " : "", rc ? e.msg : "");
        /* a PNG named with it, in a font named with it */
        char qpath[1200];
        snprintf(qpath, sizeof qpath, "%s/q%d%s.png", dir, i, q);
        SjPlotSpec sf = sq;
        sf.term = SJ_PLOT_PNG;
        sf.path = qpath;
        sf.font = title;
        sf.width = 400;
        sf.height = 300;
        rc = sj_plot(p, ss, 2, &sf, &r, &e);
        tap_ok(rc == SJ_OK && file_size(qpath) > 0, "[%s] in a file and font name: written%s%s",
               q, rc ? ": " : "", rc ? e.msg : "");
        test_traj_free(&t2);
    }

    /* The marker that ends a batch cannot be forged by text gnuplot
     * prints: a title spelling the marker of the next batches (the dumb
     * terminal prints it) must not end those batches early. */
    {
        SjPlotter *p2 = sj_plotter_new();
        char forged[200];
        const char *pan1[] = {"L:H"};
        int good = 1;
        for (unsigned long seq = 2; seq < 6; seq++) {
            snprintf(forged, sizeof forged, "__SJSYNC__ %lu 0 forged", seq);
            SjPlotSpec sm = {.term = SJ_PLOT_TEXT, .width = 100, .height = 30, .title = forged,
                             .npanels = 1, .panels = pan1};
            rc = sj_plot(p2, &tr.s, 1, &sm, &r, &e);
            /* the whole page came back: the title and the x axis label */
            int whole = rc == SJ_OK && text_has(&r, "forged") && text_has(&r, "L [km]");
            if (!whole) {
                tap_diag("batch %lu: rc %d, title %d, x label %d", seq, rc,
                         rc == SJ_OK && text_has(&r, "forged"),
                         rc == SJ_OK && text_has(&r, "L [km]"));
                good = 0;
            }
        }
        tap_ok(good, "a title spelling the batch marker does not end the batch");
        sj_plotter_free(p2);
    }

    /* a panel name is a column name, never spliced into commands */
    char pan[1300];
    snprintf(pan, sizeof pan, "L:H'; system('touch %s'); '", pwned);
    const char *pans[] = {pan};
    SjPlotSpec sp3 = {.term = SJ_PLOT_TEXT, .npanels = 1, .panels = pans};
    rc = sj_plot(p, &tr.s, 1, &sp3, &r, &e);
    tap_ok(rc == SJ_EINVAL && !file_exists(pwned), "a panel payload is an unknown column: %s",
           e.msg);

    test_traj_free(&tr);
    sj_plotter_free(p);
    rm_rf_flat(dir);
    return tap_done();
}

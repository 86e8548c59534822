/* The plotter: turns series and a spec into data files plus one gnuplot
 * command batch (plot_layout.c and plot_panel.c), runs it, and returns
 * text lines or a finished file. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

/* {==== Plotter lifecycle ====} */

SjPlotter *sj_plotter_new(void)
{
    SjPlotter *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    gp_init(&p->gp);
    plot_tmp_init(&p->tmp);
    plot_tmp_register(&p->tmp);
    return p;
}

static void free_result(SjPlotter *p)
{
    if (p->lines) {
        for (int i = 0; i < p->nlines; i++) free(p->lines[i]);
        free(p->lines);
    }
    p->lines = NULL;
    p->nlines = 0;
    free(p->cells);
    p->cells = NULL;
    p->ncols = 0;
    free(p->path);
    p->path = NULL;
}

void sj_plotter_free(SjPlotter *p)
{
    if (!p) return;
    plot_tmp_unregister(&p->tmp);
    gp_free(&p->gp);
    plot_tmp_remove(&p->tmp);
    free_result(p);
    plot_buf_free(&p->cmds);
    free(p);
}

long sj_plotter_pid(const SjPlotter *p)
{
    return p && p->gp.pid > 0 ? (long)p->gp.pid : -1;
}

const char *sj_plotter_last_commands(const SjPlotter *p)
{
    return p && p->cmds.len ? p->cmds.s : "";
}

void sj_plotter_set_timeout(SjPlotter *p, int ms)
{
    if (p) p->gp.timeout_ms = ms > 0 ? ms : 60000;
}

int sj_plotter_check(SjPlotter *p, SjErr *err)
{
    return gp_ensure(&p->gp, err);
}

int sj_plotter_has_window(SjPlotter *p)
{
    return plot_window_term(&p->gp) != NULL;
}

/* Runs a batch, restarting a gnuplot that died since the last call (the
 * death of an idle process is only seen when the batch fails): a plot batch
 * is complete in itself, so it is safe to send again once. */
static int run_batch(SjPlotter *p, int retry, SjErr *err)
{
    int was_running = p->gp.pid > 0;
    int rc = gp_ensure(&p->gp, err);
    if (rc < 0) return rc;
    int died = 0;
    rc = gp_batch(&p->gp, p->cmds.s, p->cmds.len, &died, err);
    if (rc < 0 && died && retry && was_running) {
        rc = gp_ensure(&p->gp, err);
        if (rc < 0) return rc;
        rc = gp_batch(&p->gp, p->cmds.s, p->cmds.len, &died, err);
    }
    return rc;
}

/* {==== Drawing ====} */

static int check_args(const SjPlotSeries *s, int ns, const SjPlotSpec *sp, SjErr *err)
{
    if (ns < 0 || (ns > 0 && !s)) return sj_err(err, SJ_EINVAL, "plot: bad series list");
    if (ns > 64) return sj_err(err, SJ_EINVAL, "plot: at most 64 series (got %d)", ns);
    for (int i = 0; i < ns; i++)
        if (s[i].ncols < 0 || (s[i].ncols > 0 && !s[i].cols))
            return sj_err(err, SJ_EINVAL, "plot: series %d has a bad column list", i + 1);
    if (sp->nrefs < 0 || (sp->nrefs > 0 && !sp->refs))
        return sj_err(err, SJ_EINVAL, "plot.refs: bad reference-line list");
    return SJ_OK;
}

/* Everything before the commands: gnuplot (without it, every plot fails
 * with the same message), the terminal, the panels, the temporary files. */
static int prepare(Build *B, Target *tg, SjPlotStyle def_style, SjErr *err)
{
    SjPlotter *p = B->p;
    const SjPlotSpec *sp = B->sp;
    int rc = gp_ensure(&p->gp, err);
    if (rc == SJ_OK) rc = plot_choose_target(&p->gp, sp, tg, err);
    if (rc == SJ_OK)
        rc = plot_parse_panels(sp, B->s, B->ns, tg->term == SJ_PLOT_TEXT, B->pan, &B->npan, err);
    if (rc == SJ_OK && tg->term == SJ_PLOT_SIXEL && !gp_has_terminal(&p->gp, "sixelgd"))
        rc = sj_err(err, SJ_ENOTFOUND, "plot: this gnuplot has no sixelgd terminal for sixel "
                                       "images");
    /* braille needs the pbm terminal: without it, gnuplot's dumb one */
    if (rc == SJ_OK && tg->term == SJ_PLOT_BRAILLE && !gp_has_terminal(&p->gp, "pbm"))
        tg->term = SJ_PLOT_TEXT;
    if (rc < 0) return rc;
    B->style = sp->style != SJ_PLOT_STYLE_AUTO ? sp->style : def_style;
    B->max_points = sp->max_points > 0 ? sp->max_points
                    : sp->max_points < 0 || plot_is_file_term(tg->term) ? 0
                                                                        : LIVE_POINTS;
    rc = plot_tmp_dir(&p->tmp, err);
    if (rc == SJ_OK && plot_is_file_term(tg->term)) {
        rc = plot_tmp_output(&p->tmp, sp->path, err);
        tg->tmp = rc == SJ_OK ? p->tmp.out.tmp : NULL;
    }
    return rc;
}

static void fill_result(const SjPlotter *p, SjPlotTerm term, SjPlotResult *res)
{
    if (!res) return;
    res->term = term;
    res->nlines = p->nlines;
    res->ncols = p->ncols;
    res->cells = p->cells;
    res->lines = (const char *const *)p->lines;
    res->path = p->path;
    res->output = term == SJ_PLOT_SIXEL && p->gp.out.len ? p->gp.out.s : "";
    res->log = p->gp.log.len ? p->gp.log.s : "";
    if (term == SJ_PLOT_WINDOW) plot_zoom_take(p->gp.out.len ? p->gp.out.s : "", res);
}

int plot_draw(SjPlotter *p, const SjPlotSeries *s, int ns, const SjPlotSpec *spec,
              SjPlotStyle def_style, SjPlotResult *res, SjErr *err)
{
    SjPlotSpec zero = {0};
    const SjPlotSpec *sp = spec ? spec : &zero;
    if (res) memset(res, 0, sizeof *res);
    free_result(p);
    plot_buf_reset(&p->cmds);
    int rc = check_args(s, ns, sp, err);
    if (rc < 0) return rc;
    Target tg = {0};
    Build B = {.p = p, .s = s, .ns = ns, .sp = sp, .tg = &tg};
    rc = prepare(&B, &tg, def_style, err);
    int braille = tg.term == SJ_PLOT_BRAILLE;
    if (rc == SJ_OK) rc = braille ? plot_braille_build(&B, err) : plot_build(&B, err);
    if (rc == SJ_OK && (plot_is_file_term(tg.term) || tg.term == SJ_PLOT_SIXEL))
        plot_buf_puts(&p->cmds, "set output\n");
    if (rc == SJ_OK && p->cmds.oom) rc = sj_err(err, SJ_ENOMEM, "plot: out of memory");
    if (rc == SJ_OK) rc = run_batch(p, 1, err);
    if (rc == SJ_OK && braille) rc = plot_braille_take(&B, p->gp.out.len ? p->gp.out.s : "", err);
    if (rc == SJ_OK && tg.term == SJ_PLOT_TEXT) {
        rc = plot_take_text(p->gp.out.len ? p->gp.out.s : "", tg.w, tg.h,
                            sp->color != SJ_PLOT_MONO, &p->lines, err);
        if (rc == SJ_OK) p->nlines = tg.h;
    }
    if (p->tmp.out_open) {
        rc = plot_tmp_finish_output(&p->tmp, sp->path, rc, err);
        if (rc == SJ_OK && !(p->path = strdup(sp->path)))
            rc = sj_err(err, SJ_ENOMEM, "plot: out of memory");
    }
    /* gnuplot has read the data once it answered, so the files go now
     * (nothing is left behind if the program is killed later), except for
     * a window, which reads them again when the user zooms.
     * SKIPJET_PLOT_KEEP=1 keeps them, to rerun sj_plotter_last_commands. */
    if (tg.term != SJ_PLOT_WINDOW && !getenv("SKIPJET_PLOT_KEEP")) plot_tmp_remove(&p->tmp);
    if (rc < 0) {
        free_result(p);
        return rc;
    }
    fill_result(p, tg.term, res);
    return SJ_OK;
}

int sj_plot(SjPlotter *p, const SjPlotSeries *series, int nseries, const SjPlotSpec *spec,
            SjPlotResult *res, SjErr *err)
{
    if (!p) return sj_err(err, SJ_EINVAL, "plot: no plotter");
    return plot_draw(p, series, nseries, spec, SJ_PLOT_LINES, res, err);
}

/* {==== Raw commands ====} */

int sj_plotter_raw(SjPlotter *p, const char *cmds, SjPlotResult *res, SjErr *err)
{
    if (res) memset(res, 0, sizeof *res);
    if (!p) return sj_err(err, SJ_EINVAL, "plot: no plotter");
    free_result(p);
    plot_buf_reset(&p->cmds);
    plot_buf_puts(&p->cmds, cmds ? cmds : "");
    if (p->cmds.oom) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    /* Raw commands may have side effects, so they are never sent twice: an
     * empty batch first finds out whether an idle gnuplot died meanwhile. */
    int rc = gp_ensure(&p->gp, err);
    if (rc < 0) return rc;
    int died = 0;
    if (gp_batch(&p->gp, "", 0, &died, NULL) < 0 && died) {
        rc = gp_ensure(&p->gp, err);
        if (rc < 0) return rc;
    }
    rc = gp_batch(&p->gp, p->cmds.s, p->cmds.len, &died, err);
    if (res) {
        res->term = SJ_PLOT_AUTO;
        res->output = p->gp.out.len ? p->gp.out.s : "";
        res->log = p->gp.log.len ? p->gp.log.s : "";
    }
    return rc;
}

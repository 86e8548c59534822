/* Simulation and plot workers of the TUI (see tui_work.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_work.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "sj_clock.h"
#include "sj_plot.h"

const char *const tui_view_names[TUI_NVIEWS] = {"H-L", "V-t", "theta-t", "m-t", "Q-t", "Fig. 8",
                                                 "ground track"};
const char *const tui_view_files[TUI_NVIEWS] = {"HL", "Vt", "thetat", "mt", "Qt", "fig8", "track"};

TuiRun *tui_run_ref(TuiRun *r)
{
    if (r) atomic_fetch_add(&r->refs, 1);
    return r;
}

void tui_run_unref(TuiRun *r)
{
    if (r && atomic_fetch_sub(&r->refs, 1) == 1) {
        sj_traj_free(&r->tr);
        free(r);
    }
}

TuiRun *tui_run_simulate(const SjScenario *sc, atomic_int *cancel)
{
    TuiRun *r = calloc(1, sizeof *r);
    if (!r) return NULL;
    atomic_init(&r->refs, 1);
    r->sc = *sc;
    sj_traj_init(&r->tr);
    SjErr err = {0};
    double t0 = sj_monotonic_s();
    r->rc = sj_simulate(&r->sc, cancel, &r->tr, &err);
    /* the rows here, on the worker, before the run is shared (a
     * trajectory makes its rows on first use and is not shared while it
     * does) */
    SjErr rows_err = {0};
    int rows_rc = sj_traj_rows(&r->tr, &rows_err);
    if (rows_rc && r->rc >= 0) r->rc = rows_rc, err = rows_err;
    r->ms = 1e3 * (sj_monotonic_s() - t0);
    if (r->rc < 0) snprintf(r->err, sizeof r->err, "%s", err.msg);
    snprintf(r->label, sizeof r->label, "%s", sc->name[0] ? sc->name : "scenario");
    /* the driver's work space is only needed while running */
    return r;
}

/* {==== the workers' state ====} */

typedef struct SimWorker {
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int started, quit;
    int has_req;
    SjScenario req;
    unsigned long req_gen;
    atomic_int cancel;
    int running;
    TuiRun *done;
} SimWorker;

/* one pending request and one result not taken yet of each kind; a file
 * goes first, then the window, then the pane */
typedef struct PlotWorker {
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int started, quit, running;
    int has[TUI_PLOT_NKINDS];
    TuiPlotReq req[TUI_PLOT_NKINDS];
    char file_path[1024];
    TuiPlotOut *out[TUI_PLOT_NKINDS];
} PlotWorker;

struct TuiWork {
    int wake_fd;
    SimWorker S;
    PlotWorker P;
};

static void wake(TuiWork *w)
{
    if (w->wake_fd >= 0) {
        char c = 'w';
        ssize_t n = write(w->wake_fd, &c, 1);
        (void)n;
    }
}

/* {==== simulation worker ====} */

static void *sim_main(void *arg)
{
    TuiWork *w = arg;
    SimWorker *S = &w->S;
    SjScenario *sc = malloc(sizeof *sc);
    if (!sc) return NULL;
    pthread_mutex_lock(&S->mu);
    for (;;) {
        while (!S->quit && !S->has_req) pthread_cond_wait(&S->cv, &S->mu);
        if (S->quit) break;
        *sc = S->req;
        unsigned long gen = S->req_gen;
        S->has_req = 0;
        S->cancel = 0;
        S->running = 1;
        pthread_mutex_unlock(&S->mu);
        TuiRun *r = tui_run_simulate(sc, &S->cancel);
        pthread_mutex_lock(&S->mu);
        S->running = 0;
        if (!r) continue;
        r->gen = gen;
        if (S->has_req || S->quit) { /* superseded */
            tui_run_unref(r);
            continue;
        }
        if (S->done) tui_run_unref(S->done);
        S->done = r;
        wake(w);
    }
    pthread_mutex_unlock(&S->mu);
    free(sc);
    return NULL;
}

void tui_sim_request(TuiWork *w, const SjScenario *sc, unsigned long gen)
{
    SimWorker *S = &w->S;
    pthread_mutex_lock(&S->mu);
    S->req = *sc;
    S->req_gen = gen;
    S->has_req = 1;
    S->cancel = 1; /* a newer change supersedes the running one */
    pthread_cond_signal(&S->cv);
    pthread_mutex_unlock(&S->mu);
}

TuiRun *tui_sim_take(TuiWork *w)
{
    pthread_mutex_lock(&w->S.mu);
    TuiRun *r = w->S.done;
    w->S.done = NULL;
    pthread_mutex_unlock(&w->S.mu);
    return r;
}

int tui_sim_busy(TuiWork *w)
{
    pthread_mutex_lock(&w->S.mu);
    int b = w->S.running || w->S.has_req;
    pthread_mutex_unlock(&w->S.mu);
    return b;
}

/* {==== plot worker ====} */

void tui_plot_out_free(TuiPlotOut *o)
{
    if (!o) return;
    for (int i = 0; o->lines && i < o->nlines; i++) free(o->lines[i]);
    free(o->lines);
    free(o->cells);
    free(o->sixel);
    free(o);
}

static void req_release(TuiPlotReq *rq)
{
    tui_run_unref(rq->run);
    tui_run_unref(rq->pin);
    rq->run = rq->pin = NULL;
}

/* the run's columns (without the engine's unless bars); returns how many */
static int fill_cols(SjPlotColumn *c, const TuiRun *r, int bars)
{
    int k = 0;
    for (int i = 0; i < SJ_NCOLS; i++) {
        if ((i == SJ_COL_ENGINE && !bars) || !sj_traj_has(&r->tr, i)) continue;
        c[k].name = sj_columns[i].name;
        c[k].v = r->tr.col[i];
        c[k].scale = 0;
        c[k].label = NULL;
        k++;
    }
    return k;
}

/* The series of a request: the pinned run first, so the current one is
 * drawn over it. Returns how many. */
static int fill_series(const TuiPlotReq *rq, SjPlotSeries *s, SjPlotColumn c[][SJ_NCOLS])
{
    int ns = 0;
    const TuiRun *runs[2] = {rq->pin, rq->run};
    for (int i = 0; i < 2; i++) {
        const TuiRun *r = runs[i];
        if (!r || r->tr.n < 2) continue;
        int bars = (rq->bars || rq->view == TUI_VIEW_TRACK) && i == 1;
        int nc = fill_cols(c[ns], r, bars);
        s[ns].label = i == 0 ? rq->pin_label : r->label;
        s[ns].n = r->tr.n;
        s[ns].ncols = nc;
        s[ns].cols = c[ns];
        ns++;
    }
    return ns;
}

static void plot_spec(const TuiPlotReq *rq, int ns, SjPlotSpec *sp, char *title, size_t n)
{
    static const char *const pan[TUI_NVIEWS][3] = {
        {"L:H"}, {"t:V"}, {"t:theta"}, {"t:m"}, {"t:Q"}, {"t:H", "t:V", "t:theta"}, {"lon:lat"},
    };
    memset(sp, 0, sizeof *sp);
    sp->npanels = rq->view == TUI_VIEW_FIG8 ? 3 : 1;
    sp->panels = pan[rq->view];
    sp->no_engine = !rq->bars && rq->view != TUI_VIEW_TRACK; /* a track marks its burns */
    sp->no_key = ns < 2 && rq->kind == TUI_PLOT_PANE;
    if (rq->kind != TUI_PLOT_PANE) {
        sp->term = rq->kind == TUI_PLOT_WINDOW ? SJ_PLOT_WINDOW : rq->term;
        sp->path = rq->file;
        snprintf(title, n, "%s: %s", rq->run ? rq->run->label : "skipjet", tui_view_names[rq->view]);
        sp->title = title;
    } else if (rq->sixel_w > 0 && rq->sixel_h > 0) {
        sp->term = SJ_PLOT_SIXEL;
        sp->width = rq->sixel_w;
        sp->height = rq->sixel_h;
    } else {
        sp->term = rq->braille ? SJ_PLOT_BRAILLE : SJ_PLOT_TEXT;
        sp->width = rq->w;
        sp->height = rq->h;
        sp->color = SJ_PLOT_MONO;
    }
}

/* the pane's plot: a sixel image, braille cells, or lines of text */
static void copy_lines(TuiPlotOut *o, const SjPlotResult *res)
{
    if (res->term == SJ_PLOT_SIXEL) {
        o->sixel = strdup(res->output ? res->output : "");
        return;
    }
    if (res->term == SJ_PLOT_BRAILLE && res->cells && res->ncols > 0) {
        size_t n = (size_t)res->nlines * (size_t)res->ncols;
        if (!(o->cells = malloc(n * sizeof *o->cells))) return;
        memcpy(o->cells, res->cells, n * sizeof *o->cells);
        o->nlines = res->nlines, o->ncols = res->ncols;
        return;
    }
    o->lines = calloc((size_t)(res->nlines > 0 ? res->nlines : 1), sizeof *o->lines);
    if (!o->lines) return;
    for (int i = 0; i < res->nlines; i++) {
        o->lines[i] = strdup(res->lines[i]);
        if (!o->lines[i]) break;
        o->nlines = i + 1;
    }
}

static TuiPlotOut *do_plot(SjPlotter *pl, const TuiPlotReq *rq)
{
    TuiPlotOut *o = calloc(1, sizeof *o);
    if (!o) return NULL;
    o->kind = rq->kind;
    o->run_gen = rq->run ? rq->run->gen : 0;
    SjPlotColumn c[2][SJ_NCOLS];
    SjPlotSeries s[2];
    char title[160];
    int ns = fill_series(rq, s, c);
    o->nseries = ns;
    if (!ns) {
        o->rc = SJ_EINVAL;
        snprintf(o->msg, sizeof o->msg, "no trajectory to plot");
        return o;
    }
    const TuiRun *last = rq->run ? rq->run : rq->pin;
    if (rq->view == TUI_VIEW_TRACK && last && !sj_traj_has(&last->tr, SJ_COL_LAT)) {
        o->rc = SJ_EINVAL;
        snprintf(o->msg, sizeof o->msg, "ground track: this run has no lat, lon (set %s)", SJ_EARTH_NEEDS);
        return o;
    }
    SjPlotSpec sp;
    plot_spec(rq, ns, &sp, title, sizeof title);
    SjPlotResult res;
    SjErr err = {0};
    o->rc = sj_plot(pl, s, ns, &sp, &res, &err);
    if (o->rc == SJ_ENOTFOUND && sp.term == SJ_PLOT_SIXEL) { /* no sixelgd: braille */
        o->no_sixel = 1;
        TuiPlotReq cells = *rq;
        cells.sixel_w = cells.sixel_h = 0;
        plot_spec(&cells, ns, &sp, title, sizeof title);
        o->rc = sj_plot(pl, s, ns, &sp, &res, &err);
    }
    o->term = o->rc < 0 ? sp.term : res.term;
    if (o->rc < 0) snprintf(o->msg, sizeof o->msg, "%s%s", strncmp(err.msg, "plot:", 5) ? "plot: " : "", err.msg);
    else if (rq->kind == TUI_PLOT_FILE) snprintf(o->path, sizeof o->path, "%s", res.path ? res.path : rq->file);
    else if (rq->kind == TUI_PLOT_PANE) copy_lines(o, &res);
    else if (rq->kind == TUI_PLOT_WINDOW) o->zoomed = res.zoomed, memcpy(o->range, res.range, sizeof o->range);
    return o;
}

/* the most urgent kind with a request pending, or -1 */
static int next_kind(const PlotWorker *P)
{
    static const int order[TUI_PLOT_NKINDS] = {TUI_PLOT_FILE, TUI_PLOT_WINDOW, TUI_PLOT_PANE};
    for (int i = 0; i < TUI_PLOT_NKINDS; i++)
        if (P->has[order[i]]) return order[i];
    return -1;
}

/* The window has a gnuplot of its own, started when it is first asked
 * for: it keeps the window (and its data files, read again as the user
 * zooms) while the pane's gnuplot goes on drawing; at the end its window
 * stays open (persist). */
static void *plot_main(void *arg)
{
    TuiWork *w = arg;
    PlotWorker *P = &w->P;
    SjPlotter *pl = sj_plotter_new(), *win = NULL;
    if (pl) sj_plotter_set_timeout(pl, 8000);
    pthread_mutex_lock(&P->mu);
    for (;;) {
        int k;
        while (!P->quit && (k = next_kind(P)) < 0) pthread_cond_wait(&P->cv, &P->mu);
        if (P->quit) break;
        TuiPlotReq rq = P->req[k];
        P->has[k] = 0;
        P->running = 1;
        pthread_mutex_unlock(&P->mu);
        if (k == TUI_PLOT_WINDOW && !win && (win = sj_plotter_new())) sj_plotter_set_timeout(win, 8000);
        SjPlotter *use = k == TUI_PLOT_WINDOW ? win : pl;
        TuiPlotOut *o = NULL;
        if (use) o = do_plot(use, &rq);
        else if ((o = calloc(1, sizeof *o))) o->kind = k, o->rc = SJ_ENOMEM, snprintf(o->msg, sizeof o->msg, "plot: out of memory");
        req_release(&rq);
        pthread_mutex_lock(&P->mu);
        P->running = 0;
        if (o) {
            tui_plot_out_free(P->out[k]);
            P->out[k] = o;
            wake(w);
        }
    }
    pthread_mutex_unlock(&P->mu);
    sj_plotter_free(pl);
    sj_plotter_free(win);
    return NULL;
}

void tui_plot_request(TuiWork *w, const TuiPlotReq *rq)
{
    PlotWorker *P = &w->P;
    pthread_mutex_lock(&P->mu);
    TuiPlotReq *slot = &P->req[rq->kind];
    if (P->has[rq->kind]) req_release(slot);
    *slot = *rq;
    tui_run_ref(slot->run);
    tui_run_ref(slot->pin);
    if (rq->kind == TUI_PLOT_FILE) {
        snprintf(P->file_path, sizeof P->file_path, "%s", rq->file);
        slot->file = P->file_path;
    }
    P->has[rq->kind] = 1;
    pthread_cond_signal(&P->cv);
    pthread_mutex_unlock(&P->mu);
}

TuiPlotOut *tui_plot_take(TuiWork *w)
{
    PlotWorker *P = &w->P;
    pthread_mutex_lock(&P->mu);
    TuiPlotOut *o = NULL;
    for (int k = TUI_PLOT_NKINDS - 1; k >= 0 && !o; k--) o = P->out[k], P->out[k] = NULL;
    pthread_mutex_unlock(&P->mu);
    return o;
}

int tui_plot_busy(TuiWork *w)
{
    PlotWorker *P = &w->P;
    pthread_mutex_lock(&P->mu);
    int b = P->running || next_kind(P) >= 0;
    pthread_mutex_unlock(&P->mu);
    return b;
}

/* {==== start / stop ====} */

TuiWork *tui_work_new(int fd)
{
    TuiWork *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->wake_fd = fd;
    pthread_mutex_init(&w->S.mu, NULL);
    pthread_cond_init(&w->S.cv, NULL);
    pthread_mutex_init(&w->P.mu, NULL);
    pthread_cond_init(&w->P.cv, NULL);
    w->S.started = pthread_create(&w->S.th, NULL, sim_main, w) == 0;
    w->P.started = w->S.started && pthread_create(&w->P.th, NULL, plot_main, w) == 0;
    if (!w->P.started) {
        tui_work_free(w);
        return NULL;
    }
    return w;
}

void tui_work_free(TuiWork *w)
{
    if (!w) return;
    if (w->S.started) {
        pthread_mutex_lock(&w->S.mu);
        w->S.quit = 1;
        w->S.cancel = 1;
        pthread_cond_signal(&w->S.cv);
        pthread_mutex_unlock(&w->S.mu);
        pthread_join(w->S.th, NULL);
    }
    tui_run_unref(w->S.done);
    if (w->P.started) {
        pthread_mutex_lock(&w->P.mu);
        w->P.quit = 1;
        pthread_cond_signal(&w->P.cv);
        pthread_mutex_unlock(&w->P.mu);
        pthread_join(w->P.th, NULL);
    }
    for (int k = 0; k < TUI_PLOT_NKINDS; k++) {
        if (w->P.has[k]) req_release(&w->P.req[k]);
        tui_plot_out_free(w->P.out[k]);
    }
    pthread_mutex_destroy(&w->S.mu);
    pthread_cond_destroy(&w->S.cv);
    pthread_mutex_destroy(&w->P.mu);
    pthread_cond_destroy(&w->P.cv);
    free(w);
}

/* The skipjet TUI's main loop: startup and teardown of a session, and the
 * loop that takes finished runs and plots, reads keys and redraws. The
 * terminal is in tui_term.c, the screen in tui_draw.c, the keys in
 * tui_actions.c, the model in tui_model.c, the background work in
 * tui_work.c and tui_optim.c. Nothing is written to stdout or stderr while
 * curses owns the terminal: both go into the console for that time. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#ifndef _XOPEN_SOURCE_EXTENDED
#define _XOPEN_SOURCE_EXTENDED 1
#endif
#include "tui.h"

#include <curses.h>
#include <errno.h>
#include <locale.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "tui_actions.h"
#include "sj_clock.h"
#include "tui_app.h"
#include "tui_console.h"
#include "tui_draw.h"
#include "tui_model.h"
#include "tui_montecarlo.h"
#include "tui_optim.h"
#include "tui_prompt.h"
#include "tui_recover.h"
#include "tui_term.h"

static void log_add(Tui *t, const char *s)
{
    TuiLog *g = &t->log;
    int last = (g->first + g->n - 1) % TUI_LOG_KEEP;
    if (g->n && !strcmp(g->line[last], s)) return;
    char *d = strdup(s);
    if (!d) return;
    if (g->n < TUI_LOG_KEEP) {
        g->line[(g->first + g->n++) % TUI_LOG_KEEP] = d;
    } else {
        free(g->line[g->first]);
        g->line[g->first] = d;
        g->first = (g->first + 1) % TUI_LOG_KEEP;
    }
}

void tui_log_free(Tui *t)
{
    for (int i = 0; i < t->log.n; i++) free(t->log.line[(t->log.first + i) % TUI_LOG_KEEP]);
    t->log.n = t->log.first = 0;
}

void tui_msg(Tui *t, int err, const char *fmt, ...)
{
    char full[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(full, sizeof full, fmt, ap);
    va_end(ap);
    if (full[0]) log_add(t, full);
    /* the status line: the first line of a multi-line message */
    snprintf(t->msg, sizeof t->msg, "%.*s", (int)strcspn(full, "\n"), full);
    t->msg_err = err;
}

/* {==== results from the workers ====} */

static void take_run(Tui *t, TuiRun *r)
{
    tui_run_unref(t->run);
    t->run = r;
    tui_request_plot(t);
}

/* the window's answer: a window, or why there is none (it closes then) */
static void take_window(Tui *t, const TuiPlotOut *p)
{
    if (p->rc < 0 || p->term != SJ_PLOT_WINDOW) {
        t->window = 0;
        if (p->rc < 0) tui_msg(t, 1, "window: %s", p->msg);
        else tui_msg(t, 1, "window: this gnuplot has no window terminal (install gnuplot-qt or gnuplot-x11)");
    } else if (t->window == 1) {
        t->window = 2;
        t->window_zoomed = 0;
        tui_msg(t, 0, "gnuplot window open: it follows every edit (w stops that; it stays open)");
    }
    if (p->rc < 0 || p->term != SJ_PLOT_WINDOW || p->zoomed == t->window_zoomed) return;
    t->window_zoomed = p->zoomed;
    if (p->zoomed)
        tui_msg(t, 0, "window: zoom kept at x %.6g to %.6g, y %.6g to %.6g (u in the window shows the whole plot)",
                p->range[0], p->range[1], p->range[2], p->range[3]);
    else tui_msg(t, 0, "window: the whole plot again");
}

static void take_plot(Tui *t, TuiPlotOut *p)
{
    if (p->kind != TUI_PLOT_PANE) {
        if (p->kind == TUI_PLOT_WINDOW) take_window(t, p);
        else if (p->rc < 0) tui_msg(t, 1, "%s", p->msg);
        else tui_msg(t, 0, "wrote %s", p->path);
        tui_plot_out_free(p);
        return;
    }
    if (p->run_gen == t->gen && t->req_ms > 0) {
        t->latency_ms = 1e3 * sj_monotonic_s() - t->req_ms;
        t->req_ms = 0;
    }
    if (p->no_sixel && t->term.sixel) {
        t->term.sixel = 0;
        tui_msg(t, 1, "this gnuplot has no sixelgd terminal (gnuplot-x11 or gnuplot-qt has it): braille");
    }
    tui_plot_out_free(t->plot);
    t->plot = p;
}

static void take_results(Tui *t)
{
    TuiRun *r = tui_sim_take(t->work);
    if (r && r->gen == t->gen) {
        snprintf(r->label, sizeof r->label, "%s", t->name);
        if (r->rc < 0) tui_msg(t, 1, "%s", r->err);
        take_run(t, r);
        tui_model_set_traj(t);
    } else if (r) {
        tui_run_unref(r);
    }
    TuiRun *o = tui_optim_take_run(t->opt);
    if (o) take_run(t, o);
    TuiPlotOut *p;
    while ((p = tui_plot_take(t->work))) take_plot(t, p);
}

/* {==== the wake-up and capture pipes ====} */

static void on_interrupt(Tui *t)
{
    if (tui_optim_state(t->opt) == OPT_RUNNING) tui_optim_stop(t->opt);
    else if (tui_mc_state(t->mc) == MC_RUNNING) tui_mc_stop(t->mc);
    else if (t->mode == MODE_PROMPT) tui_prompt_cancel(t);
    else tui_msg(t, 0, "Ctrl-C: nothing to stop (q quits)");
}

static void drain(Tui *t, int fd, int console)
{
    char buf[4096];
    ssize_t n;
    while ((n = read(fd, buf, sizeof buf)) > 0) {
        if (console) tui_console_append(t, buf, (size_t)n, CL_OUT);
        else
            for (ssize_t i = 0; i < n; i++)
                if (buf[i] == WAKE_INTERRUPT) on_interrupt(t);
    }
}

/* The terminal went away (pane killed, ssh dropped) when poll says fd 0
 * hung up, or says it is readable again and again while no key comes
 * (reads give EOF or EIO): then the session ends as on SIGHUP, which may
 * not come (a shell that ignores it, a process in another session), and
 * never spins on the dead tty. */
enum { TTY_DEAD_SPINS = 100 };
static int tty_gone(Tui *t, short revents, int keys, int *spins)
{
    if (revents & (POLLHUP | POLLERR | POLLNVAL)) *spins = TTY_DEAD_SPINS;
    else if ((revents & POLLIN) && !keys) ++*spins;
    else *spins = 0;
    if (*spins < TTY_DEAD_SPINS) return 0;
    t->quit = 1;
    if (!t->quit_signal) t->quit_signal = SIGHUP;
    return 1;
}

static void loop(Tui *t)
{
    int spins = 0;
    while (!t->quit) {
        take_results(t);
        tui_optim_poll(t);
        tui_mc_poll(t);
        if (LINES != t->H || COLS != t->W) {
            /* a resized terminal may have reflowed what it showed (tmux
             * does): repaint every cell, not only those curses changed */
            clearok(curscr, TRUE);
            tui_request_plot(t);
        }
        tui_draw(t);
        int cap = t->term.cap[0];
        struct pollfd fds[3] = {{0, POLLIN, 0}, {t->term.wake[0], POLLIN, 0}, {cap, POLLIN, 0}};
        int busy = tui_sim_busy(t->work) || tui_plot_busy(t->work) || tui_optim_state(t->opt) == OPT_RUNNING ||
                   tui_mc_state(t->mc) == MC_RUNNING;
        int wait = busy ? 100 : 1000, due = tui_recover_tick(t);
        int pr = poll(fds, cap >= 0 ? 3 : 2, due >= 0 && due < wait ? due : wait);
        if (pr < 0 && errno != EINTR) break;
        if (fds[1].revents & POLLIN) drain(t, t->term.wake[0], 0);
        if (cap >= 0 && (fds[2].revents & POLLIN)) drain(t, cap, 1);
        wint_t wc;
        int rc, keys = 0;
        while (!t->quit && (rc = get_wch(&wc)) != ERR) tui_key(t, rc == KEY_CODE_YES, wc), keys++;
        if (tty_gone(t, fds[0].revents, keys, &spins)) break;
    }
}

/* {==== a session ====} */

static void session_free(Tui *t)
{
    tui_mc_free(t->mc);
    tui_optim_free(t->opt);
    tui_work_free(t->work);
    tui_term_stop(t);
    tui_run_unref(t->run);
    tui_run_unref(t->pin);
    tui_plot_out_free(t->plot);
    tui_history_free(&t->con.hist);
    tui_console_clear(t);
    tui_log_free(t);
    tui_model_free(t);
    tui_term_close(t);
    free(t);
}

/* everything up to the first frame; 0, or the exit status with a message
 * on stderr */
static int session_start(Tui *t, const char *file)
{
    char err[512];
    if (tui_term_pipe(t) != 0) {
        fprintf(stderr, "skipjet: pipe: %s\n", strerror(errno));
        return 1;
    }
    if (tui_model_init(t, file, err, sizeof err) != 0) {
        fprintf(stderr, "skipjet: %s\n", err);
        return 1;
    }
    tui_history_load(&t->con.hist);
    if (tui_term_start(t) != 0) {
        tui_term_stop(t);
        fprintf(stderr, "skipjet: cannot start the terminal UI (TERM=%s)\n", getenv("TERM") ? getenv("TERM") : "");
        return 2;
    }
    tui_term_signals(t);
    t->work = tui_work_new(t->term.wake[1]);
    t->opt = tui_optim_new(t->term.wake[1]);
    t->mc = tui_mc_new(t->term.wake[1]);
    if (!t->work || !t->opt || !t->mc) {
        tui_term_stop(t);
        fprintf(stderr, "skipjet: cannot start the worker threads\n");
        return 1;
    }
    /* after setlocale; NO_COLOR or a non-UTF-8 locale: text, unless the
     * terminal shows sixel images */
    t->braille = sj_plot_braille_ok() || t->term.sixel;
    tui_console_line(t, "-- skipjet Lua console: `scenario`, `traj`, sj = require \"skipjet\"; ? for help",
                     CL_INFO);
    tui_model_simulate(t);
    return 0;
}

int sj_tui_main(const char *file)
{
    if (!isatty(0) || !isatty(1)) {
        fprintf(stderr, "skipjet: the TUI needs a terminal (stdin and stdout); "
                        "use 'skipjet run SCRIPT.lua' to run scripts without one\n");
        return 2;
    }
    setlocale(LC_ALL, "");
    Tui *t = calloc(1, sizeof *t);
    if (!t) {
        fprintf(stderr, "skipjet: out of memory\n");
        return 1;
    }
    int rc = session_start(t, file);
    if (rc == 0) {
        tui_recover_start(t, 1);
        loop(t);
        tui_recover_finish(t);
    }
    if (rc == 0 && t->quit_signal) rc = 128 + t->quit_signal;
    session_free(t);
    return rc;
}

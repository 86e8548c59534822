/* The terminal under the TUI (see tui_term.h). */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#ifndef _XOPEN_SOURCE_EXTENDED
#define _XOPEN_SOURCE_EXTENDED 1
#endif
#include "tui_term.h"

#include <curses.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include "script.h"
#include "tui_sixel.h"

/* The session the signal handlers act on (a handler gets no argument). */
static Tui *sig_tui;

static void restore_fds(Tui *t)
{
    if (t->term.saved_out >= 0) dup2(t->term.saved_out, 1);
    if (t->term.saved_err >= 0) dup2(t->term.saved_err, 2);
}

static void wake(Tui *t, char c)
{
    ssize_t n = write(t->term.wake[1], &c, 1);
    (void)n;
}

static void on_sigint(int sig)
{
    (void)sig;
    int e = errno;
    if (sig_tui->lua_busy) sj_script_interrupt();
    else wake(sig_tui, WAKE_INTERRUPT);
    errno = e;
}

static void on_term(int sig)
{
    int e = errno;
    sig_tui->quit = 1;
    sig_tui->quit_signal = sig;
    if (sig_tui->lua_busy) sj_script_interrupt();
    wake(sig_tui, WAKE_QUIT);
    errno = e;
}

static void on_crash(int sig)
{
    if (sig_tui->term.on) endwin();
    restore_fds(sig_tui);
    signal(sig, SIG_DFL);
    raise(sig);
}

void tui_term_signals(Tui *t)
{
    sig_tui = t;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    sa.sa_handler = on_sigint;
    sigaction(SIGINT, &sa, NULL);
    sa.sa_handler = on_term;
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    sa.sa_handler = on_crash;
    int crash[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
    for (size_t i = 0; i < sizeof crash / sizeof crash[0]; i++) sigaction(crash[i], &sa, NULL);
}

static void nonblock(int fd)
{
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
    fcntl(fd, F_SETFD, FD_CLOEXEC);
}

int tui_term_pipe(Tui *t)
{
    t->term.wake[0] = t->term.wake[1] = t->term.cap[0] = t->term.cap[1] = -1;
    t->term.saved_out = t->term.saved_err = t->term.tty = -1;
    if (pipe(t->term.wake) != 0) return -1;
    nonblock(t->term.wake[0]);
    nonblock(t->term.wake[1]);
    return 0;
}

/* stdout and stderr into the console from now on */
static void capture_output(Tui *t)
{
    TuiTerm *m = &t->term;
    if (pipe(m->cap) != 0) {
        m->cap[0] = m->cap[1] = -1;
        return;
    }
    nonblock(m->cap[0]);
    nonblock(m->cap[1]);
    fflush(stdout);
    fflush(stderr);
    m->saved_out = dup(1);
    m->saved_err = dup(2);
    dup2(m->cap[1], 1);
    dup2(m->cap[1], 2);
    setvbuf(stdout, NULL, _IOLBF, 0);
}

/* the xterm 256-colour index nearest to "#rrggbb": the 6x6x6 cube or the
 * grey ramp, whichever is closer */
static int nearest_256(const char *hex)
{
    unsigned rgb = (unsigned)strtoul(hex + 1, NULL, 16);
    int c[3] = {(int)(rgb >> 16) & 255, (int)(rgb >> 8) & 255, (int)rgb & 255};
    static const int level[6] = {0, 95, 135, 175, 215, 255};
    int idx[3], cube_d = 0;
    for (int i = 0; i < 3; i++) {
        int best = 0;
        for (int l = 1; l < 6; l++)
            if (abs(level[l] - c[i]) < abs(level[best] - c[i])) best = l;
        idx[i] = best;
        cube_d += (level[best] - c[i]) * (level[best] - c[i]);
    }
    int mean = (c[0] + c[1] + c[2]) / 3, g = mean < 8 ? 0 : mean > 238 ? 23 : (mean - 8 + 5) / 10;
    int gv = 8 + 10 * g, grey_d = 0;
    for (int i = 0; i < 3; i++) grey_d += (gv - c[i]) * (gv - c[i]);
    return grey_d < cube_d ? 232 + g : 16 + 36 * idx[0] + 6 * idx[1] + idx[2];
}

static void init_colors(Tui *t)
{
    t->term.color = 0;
    const char *nc = getenv("NO_COLOR");
    if (!has_colors() || (nc && *nc)) return;
    start_color();
    use_default_colors();
    t->term.color = 1;
    init_pair(C_HEAD, COLOR_BLACK, COLOR_CYAN);
    init_pair(C_SEL, COLOR_BLACK, COLOR_YELLOW);
    init_pair(C_GROUP, COLOR_YELLOW, -1);
    init_pair(C_ERR, COLOR_RED, -1);
    init_pair(C_OK, COLOR_GREEN, -1);
    init_pair(C_DIM, COLOR_BLUE, -1);
    init_pair(C_CURVE1, COLOR_CYAN, -1);
    init_pair(C_CURVE2, COLOR_MAGENTA, -1);
    init_pair(C_WARN, COLOR_YELLOW, -1);
    init_pair(C_MOD, COLOR_GREEN, -1);
    init_pair(C_IN, COLOR_CYAN, -1);
    /* a braille plot's cells: with 256 colours the nearest to the PNG
     * palette (sj_plot_cell_rgb), else the 8 of sj_plot_cell_ansi (30-37;
     * 39 the default); text and axes stay in the default colour */
    for (int k = 0; k < C_NCELL; k++) {
        int sgr = sj_plot_cell_ansi(k), fg = sgr >= 30 && sgr <= 37 ? sgr - 30 : -1;
        if (COLORS >= 256 && k >= SJ_PLOT_CELL_ENGINE) fg = nearest_256(sj_plot_cell_rgb(k));
        init_pair((short)(C_CELL0 + k), (short)fg, -1);
    }
}

int tui_term_start(Tui *t)
{
    /* asked before curses reads keys, so the answer is not taken for keys */
    unsigned char typed[64];
    int ntyped = 0;
    t->term.sixel = tui_sixel_detect(typed, (int)sizeof typed, &ntyped);
    int tty = dup(1);
    t->term.tty = tty;
    FILE *out = tty >= 0 ? fdopen(tty, "w") : NULL;
    if (!out) return -1;
    SCREEN *screen = newterm(NULL, out, stdin);
    if (!screen) return -1;
    set_term(screen);
    t->term.screen = screen;
    while (ntyped > 0) ungetch(typed[--ntyped]); /* keys typed during the query */
    t->term.on = 1;
    capture_output(t);
    cbreak(); /* not raw: Ctrl-C stays a signal */
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    nodelay(stdscr, TRUE);
    set_escdelay(25);
    /* Ctrl-S and Ctrl-O are keys here, not flow control or discard */
    struct termios tio;
    if (tcgetattr(0, &tio) == 0) {
        tio.c_iflag &= ~(tcflag_t)(IXON | IXOFF);
        tio.c_lflag &= ~(tcflag_t)IEXTEN;
        tcsetattr(0, TCSANOW, &tio);
        def_prog_mode();
    }
    init_colors(t);
    return 0;
}

void tui_term_stop(Tui *t)
{
    if (t->term.on) {
        curs_set(1);
        endwin();
        t->term.on = 0;
    }
    fflush(stdout);
    fflush(stderr);
    restore_fds(t);
    if (t->term.screen) delscreen(t->term.screen);
    t->term.screen = NULL;
}

void tui_term_close(Tui *t)
{
    int *fds[] = {&t->term.wake[0], &t->term.wake[1], &t->term.cap[0], &t->term.cap[1],
                  &t->term.saved_out, &t->term.saved_err};
    for (size_t i = 0; i < sizeof fds / sizeof fds[0]; i++)
        if (*fds[i] >= 0) close(*fds[i]), *fds[i] = -1;
}

unsigned long tui_attr(const Tui *t, int pair, unsigned long plain)
{
    return t->term.color ? (unsigned long)COLOR_PAIR(pair) : plain;
}

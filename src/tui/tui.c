/* The skipjet TUI: terminal setup and teardown, layout, drawing and the
 * key -> action dispatch (tui_keys.c holds the table). The model lives in
 * tui_model.c, the background work in tui_work.c and tui_optim.c. Nothing
 * is written to stdout or stderr while curses owns the terminal: both are
 * redirected into the console for that time. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#ifndef _XOPEN_SOURCE_EXTENDED
#define _XOPEN_SOURCE_EXTENDED 1
#endif
#include "tui.h"

#include <curses.h>
#include <errno.h>
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>
#include <wchar.h>

#include "earth.h"
#include "script.h"
#include "sj_clock.h"
#include "tui_app.h"
#include "tui_optim.h"

enum { C_HEAD = 1, C_SEL, C_GROUP, C_ERR, C_OK, C_DIM, C_CURVE1, C_CURVE2, C_WARN, C_MOD, C_IN };

static Tui T;
static int wake_pipe[2] = {-1, -1}, cap_pipe[2] = {-1, -1};
static int saved_out = -1, saved_err = -1;
static SCREEN *screen;
static volatile sig_atomic_t curses_on;

/* {==== terminal ====} */

static void restore_fds(void)
{
    if (saved_out >= 0) dup2(saved_out, 1);
    if (saved_err >= 0) dup2(saved_err, 2);
}

static void on_sigint(int sig)
{
    (void)sig;
    int e = errno;
    if (T.lua_busy) {
        sj_script_interrupt();
    } else {
        char c = 'i';
        ssize_t n = write(wake_pipe[1], &c, 1);
        (void)n;
    }
    errno = e;
}

static void on_term(int sig)
{
    (void)sig;
    int e = errno;
    T.quit = 2;
    if (T.lua_busy) sj_script_interrupt();
    char c = 'q';
    ssize_t n = write(wake_pipe[1], &c, 1);
    (void)n;
    errno = e;
}

static void on_crash(int sig)
{
    if (curses_on) endwin();
    restore_fds();
    signal(sig, SIG_DFL);
    raise(sig);
}

static void set_signals(void)
{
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

static int term_start(void)
{
    int tty = dup(1);
    FILE *out = tty >= 0 ? fdopen(tty, "w") : NULL;
    if (!out) return -1;
    screen = newterm(NULL, out, stdin);
    if (!screen) return -1;
    set_term(screen);
    curses_on = 1;
    /* stdout and stderr into the console from now on */
    if (pipe(cap_pipe) == 0) {
        nonblock(cap_pipe[0]);
        nonblock(cap_pipe[1]);
        fflush(stdout);
        fflush(stderr);
        saved_out = dup(1);
        saved_err = dup(2);
        dup2(cap_pipe[1], 1);
        dup2(cap_pipe[1], 2);
        setvbuf(stdout, NULL, _IOLBF, 0);
    }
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
    T.color = 0;
    const char *nc = getenv("NO_COLOR");
    if (has_colors() && !(nc && *nc)) {
        start_color();
        use_default_colors();
        T.color = 1;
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
    }
    return 0;
}

static void term_stop(void)
{
    if (curses_on) {
        curs_set(1);
        endwin();
        curses_on = 0;
    }
    fflush(stdout);
    fflush(stderr);
    restore_fds();
    if (screen) delscreen(screen);
    screen = NULL;
}

/* attributes, plain where there are no colours */
static attr_t A(int pair, attr_t plain)
{
    return T.color ? (attr_t)COLOR_PAIR(pair) : plain;
}

/* {==== layout ====} */

typedef struct Box { int y, x, h, w; } Box;

static struct {
    int small;
    Box head, edit, plot, res, con, status;
} lay;

static void layout(void)
{
    int W = COLS, H = LINES;
    memset(&lay, 0, sizeof lay);
    T.W = W, T.H = H;
    if (W < 50 || H < 14) {
        lay.small = 1;
        return;
    }
    lay.head = (Box){0, 0, 1, W};
    lay.status = (Box){H - 1, 0, 1, W};
    int ch = 0;
    if (!T.zoom || T.mode == MODE_CONSOLE) {
        ch = T.con_big ? (H - 2) * 2 / 3 : (H / 5 < 4 ? 4 : H / 5);
        if (T.mode == MODE_CONSOLE && !T.con_big && ch < 8) ch = 8;
        if (T.mode != MODE_CONSOLE && !T.con_open && !T.con_big) ch = H >= 30 ? ch : 3;
    }
    lay.con = (Box){H - 1 - ch, 0, ch, W};
    int mh = H - 2 - ch;
    if (T.zoom) {
        lay.plot = (Box){1, 0, mh, W};
        return;
    }
    int lw = W >= 110 ? 36 : W >= 80 ? 31 : 26;
    lay.edit = (Box){1, 0, mh, lw};
    int rx = lw + 1, rw = W - rx;
    int ncols = rw / 24 < 1 ? 1 : rw / 24;
    if (ncols > 3) ncols = 3;
    int items = 12;
    int rh = 1 + (items + ncols - 1) / ncols + 1;
    if (rh > mh / 2) rh = mh / 2;
    lay.res = (Box){1 + mh - rh, rx, rh, rw};
    lay.plot = (Box){1, rx, mh - rh, rw};
}

/* {==== drawing ====} */

/* draws s (UTF-8) clipped to w columns */
static void putc_clip(int y, int x, int w, attr_t a, const char *s)
{
    if (w <= 0) return;
    attron(a);
    move(y, x);
    int col = 0;
    const unsigned char *p = (const unsigned char *)s;
    while (*p && col < w) {
        int len = *p < 0x80 ? 1 : *p < 0xE0 ? 2 : *p < 0xF0 ? 3 : 4;
        addnstr((const char *)p, len);
        p += len;
        col++;
    }
    attroff(a);
}

static void hline_title(int y, int x, int w, const char *title, attr_t a)
{
    move(y, x);
    for (int i = 0; i < w; i++) addch(ACS_HLINE);
    if (title && *title) {
        char buf[300];
        snprintf(buf, sizeof buf, " %.280s ", title);
        putc_clip(y, x + 1, w - 2, a, buf);
    }
}

static void draw_header(void)
{
    Box b = lay.head;
    attr_t a = A(C_HEAD, A_REVERSE);
    attron(a);
    mvhline(b.y, 0, ' ', b.w);
    char buf[1400], run[64] = "";
    if (tui_sim_busy()) snprintf(run, sizeof run, "running...");
    else if (T.run && T.latency_ms > 0)
        snprintf(run, sizeof run, "run %.0f ms, on screen %.0f ms", T.run->ms, T.latency_ms);
    else if (T.run) snprintf(run, sizeof run, "run %.0f ms", T.run->ms);
    const char *file = T.file[0] ? T.file : "(preset)";
    snprintf(buf, sizeof buf, " skipjet | %s%s | %s | view %s%s%s | %s", T.name, T.dirty ? " [modified]" : "", file,
             tui_view_names[T.view], T.pin ? " + pinned" : "", T.bars ? " + bars" : "", run);
    mvaddnstr(b.y, 0, buf, b.w);
    const char *r = "? help ";
    if ((int)strlen(buf) + 8 < b.w) mvaddstr(b.y, b.w - (int)strlen(r), r);
    attroff(a);
}

static void draw_editor(void)
{
    Box b = lay.edit;
    if (b.w <= 0) return;
    int namew = b.w >= 30 ? 12 : 10, unitw = 4;
    int valw = b.w - 2 - namew - 1 - 1 - unitw;
    if (T.sel < T.top) T.top = T.sel;
    if (T.sel >= T.top + b.h) T.top = T.sel - b.h + 1;
    if (T.top < 0) T.top = 0;
    for (int i = 0; i < b.h; i++) {
        int ri = T.top + i, y = b.y + i;
        mvhline(y, b.x, ' ', b.w);
        if (ri >= T.nrows) continue;
        const TuiRow *r = &T.rows[ri];
        int sel = ri == T.sel && T.mode != MODE_CONSOLE;
        char line[256];
        attr_t a = sel ? A(C_SEL, A_REVERSE) : 0;
        switch (r->kind) {
        case ROW_GROUP:
            snprintf(line, sizeof line, "%s", r->label);
            putc_clip(y, b.x, b.w, sel ? a : A(C_GROUP, A_BOLD) | A_BOLD, line);
            break;
        case ROW_FIELD: {
            char val[80];
            int vl = (int)strlen(r->value);
            if (vl > valw) snprintf(val, sizeof val, "%.*s~", valw - 1 > 0 ? valw - 1 : 0, r->value);
            else snprintf(val, sizeof val, "%s", r->value);
            int nw = r->top ? namew + 2 : namew;
            snprintf(line, sizeof line, "%s%-*.*s %*s %-*.*s", r->top ? "" : "  ", nw, nw, r->label, valw, val, unitw,
                     unitw, r->unit);
            if (sel) mvhline(y, b.x, ' ', b.w), attron(a), mvhline(y, b.x, ' ', b.w), attroff(a);
            putc_clip(y, b.x, b.w, a | (r->top ? A_BOLD : 0), line);
            if (r->modified) putc_clip(y, b.x + (r->top ? b.w - 1 : 0), 1, sel ? a : A(C_MOD, A_BOLD) | A_BOLD, "*");
            break;
        }
        case ROW_BURN: {
            int cw = (b.w - 10) / 2;
            if (cw > 9) cw = 9;
            char on[32], off[32];
            snprintf(on, sizeof on, "%*s", cw, r->on);
            snprintf(off, sizeof off, "%*s", cw, r->off);
            snprintf(line, sizeof line, "  %3d", r->burn);
            putc_clip(y, b.x, b.w, sel ? A_BOLD : 0, line);
            int x = b.x + 6;
            putc_clip(y, x, cw, sel && T.col == 0 ? a : 0, on);
            putc_clip(y, x + cw, 3, 0, " - ");
            putc_clip(y, x + cw + 3, cw, sel && T.col == 1 ? a : 0, off);
            putc_clip(y, x + 2 * cw + 3, b.w - (x + 2 * cw + 3 - b.x), 0, " s");
            if (r->modified) putc_clip(y, b.x, 1, A(C_MOD, A_BOLD) | A_BOLD, "*");
            break;
        }
        case ROW_ADD:
            snprintf(line, sizeof line, "    %s", r->label);
            putc_clip(y, b.x, b.w, sel ? a : A(C_DIM, A_DIM), line);
            break;
        }
    }
    /* the separator */
    for (int i = 0; i < b.h; i++) mvaddch(b.y + i, b.x + b.w, ACS_VLINE);
}

static void draw_plot(void)
{
    Box b = lay.plot;
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, b.x, ' ', b.w);
    if (T.view == TUI_VIEW_FIG8 && b.h < 21) {
        putc_clip(b.y + b.h / 2, b.x + 2, b.w - 4, A(C_DIM, A_DIM), "Fig. 8 needs 21 rows: z zooms the plot");
        return;
    }
    TuiPlotOut *o = T.plot;
    if (b.h < 8) {
        putc_clip(b.y + b.h / 2, b.x + 2, b.w - 4, A(C_DIM, A_DIM), "(plot hidden: too few rows; Esc closes the console)");
        return;
    }
    if (!o) {
        putc_clip(b.y + b.h / 2, b.x + 2, b.w - 4, A(C_DIM, A_DIM), T.run ? "plotting..." : "simulating...");
        return;
    }
    if (o->rc < 0) { /* the message, wrapped */
        const char *m = o->msg;
        int w = b.w - 2;
        for (int y = b.y + 1; *m && y < b.y + b.h && w > 0; y++) {
            int len = (int)strlen(m);
            if (len > w) {
                len = w;
                while (len > 0 && m[len] != ' ') len--;
                if (len == 0) len = w;
            }
            char line[512];
            snprintf(line, sizeof line, "%.*s", len < 511 ? len : 511, m);
            putc_clip(y, b.x + 1, w, A(C_ERR, A_BOLD), line);
            m += len;
            while (*m == ' ') m++;
        }
        return;
    }
    for (int i = 0; i < o->nlines && i < b.h; i++) {
        const char *s = o->lines[i];
        move(b.y + i, b.x);
        for (int k = 0; s[k] && k < b.w; k++) {
            char c = s[k];
            attr_t a = 0;
            /* the current curve bright, a pinned one dim */
            int cur = o->nseries == 2 ? '#' : '*', pin = o->nseries == 2 ? '*' : 0;
            if (c == cur) a = A(C_CURVE1, A_BOLD);
            else if (c == pin) a = A(C_CURVE2, 0);
            if (a) attron(a);
            addch((chtype)(unsigned char)c);
            if (a) attroff(a);
        }
    }
}

static void draw_results(void)
{
    Box b = lay.res;
    if (b.h <= 0) return;
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, b.x, ' ', b.w);
    char title[128];
    snprintf(title, sizeof title, "results%s", tui_sim_busy() ? " (running...)" : "");
    hline_title(b.y, b.x, b.w, title, A_BOLD);
    const TuiRun *r = T.run;
    if (!r) {
        putc_clip(b.y + 1, b.x + 1, b.w - 1, A(C_DIM, A_DIM), "simulating...");
        return;
    }
    const SjSummary *s = &r->tr.sum;
    char it[14][2][64];
    int n = 0;
#define ITEM(lbl, ...) (snprintf(it[n][0], 64, "%s", lbl), snprintf(it[n][1], 64, __VA_ARGS__), n++)
    ITEM("range", "%.1f km", s->range / 1e3);
    ITEM("parts", "%.0f + %.0f km", s->range_basic / 1e3, s->range_descent / 1e3);
    ITEM("time", "%.1f s", s->duration);
    ITEM("burns", "%d, %.0f s on", s->burns, s->burn_time);
    ITEM("fuel", "%.1f kg used", s->fuel_used);
    ITEM("mean V", "%.1f m/s", s->mean_speed);
    ITEM("Q", "%.3e J/m^2", s->Q);
    ITEM("q max", "%.1f kPa", s->q_max / 1e3);
    ITEM("H", "%.1f / %.1f km", s->H_min / 1e3, s->H_max / 1e3);
    ITEM("theta", "%+.1f/%+.1f deg", s->theta_min / SJ_DEG, s->theta_max / SJ_DEG);
    ITEM("V max", "%.0f m/s", s->V_max);
    ITEM("end", "%s", s->end_reason < SJ_NENDS ? sj_end_names[s->end_reason] : "?");
#undef ITEM
    int ncols = b.w / 24 < 1 ? 1 : b.w / 24;
    if (ncols > 3) ncols = 3;
    int cw = b.w / ncols;
    int rows = b.h - 1;
    int warn_rows = (s->envelope_exits > 0 || s->tau_max > 1 || r->rc < 0) ? 1 : 0;
    int item_rows = rows - warn_rows;
    if (item_rows < 1) item_rows = rows, warn_rows = 0;
    for (int i = 0; i < n; i++) {
        int row = i / ncols, col = i % ncols;
        if (row >= item_rows) break;
        int y = b.y + 1 + row, x = b.x + col * cw;
        char lb[16];
        snprintf(lb, sizeof lb, "%-7.7s", it[i][0]);
        putc_clip(y, x + 1, 7, A(C_DIM, A_BOLD), lb);
        attr_t va = i == 0 ? A_BOLD : 0;
        if (i == 11 && s->end_reason != SJ_END_GROUND) va = A(C_WARN, A_BOLD) | A_BOLD;
        putc_clip(y, x + 8, cw - 8, va, it[i][1]);
    }
    if (warn_rows) {
        char w[320];
        if (r->rc < 0) snprintf(w, sizeof w, "! run failed: %s", r->err);
        else if (s->envelope_exits > 0)
            snprintf(w, sizeof w, "! off the Isp table %dx, %.0f s: M %.1f-%.1f, H %.0f-%.0f km",
                     s->envelope_exits, s->envelope_time, s->envelope_M_min, s->envelope_M_max,
                     s->envelope_H_min / 1e3, s->envelope_H_max / 1e3);
        else snprintf(w, sizeof w, "! thrust short: throttle %.2f needed, %.0f s", s->tau_max, s->thrust_short_time);
        putc_clip(b.y + b.h - 1, b.x + 1, b.w - 1, A(C_WARN, A_BOLD) | A_BOLD, w);
    }
}

static int con_wrapped_rows(const char *s, int w)
{
    int c = tui_line_cols(s, strlen(s));
    return c <= w ? 1 : (c + w - 1) / w;
}

static void draw_console(void)
{
    Box b = lay.con;
    if (b.h <= 0) return;
    for (int i = 0; i < b.h; i++) mvhline(b.y + i, 0, ' ', b.w);
    int focus = T.mode == MODE_CONSOLE;
    hline_title(b.y, 0, b.w, focus ? "Lua console  Enter runs, Tab editor, Esc closes, F2 bigger, Ctrl-C stops"
                                   : "Lua console  (: or Tab)",
                focus ? A(C_IN, A_BOLD) | A_BOLD : A_BOLD);
    int out_rows = b.h - 2;
    int y = b.y + 1 + out_rows - 1;
    int skip = T.con_scroll;
    for (int i = T.ncon - 1; i >= 0 && y > b.y; i--) {
        const TuiConLine *l = &T.con[(T.con_first + i) % TUI_CON_KEEP];
        int nr = con_wrapped_rows(l->text, b.w);
        attr_t a = l->kind == CL_ERR ? A(C_ERR, 0) : l->kind == CL_IN ? A(C_IN, A_BOLD) : l->kind == CL_INFO ? A(C_DIM, A_DIM) : 0;
        for (int k = nr - 1; k >= 0 && y > b.y; k--) {
            if (skip > 0) {
                skip--;
                continue;
            }
            /* the k-th piece of the wrapped line */
            const char *p = l->text;
            int col = 0;
            while (*p && col < k * b.w) {
                p++;
                while ((*p & 0xC0) == 0x80) p++;
                col++;
            }
            putc_clip(y, 0, b.w, a, p);
            y--;
        }
    }
    int iy = b.y + b.h - 1;
    if (focus) {
        int avail = b.w - 3;
        int ccol = tui_line_cols(T.line.buf, T.line.cur);
        int start = ccol >= avail ? ccol - avail + 1 : 0;
        const char *p = T.line.buf;
        for (int c = 0; c < start && *p; c++) {
            p++;
            while ((*p & 0xC0) == 0x80) p++;
        }
        putc_clip(iy, 0, 2, A(C_IN, A_BOLD) | A_BOLD, "> ");
        putc_clip(iy, 2, avail, 0, p);
        move(iy, 2 + ccol - start);
    } else {
        putc_clip(iy, 0, b.w, A(C_DIM, A_DIM), "> (press : or Tab to type Lua; `scenario` and `traj` are set)");
    }
}

static const char *hints(void)
{
    switch (T.mode) {
    case MODE_CONSOLE: return "Enter run  Up/Down history  Tab editor  Esc close  F2 bigger  Ctrl-C stops";
    case MODE_HELP: return "j/k scroll  Esc close";
    default:
        if (tui_optim_state() == 1) return "optimising...  Esc stop (keeps the best)";
        if (tui_optim_state() == 2) return "optimiser done:  a accept into the editor  d discard";
        if (T.sel < T.nrows && (T.rows[T.sel].kind == ROW_BURN || T.rows[T.sel].kind == ROW_ADD))
            return "Enter edit  +/- 1 s  h/l on/off  a add  d delete  u undo  v view  ? help  q quit";
        return "Enter edit  +/- nudge  u undo  v view  p pin  o optimise  : Lua  ? help  q quit";
    }
}

static void draw_status(void)
{
    Box b = lay.status;
    mvhline(b.y, 0, ' ', b.w);
    if (T.mode == MODE_PROMPT) {
        int lw = tui_line_cols(T.prompt_label, strlen(T.prompt_label));
        putc_clip(b.y, 0, b.w, A(C_IN, A_BOLD) | A_BOLD, T.prompt_label);
        int avail = b.w - lw - 1;
        int ccol = tui_line_cols(T.pline.buf, T.pline.cur);
        int start = ccol >= avail ? ccol - avail + 1 : 0;
        const char *p = T.pline.buf;
        for (int c = 0; c < start && *p; c++) {
            p++;
            while ((*p & 0xC0) == 0x80) p++;
        }
        putc_clip(b.y, lw, avail, 0, p);
        move(b.y, lw + ccol - start);
        return;
    }
    char opt[256];
    if (tui_optim_status(opt, sizeof opt) && !T.msg[0]) {
        putc_clip(b.y, 0, b.w, A(C_OK, A_BOLD) | A_BOLD, opt);
        return;
    }
    if (T.msg[0]) putc_clip(b.y, 0, b.w, T.msg_err ? A(C_ERR, A_BOLD) | A_BOLD : A(C_OK, 0), T.msg);
    else putc_clip(b.y, 0, b.w, A(C_DIM, A_DIM), hints());
}

/* {==== help ====} */

static const char *const help_extra[] = {
    "",
    "The Lua console",
    "  The same API as mission scripts (skipjet run): sj = require \"skipjet\" (also the",
    "  global skipjet). `scenario` is the editor's scenario (a copy: change it or assign",
    "  scenario = ... and the editor takes it after validation); `traj` is the last",
    "  trajectory: traj.summary.range, traj:column(\"H\"), traj.events, traj:csv(path).",
    "  sc:with{[\"vehicle.K\"] = 2.5}, sj.fields(), sj.simulate(sc), sj.preset(\"fig5\").",
    "  print and io.write show here; errors show with a traceback; Ctrl-C stops a",
    "  long command. :run FILE runs a script, :clear clears the output.",
    "  Lua API reference: share/doc/lua-api.md.",
    "",
    "Files",
    "  Ctrl-S writes the scenario as Lua source (tostring(sc)); sj.load reads it back.",
    "  The write is atomic (a temporary file renamed over the target).",
    "  e writes ./<name>-<view>.png, c writes ./<name>.csv (paths are prompted).",
    "  Console history: $XDG_STATE_HOME/skipjet/history (~/.local/state/skipjet/history).",
    "  Documentation: share/doc/tui.md.",
};

static int help_lines(char lines[][160], int max, int width)
{
    int n = 0;
    int tw = width - 20; /* room for the text after the keys column */
    if (tw < 20) tw = 20;
    if (tw > 130) tw = 130;
    for (int c = 0; c < TUI_NCTX && n < max; c++) {
        if (c) lines[n++][0] = 0;
        if (n < max) snprintf(lines[n++], 160, "%s", tui_ctx_title[c]);
        for (int i = 0; i < tui_nkeys && n < max; i++) {
            if (tui_keys[i].ctx != (TuiCtx)c) continue;
            const char *h = tui_keys[i].help;
            int first = 1;
            while (*h && n < max) {
                int len = (int)strlen(h);
                if (len > tw) {
                    len = tw;
                    while (len > 0 && h[len] != ' ') len--;
                    if (len == 0) len = tw;
                }
                snprintf(lines[n++], 160, "  %-16s %.*s", first ? tui_keys[i].label : "", len, h);
                h += len;
                while (*h == ' ') h++;
                first = 0;
            }
        }
    }
    for (size_t i = 0; i < sizeof help_extra / sizeof help_extra[0] && n < max; i++)
        snprintf(lines[n++], 160, "%s", help_extra[i]);
    return n;
}

static void draw_help(void)
{
    static char lines[300][160];
    int n = help_lines(lines, 300, COLS - 2);
    erase();
    attr_t a = A(C_HEAD, A_REVERSE);
    attron(a);
    mvhline(0, 0, ' ', COLS);
    mvaddnstr(0, 0, " skipjet help: every key (j/k scroll, Esc closes)", COLS);
    attroff(a);
    int h = LINES - 2;
    if (T.help_top > n - h) T.help_top = n - h;
    if (T.help_top < 0) T.help_top = 0;
    for (int i = 0; i < h && T.help_top + i < n; i++) {
        const char *s = lines[T.help_top + i];
        int title = s[0] && s[0] != ' ';
        putc_clip(1 + i, 1, COLS - 2, title ? A(C_GROUP, A_BOLD) | A_BOLD : 0, s);
    }
    char foot[64];
    snprintf(foot, sizeof foot, " %d-%d of %d ", T.help_top + 1, T.help_top + h < n ? T.help_top + h : n, n);
    putc_clip(LINES - 1, 0, COLS, A(C_DIM, A_DIM), foot);
}

static void draw(void)
{
    layout();
    if (T.mode == MODE_HELP && !lay.small) {
        curs_set(0);
        draw_help();
        refresh();
        return;
    }
    erase();
    if (lay.small) {
        curs_set(0);
        mvaddnstr(LINES / 2, 0, "terminal too small for skipjet (needs 50x14)", COLS);
        refresh();
        return;
    }
    draw_header();
    if (!T.zoom) {
        draw_editor();
        draw_results();
    }
    draw_plot();
    if (lay.con.h) draw_console();
    int cursor = T.mode == MODE_CONSOLE || T.mode == MODE_PROMPT;
    int cy = 0, cx = 0;
    if (T.mode == MODE_CONSOLE) getyx(stdscr, cy, cx);
    draw_status();
    if (T.mode == MODE_CONSOLE) move(cy, cx);
    curs_set(cursor ? 1 : 0);
    refresh();
}

/* {==== plot requests ====} */

static void request_plot(void)
{
    layout();
    if (lay.small || !T.run) return;
    if (T.view == TUI_VIEW_FIG8 && lay.plot.h < 21) return;
    if (lay.plot.w < 20 || lay.plot.h < 8) return;
    TuiPlotReq rq = {T.run, T.pin, T.view, lay.plot.w, lay.plot.h, T.bars, NULL};
    tui_plot_request(&rq);
    T.plot_w = lay.plot.w;
    T.plot_h = lay.plot.h;
}

/* {==== prompts ====} */

static void prompt(TuiPrompt kind, const char *label, const char *text)
    __attribute__((nonnull(2)));
static void prompt(TuiPrompt kind, const char *label, const char *text)
{
    T.back_mode = T.mode == MODE_PROMPT ? T.back_mode : T.mode;
    T.mode = MODE_PROMPT;
    T.prompt = kind;
    snprintf(T.prompt_label, sizeof T.prompt_label, "%.150s", label);
    tui_line_set(&T.pline, text ? text : "");
}

static int is_yesno(TuiPrompt p)
{
    return p == PR_QUIT || p == PR_SAVE_OVERWRITE || p == PR_PNG_OVERWRITE || p == PR_CSV_OVERWRITE ||
           p == PR_OPEN_DISCARD;
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

static void do_png(const char *path)
{
    if (!T.run) {
        tui_msg(&T, 1, "export: no trajectory yet");
        return;
    }
    TuiPlotReq rq = {T.run, T.pin, T.view, 0, 0, 1, path};
    tui_plot_request(&rq);
    tui_msg(&T, 0, "exporting %s ...", path);
}

static void after_prompt(TuiPrompt kind, int yes, const char *text)
{
    char label[256];
    switch (kind) {
    case PR_QUIT:
        if (yes) T.quit = 1;
        break;
    case PR_EDIT: {
        if (T.sel >= T.nrows) break;
        TuiRow r = T.rows[T.sel];
        if (tui_model_op(&T, "edit", r.path, text, r.burn, T.col, 0) == 0) {
            if (r.kind == ROW_BURN) tui_msg(&T, 0, "schedule[%d] set", r.burn);
            else if (T.sel < T.nrows) tui_msg(&T, 0, "%s = %s", r.path, T.rows[T.sel].value);
        }
        break;
    }
    case PR_OPEN_DISCARD:
        if (yes) prompt(PR_OPEN, "open scenario: ", T.file[0] ? T.file : "./");
        break;
    case PR_OPEN:
        if (*text) tui_model_open(&T, text);
        break;
    case PR_SAVE:
        if (!*text) break;
        snprintf(T.pending_path, sizeof T.pending_path, "%s", text);
        if (exists(text) && strcmp(text, T.file)) {
            snprintf(label, sizeof label, "%s exists. Overwrite? (y/n) ", text);
            prompt(PR_SAVE_OVERWRITE, label, "");
        } else {
            tui_model_save(&T, text);
        }
        break;
    case PR_SAVE_OVERWRITE:
        if (yes) tui_model_save(&T, T.pending_path);
        else tui_msg(&T, 0, "not saved");
        break;
    case PR_PNG:
        if (!*text) break;
        snprintf(T.pending_path, sizeof T.pending_path, "%s", text);
        if (exists(text)) {
            snprintf(label, sizeof label, "%s exists. Overwrite? (y/n) ", text);
            prompt(PR_PNG_OVERWRITE, label, "");
        } else {
            do_png(text);
        }
        break;
    case PR_PNG_OVERWRITE:
        if (yes) do_png(T.pending_path);
        break;
    case PR_CSV:
        if (!*text) break;
        snprintf(T.pending_path, sizeof T.pending_path, "%s", text);
        if (exists(text)) {
            snprintf(label, sizeof label, "%s exists. Overwrite? (y/n) ", text);
            prompt(PR_CSV_OVERWRITE, label, "");
        } else {
            tui_model_csv(&T, text);
        }
        break;
    case PR_CSV_OVERWRITE:
        if (yes) tui_model_csv(&T, T.pending_path);
        break;
    case PR_OPTIM:
        tui_optim_start(&T, text);
        break;
    }
}

/* {==== actions ====} */

static void move_sel(int d)
{
    int n = T.nrows;
    if (!n) return;
    int s = T.sel + d;
    if (s < 0) s = 0;
    if (s >= n) s = n - 1;
    T.sel = s;
}

static void act_edit(void)
{
    if (T.sel >= T.nrows) return;
    TuiRow r = T.rows[T.sel];
    char text[TUI_LINE_MAX], label[160];
    switch (r.kind) {
    case ROW_GROUP: return;
    case ROW_ADD:
        if (tui_model_op(&T, "burn_add", "schedule", NULL, r.burn, 0, 0) == 0) tui_msg(&T, 0, "burn added");
        return;
    case ROW_BURN:
        tui_model_edit_text(&T, &r, T.col, text, sizeof text);
        snprintf(label, sizeof label, "schedule[%d] %s (s) = ", r.burn, T.col ? "off" : "on");
        prompt(PR_EDIT, label, text);
        return;
    case ROW_FIELD:
        if (!strcmp(r.type, "enum") || !strcmp(r.type, "boolean")) {
            if (tui_model_op(&T, "cycle", r.path, NULL, 0, 0, 1) == 0 && T.sel < T.nrows)
                tui_msg(&T, 0, "%s = %s", r.path, T.rows[T.sel].value);
            return;
        }
        if (!strcmp(r.type, "isp_table")) {
            tui_msg(&T, 1, "engine.isp_table: set it from the console (scenario = scenario:with{...})");
            return;
        }
        tui_model_edit_text(&T, &r, 0, text, sizeof text);
        snprintf(label, sizeof label, "%s%s%s%s = ", r.path, r.unit[0] ? " [" : "", r.unit, r.unit[0] ? "]" : "");
        prompt(PR_EDIT, label, text);
        return;
    }
}

static void act_nudge(int dir)
{
    if (T.sel >= T.nrows) return;
    TuiRow r = T.rows[T.sel];
    if (r.kind != ROW_FIELD && r.kind != ROW_BURN) return;
    if (!strcmp(r.type, "string") || !strcmp(r.type, "isp_table")) {
        tui_msg(&T, 1, "%s: Enter edits this field", r.path);
        return;
    }
    if (tui_model_op(&T, "nudge", r.path, NULL, r.burn, T.col, dir) == 0 && T.sel < T.nrows) {
        const TuiRow *n = &T.rows[T.sel];
        if (n->kind == ROW_BURN) tui_msg(&T, 0, "schedule[%d] = %s - %s s", n->burn, n->on, n->off);
        else tui_msg(&T, 0, "%s = %s", n->path, n->value);
    }
}

static void open_console(void)
{
    T.mode = MODE_CONSOLE;
    T.con_open = 1;
    T.zoom = 0;
    request_plot();
}

static void close_console(void)
{
    T.mode = MODE_NORMAL;
    T.con_open = 0;
    T.con_big = 0;
    request_plot();
}

static void main_action(TuiAction a)
{
    const TuiRow *r = T.sel < T.nrows ? &T.rows[T.sel] : NULL;
    char buf[1200];
    switch (a) {
    case ACT_DOWN: move_sel(1); break;
    case ACT_UP: move_sel(-1); break;
    case ACT_PGDN: move_sel(lay.edit.h / 2 > 1 ? lay.edit.h / 2 : 1); break;
    case ACT_PGUP: move_sel(-(lay.edit.h / 2 > 1 ? lay.edit.h / 2 : 1)); break;
    case ACT_TOP: T.sel = 0; break;
    case ACT_GROUP_NEXT:
    case ACT_GROUP_PREV: {
        int d = a == ACT_GROUP_NEXT ? 1 : -1;
        for (int i = T.sel + d; i >= 0 && i < T.nrows; i += d)
            if (T.rows[i].kind == ROW_GROUP || T.rows[i].top) {
                T.sel = i;
                break;
            }
        break;
    }
    case ACT_BOTTOM: T.sel = T.nrows - 1; break;
    case ACT_EDIT: act_edit(); break;
    case ACT_INC: act_nudge(1); break;
    case ACT_DEC: act_nudge(-1); break;
    case ACT_UNDO: tui_model_undo(&T); break;
    case ACT_DEFAULT:
        if (r && r->kind == ROW_FIELD && tui_model_op(&T, "default", r->path, NULL, 0, 0, 0) == 0 && T.sel < T.nrows)
            tui_msg(&T, 0, "%s = %s (default)", T.rows[T.sel].path, T.rows[T.sel].value);
        break;
    case ACT_COL_LEFT: T.col = 0; break;
    case ACT_COL_RIGHT: T.col = 1; break;
    case ACT_BURN_ADD:
        if (r && tui_model_op(&T, "burn_add", "schedule", NULL, r->burn, 0, 0) == 0) {
            move_sel(1);
            tui_msg(&T, 0, "burn added");
        }
        break;
    case ACT_BURN_DEL:
        if (r && r->kind == ROW_BURN) {
            int b = r->burn;
            if (tui_model_op(&T, "burn_del", "schedule", NULL, b, 0, 0) == 0) tui_msg(&T, 0, "burn %d deleted", b);
        }
        break;
    case ACT_VIEW_NEXT:
    case ACT_VIEW_PREV:
        T.view = (T.view + (a == ACT_VIEW_NEXT ? 1 : TUI_NVIEWS - 1)) % TUI_NVIEWS;
        tui_plot_out_free(T.plot);
        T.plot = NULL;
        request_plot();
        tui_msg(&T, 0, "view %s", tui_view_names[T.view]);
        break;
    case ACT_PIN:
        if (T.pin) {
            tui_run_unref(T.pin);
            T.pin = NULL;
            tui_msg(&T, 0, "unpinned");
        } else if (T.run) {
            T.pin = tui_run_ref(T.run);
            snprintf(T.pin->label, sizeof T.pin->label, "%s", T.name);
            tui_msg(&T, 0, "pinned: the next runs are drawn against this one (p unpins)");
        }
        request_plot();
        break;
    case ACT_BARS:
        T.bars = !T.bars;
        request_plot();
        break;
    case ACT_ZOOM:
        T.zoom = !T.zoom;
        request_plot();
        break;
    case ACT_OPTIMIZE:
        if (tui_optim_state() == 1) {
            tui_msg(&T, 0, "the optimiser is running (Esc stops it)");
        } else if (tui_optim_state() == 2) {
            tui_msg(&T, 0, "accept (a) or discard (d) the last optimiser result first");
        } else if (!tui_optimize_available(&T)) {
            tui_msg(&T, 1, "optimiser not available (this build has no sj.optimize)");
        } else {
            tui_optim_default_opts(&T, buf, sizeof buf);
            prompt(PR_OPTIM, "optimise (Enter starts): ", buf);
        }
        break;
    case ACT_CONSOLE: open_console(); break;
    case ACT_OPEN:
        if (T.dirty) prompt(PR_OPEN_DISCARD, "Unsaved changes. Open another file anyway? (y/n) ", "");
        else prompt(PR_OPEN, "open scenario: ", T.file[0] ? T.file : "./");
        break;
    case ACT_SAVE:
        if (T.file[0]) snprintf(buf, sizeof buf, "%s", T.file);
        else snprintf(buf, sizeof buf, "./%s.lua", T.name);
        prompt(PR_SAVE, "save scenario as: ", buf);
        break;
    case ACT_PNG:
        snprintf(buf, sizeof buf, "./%s-%s.png", T.name, tui_view_files[T.view]);
        prompt(PR_PNG, "export plot to PNG: ", buf);
        break;
    case ACT_CSV:
        snprintf(buf, sizeof buf, "./%s.csv", T.name);
        prompt(PR_CSV, "export trajectory to CSV: ", buf);
        break;
    case ACT_HELP: T.mode = MODE_HELP; T.help_top = 0; break;
    case ACT_QUIT:
        if (T.dirty) {
            snprintf(buf, sizeof buf, "Unsaved changes to %s. Quit without saving? (y/n) ", T.name);
            prompt(PR_QUIT, buf, "");
        } else {
            T.quit = 1;
        }
        break;
    case ACT_REDRAW: clearok(curscr, TRUE); request_plot(); break;
    case ACT_ESC:
        T.msg[0] = 0;
        if (T.zoom) T.zoom = 0, request_plot();
        else if (T.con_open) close_console();
        break;
    default: break;
    }
}

static void insert_wchar(TuiLine *l, wint_t wc)
{
    char mb[MB_LEN_MAX + 1];
    mbstate_t st;
    memset(&st, 0, sizeof st);
    size_t n = wcrtomb(mb, (wchar_t)wc, &st);
    if (n != (size_t)-1) tui_line_insert(l, mb, n);
}

static void key(int fn, wint_t wc)
{
    int k = (int)wc;
    if (!fn && k >= KEY_MIN) k = -1; /* a wide character, not a key code */
    if (fn && k == KEY_RESIZE) {
        request_plot();
        return;
    }
    TuiAction a;
    switch (T.mode) {
    case MODE_HELP:
        a = tui_key_lookup(TUI_CTX_HELP, k);
        if (a == ACT_DOWN) T.help_top++;
        else if (a == ACT_UP) T.help_top--;
        else if (a == ACT_PGDN) T.help_top += LINES - 3;
        else if (a == ACT_PGUP) T.help_top -= LINES - 3;
        else if (a == ACT_HELP_CLOSE) T.mode = MODE_NORMAL;
        return;
    case MODE_PROMPT:
        if (is_yesno(T.prompt)) {
            TuiPrompt p = T.prompt;
            T.mode = T.back_mode;
            after_prompt(p, k == 'y' || k == 'Y', "");
            return;
        }
        a = tui_key_lookup(TUI_CTX_LINE, k);
        if (a == ACT_LE_ACCEPT) {
            TuiPrompt p = T.prompt;
            char text[TUI_LINE_MAX];
            snprintf(text, sizeof text, "%s", T.pline.buf);
            T.mode = T.back_mode;
            after_prompt(p, 1, text);
        } else if (a == ACT_LE_CANCEL) {
            T.mode = T.back_mode;
            tui_msg(&T, 0, "cancelled");
        } else if (!tui_line_edit(&T.pline, a) && !fn && wc >= 32 && wc != 127) {
            insert_wchar(&T.pline, wc);
        }
        return;
    case MODE_CONSOLE:
        a = tui_key_lookup(TUI_CTX_CONSOLE, k);
        if (a == ACT_CON_LEAVE) {
            T.mode = MODE_NORMAL;
            return;
        }
        if (a == ACT_CON_GROW) {
            T.con_big = !T.con_big;
            request_plot();
            return;
        }
        if (a == ACT_CON_SCROLL_UP || a == ACT_CON_SCROLL_DOWN) {
            int page = lay.con.h - 3 > 1 ? lay.con.h - 3 : 1;
            T.con_scroll += a == ACT_CON_SCROLL_UP ? page : -page;
            if (T.con_scroll < 0) T.con_scroll = 0;
            return;
        }
        a = tui_key_lookup(TUI_CTX_LINE, k);
        if (a == ACT_LE_ACCEPT) {
            char text[TUI_LINE_MAX];
            snprintf(text, sizeof text, "%s", T.line.buf);
            tui_history_add(&T.hist, text);
            tui_line_set(&T.line, "");
            tui_console_flush(&T, CL_OUT);
            char echo[TUI_LINE_MAX + 4];
            snprintf(echo, sizeof echo, "> %s\n", text);
            tui_console_append(&T, echo, strlen(echo), CL_IN);
            tui_msg(&T, 0, "running... (Ctrl-C stops)");
            draw();
            tui_console_eval(&T, text);
            if (!strcmp(T.msg, "running... (Ctrl-C stops)")) T.msg[0] = 0;
        } else if (a == ACT_LE_CANCEL) {
            close_console();
        } else if (a == ACT_LE_PREV || a == ACT_LE_NEXT) {
            tui_history_move(&T.hist, &T.line, a == ACT_LE_PREV ? -1 : 1);
        } else if (!tui_line_edit(&T.line, a) && !fn && wc >= 32 && wc != 127) {
            insert_wchar(&T.line, wc);
        }
        return;
    case MODE_NORMAL:
        if (tui_optim_state() == 1 && (k == 27 || k == 's')) {
            tui_optim_stop();
            return;
        }
        if (tui_optim_state() == 2) {
            a = tui_key_lookup(TUI_CTX_OPTIM, k);
            if (a == ACT_OPT_ACCEPT) {
                tui_optim_accept(&T);
                return;
            }
            if (a == ACT_OPT_DISCARD) {
                tui_optim_discard(&T);
                return;
            }
        }
        T.msg[0] = 0;
        if (T.sel < T.nrows && (T.rows[T.sel].kind == ROW_BURN || T.rows[T.sel].kind == ROW_ADD)) {
            a = tui_key_lookup(TUI_CTX_SCHED, k);
            if (a != ACT_NONE) {
                main_action(a);
                return;
            }
        }
        main_action(tui_key_lookup(TUI_CTX_MAIN, k));
        return;
    }
}

/* {==== the loop ====} */

static void take_results(void)
{
    TuiRun *r = tui_sim_take();
    if (r) {
        if (r->gen == T.gen) {
            snprintf(r->label, sizeof r->label, "%s", T.name);
            tui_run_unref(T.run);
            T.run = r;
            tui_model_set_traj(&T);
            request_plot();
        } else {
            tui_run_unref(r);
        }
    }
    TuiRun *o = tui_optim_take_run();
    if (o) {
        tui_run_unref(T.run);
        T.run = o;
        request_plot();
    }
    TuiPlotOut *p;
    while ((p = tui_plot_take())) {
        if (p->is_png) {
            if (p->rc < 0) tui_msg(&T, 1, "%s", p->msg);
            else tui_msg(&T, 0, "wrote %s", p->path);
            tui_plot_out_free(p);
        } else {
            if (p->run_gen == T.gen && T.req_ms > 0) {
                T.latency_ms = 1e3 * sj_monotonic_s() - T.req_ms;
                T.req_ms = 0;
            }
            tui_plot_out_free(T.plot);
            T.plot = p;
        }
    }
}

static void drain(int fd, int console)
{
    char buf[4096];
    ssize_t n;
    while ((n = read(fd, buf, sizeof buf)) > 0) {
        if (!console) {
            for (ssize_t i = 0; i < n; i++)
                if (buf[i] == 'i') {
                    if (tui_optim_state() == 1) tui_optim_stop();
                    else if (T.mode == MODE_PROMPT) T.mode = T.back_mode, tui_msg(&T, 0, "cancelled");
                    else tui_msg(&T, 0, "Ctrl-C: nothing to stop (q quits)");
                }
        } else {
            tui_console_append(&T, buf, (size_t)n, CL_OUT);
        }
    }
}

int sj_tui_main(const char *file)
{
    if (!isatty(0) || !isatty(1)) {
        fprintf(stderr, "skipjet: the TUI needs a terminal (stdin and stdout); "
                        "use 'skipjet run SCRIPT.lua' to run scripts without one\n");
        return 2;
    }
    setlocale(LC_ALL, "");
    memset(&T, 0, sizeof T);
    char err[512];
    if (tui_model_init(&T, file, err, sizeof err) != 0) {
        fprintf(stderr, "skipjet: %s\n", err);
        tui_model_free(&T);
        return 1;
    }
    if (pipe(wake_pipe) != 0) {
        fprintf(stderr, "skipjet: pipe: %s\n", strerror(errno));
        tui_model_free(&T);
        return 1;
    }
    nonblock(wake_pipe[0]);
    nonblock(wake_pipe[1]);
    tui_history_load(&T.hist);
    if (term_start() != 0) {
        restore_fds();
        fprintf(stderr, "skipjet: cannot start the terminal UI (TERM=%s)\n", getenv("TERM") ? getenv("TERM") : "");
        tui_model_free(&T);
        return 2;
    }
    set_signals();
    if (tui_work_start(wake_pipe[1]) != 0) {
        term_stop();
        fprintf(stderr, "skipjet: cannot start the worker threads\n");
        tui_model_free(&T);
        return 1;
    }
    tui_optim_init(wake_pipe[1]);
    tui_console_append(&T, "-- skipjet Lua console: `scenario`, `traj`, sj = require \"skipjet\"; ? for help\n", 80,
                       CL_INFO);
    tui_model_simulate(&T);
    while (!T.quit) {
        take_results();
        tui_optim_poll(&T);
        if (LINES != T.H || COLS != T.W) request_plot();
        draw();
        struct pollfd fds[3] = {{0, POLLIN, 0}, {wake_pipe[0], POLLIN, 0}, {cap_pipe[0], POLLIN, 0}};
        int busy = tui_sim_busy() || tui_plot_busy() || tui_optim_state() == 1;
        int pr = poll(fds, cap_pipe[0] >= 0 ? 3 : 2, busy ? 100 : 1000);
        if (pr < 0 && errno != EINTR) break;
        if (fds[1].revents & POLLIN) drain(wake_pipe[0], 0);
        if (cap_pipe[0] >= 0 && (fds[2].revents & POLLIN)) drain(cap_pipe[0], 1);
        wint_t wc;
        int rc;
        while (!T.quit && (rc = get_wch(&wc)) != ERR) key(rc == KEY_CODE_YES, wc);
    }
    tui_optim_shutdown();
    tui_work_stop();
    term_stop();
    tui_run_unref(T.run);
    tui_run_unref(T.pin);
    tui_plot_out_free(T.plot);
    tui_history_free(&T.hist);
    tui_model_free(&T);
    return 0;
}

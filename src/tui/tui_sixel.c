/* Sixel images in the plot pane (see tui_sixel.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_sixel.h"

#include <curses.h>
#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include "tui_optim.h"

#include "sj_clock.h"
#include "sj_plot.h"

/* Reads the answer to ESC [ c: up to its final 'c' or until the time is
 * up. Returns the bytes read (NUL-terminated in buf). */
static int read_da1(char *buf, int cap)
{
    int n = 0;
    double end = sj_monotonic_s() + TUI_DA1_TIMEOUT_MS / 1e3;
    while (n < cap - 1) {
        int left = (int)((end - sj_monotonic_s()) * 1e3);
        if (left <= 0) break;
        struct pollfd pfd = {0, POLLIN, 0};
        int pr = poll(&pfd, 1, left);
        if (pr < 0 && errno == EINTR) continue;
        if (pr <= 0) break;
        ssize_t r = read(0, buf + n, (size_t)(cap - 1 - n));
        if (r <= 0) break;
        n += (int)r;
        buf[n] = 0;
        char *a = strstr(buf, "\033[?");
        if (a && strchr(a, 'c')) break;
    }
    buf[n] = 0;
    return n;
}

int tui_sixel_detect(unsigned char *keys, int cap, int *nkeys)
{
    *nkeys = 0;
    const char *env = getenv("SKIPJET_SIXEL");
    if (env && *env) return sj_plot_sixel_wanted(NULL);
    struct termios saved, raw;
    if (tcgetattr(0, &saved) != 0) return 0;
    raw = saved;
    raw.c_lflag &= ~(tcflag_t)(ICANON | ECHO);
    raw.c_cc[VMIN] = 0, raw.c_cc[VTIME] = 0;
    if (tcsetattr(0, TCSANOW, &raw) != 0) return 0;
    char buf[256];
    int n = 0;
    if (write(1, "\033[c", 3) == 3) n = read_da1(buf, sizeof buf);
    tcsetattr(0, TCSANOW, &saved);
    buf[n] = 0;
    /* the answer is ESC [ ? ... c; anything around it was typed */
    char *a = strstr(buf, "\033[?"), *z = a ? strchr(a, 'c') : NULL;
    int from = a && z ? (int)(a - buf) : n, to = a && z ? (int)(z + 1 - buf) : n;
    for (int i = 0; i < n; i++)
        if ((i < from || i >= to) && *nkeys < cap) keys[(*nkeys)++] = (unsigned char)buf[i];
    if (!z) return 0;
    z[1] = 0;
    return sj_plot_sixel_wanted(a);
}

void tui_sixel_cell(int fd, int *cw, int *ch)
{
    struct winsize ws;
    *cw = TUI_SIXEL_CELL_W, *ch = TUI_SIXEL_CELL_H;
    if (ioctl(fd, TIOCGWINSZ, &ws) != 0 || !ws.ws_col || !ws.ws_row) return;
    if (ws.ws_xpixel >= ws.ws_col && ws.ws_ypixel >= ws.ws_row)
        *cw = ws.ws_xpixel / ws.ws_col, *ch = ws.ws_ypixel / ws.ws_row;
}

/* the image due in the pane now, or NULL (a note, an error, text, help) */
static const TuiPlotOut *due(const Tui *t)
{
    const TuiPlotOut *o = t->plot;
    if (!o || !o->sixel || o->rc < 0 || t->lay.small || t->mode == MODE_HELP) return NULL;
    if (tui_optim_front_shown(t->opt)) return NULL; /* the pane shows the front */
    const TuiBox *b = &t->lay.plot;
    if (b->w < 20 || b->h < 8 || (t->view == TUI_VIEW_FIG8 && b->h < 21)) return NULL;
    return o;
}

static void shown_key(const Tui *t, const TuiPlotOut *o, TuiSixelShown *k)
{
    memset(k, 0, sizeof *k);
    if (!o) return;
    k->plot = o;
    const TuiBox *b = &t->lay.plot;
    k->y = b->y, k->x = b->x, k->h = b->h, k->w = b->w, k->W = t->W, k->H = t->H;
}

void tui_sixel_before_refresh(Tui *t)
{
    TuiSixelShown k;
    shown_key(t, due(t), &k);
    TuiSixelShown *s = &t->term.sixel_shown;
    /* an image that goes, moves or is replaced by one of another size
     * leaves pixels curses does not know of: repaint every cell */
    if (s->plot && (k.plot == NULL || k.y != s->y || k.x != s->x || k.h != s->h || k.w != s->w ||
                    k.W != s->W || k.H != s->H)) {
        clearok(curscr, TRUE);
        memset(s, 0, sizeof *s);
    }
    /* a full repaint (resize, Ctrl-L) writes over the image */
    s->repaint = is_cleared(curscr) || is_cleared(stdscr);
}

static int write_all(int fd, const char *p, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w < 0 && errno == EAGAIN) {
            struct pollfd pfd = {fd, POLLOUT, 0};
            if (poll(&pfd, 1, 1000) <= 0) return -1;
            continue;
        }
        if (w <= 0) return -1;
        p += w, n -= (size_t)w;
    }
    return 0;
}

void tui_sixel_after_refresh(Tui *t)
{
    const TuiPlotOut *o = due(t);
    TuiSixelShown k, *s = &t->term.sixel_shown;
    shown_key(t, o, &k);
    if (!o || t->term.tty < 0) return;
    if (s->plot == k.plot && !s->repaint) return;
    /* cursor saved, moved to the pane's corner, the image, cursor back */
    char pre[48];
    int n = snprintf(pre, sizeof pre, "\0337\033[%d;%dH", t->lay.plot.y + 1, t->lay.plot.x + 1);
    if (write_all(t->term.tty, pre, (size_t)n) == 0 &&
        write_all(t->term.tty, o->sixel, strlen(o->sixel)) == 0)
        write_all(t->term.tty, "\0338", 2);
    *s = k;
}

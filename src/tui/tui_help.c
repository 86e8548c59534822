/* The help screen: every key of the key table (tui_keys.c) by context,
 * then notes on the console and the files; or the message log. */
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "tui_console.h"
#include "tui_draw.h"
#include "tui_term.h"

#define A(pair, plain) ((attr_t)tui_attr(t, pair, plain))
#define HELP_MAX 300
#define HELP_W 160

static const char *const help_files[] = {
    "",
    "Files",
    "  Ctrl-S writes the scenario as Lua source (tostring(sc)); sj.load reads it back.",
    "  The write is atomic (a temporary file renamed over the target).",
    "  e writes ./<name>-<view>.png (or .svg, .pdf), c writes ./<name>.csv (paths prompted).",
    "  Console history: $XDG_STATE_HOME/skipjet/history (~/.local/state/skipjet/history).",
    "  SKIPJET_SIXEL=1 draws the plot as a sixel image, =0 never; unset, the terminal is asked.",
    "  Documentation: share/doc/tui.md.",
};

/* one key's help, wrapped to tw columns after the keys column */
static int key_lines(char lines[][HELP_W], int n, int max, const TuiKey *k, int tw)
{
    const char *h = k->help;
    for (int first = 1; *h && n < max; first = 0) {
        int len = (int)strlen(h);
        if (len > tw) {
            len = tw;
            while (len > 0 && h[len] != ' ') len--;
            if (len == 0) len = tw;
        }
        snprintf(lines[n++], HELP_W, "  %-16s %.*s", first ? k->label : "", len, h);
        h += len;
        while (*h == ' ') h++;
    }
    return n;
}

static int help_lines(char lines[][HELP_W], int max, int width)
{
    int n = 0;
    int tw = width - 20; /* room for the text after the keys column */
    if (tw < 20) tw = 20;
    if (tw > 130) tw = 130;
    for (int c = 0; c < TUI_NCTX && n < max; c++) {
        if (c) lines[n++][0] = 0;
        if (n < max) snprintf(lines[n++], HELP_W, "%s", tui_ctx_title[c]);
        for (int i = 0; i < tui_nkeys && n < max; i++)
            if (tui_keys[i].ctx == (TuiCtx)c) n = key_lines(lines, n, max, &tui_keys[i], tw);
    }
    if (n < max) lines[n++][0] = 0;
    for (int i = 0; tui_console_help[i] && n < max; i++) snprintf(lines[n++], HELP_W, "%s", tui_console_help[i]);
    for (size_t i = 0; i < sizeof help_files / sizeof help_files[0] && n < max; i++)
        snprintf(lines[n++], HELP_W, "%s", help_files[i]);
    return n;
}

/* the message log, each message wrapped to the width, newest last */
static int log_lines(const Tui *t, char lines[][HELP_W], int max, int width)
{
    int w = width < HELP_W - 1 ? width : HELP_W - 1, n = 0;
    if (w < 10) w = 10;
    int first = t->log.n > max ? t->log.n - max : 0;
    for (int i = first; i < t->log.n && n < max; i++) {
        const char *m = t->log.line[(t->log.first + i) % TUI_LOG_KEEP];
        do {
            int len = (int)strcspn(m, "\n");
            if (len > w) len = w;
            snprintf(lines[n++], HELP_W, "%.*s", len, m);
            m += len;
            if (*m == '\n') m++;
        } while (*m && n < max);
    }
    return n;
}

void tui_draw_help(Tui *t)
{
    static char lines[HELP_MAX * 4][HELP_W]; /* 190 KB: not on the stack */
    int n = t->help_log ? log_lines(t, lines, HELP_MAX * 4, COLS - 2) : help_lines(lines, HELP_MAX, COLS - 2);
    erase();
    attr_t a = A(C_HEAD, A_REVERSE);
    attron(a);
    mvhline(0, 0, ' ', COLS);
    mvaddnstr(0, 0, t->help_log ? " skipjet messages, newest last (j/k scroll, Esc closes)"
                                : " skipjet help: every key (j/k scroll, Esc closes)", COLS);
    attroff(a);
    int h = LINES - 2;
    if (t->help_top > n - h) t->help_top = n - h;
    if (t->help_top < 0) t->help_top = 0;
    for (int i = 0; i < h && t->help_top + i < n; i++) {
        const char *s = lines[t->help_top + i];
        int title = !t->help_log && s[0] && s[0] != ' ';
        tui_put_clip(1 + i, 1, COLS - 2, title ? A(C_GROUP, A_BOLD) | A_BOLD : 0, s);
    }
    char foot[64];
    snprintf(foot, sizeof foot, " %d-%d of %d ", t->help_top + 1, t->help_top + h < n ? t->help_top + h : n, n);
    tui_put_clip(LINES - 1, 0, COLS, A(C_DIM, A_DIM), foot);
}

/* Line editor and history (see tui_line.h). */
#define _POSIX_C_SOURCE 200809L
#include "tui_line.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "atomic_file.h"

#define HISTORY_KEEP 1000

static int is_cont(unsigned char c) { return (c & 0xC0) == 0x80; }

void tui_line_set(TuiLine *l, const char *s)
{
    size_t n = strlen(s);
    if (n >= TUI_LINE_MAX) n = TUI_LINE_MAX - 1;
    memcpy(l->buf, s, n);
    l->buf[n] = 0;
    l->len = l->cur = n;
}

void tui_line_insert(TuiLine *l, const char *s, size_t n)
{
    if (l->len + n >= TUI_LINE_MAX) return;
    memmove(l->buf + l->cur + n, l->buf + l->cur, l->len - l->cur + 1);
    memcpy(l->buf + l->cur, s, n);
    l->len += n;
    l->cur += n;
}

static size_t prev_pos(const TuiLine *l, size_t p)
{
    if (p == 0) return 0;
    p--;
    while (p > 0 && is_cont((unsigned char)l->buf[p])) p--;
    return p;
}

static size_t next_pos(const TuiLine *l, size_t p)
{
    if (p >= l->len) return l->len;
    p++;
    while (p < l->len && is_cont((unsigned char)l->buf[p])) p++;
    return p;
}

static void cut(TuiLine *l, size_t a, size_t b)
{
    if (b <= a) return;
    memmove(l->buf + a, l->buf + b, l->len - b + 1);
    l->len -= b - a;
    if (l->cur > b) l->cur -= b - a;
    else if (l->cur > a) l->cur = a;
}

int tui_line_edit(TuiLine *l, TuiAction a)
{
    switch (a) {
    case ACT_LE_LEFT: l->cur = prev_pos(l, l->cur); return 1;
    case ACT_LE_RIGHT: l->cur = next_pos(l, l->cur); return 1;
    case ACT_LE_HOME: l->cur = 0; return 1;
    case ACT_LE_END: l->cur = l->len; return 1;
    case ACT_LE_BS: cut(l, prev_pos(l, l->cur), l->cur); return 1;
    case ACT_LE_DEL: cut(l, l->cur, next_pos(l, l->cur)); return 1;
    case ACT_LE_KILL_START: cut(l, 0, l->cur); return 1;
    case ACT_LE_KILL_END: cut(l, l->cur, l->len); return 1;
    case ACT_LE_WORD: {
        size_t p = l->cur;
        while (p > 0 && l->buf[p - 1] == ' ') p--;
        while (p > 0 && l->buf[p - 1] != ' ') p--;
        cut(l, p, l->cur);
        return 1;
    }
    default: return 0;
    }
}

int tui_line_cols(const char *s, size_t n)
{
    int c = 0;
    for (size_t i = 0; i < n && s[i]; i++)
        if (!is_cont((unsigned char)s[i])) c++;
    return c;
}

/* {==== history ====} */

static void mkdirs(char *path)
{
    for (char *p = path + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        mkdir(path, 0700);
        *p = '/';
    }
}

/* one more line, the oldest dropped beyond HISTORY_KEEP */
static void push(TuiHistory *h, const char *s)
{
    if (h->n >= HISTORY_KEEP) {
        free(h->item[0]);
        memmove(h->item, h->item + 1, (size_t)(h->n - 1) * sizeof *h->item);
        h->n--;
    }
    if (h->n == h->cap) {
        int cap = h->cap ? 2 * h->cap : 64;
        char **it = realloc(h->item, (size_t)cap * sizeof *it);
        if (!it) return;
        h->item = it;
        h->cap = cap;
    }
    char *d = strdup(s);
    if (d) h->item[h->n++] = d;
}

/* The file trimmed to the lines kept (it grows by appends in a session),
 * whole or not at all; on a failure it stays as it was. */
static void rewrite(const TuiHistory *h)
{
    size_t len = 0;
    for (int i = 0; i < h->n; i++) len += strlen(h->item[i]) + 1;
    char *buf = malloc(len + 1), *p = buf;
    if (!buf) return;
    for (int i = 0; i < h->n; i++) p += sprintf(p, "%s\n", h->item[i]);
    sj_write_file(h->path, buf, len, NULL);
    free(buf);
}

void tui_history_load(TuiHistory *h)
{
    memset(h, 0, sizeof *h);
    const char *xdg = getenv("XDG_STATE_HOME");
    const char *home = getenv("HOME");
    if (xdg && *xdg) snprintf(h->path, sizeof h->path, "%s/skipjet/history", xdg);
    else if (home && *home) snprintf(h->path, sizeof h->path, "%s/.local/state/skipjet/history", home);
    else h->path[0] = 0;
    if (h->path[0]) {
        mkdirs(h->path);
        FILE *f = fopen(h->path, "r");
        int lines = 0;
        if (f) {
            char line[TUI_LINE_MAX];
            while (fgets(line, sizeof line, f)) {
                line[strcspn(line, "\n")] = 0;
                if (line[0]) push(h, line), lines++;
            }
            fclose(f);
        }
        if (lines > h->n) rewrite(h);
    }
    h->pos = h->n;
}

void tui_history_add(TuiHistory *h, const char *line)
{
    h->pos = h->n;
    if (!line[strspn(line, " \t")]) return;
    if (h->n && !strcmp(h->item[h->n - 1], line)) return;
    if (strchr(line, '\n')) return;
    push(h, line);
    h->pos = h->n;
    if (!h->path[0]) return;
    FILE *f = fopen(h->path, "a");
    if (f) {
        fprintf(f, "%s\n", line);
        fclose(f);
    }
}

void tui_history_move(TuiHistory *h, TuiLine *l, int dir)
{
    int np = h->pos + dir;
    if (np < 0 || np > h->n) return;
    if (h->pos == h->n) snprintf(h->draft, sizeof h->draft, "%s", l->buf);
    h->pos = np;
    tui_line_set(l, np == h->n ? h->draft : h->item[np]);
}

void tui_history_reset(TuiHistory *h)
{
    h->pos = h->n;
}

void tui_history_free(TuiHistory *h)
{
    for (int i = 0; i < h->n; i++) free(h->item[i]);
    free(h->item);
    memset(h, 0, sizeof *h);
}

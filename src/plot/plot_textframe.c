/* gnuplot's dumb terminal output cut into lines of exactly the requested
 * width in character cells: control bytes become spaces, colour escapes
 * stay only when colour was asked, a UTF-8 sequence is one cell. */
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

/* Length of the escape sequence at s (ESC [ ... final, or ESC x). */
static size_t esc_len(const char *s)
{
    if (s[1] == '[') {
        size_t i = 2;
        while (s[i] && ((unsigned char)s[i] < 0x40 || (unsigned char)s[i] > 0x7e)) i++;
        return s[i] ? i + 1 : i;
    }
    return s[1] ? 2 : 1;
}

/* One text line of exactly w cells: control bytes become spaces, escape
 * sequences are kept only with colour, UTF-8 sequences count one cell. */
static char *fit_line(const char *s, size_t n, int w, int color)
{
    PlotBuf b = {0};
    plot_buf_reset(&b);
    int cells = 0, had_esc = 0;
    size_t i = 0;
    while (i < n && cells < w) {
        unsigned char c = (unsigned char)s[i];
        if (c == 0x1b) {
            size_t k = esc_len(s + i);
            if (i + k > n) k = n - i;
            if (color && k > 2 && s[i + 1] == '[' && s[i + k - 1] == 'm') {
                plot_buf_add(&b, s + i, k);
                had_esc = 1;
            }
            i += k;
        } else if (c < 0x20 || c == 0x7f) {
            if (c != '\f' && c != '\r') {
                plot_buf_add(&b, " ", 1);
                cells++;
            }
            i++;
        } else if (c >= 0x80) {
            size_t k = 1;
            while (i + k < n && ((unsigned char)s[i + k] & 0xc0) == 0x80) k++;
            plot_buf_add(&b, s + i, k);
            cells++;
            i += k;
        } else {
            plot_buf_add(&b, s + i, 1);
            cells++;
            i++;
        }
    }
    /* Keep trailing colour resets so the line ends in the default colour. */
    while (color && i < n && s[i] == 0x1b) {
        size_t k = esc_len(s + i);
        if (i + k > n) k = n - i;
        if (k > 2 && s[i + 1] == '[' && s[i + k - 1] == 'm') plot_buf_add(&b, s + i, k);
        i += k;
    }
    for (; cells < w; cells++) plot_buf_add(&b, " ", 1);
    if (had_esc) plot_buf_add(&b, "\033[0m", 4);
    if (b.oom) {
        plot_buf_free(&b);
        return NULL;
    }
    return b.s;
}

int plot_take_text(const char *out, int w, int h, int color, char ***lines, SjErr *err)
{
    const char *s = out ? out : "";
    const char *ff = strrchr(s, '\f'); /* each page starts with a form feed */
    if (ff) s = ff + 1;
    char **ls = calloc((size_t)h + 1, sizeof *ls);
    if (!ls) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    for (int i = 0; i < h; i++) {
        size_t n = strcspn(s, "\n");
        ls[i] = fit_line(s, n, w, color);
        if (!ls[i]) {
            for (int j = 0; j < i; j++) free(ls[j]);
            free(ls);
            return sj_err(err, SJ_ENOMEM, "plot: out of memory");
        }
        s += n;
        if (*s == '\n') s++;
    }
    *lines = ls;
    return SJ_OK;
}

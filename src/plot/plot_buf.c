#include "plot_buf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sj_plot.h"

static int reserve(PlotBuf *b, size_t extra)
{
    if (b->oom) return -1;
    if (b->len + extra + 1 <= b->cap) return 0;
    size_t cap = b->cap ? b->cap : 256;
    while (cap < b->len + extra + 1) cap *= 2;
    char *s = realloc(b->s, cap);
    if (!s) {
        b->oom = 1;
        return -1;
    }
    b->s = s;
    b->cap = cap;
    return 0;
}

void plot_buf_reset(PlotBuf *b)
{
    b->len = 0;
    b->oom = 0;
    if (reserve(b, 0) == 0) b->s[0] = '\0';
}

void plot_buf_free(PlotBuf *b)
{
    free(b->s);
    memset(b, 0, sizeof *b);
}

void plot_buf_add(PlotBuf *b, const char *s, size_t n)
{
    if (reserve(b, n) < 0) return;
    memcpy(b->s + b->len, s, n);
    b->len += n;
    b->s[b->len] = '\0';
}

void plot_buf_puts(PlotBuf *b, const char *s)
{
    plot_buf_add(b, s, strlen(s));
}

void plot_buf_printf(PlotBuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char tmp[256];
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0) return;
    if ((size_t)n < sizeof tmp) {
        plot_buf_add(b, tmp, (size_t)n);
        return;
    }
    if (reserve(b, (size_t)n) < 0) return;
    va_start(ap, fmt);
    vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void plot_buf_quote(PlotBuf *b, const char *s)
{
    size_t need = sj_plot_quote(NULL, 0, s ? s : "");
    if (reserve(b, need) < 0) return;
    sj_plot_quote(b->s + b->len, need + 1, s ? s : "");
    b->len += need;
}

void plot_buf_num(PlotBuf *b, double v)
{
    if (isnan(v)) plot_buf_puts(b, "NaN");
    else if (isinf(v)) plot_buf_puts(b, v > 0 ? "1e308" : "-1e308");
    else plot_buf_printf(b, "%.17g", v);
}

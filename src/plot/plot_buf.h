/* A growable byte buffer for command streams and gnuplot output; internal
 * to src/plot. On allocation failure the buffer sets `oom` and keeps what it
 * had, so callers check once at the end. */
#ifndef SJ_PLOT_BUF_H
#define SJ_PLOT_BUF_H

#include <stdarg.h>
#include <stddef.h>

typedef struct PlotBuf {
    char *s;    /* NUL-terminated when len > 0 or after plot_buf_reset */
    size_t len;
    size_t cap;
    int oom;
} PlotBuf;

void plot_buf_reset(PlotBuf *b);               /* len = 0, keeps memory */
void plot_buf_free(PlotBuf *b);
void plot_buf_add(PlotBuf *b, const char *s, size_t n);
void plot_buf_puts(PlotBuf *b, const char *s);
void plot_buf_printf(PlotBuf *b, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* Appends s as a safe gnuplot single-quoted string (see sj_plot_quote). */
void plot_buf_quote(PlotBuf *b, const char *s);
/* Appends a number gnuplot reads back exactly (%.17g; NaN as NaN). */
void plot_buf_num(PlotBuf *b, double v);

#endif

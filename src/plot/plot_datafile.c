/* The binary data files gnuplot reads: the (x, y) pairs of a curve in
 * display units (decimated for live plots), and the engine-on intervals
 * as a step curve. Doubles in the machine's byte order ('%2double'). */
#define _GNU_SOURCE
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

static int write_doubles(const char *path, const double *v, size_t n, SjErr *err)
{
    FILE *f = fopen(path, "wb");
    if (!f) return sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(errno));
    size_t w = n ? fwrite(v, sizeof *v, n, f) : 0;
    int bad = w != n || ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad) return sj_err(err, SJ_EIO, "plot: cannot write '%.200s': %s", path, strerror(errno));
    return SJ_OK;
}

/* Writes the (x, y) pairs of one series on one panel in display units,
 * decimated to max_points when max_points > 0. Returns the number of pairs
 * written, or a negative code. */
long plot_write_xy(const char *path, const SjPlotColumn *cx, const SjPlotColumn *cy, double sx,
                   double sy, size_t n, long max_points, SjErr *err)
{
    size_t keep = n;
    size_t *idx = NULL;
    double *buf = NULL;
    long rc;
    if (max_points > 0 && n > (size_t)max_points) {
        idx = malloc((size_t)max_points * sizeof *idx);
        if (!idx) {
            rc = sj_err(err, SJ_ENOMEM, "plot: out of memory");
            goto out;
        }
        keep = sj_plot_decimate(cx->v, cy->v, n, (size_t)max_points, idx);
    }
    buf = malloc((keep ? keep : 1) * 2 * sizeof *buf);
    if (!buf) {
        rc = sj_err(err, SJ_ENOMEM, "plot: out of memory");
        goto out;
    }
    for (size_t i = 0; i < keep; i++) {
        size_t r = idx ? idx[i] : i;
        buf[2 * i] = cx->v[r] * sx;
        buf[2 * i + 1] = cy->v[r] * sy;
    }
    rc = write_doubles(path, buf, keep * 2, err);
    if (rc == SJ_OK) rc = (long)keep;
out:
    free(buf);
    free(idx);
    return rc;
}

static int engine_on(double e) { return e != 0 && !isnan(e); }

/* Intervals can be drawn when x never goes back and the engine is on
 * somewhere. */
static int engine_drawable(const SjPlotColumn *cx, const SjPlotColumn *ce, size_t n)
{
    if (n < 2) return 0;
    double prev = -INFINITY;
    size_t on = 0;
    for (size_t i = 0; i < n; i++) {
        double x = cx->v[i];
        if (isnan(x)) continue;
        if (x < prev) return 0;
        prev = x;
        if (engine_on(ce->v[i])) on++;
    }
    return on > 0;
}

static void add_point(PlotBuf *b, double x, double y)
{
    double pt[2] = {x, y};
    plot_buf_add(b, (const char *)pt, sizeof pt);
}

/* Writes the engine-on intervals of a series as a step curve between lo and hi
 * over x (which must not decrease); returns the number of intervals (0: no
 * file), or a negative code. */
long plot_write_engine(const char *path, const SjPlotColumn *cx, const SjPlotColumn *ce,
                       double sx, size_t n, double lo, double hi, SjErr *err)
{
    if (!engine_drawable(cx, ce, n)) return 0;
    PlotBuf b = {0};
    long nint = 0;
    add_point(&b, cx->v[0] * sx, lo);
    for (size_t i = 0; i < n;) {
        if (!engine_on(ce->v[i])) {
            i++;
            continue;
        }
        size_t a = i;
        while (i < n && engine_on(ce->v[i])) i++;
        /* it switched on after the row before */
        double xa = (a > 0 ? cx->v[a - 1] : cx->v[a]) * sx;
        double xb = cx->v[i < n ? i : n - 1] * sx;
        add_point(&b, xa, lo);
        add_point(&b, xa, hi);
        add_point(&b, xb, hi);
        add_point(&b, xb, lo);
        nint++;
    }
    add_point(&b, cx->v[n - 1] * sx, lo);
    long rc = b.oom ? sj_err(err, SJ_ENOMEM, "plot: out of memory")
                    : write_doubles(path, (const double *)(const void *)b.s,
                                    b.len / sizeof(double), err);
    plot_buf_free(&b);
    return rc < 0 ? rc : nint;
}

/* {==== Ground tracks ====} */

/* the longitude jumps between two rows: the date line, or a pole crossed
 * (180 deg at once); a line across the map there would be no track */
#define TRACK_JUMP_DEG 90.0

static void add_break(PlotBuf *b) { add_point(b, NAN, NAN); }

/* row i of a burn: on, or the row of its switch-off (the burn's end) */
static int burn_row(const SjPlotColumn *ce, size_t i)
{
    return engine_on(ce->v[i]) || (i > 0 && engine_on(ce->v[i - 1]));
}

long plot_write_track(const char *path, const SjPlotColumn *cx, const SjPlotColumn *cy,
                      const SjPlotColumn *ce, double sx, double sy, size_t n, long max_points,
                      SjErr *err)
{
    size_t keep = n, *idx = NULL;
    if (!ce && max_points > 0 && n > (size_t)max_points) {
        if (!(idx = malloc((size_t)max_points * sizeof *idx))) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
        keep = sj_plot_decimate(cx->v, cy->v, n, (size_t)max_points, idx);
    }
    PlotBuf b = {0};
    long pairs = 0;
    int open = 0; /* the last pair written is a point, not a break */
    double last_x = NAN;
    for (size_t k = 0; k < keep; k++) {
        size_t i = idx ? idx[k] : k;
        if (ce && !burn_row(ce, i)) {
            if (open) add_break(&b), open = 0;
            continue;
        }
        double x = cx->v[i] * sx, y = cy->v[i] * sy;
        if (open && fabs(x - last_x) > TRACK_JUMP_DEG) add_break(&b);
        add_point(&b, x, y);
        last_x = x, open = 1, pairs++;
    }
    free(idx);
    long rc = b.oom ? sj_err(err, SJ_ENOMEM, "plot: out of memory")
          : pairs ? write_doubles(path, (const double *)(const void *)b.s, b.len / sizeof(double), err)
                  : SJ_OK;
    plot_buf_free(&b);
    return rc < 0 ? rc : pairs;
}

long plot_write_point(const char *path, const SjPlotColumn *cx, const SjPlotColumn *cy, double sx,
                      double sy, size_t i, SjErr *err)
{
    double pt[2] = {cx->v[i] * sx, cy->v[i] * sy};
    int rc = write_doubles(path, pt, 2, err);
    return rc < 0 ? rc : 1;
}

/* Panels and their axes: "x:y" names resolved to columns with display
 * units and labels, the data range of a panel, and tic steps that suit
 * its size. */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot_internal.h"

const SjPlotColumn *plot_find_col(const SjPlotSeries *s, const char *name)
{
    for (int i = 0; i < s->ncols; i++)
        if (s->cols[i].name && strcmp(s->cols[i].name, name) == 0) return &s->cols[i];
    return NULL;
}

static void trim_copy(char *dst, size_t cap, const char *s, size_t n)
{
    while (n && (*s == ' ' || *s == '\t')) {
        s++;
        n--;
    }
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) n--;
    if (n >= cap) n = cap - 1;
    memcpy(dst, s, n);
    dst[n] = '\0';
}

static void list_columns(const SjPlotSeries *s, int ns, char *dst, size_t cap)
{
    dst[0] = '\0';
    size_t len = 0;
    for (int i = 0; i < ns && i < 1; i++)
        for (int c = 0; c < s[i].ncols && len + 2 < cap; c++)
            len += (size_t)snprintf(dst + len, cap - len, "%s%s", c ? ", " : "",
                                    s[i].cols[c].name ? s[i].cols[c].name : "?");
}

static int parse_axis(Axis *a, const char *name, const SjPlotSeries *s, int ns, int ascii)
{
    snprintf(a->name, sizeof a->name, "%s", name);
    const char *lu, *la;
    if (!sj_plot_column_info(name, &a->scale, &lu, &la)) lu = la = a->name;
    /* an unknown column is labelled by its name: the axis's own copy, since
     * `name` may be a caller's temporary */
    a->label = ascii ? la : lu;
    int found = 0;
    for (int i = 0; i < ns; i++) {
        const SjPlotColumn *c = plot_find_col(&s[i], name);
        if (!c) continue;
        if (!found) {
            if (c->scale != 0) a->scale = c->scale;
            if (c->label) a->label = c->label;
        }
        found = 1;
    }
    return found;
}

int plot_parse_panels(const SjPlotSpec *sp, const SjPlotSeries *s, int ns, int ascii,
                      Panel *pan, int *npan, SjErr *err)
{
    static const char *const def[] = {"L:H"};
    const char *const *names = sp->npanels > 0 ? sp->panels : def;
    int n = sp->npanels > 0 ? sp->npanels : 1;
    if (n > 16) return sj_err(err, SJ_EINVAL, "plot.panels: at most 16 panels (got %d)", n);
    for (int i = 0; i < n; i++) {
        const char *name = names[i] ? names[i] : "";
        const char *colon = strchr(name, ':');
        if (!colon || strchr(colon + 1, ':'))
            return sj_err(err, SJ_EINVAL,
                          "plot.panels[%d]: must be \"x:y\", two column names (got '%.60s')",
                          i + 1, name);
        char xn[64], yn[64];
        trim_copy(xn, sizeof xn, name, (size_t)(colon - name));
        trim_copy(yn, sizeof yn, colon + 1, strlen(colon + 1));
        if (!xn[0] || !yn[0])
            return sj_err(err, SJ_EINVAL,
                          "plot.panels[%d]: must be \"x:y\", two column names (got '%.60s')",
                          i + 1, name);
        char known[160];
        int okx = parse_axis(&pan[i].x, xn, s, ns, ascii);
        int oky = parse_axis(&pan[i].y, yn, s, ns, ascii);
        if (!okx || !oky) {
            list_columns(s, ns, known, sizeof known);
            return sj_err(err, SJ_EINVAL,
                          "plot.panels[%d]: no series has a column '%.40s' (columns: %s)", i + 1,
                          okx ? yn : xn, known);
        }
    }
    for (int i = 0; i < n; i++) {
        if (sp->xlabel) pan[i].x.label = sp->xlabel;
        if (sp->ylabel) pan[i].y.label = sp->ylabel;
    }
    *npan = n;
    return SJ_OK;
}

/* The data range of panel k in display units, over every series and the
 * horizontal/vertical reference lines; NaN when there is no data. */
void plot_data_range(const Build *B, int k, double *xlo, double *xhi, double *ylo, double *yhi)
{
    const Panel *pa = &B->pan[k];
    *xlo = *ylo = INFINITY;
    *xhi = *yhi = -INFINITY;
    for (int i = 0; i < B->ns; i++) {
        const SjPlotSeries *s = &B->s[i];
        const SjPlotColumn *cx = plot_find_col(s, pa->x.name), *cy = plot_find_col(s, pa->y.name);
        if (!cx || !cy || !cx->v || !cy->v) continue;
        double sx = cx->scale ? cx->scale : pa->x.scale, sy = cy->scale ? cy->scale : pa->y.scale;
        for (size_t r = 0; r < s->n; r++) {
            double x = cx->v[r] * sx, y = cy->v[r] * sy;
            if (!isfinite(x) || !isfinite(y)) continue;
            if (x < *xlo) *xlo = x;
            if (x > *xhi) *xhi = x;
            if (y < *ylo) *ylo = y;
            if (y > *yhi) *yhi = y;
        }
    }
    for (int r = 0; r < B->sp->nrefs; r++) {
        const SjPlotRef *rf = &B->sp->refs[r];
        if (!rf->column || !isfinite(rf->value)) continue;
        if (strcmp(rf->column, pa->y.name) == 0) {
            double y = rf->value * pa->y.scale;
            if (y < *ylo) *ylo = y;
            if (y > *yhi) *yhi = y;
        }
    }
    if (!(*xlo <= *xhi)) *xlo = *xhi = NAN;
    if (!(*ylo <= *yhi)) *ylo = *yhi = NAN;
}

/* A 1-2-5 step giving about `count` intervals over `range`; 0 when there
 * is no range (gnuplot then chooses). */
double plot_tic_step(double range, double count)
{
    if (!(range > 0) || !isfinite(range)) return 0;
    if (count < 2) count = 2;
    double raw = range / count;
    double mag = pow(10, floor(log10(raw)));
    double f = raw / mag;
    double step = f <= 1.4 ? 1 : f <= 3 ? 2 : f <= 7 ? 5 : 10;
    return step * mag;
}

/* The widest y tic label of panel k in characters, as "%g" prints the
 * multiples of the tic step that emit_panel will choose. */
int plot_ytic_chars(const Build *B, int k)
{
    double xlo, xhi, ylo, yhi;
    plot_data_range(B, k, &xlo, &xhi, &ylo, &yhi);
    if (isnan(ylo)) return 3;
    double range = yhi - ylo;
    if (!(range > 0)) range = fabs(yhi) > 0 ? fabs(yhi) * 0.02 : 1; /* gnuplot widens it */
    double step = plot_tic_step(range * 1.2, B->ph / 3.0);
    if (!(step > 0)) return 3;
    double lo = floor(ylo / step) * step, hi = ceil((yhi + 0.2 * range) / step) * step;
    int w = 1;
    char buf[64];
    for (int i = 0; i < 200 && lo + i * step <= hi + 0.5 * step; i++) {
        double v = lo + i * step;
        if (fabs(v) < 1e-9 * step) v = 0;
        int n = snprintf(buf, sizeof buf, "%g", v);
        if (n > w) w = n;
    }
    return w;
}

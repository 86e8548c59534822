/* Tables (a sweep summary): the rows split into one series per distinct
 * value of the group column (or group label), in their order, then drawn
 * as series with linespoints. */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

#define MAX_GROUPS 64

/* The buffers of a table split into groups. */
typedef struct Groups {
    size_t n;            /* rows */
    size_t ngroups;
    size_t *first;       /* per row: the first row of its group */
    size_t *heads;       /* per group: its first row */
    size_t *rows;        /* scratch: the rows of one group */
    SjPlotSeries *ser;
    SjPlotColumn *cols;  /* ngroups x ncols */
    double *vals;        /* n x ncols, each group's rows in order */
    char (*labels)[96];
} Groups;

static void groups_free(Groups *G)
{
    free(G->first);
    free(G->rows);
    free(G->heads);
    free(G->ser);
    free(G->cols);
    free(G->vals);
    free(G->labels);
}

static int same_group(const SjPlotTable *t, const SjPlotColumn *g, size_t a, size_t b)
{
    if (g) return g->v[a] == g->v[b] || (isnan(g->v[a]) && isnan(g->v[b]));
    if (t->group_labels)
        return strcmp(t->group_labels[a] ? t->group_labels[a] : "",
                      t->group_labels[b] ? t->group_labels[b] : "") == 0;
    return 1;
}

/* Group ids: the index of the first row with the same key. */
static int find_groups(const SjPlotTable *t, const SjPlotColumn *g, Groups *G, SjErr *err)
{
    size_t n = t->n, cap = n ? n : 1;
    G->n = n;
    G->first = malloc(cap * sizeof *G->first);
    G->rows = malloc(cap * sizeof *G->rows);
    G->heads = malloc(cap * sizeof *G->heads);
    if (!G->first || !G->rows || !G->heads) return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    for (size_t i = 0; i < n; i++) {
        size_t f = i;
        for (size_t j = 0; j < G->ngroups; j++) {
            if (same_group(t, g, G->heads[j], i)) {
                f = G->heads[j];
                break;
            }
        }
        if (f == i) G->heads[G->ngroups++] = i;
        G->first[i] = f;
    }
    if (n == 0) G->ngroups = 1;
    if (G->ngroups > MAX_GROUPS)
        return sj_err(err, SJ_EINVAL, "plot.group: at most %d groups (got %zu)", MAX_GROUPS,
                      G->ngroups);
    return SJ_OK;
}

static void group_label(const SjPlotTable *t, const SjPlotColumn *g, size_t h, char *dst,
                        size_t cap)
{
    if (g) {
        double sc = g->scale;
        if (sc == 0) sj_plot_column_info(g->name, &sc, NULL, NULL);
        snprintf(dst, cap, "%s = %g", g->name, t->n ? g->v[h] * sc : 0);
    } else if (t->group_labels) {
        snprintf(dst, cap, "%s", t->n && t->group_labels[h] ? t->group_labels[h] : "");
    } else {
        snprintf(dst, cap, "%s", t->label ? t->label : "");
    }
}

/* Copies each group's rows, in order, into its own columns. */
static int split_groups(const SjPlotTable *t, const SjPlotColumn *g, Groups *G, SjErr *err)
{
    size_t n = t->n, ng = G->ngroups, nc = (size_t)t->ncols;
    G->ser = calloc(ng, sizeof *G->ser);
    G->cols = calloc(ng * nc, sizeof *G->cols);
    G->vals = malloc((n ? n : 1) * nc * sizeof *G->vals);
    G->labels = calloc(ng, sizeof *G->labels);
    if (!G->ser || !G->cols || !G->vals || !G->labels)
        return sj_err(err, SJ_ENOMEM, "plot: out of memory");
    size_t off = 0;
    for (size_t gi = 0; gi < ng; gi++) {
        size_t h = n ? G->heads[gi] : 0, cnt = 0;
        for (size_t i = 0; i < n; i++)
            if (G->first[i] == h) G->rows[cnt++] = i;
        for (size_t c = 0; c < nc; c++) {
            SjPlotColumn *col = &G->cols[gi * nc + c];
            *col = t->cols[c];
            double *v = G->vals + off;
            for (size_t r = 0; r < cnt; r++) v[r] = t->cols[c].v ? t->cols[c].v[G->rows[r]] : NAN;
            col->v = v;
            off += cnt;
        }
        group_label(t, g, h, G->labels[gi], sizeof G->labels[gi]);
        G->ser[gi] = (SjPlotSeries){.label = G->labels[gi], .n = cnt, .ncols = t->ncols,
                                  .cols = &G->cols[gi * nc]};
    }
    return SJ_OK;
}

/* The default panel: the first two columns other than the group column. */
static int default_panel(const SjPlotTable *t, const SjPlotColumn *g, char *dst, size_t cap,
                         SjErr *err)
{
    const char *xy[2] = {NULL, NULL};
    int k = 0;
    for (int c = 0; c < t->ncols && k < 2; c++)
        if (&t->cols[c] != g) xy[k++] = t->cols[c].name;
    if (k < 2) return sj_err(err, SJ_EINVAL, "plot: a table needs two columns to plot");
    snprintf(dst, cap, "%.60s:%.60s", xy[0], xy[1]);
    return SJ_OK;
}

int sj_plot_table(SjPlotter *p, const SjPlotTable *t, const SjPlotSpec *spec,
                  SjPlotResult *res, SjErr *err)
{
    if (!p) return sj_err(err, SJ_EINVAL, "plot: no plotter");
    if (!t || t->ncols < 1 || !t->cols) return sj_err(err, SJ_EINVAL, "plot: empty table");
    const SjPlotColumn *g = NULL;
    if (t->group) {
        for (int c = 0; c < t->ncols; c++)
            if (t->cols[c].name && strcmp(t->cols[c].name, t->group) == 0) g = &t->cols[c];
        if (!g)
            return sj_err(err, SJ_EINVAL, "plot.group: the table has no column '%.60s'",
                          t->group);
    }
    Groups G = {0};
    SjPlotSpec sp = spec ? *spec : (SjPlotSpec){0};
    char defpanel[140];
    const char *dp[1] = {defpanel};
    int rc = find_groups(t, g, &G, err);
    if (rc == SJ_OK) rc = split_groups(t, g, &G, err);
    if (rc == SJ_OK && sp.npanels <= 0) {
        rc = default_panel(t, g, defpanel, sizeof defpanel, err);
        sp.npanels = 1;
        sp.panels = dp;
    }
    sp.no_engine = 1;
    if (rc == SJ_OK) rc = plot_draw(p, G.ser, (int)G.ngroups, &sp, SJ_PLOT_LINESPOINTS, res, err);
    groups_free(&G);
    return rc;
}

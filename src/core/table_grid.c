/* CSV text -> SjGrid, and the checks every user table passes. Pure: the
 * binding reads the file, the core parses and checks what it read. */
#include "table_grid.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isp.h"

typedef struct Reader {
    const char *p, *end;
    const char *field, *name;
    int line;
    SjErr *err;
} Reader;

/* The next line that is neither blank nor a comment, without its end of
 * line: [*s, *e). 0 at the end of the text. */
static int next_line(Reader *r, const char **s, const char **e)
{
    while (r->p < r->end) {
        const char *a = r->p, *b = memchr(a, '\n', (size_t)(r->end - a));
        if (!b) b = r->end;
        r->p = b < r->end ? b + 1 : b;
        r->line++;
        while (b > a && (b[-1] == '\r' || b[-1] == ' ' || b[-1] == '\t')) b--;
        while (a < b && (*a == ' ' || *a == '\t')) a++;
        if (a == b || *a == '#') continue;
        *s = a, *e = b;
        return 1;
    }
    return 0;
}

/* Splits [s, e) at commas into at most max cells (trimmed); the count, or
 * max + 1 when there are more. */
static int split(const char *s, const char *e, const char **cs, const char **ce, int max)
{
    int n = 0;
    for (;;) {
        const char *c = memchr(s, ',', (size_t)(e - s));
        const char *b = c ? c : e;
        if (n == max) return max + 1;
        const char *a = s, *z = b;
        while (a < z && (*a == ' ' || *a == '\t')) a++;
        while (z > a && (z[-1] == ' ' || z[-1] == '\t')) z--;
        cs[n] = a, ce[n] = z, n++;
        if (!c) return n;
        s = c + 1;
    }
}

/* The cell [a, b) as a number: the whole cell, nothing else. */
static int number(Reader *r, const char *a, const char *b, const char *what, double *out)
{
    char buf[64];
    size_t n = (size_t)(b - a);
    if (n == 0 || n >= sizeof buf)
        return sj_err(r->err, SJ_EINVAL, "%s: %s:%d: %s: expected a number (got \"%.*s\")", r->field, r->name,
                      r->line, what, (int)(n < 40 ? n : 40), a);
    memcpy(buf, a, n);
    buf[n] = 0;
    char *end;
    errno = 0;
    double v = strtod(buf, &end);
    if (*end)
        return sj_err(r->err, SJ_EINVAL, "%s: %s:%d: %s: expected a number (got \"%s\")", r->field, r->name,
                      r->line, what, buf);
    *out = v;
    return SJ_OK;
}

/* "M \ H_km" -> the scale of H (1000), "M \ H_m" -> 1; 0: not a 2-D header */
static double header_scale(const char *a, const char *b)
{
    const char *bs = memchr(a, '\\', (size_t)(b - a));
    if (!bs) return 0;
    const char *h = bs + 1;
    while (h < b && *h == ' ') h++;
    size_t n = (size_t)(b - h);
    if (n == 4 && !memcmp(h, "H_km", 4)) return 1000;
    if (n == 3 && !memcmp(h, "H_m", 3)) return 1;
    return -1;
}

static int parse_header(Reader *r, SjGrid *g, double *scale)
{
    const char *s, *e, *cs[SJ_GRID_MAXN + 1], *ce[SJ_GRID_MAXN + 1];
    if (!next_line(r, &s, &e))
        return sj_err(r->err, SJ_EINVAL, "%s: %s: no header line (expected \"M,<name>\" or \"M \\ H_km,...\")",
                      r->field, r->name);
    int n = split(s, e, cs, ce, SJ_GRID_MAXN + 1);
    if (ce[0] == cs[0] || cs[0][0] != 'M')
        return sj_err(r->err, SJ_EINVAL, "%s: %s:%d: the header must start with M (got \"%.*s\")", r->field,
                      r->name, r->line, (int)(ce[0] - cs[0] < 40 ? ce[0] - cs[0] : 40), cs[0]);
    *scale = header_scale(cs[0], ce[0]);
    if (*scale < 0)
        return sj_err(r->err, SJ_EINVAL, "%s: %s:%d: the altitude axis must be H_km or H_m (got \"%.*s\")",
                      r->field, r->name, r->line, (int)(ce[0] - cs[0] < 40 ? ce[0] - cs[0] : 40), cs[0]);
    if (*scale == 0) { /* 1-D: "M,<name>" */
        if (n != 2)
            return sj_err(r->err, SJ_EINVAL, "%s: %s:%d: a table of M alone has 2 columns, M and the value (got %d)",
                          r->field, r->name, r->line, n);
        g->nH = 0;
        return SJ_OK;
    }
    if (n - 1 > SJ_GRID_MAXN || n - 1 < 2)
        return sj_err(r->err, SJ_EINVAL, "%s: %s:%d: needs 2 to %d altitudes (got %d)", r->field, r->name, r->line,
                      SJ_GRID_MAXN, n - 1);
    g->nH = n - 1;
    for (int j = 0; j < g->nH; j++) {
        char what[24];
        snprintf(what, sizeof what, "H[%d]", j + 1);
        int rc = number(r, cs[j + 1], ce[j + 1], what, &g->H_m[j]);
        if (rc) return rc;
        g->H_m[j] *= *scale;
    }
    return SJ_OK;
}

int sj_grid_parse_csv(const char *text, size_t len, const char *field, const char *name, SjGrid *g,
                      SjErr *err)
{
    Reader r = {text, text + len, field, name, 0, err};
    memset(g, 0, sizeof *g);
    double scale;
    int rc = parse_header(&r, g, &scale);
    if (rc) return rc;
    int cols = g->nH ? g->nH : 1;
    const char *s, *e, *cs[SJ_GRID_MAXN + 2], *ce[SJ_GRID_MAXN + 2];
    while (next_line(&r, &s, &e)) {
        if (g->nM == SJ_GRID_MAXN)
            return sj_err(err, SJ_EINVAL, "%s: %s:%d: at most %d Mach numbers", field, name, r.line, SJ_GRID_MAXN);
        int n = split(s, e, cs, ce, cols + 1);
        if (n != cols + 1)
            return sj_err(err, SJ_EINVAL, "%s: %s:%d: expected %d values after M, as the header has (got %s%d)",
                          field, name, r.line, cols, n > cols + 1 ? "more than " : "", n > cols + 1 ? cols : n - 1);
        char what[32];
        snprintf(what, sizeof what, "M[%d]", g->nM + 1);
        if ((rc = number(&r, cs[0], ce[0], what, &g->M[g->nM]))) return rc;
        for (int j = 0; j < cols; j++) {
            snprintf(what, sizeof what, "row %d, column %d", g->nM + 1, j + 2);
            if ((rc = number(&r, cs[j + 1], ce[j + 1], what, &g->v[g->nM][j]))) return rc;
        }
        g->nM++;
    }
    if (g->nM < 2)
        return sj_err(err, SJ_EINVAL, "%s: %s: needs 2 to %d Mach numbers (got %d)", field, name, SJ_GRID_MAXN,
                      g->nM);
    return SJ_OK;
}

int sj_grid_check(const SjGrid *g, const char *field, const char *key, double lo, double hi, SjErr *err)
{
    if (g->nM < 2 || g->nM > SJ_GRID_MAXN || g->nH == 1 || g->nH < 0 || g->nH > SJ_GRID_MAXN)
        return sj_err(err, SJ_EINVAL, "%s: needs 2 to %d nodes per axis (got %d x %d)", field, SJ_GRID_MAXN, g->nM,
                      g->nH);
    for (int i = 0; i < g->nM; i++)
        if (!(g->M[i] >= 0 && g->M[i] <= SJ_ISP_M_MAX) || (i && g->M[i] <= g->M[i - 1]))
            return sj_err(err, SJ_EINVAL, "%s.M[%d]: must be in [0, %g] and increasing (got %g)", field, i + 1,
                          SJ_ISP_M_MAX, sj_printable(g->M[i]));
    for (int j = 0; j < g->nH; j++)
        if (!(g->H_m[j] >= 0 && g->H_m[j] <= SJ_ISP_H_MAX) || (j && g->H_m[j] <= g->H_m[j - 1]))
            return sj_err(err, SJ_EINVAL, "%s.H[%d]: must be in [0, %g] m and increasing (got %g)", field, j + 1,
                          SJ_ISP_H_MAX, sj_printable(g->H_m[j]));
    int cols = g->nH ? g->nH : 1;
    for (int i = 0; i < g->nM; i++)
        for (int j = 0; j < cols; j++)
            if (!(g->v[i][j] >= lo && g->v[i][j] <= hi)) {
                if (g->nH)
                    return sj_err(err, SJ_EINVAL, "%s.%s[%d][%d]: must be in [%g, %g] (got %g)", field, key, i + 1, j + 1,
                                  lo, hi, sj_printable(g->v[i][j]));
                return sj_err(err, SJ_EINVAL, "%s.%s[%d]: must be in [%g, %g] (got %g)", field, key, i + 1, lo, hi,
                              sj_printable(g->v[i][j]));
            }
    return SJ_OK;
}

#include "isp.h"
#include "isp_patches.h"

#include <math.h>
#include <string.h>

static const SjIspTable table1 = {
    .nM = 7,
    .nH = 7,
    .M = {3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0},
    .H_m = {2000, 5000, 11000, 25000, 30000, 35000, 40000},
    .isp = {
        {11300.0, 11493.0, 11848.0, 11729.0, 11554.0, 11363.0, 11000.0},
        {11492.0, 11760.0, 12322.0, 12230.0, 11969.0, 11700.0, 11430.0},
        {11338.0, 11610.0, 12253.0, 12176.0, 11870.0, 11563.0, 11258.0},
        {10926.0, 11302.0, 12018.0, 11925.0, 11592.0, 11251.0, 10914.0},
        {10322.0, 10704.0, 11511.0, 11423.0, 11053.0, 10687.0, 10321.0},
        {9583.2, 9984.9, 10858.0, 10744.0, 10348.0, 9957.4, 9568.3},
        {9000.0, 9200.7, 10105.0, 9989.6, 9568.6, 9141.1, 8729.9},
    },
};

const SjIspTable *sj_isp_table1(void) { return &table1; }

int sj_isp_table_check(const SjIspTable *t, SjErr *err)
{
    if (t->nM < 2 || t->nM > SJ_ISP_MAXN || t->nH < 2 || t->nH > SJ_ISP_MAXN)
        return sj_err(err, SJ_EINVAL, "engine.isp_table: needs 2 to %d rows and columns (got %d x %d)",
                      SJ_ISP_MAXN, t->nM, t->nH);
    for (int i = 0; i < t->nM; i++)
        if (!(t->M[i] >= 0 && t->M[i] <= SJ_ISP_M_MAX) || (i && t->M[i] <= t->M[i - 1]))
            return sj_err(err, SJ_EINVAL, "engine.isp_table.M[%d]: must be in [0, %g] and increasing (got %g)",
                          i + 1, SJ_ISP_M_MAX, sj_printable(t->M[i]));
    for (int j = 0; j < t->nH; j++)
        if (!(t->H_m[j] >= 0 && t->H_m[j] <= SJ_ISP_H_MAX) || (j && t->H_m[j] <= t->H_m[j - 1]))
            return sj_err(err, SJ_EINVAL, "engine.isp_table.H[%d]: must be in [0, %g] m and increasing (got %g)",
                          j + 1, SJ_ISP_H_MAX, sj_printable(t->H_m[j]));
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++)
            if (!(t->isp[i][j] >= SJ_ISP_MIN && t->isp[i][j] <= SJ_ISP_MAX))
                return sj_err(err, SJ_EINVAL, "engine.isp_table.isp[%d][%d]: must be in [%g, %g] m/s (got %g)",
                              i + 1, j + 1, SJ_ISP_MIN, SJ_ISP_MAX, sj_printable(t->isp[i][j]));
    return SJ_OK;
}

/* The cell [x_i, x_i+1) that holds v (the first or the last one beyond
 * the ends), searched from cell i. */
static int cell(const double *x, int n, double v, int i)
{
    if (i < 0 || i > n - 2) i = 0;
    while (i > 0 && v < x[i]) i--;
    while (i < n - 2 && v >= x[i + 1]) i++;
    return i;
}

/* Normalised fit variables: [-1, 1] over the table. */
static void fit_xy(const SjIspTable *t, double M, double H, double *x, double *y)
{
    double m0 = t->M[0], m1 = t->M[t->nM - 1], h0 = t->H_m[0], h1 = t->H_m[t->nH - 1];
    *x = (2 * M - m0 - m1) / (m1 - m0);
    *y = (2 * H - h0 - h1) / (h1 - h0);
}

static double fit_eval(const SjIspModel *m, double M, double H)
{
    double x, y;
    fit_xy(&m->tab, M, H, &x, &y);
    double px[SJ_FIT_DEG + 1], py[SJ_FIT_DEG + 1];
    px[0] = py[0] = 1;
    for (int k = 1; k <= SJ_FIT_DEG; k++) px[k] = px[k - 1] * x, py[k] = py[k - 1] * y;
    double s = 0;
    for (int a = 0; a <= SJ_FIT_DEG; a++)
        for (int b = 0; b <= SJ_FIT_DEG; b++) s += m->fit[a * (SJ_FIT_DEG + 1) + b] * px[a] * py[b];
    return s;
}

/* Least squares by the normal equations (16 unknowns on [-1,1]^2 monomials,
 * well enough conditioned), solved by Cholesky. */
static int build_fit(SjIspModel *m)
{
    enum { N = (SJ_FIT_DEG + 1) * (SJ_FIT_DEG + 1) };
    const SjIspTable *t = &m->tab;
    double A[N][N] = {{0}}, r[N] = {0};
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++) {
            double x, y, phi[N], px[SJ_FIT_DEG + 1], py[SJ_FIT_DEG + 1];
            fit_xy(t, t->M[i], t->H_m[j], &x, &y);
            px[0] = py[0] = 1;
            for (int k = 1; k <= SJ_FIT_DEG; k++) px[k] = px[k - 1] * x, py[k] = py[k - 1] * y;
            for (int a = 0; a <= SJ_FIT_DEG; a++)
                for (int b = 0; b <= SJ_FIT_DEG; b++) phi[a * (SJ_FIT_DEG + 1) + b] = px[a] * py[b];
            /* relative least squares: weight each node by 1/isp */
            double w = 1.0 / t->isp[i][j];
            for (int p = 0; p < N; p++) {
                r[p] += w * w * phi[p] * t->isp[i][j];
                for (int q = 0; q < N; q++) A[p][q] += w * w * phi[p] * phi[q];
            }
        }
    int n = N;
    if (t->nM <= SJ_FIT_DEG || t->nH <= SJ_FIT_DEG) {
        /* too few nodes for the tensor fit: fall back to the table mean */
        double s = 0;
        for (int i = 0; i < t->nM; i++)
            for (int j = 0; j < t->nH; j++) s += t->isp[i][j];
        memset(m->fit, 0, sizeof m->fit);
        m->fit[0] = s / (t->nM * t->nH);
    } else {
        double L[N][N] = {{0}};
        for (int i = 0; i < n; i++)
            for (int j = 0; j <= i; j++) {
                double s = A[i][j];
                for (int k = 0; k < j; k++) s -= L[i][k] * L[j][k];
                if (i == j) {
                    if (s <= 0) return SJ_EINVAL;
                    L[i][i] = sqrt(s);
                } else {
                    L[i][j] = s / L[j][j];
                }
            }
        double z[N];
        for (int i = 0; i < n; i++) {
            double s = r[i];
            for (int k = 0; k < i; k++) s -= L[i][k] * z[k];
            z[i] = s / L[i][i];
        }
        for (int i = n - 1; i >= 0; i--) {
            double s = z[i];
            for (int k = i + 1; k < n; k++) s -= L[k][i] * m->fit[k];
            m->fit[i] = s / L[i][i];
        }
    }
    double e = 0;
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++) {
            double d = fabs(fit_eval(m, t->M[i], t->H_m[j]) - t->isp[i][j]) / t->isp[i][j];
            if (d > e) e = d;
        }
    m->fit_max_rel_err = e;
    return SJ_OK;
}

int sj_isp_init(SjIspModel *m, const SjIspTable *tab, SjIspSource src, SjInterp interp,
                SjEnvelope env, double isp_const, SjErr *err)
{
    /* no memset: the patches are written by sj_isp_patches, the fit by build_fit */
    m->source = src;
    m->interp = interp;
    m->envelope = env;
    m->isp_const = isp_const;
    if (src == SJ_ISP_CONST && (!isfinite(isp_const) || isp_const <= 0))
        return sj_err(err, SJ_EINVAL, "engine.isp: must be > 0 (got %g)", isp_const);
    m->tab = tab ? *tab : table1;
    int rc = sj_isp_table_check(&m->tab, err);
    if (rc) return rc;
    for (int i = 0; i + 1 < m->tab.nM; i++) m->inv_dM[i] = 1.0 / (m->tab.M[i + 1] - m->tab.M[i]);
    for (int j = 0; j + 1 < m->tab.nH; j++) m->inv_dH[j] = 1.0 / (m->tab.H_m[j + 1] - m->tab.H_m[j]);
    if (src == SJ_ISP_TABLE) sj_isp_patches(m);
    m->fit_max_rel_err = NAN;
    if (src == SJ_ISP_FIT && build_fit(m))
        return sj_err(err, SJ_EINVAL, "engine.isp_table: the polynomial fit is singular");
    return SJ_OK;
}

int sj_isp_inside(const SjIspModel *m, double M, double H_m)
{
    const SjIspTable *t = &m->tab;
    return M >= t->M[0] && M <= t->M[t->nM - 1] && H_m >= t->H_m[0] && H_m <= t->H_m[t->nH - 1];
}

/* The source's value at a point inside the table's rectangle. */
static double eval_in(const SjIspModel *m, double M, double H, SjIspCell *at)
{
    const SjIspTable *t = &m->tab;
    if (m->source == SJ_ISP_FIT) return fit_eval(m, M, H);
    int i = at->i = cell(t->M, t->nM, M, at->i), j = at->j = cell(t->H_m, t->nH, H, at->j);
    return sj_isp_cell_value(m, i, j, M, H);
}

double sj_isp_eval(const SjIspModel *m, double M, double H_m, int *outside)
{
    SjIspCell c = {0, 0};
    return sj_isp_eval_near(m, M, H_m, outside, &c);
}

double sj_isp_eval_far(const SjIspModel *m, double M, double H_m, int *outside, SjIspCell *cell)
{
    if (m->source == SJ_ISP_CONST) {
        if (outside) *outside = 0;
        return m->isp_const;
    }
    const SjIspTable *t = &m->tab;
    double M0 = t->M[0], M1 = t->M[t->nM - 1], H0 = t->H_m[0], H1 = t->H_m[t->nH - 1];
    double Mc = M < M0 ? M0 : M > M1 ? M1 : M;
    double Hc = H_m < H0 ? H0 : H_m > H1 ? H1 : H_m;
    int out = (Mc != M) || (Hc != H_m);
    if (outside) *outside = out;
    if (!out) return eval_in(m, M, H_m, cell);
    if (m->envelope == SJ_ENV_CUTOFF) return 0.0;
    double fcc = eval_in(m, Mc, Hc, cell);
    if (m->envelope == SJ_ENV_CLAMP) return fcc;
    /* extrapolate: the edge cell's secants continue the surface linearly
     * (for the bilinear source this is exactly the edge cell's bilinear
     * form); continuous across the envelope's boundary. Each corner is
     * read once (a sixth of a Fig. 7 flight's RHS calls come here). */
    double dM = M - Mc, dH = H_m - Hc, f = fcc, fac = 0, fca = 0;
    double Ma = dM > 0 ? t->M[t->nM - 2] : t->M[1];
    double Ha = dH > 0 ? t->H_m[t->nH - 2] : t->H_m[1];
    if (dM != 0) {
        fac = eval_in(m, Ma, Hc, cell);
        f += dM * (fcc - fac) / (Mc - Ma);
    }
    if (dH != 0) {
        fca = eval_in(m, Mc, Ha, cell);
        f += dH * (fcc - fca) / (Hc - Ha);
    }
    if (dM != 0 && dH != 0) {
        double faa = eval_in(m, Ma, Ha, cell);
        f += dM * dH * (fcc - fac - fca + faa) / ((Mc - Ma) * (Hc - Ha));
    }
    return f > 0 ? f : 0.0;
}

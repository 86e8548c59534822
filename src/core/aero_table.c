/* Aerodynamic tables (aero_table.h): the cubic is the Hermite form of the
 * node values and node slopes, so it needs no patch coefficients; a 1-D
 * table is the 2-D one with a single altitude column. */
#include "aero_table.h"

#include "aero.h"

#include <string.h>

/* Slope at node i of the parabola through nodes i-1, i, i+1 (one-sided
 * three-point at the ends, the secant with two nodes): shared by both
 * cells meeting at a node, so the interpolant is C1. Written in the
 * divided differences, so that constant data has slopes of exactly 0 (a
 * constant table flies as the constant, bit for bit). */
static double slope(const double *x, const double *f, int n, int stride, int i)
{
#define F(k) f[(k) * stride]
#define D(k) ((F((k) + 1) - F(k)) / (x[(k) + 1] - x[k])) /* the secant of cell k */
    if (n == 2) return D(0);
    if (i == 0) {
        double h0 = x[1] - x[0], h1 = x[2] - x[1];
        return D(0) - h0 * (D(1) - D(0)) / (h0 + h1);
    }
    if (i == n - 1) {
        double h0 = x[n - 2] - x[n - 3], h1 = x[n - 1] - x[n - 2];
        return D(n - 2) + h1 * (D(n - 2) - D(n - 3)) / (h0 + h1);
    }
    double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
    return (hl * D(i) + hr * D(i - 1)) / (hl + hr);
#undef D
#undef F
}

void sj_aero_table_init(SjAeroTable *t, const SjGrid *g, SjInterp interp, SjEnvelope env)
{
    memset(t, 0, sizeof *t);
    t->g = *g;
    t->interp = interp;
    t->envelope = env;
    const SjGrid *G = &t->g;
    int nH = G->nH ? G->nH : 1;
    for (int i = 0; i < G->nM; i++)
        for (int j = 0; j < nH; j++) {
            t->fM[i][j] = slope(G->M, &G->v[0][j], G->nM, SJ_GRID_MAXN, i);
            t->fH[i][j] = G->nH ? slope(G->H_m, &G->v[i][0], G->nH, 1, j) : 0;
        }
    for (int i = 0; i < G->nM; i++)
        for (int j = 0; j < nH; j++) t->fMH[i][j] = G->nH ? slope(G->H_m, &t->fM[i][0], G->nH, 1, j) : 0;
}

/* the cell [x_i, x_i+1] that holds v, which lies inside the axis */
static int cell(const double *x, int n, double v)
{
    int lo = 0, hi = n - 2;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (x[mid] <= v) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

/* Hermite basis on [0, 1]: values h0 (at 0), h1 (at 1), slopes d0, d1 */
static void hermite(double u, double *h0, double *h1, double *d0, double *d1)
{
    double u2 = u * u, u3 = u2 * u;
    *h0 = 2 * u3 - 3 * u2 + 1;
    *h1 = -2 * u3 + 3 * u2;
    *d0 = u3 - 2 * u2 + u;
    *d1 = u3 - u2;
}

/* The value at a point inside the table, in the form "corner value plus
 * differences" so that constant data gives the constant exactly. */
static double eval_in(const SjAeroTable *t, double M, double H)
{
    const SjGrid *G = &t->g;
    int i = cell(G->M, G->nM, M), j = G->nH ? cell(G->H_m, G->nH, H) : 0;
    double hu = G->M[i + 1] - G->M[i], u = (M - G->M[i]) / hu;
    double A = u, du0 = 0, du1 = 0, h0;
    if (t->interp == SJ_INTERP_CUBIC) hermite(u, &h0, &A, &du0, &du1);
    if (!G->nH) {
        double f0 = G->v[i][0], f1 = G->v[i + 1][0];
        double s = f0 + A * (f1 - f0);
        if (t->interp == SJ_INTERP_CUBIC) s += hu * (du0 * t->fM[i][0] + du1 * t->fM[i + 1][0]);
        return s;
    }
    double hv = G->H_m[j + 1] - G->H_m[j], v = (H - G->H_m[j]) / hv;
    double B = v, dv0 = 0, dv1 = 0;
    if (t->interp == SJ_INTERP_CUBIC) hermite(v, &h0, &B, &dv0, &dv1);
    double f00 = G->v[i][j], f10 = G->v[i + 1][j], f01 = G->v[i][j + 1], f11 = G->v[i + 1][j + 1];
    double s = f00 + A * (f10 - f00) + B * (f01 - f00) + A * B * ((f11 - f10) - (f01 - f00));
    if (t->interp == SJ_INTERP_LINEAR) return s;
    double pu[2] = {1 - A, A}, du[2] = {du0, du1}, pv[2] = {1 - B, B}, dv[2] = {dv0, dv1};
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            int p = i + a, q = j + b;
            s += hu * du[a] * pv[b] * t->fM[p][q] + hv * pu[a] * dv[b] * t->fH[p][q]
                 + hu * hv * du[a] * dv[b] * t->fMH[p][q];
        }
    return s;
}

double sj_aero_table_eval(const SjAeroTable *t, double M, double H_m, int *outside)
{
    const SjGrid *G = &t->g;
    double M0 = G->M[0], M1 = G->M[G->nM - 1];
    double Mc = M < M0 ? M0 : M > M1 ? M1 : M, Hc = H_m;
    if (G->nH) {
        double H0 = G->H_m[0], H1 = G->H_m[G->nH - 1];
        Hc = H_m < H0 ? H0 : H_m > H1 ? H1 : H_m;
    }
    int out = Mc != M || Hc != H_m;
    if (outside) *outside = out;
    double f = eval_in(t, Mc, Hc);
    if (!out || t->envelope == SJ_ENV_CLAMP) return f;
    /* extrapolate: the edge cells' secants continue the surface linearly */
    double dM = M - Mc, dH = H_m - Hc;
    double Ma = dM > 0 ? G->M[G->nM - 2] : G->M[1];
    if (dM != 0) f += dM * (f - eval_in(t, Ma, Hc)) / (Mc - Ma);
    if (dH != 0) {
        double Ha = dH > 0 ? G->H_m[G->nH - 2] : G->H_m[1];
        f += dH * (eval_in(t, Mc, Hc) - eval_in(t, Mc, Ha)) / (Hc - Ha);
        if (dM != 0)
            f += dM * dH * (eval_in(t, Mc, Hc) - eval_in(t, Ma, Hc) - eval_in(t, Mc, Ha) + eval_in(t, Ma, Ha))
                 / ((Mc - Ma) * (Hc - Ha));
    }
    return f > 0 ? f : 0.0;
}

void sj_aero_forces_tables(const SjAero *a, double rho, double V, double M, double H_m, int lift_on,
                           double *X_N, double *Y_N)
{
    double X = sj_aero_cx(a, M, H_m) * 0.5 * rho * V * V * a->S_m2;
    *X_N = X;
    *Y_N = lift_on ? sj_aero_K(a, M, H_m) * X : 0.0;
}

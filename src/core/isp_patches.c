/* The Isp table's bicubic patches, built once per table (isp_patches.h). */
#include "isp_patches.h"

#include <pthread.h>
#include <string.h>

typedef double Patches[SJ_ISP_MAXN - 1][SJ_ISP_MAXN - 1][16];

/* Derivative at node i of the parabola through nodes i-1, i, i+1 (one-sided
 * three-point at the ends): shared by both cells that meet at a node, so the
 * bicubic surface is C1. */
static double node_slope(const double *x, const double *f, int n, int stride, int i)
{
#define F(k) f[(k) * stride]
    if (n == 2) return (F(1) - F(0)) / (x[1] - x[0]);
    if (i == 0) {
        double h0 = x[1] - x[0], h1 = x[2] - x[1];
        return -(2 * h0 + h1) / (h0 * (h0 + h1)) * F(0) + (h0 + h1) / (h0 * h1) * F(1)
               - h0 / (h1 * (h0 + h1)) * F(2);
    }
    if (i == n - 1) {
        double h0 = x[n - 2] - x[n - 3], h1 = x[n - 1] - x[n - 2];
        return h1 / (h0 * (h0 + h1)) * F(n - 3) - (h0 + h1) / (h0 * h1) * F(n - 2)
               + (2 * h1 + h0) / (h1 * (h0 + h1)) * F(n - 1);
    }
    double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
    return (hl * hl * (F(i + 1) - F(i)) + hr * hr * (F(i) - F(i - 1))) / (hl * hr * (hl + hr));
#undef F
}

static void build_patches(const SjIspTable *t, Patches *out)
{
    double fx[SJ_ISP_MAXN][SJ_ISP_MAXN], fy[SJ_ISP_MAXN][SJ_ISP_MAXN], fxy[SJ_ISP_MAXN][SJ_ISP_MAXN];
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++) {
            fx[i][j] = node_slope(t->M, &t->isp[0][j], t->nM, SJ_ISP_MAXN, i);
            fy[i][j] = node_slope(t->H_m, &t->isp[i][0], t->nH, 1, j);
        }
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++) fxy[i][j] = node_slope(t->H_m, &fx[i][0], t->nH, 1, j);

    static const double H[4][4] = {{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}};
    for (int i = 0; i + 1 < t->nM; i++)
        for (int j = 0; j + 1 < t->nH; j++) {
            double hu = t->M[i + 1] - t->M[i], hv = t->H_m[j + 1] - t->H_m[j];
            double F[4][4];
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2; b++) {
                    F[a][b] = t->isp[i + a][j + b];
                    F[a][b + 2] = fy[i + a][j + b] * hv;
                    F[a + 2][b] = fx[i + a][j + b] * hu;
                    F[a + 2][b + 2] = fxy[i + a][j + b] * hu * hv;
                }
            double T[4][4] = {{0}};
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++)
                    for (int k = 0; k < 4; k++) T[a][b] += H[a][k] * F[k][b];
            double *c = (*out)[i][j];
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++) {
                    double s = 0;
                    for (int k = 0; k < 4; k++) s += T[a][k] * H[b][k];
                    c[a * 4 + b] = s;
                }
        }
}

/* Copies the (nM - 1) x (nH - 1) patches in use. */
static void copy_patches(Patches *dst, const Patches *src, const SjIspTable *t)
{
    for (int i = 0; i + 1 < t->nM; i++) memcpy((*dst)[i], (*src)[i], sizeof(double) * 16 * (size_t)(t->nH - 1));
}

/* Same sizes, axes and values at every node in use. */
static int same_table(const SjIspTable *a, const SjIspTable *b)
{
    if (a->nM != b->nM || a->nH != b->nH) return 0;
    if (memcmp(a->M, b->M, sizeof(double) * (size_t)a->nM) || memcmp(a->H_m, b->H_m, sizeof(double) * (size_t)a->nH))
        return 0;
    for (int i = 0; i < a->nM; i++)
        if (memcmp(a->isp[i], b->isp[i], sizeof(double) * (size_t)a->nH)) return 0;
    return 1;
}

/* Table 1's patches, built once per process. */
static Patches table1_patches;
static pthread_once_t table1_once = PTHREAD_ONCE_INIT;

static void build_table1(void) { build_patches(sj_isp_table1(), &table1_patches); }

/* The other tables: the last KEEP built, replaced in turn (a Monte Carlo
 * that scales the table flies a new one every sample: it then builds as
 * before, plus a compare and a copy). */
#define KEEP 8
static struct {
    SjIspTable tab;
    Patches patch;
} kept[KEEP];
static int nkept, next_slot;
static pthread_mutex_t kept_lock = PTHREAD_MUTEX_INITIALIZER;

void sj_isp_patches_build(SjIspModel *m) { build_patches(&m->tab, &m->patch); }

void sj_isp_patches(SjIspModel *m)
{
    const SjIspTable *t = &m->tab;
    if (same_table(t, sj_isp_table1())) {
        pthread_once(&table1_once, build_table1);
        copy_patches(&m->patch, &table1_patches, t);
        return;
    }
    pthread_mutex_lock(&kept_lock);
    for (int k = 0; k < nkept; k++)
        if (same_table(t, &kept[k].tab)) {
            copy_patches(&m->patch, &kept[k].patch, t);
            pthread_mutex_unlock(&kept_lock);
            return;
        }
    pthread_mutex_unlock(&kept_lock);
    /* built outside the lock: another thread's copy goes on meanwhile */
    build_patches(t, &m->patch);
    pthread_mutex_lock(&kept_lock);
    int k = next_slot;
    next_slot = (next_slot + 1) % KEEP;
    if (nkept < KEEP) nkept++;
    kept[k].tab = *t;
    copy_patches(&kept[k].patch, &m->patch, t);
    pthread_mutex_unlock(&kept_lock);
}

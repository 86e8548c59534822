/* Isp(M, H): interpolation through the table's nodes, smoothness, the fit's
 * error, the envelope policies, and the shipped CSV equal to the table. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isp.h"
#include "tap.h"

static SjIspModel mk(SjIspSource s, SjInterp i, SjEnvelope e)
{
    SjIspModel m;
    SjErr err;
    if (sj_isp_init(&m, NULL, s, i, e, 9000, &err)) {
        tap_ok(0, "init: %s", err.msg);
        exit(1);
    }
    return m;
}

int main(void)
{
    const SjIspTable *t = sj_isp_table1();
    SjIspModel lin = mk(SJ_ISP_TABLE, SJ_INTERP_LINEAR, SJ_ENV_EXTRAPOLATE);
    SjIspModel cub = mk(SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE);
    double worst_l = 0, worst_c = 0;
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++) {
            double want = t->isp[i][j];
            double l = sj_isp_eval(&lin, t->M[i], t->H_m[j], NULL);
            double c = sj_isp_eval(&cub, t->M[i], t->H_m[j], NULL);
            worst_l = fmax(worst_l, fabs(l - want) / want);
            worst_c = fmax(worst_c, fabs(c - want) / want);
        }
    tap_ok(worst_l < 1e-12, "bilinear passes through all 49 nodes (max rel %.2g)", worst_l);
    tap_ok(worst_c < 1e-12, "bicubic passes through all 49 nodes (max rel %.2g)", worst_c);

    /* bilinear between nodes: the mean of the four corners at a cell centre */
    double mid = sj_isp_eval(&lin, 3.25, 3500, NULL);
    tap_close(mid, 0.25 * (11300 + 11493 + 11492 + 11760), 1e-12, "bilinear cell centre");

    /* C1: one-sided difference quotients agree across interior node lines */
    double worst_jump = 0;
    for (int i = 1; i < t->nM - 1; i++)
        for (double H = 2500; H < 40000; H += 1750) {
            double e = 1e-6, M = t->M[i];
            double dl = (sj_isp_eval(&cub, M, H, NULL) - sj_isp_eval(&cub, M - e, H, NULL)) / e;
            double dr = (sj_isp_eval(&cub, M + e, H, NULL) - sj_isp_eval(&cub, M, H, NULL)) / e;
            worst_jump = fmax(worst_jump, fabs(dl - dr));
        }
    tap_ok(worst_jump < 1.0, "bicubic dIsp/dM continuous across node lines (max jump %.3g m/s per M)",
           worst_jump);
    worst_jump = 0;
    for (int j = 1; j < t->nH - 1; j++)
        for (double M = 3.05; M < 6; M += 0.2) {
            double e = 1e-3, H = t->H_m[j];
            double dl = (sj_isp_eval(&cub, M, H, NULL) - sj_isp_eval(&cub, M, H - e, NULL)) / e;
            double dr = (sj_isp_eval(&cub, M, H + e, NULL) - sj_isp_eval(&cub, M, H, NULL)) / e;
            worst_jump = fmax(worst_jump, fabs(dl - dr));
        }
    tap_ok(worst_jump < 1e-3, "bicubic dIsp/dH continuous across node lines (max jump %.3g)", worst_jump);

    SjIspModel fit = mk(SJ_ISP_FIT, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE);
    tap_diag("power-polynomial fit (degree 3 x 3): max relative error against Table 1 = %.3f %%",
             100 * fit.fit_max_rel_err);
    tap_ok(fit.fit_max_rel_err < 0.03, "fit max relative error %.4f < 3 %%", fit.fit_max_rel_err);
    double fe = 0;
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++)
            fe = fmax(fe, fabs(sj_isp_eval(&fit, t->M[i], t->H_m[j], NULL) - t->isp[i][j]) / t->isp[i][j]);
    tap_close(fe, fit.fit_max_rel_err, 1e-12, "reported fit error equals the recomputed one");

    /* envelope policies */
    int out = -1;
    double inside = sj_isp_eval(&cub, 4.2, 20000, &out);
    tap_ok(out == 0 && inside > 11000, "inside the table: not flagged (%.1f)", inside);
    SjIspModel clamp = mk(SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_CLAMP);
    SjIspModel cut = mk(SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_CUTOFF);
    double c8 = sj_isp_eval(&clamp, 8.0, 20000, &out);
    tap_ok(out == 1, "M = 8 is flagged outside");
    tap_close(c8, sj_isp_eval(&cub, 6.0, 20000, NULL), 1e-12, "clamp holds the edge value");
    tap_ok(sj_isp_eval(&cut, 8.0, 20000, NULL) == 0.0, "cutoff gives zero outside");
    /* extrapolation: linear continuation of the edge cell (exact for bilinear) */
    double l6 = sj_isp_eval(&lin, 6.0, 2000, NULL), l55 = sj_isp_eval(&lin, 5.5, 2000, NULL);
    tap_close(sj_isp_eval(&lin, 7.0, 2000, NULL), l6 + 2 * (l6 - l55), 1e-12,
              "bilinear extrapolation continues the edge cell");
    tap_close(sj_isp_eval(&cub, 6.0 + 1e-9, 30000, NULL), sj_isp_eval(&cub, 6.0, 30000, NULL), 1e-9,
              "cubic extrapolation continuous at M = 6");
    tap_close(sj_isp_eval(&cub, 4.3, 40000 + 1e-6, NULL), sj_isp_eval(&cub, 4.3, 40000, NULL), 1e-9,
              "cubic extrapolation continuous at H = 40 km");
    tap_ok(sj_isp_eval(&cub, 40, 20000, NULL) == 0.0, "extrapolation is floored at zero (M = 40)");
    SjIspModel cst = mk(SJ_ISP_CONST, SJ_INTERP_CUBIC, SJ_ENV_CUTOFF);
    tap_ok(sj_isp_eval(&cst, 9, 90000, &out) == 9000 && out == 0, "a constant Isp has no envelope");

    /* a search that starts from any remembered cell finds the same value */
    {
        const SjIspModel *models[] = {&lin, &cub, &clamp, &cut};
        int same = 1;
        long n = 0;
        for (int k = 0; k < 4; k++)
            for (double M = 2.0; M <= 7.0; M += 0.0731)
                for (double H = -1000; H <= 45000; H += 733) {
                    int o0, o1;
                    double v0 = sj_isp_eval(models[k], M, H, &o0);
                    for (int ci = -1; ci <= 7; ci += 2) {
                        SjIspCell c = {ci, 6 - ci};
                        double v1 = sj_isp_eval_near(models[k], M, H, &o1, &c);
                        same &= v1 == v0 && o1 == o0;
                        n++;
                    }
                }
        tap_ok(same, "from any starting cell the same value (%ld evaluations)", n);
    }

    /* the inline path (inside the last call's cell) against the out-of-line
     * one, which searches the cell every time: walks that cross every cell
     * edge, stop on the nodes themselves and leave the table */
    {
        const SjIspModel *models[] = {&lin, &cub, &clamp, &cut};
        int same = 1;
        long n = 0, moves = 0;
        for (int k = 0; k < 4; k++) {
            SjIspCell near = {0, 0}, far = {0, 0};
            for (int s = 0; s < 20000; s++) {
                /* a Lissajous walk over M 2.5-6.5, H 0-42 km, every 50th on a node */
                double M = 4.5 + 2.0 * sin(0.0123 * s), H = 21000 + 21000 * sin(0.0071 * s + 1);
                if (s % 50 == 0) M = t->M[(s / 50) % t->nM], H = t->H_m[(s / 350) % t->nH];
                SjIspCell was = near;
                int o0, o1;
                double v1 = sj_isp_eval_near(models[k], M, H, &o1, &near);
                double v0 = sj_isp_eval_far(models[k], M, H, &o0, &far);
                same &= v1 == v0 && o1 == o0 && near.i == far.i && near.j == far.j;
                moves += was.i != near.i || was.j != near.j;
                n++;
            }
        }
        tap_ok(same && moves > 1000, "inside the cell of the last call, the same value, flag and cell as a full "
               "search (%ld evaluations, %ld cell changes)", n, moves);
    }

    /* the shipped CSV holds the same numbers */
    FILE *f = fopen("share/skipjet/isp_table1.csv", "r");
    tap_ok(f != NULL, "share/skipjet/isp_table1.csv opens");
    if (f) {
        char line[512];
        int row = -1, same = 1, rows = 0;
        while (fgets(line, sizeof line, f)) {
            if (line[0] == '#') continue;
            if (row < 0) {
                double H[7];
                same &= sscanf(line, "M \\ H_km,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &H[0], &H[1], &H[2],
                               &H[3], &H[4], &H[5], &H[6]) == 7;
                for (int j = 0; j < 7; j++) same &= H[j] * 1000 == t->H_m[j];
                row = 0;
                continue;
            }
            double M, v[7];
            int n = sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &M, &v[0], &v[1], &v[2], &v[3],
                           &v[4], &v[5], &v[6]);
            same &= n == 8 && row < t->nM && M == t->M[row];
            for (int j = 0; j < 7 && n == 8 && row < t->nM; j++) same &= v[j] == t->isp[row][j];
            row++, rows++;
        }
        fclose(f);
        tap_ok(same && rows == 7, "CSV equals the compiled table");
    }
    return tap_done();
}

/* The stepper types of integrate.h: one step of each method, with the
 * derivative at the step's end (for the dense output and the next step). */
#include "integrate.h"

#include <stddef.h>

static int rk2_step(SjRhs f, void *ud, int n, double t, const double *y, const double *f0, double h,
                    double *y1, double *f1, double *yerr, SjStepWork *w, long *nrhs)
{
    (void)yerr, (void)w;
    double yt[SJ_ODE_MAXDIM] = {0}, k2[SJ_ODE_MAXDIM];
    for (int i = 0; i < n; i++) yt[i] = y[i] + h * f0[i];
    int rc = f(t + h, yt, k2, ud);
    if (rc) return rc;
    for (int i = 0; i < n; i++) y1[i] = y[i] + 0.5 * h * (f0[i] + k2[i]);
    *nrhs += 2;
    return f(t + h, y1, f1, ud);
}

static int rk4_step(SjRhs f, void *ud, int n, double t, const double *y, const double *f0, double h,
                    double *y1, double *f1, double *yerr, SjStepWork *w, long *nrhs)
{
    (void)yerr, (void)w;
    double yt[SJ_ODE_MAXDIM] = {0}, k2[SJ_ODE_MAXDIM], k3[SJ_ODE_MAXDIM], k4[SJ_ODE_MAXDIM];
    int rc;
    for (int i = 0; i < n; i++) yt[i] = y[i] + 0.5 * h * f0[i];
    if ((rc = f(t + 0.5 * h, yt, k2, ud))) return rc;
    for (int i = 0; i < n; i++) yt[i] = y[i] + 0.5 * h * k2[i];
    if ((rc = f(t + 0.5 * h, yt, k3, ud))) return rc;
    for (int i = 0; i < n; i++) yt[i] = y[i] + h * k3[i];
    if ((rc = f(t + h, yt, k4, ud))) return rc;
    for (int i = 0; i < n; i++) y1[i] = y[i] + h / 6.0 * (f0[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    *nrhs += 4;
    return f(t + h, y1, f1, ud);
}

/* Dormand & Prince (1980), the RK5(4)7M pair; FSAL: the 7th stage is f1. */
static int dopri5_step(SjRhs f, void *ud, int n, double t, const double *y, const double *f0,
                       double h, double *y1, double *f1, double *yerr, SjStepWork *w, long *nrhs)
{
    static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    static const double a21 = 1.0 / 5;
    static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
    static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                        a54 = -212.0 / 729;
    static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                        a64 = 49.0 / 176, a65 = -5103.0 / 18656;
    static const double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192,
                        b5 = -2187.0 / 6784, b6 = 11.0 / 84;
    static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                        e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
    double local[5][SJ_ODE_MAXDIM], yt[SJ_ODE_MAXDIM] = {0};
    double *k2 = w ? w->k[1] : local[0], *k3 = w ? w->k[2] : local[1], *k4 = w ? w->k[3] : local[2],
           *k5 = w ? w->k[4] : local[3], *k6 = w ? w->k[5] : local[4];
    const double *k1 = f0;
    int rc;
    for (int i = 0; i < n; i++) yt[i] = y[i] + h * a21 * k1[i];
    if ((rc = f(t + c2 * h, yt, k2, ud))) return rc;
    for (int i = 0; i < n; i++) yt[i] = y[i] + h * (a31 * k1[i] + a32 * k2[i]);
    if ((rc = f(t + c3 * h, yt, k3, ud))) return rc;
    for (int i = 0; i < n; i++) yt[i] = y[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    if ((rc = f(t + c4 * h, yt, k4, ud))) return rc;
    for (int i = 0; i < n; i++)
        yt[i] = y[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    if ((rc = f(t + c5 * h, yt, k5, ud))) return rc;
    for (int i = 0; i < n; i++)
        yt[i] = y[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    if ((rc = f(t + h, yt, k6, ud))) return rc;
    for (int i = 0; i < n; i++)
        y1[i] = y[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    if ((rc = f(t + h, y1, f1, ud))) return rc;
    *nrhs += 6;
    if (yerr)
        for (int i = 0; i < n; i++)
            yerr[i] = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * f1[i]);
    if (w)
        for (int i = 0; i < n; i++) w->k[0][i] = f0[i], w->k[6][i] = f1[i];
    return 0;
}

/* Dopri5's continuous extension of order 4 (Hairer, Norsett & Wanner I,
 * II.6; dopri5.f's contd5) from the step's own stages: no extra calls. */
static int dopri5_dense(SjRhs f, void *ud, int n, double t, const double *y, double h, const double *y1,
                        const double *f1, SjStepWork *w, long *nrhs)
{
    (void)f, (void)ud, (void)t, (void)f1, (void)nrhs;
    static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                        d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                        d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    for (int i = 0; i < n; i++) {
        double (*k)[SJ_ODE_MAXDIM] = w->k;
        double dy = y1[i] - y[i], bspl = h * k[0][i] - dy;
        w->coef[0][i] = dy;
        w->coef[1][i] = bspl;
        w->coef[2][i] = dy - h * k[6][i] - bspl;
        w->coef[3][i] = h * (d1 * k[0][i] + d3 * k[2][i] + d4 * k[3][i] + d5 * k[4][i] + d6 * k[5][i] + d7 * k[6][i]);
    }
    return 0;
}

static void dopri5_dense_at(int n, const SjStepWork *w, const double *y0, double th, double *y)
{
    double th1 = 1 - th;
    for (int i = 0; i < n; i++)
        y[i] = y0[i] + th * (w->coef[0][i] + th1 * (w->coef[1][i] + th * (w->coef[2][i] + th1 * w->coef[3][i])));
}

const SjStepType sj_step_rk2 = {"rk2", 2, 0, 0, 0, rk2_step, NULL, NULL};
const SjStepType sj_step_rk4 = {"rk4", 4, 0, 0, 0, rk4_step, NULL, NULL};
/* the error estimate is the difference of the 5th- and 4th-order
 * solutions: O(h^5) */
const SjStepType sj_step_dopri5 = {"dopri5", 5, 1, 5, 1, dopri5_step, dopri5_dense, dopri5_dense_at};

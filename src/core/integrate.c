#include "integrate.h"

#include <math.h>
#include <string.h>

/* {==== steppers ====} */

static int rk2_step(SjRhs f, void *ud, int n, double t, const double *y, const double *f0, double h,
                    double *y1, double *f1, double *yerr, long *nrhs)
{
    (void)yerr;
    double yt[SJ_ODE_MAXDIM] = {0}, k2[SJ_ODE_MAXDIM];
    for (int i = 0; i < n; i++) yt[i] = y[i] + h * f0[i];
    int rc = f(t + h, yt, k2, ud);
    if (rc) return rc;
    for (int i = 0; i < n; i++) y1[i] = y[i] + 0.5 * h * (f0[i] + k2[i]);
    *nrhs += 2;
    return f(t + h, y1, f1, ud);
}

static int rk4_step(SjRhs f, void *ud, int n, double t, const double *y, const double *f0, double h,
                    double *y1, double *f1, double *yerr, long *nrhs)
{
    (void)yerr;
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
                       double h, double *y1, double *f1, double *yerr, long *nrhs)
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
    double k2[SJ_ODE_MAXDIM], k3[SJ_ODE_MAXDIM], k4[SJ_ODE_MAXDIM], k5[SJ_ODE_MAXDIM],
        k6[SJ_ODE_MAXDIM], yt[SJ_ODE_MAXDIM] = {0};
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
    return 0;
}

const SjStepType sj_step_rk2 = {"rk2", 2, 0, rk2_step};
const SjStepType sj_step_rk4 = {"rk4", 4, 0, rk4_step};
const SjStepType sj_step_dopri5 = {"dopri5", 5, 1, dopri5_step};

/* {==== driver ====} */

void sj_ode_init(SjOde *d, const SjStepType *type, int n, SjRhs f, void *ud, double h,
                 double rtol, double atol, const double *scale)
{
    memset(d, 0, sizeof *d);
    d->type = type;
    d->n = n;
    d->f = f;
    d->ud = ud;
    d->h = h;
    d->rtol = rtol;
    d->atol = atol;
    for (int i = 0; i < n; i++) d->scale[i] = scale ? scale[i] : 1.0;
    d->max_steps = 10000000;
}

void sj_ode_reset(SjOde *d)
{
    d->have_f0 = 0;
    d->have_g = 0;
}

void sj_hermite(int n, double t0, const double *y0, const double *f0, double t1, const double *y1,
                const double *f1, double t, double *y)
{
    double h = t1 - t0;
    if (h == 0) {
        memcpy(y, y1, (size_t)n * sizeof *y);
        return;
    }
    double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
    double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    for (int i = 0; i < n; i++) y[i] = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i];
}

static int sgn(double x) { return (x > 0) - (x < 0); }

static double err_norm(const SjOde *d, const double *y0, const double *y1, const double *e)
{
    double m = 0;
    for (int i = 0; i < d->n; i++) {
        double a = fabs(y0[i]) > fabs(y1[i]) ? fabs(y0[i]) : fabs(y1[i]);
        double w = fabs(e[i]) / (d->atol * d->scale[i] + d->rtol * a);
        if (w > m) m = w;
    }
    return m;
}

/* Hairer, Norsett & Wanner's starting step, in the scaled norm. */
static double first_step(SjOde *d, double t, const double *y, double t_stop)
{
    double d0 = 0, d1 = 0;
    for (int i = 0; i < d->n; i++) {
        double sc = d->atol * d->scale[i] + d->rtol * fabs(y[i]);
        d0 = fmax(d0, fabs(y[i]) / sc);
        d1 = fmax(d1, fabs(d->f0[i]) / sc);
    }
    double h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    double span = fabs(t_stop - t);
    if (h > span) h = span;
    double y1[SJ_ODE_MAXDIM], f1[SJ_ODE_MAXDIM];
    for (int i = 0; i < d->n; i++) y1[i] = y[i] + h * d->f0[i];
    if (d->f(t + h, y1, f1, d->ud)) return h;
    d->nrhs++;
    double d2 = 0;
    for (int i = 0; i < d->n; i++) {
        double sc = d->atol * d->scale[i] + d->rtol * fabs(y[i]);
        d2 = fmax(d2, fabs(f1[i] - d->f0[i]) / sc / h);
    }
    double h1 = fmax(d1, d2) <= 1e-15 ? fmax(1e-6, h * 1e-3) : pow(0.01 / fmax(d1, d2), 1.0 / 5);
    h = fmin(100 * h, h1);
    return h > 0 ? h : 1e-6;
}

/* A bracket [ta, tb] of a root (ga, gb of opposite signs) narrowed by the
 * Illinois variant of regula falsi: the end that stays twice has its value
 * halved, which keeps the convergence superlinear. */
typedef struct Bracket {
    double ta, tb, ga, gb;
    int side;
} Bracket;

static double bracket_next(const Bracket *b)
{
    double tm = b->tb - b->gb * (b->tb - b->ta) / (b->gb - b->ga);
    return tm > b->ta && tm < b->tb ? tm : 0.5 * (b->ta + b->tb);
}

static void bracket_update(Bracket *b, double tm, double gm)
{
    if (sgn(gm) == sgn(b->ga)) {
        b->ta = tm, b->ga = gm;
        if (b->side == -1) b->gb *= 0.5;
        b->side = -1;
    } else {
        b->tb = tm, b->gb = gm;
        if (b->side == 1) b->ga *= 0.5;
        b->side = 1;
    }
}

/* Root of g_k on the step's dense output. */
static double locate(SjOde *d, int k, double t0, const double *y0, const double *f0, double t1,
                     const double *y1, const double *f1, double ga, double gb)
{
    Bracket b = {t0, t1, ga, gb, 0};
    double y[SJ_ODE_MAXDIM], g[SJ_ODE_MAXEV];
    for (int it = 0; it < 60; it++) {
        double tm = bracket_next(&b);
        sj_hermite(d->n, t0, y0, f0, t1, y1, f1, tm, y);
        d->events->eval(tm, y, g, d->events->ud);
        if (g[k] == 0) return tm;
        bracket_update(&b, tm, g[k]);
        if (b.tb - b.ta <= 1e-12 * fmax(1.0, fabs(b.tb))) break;
    }
    return b.tb;
}

int sj_ode_evolve(SjOde *d, double *t, double *y, double t_stop, int *event)
{
    const int n = d->n;
    const int adaptive = d->type->adaptive;
    SjEvents *ev = d->events;
    double y1[SJ_ODE_MAXDIM], f1[SJ_ODE_MAXDIM], yerr[SJ_ODE_MAXDIM], g1[SJ_ODE_MAXEV];
    int rejected = 0;

    while (*t < t_stop) {
        if (d->cancel && *d->cancel) return SJ_EINTR;
        if (d->nsteps >= d->max_steps) return SJ_EMAXSTEPS;
        if (!d->have_f0) {
            if (d->f(*t, y, d->f0, d->ud)) return SJ_EUSER;
            d->nrhs++;
            d->have_f0 = 1;
        }
        if (ev && !d->have_g) {
            ev->eval(*t, y, d->gprev, ev->ud);
            for (int k = 0; k < ev->n; k++) d->sign[k] = sgn(d->gprev[k]);
            d->have_g = 1;
        }
        if (adaptive && !(d->h > 0)) d->h = first_step(d, *t, y, t_stop);
        double h = d->h;
        if (d->h_max > 0 && h > d->h_max) h = d->h_max;
        int last = 0;
        if (*t + h * 1.000001 >= t_stop) {
            h = t_stop - *t;
            last = 1;
        }
        int rc = d->type->step(d->f, d->ud, n, *t, y, d->f0, h, y1, f1, adaptive ? yerr : NULL, &d->nrhs);
        if (rc) return SJ_EUSER;
        int finite = 1;
        for (int i = 0; i < n; i++) finite &= isfinite(y1[i]) && isfinite(f1[i]);
        if (adaptive) {
            double e = finite ? err_norm(d, y, y1, yerr) : INFINITY;
            if (!(e <= 1.0)) {
                double fac = isfinite(e) ? fmax(0.2, 0.9 * pow(e, -0.2)) : 0.1;
                d->h = h * fac;
                d->nrej++;
                rejected = 1;
                if (d->h < 1e-12 * fmax(1.0, fabs(*t))) return SJ_ESTEP;
                continue;
            }
            double fac = e > 1e-10 ? 0.9 * pow(e, -0.2) : 5.0;
            if (fac > 5.0) fac = 5.0;
            if (rejected && fac > 1.0) fac = 1.0;
            rejected = 0;
            if (!last || fac < 1.0) d->h = h * fac;
        } else if (!finite) {
            return SJ_ENONFINITE;
        }
        double t1 = last ? t_stop : *t + h;

        /* events in this step: earliest terminal root, non-terminal roots before it */
        int kt = -1;
        double tt = INFINITY;
        int nrep = 0, krep[SJ_ODE_MAXEV];
        double trep[SJ_ODE_MAXEV];
        if (ev) {
            ev->eval(t1, y1, g1, ev->ud);
            for (int k = 0; k < ev->n; k++) {
                int s1 = sgn(g1[k]);
                if (!ev->active[k] || s1 == 0) continue;
                if (d->sign[k] == 0) continue;
                if (s1 == d->sign[k]) continue;
                if (ev->direction[k] && s1 != ev->direction[k]) continue;
                double tr = locate(d, k, *t, y, d->f0, t1, y1, f1, d->gprev[k], g1[k]);
                if (ev->terminal[k]) {
                    if (tr < tt) tt = tr, kt = k;
                } else {
                    krep[nrep] = k;
                    trep[nrep++] = tr;
                }
            }
        }
        if (kt >= 0) {
            /* step exactly to the terminal root, refining with real steps */
            Bracket br = {*t, t1, d->gprev[kt], g1[kt], 0};
            double tr = tt, ys[SJ_ODE_MAXDIM], fs[SJ_ODE_MAXDIM], gs[SJ_ODE_MAXEV];
            for (int it = 0; it < 60; it++) {
                if (tr <= *t) tr = *t + 1e-12 * fmax(1.0, fabs(*t));
                if (d->type->step(d->f, d->ud, n, *t, y, d->f0, tr - *t, ys, fs, NULL, &d->nrhs))
                    return SJ_EUSER;
                ev->eval(tr, ys, gs, ev->ud);
                if (fabs(gs[kt]) <= ev->gtol[kt] || br.tb - br.ta <= 1e-13 * fmax(1.0, fabs(br.tb))) break;
                bracket_update(&br, tr, gs[kt]);
                tr = bracket_next(&br);
            }
            for (int j = 0; j < nrep; j++)
                if (trep[j] < tr && ev->report) {
                    double yr[SJ_ODE_MAXDIM];
                    sj_hermite(n, *t, y, d->f0, t1, y1, f1, trep[j], yr);
                    ev->report(krep[j], trep[j], yr, ev->ud);
                }
            if (d->hook) d->hook(d->hook_ud, *t, y, d->f0, tr, ys, fs);
            *t = tr;
            memcpy(y, ys, (size_t)n * sizeof *y);
            memcpy(d->f0, fs, (size_t)n * sizeof *fs);
            for (int k = 0; k < ev->n; k++) {
                d->gprev[k] = gs[k];
                d->sign[k] = sgn(gs[k]) ? sgn(gs[k]) : d->sign[k];
            }
            d->sign[kt] = sgn(g1[kt]); /* the crossing is done */
            d->nsteps++;
            *event = kt;
            return SJ_ODE_EVENT;
        }
        /* sort the reports by time (few, insertion sort) */
        for (int a = 1; a < nrep; a++)
            for (int b = a; b > 0 && trep[b] < trep[b - 1]; b--) {
                double tx = trep[b]; trep[b] = trep[b - 1]; trep[b - 1] = tx;
                int kx = krep[b]; krep[b] = krep[b - 1]; krep[b - 1] = kx;
            }
        for (int j = 0; j < nrep; j++)
            if (ev->report) {
                double yr[SJ_ODE_MAXDIM];
                sj_hermite(n, *t, y, d->f0, t1, y1, f1, trep[j], yr);
                ev->report(krep[j], trep[j], yr, ev->ud);
            }
        if (d->hook) d->hook(d->hook_ud, *t, y, d->f0, t1, y1, f1);
        *t = t1;
        memcpy(y, y1, (size_t)n * sizeof *y);
        memcpy(d->f0, f1, (size_t)n * sizeof *f1);
        if (ev)
            for (int k = 0; k < ev->n; k++) {
                d->gprev[k] = g1[k];
                if (g1[k] != 0) d->sign[k] = sgn(g1[k]);
            }
        d->nsteps++;
    }
    return SJ_ODE_REACHED;
}

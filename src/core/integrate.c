/* The integration driver of integrate.h: step control, event location and
 * the evolve loop that composes them with a stepper type. */
#include "integrate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct SjOde {
    const SjStepType *type;
    int n;
    SjRhs f;
    void *ud;
    double h; /* fixed step, or the adaptive method's next step */
    double pi_beta, ln_e_prev; /* PI step control: its weight and the log of the last accepted error */
    double h_max, rtol, atol, scale[SJ_ODE_MAXDIM];
    long max_steps;
    SjEvents *events;
    SjStepHook hook;
    void *hook_ud;
    atomic_int *cancel;
    SjOdeStats stats;
    /* the current point: its derivative and the events' values and signs */
    double f0[SJ_ODE_MAXDIM];
    int have_f0;
    double g0[SJ_ODE_MAXEV];
    int sign[SJ_ODE_MAXEV];
    int have_g;
    /* the active events and the active cut events, as index lists (the
     * loops of a step visit only these) */
    int act[SJ_ODE_MAXEV], nact;
    int cuts[SJ_ODE_MAXEV], ncut;
    SjStepWork w;    /* the stages of the last step made by error control */
    int dense_ready; /* w->coef holds its dense output */
};

SjOde *sj_ode_new(const SjOdeSpec *spec, SjRhs f, void *ud)
{
    SjOde *d = calloc(1, sizeof *d);
    if (!d) return NULL;
    d->type = spec->type;
    d->n = spec->n;
    d->f = f;
    d->ud = ud;
    d->h = spec->h;
    d->h_max = spec->h_max;
    d->rtol = spec->rtol;
    d->atol = spec->atol;
    for (int i = 0; i < d->n; i++) d->scale[i] = spec->scale ? spec->scale[i] : 1.0;
    d->max_steps = spec->max_steps > 0 ? spec->max_steps : 10000000;
    d->pi_beta = spec->pi_beta;
    d->ln_e_prev = log(1e-4);
    d->events = spec->events;
    d->hook = spec->hook;
    d->hook_ud = spec->hook_ud;
    d->cancel = spec->cancel;
    return d;
}

void sj_ode_free(SjOde *d) { free(d); }

void sj_ode_reset(SjOde *d)
{
    d->have_f0 = 0;
    d->have_g = 0;
}

void sj_ode_set_rhs(SjOde *d, SjRhs f, void *ud)
{
    d->f = f;
    d->ud = ud;
    sj_ode_reset(d);
}

SjOdeStats sj_ode_stats(const SjOde *d)
{
    SjOdeStats st = d->stats;
    st.rhs = st.rhs_steps + st.rhs_rejected + st.rhs_restart + st.rhs_first + st.rhs_roots + st.rhs_cut +
             st.rhs_dense;
    return st;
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

/* The active events' values at (t, y) into g. */
static void ev_values(const SjOde *d, double t, const double *y, double *g)
{
    const SjEvents *ev = d->events;
    if (ev->eval_some) ev->eval_some(t, y, g, d->act, d->nact, ev->ud);
    else ev->eval(t, y, g, ev->ud);
}

/* Event k's value at (t, y): a root finder needs no other. */
static double ev_value(const SjOde *d, int k, double t, const double *y)
{
    const SjEvents *ev = d->events;
    double g[SJ_ODE_MAXEV];
    if (ev->eval_some) ev->eval_some(t, y, g, &k, 1, ev->ud);
    else ev->eval(t, y, g, ev->ud);
    return g[k];
}

/* The index lists of the active events and cut events (a constant-step
 * method keeps its grid: it steps through kinks); a change of the set
 * makes the events' values at the current point due again. */
static void list_events(SjOde *d)
{
    const SjEvents *ev = d->events;
    int act[SJ_ODE_MAXEV], na = 0, nc = 0;
    for (int k = 0; ev && k < ev->n; k++) {
        if (!ev->active[k]) continue;
        act[na++] = k;
        if (ev->cut[k] && d->type->adaptive) d->cuts[nc++] = k;
    }
    if (na != d->nact || memcmp(act, d->act, (size_t)na * sizeof *act)) d->have_g = 0;
    memcpy(d->act, act, (size_t)na * sizeof *act);
    d->nact = na;
    d->ncut = nc;
}

/* {==== step control ====} */

/* The step's error in the tolerances: max_i |e_i| / (atol scale_i +
 * rtol max(|y0_i|, |y1_i|)); for two estimates (DOP853) Hairer's
 * combination e5^2 / sqrt(e5^2 + 0.01 e3^2) of their norms. */
static double err_norm(const SjOde *d, const double *y0, const double *y1, const double *e)
{
    if (d->type->nerr == 2) {
        double e5 = 0, e3 = 0;
        for (int i = 0; i < d->n; i++) {
            double a = fmax(fabs(y0[i]), fabs(y1[i]));
            double sc = d->atol * d->scale[i] + d->rtol * a;
            e5 = fmax(e5, fabs(e[i]) / sc);
            e3 = fmax(e3, fabs(e[d->n + i]) / sc);
        }
        double den = e5 * e5 + 0.01 * e3 * e3;
        return den > 0 ? e5 * e5 / sqrt(den) : 0;
    }
    double m = 0;
    for (int i = 0; i < d->n; i++) {
        double a = fabs(y0[i]) > fabs(y1[i]) ? fabs(y0[i]) : fabs(y1[i]);
        double w = fabs(e[i]) / (d->atol * d->scale[i] + d->rtol * a);
        if (w > m) m = w;
    }
    return m;
}

/* The factor of the next step after a step whose scaled error is e (<= 1:
 * accepted), q the power of h the stepper's error estimate scales with;
 * the powers as one log and one exp (the step's cost is its RHS calls).
 * A rejected step: (1/e)^(1/q) with a safety factor (Hairer, Norsett &
 * Wanner I, II.4), at most 5x smaller, 10x when not finite. An accepted
 * one: the PI controller (Gustafsson; Hairer & Wanner's form)
 * (1/e)^(1/q - 0.75 beta) e_prev^beta, which steers away from the
 * accept-reject cycles where the error climbs along the flight (beta = 0:
 * the plain controller); growth limited to 5x, and to none right after a
 * rejection. */
static double control_factor(SjOde *d, double e, int after_reject)
{
    const double safety = 0.9, fac_min = 0.2, fac_max = 5.0, ln_e_min = -9.210340371976182; /* log 1e-4 */
    double q = d->type->err_order, beta = d->pi_beta;
    if (!(e <= 1.0)) return isfinite(e) ? fmax(fac_min, safety * exp(-log(e) / q)) : 0.1;
    double fac = fac_max, ln_e = ln_e_min;
    if (e > 1e-10) {
        ln_e = log(e);
        fac = safety * exp(beta * d->ln_e_prev - (1.0 / q - 0.75 * beta) * ln_e);
    }
    d->ln_e_prev = fmax(ln_e, ln_e_min); /* the error the next step's control remembers */
    if (fac > fac_max) fac = fac_max;
    if (after_reject && fac > 1.0) fac = 1.0;
    return fac;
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
    d->stats.rhs_first++;
    if (d->f(t + h, y1, f1, d->ud)) return h;
    double d2 = 0;
    for (int i = 0; i < d->n; i++) {
        double sc = d->atol * d->scale[i] + d->rtol * fabs(y[i]);
        d2 = fmax(d2, fabs(f1[i] - d->f0[i]) / sc / h);
    }
    double dm = fmax(d1, d2);
    double h1 = dm <= 1e-15 ? fmax(1e-6, h * 1e-3) : pow(0.01 / dm, 1.0 / d->type->order);
    h = fmin(100 * h, h1);
    return h > 0 ? h : 1e-6;
}

/* {==== root finding ====} */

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

/* One end of a step: time, state, derivative and event values. */
typedef struct Point {
    double t;
    double y[SJ_ODE_MAXDIM], f[SJ_ODE_MAXDIM], g[SJ_ODE_MAXEV];
} Point;

/* What set a step's length. */
typedef enum { BY_CONTROL, BY_HMAX, BY_LANDING, BY_ROOT, BY_CUT } StepCause;

/* A step from the current point (t0, y0, f0) to its end p1. */
typedef struct Step {
    double t0;
    const double *y0, *f0;
    Point p1;
    StepCause cause;
    int cut, cut_dir; /* BY_CUT: the kink's event and the side it goes to */
    int have_g1;      /* p1.g holds the active events' values at p1 */
} Step;

/* The roots of one step: the earliest terminal one (kt = -1: none) and
 * the non-terminal ones, with their crossing directions. */
typedef struct Roots {
    int kt;
    double tt;
    int n, k[SJ_ODE_MAXEV], dir[SJ_ODE_MAXEV];
    double t[SJ_ODE_MAXEV];
} Roots;

/* The step's dense output at t: the method's own when it has one (made
 * on first use; the stages of the step are in d->w), else the cubic
 * Hermite of its ends. */
static void interp(SjOde *d, const Step *s, double t, double *y)
{
    const SjStepType *T = d->type;
    const Point *p = &s->p1;
    double h = p->t - s->t0;
    if (T->dense && d->dense_ready >= 0 && h > 0) {
        if (!d->dense_ready)
            d->dense_ready = T->dense(d->f, d->ud, d->n, s->t0, s->y0, h, p->y, p->f, &d->w, &d->stats.rhs_dense)
                                 ? -1 : 1;
        if (d->dense_ready > 0) {
            T->dense_at(d->n, &d->w, s->y0, (t - s->t0) / h, y);
            return;
        }
    }
    sj_hermite(d->n, s->t0, s->y0, s->f0, p->t, p->y, p->f, t, y);
}

/* Root of g_k on the step's dense output (hermite: on the cubic Hermite
 * of its ends, which costs no stages), to within tol in t: the bracket
 * that narrow, or an iterate whose secant step (from the iterate before)
 * is that short; on either side of the root. */
static double locate(SjOde *d, int k, const Step *s, int hermite, double tol)
{
    const Point *p = &s->p1;
    Bracket b = {s->t0, p->t, d->g0[k], p->g[k], 0};
    double y[SJ_ODE_MAXDIM], tp = p->t, gp = p->g[k];
    for (int it = 0; it < 60; it++) {
        double tm = bracket_next(&b);
        if (hermite) sj_hermite(d->n, s->t0, s->y0, s->f0, p->t, p->y, p->f, tm, y);
        else interp(d, s, tm, y);
        double gm = ev_value(d, k, tm, y);
        if (gm == 0 || (gm != gp && fabs(gm * (tm - tp) / (gm - gp)) <= tol)) return tm;
        tp = tm, gp = gm;
        bracket_update(&b, tm, gm);
        if (b.tb - b.ta <= tol) break;
    }
    return b.tb;
}

/* The events crossed in the step: a sign change in the wanted direction
 * (an event at exactly 0 at the step's end has not crossed yet; one that
 * started at exactly 0 has the sign prepare() gave it). */
static void find_roots(SjOde *d, const Step *s, Roots *r)
{
    const SjEvents *ev = d->events;
    r->kt = -1;
    r->tt = INFINITY;
    r->n = 0;
    if (!ev) return;
    for (int j = 0; j < d->nact; j++) {
        int k = d->act[j];
        int s1 = sgn(s->p1.g[k]);
        if (s1 == 0) continue;
        if (d->sign[k] == 0) continue;
        if (s1 == d->sign[k]) continue;
        if (ev->direction[k] && s1 != ev->direction[k]) continue;
        double tr = locate(d, k, s, 0, 1e-12 * fmax(1.0, fabs(s->p1.t)));
        if (ev->terminal[k]) {
            if (tr < r->tt) r->tt = tr, r->kt = k;
        } else {
            r->k[r->n] = k;
            r->dir[r->n] = s1;
            r->t[r->n++] = tr;
        }
    }
}

/* dg_k/dt at t on the step's dense output. */
static double dense_slope(SjOde *d, const Step *s, int k, double t)
{
    double e = 1e-6 * (s->p1.t - s->t0), y[SJ_ODE_MAXDIM];
    interp(d, s, t - e, y);
    double ga = ev_value(d, k, t - e, y);
    interp(d, s, t + e, y);
    return (ev_value(d, k, t + e, y) - ga) / (2 * e);
}

/* The terminal root kt stepped to with real steps from the step's start
 * until |g| <= gtol: the end of the step that is committed. The first
 * guess is the root on the dense output; each real step's residual then
 * moves the guess by Newton's method with the dense output's slope (the
 * dense output's error is nearly constant near the root), inside the
 * bracket the Illinois method keeps. */
static int refine_root(SjOde *d, const Step *s, const Roots *r, Point *q)
{
    long *nrhs = &d->stats.rhs_roots;
    const SjEvents *ev = d->events;
    const int kt = r->kt;
    const double t0 = s->t0;
    Bracket br = {t0, s->p1.t, d->g0[kt], s->p1.g[kt], 0};
    double tr = r->tt;
    for (int it = 0; it < 60; it++) {
        if (tr <= t0) tr = t0 + 1e-12 * fmax(1.0, fabs(t0));
        if (d->type->step(d->f, d->ud, d->n, t0, s->y0, s->f0, tr - t0, q->y, q->f, NULL, NULL, nrhs))
            return SJ_EUSER;
        q->t = tr;
        ev_values(d, tr, q->y, q->g);
        if (fabs(q->g[kt]) <= ev->gtol[kt] || br.tb - br.ta <= 1e-13 * fmax(1.0, fabs(br.tb))) break;
        bracket_update(&br, tr, q->g[kt]);
        double tn = tr - q->g[kt] / dense_slope(d, s, kt, tr);
        tr = isfinite(tn) && tn > br.ta && tn < br.tb ? tn : bracket_next(&br);
    }
    return 0;
}

/* The earliest kink (root of a cut event) inside the candidate step s,
 * on its dense output: 1 with *tc its time and s->cut, s->cut_dir set. A
 * kink at the step's very start is not cut (the step goes on from it). */
static int find_cut(SjOde *d, Step *s, double *tc)
{
    ev_values(d, s->p1.t, s->p1.y, s->p1.g);
    s->have_g1 = 1;
    int found = 0;
    double h = s->p1.t - s->t0;
    *tc = s->p1.t;
    for (int j = 0; j < d->ncut; j++) {
        int k = d->cuts[j];
        int s1 = sgn(s->p1.g[k]);
        if (s1 == 0 || d->sign[k] == 0 || s1 == d->sign[k]) continue;
        /* where a step ends matters little: the candidate's Hermite will do */
        double tr = locate(d, k, s, 1, 1e-10 * h);
        if (tr - s->t0 > 1e-9 * h && tr < *tc) {
            *tc = tr;
            s->cut = k;
            s->cut_dir = s1;
            found = 1;
        }
    }
    return found;
}

/* {==== the evolve loop ====} */

/* Reports the non-terminal roots before t_cut in time order (the dense
 * output of the whole step s), calls the step hook, and moves the current
 * point to q. Returns the hook's code. */
static int commit(SjOde *d, double *t, double *y, const Step *s, Roots *r, const Point *q, double t_cut)
{
    const int n = d->n;
    SjEvents *ev = d->events;
    for (int a = 1; a < r->n; a++) /* few: insertion sort */
        for (int b = a; b > 0 && r->t[b] < r->t[b - 1]; b--) {
            double tx = r->t[b]; r->t[b] = r->t[b - 1]; r->t[b - 1] = tx;
            int kx = r->k[b]; r->k[b] = r->k[b - 1]; r->k[b - 1] = kx;
            int dx = r->dir[b]; r->dir[b] = r->dir[b - 1]; r->dir[b - 1] = dx;
        }
    int cut_passed = s->cause == BY_CUT && q == &s->p1; /* a terminal root before it stops short */
    int cut_reported = 0;
    for (int j = 0; j < r->n; j++)
        if (r->t[j] < t_cut && ev->report) {
            double yr[SJ_ODE_MAXDIM];
            interp(d, s, r->t[j], yr);
            ev->report(r->k[j], r->t[j], yr, r->dir[j], ev->ud);
            cut_reported |= cut_passed && r->k[j] == s->cut;
        }
    /* a step cut at a kink ends at its root, on either side of it */
    if (cut_passed && !cut_reported && ev->report) ev->report(s->cut, q->t, q->y, s->cut_dir, ev->ud);
    int rc = d->hook ? d->hook(d->hook_ud, *t, y, d->f0, q->t, q->y, q->f) : 0;
    *t = q->t;
    memcpy(y, q->y, (size_t)n * sizeof *y);
    memcpy(d->f0, q->f, (size_t)n * sizeof *d->f0);
    for (int j = 0; j < d->nact; j++) {
        int k = d->act[j];
        d->g0[k] = q->g[k];
        if (q->g[k] != 0) d->sign[k] = sgn(q->g[k]);
    }
    if (cut_passed) d->sign[s->cut] = s->cut_dir; /* the kink is passed */
    d->stats.steps++;
    long *by[] = {&d->stats.steps_control, &d->stats.steps_hmax, &d->stats.steps_landing, &d->stats.steps_root,
                  &d->stats.steps_cut};
    (*by[q == &s->p1 ? s->cause : BY_ROOT])++;
    return rc;
}

/* The derivative and event values at the current point, when the model
 * changed since they were known, and the first step of an adaptive method. */
static int prepare(SjOde *d, double t, const double *y, double t_stop)
{
    if (d->cancel && *d->cancel) return SJ_EINTR;
    if (d->stats.steps >= d->max_steps) return SJ_EMAXSTEPS;
    if (!d->have_f0) {
        d->stats.rhs_restart++;
        if (d->f(t, y, d->f0, d->ud)) return SJ_EUSER;
        d->have_f0 = 1;
    }
    SjEvents *ev = d->events;
    if (ev && !d->have_g) {
        ev_values(d, t, y, d->g0);
        for (int j = 0; j < d->nact; j++) {
            /* an event at exactly 0 with a direction is on the side it
             * leaves by that direction: a fuel-out event at m = m_out
             * fires as the mass drops, not never */
            int k = d->act[j];
            d->sign[k] = d->g0[k] != 0 ? sgn(d->g0[k]) : -ev->direction[k];
        }
        d->have_g = 1;
    }
    if (d->type->adaptive && !(d->h > 0)) d->h = first_step(d, t, y, t_stop);
    return 0;
}

enum { STEP_ACCEPTED = 0, STEP_REJECTED = 1 };

/* One step from (t, y) towards t_stop, landing on t_stop exactly when it
 * is within reach; sets the next step size. Returns STEP_ACCEPTED with
 * s->p1 filled (without the event values), STEP_REJECTED or an SJ_E*
 * code. */
static int attempt(SjOde *d, double t, const double *y, double t_stop, int *after_reject, Step *s)
{
    const int n = d->n;
    const int adaptive = d->type->adaptive;
    double h = d->h;
    s->cause = BY_CONTROL;
    s->have_g1 = 0;
    if (d->h_max > 0 && h > d->h_max) h = d->h_max, s->cause = BY_HMAX;
    int last = 0;
    if (t + h * 1.000001 >= t_stop) {
        h = t_stop - t;
        last = 1;
        s->cause = BY_LANDING;
    }
    double yerr[2 * SJ_ODE_MAXDIM];
    Point *p = &s->p1;
    s->t0 = t;
    s->y0 = y;
    s->f0 = d->f0;
    long nrhs = 0;
    int finite = 1;
    for (int pass = 0; pass < 2; pass++) {
        d->dense_ready = 0;
        if (d->type->step(d->f, d->ud, n, t, y, d->f0, h, p->y, p->f, adaptive ? yerr : NULL, &d->w, &nrhs))
            return SJ_EUSER;
        finite = 1;
        for (int i = 0; i < n; i++) finite &= isfinite(p->y[i]) && isfinite(p->f[i]);
        p->t = last ? t_stop : t + h;
        if (pass > 0 || !finite || !d->ncut) break;
        double tc;
        if (!find_cut(d, s, &tc)) break;
        /* end the step at the kink instead (the candidate's stages are spent) */
        d->stats.rhs_cut += nrhs;
        nrhs = 0;
        h = tc - t;
        last = 0;
        s->cause = BY_CUT;
        s->have_g1 = 0;
    }
    if (adaptive) {
        double e = finite ? err_norm(d, y, p->y, yerr) : INFINITY;
        double fac = control_factor(d, e, *after_reject);
        if (!(e <= 1.0)) {
            d->h = h * fac;
            d->stats.rejected++;
            d->stats.rhs_rejected += nrhs;
            *after_reject = 1;
            if (d->h < 1e-12 * fmax(1.0, fabs(t))) return SJ_ESTEP;
            return STEP_REJECTED;
        }
        *after_reject = 0;
        /* a step shortened to land on t_stop or a kink leaves the step size */
        if (!(last || s->cause == BY_CUT) || fac < 1.0) d->h = h * fac;
    } else if (!finite) {
        d->stats.rhs_rejected += nrhs;
        return SJ_ENONFINITE;
    }
    d->stats.rhs_steps += nrhs;
    return STEP_ACCEPTED;
}

int sj_ode_evolve(SjOde *d, double *t, double *y, double t_stop, int *event, int *dir)
{
    SjEvents *ev = d->events;
    int after_reject = 0;
    list_events(d);
    while (*t < t_stop) {
        int rc = prepare(d, *t, y, t_stop);
        if (rc) return rc;
        Step s;
        rc = attempt(d, *t, y, t_stop, &after_reject, &s);
        if (rc == STEP_REJECTED) continue;
        if (rc) return rc;
        if (ev && !s.have_g1) ev_values(d, s.p1.t, s.p1.y, s.p1.g);
        Roots r;
        find_roots(d, &s, &r);
        if (r.kt < 0) {
            rc = commit(d, t, y, &s, &r, &s.p1, INFINITY);
            if (rc) return rc;
            continue;
        }
        Point q;
        if (refine_root(d, &s, &r, &q)) return SJ_EUSER;
        int crossed = sgn(s.p1.g[r.kt]);
        rc = commit(d, t, y, &s, &r, &q, q.t);
        d->sign[r.kt] = crossed; /* the crossing is done, whatever side |g| <= gtol left it on */
        if (rc) return rc;
        *event = r.kt;
        if (dir) *dir = crossed;
        return SJ_ODE_EVENT;
    }
    return SJ_ODE_REACHED;
}

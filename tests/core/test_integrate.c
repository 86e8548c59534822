/* Integrators: measured convergence order on problems with known
 * solutions, adaptive error control, exact landing on t_stop, and event
 * location against analytic crossing times. */
#include <string.h>

#include "integrate.h"
#include "tap.h"

/* y'' = -y: y = (sin t, cos t) */
static int osc(double t, const double *y, double *dy, void *ud)
{
    (void)t, (void)ud;
    dy[0] = y[1];
    dy[1] = -y[0];
    return 0;
}

/* y' = -2 t y^2 on [0, 4], y(0) = 1: y = 1 / (1 + t^2) (non-linear) */
static int rational(double t, const double *y, double *dy, void *ud)
{
    (void)ud;
    dy[0] = -2 * t * y[0] * y[0];
    return 0;
}

static double fixed_error(const SjStepType *T, SjRhs f, int n, const double *y0, double tend,
                          int steps, const double *exact)
{
    double y[4], f0[4], y1[4], f1[4], e[4];
    long nrhs = 0;
    memcpy(y, y0, sizeof(double) * (size_t)n);
    double h = tend / steps, t = 0;
    f(t, y, f0, NULL);
    for (int i = 0; i < steps; i++) {
        T->step(f, NULL, n, t, y, f0, h, y1, f1, T->adaptive ? e : NULL, NULL, &nrhs);
        t = (i + 1) * h;
        memcpy(y, y1, sizeof(double) * (size_t)n);
        memcpy(f0, f1, sizeof(double) * (size_t)n);
    }
    double err = 0;
    for (int i = 0; i < n; i++) err = fmax(err, fabs(y[i] - exact[i]));
    return err;
}

static double order(const SjStepType *T, SjRhs f, int n, const double *y0, double tend,
                    const double *exact, int steps)
{
    double e1 = fixed_error(T, f, n, y0, tend, steps, exact);
    double e2 = fixed_error(T, f, n, y0, tend, 2 * steps, exact);
    return log2(e1 / e2);
}

/* events: y = (sin t, cos t) crosses y0 = 0 rising at 2 pi k, falling at pi (2k+1) */
typedef struct { int n; double t[16]; int k[16], dir[16]; } Log;
static void ev_sin(double t, const double *y, double *g, void *ud)
{
    (void)t, (void)ud;
    g[0] = y[0];
    g[1] = y[1] - 0.5; /* cos t = 0.5: t = pi/3 (falling) */
}
static void ev_report(int k, double t, const double *y, int dir, void *ud)
{
    (void)y, (void)dir;
    Log *L = ud;
    if (L->n < 16) L->t[L->n] = t, L->k[L->n] = k, L->dir[L->n++] = dir;
}

/* The error of a method's dense output in the middle of one step of size
 * h from t = 0 on the oscillator. */
static double dense_mid_error(const SjStepType *T, double h)
{
    SjStepWork w;
    double y[2] = {0, 1}, f0[2] = {1, 0}, y1[2], f1[2], e[4], ym[2];
    long nrhs = 0;
    T->step(osc, NULL, 2, 0, y, f0, h, y1, f1, e, &w, &nrhs);
    T->dense(osc, NULL, 2, 0, y, h, y1, f1, &w, &nrhs);
    T->dense_at(2, &w, y, 0.5, ym);
    return fmax(fabs(ym[0] - sin(h / 2)), fabs(ym[1] - cos(h / 2)));
}

/* y' = 1: y = t */
static int unit(double t, const double *y, double *dy, void *ud)
{
    (void)t, (void)y, (void)ud;
    dy[0] = 1;
    return 0;
}

/* y = 0.7, 0.3 (non-terminal, listed late first), 0.9 (terminal) */
static void ev_three(double t, const double *y, double *g, void *ud)
{
    (void)t, (void)ud;
    g[0] = y[0] - 0.7;
    g[1] = y[0] - 0.3;
    g[2] = y[0] - 0.9;
}

/* Roots found in one step are reported in time order, also in the step
 * that ends at a terminal root. */
static void reports_in_time_order(void)
{
    Log L = {0};
    SjEvents ev = {.n = 3, .eval = ev_three, .report = ev_report, .ud = &L};
    ev.active[0] = ev.active[1] = ev.active[2] = 1;
    ev.terminal[2] = 1;
    ev.gtol[2] = 1e-12;
    SjOde *d = sj_ode_new(&(SjOdeSpec){.type = &sj_step_rk4, .n = 1, .h = 1.0, .events = &ev}, unit, NULL);
    double y[1] = {0}, t = 0;
    int k = -1;
    int rc = sj_ode_evolve(d, &t, y, 2.0, &k, NULL);
    tap_ok(rc == SJ_ODE_EVENT && k == 2 && fabs(t - 0.9) < 1e-12, "one step: terminal root at 0.9 (%.3g)", t);
    tap_ok(L.n == 2 && L.k[0] == 1 && L.k[1] == 0 && L.t[0] < L.t[1],
           "its two earlier roots reported in time order (%d: k %d, %d)", L.n, L.k[0], L.k[1]);
    tap_ok(sj_ode_stats(d).steps == 1, "in one committed step");
    sj_ode_free(d);
}

/* y' = -1 from y = 0 */
static int down(double t, const double *y, double *dy, void *ud)
{
    (void)t, (void)y, (void)ud;
    dy[0] = -1;
    return 0;
}

static void ev_y(double t, const double *y, double *g, void *ud)
{
    (void)t, (void)ud;
    g[0] = y[0];
}

/* A falling event that starts at exactly 0 fires as soon as g goes
 * negative (a fuel-out event with no fuel), for every method. */
static void event_starting_at_zero(void)
{
    const SjStepType *T[3] = {&sj_step_rk2, &sj_step_rk4, &sj_step_dopri5};
    for (int m = 0; m < 3; m++) {
        SjEvents ev = {.n = 1, .eval = ev_y};
        ev.active[0] = ev.terminal[0] = 1;
        ev.direction[0] = -1;
        ev.gtol[0] = 1e-10;
        SjOde *d = sj_ode_new(&(SjOdeSpec){.type = T[m], .n = 1, .h = m == 2 ? 0 : 0.5, .rtol = 1e-8,
                                           .atol = 1e-8, .events = &ev},
                              down, NULL);
        double y[1] = {0}, t = 0;
        int k = -1;
        int rc = sj_ode_evolve(d, &t, y, 10.0, &k, NULL);
        tap_ok(rc == SJ_ODE_EVENT && k == 0 && t < 1e-9 && fabs(y[0]) <= 1e-10,
               "%s: a falling event starting at 0 fires at once (t = %.2g, rc %d)", T[m]->name, t, rc);
        sj_ode_free(d);
    }
}

/* the oscillator, counting its calls */
static int osc_counted(double t, const double *y, double *dy, void *ud)
{
    ++*(long *)ud;
    return osc(t, y, dy, NULL);
}

/* The statistics add up: every right-hand side call has one cause, every
 * step one reason for its length. */
static void stats_add_up(void)
{
    long calls = 0;
    Log L = {0};
    SjEvents ev = {.n = 2, .eval = ev_sin, .report = ev_report, .ud = &L};
    ev.active[0] = ev.active[1] = 1;
    ev.direction[1] = -1;
    ev.terminal[1] = 1;
    ev.gtol[1] = 1e-12;
    SjOde *d = sj_ode_new(&(SjOdeSpec){.type = &sj_step_dopri5, .n = 2, .h_max = 0.02, .rtol = 1e-9,
                                       .atol = 1e-9, .events = &ev},
                          osc_counted, &calls);
    double y[2] = {0, 1}, t = 0;
    int k;
    sj_ode_evolve(d, &t, y, 10, &k, NULL); /* to the root at pi/3 */
    sj_ode_reset(d);
    ev.active[1] = 0;
    sj_ode_evolve(d, &t, y, 5, &k, NULL);
    sj_ode_evolve(d, &t, y, 10, &k, NULL);
    SjOdeStats st = sj_ode_stats(d);
    long causes = st.rhs_steps + st.rhs_rejected + st.rhs_restart + st.rhs_first + st.rhs_roots;
    long lengths = st.steps_control + st.steps_hmax + st.steps_landing + st.steps_root;
    tap_ok(st.rhs == calls && causes == calls, "right-hand side calls by cause add up to the calls made (%ld)",
           calls);
    tap_ok(lengths == st.steps && st.steps_root == 1 && st.steps_landing == 2 && st.rhs_restart == 2 &&
               st.rhs_first == 1 && st.steps_hmax > 0,
           "steps by cause add up (%ld: %ld control, %ld h_max, %ld landing, %ld root)", st.steps,
           st.steps_control, st.steps_hmax, st.steps_landing, st.steps_root);
    sj_ode_free(d);
}

int main(void)
{
    const double y0[2] = {0, 1}, tend = 10;
    const double ex[2] = {sin(tend), cos(tend)};
    const double r0[1] = {1}, rex[1] = {1.0 / 17.0};
    struct { const SjStepType *T; double lo, hi; int steps; } cases[] = {
        {&sj_step_rk2, 1.9, 2.1, 200},
        {&sj_step_rk4, 3.8, 4.2, 100},
        {&sj_step_dopri5, 4.5, 6.5, 50},
        {&sj_step_dop853, 7.5, 9.5, 10},
    };
    for (int i = 0; i < 4; i++) {
        double p = order(cases[i].T, osc, 2, y0, tend, ex, cases[i].steps);
        tap_ok(p >= cases[i].lo && p <= cases[i].hi, "%s order on the oscillator: %.3f in [%.1f, %.1f]",
               cases[i].T->name, p, cases[i].lo, cases[i].hi);
        double q = order(cases[i].T, rational, 1, r0, 4, rex, cases[i].steps * 2);
        tap_ok(q >= cases[i].lo && q <= cases[i].hi, "%s order on y' = -2ty^2: %.3f in [%.1f, %.1f]",
               cases[i].T->name, q, cases[i].lo, cases[i].hi);
    }

    /* the dense outputs' local orders: 4 + 1 for dopri5's, 7 + 1 for DOP853's */
    {
        double p5 = log2(dense_mid_error(&sj_step_dopri5, 0.4) / dense_mid_error(&sj_step_dopri5, 0.2));
        double p8 = log2(dense_mid_error(&sj_step_dop853, 1.6) / dense_mid_error(&sj_step_dop853, 0.8));
        tap_ok(p5 > 4.6 && p5 < 5.6, "dopri5's dense output: local order %.2f (5 expected)", p5);
        tap_ok(p8 > 7.5 && p8 < 8.6, "dop853's dense output: local order %.2f (8 expected)", p8);
    }

    /* adaptive: the global error follows the tolerance and t_stop is exact */
    for (int m = 0; m < 2; m++) {
        const SjStepType *T = m ? &sj_step_dop853 : &sj_step_dopri5;
        double prev = INFINITY;
        for (int k = 0; k < 3; k++) {
            double rtol = pow(10, -6 - 2 * k);
            SjOde *d = sj_ode_new(&(SjOdeSpec){.type = T, .n = 2, .rtol = rtol, .atol = rtol}, osc, NULL);
            double y[2] = {0, 1}, t = 0;
            int ev;
            int rc = sj_ode_evolve(d, &t, y, tend, &ev, NULL);
            double err = fmax(fabs(y[0] - ex[0]), fabs(y[1] - ex[1]));
            tap_ok(rc == SJ_ODE_REACHED && t == tend, "%s rtol %.0e lands exactly on t_stop", T->name, rtol);
            tap_ok(err < 100 * rtol && err < prev, "%s rtol %.0e: error %.2e (%ld steps)", T->name, rtol, err,
                   sj_ode_stats(d).steps);
            prev = err;
            sj_ode_free(d);
        }
    }
    /* fixed step shortened to land on t_stop */
    {
        SjOde *d = sj_ode_new(&(SjOdeSpec){.type = &sj_step_rk4, .n = 2, .h = 0.3}, osc, NULL);
        double y[2] = {0, 1}, t = 0;
        int ev;
        sj_ode_evolve(d, &t, y, 1.0, &ev, NULL);
        long steps = sj_ode_stats(d).steps;
        tap_ok(t == 1.0 && steps == 4, "rk4 h = 0.3 to t = 1: 4 steps, t exact (%ld)", steps);
        sj_ode_free(d);
    }
    /* events: located roots against the analytic times */
    for (int m = 0; m < 4; m++) {
        const SjStepType *Ts[4] = {&sj_step_rk2, &sj_step_rk4, &sj_step_dopri5, &sj_step_dop853};
        const SjStepType *T = Ts[m];
        Log L = {0};
        SjEvents ev = {.n = 2, .eval = ev_sin, .report = ev_report, .ud = &L};
        ev.active[0] = ev.active[1] = 1;
        ev.direction[0] = 0;
        ev.direction[1] = -1;
        ev.terminal[1] = 1;
        ev.gtol[1] = 1e-12;
        SjOde *d = sj_ode_new(&(SjOdeSpec){.type = T, .n = 2, .h = m >= 2 ? 0 : 0.01, .rtol = 1e-10,
                                           .atol = 1e-10, .events = &ev},
                              osc, NULL);
        double y[2] = {0, 1}, t = 0;
        int k = -1;
        int rc = sj_ode_evolve(d, &t, y, tend, &k, NULL);
        tap_ok(rc == SJ_ODE_EVENT && k == 1, "%s: terminal event fires", T->name);
        /* rk2 at h = 0.01: its own global error (~1e-5) dominates the root's */
        double tol = m == 0 ? 1e-4 : 1e-9;
        tap_ok(fabs(t - M_PI / 3) < tol, "%s: terminal root at pi/3 (err %.2e)", T->name, fabs(t - M_PI / 3));
        tap_ok(fabs(y[1] - 0.5) <= 1e-12 + (m < 2 ? 1e-9 : 0), "%s: state at the root satisfies g = 0 (%.2e)",
               T->name, fabs(y[1] - 0.5));
        ev.active[1] = 0;
        rc = sj_ode_evolve(d, &t, y, tend, &k, NULL);
        int ok = rc == SJ_ODE_REACHED && L.n == 3;
        double worst = 0;
        for (int i = 0; i < L.n && i < 3; i++) worst = fmax(worst, fabs(L.t[i] - M_PI * (i + 1)));
        tap_ok(ok && worst < (m == 0 ? 1e-3 : 1e-8), "%s: zero crossings of sin at pi, 2pi, 3pi (%d found, err %.2e)",
               T->name, L.n, worst);
        tap_ok(L.n == 3 && L.dir[0] == -1 && L.dir[1] == 1 && L.dir[2] == -1,
               "%s: their directions falling, rising, falling", T->name);
        sj_ode_free(d);
    }
    reports_in_time_order();
    event_starting_at_zero();
    stats_add_up();
    return tap_done();
}

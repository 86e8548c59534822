/* The summary's extremes are the flight's, not its rows': the same summary
 * bit for bit at output.dt 0, 1 and 0.1 s, and each extreme (H, V, theta
 * and theta in the basic segment, q, the heat rate, the nose's flux, the
 * envelope's M and H) the one a brute-force dense sampling of the same
 * steps' cubic Hermite finds (and the apogees, H_max), to 1e-9. The steps are the flight's kept
 * knots (row_store.h); the sampling evaluates the flight condition
 * through the dynamics at every sample, by its own loop. */
#include <math.h>
#include <string.h>

#include "flight.h"
#include "heating.h"
#include "integrate.h"
#include "row_store.h"
#include "tap.h"

enum { X_HMAX, X_VMAX, X_TMAX, X_TMIN, X_TBMAX, X_TBMIN, X_Q, X_HEAT, X_NOSE, X_MMAX, X_MMIN, X_EHMAX, X_EHMIN, NX };
static const char *const names[NX] = {"H_max", "V_max", "theta_max", "theta_min", "theta_max_basic",
                                      "theta_min_basic", "q_max", "heat_rate_max", "q_nose_max",
                                      "envelope.M_max", "envelope.M_min", "envelope.H_max", "envelope.H_min"};

static void summary_values(const SjSummary *s, double *v)
{
    const double x[NX] = {s->H_max, s->V_max, s->theta_max, s->theta_min, s->theta_max_basic, s->theta_min_basic,
                          s->q_max, s->heat_rate_max, s->q_nose_max, s->envelope_M_max, s->envelope_M_min,
                          s->envelope_H_max, s->envelope_H_min};
    memcpy(v, x, sizeof x);
}

/* what the brute force needs of the flight */
typedef struct Ctx {
    const SjSummary *s;
    SjDynamics dyn;
    SjIspModel isp;
    int table; /* the Isp has an envelope */
    double nose;
    double best[NX]; /* maxima; the minima as negatives */
} Ctx;

/* takes in the state y at t flown under m */
static void take(Ctx *c, double t, const double *y, const SjRowModel *m)
{
    const SjSummary *s = c->s;
    int after = t >= s->t_basic, basic = after && t <= s->t_descent;
    int env = m->engine == SJ_ENG_RAMJET && c->table;
    c->dyn.cruise_H = m->cruise_H, c->dyn.cruise_V = m->cruise_V;
    SjForces f;
    sj_dyn_condition_at(&c->dyn, m->cruise, y, &f);
    double V = m->cruise ? m->cruise_V : y[SJ_Y_V];
    double x[NX] = {y[SJ_Y_H], y[SJ_Y_V], y[SJ_Y_TH], -y[SJ_Y_TH], y[SJ_Y_TH], -y[SJ_Y_TH], f.q, f.heat_rate,
                    c->nose > 0 ? sj_nose_flux(c->nose, f.rho, V) : 0, f.M, -f.M, y[SJ_Y_H], -y[SJ_Y_H]};
    for (int j = 0; j < NX; j++) {
        int on = j >= X_MMAX ? env : j == X_TBMAX || j == X_TBMIN ? basic : after;
        if (on && x[j] > c->best[j]) c->best[j] = x[j];
    }
}

/* n + 1 samples of the step a -> b (knots: t, y, y') */
static void sample(Ctx *c, int ny, const double *a, const double *b, const SjRowModel *m, long n)
{
    for (long i = 0; i <= n; i++) {
        double t = a[0] + (b[0] - a[0]) * (double)i / (double)n, y[SJ_ODE_MAXDIM];
        sj_hermite(ny, a[0], a + 1, a + 1 + ny, b[0], b + 1, b + 1 + ny, t, y);
        take(c, i == n ? b[0] : t, y, m);
    }
}

/* every step sampled n times, and ROW knots taken in; then each
 * quantity's best steps again, 2e4 times */
static void brute_force(Ctx *c, const SjRowStore *st)
{
    for (int j = 0; j < NX; j++) c->best[j] = -INFINITY;
    const double *from = NULL;
    for (size_t i = 0; i < st->nk; i++) {
        const double *k = st->knot + i * (size_t)st->stride;
        const SjRowModel *m = &st->model[st->meta[i] >> 2];
        unsigned kind = st->meta[i] & 3u;
        if (kind == SJ_KNOT_ROW) take(c, k[0], k + 1, m);
        if (kind == SJ_KNOT_STEP && from) sample(c, st->ny, from, k, m, 64);
        if (kind != SJ_KNOT_ROW) from = k;
    }
    double coarse[NX];
    memcpy(coarse, c->best, sizeof coarse);
    from = NULL;
    for (size_t i = 0; i < st->nk; i++) {
        const double *k = st->knot + i * (size_t)st->stride;
        const SjRowModel *m = &st->model[st->meta[i] >> 2];
        unsigned kind = st->meta[i] & 3u;
        if (kind == SJ_KNOT_STEP && from) {
            Ctx one = *c;
            for (int j = 0; j < NX; j++) one.best[j] = -INFINITY;
            sample(&one, st->ny, from, k, m, 64);
            int near = 0;
            for (int j = 0; j < NX; j++) near |= one.best[j] >= coarse[j] - 1e-5 * fabs(coarse[j]);
            if (near) sample(c, st->ny, from, k, m, 20000);
        }
        if (kind != SJ_KNOT_ROW) from = k;
    }
}

static void check(const char *name, SjScenario *sc)
{
    static SjTrajectory tr;
    double v[3][NX];
    long steps[3];
    const double dts[3] = {0, 1, 0.1};
    int rc = 0;
    for (int i = 0; i < 3; i++) {
        sc->output.dt = dts[i];
        SjErr e = {0};
        if (sj_simulate(sc, NULL, &tr, &e)) rc = 1, tap_diag("%s: %s", name, e.msg);
        summary_values(&tr.sum, v[i]);
        steps[i] = tr.sum.steps;
    }
    tap_ok(!rc && memcmp(v[0], v[1], sizeof v[0]) == 0 && memcmp(v[0], v[2], sizeof v[0]) == 0 && steps[0] == steps[1] &&
               steps[0] == steps[2],
           "%s: the same extremes at output.dt 0, 1 and 0.1 s (%ld steps)", name, steps[0]);
    sc->output.dt = 1;
    sj_simulate(sc, NULL, &tr, NULL);
    Ctx c = {.s = &tr.sum};
    SjErr err = {0};
    sj_flight_dynamics(sc, &c.isp, NULL, &c.dyn, &err); /* no aerodynamic tables here */
    c.table = c.isp.source != SJ_ISP_CONST;
    c.nose = sc->vehicle.nose_radius > 0 ? sj_nose_factor(sc->vehicle.nose_radius) : 0;
    brute_force(&c, tr.store);
    /* the apogees, found on the stepper's own dense output, are highest */
    for (size_t i = 0; i < tr.nev; i++)
        if (tr.ev[i].kind == SJ_EV_APOGEE && tr.ev[i].t >= tr.sum.t_basic && tr.ev[i].H > c.best[X_HMAX])
            c.best[X_HMAX] = tr.ev[i].H;
    double worst = 0;
    int bad = -1;
    for (int j = 0; j < NX; j++) {
        double want = j == X_TMIN || j == X_TBMIN || j == X_MMIN || j == X_EHMIN ? -c.best[j] : c.best[j];
        double got = v[1][j];
        if (isinf(want)) want = NAN; /* never tracked: the flight's start value or NaN */
        if (isnan(want)) continue;
        double rel = fabs(got - want) / fmax(fabs(want), 1e-300);
        if (!(rel <= worst)) worst = rel, bad = j;
    }
    tap_ok(worst <= 1e-9, "%s: the extremes are the dense sampling's to %.2g (worst: %s)", name, worst,
           bad >= 0 ? names[bad] : "-");
    if (worst > 1e-9)
        for (int j = 0; j < NX; j++) {
            double want = j == X_TMIN || j == X_TBMIN || j == X_MMIN || j == X_EHMIN ? -c.best[j] : c.best[j];
            tap_diag("%s: got %.17g sampled %.17g", names[j], v[1][j], want);
        }
}

int main(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    check("fig7", &sc);
    sj_scenario_fig7(&sc);
    sc.engine.interp = SJ_INTERP_LINEAR;
    check("fig7, linear Isp", &sc);
    sj_scenario_fig7(&sc);
    sc.engine.envelope = SJ_ENV_CLAMP;
    check("fig7, clamp", &sc);
    sj_scenario_fig7(&sc);
    sc.vehicle.nose_radius = 0.1;
    check("fig7, nose heating", &sc);
    sj_scenario_fig7(&sc);
    sc.integrator.method = SJ_METHOD_RK4;
    sc.integrator.dt = 0.5;
    check("fig7, rk4", &sc);
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_GLIDE;
    check("glide", &sc);
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_CRUISE;
    check("cruise", &sc);
    sj_scenario_fig7(&sc);
    sc.vehicle.mass = 1000;
    sc.boost.kind = SJ_BOOST_SOLID;
    sc.boost.fuel = 100;
    check("solid boost", &sc);
    sj_scenario_fig7(&sc);
    sc.vehicle.mass = 1000;
    sc.boost.kind = SJ_BOOST_HYBRID;
    sc.boost.fuel = 100;
    sc.boost.ramjet_fuel = 50;
    check("hybrid boost", &sc);
    return tap_done();
}

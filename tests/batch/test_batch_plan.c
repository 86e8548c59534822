/* Plans: grid order, points equal to direct flights, dispersions about
 * the nominal, bad input named, invalid samples recorded as failures, the
 * same records on any thread count, and a Monte Carlo of a glide whose
 * range is near-linear in K recovering the mean and sd that the flights'
 * own derivatives predict. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "flight.h"
#include "earth.h"
#include "plan.h"
#include "stats.h"
#include "tap.h"

static void fig7(SjScenario *sc)
{
    sj_scenario_default(sc);
    snprintf(sc->name, sizeof sc->name, "fig7");
    sc->mode = SJ_MODE_SKIP;
    sc->boost.kind = SJ_BOOST_NONE;
    sc->schedule.n = 15;
    for (int i = 0; i < 15; i++) sc->schedule.burn[i].on_s = 280.0 * i, sc->schedule.burn[i].off_s = 280.0 * i + 85;
    sc->output.dt = 0;
}

static void glide(SjScenario *sc)
{
    fig7(sc);
    sc->mode = SJ_MODE_GLIDE;
    sc->schedule.n = 0;
    sc->vehicle.fuel = 0;
    sc->start.V = 1500;
}

static double range_of(const SjScenario *sc)
{
    SjTrajectory tr;
    sj_traj_init(&tr);
    int rc = sj_simulate(sc, NULL, &tr, NULL);
    double r = rc ? NAN : tr.sum.range;
    sj_traj_free(&tr);
    return r;
}

typedef struct Run {
    const SjPlan *p;
    SjPlanWork w[4];
    unsigned char *recs;
    size_t rec_size;
} Run;

static int eval(void *ud, int thread, long i, void *rec, SjErr *err)
{
    Run *r = ud;
    (void)err;
    return sj_plan_eval(r->p, &r->w[thread], thread, i, rec, NULL);
}

static int sink(void *ud, long first, long count, const void *recs, SjErr *err)
{
    Run *r = ud;
    (void)err;
    memcpy(r->recs + (size_t)first * r->rec_size, recs, (size_t)count * r->rec_size);
    return 0;
}

/* runs the whole plan; returns the records (n * rec_size bytes) */
static unsigned char *run_plan(const SjPlan *p, int threads)
{
    Run r = {.p = p, .rec_size = sj_plan_record_size(p)};
    r.recs = calloc((size_t)p->n, r.rec_size);
    for (int t = 0; t < 4; t++) sj_plan_work_init(&r.w[t]);
    SjBatch b = {.n = p->n, .rec_size = r.rec_size, .threads = threads, .eval = eval, .sink = sink, .ud = &r};
    SjErr e = {0};
    if (sj_batch_run(&b, NULL, &e)) tap_diag("batch: %s", e.msg);
    for (int t = 0; t < 4; t++) sj_plan_work_free(&r.w[t]);
    return r.recs;
}

static const double *y_of(const SjPlan *p, const unsigned char *recs, long i)
{
    return sj_point_x(recs + (size_t)i * sj_plan_record_size(p)) + p->ninput;
}

static const SjPointHead *head_of(const SjPlan *p, const unsigned char *recs, long i)
{
    return (const SjPointHead *)(recs + (size_t)i * sj_plan_record_size(p));
}

static void test_grid(void)
{
    SjScenario base;
    fig7(&base);
    SjPlan p;
    sj_plan_init(&p, &base);
    static const double K[] = {2.5, 3.0, 3.5}, V[] = {1000, 1500};
    SjErr e = {0};
    int rc = sj_plan_add_axis(&p, "vehicle.K", K, 3, &e) || sj_plan_add_axis(&p, "start.V", V, 2, &e) ||
             sj_plan_add_output(&p, "range", &e) || sj_plan_add_output(&p, "theta_max", &e) ||
             sj_plan_finish(&p, &e);
    tap_ok(!rc && p.n == 6, "grid of 3 x 2 points (%s)", e.msg);
    double x[2];
    sj_plan_inputs(&p, 3, x);
    tap_ok(x[0] == 3.0 && x[1] == 1500, "point 3 is (K 3.0, V 1500): the last axis varies fastest");
    unsigned char *recs = run_plan(&p, 2);
    int same = 1;
    for (long i = 0; i < 6; i++) {
        SjScenario sc = base;
        sj_plan_inputs(&p, i, x);
        sc.vehicle.K = x[0], sc.start.V = x[1];
        SjTrajectory tr;
        sj_traj_init(&tr);
        sj_simulate(&sc, NULL, &tr, NULL);
        const double *y = y_of(&p, recs, i);
        same &= y[0] == tr.sum.range && y[1] == tr.sum.theta_max / SJ_DEG && !head_of(&p, recs, i)->failed;
        sj_traj_free(&tr);
    }
    tap_ok(same, "each grid point equals its own flight bit for bit (range, theta_max in degrees)");
    free(recs);
}

static void test_bad_input(void)
{
    SjScenario base;
    fig7(&base);
    SjPlan p;
    sj_plan_init(&p, &base);
    SjErr e = {0};
    double v[] = {1};
    tap_ok(sj_plan_add_axis(&p, "vehicle.KK", v, 1, &e) == SJ_ENOTFOUND && strstr(e.msg, "vehicle.KK"),
           "unknown path: %s", e.msg);
    tap_ok(sj_plan_add_axis(&p, "mode", v, 1, &e) == SJ_EINVAL && strstr(e.msg, "not a numeric"), "non-numeric field: %s",
           e.msg);
    SjDist d = {SJ_DIST_NORMAL, -0.1, 0, 0, 0};
    tap_ok(sj_plan_add_dispersion(&p, "vehicle.K", &d, "dispersions", &e) == SJ_EINVAL && strstr(e.msg, "vehicle.K") &&
               strstr(e.msg, "-0.1"),
           "sd < 0: %s", e.msg);
    SjDist u = {SJ_DIST_UNIFORM, 0, 0.32, 0.28, 0};
    tap_ok(sj_plan_add_dispersion(&p, "vehicle.cx", &u, "dispersions", &e) == SJ_EINVAL && strstr(e.msg, "vehicle.cx"),
           "lo > hi: %s", e.msg);
    tap_ok(sj_plan_add_output(&p, "rnage", &e) == SJ_ENOTFOUND && strstr(e.msg, "rnage"), "unknown output: %s", e.msg);
    sj_plan_add_output(&p, "range", &e);
    tap_ok(sj_plan_add_event(&p, "range << 5", &e) == SJ_EINVAL, "bad event: %s", e.msg);
    tap_ok(sj_plan_add_event(&p, "Q < 5", &e) == SJ_EINVAL && strstr(e.msg, "\"Q\""), "event on a missing output: %s",
           e.msg);
    tap_ok(sj_plan_add_event(&p, "range < 5500e3", &e) == SJ_OK && p.event[0].bound == 5.5e6, "event range < 5500e3");
    tap_ok(sj_plan_finish(&p, &e) == SJ_EINVAL && strstr(e.msg, "grid"), "a grid without axes: %s", e.msg);
}

/* inputs by the scenario schema: every number a scenario has; the burn
 * jitters each move their own end of every burn; engine.isp as a number
 * is a constant Isp, refused over a tabulated one */
static void test_schema_inputs(void)
{
    SjScenario base, sc;
    fig7(&base);
    SjErr e = {0};
    int all = 1;
    for (int f = 0; f < sj_nfields; f++) {
        if (sj_fields[f].type != SJ_FT_NUMBER) continue;
        SjPlan p;
        sj_plan_init(&p, &base);
        double v[] = {sj_fields[f].def};
        all &= sj_plan_add_axis(&p, sj_fields[f].path, v, 1, &e) == SJ_OK;
    }
    tap_ok(all, "every number of the scenario schema is a plan input");
    const char *paths[] = {"schedule.on", "schedule.off"};
    for (int k = 0; k < 2; k++) {
        SjPlan p;
        sj_plan_init(&p, &base);
        double v[] = {5}, x[] = {5};
        sj_plan_add_axis(&p, paths[k], v, 1, &e);
        sj_plan_add_output(&p, "range", &e);
        sj_plan_finish(&p, &e);
        int rc = sj_plan_scenario(&p, 0, x, &sc, &e);
        tap_ok(rc == SJ_OK &&
                   sc.schedule.burn[1].on_s == (k == 0 ? 285 : 280) && sc.schedule.burn[1].off_s == (k == 0 ? 365 : 370),
               "%s = 5 s moves every burn's %s time (burn 2: %g .. %g s)", paths[k], k == 0 ? "on" : "off",
               sc.schedule.burn[1].on_s, sc.schedule.burn[1].off_s);
    }
    SjPlan p;
    sj_plan_init(&p, &base);
    double isp[] = {9000};
    tap_ok(sj_plan_add_axis(&p, "engine.isp", isp, 1, &e) == SJ_EINVAL && strstr(e.msg, "engine.isp_scale"),
           "engine.isp over the base's Isp table: %s", e.msg);
    base.engine.isp = SJ_ISP_CONST;
    base.engine.isp_const = 10000;
    sj_plan_init(&p, &base);
    sj_plan_add_axis(&p, "engine.isp", isp, 1, &e);
    sj_plan_add_output(&p, "range", &e);
    int rc = sj_plan_finish(&p, &e);
    if (!rc) rc = sj_plan_scenario(&p, 0, isp, &sc, &e);
    tap_ok(rc == SJ_OK && p.input[0].nominal == 10000 && sc.engine.isp == SJ_ISP_CONST &&
               sc.engine.isp_const == 9000,
           "engine.isp over a constant Isp: nominal %g, the point's %g m/s", p.input[0].nominal, sc.engine.isp_const);
    sj_plan_init(&p, &base);
    tap_ok(sj_plan_add_output(&p, "end_reason", &e) == SJ_EINVAL && strstr(e.msg, "end_reason"),
           "a named summary field is not an output: %s", e.msg);
}

static void test_failures(void)
{
    /* mass dispersed down to below the fuel: those samples fail with the
     * scenario's message, the others fly */
    SjScenario base;
    fig7(&base);
    SjPlan p;
    sj_plan_init(&p, &base);
    p.kind = SJ_PLAN_DESIGN;
    p.n = 40;
    p.seed = 3;
    SjDist d = {SJ_DIST_UNIFORM, 0, 300, 700, 0};
    SjErr e = {0};
    sj_plan_add_dispersion(&p, "vehicle.mass", &d, "dispersions", &e);
    sj_plan_add_output(&p, "range", &e);
    tap_ok(sj_plan_finish(&p, &e) == SJ_OK, "Monte Carlo of the mass in [300, 700] kg");
    unsigned char *recs = run_plan(&p, 2);
    int nfail = 0, right = 1;
    for (long i = 0; i < p.n; i++) {
        const SjPointHead *h = head_of(&p, recs, i);
        double m = sj_point_x(h)[0];
        int should = m <= base.vehicle.fuel;
        nfail += h->failed;
        right &= should == h->failed && (!h->failed || (strstr(h->msg, "fuel") && isnan(y_of(&p, recs, i)[0])));
    }
    tap_ok(right && nfail > 0 && nfail < p.n, "%d of 40 samples with fuel >= mass recorded as failures with the message",
           nfail);
    free(recs);
}

static void test_threads_and_nominal(void)
{
    SjScenario base;
    fig7(&base);
    SjPlan p;
    sj_plan_init(&p, &base);
    p.kind = SJ_PLAN_DESIGN;
    p.n = 30;
    p.seed = 11;
    SjDist dk = {SJ_DIST_NORMAL, 0.05, 0, 0, 0}, dc = {SJ_DIST_UNIFORM, 0, 0.28, 0.32, 0}, dv = {SJ_DIST_NORMAL, 10, 0, 0, 0};
    SjDist di = {SJ_DIST_NORMAL, 0.03, 0, 0, 1}, dj = {SJ_DIST_NORMAL, 2, 0, 0, 0};
    SjErr e = {0};
    sj_plan_add_dispersion(&p, "vehicle.K", &dk, "d", &e);
    sj_plan_add_dispersion(&p, "vehicle.cx", &dc, "d", &e);
    sj_plan_add_dispersion(&p, "start.V", &dv, "d", &e);
    sj_plan_add_dispersion(&p, "engine.isp_scale", &di, "d", &e);
    sj_plan_add_dispersion(&p, "schedule.on", &dj, "d", &e);
    sj_plan_add_output(&p, "range", &e);
    sj_plan_add_output(&p, "Q", &e);
    sj_plan_add_output(&p, "H_min", &e);
    tap_ok(sj_plan_finish(&p, &e) == SJ_OK, "the issue's Monte Carlo plan with an Isp scale and burn jitter (%s)", e.msg);
    unsigned char *r1 = run_plan(&p, 1), *r2 = run_plan(&p, 3);
    tap_ok(!memcmp(r1, r2, (size_t)p.n * sj_plan_record_size(&p)), "1 and 3 threads give byte-identical records");
    /* point 7 rebuilt by hand: scenario with the inputs, Isp table scaled, burns shifted */
    const double *x = sj_point_x(r1 + 7 * sj_plan_record_size(&p));
    SjScenario sc;
    sj_plan_scenario(&p, 7, x, &sc, &e);
    tap_ok(sc.vehicle.K == x[0] && sc.vehicle.cx == x[1] && sc.start.V == x[2] &&
               fabs(sc.engine.table.isp[2][3] / sj_isp_table1()->isp[2][3] - x[3]) < 1e-15 &&
               sc.schedule.burn[0].on_s == fmax(x[4], 0) && sc.schedule.burn[1].on_s != 280 + x[4],
           "a sample sets K, cx, V0, scales the Isp table and jitters each burn on its own");
    tap_ok(y_of(&p, r1, 7)[0] == range_of(&sc), "its range is that scenario's flight");
    free(r1), free(r2);
    /* sd 0 everywhere: every sample is the nominal flight */
    SjPlan q;
    sj_plan_init(&q, &base);
    q.kind = SJ_PLAN_DESIGN;
    q.n = 5;
    SjDist zero = {SJ_DIST_NORMAL, 0, 0, 0, 0};
    sj_plan_add_dispersion(&q, "vehicle.K", &zero, "d", &e);
    sj_plan_add_output(&q, "range", &e);
    sj_plan_finish(&q, &e);
    unsigned char *rq = run_plan(&q, 2);
    double r0 = range_of(&base);
    tap_ok(y_of(&q, rq, 0)[0] == r0 && y_of(&q, rq, 4)[0] == r0, "sd 0: every sample flies the nominal (%.1f km)", r0 / 1e3);
    free(rq);
}

static void test_known_distribution(void)
{
    /* range(K) of a glide, near-linear over K = 3.5 +- 3 %: with K ~
     * N(3.5, 0.035^2), mean = r(K0) + r''(K0) sd^2 / 2 and sd = |r'(K0)| sd,
     * to second order; r' and r'' by central differences of flights */
    SjScenario base;
    glide(&base);
    const double K0 = 3.5, sK = 0.035, h = 0.02;
    SjScenario a = base, b = base;
    a.vehicle.K = K0 - h, b.vehicle.K = K0 + h;
    double rm = range_of(&a), r0 = range_of(&base), rp = range_of(&b);
    double d1 = (rp - rm) / (2 * h), d2 = (rp - 2 * r0 + rm) / (h * h);
    SjPlan p;
    sj_plan_init(&p, &base);
    p.kind = SJ_PLAN_DESIGN;
    p.n = 2000;
    p.seed = 2024;
    SjDist d = {SJ_DIST_NORMAL, sK, 0, 0, 0};
    SjErr e = {0};
    sj_plan_add_dispersion(&p, "vehicle.K", &d, "d", &e);
    sj_plan_add_output(&p, "range", &e);
    sj_plan_finish(&p, &e);
    unsigned char *recs = run_plan(&p, 2);
    SjStat st;
    sj_stat_init(&st, 1 << 20);
    for (long i = 0; i < p.n; i++) sj_stat_add(&st, y_of(&p, recs, i)[0]);
    double mean = st.m.mean, sd = sj_moments_sd(&st.m), se = sj_moments_se(&st.m);
    double want_mean = r0 + d2 * sK * sK / 2, want_sd = fabs(d1) * sK;
    double se_sd = sd / sqrt(2.0 * (double)(p.n - 1));
    tap_ok(fabs(mean - want_mean) < 3 * se, "glide range mean %.1f m, predicted %.1f m (se %.1f m)", mean, want_mean, se);
    tap_ok(fabs(sd - want_sd) < 3 * se_sd, "glide range sd %.1f m, predicted |dr/dK| sd_K = %.1f m (se %.1f m)", sd,
           want_sd, se_sd);
    sj_stat_free(&st);
    free(recs);
}

static void test_designs_in_plans(void)
{
    SjScenario base;
    glide(&base);
    SjPlan p;
    sj_plan_init(&p, &base);
    p.kind = SJ_PLAN_DESIGN;
    p.design = SJ_DESIGN_LHS;
    p.n = 20;
    SjDist d = {SJ_DIST_UNIFORM, 0, 2.5, 3.5, 0};
    SjErr e = {0};
    sj_plan_add_dispersion(&p, "vehicle.K", &d, "ranges", &e);
    sj_plan_add_output(&p, "range", &e);
    sj_plan_finish(&p, &e);
    char seen[20] = {0};
    int ok = 1;
    for (long i = 0; i < 20; i++) {
        double x;
        sj_plan_inputs(&p, i, &x);
        int s = (int)floor((x - 2.5) / 0.05);
        if (s < 0 || s >= 20 || seen[s]++) ok = 0;
    }
    tap_ok(ok, "an LHS plan over K in [2.5, 3.5] puts one sample in each 0.05 stratum");
    long f, t, prev = 0;
    ok = 1;
    for (int k = 1; k <= 3; k++) {
        sj_shard_range(10, k, 3, &f, &t);
        ok &= f == prev;
        prev = t;
    }
    tap_ok(ok && prev == 10, "3 shards of 10 points tile [0, 10)");
}

int main(void)
{
    test_grid();
    test_bad_input();
    test_schema_inputs();
    test_failures();
    test_threads_and_nominal();
    test_known_distribution();
    test_designs_in_plans();
    return tap_done();
}

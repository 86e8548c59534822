/* The schedule optimiser on flights (src/core/optim/schedule_opt.h), on the
 * default scenario (the paper's Fig. 7 case) with small budgets: the
 * derived box, the start from the scenario's schedule, the re-flown best,
 * the same result with 1 and 2 threads, the fuel objective, constraints,
 * failed flights, a caller's objective, cancel and bad options. */
#include <math.h>
#include <stdatomic.h>
#include <string.h>

#include "schedule_opt.h"
#include "tap.h"

static SjSchedResult run(const SjScenario *sc, SjSchedOptions *o, int *rc, SjErr *err)
{
    SjSchedResult r;
    *rc = sj_sched_optimize(sc, o, &r, err);
    if (*rc) tap_diag("sj_sched_optimize: %s", err->msg);
    return r;
}

static void test_quantities(void)
{
    tap_ok(sj_summary_find("H_min") >= 0 && !strcmp(sj_summary_name(sj_summary_find("q_max")), "q_max") &&
               sj_summary_find("envelope_time") == sj_summary_find("envelope.time") &&
               sj_summary_find("nope") == -1 && sj_summary_find("envelope.nope") == -1,
           "quantity names parse (H_min, q_max, envelope_time or envelope.time; unknown -> -1)");
    int names_ok = 1, bounded = 0;
    for (int q = 0; q < sj_summary_nfields; q++) {
        if (sj_summary_find(sj_summary_name(q)) != q) names_ok = 0;
        bounded += sj_summary_is_quantity(q);
    }
    tap_ok(names_ok && bounded >= 20, "every quantity's name parses back to it (%d can be bounded)", bounded);
    SjSummary s = {0};
    s.H_min = 1234;
    s.theta_max = 0.2;
    s.envelope_time = 3;
    s.envelope_exits = 2;
    tap_ok(sj_summary_value(&s, sj_summary_find("H_min")) == 1234 &&
               sj_summary_value(&s, sj_summary_find("theta_max")) == 0.2 &&
               sj_summary_value(&s, sj_summary_find("envelope_time")) == 3 &&
               sj_summary_value(&s, sj_summary_find("envelope_exits")) == 2 &&
               sj_summary_is_angle(sj_summary_find("theta_min")) && !sj_summary_is_angle(sj_summary_find("H_min")) &&
               !sj_summary_is_quantity(sj_summary_find("end_reason")),
           "values come from the summary (SI, angles in rad); end_reason is not a quantity");
}

static void test_box(const SjScenario *sc)
{
    SjSchedOptions o;
    sj_sched_options_init(&o);
    SjParam p;
    SjErr err = {0};
    int rc = sj_sched_param(sc, &o, &p, &err);
    tap_ok(rc == SJ_OK && p.burns == 15 && p.dim == 29 && p.kind == SJ_PARAM_PAPER,
           "fig7: 15 burns from the scenario's schedule, paper parameterisation, 29 parameters");
    /* the scenario's own flight: fuel out at t ~ 3363 s after 1023 s on */
    tap_ok(p.horizon_s > 4500 && p.horizon_s < 5500 && p.burn_max_s > 150 && p.burn_max_s < 250,
           "derived horizon %.0f s (1.5 x fuel-out time) and t_d %.1f s (3 x mean burn)",
           p.horizon_s, p.burn_max_s);
    double x[SJ_PARAM_MAX_DIM];
    tap_ok(sj_param_from_schedule(&p, &sc->schedule, x, &err) == 0,
           "the scenario's schedule lies inside the default box (no clamping)");
}

static void test_run(const SjScenario *sc)
{
    SjSchedOptions o;
    sj_sched_options_init(&o);
    o.opt.seed = 7;
    o.opt.max_evals = 240;
    o.opt.threads = 2;
    SjErr err = {0};
    int rc;
    SjSchedResult r = run(sc, &o, &rc, &err);
    const SjSummary *s = &r.trajectory.sum;
    tap_ok(rc == SJ_OK && r.opt.evals == 240 && r.flight_ok, "a 240-evaluation run completes");
    tap_ok(isfinite(r.initial_range_m) && s->range >= r.initial_range_m,
           "it starts from the scenario's schedule, so it does no worse: %.1f km >= %.1f km",
           s->range / 1e3, r.initial_range_m / 1e3);
    tap_close(s->range, 1e6 / r.opt.objective, 1e-12,
              "the re-flown best has the range the search saw (same integrator settings)");
    tap_ok(sj_schedule_check(&r.schedule, "schedule", &err) == SJ_OK && r.best.schedule.n == r.schedule.n &&
               memcmp(&r.best.schedule, &r.schedule, sizeof r.schedule) == 0,
           "best scenario carries the best schedule (%d burns), valid", r.schedule.n);
    tap_ok(r.trajectory.n == 0 && sj_traj_rows(&r.trajectory, &err) == SJ_OK && r.trajectory.n > 1000,
           "the best flight's output rows are made when asked for (%zu)", r.trajectory.n);
    int hist_ok = r.opt.n_history >= 1 && r.opt.history[0].eval == 1;
    for (long i = 1; i < r.opt.n_history; i++)
        if (!(r.opt.history[i].value < r.opt.history[i - 1].value)) hist_ok = 0;
    tap_ok(hist_ok, "history starts at evaluation 1 and improves (%ld entries)", r.opt.n_history);

    /* the same with 1 thread */
    o.opt.threads = 1;
    SjSchedResult r1 = run(sc, &o, &rc, &err);
    tap_ok(rc == SJ_OK && memcmp(r1.opt.x, r.opt.x, sizeof(double) * (size_t)r.opt.dim) == 0 &&
               r1.opt.value == r.opt.value,
           "1 and 2 threads give the identical schedule and value");
    sj_sched_result_free(&r1);
    sj_sched_result_free(&r);
}

static void test_fuel_and_constraints(const SjScenario *sc)
{
    SjSchedOptions o;
    sj_sched_options_init(&o);
    o.opt.seed = 3;
    o.opt.max_evals = 200;
    o.objective = SJ_SOBJ_FUEL;
    o.required_range_m = 5000e3;
    SjErr err = {0};
    int rc;
    SjSchedResult r = run(sc, &o, &rc, &err);
    tap_ok(rc == SJ_OK && r.ncon == 1 && strcmp(r.con_name[0], "range >= 5e+06") == 0 &&
               r.feasible && r.trajectory.sum.range >= 5000e3 - 1000,
           "fuel objective: %s holds (%.1f km)", r.con_name[0], r.trajectory.sum.range / 1e3);
    tap_ok(r.trajectory.sum.fuel_used < 360 - 1,
           "and it burns less than the whole 360 kg (%.1f kg)", r.trajectory.sum.fuel_used);
    sj_sched_result_free(&r);

    SjSchedConstraint con[2] = {
        {sj_summary_find("H_max"), SJ_SCON_MAX, 60000, 0, 0},
        {sj_summary_find("H_min"), SJ_SCON_MIN, 15000, 0, 0},
    };
    sj_sched_options_init(&o);
    o.opt.seed = 3;
    o.opt.max_evals = 200;
    o.ncon = 2;
    o.con = con;
    r = run(sc, &o, &rc, &err);
    tap_ok(rc == SJ_OK && r.ncon == 2 && strcmp(r.con_name[0], "H_max <= 60000") == 0 &&
               strcmp(r.con_name[1], "H_min >= 15000") == 0,
           "constraints are named: %s, %s", r.con_name[0], r.con_name[1]);
    const SjSummary *s = &r.trajectory.sum;
    tap_ok(r.con_value[0] == s->H_max - 60000 && r.con_value[1] == 15000 - s->H_min &&
               r.con[0].eps == 60 && r.con[1].eps == 15,
           "values of the final flight (psi = H_max - 60 km, 15 km - H_min); eps 1e-3 |bound|");
    tap_ok(r.feasible == (r.con_holds[0] && r.con_holds[1] && r.flight_ok) && r.con_holds[0],
           "H_max %.1f km holds; feasible = all hold", s->H_max / 1e3);
    sj_sched_result_free(&r);
}

static void test_failed_flights(void)
{
    /* every flight stops at t_max = 500 s: none lands, all count as failed
     * (Phi = 10 + L_unit / L) */
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.stop.t_max = 500;
    SjSchedOptions o;
    sj_sched_options_init(&o);
    o.opt.max_evals = 48;
    o.horizon_s = 4000;
    o.burn_max_s = 200;
    SjErr err = {0};
    int rc;
    SjSchedResult r = run(&sc, &o, &rc, &err);
    tap_ok(rc == SJ_OK && r.opt.found && r.opt.objective > 10 && !r.flight_ok && !r.feasible &&
               isnan(r.initial_range_m),
           "flights ending at t_max rank as failed (Phi %.2f > 10), the run still completes",
           r.opt.objective);
    sj_sched_result_free(&r);
}

static int user_range(void *ud, int thread, const SjSchedule *s, const SjTrajectory *tr, double *phi,
                      double *c)
{
    (void)ud, (void)thread, (void)s, (void)c;
    *phi = 1e6 / fmax(tr->sum.range, 1000);
    return 0;
}

static void test_user(const SjScenario *sc)
{
    SjSchedOptions o;
    sj_sched_options_init(&o);
    o.opt.seed = 11;
    o.opt.max_evals = 120;
    SjErr err = {0};
    int rc;
    SjSchedResult a = run(sc, &o, &rc, &err);
    o.objective = SJ_SOBJ_USER;
    o.user = user_range;
    SjSchedResult b = run(sc, &o, &rc, &err);
    tap_ok(rc == SJ_OK && memcmp(a.opt.x, b.opt.x, sizeof(double) * (size_t)a.opt.dim) == 0,
           "a caller's objective equal to the built-in one gives the same run");
    sj_sched_result_free(&a);
    sj_sched_result_free(&b);

    atomic_int cancel = 1;
    sj_sched_options_init(&o);
    o.opt.cancel = &cancel;
    SjSchedResult c = run(sc, &o, &rc, &err);
    tap_ok(rc == SJ_OK && c.opt.stop == SJ_STOP_CANCEL && c.opt.evals == 0 && c.schedule.n == 15,
           "cancelled before the start: no evaluation, the start schedule comes back");
    sj_sched_result_free(&c);
}

static void expect(const SjScenario *sc, SjSchedOptions *o, const char *needle, const char *what)
{
    SjSchedResult r;
    SjErr err = {0};
    int rc = sj_sched_optimize(sc, o, &r, &err);
    tap_ok(rc == SJ_EINVAL && strstr(err.msg, needle), "%s: %s", what, err.msg);
    sj_sched_result_free(&r);
}

static void test_bad(const SjScenario *sc)
{
    SjSchedOptions o;
    sj_sched_options_init(&o);
    SjScenario cruise = *sc;
    cruise.mode = SJ_MODE_CRUISE;
    expect(&cruise, &o, "scenario.mode", "cruise scenario");
    o.burns = 300;
    expect(sc, &o, "opts.burns: must be in 1..256 (got 300)", "300 burns");
    sj_sched_options_init(&o);
    o.objective = SJ_SOBJ_FUEL;
    expect(sc, &o, "opts.range", "fuel objective without a range");
    sj_sched_options_init(&o);
    o.opt.method = "nlopt:XX_NOPE";
    expect(sc, &o, "opts.method", "unknown NLopt method");
    sj_sched_options_init(&o);
    double lo[29], hi[29];
    SjParam p;
    SjErr err = {0};
    sj_sched_param(sc, &o, &p, &err);
    memcpy(lo, p.lower, sizeof lo);
    memcpy(hi, p.upper, sizeof hi);
    lo[13] = 150, hi[13] = 50;
    o.lower = lo, o.upper = hi;
    expect(sc, &o, "bounds[14] (t[1]): lower 150 > upper 50", "bounds upside down");
    sj_sched_options_init(&o);
    o.horizon_s = -5;
    expect(sc, &o, "opts.horizon", "negative horizon");
    sj_sched_options_init(&o);
    o.search_rtol = -1;
    expect(sc, &o, "opts.search_rtol", "negative search_rtol");
    o.search_rtol = 0.5;
    expect(sc, &o, "opts.search_rtol: must be in [0, 0.01] (integrator.rtol's bound)",
           "a search_rtol beyond the scenario's bound");
    sj_sched_options_init(&o);
    SjSchedConstraint bad = {sj_summary_find("H_min"), SJ_SCON_MIN, NAN, 0, 0};
    o.ncon = 1, o.con = &bad;
    expect(sc, &o, "opts.constraints[1] (H_min): bound must be finite", "NaN bound");
    bad = (SjSchedConstraint){sj_summary_find("end_reason"), SJ_SCON_MIN, 0, 0, 0};
    expect(sc, &o, "opts.constraints[1]: end_reason is not a quantity a constraint can bound",
           "a constraint on the end reason");
    sj_sched_options_init(&o);
    o.opt.max_evals = -3;
    expect(sc, &o, "opts.evals", "negative budget");
}

int main(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    test_quantities();
    test_box(&sc);
    test_run(&sc);
    test_fuel_and_constraints(&sc);
    test_failed_flights();
    test_user(&sc);
    test_bad(&sc);
    return tap_done();
}

/* Bad input: every case gets SJ_EINVAL and a message naming the parameter
 * (and, where it has one, the value); none crashes or runs. */
#include <string.h>

#include "earth.h"
#include "flight.h"
#include "tap.h"

typedef void (*Mutate)(SjScenario *);
#define CASE(name, ...) static void name(SjScenario *s) { __VA_ARGS__; }

CASE(mass_zero, s->vehicle.mass = 0)
CASE(mass_neg, s->vehicle.mass = -5)
CASE(mass_nan, s->vehicle.mass = NAN)
CASE(fuel_ge_mass, s->vehicle.fuel = 600)
CASE(fuel_neg, s->vehicle.fuel = -1)
CASE(diam_zero, s->vehicle.diameter = 0)
CASE(diam_inf, s->vehicle.diameter = INFINITY)
CASE(k_neg, s->vehicle.K = -1)
CASE(cx_neg, s->vehicle.cx = -0.1)
CASE(v_zero, s->start.V = 0)
CASE(h_neg, s->start.H = -10)
CASE(theta_big, s->start.theta = 95 * SJ_DEG)
CASE(sched_neg, s->schedule.burn[0].on_s = -5)
CASE(sched_overlap, s->schedule.burn[1].on_s = 50)
CASE(sched_unsorted, { s->schedule.burn[1] = (SjBurn){.on_s = 10, .off_s = 20}; })
CASE(sched_empty_interval, s->schedule.burn[2].off_s = s->schedule.burn[2].on_s)
CASE(sched_nan, s->schedule.burn[4].off_s = NAN)
CASE(method_unknown, s->integrator.method = (SjMethod)7)
CASE(dt_zero, { s->integrator.method = SJ_METHOD_RK2; s->integrator.dt = 0; })
CASE(dt_neg, s->integrator.dt = -1)
CASE(rtol_zero, s->integrator.rtol = 0)
CASE(tmax_zero, s->stop.t_max = 0)
CASE(outdt_neg, s->output.dt = -1)
CASE(thmax_big, s->stop.theta_max = 100 * SJ_DEG)
CASE(isp_neg, { s->engine.isp = SJ_ISP_CONST; s->engine.isp_const = -1; })
CASE(L0_zero, s->engine.L0 = 0)
CASE(boost_theta0, { s->vehicle.mass = 1000; s->boost.kind = SJ_BOOST_SOLID; s->boost.theta0 = 0; })
CASE(boost_ratio, { s->vehicle.mass = 1000; s->boost.kind = SJ_BOOST_SOLID; s->boost.thrust_ratio = 0.5; })
CASE(boost_fuel_total, { s->boost.kind = SJ_BOOST_SOLID; s->boost.fuel = 300; })
CASE(hybrid_no_ramjet_fuel, { s->vehicle.mass = 1000; s->boost.kind = SJ_BOOST_HYBRID; s->boost.ramjet_fuel = 0; })
CASE(cruise_k0, { s->mode = SJ_MODE_CRUISE; s->vehicle.K = 0; })
CASE(cruise_boost, { s->vehicle.mass = 1000; s->mode = SJ_MODE_CRUISE; s->boost.kind = SJ_BOOST_SOLID; })
CASE(mode_unknown, s->mode = (SjMode)9)
CASE(envelope_unknown, s->engine.envelope = (SjEnvelope)5)

static const struct { const char *what; Mutate f; const char *field, *value; } cases[] = {
    {"zero mass", mass_zero, "vehicle.mass", "got 0"},
    {"negative mass", mass_neg, "vehicle.mass", "got -5"},
    {"NaN mass", mass_nan, "vehicle.mass", "nan"},
    {"fuel not less than mass", fuel_ge_mass, "vehicle.fuel", "600"},
    {"negative fuel", fuel_neg, "vehicle.fuel", "got -1"},
    {"zero diameter", diam_zero, "vehicle.diameter", "got 0"},
    {"infinite diameter", diam_inf, "vehicle.diameter", "inf"},
    {"negative K", k_neg, "vehicle.K", "got -1"},
    {"negative Cx", cx_neg, "vehicle.cx", "got -0.1"},
    {"zero start speed", v_zero, "start.V", "got 0"},
    {"negative altitude", h_neg, "start.H", "got -10"},
    {"start theta beyond 90 deg", theta_big, "start.theta", "got 95"},
    {"negative schedule time", sched_neg, "schedule[1]", "-5"},
    {"overlapping intervals", sched_overlap, "schedule[2]", "overlap"},
    {"unsorted intervals", sched_unsorted, "schedule[2]", "sorted"},
    {"empty interval", sched_empty_interval, "schedule[3]", "off time"},
    {"NaN in the schedule", sched_nan, "schedule[5]", "nan"},
    {"unknown integrator", method_unknown, "integrator.method", "7"},
    {"zero fixed step", dt_zero, "integrator.dt", "got 0"},
    {"negative step", dt_neg, "integrator.dt", "got -1"},
    {"zero rtol", rtol_zero, "integrator.rtol", "got 0"},
    {"zero t_max", tmax_zero, "stop.t_max", "got 0"},
    {"negative output step", outdt_neg, "output.dt", "got -1"},
    {"theta_max beyond 90 deg", thmax_big, "stop.theta_max", "got 100"},
    {"negative constant Isp", isp_neg, "engine.isp", "got -1"},
    {"zero L0", L0_zero, "engine.L0", "got 0"},
    {"zero launch angle", boost_theta0, "boost.theta0", "got 0"},
    {"booster thrust below weight", boost_ratio, "boost.thrust_ratio", "got 0.5"},
    {"boost fuel exceeding the mass", boost_fuel_total, "boost.fuel", "= 660 kg"},
    {"hybrid without ramjet fuel", hybrid_no_ramjet_fuel, "boost.ramjet_fuel", "got 0"},
    {"cruise with K = 0", cruise_k0, "vehicle.K", "got 0"},
    {"cruise with a boost", cruise_boost, "mode", "solid"},
    {"unknown mode", mode_unknown, "mode", "9"},
    {"unknown envelope policy", envelope_unknown, "engine.envelope", "5"},
};

int main(void)
{
    SjTrajectory tr;
    sj_traj_init(&tr);
    SjScenario ok;
    sj_scenario_fig7(&ok);
    SjErr err = {0};
    tap_ok(sj_scenario_check(&ok, &err) == 0, "the default scenario is valid");
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        SjScenario sc = ok;
        cases[i].f(&sc);
        memset(&err, 0, sizeof err);
        int rc = sj_simulate(&sc, NULL, &tr, &err);
        int named = strstr(err.msg, cases[i].field) != NULL && strstr(err.msg, cases[i].value) != NULL;
        tap_ok(rc == SJ_EINVAL && named && tr.n == 0, "%s: \"%s\"", cases[i].what, err.msg);
    }
    /* a run that blows up stops with the time and the state in the message:
     * every field within its bounds, but 1 kg behind a 100 m diameter at a
     * fixed step of 10 s is beyond any step */
    SjScenario boom = ok;
    boom.vehicle.mass = 1;
    boom.vehicle.fuel = 0;
    boom.vehicle.diameter = 100;
    boom.integrator.method = SJ_METHOD_RK2;
    boom.integrator.dt = 10;
    memset(&err, 0, sizeof err);
    int rc = sj_simulate(&boom, NULL, &tr, &err);
    tap_ok(rc == SJ_ENONFINITE && strstr(err.msg, "non-finite state at t = ") && strstr(err.msg, "H = ") &&
               tr.sum.end_reason == SJ_END_ERROR,
           "a non-finite state stops the run: \"%s\"", err.msg);
    /* a single field at an extreme is refused, naming it, before it can make
     * dopri5's step underflow (the values that did: "step size underflow at t = 0 s") */
    static const struct { const char *field; double v; } far[] = {
        {"vehicle.diameter", 1e12}, {"vehicle.cx", 1e12}, {"vehicle.K", 1e12}, {"engine.isp", 1e12},
        {"engine.L0", 1e-12}, {"start.t", 1e12}, {"start.V", 1e308}, {"integrator.dt_max", 1e-300},
    };
    int named = 1;
    for (size_t i = 0; i < sizeof far / sizeof far[0]; i++) {
        SjScenario sc = ok;
        const SjField *f = sj_field_find(far[i].field);
        if (f->type == SJ_FT_ISP) {
            sc.engine.isp = SJ_ISP_CONST;
            sc.engine.isp_const = far[i].v;
        } else {
            *(double *)sj_field_ptr(f, &sc) = far[i].v;
        }
        memset(&err, 0, sizeof err);
        rc = sj_simulate(&sc, NULL, &tr, &err);
        if (rc != SJ_EINVAL || strncmp(err.msg, far[i].field, strlen(far[i].field))) named = 0;
        tap_diag("%s = %g: %s", far[i].field, far[i].v, err.msg);
    }
    tap_ok(named, "fields at values that made dopri5 underflow are refused, each naming its field");
    SjScenario tab = ok;
    tab.engine.has_table = 1;
    tab.engine.table = *sj_isp_table1();
    tab.engine.table.isp[1][2] = 1e300;
    rc = sj_simulate(&tab, NULL, &tr, &err);
    tap_ok(rc == SJ_EINVAL && strstr(err.msg, "engine.isp_table.isp[2][3]: must be in [1, 100000] m/s (got 1e+300)"),
           "an Isp of 1e300 in a table is refused: \"%s\"", err.msg);
    sj_traj_free(&tr);
    return tap_done();
}

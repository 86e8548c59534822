/* Flight segments and events: switch instants honoured exactly, impact on
 * the ground, fuel used equal to the integral of the fuel flow, boosts,
 * guards, and the envelope report. */
#include <string.h>
#include <stdatomic.h>

#include "earth.h"
#include "flight.h"
#include "run_flight.h"
#include "tap.h"


static void switches(SjMethod method)
{
    SjScenario sc;
    sj_scenario_fig7(&sc); /* Fig. 7 case, 15 burns on 85 s every 280 s */
    sc.integrator.method = method;
    sc.integrator.dt = method == SJ_METHOD_DOPRI5 ? 0 : 0.1;
    sc.schedule.burn[3].on_s = 840.123456789; /* off the fixed-step grid */
    const char *name = sj_method_name(method);
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_GROUND, "%s: Fig. 7 flight reaches the ground", name);
    double worst = 0;
    int on = 0, off = 0;
    for (size_t i = 0; i < tr.nev; i++) {
        const SjEvent *e = &tr.ev[i];
        if (e->kind == SJ_EV_ENGINE_ON) {
            worst = fmax(worst, fabs(e->t - sc.schedule.burn[on].on_s));
            on++;
        } else if (e->kind == SJ_EV_ENGINE_OFF && off < on) {
            double want = sc.schedule.burn[off].off_s;
            int fuel_out = i > 0 && tr.ev[i - 1].kind == SJ_EV_FUEL_OUT;
            if (!fuel_out) worst = fmax(worst, fabs(e->t - want));
            off++;
        }
    }
    tap_ok(on >= 5 && worst <= 1e-9, "%s: %d engine switches land on the schedule (max err %.2e s)", name,
           on + off, worst);
    tap_ok(on == tr.sum.burns, "%s: burns in the summary = engine-on events (%d)", name, on);
    tap_ok(fabs(tr.sum.H_end) < 1e-3 && fabs(tr.col[SJ_COL_H][tr.n - 1]) < 1e-3,
           "%s: impact |H| = %.2e m < 1 mm", name, fabs(tr.sum.H_end));
    tap_diag("%s: range %.1f km, duration %.1f s, burns %d, burn time %.1f s, steps %ld", name,
             tr.sum.range / 1e3, tr.sum.duration, tr.sum.burns, tr.sum.burn_time, tr.sum.steps);
}

static void fuel_integral(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.vehicle.fuel = 60;
    sc.schedule.n = 3;
    sc.schedule.burn[0] = (SjBurn){.on_s = 0, .off_s = 50};
    sc.schedule.burn[1] = (SjBurn){.on_s = 100, .off_s = 150};
    sc.schedule.burn[2] = (SjBurn){.on_s = 200, .off_s = 260};
    sc.integrator.method = SJ_METHOD_RK4;
    sc.integrator.dt = 0.002;
    sc.output.dt = 0.002;
    sc.stop.t_max = 400;
    tap_ok(run(&sc) == 0, "fuel test flight runs");
    tap_close(tr.sum.fuel_used, 60, 1e-9, "the fuel runs out exactly (fuel used = 60 kg)");
    /* independent quadrature of G = rho V A / (alpha L0) over the engine-on rows */
    double A = SJ_PI * 0.25 * 0.25, k = A / (1.0 * 14.7), I = 0;
    for (size_t i = 0; i + 1 < tr.n; i++) {
        if (tr.col[SJ_COL_ENGINE][i] != 1) continue;
        double g0 = k * tr.col[SJ_COL_RHO][i] * tr.col[SJ_COL_V][i];
        double g1 = k * tr.col[SJ_COL_RHO][i + 1] * tr.col[SJ_COL_V][i + 1];
        I += 0.5 * (g0 + g1) * (tr.col[SJ_COL_T][i + 1] - tr.col[SJ_COL_T][i]);
    }
    tap_close(tr.sum.fuel_used, I, 1e-9, "fuel used = integral of the fuel flow");
    /* the engine-on time follows from the events */
    double fuel_out = NAN;
    for (size_t i = 0; i < tr.nev; i++)
        if (tr.ev[i].kind == SJ_EV_FUEL_OUT) fuel_out = tr.ev[i].t;
    tap_ok(fuel_out > 100 && fuel_out < 260, "fuel runs out during a later burn (t = %.3f s)", fuel_out);
    double bt = 50 + (fuel_out < 150 ? fuel_out - 100 : 50 + fuel_out - 200);
    tap_close(tr.sum.burn_time, bt, 1e-12, "burn time from the switch and fuel-out instants");
}

static void boosts(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.vehicle.mass = 1000;
    sc.vehicle.fuel = 0;
    sc.mode = SJ_MODE_GLIDE;
    sc.boost.kind = SJ_BOOST_SOLID;
    sc.boost.fuel = 400;
    sc.boost.theta0 = 60 * SJ_DEG;
    tap_ok(run(&sc) == 0 && tr.sum.has_boost, "solid boost runs");
    /* burn time = fuel / (n m0 g0 / Isp) */
    double tb = 400 / (10 * 1000 * SJ_G0 / 2200);
    tap_close(tr.sum.boost_end.t, tb, 1e-12, "booster burns out at fuel / flow");
    tap_close(tr.sum.boost_end.m, 600, 1e-12, "mass after the boost = launch mass - booster fuel");
    double Vsolid = tr.sum.boost_end.V;
    tap_ok(Vsolid > 500 && Vsolid < 3000, "solid boost end speed %.1f m/s, H %.1f km", Vsolid,
           tr.sum.boost_end.H / 1e3);
    sc.boost.kind = SJ_BOOST_HYBRID;
    sc.boost.fuel = 200;
    sc.boost.ramjet_fuel = 100;
    tap_ok(run(&sc) == 0, "hybrid boost runs");
    int open = 0;
    for (size_t i = 0; i < tr.nev; i++)
        if (tr.ev[i].kind == SJ_EV_INTAKE_OPEN)
            open = fabs(tr.ev[i].t - (200 / (10 * 1000 * SJ_G0 / 2200) + 1)) < 1e-12;
    tap_ok(open, "hybrid: the intake opens 1 s after burn-out");
    tap_close(tr.sum.boost_end.m, 700, 1e-9, "hybrid: boost ends when its ramjet fuel is spent");
}

static void guards(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_GLIDE;
    sc.start.V = 300;
    sc.start.theta = -60 * SJ_DEG;
    sc.stop.theta_max = 70 * SJ_DEG;
    sc.vehicle.K = 0;
    int rc = run(&sc);
    tap_ok(rc == 0 && tr.sum.end_reason == SJ_END_THETA_MAX,
           "a steep dive without lift ends at the theta guard (%s)", sj_end_names[tr.sum.end_reason]);
    tap_ok(fabs(fabs(tr.sum.theta_min) - 70 * SJ_DEG) < 1e-6, "it stops at |theta| = 70 deg (%.6f)",
           tr.sum.theta_min / SJ_DEG);
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_GLIDE;
    sc.start.V = 400;
    sc.start.theta = 89 * SJ_DEG;
    sc.stop.theta_max = 90 * SJ_DEG;
    sc.start.H = 1000;
    sc.vehicle.K = 0;
    rc = run(&sc);
    tap_ok(rc == 0 && tr.sum.end_reason == SJ_END_V_MIN, "a steep climb ends at the speed guard (%s)",
           sj_end_names[tr.sum.end_reason]);
    tap_close(tr.sum.V_end, 50, 1e-6, "it stops at V = V_min");
    sj_scenario_fig7(&sc);
    sc.stop.t_max = 500;
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_T_MAX && tr.sum.t_end == 500,
           "t_max stops the flight exactly");
    sj_scenario_fig7(&sc);
    sc.integrator.max_steps = 100;
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_MAX_STEPS, "max_steps stops the flight");
    atomic_int cancel = 1;
    SjErr err;
    sj_scenario_fig7(&sc);
    tap_ok(sj_simulate(&sc, &cancel, &tr, &err) == SJ_EINTR && tr.sum.end_reason == SJ_END_INTERRUPTED,
           "a set cancel flag interrupts the run");
}

static void envelope(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    double r[3];
    for (int p = 0; p < 3; p++) {
        sc.engine.envelope = (SjEnvelope)p;
        run(&sc);
        r[p] = tr.sum.range;
        tap_ok(tr.sum.envelope_exits > 0 && tr.sum.envelope_exits <= 2 * tr.sum.burns && tr.sum.envelope_time > 0,
               "%s: envelope report: %d excursions, %.1f s",
               sj_envelope_name(sc.engine.envelope), tr.sum.envelope_exits, tr.sum.envelope_time);
    }
    tap_diag("Fig. 7 fixed schedule range: extrapolate %.1f km, clamp %.1f km, cutoff %.1f km", r[0] / 1e3,
             r[1] / 1e3, r[2] / 1e3);
    /* every method sees each burn's climb out of the table, also when a
     * step's root lands exactly on an edge (the crossing's direction, not
     * the state on the edge, says which way it goes) */
    int exits[3];
    for (int m = 0; m < 3; m++) {
        sj_scenario_fig7(&sc);
        sc.integrator.method = (SjMethod)m;
        sc.integrator.dt = m == 0 ? 0.1 : m == 1 ? 0.5 : 0;
        run(&sc);
        exits[m] = tr.sum.envelope_exits;
    }
    tap_ok(exits[0] == 13 && exits[1] == 13 && exits[2] == 13,
           "envelope exits of the Fig. 7 flight: rk2 %d, rk4 %d, dopri5 %d (one per burn)",
           exits[0], exits[1], exits[2]);
    /* a cruise outside the table is reported */
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_CRUISE;
    sc.start.V = 2400;
    run(&sc);
    tap_ok(tr.sum.envelope_exits == 1 && tr.sum.envelope_time > 0 && tr.sum.envelope_M_max > 6,
           "cruise at M %.2f is reported outside the table for %.0f s", tr.sum.envelope_M_max,
           tr.sum.envelope_time);
    /* with the cutoff policy there is no thrust out there: no cruise, only the descent */
    sc.engine.envelope = SJ_ENV_CUTOFF;
    int rc = run(&sc);
    tap_ok(rc == 0 && tr.sum.range_basic == 0 && tr.sum.range_descent > 0 && tr.sum.fuel_used == 0 &&
               isinf(tr.sum.tau_max) && tr.sum.end_reason == SJ_END_GROUND,
           "cruise beyond the table with cutoff: no cruise, a %.0f km descent", tr.sum.range_descent / 1e3);
}

int main(void)
{
    sj_traj_init(&tr);
    switches(SJ_METHOD_RK2);
    switches(SJ_METHOD_RK4);
    switches(SJ_METHOD_DOPRI5);
    fuel_integral();
    boosts();
    guards();
    envelope();
    sj_traj_free(&tr);
    return tap_done();
}

/* Flights at the edges of their inputs: fuel below what the flight
 * resolves is none, a boost that fails ends on the ground with a summary
 * that says so, mass is conserved whatever the fuel, and the rows a
 * scenario asks for are bounded, cost the flight nothing however many,
 * and are stopped by a failed allocation. */
#define _GNU_SOURCE
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "earth.h"
#include "flight.h"
#include "run_flight.h"
#include "tap.h"

/* No fuel created or burnt that was not on board. */
static int mass_conserved(const SjScenario *sc)
{
    double boost = 0;
    if (sc->boost.kind != SJ_BOOST_NONE)
        boost = sc->boost.fuel + sc->boost.dry_mass +
                (sc->boost.kind == SJ_BOOST_HYBRID ? sc->boost.ramjet_fuel : 0);
    double m_min = sc->vehicle.mass - boost - sc->vehicle.fuel;
    return tr.sum.m_end <= sc->vehicle.mass && tr.sum.m_end >= m_min - 1e-9 &&
           tr.sum.fuel_used <= sc->vehicle.fuel + 1e-9;
}

static void fuel_below_resolution(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc); /* Fig. 7: 600 kg, schedule from t = 0 */
    sc.vehicle.fuel = 0;
    tap_ok(run(&sc) == 0, "skip with no fuel flies");
    double glide = tr.sum.range;
    const double tiny[] = {1e-14, 1e-11, 1e-300};
    for (int i = 0; i < 3; i++) {
        sc.vehicle.fuel = tiny[i];
        int rc = run(&sc);
        tap_ok(rc == 0 && tr.sum.fuel_used == 0 && tr.sum.m_end == 600 && tr.sum.burns == 0 &&
                   tr.sum.range == glide && mass_conserved(&sc),
               "vehicle.fuel = %g kg is none: %.6g kg burnt, %.1f km (no fuel: %.1f km)", tiny[i],
               tr.sum.fuel_used, tr.sum.range / 1e3, glide / 1e3);
    }
    sc.mode = SJ_MODE_CRUISE;
    sc.vehicle.fuel = 1e-14;
    int rc = run(&sc);
    tap_ok(rc == 0 && tr.sum.end_reason == SJ_END_GROUND && tr.sum.fuel_used == 0 && tr.sum.t_end < 2000 &&
               mass_conserved(&sc),
           "a cruise on 1e-14 kg is none: descent from the start (%s at %.0f s)",
           sj_end_names[tr.sum.end_reason], tr.sum.t_end);
}

static void hybrid(SjScenario *sc, double booster_fuel, double ramjet_fuel)
{
    sj_scenario_fig7(sc);
    sc->vehicle.mass = 1000;
    sc->boost.kind = SJ_BOOST_HYBRID;
    sc->boost.fuel = booster_fuel;
    sc->boost.ramjet_fuel = ramjet_fuel;
}

static void hybrid_edges(void)
{
    SjScenario sc;
    hybrid(&sc, 100, 1e-14);
    int rc = run(&sc);
    double open = 100 / (10 * 1000 * SJ_G0 / 2200) + 1;
    tap_ok(rc == 0 && tr.sum.has_boost && tr.sum.boost_end.t == open && fabs(tr.sum.boost_end.m - 900) < 1e-9 &&
               mass_conserved(&sc),
           "hybrid on 1e-14 kg of ramjet fuel: the boost ends as the intake opens (t = %.6g s, %.6g kg)",
           tr.sum.boost_end.t, tr.sum.boost_end.m);

    hybrid(&sc, 1e-300, 10);
    rc = run(&sc);
    tap_ok(rc == 0 && tr.sum.end_reason == SJ_END_GROUND && tr.sum.end_segment == SJ_SEG_BOOST &&
               tr.sum.H_end > -1e-3 && tr.sum.t_end < 1 && mass_conserved(&sc),
           "hybrid on 1e-300 kg of booster fuel: impact at once (%s in the %s at t = %.3g s, H %.3g m)",
           sj_end_names[tr.sum.end_reason], sj_segment_names[tr.sum.end_segment], tr.sum.t_end, tr.sum.H_end);
}

/* A hybrid boost too weak to climb (30 deg, 50 kg of booster propellant):
 * the ground comes during its ramjet phase, below the Isp table. */
static void impact_in_the_boost(void)
{
    SjScenario sc;
    hybrid(&sc, 50, 300);
    sc.vehicle.fuel = 100;
    sc.boost.theta0 = 30 * SJ_DEG;
    int rc = run(&sc);
    const SjSummary *s = &tr.sum;
    tap_ok(rc == 0 && s->end_reason == SJ_END_GROUND && s->end_segment == SJ_SEG_BOOST && !s->has_boost,
           "impact during the boost at t = %.1f s: end_segment %s, no boost_end", s->t_end,
           sj_segment_names[s->end_segment]);
    tap_ok(s->range == 0 && s->duration == 0 && s->H_max == s->H_end && s->V_max == s->V_end &&
               s->H_min == s->H_end && mass_conserved(&sc),
           "no segment after the boost: range 0, extremes of the end state");
    int exits = 0, within = 1;
    for (size_t i = 0; i < tr.nev; i++) {
        const SjEvent *e = &tr.ev[i];
        if (e->kind != SJ_EV_ENVELOPE_EXIT) continue;
        exits++;
        within &= e->M >= s->envelope_M_min && e->M <= s->envelope_M_max && e->H >= s->envelope_H_min &&
                  e->H <= s->envelope_H_max;
    }
    tap_ok(s->envelope_exits >= 1 && exits == s->envelope_exits && within,
           "its envelope exit shows in the extremes: %d exit(s), M %.2f-%.2f, H %.0f-%.0f m",
           s->envelope_exits, s->envelope_M_min, s->envelope_M_max, s->envelope_H_min, s->envelope_H_max);
}

static void row_bound(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.output.dt = 1e-9;
    SjErr err = {0};
    int rc = sj_simulate(&sc, NULL, &tr, &err);
    tap_ok(rc == SJ_EINVAL && strstr(err.msg, "output.dt: 1e-09 s") && strstr(err.msg, "output.max_rows = 500000"),
           "output.dt = 1e-9 is refused, naming the field and the limit: %s", err.msg);
    sj_scenario_fig7(&sc);
    sc.stop.t_max = 1000;
    sc.output.dt = 1;
    sc.output.max_rows = 1001; /* t = 0, 1, ..., 1000 */
    rc = run(&sc);
    tap_ok(rc == 0 && tr.n == 1001, "1001 rows fit output.max_rows = 1001 (%zu)", tr.n);
    sc.output.max_rows = 1000;
    tap_ok(sj_simulate(&sc, NULL, &tr, &err) == SJ_EINVAL, "and not 1000");
}

/* rk4 steps of 10 s with a row every 10 us: a million rows per step. The
 * flight only counts them (rows on demand, flight_rows.c): it takes the
 * steps and the summary of the flight without rows, whatever their
 * number. (It used to pass every instant, and had to stop inside a step
 * at a cancel.) */
static void dense_rows(SjScenario *sc)
{
    sj_scenario_fig7(sc);
    sc->integrator.method = SJ_METHOD_RK4;
    sc->integrator.dt = 10;
    sc->output.dt = 1e-5;
    sc->output.max_rows = 10000000000L;
}

static void dense_rows_cost_nothing(void)
{
    SjScenario sc;
    dense_rows(&sc);
    SjErr err = {0};
    int rc = sj_simulate(&sc, NULL, &tr, &err);
    long steps = tr.sum.steps;
    double range = tr.sum.range, q_max = tr.sum.q_max;
    sc.output.dt = 0;
    int rc0 = sj_simulate(&sc, NULL, &tr, &err);
    tap_ok(rc == SJ_OK && rc0 == SJ_OK && steps == tr.sum.steps && range == tr.sum.range && q_max == tr.sum.q_max,
           "a flight with a million row instants a step flies as without rows (%ld steps, %s)", steps, err.msg);
}

/* The process's address space now, bytes. */
static unsigned long address_space(void)
{
    unsigned long pages = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (f) {
        if (fscanf(f, "%lu", &pages) != 1) pages = 0;
        fclose(f);
    }
    return pages * 4096UL;
}

/* Address space for some 200 MB: the flight keeps its steps, not its
 * rows, so it flies; making its 4.3e7 rows (5 GB) then fails at once with
 * a clear error, and the trajectory keeps its summary. */
static void rows_stop_at_enomem(void)
{
    if (getenv("SKIPJET_SANITIZED")) {
        tap_diag("not in a sanitized build: its shadow memory needs the address space");
        return;
    }
    struct rlimit old, lim;
    getrlimit(RLIMIT_AS, &old);
    lim = old;
    lim.rlim_cur = address_space() + (200UL << 20);
    setrlimit(RLIMIT_AS, &lim);
    SjScenario sc;
    dense_rows(&sc);
    sc.output.dt = 1e-4;
    SjTrajectory big;
    sj_traj_init(&big);
    SjErr err = {0};
    int rc = sj_simulate(&sc, NULL, &big, &err);
    int rrc = rc ? rc : sj_traj_rows(&big, &err);
    setrlimit(RLIMIT_AS, &old);
    tap_ok(rc == SJ_OK && rrc == SJ_ENOMEM && big.sum.end_reason == SJ_END_GROUND && big.n == 0 &&
               strstr(err.msg, "out of memory making 4"),
           "out of memory for rows fails at once, the flight kept (%zu rows): %s", big.n, err.msg);
    sj_traj_free(&big);
}

int main(void)
{
    sj_traj_init(&tr);
    fuel_below_resolution();
    hybrid_edges();
    impact_in_the_boost();
    row_bound();
    dense_rows_cost_nothing();
    rows_stop_at_enomem();
    sj_traj_free(&tr);
    return tap_done();
}

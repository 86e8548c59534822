/* Defaults and validation of a scenario: the per-field parts come from the
 * schema's rows (scenario_fields.c); the rules between fields are here. */
#include "scenario.h"

#include <math.h>
#include <string.h>

#include "earth.h"

void sj_scenario_default(SjScenario *sc)
{
    memset(sc, 0, sizeof *sc);
    for (int i = 0; i < sj_nfields; i++) sj_field_default(&sj_fields[i], sc);
}

void sj_scenario_fig7(SjScenario *sc)
{
    sj_scenario_default(sc);
    strcpy(sc->name, "fig7");
    sc->schedule.n = 15;
    for (int i = 0; i < 15; i++) {
        sc->schedule.burn[i].on_s = 280.0 * i;
        sc->schedule.burn[i].off_s = 280.0 * i + 85.0;
    }
}

/* The boost's propellant, case and ramjet fuel with the vehicle's fuel must
 * leave a positive mass; the message blames the part that tips it over. */
static int check_fuel_total(const SjScenario *sc, SjErr *err)
{
    const double m = sc->vehicle.mass, fuel = sc->vehicle.fuel;
    if (sc->boost.kind == SJ_BOOST_NONE || !(fuel < m)) {
        if (fuel < m) return SJ_OK;
        return sj_err(err, SJ_EINVAL, "vehicle.fuel: fuel (%g kg) must be less than vehicle.mass (%g kg)",
                      sj_printable(fuel), sj_printable(m));
    }
    int hybrid = sc->boost.kind == SJ_BOOST_HYBRID;
    double ramjet = hybrid ? sc->boost.ramjet_fuel : 0;
    double total = fuel + sc->boost.fuel + sc->boost.dry_mass + ramjet;
    if (total < m) return SJ_OK;
    return sj_err(err, SJ_EINVAL,
                  "boost.fuel: vehicle.fuel + boost.fuel + boost.dry_mass%s = %g kg must be less than "
                  "vehicle.mass (%g kg)",
                  hybrid ? " + boost.ramjet_fuel" : "", total, m);
}

/* Rules between fields; each field is within its own bounds already. */
static int check_rules(const SjScenario *sc, SjErr *err)
{
    if (sc->boost.kind == SJ_BOOST_HYBRID && !(sc->boost.ramjet_fuel > 0))
        return sj_err(err, SJ_EINVAL, "boost.ramjet_fuel: must be > 0 for a hybrid boost (got %g)",
                      sc->boost.ramjet_fuel);
    if (sc->boost.kind != SJ_BOOST_NONE && sc->mode == SJ_MODE_CRUISE)
        return sj_err(err, SJ_EINVAL,
                      "mode: cruise flies at start.H and start.V and takes no boost (boost.kind = %s)",
                      sj_boost_name(sc->boost.kind));
    int rc = check_fuel_total(sc, err);
    if (rc) return rc;
    if (sc->boost.kind == SJ_BOOST_NONE && !(sc->start.V > 0))
        return sj_err(err, SJ_EINVAL, "start.V: must be > 0 (got %g)", sc->start.V);
    if (sc->mode == SJ_MODE_CRUISE && sc->earth.rotation)
        return sj_err(err, SJ_EINVAL,
                      "earth.rotation: a cruise holds lift = weight on a great circle without rotation; fly skip "
                      "or glide over a rotating Earth (earth.track = true gives a cruise its ground track)");
    if (sc->mode == SJ_MODE_CRUISE && sj_bank_nonzero(sc->vehicle.bank, &sc->vehicle.bank_nodes)) {
        if (sc->vehicle.bank_nodes.n)
            return sj_err(err, SJ_EINVAL, "vehicle.bank: a cruise flies wings level (got a schedule of %d node%s "
                          "not 0 throughout)", sc->vehicle.bank_nodes.n, sc->vehicle.bank_nodes.n == 1 ? "" : "s");
        return sj_err(err, SJ_EINVAL, "vehicle.bank: a cruise flies wings level (got %g deg)",
                      sj_printable(sc->vehicle.bank / SJ_DEG));
    }
    int adaptive = sc->integrator.method == SJ_METHOD_DOPRI5 || sc->integrator.method == SJ_METHOD_DOP853;
    if (!adaptive && !(sc->integrator.dt > 0))
        return sj_err(err, SJ_EINVAL, "integrator.dt: must be > 0 (got %g)", sc->integrator.dt);
    return SJ_OK;
}

int sj_scenario_check(const SjScenario *sc, SjErr *err)
{
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *f = &sj_fields[i];
        if (!sj_field_active(f, sc)) continue;
        int rc = sj_field_check(f, sc, err);
        if (rc) return rc;
    }
    return check_rules(sc, err);
}

#include "scenario.h"

#include <math.h>
#include <string.h>

#include "earth.h"

void sj_scenario_default(SjScenario *sc)
{
    memset(sc, 0, sizeof *sc);
    strcpy(sc->name, "fig7");
    sc->vehicle.mass = 600;
    sc->vehicle.fuel = 360;
    sc->vehicle.diameter = 0.5;
    sc->vehicle.cx = 0.3;
    sc->vehicle.K = 3.5;
    sc->engine.isp = SJ_ISP_TABLE;
    sc->engine.isp_const = 10000;
    sc->engine.interp = SJ_INTERP_CUBIC;
    sc->engine.envelope = SJ_ENV_EXTRAPOLATE;
    sc->engine.L0 = 14.7;
    sc->engine.alpha = 1.0;
    sc->engine.capture = 0;
    sc->boost.kind = SJ_BOOST_NONE;
    sc->boost.fuel = 400;
    sc->boost.theta0 = 60 * SJ_DEG;
    sc->boost.thrust_ratio = 10;
    sc->boost.isp = 2200;
    sc->boost.delay = 1;
    sc->boost.ramjet_fuel = 0;
    sc->boost.guide_speed = 10;
    sc->boost.dry_mass = 0;
    sc->boost.lift = 0;
    sc->start.H = 20000;
    sc->start.V = 1000;
    sc->mode = SJ_MODE_SKIP;
    sc->schedule.n = 15;
    for (int i = 0; i < 15; i++) {
        sc->schedule.burn[i].on_s = 280.0 * i;
        sc->schedule.burn[i].off_s = 280.0 * i + 85.0;
    }
    sc->integrator.method = SJ_METHOD_DOPRI5;
    sc->integrator.dt = 0.1;
    sc->integrator.rtol = 1e-8;
    sc->integrator.atol = 1e-8;
    sc->integrator.dt_max = 0;
    sc->integrator.max_steps = 5000000;
    sc->stop.t_max = 30000;
    sc->stop.V_min = 50;
    sc->stop.theta_max = 85 * SJ_DEG;
    sc->output.dt = 1;
    sc->output.max_rows = 500000;
}

#define FINITE(field, v)                                                                   \
    do {                                                                                   \
        if (!isfinite(v)) return sj_err(err, SJ_EINVAL, field ": must be a finite number (got %g)", (v)); \
    } while (0)
#define REQUIRE(cond, field, what, v)                                                      \
    do {                                                                                   \
        FINITE(field, v);                                                                  \
        if (!(cond)) return sj_err(err, SJ_EINVAL, field ": must be " what " (got %g)", (v)); \
    } while (0)

int sj_scenario_check(const SjScenario *sc, SjErr *err)
{
    const double deg = 1.0 / SJ_DEG;
    REQUIRE(sc->vehicle.mass > 0, "vehicle.mass", "> 0", sc->vehicle.mass);
    REQUIRE(sc->vehicle.fuel >= 0, "vehicle.fuel", ">= 0", sc->vehicle.fuel);
    REQUIRE(sc->vehicle.diameter > 0, "vehicle.diameter", "> 0", sc->vehicle.diameter);
    REQUIRE(sc->vehicle.cx >= 0, "vehicle.cx", ">= 0", sc->vehicle.cx);
    REQUIRE(sc->vehicle.K >= 0, "vehicle.K", ">= 0", sc->vehicle.K);

    if ((unsigned)sc->engine.isp > SJ_ISP_CONST)
        return sj_err(err, SJ_EINVAL, "engine.isp: unknown source (%d)", (int)sc->engine.isp);
    if (sc->engine.isp == SJ_ISP_CONST)
        REQUIRE(sc->engine.isp_const > 0, "engine.isp", "> 0", sc->engine.isp_const);
    if ((unsigned)sc->engine.interp > SJ_INTERP_LINEAR)
        return sj_err(err, SJ_EINVAL, "engine.interp: unknown interpolation (%d)", (int)sc->engine.interp);
    if ((unsigned)sc->engine.envelope > SJ_ENV_CUTOFF)
        return sj_err(err, SJ_EINVAL, "engine.envelope: unknown policy (%d)", (int)sc->engine.envelope);
    REQUIRE(sc->engine.L0 > 0, "engine.L0", "> 0", sc->engine.L0);
    REQUIRE(sc->engine.alpha > 0, "engine.alpha", "> 0", sc->engine.alpha);
    REQUIRE(sc->engine.capture >= 0, "engine.capture", ">= 0 (0: the mid-section area)", sc->engine.capture);
    if (sc->engine.has_table) {
        int rc = sj_isp_table_check(&sc->engine.table, err);
        if (rc) return rc;
    }

    double fuel_total = sc->vehicle.fuel;
    if ((unsigned)sc->boost.kind > SJ_BOOST_HYBRID)
        return sj_err(err, SJ_EINVAL, "boost.kind: unknown kind (%d)", (int)sc->boost.kind);
    if (sc->boost.kind != SJ_BOOST_NONE) {
        REQUIRE(sc->boost.fuel > 0, "boost.fuel", "> 0", sc->boost.fuel);
        REQUIRE(sc->boost.theta0 > 0 && sc->boost.theta0 <= SJ_PI / 2 + 1e-12, "boost.theta0",
                "in (0, 90] deg", sc->boost.theta0 * deg);
        REQUIRE(sc->boost.thrust_ratio > 1, "boost.thrust_ratio", "> 1 (thrust must exceed the weight)",
                sc->boost.thrust_ratio);
        REQUIRE(sc->boost.isp > 0, "boost.isp", "> 0", sc->boost.isp);
        REQUIRE(sc->boost.delay >= 0, "boost.delay", ">= 0", sc->boost.delay);
        REQUIRE(sc->boost.ramjet_fuel >= 0, "boost.ramjet_fuel", ">= 0", sc->boost.ramjet_fuel);
        if (sc->boost.kind == SJ_BOOST_HYBRID && !(sc->boost.ramjet_fuel > 0))
            return sj_err(err, SJ_EINVAL, "boost.ramjet_fuel: must be > 0 for a hybrid boost (got %g)",
                          sc->boost.ramjet_fuel);
        REQUIRE(sc->boost.guide_speed > 0, "boost.guide_speed", "> 0", sc->boost.guide_speed);
        REQUIRE(sc->boost.dry_mass >= 0, "boost.dry_mass", ">= 0", sc->boost.dry_mass);
        fuel_total += sc->boost.fuel + sc->boost.dry_mass +
                      (sc->boost.kind == SJ_BOOST_HYBRID ? sc->boost.ramjet_fuel : 0);
        if (sc->mode == SJ_MODE_CRUISE)
            return sj_err(err, SJ_EINVAL,
                          "mode: cruise flies at start.H and start.V and takes no boost (boost.kind = %s)",
                          sj_boost_name(sc->boost.kind));
    }
    if (!(fuel_total < sc->vehicle.mass))
        return sj_err(err, SJ_EINVAL,
                      "vehicle.fuel: fuel (%g kg%s) must be less than vehicle.mass (%g kg)",
                      sc->vehicle.fuel, sc->boost.kind != SJ_BOOST_NONE ? " with the boost's" : "",
                      sc->vehicle.mass);

    REQUIRE(sc->start.H >= 0, "start.H", ">= 0", sc->start.H);
    if (sc->boost.kind == SJ_BOOST_NONE)
        REQUIRE(sc->start.V > 0, "start.V", "> 0", sc->start.V);
    else
        FINITE("start.V", sc->start.V);
    REQUIRE(fabs(sc->start.theta) < SJ_PI / 2, "start.theta", "in (-90, 90) deg", sc->start.theta * deg);
    FINITE("start.L", sc->start.L);
    FINITE("start.t", sc->start.t);

    if ((unsigned)sc->mode > SJ_MODE_GLIDE)
        return sj_err(err, SJ_EINVAL, "mode: unknown mode (%d)", (int)sc->mode);
    int rc = sj_schedule_check(&sc->schedule, "schedule", err);
    if (rc) return rc;

    if ((unsigned)sc->integrator.method > SJ_METHOD_DOPRI5)
        return sj_err(err, SJ_EINVAL, "integrator.method: unknown method (%d)", (int)sc->integrator.method);
    if (sc->integrator.method == SJ_METHOD_DOPRI5)
        REQUIRE(sc->integrator.dt >= 0, "integrator.dt", ">= 0 (0: automatic first step)", sc->integrator.dt);
    else
        REQUIRE(sc->integrator.dt > 0, "integrator.dt", "> 0", sc->integrator.dt);
    REQUIRE(sc->integrator.rtol > 0 && sc->integrator.rtol < 1, "integrator.rtol", "in (0, 1)",
            sc->integrator.rtol);
    REQUIRE(sc->integrator.atol > 0, "integrator.atol", "> 0", sc->integrator.atol);
    REQUIRE(sc->integrator.dt_max >= 0, "integrator.dt_max", ">= 0 (0: no limit)", sc->integrator.dt_max);
    if (sc->integrator.max_steps <= 0)
        return sj_err(err, SJ_EINVAL, "integrator.max_steps: must be > 0 (got %ld)", sc->integrator.max_steps);

    REQUIRE(sc->stop.t_max > 0, "stop.t_max", "> 0", sc->stop.t_max);
    REQUIRE(sc->stop.V_min >= 0, "stop.V_min", ">= 0", sc->stop.V_min);
    REQUIRE(sc->stop.theta_max > 0 && sc->stop.theta_max <= SJ_PI / 2 + 1e-12, "stop.theta_max",
            "in (0, 90] deg", sc->stop.theta_max * deg);
    REQUIRE(sc->output.dt >= 0, "output.dt", ">= 0 (0: no rows)", sc->output.dt);
    if (sc->output.max_rows <= 0)
        return sj_err(err, SJ_EINVAL, "output.max_rows: must be > 0 (got %ld)", sc->output.max_rows);
    return SJ_OK;
}

static const char *const mode_names[] = {"skip", "cruise", "glide"};
static const char *const method_names[] = {"rk2", "rk4", "dopri5"};
static const char *const boost_names[] = {"none", "solid", "hybrid"};
static const char *const source_names[] = {"table", "fit", "constant"};
static const char *const interp_names[] = {"cubic", "linear"};
static const char *const env_names[] = {"extrapolate", "clamp", "cutoff"};

#define NAME(arr, v) ((unsigned)(v) < sizeof arr / sizeof arr[0] ? arr[v] : "?")
const char *sj_mode_name(SjMode m) { return NAME(mode_names, m); }
const char *sj_method_name(SjMethod m) { return NAME(method_names, m); }
const char *sj_boost_name(SjBoostKind k) { return NAME(boost_names, k); }
const char *sj_isp_source_name(SjIspSource s) { return NAME(source_names, s); }
const char *sj_interp_name(SjInterp i) { return NAME(interp_names, i); }
const char *sj_envelope_name(SjEnvelope e) { return NAME(env_names, e); }

static int parse(const char *const *names, int n, const char *s)
{
    for (int i = 0; i < n; i++)
        if (strcmp(names[i], s) == 0) return i;
    return -1;
}
#define PARSE(arr, s) parse(arr, (int)(sizeof arr / sizeof arr[0]), s)
int sj_mode_parse(const char *s) { return PARSE(mode_names, s); }
int sj_method_parse(const char *s) { return PARSE(method_names, s); }
int sj_boost_parse(const char *s) { return PARSE(boost_names, s); }
int sj_interp_parse(const char *s) { return PARSE(interp_names, s); }
int sj_envelope_parse(const char *s) { return PARSE(env_names, s); }

/* The scenario schema: its rows describe SjScenario consistently (unique
 * paths, groups in one piece, members that do not overlap), the defaults
 * are valid, and every number's bounds are enforced with a message that
 * names the field; enum names parse back. */
#include <stdlib.h>
#include <string.h>

#include "earth.h"
#include "scenario.h"
#include "tap.h"

static int cmp_offset(const void *a, const void *b)
{
    const SjField *x = *(const SjField *const *)a, *y = *(const SjField *const *)b;
    return (x->offset > y->offset) - (x->offset < y->offset);
}

static void rows(void)
{
    int unique = 1, contiguous = 1, inside = 1, disjoint = 1;
    const SjField *by_offset[256];
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *f = &sj_fields[i];
        by_offset[i] = f;
        for (int j = 0; j < i; j++) {
            if (!strcmp(f->path, sj_fields[j].path)) unique = 0;
            /* a group seen before must end just before this row */
            size_t g = sj_field_group_len(f);
            if (g && sj_field_group_len(&sj_fields[j]) == g && !strncmp(f->path, sj_fields[j].path, g) &&
                j < i - 1 && strncmp(sj_fields[i - 1].path, f->path, g))
                contiguous = 0;
        }
        if (f->offset + f->size > sizeof(SjScenario) || f->size == 0) inside = 0;
    }
    qsort(by_offset, (size_t)sj_nfields, sizeof by_offset[0], cmp_offset);
    for (int i = 1; i < sj_nfields; i++)
        if (by_offset[i - 1]->offset + by_offset[i - 1]->size > by_offset[i]->offset) disjoint = 0;
    tap_ok(sj_nfields > 30 && sj_nfields < 256, "%d rows", sj_nfields);
    tap_ok(unique, "every path is unique");
    tap_ok(contiguous, "the rows of a group are contiguous");
    tap_ok(inside && disjoint, "every row's member lies inside SjScenario, no two overlap");
    tap_ok(sj_field_find("vehicle.mass") && sj_field_find("mode") && !sj_field_find("vehicle.mas") &&
               !sj_field_find("vehicle") && !strcmp(sj_field_key(sj_field_find("boost.theta0")), "theta0"),
           "rows are found by path");
}

static void defaults(void)
{
    SjScenario sc;
    SjErr err = {0};
    sj_scenario_default(&sc);
    tap_ok(sj_scenario_check(&sc, &err) == 0, "the defaults are valid: %s", err.msg);
    tap_ok(!strcmp(sc.name, "unnamed") && sc.schedule.n == 0 && sc.boost.kind == SJ_BOOST_NONE &&
               sc.vehicle.mass == 600 && sc.boost.theta0 == 60 * SJ_DEG && sc.integrator.max_steps == 5000000 &&
               sc.engine.isp == SJ_ISP_TABLE && sc.integrator.method == SJ_METHOD_DOPRI5,
           "the defaults are the schema's (unnamed, no burns, no boost, 600 kg, 60 deg)");
    int within = 1;
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *f = &sj_fields[i];
        if (f->type == SJ_FT_NUMBER && !(f->def >= f->min && f->def <= f->max) &&
            !((f->flags & SJ_FF_ZERO) && f->def == 0))
            within = 0;
    }
    tap_ok(within, "every number's default lies within its bounds (or is an allowed 0)");
    sj_scenario_fig7(&sc);
    tap_ok(sj_scenario_check(&sc, &err) == 0 && sc.schedule.n == 15 && sc.schedule.burn[14].off_s == 280 * 14 + 85 &&
               !strcmp(sc.name, "fig7"),
           "sj_scenario_fig7: the defaults with 15 burns of 85 s every 280 s");
}

/* a scenario in which every field is in use: a hybrid boost, a constant Isp */
static void all_active(SjScenario *sc)
{
    sj_scenario_default(sc);
    sc->vehicle.mass = 2000;
    sc->boost.kind = SJ_BOOST_HYBRID;
    sc->boost.ramjet_fuel = 10;
    sc->engine.isp = SJ_ISP_CONST;
}

static double *number_of(const SjField *f, SjScenario *sc)
{
    if (f->type == SJ_FT_ISP) return (double *)((char *)sc + f->aux);
    return f->type == SJ_FT_NUMBER ? sj_field_ptr(f, sc) : NULL;
}

/* each number just outside each finite bound, and NaN of either sign:
 * refused, the message starting with the field's path; NaN printed "nan" */
static void bounds(void)
{
    int named = 1, nan_ok = 1, checked = 0;
    char worst[SJ_ERRMSG_MAX + 64] = "";
    SjScenario base;
    all_active(&base);
    SjErr err = {0};
    tap_ok(sj_scenario_check(&base, &err) == 0, "a scenario with every field in use is valid: %s", err.msg);
    for (int i = 0; i < sj_nfields; i++) {
        const SjField *f = &sj_fields[i];
        SjScenario sc = base;
        double *x = number_of(f, &sc);
        if (!x) continue;
        double bad[4] = {NAN, -NAN, NAN, NAN};
        int nb = 2;
        /* just below min and just above max (by 1e-6 relative, or absolute around 0) */
        double below = f->min > 0 ? f->min * (1 - 1e-6) : f->min - 1e-6 * fmax(1, fabs(f->min));
        double above = f->max > 0 ? f->max * (1 + 1e-6) : f->max + 1e-6 * fmax(1, fabs(f->max));
        if (isfinite(f->min)) bad[nb++] = f->flags & SJ_FF_MIN_OPEN ? f->min : below;
        if (isfinite(f->max)) bad[nb++] = f->flags & SJ_FF_MAX_OPEN ? f->max : above;
        for (int k = 0; k < nb; k++) {
            *x = bad[k] * f->scale;
            memset(&err, 0, sizeof err);
            int rc = sj_scenario_check(&sc, &err);
            checked++;
            if (rc != SJ_EINVAL || strncmp(err.msg, f->path, strlen(f->path)) || err.msg[strlen(f->path)] != ':') {
                named = 0;
                snprintf(worst, sizeof worst, "%s = %g: \"%s\"", f->path, bad[k], err.msg);
            }
            if (k < 2 && (strstr(err.msg, "-nan") || !strstr(err.msg, "(got nan)"))) nan_ok = 0;
        }
    }
    tap_ok(named, "%d values outside their bounds are refused, naming the field %s", checked, worst);
    tap_ok(nan_ok, "NaN of either sign prints as \"nan\"");
}

static void names(void)
{
    int ok = 1;
    for (int m = 0; m < 3; m++) ok &= sj_mode_parse(sj_mode_name((SjMode)m)) == m;
    for (int m = 0; m < 3; m++) ok &= sj_method_parse(sj_method_name((SjMethod)m)) == m;
    for (int m = 0; m < 3; m++) ok &= sj_boost_parse(sj_boost_name((SjBoostKind)m)) == m;
    for (int m = 0; m < 2; m++) ok &= sj_interp_parse(sj_interp_name((SjInterp)m)) == m;
    for (int m = 0; m < 3; m++) ok &= sj_envelope_parse(sj_envelope_name((SjEnvelope)m)) == m;
    tap_ok(ok && !strcmp(sj_isp_source_name(SJ_ISP_CONST), "constant") && sj_mode_parse("skp") == -1 &&
               !strcmp(sj_mode_name((SjMode)7), "?"),
           "enum names parse back; unknown ones do not");
    SjScenario sc;
    sj_scenario_default(&sc);
    sc.integrator.method = (SjMethod)7;
    SjErr err = {0};
    sj_scenario_check(&sc, &err);
    tap_ok(strstr(err.msg, "integrator.method: unknown value 7 (expected rk2, rk4, dopri5 or dop853)") != NULL,
           "an unknown enum value names the choices: \"%s\"", err.msg);
}

/* rules between fields: the fuel total names the part that tips it over */
static void rules(void)
{
    SjScenario sc;
    SjErr err = {0};
    sj_scenario_default(&sc);
    sc.vehicle.mass = 1000;
    sc.boost.kind = SJ_BOOST_SOLID;
    sc.boost.fuel = 5000;
    sj_scenario_check(&sc, &err);
    tap_ok(!strncmp(err.msg, "boost.fuel: ", 12) && strstr(err.msg, "= 5360 kg") && strstr(err.msg, "(1000 kg)"),
           "boost fuel over the mass blames boost.fuel with the total: \"%s\"", err.msg);
    sc.vehicle.fuel = 1200;
    sj_scenario_check(&sc, &err);
    tap_ok(!strncmp(err.msg, "vehicle.fuel: fuel (1200 kg)", 28), "vehicle fuel alone over the mass blames it: \"%s\"",
           err.msg);
    sj_scenario_default(&sc);
    strcpy(sc.name, "two\nlines");
    sj_scenario_check(&sc, &err);
    tap_ok(strstr(err.msg, "name: must not contain control characters") != NULL, "a name with a newline: \"%s\"",
           err.msg);
}

int main(void)
{
    rows();
    defaults();
    bounds();
    names();
    rules();
    return tap_done();
}

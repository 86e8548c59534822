/* What a plan reads and writes by name: numeric scenario fields by path
 * ("vehicle.K", "start.theta" in degrees, "engine.isp" as a constant Isp),
 * looked up in the scenario schema (scenario.h); two plan-only inputs
 * ("engine.isp_scale", a factor on the whole Isp table or constant, and
 * "schedule.on" / "schedule.off", a jitter in s added to every burn's on
 * or off time, one draw per burn); and the flight summary's numeric
 * quantities by name ("range", "H_min", ...), looked up in the summary
 * schema (trajectory.h), with their units. */
#ifndef SJ_PLAN_FIELD_H
#define SJ_PLAN_FIELD_H

#include <stddef.h>

#include "scenario.h"
#include "sj_error.h"
#include "trajectory.h"

typedef enum SjInputKind {
    SJ_INPUT_FIELD,     /* a number of the scenario schema */
    SJ_INPUT_ISP_CONST, /* engine.isp as a number: a constant Isp */
    SJ_INPUT_ISP_SCALE, /* engine.isp_scale */
    SJ_INPUT_BURN_ON,   /* schedule.on */
    SJ_INPUT_BURN_OFF   /* schedule.off */
} SjInputKind;

typedef struct SjInput {
    SjInputKind kind;
    const SjField *field; /* SJ_INPUT_FIELD, SJ_INPUT_ISP_CONST: its schema row */
    const char *unit;     /* user unit: "kg", "deg", "-" */
} SjInput;

/* Looks up an input by path; SJ_ENOTFOUND naming the path (and, for a
 * known but non-numeric field, SJ_EINVAL saying so) otherwise. */
int sj_input_find(const char *path, SjInput *in, SjErr *err);

/* Checks that the input can vary base: engine.isp only when base has a
 * constant Isp (a table is scaled by engine.isp_scale). */
int sj_input_check_base(const SjInput *in, const SjScenario *base, SjErr *err);

/* The input's value in sc, user units (the nominal of a dispersion;
 * isp_scale 1, the jitters 0). */
double sj_input_get(const SjInput *in, const SjScenario *sc);

/* Sets a field input (user units). Not for the scale and the jitters,
 * which the plan applies itself. */
void sj_input_set(const SjInput *in, SjScenario *sc, double v);

/* Multiplies the Isp model of sc by f (the table, Table 1 copied when the
 * scenario has none, or the constant). */
void sj_input_scale_isp(SjScenario *sc, double f);

typedef struct SjOutput {
    int q;            /* row of the summary schema; -1: not a summary quantity */
    const char *unit; /* "" when it has none */
} SjOutput;

/* Looks up a numeric summary quantity by name ("range", "Q", "H_min", ...). */
int sj_output_find(const char *name, SjOutput *out, SjErr *err);

/* Its value in user units (angles in degrees). */
double sj_output_get(const SjOutput *out, const SjSummary *s);

/* 1 when row q of the summary schema is a number a plan can keep. */
int sj_output_is_numeric(int q);

#endif

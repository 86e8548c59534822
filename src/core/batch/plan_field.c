/* Plan inputs and outputs by name, from the scenario and summary schemas:
 * a new number in either schema is something a plan can vary or keep. */
#include "plan_field.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "earth.h"
#include "isp.h"

int sj_input_find(const char *path, SjInput *in, SjErr *err)
{
    memset(in, 0, sizeof *in);
    if (!strcmp(path, "engine.isp_scale")) {
        in->kind = SJ_INPUT_ISP_SCALE;
        in->unit = "-";
        return SJ_OK;
    }
    if (!strcmp(path, "schedule.on") || !strcmp(path, "schedule.off")) {
        in->kind = path[10] == 'n' ? SJ_INPUT_BURN_ON : SJ_INPUT_BURN_OFF;
        in->unit = "s";
        return SJ_OK;
    }
    const SjField *f = sj_field_find(path);
    /* a bank is varied as its constant (a base with a schedule is refused) */
    if (f && (f->type == SJ_FT_NUMBER || f->type == SJ_FT_ISP || f->type == SJ_FT_BANK)) {
        in->kind = f->type == SJ_FT_ISP ? SJ_INPUT_ISP_CONST : SJ_INPUT_FIELD;
        in->field = f;
        in->unit = f->unit;
        return SJ_OK;
    }
    if (f) return sj_err(err, SJ_EINVAL, "\"%s\": not a numeric field (a plan varies numbers only)", path);
    return sj_err(err, SJ_ENOTFOUND,
                  "\"%s\": unknown field path (numeric scenario fields such as \"vehicle.K\", "
                  "\"start.V\", or \"engine.isp_scale\", \"schedule.on\", \"schedule.off\")",
                  path);
}

int sj_input_check_base(const SjInput *in, const SjScenario *base, SjErr *err)
{
    if (in->kind == SJ_INPUT_ISP_CONST && base->engine.isp != SJ_ISP_CONST)
        return sj_err(err, SJ_EINVAL,
                      "\"engine.isp\": the base scenario's Isp is \"%s\", not a constant (vary "
                      "\"engine.isp_scale\" to scale it)",
                      sj_isp_source_name(base->engine.isp));
    if (in->kind == SJ_INPUT_FIELD && in->field->type == SJ_FT_BANK && base->vehicle.bank_nodes.n)
        return sj_err(err, SJ_EINVAL,
                      "\"%s\": the base scenario's bank is a schedule of %d node%s; a plan varies a constant bank",
                      in->field->path, base->vehicle.bank_nodes.n, base->vehicle.bank_nodes.n == 1 ? "" : "s");
    /* a table replaces its constant in the flight: varying the constant would change nothing */
    if (in->kind == SJ_INPUT_FIELD && ((!strcmp(in->field->path, "vehicle.cx") && base->vehicle.has_cx_table) ||
                                       (!strcmp(in->field->path, "vehicle.K") && base->vehicle.has_K_table)))
        return sj_err(err, SJ_EINVAL,
                      "\"%s\": the base scenario has a %s_table, which replaces the constant; vary the "
                      "table's values in the base instead",
                      in->field->path, in->field->path);
    return SJ_OK;
}

static double *member(const SjInput *in, SjScenario *sc)
{
    size_t off = in->kind == SJ_INPUT_ISP_CONST ? in->field->aux : in->field->offset;
    return (double *)((char *)sc + off);
}

double sj_input_get(const SjInput *in, const SjScenario *sc)
{
    switch (in->kind) {
    case SJ_INPUT_FIELD:
    case SJ_INPUT_ISP_CONST:
        return *member(in, (SjScenario *)sc) / in->field->scale;
    case SJ_INPUT_ISP_SCALE:
        return 1;
    default:
        return 0;
    }
}

void sj_input_set(const SjInput *in, SjScenario *sc, double v)
{
    if (in->kind == SJ_INPUT_FIELD || in->kind == SJ_INPUT_ISP_CONST) *member(in, sc) = v * in->field->scale;
    if (in->kind == SJ_INPUT_ISP_CONST) sc->engine.isp = SJ_ISP_CONST;
}

void sj_input_scale_isp(SjScenario *sc, double f)
{
    if (sc->engine.isp == SJ_ISP_CONST) {
        sc->engine.isp_const *= f;
        return;
    }
    if (!sc->engine.has_table) {
        sc->engine.table = *sj_isp_table1();
        sc->engine.has_table = 1;
    }
    SjIspTable *t = &sc->engine.table;
    for (int i = 0; i < t->nM; i++)
        for (int j = 0; j < t->nH; j++) t->isp[i][j] *= f;
}

int sj_output_is_numeric(int q)
{
    return q >= 0 && q < sj_summary_nfields && sj_summary_fields[q].type != SJ_SUM_NAME;
}

int sj_output_find(const char *name, SjOutput *out, SjErr *err)
{
    out->q = -1;
    out->unit = "";
    int q = sj_summary_find(name);
    if (q >= 0 && !sj_output_is_numeric(q))
        return sj_err(err, SJ_EINVAL, "\"%s\": not a numeric summary field (a plan keeps numbers only)", name);
    if (q < 0)
        return sj_err(err, SJ_ENOTFOUND,
                      "\"%s\": unknown output (summary fields such as range, H_min, Q, q_max, "
                      "fuel_used, duration, theta_max)",
                      name);
    out->q = q;
    out->unit = sj_summary_fields[q].unit;
    return SJ_OK;
}

double sj_output_get(const SjOutput *out, const SjSummary *s)
{
    double v = sj_summary_value(s, out->q);
    return sj_summary_is_angle(out->q) ? v / SJ_DEG : v;
}

#include "plan_csv.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sj_fmt_shortest(char *buf, size_t n, double v)
{
    if (isnan(v)) {
        if (n) buf[0] = 0;
        return;
    }
    if (isinf(v)) {
        snprintf(buf, n, "%s", v > 0 ? "inf" : "-inf");
        return;
    }
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return;
    }
}

typedef struct Out {
    char *buf;
    size_t n, len;
} Out;

static void put(Out *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(Out *o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    size_t room = o->len < o->n ? o->n - o->len : 0;
    int k = vsnprintf(o->buf + (room ? o->len : 0), room, fmt, ap);
    va_end(ap);
    if (k > 0) o->len += (size_t)k;
}

static void put_num(Out *o, double v)
{
    char b[40];
    sj_fmt_shortest(b, sizeof b, v);
    put(o, ",%s", b);
}

static void put_quoted(Out *o, const char *s)
{
    put(o, "\"");
    for (; *s; s++) {
        if (*s == '"') put(o, "\"\"");
        else if (*s == '\n' || *s == '\r') put(o, " ");
        else put(o, "%c", *s);
    }
    put(o, "\"");
}

size_t sj_plan_csv_header(const SjPlan *p, char *buf, size_t n)
{
    Out o = {buf, n, 0};
    put(&o, "index");
    for (int j = 0; j < p->ninput; j++) put(&o, ",%s [%s]", p->input[j].path, p->input[j].in.unit);
    for (int k = 0; k < p->noutput; k++) {
        const char *u = p->output[k].out.unit;
        if (u && *u) put(&o, ",%s [%s]", p->output[k].name, u);
        else put(&o, ",%s", p->output[k].name);
    }
    put(&o, ",status\n");
    return o.len;
}

size_t sj_plan_csv_row(const SjPlan *p, long index, const void *rec, char *buf, size_t n)
{
    Out o = {buf, n, 0};
    const SjPointHead *h = rec;
    const double *x = sj_point_x(rec);
    put(&o, "%ld", index);
    for (int j = 0; j < p->ninput + p->noutput; j++) put_num(&o, x[j]);
    if (h->failed) {
        put(&o, ",");
        put_quoted(&o, h->msg);
        put(&o, "\n");
    } else {
        put(&o, ",ok\n");
    }
    return o.len;
}

int sj_plan_csv_parse(const SjPlan *p, const char *line, size_t len, long *index, void *rec, SjErr *err)
{
    char tmp[SJ_PLAN_CSV_LINE];
    if (len >= sizeof tmp) return sj_err(err, SJ_EINVAL, "row too long (%zu bytes)", len);
    memcpy(tmp, line, len);
    tmp[len] = 0;
    if (len && tmp[len - 1] == '\n') tmp[--len] = 0;
    memset(rec, 0, sj_plan_record_size(p));
    SjPointHead *h = rec;
    double *x = (double *)(h + 1);
    char *s = tmp, *end;
    *index = strtol(s, &end, 10);
    if (end == s || *end != ',') return sj_err(err, SJ_EINVAL, "row without an index");
    s = end + 1;
    for (int j = 0; j < p->ninput + p->noutput; j++) {
        if (*s == ',') {
            x[j] = NAN;
            s++;
            continue;
        }
        x[j] = strtod(s, &end);
        if (end == s || *end != ',') return sj_err(err, SJ_EINVAL, "row %ld: column %d is not a number", *index, j + 2);
        s = end + 1;
    }
    if (!strcmp(s, "ok")) return SJ_OK;
    if (*s != '"' || len < 2 || tmp[len - 1] != '"') return sj_err(err, SJ_EINVAL, "row %ld: bad status", *index);
    h->failed = 1;
    size_t k = 0;
    for (s++; *s && k + 1 < sizeof h->msg; s++) {
        if (*s == '"') {
            if (s[1] != '"') break;
            s++;
        }
        h->msg[k++] = *s;
    }
    h->msg[k] = 0;
    return SJ_OK;
}

size_t sj_plan_csv_stats_row(const SjPlan *p, int k, const SjOutputStats *st, char *buf, size_t n)
{
    Out o = {buf, n, 0};
    const char *u = p->output[k].out.unit;
    if (u && *u) put(&o, "%s [%s]", p->output[k].name, u);
    else put(&o, "%s", p->output[k].name);
    put_num(&o, st->mean);
    put_num(&o, st->sd);
    put_num(&o, st->se);
    put_num(&o, st->min);
    for (int j = 0; j < SJ_PLAN_NPCT; j++) put_num(&o, st->pct[j]);
    put_num(&o, st->max);
    put(&o, ",%ld,%ld\n", st->n, st->failed);
    return o.len;
}

size_t sj_plan_csv_event_row(const SjPlan *p, const SjPlanStats *s, int e, char *buf, size_t n)
{
    Out o = {buf, n, 0};
    put_quoted(&o, p->event[e].text);
    put_num(&o, sj_plan_stats_event(s, e));
    put(&o, ",%ld,%ld\n", s->event_count[e], s->n - s->failed);
    return o.len;
}

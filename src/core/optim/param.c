#include "param.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Layout of x for paper and duty: nl = max(n - 2, 0) lambdas, then the n
 * durations (or fractions), then T_k when n >= 2. */
static int n_lambda(int n) { return n > 2 ? n - 2 : 0; }
static int i_dur(int n) { return n_lambda(n); }
static int i_tk(int n) { return n_lambda(n) + n; }

/* direct kinds: components per burn (gap, dur[, thr]) */
static int is_direct(const SjParam *p) { return p->kind == SJ_PARAM_DIRECT || p->kind == SJ_PARAM_DIRECT_THROTTLE; }
static int per_burn(const SjParam *p) { return p->kind == SJ_PARAM_DIRECT_THROTTLE ? 3 : 2; }

const char *sj_param_kind_name(SjParamKind kind)
{
    switch (kind) {
    case SJ_PARAM_PAPER: return "paper";
    case SJ_PARAM_DUTY: return "duty";
    case SJ_PARAM_DIRECT: return "direct";
    case SJ_PARAM_DIRECT_THROTTLE: return "direct_throttle";
    }
    return NULL;
}

int sj_param_kind_parse(const char *name, SjParamKind *kind, const char *field, SjErr *err)
{
    if (!field) field = "param";
    static const SjParamKind all[] = {SJ_PARAM_PAPER, SJ_PARAM_DUTY, SJ_PARAM_DIRECT, SJ_PARAM_DIRECT_THROTTLE};
    for (size_t i = 0; name && i < sizeof all / sizeof all[0]; i++) {
        if (strcmp(name, sj_param_kind_name(all[i])) == 0) {
            *kind = all[i];
            return SJ_OK;
        }
    }
    return sj_err(err, SJ_EINVAL, "%s: unknown parameterisation '%s' (paper, duty, direct, direct_throttle)",
                  field, name ? name : "(null)");
}

const char *sj_param_name(const SjParam *p, int i, char *buf, size_t size)
{
    int n = p->burns;
    if (i < 0 || i >= p->dim) {
        snprintf(buf, size, "x[%d]", i + 1);
    } else if (is_direct(p)) {
        static const char *const what[] = {"gap", "dur", "throttle"};
        snprintf(buf, size, "%s[%d]", what[i % per_burn(p)], i / per_burn(p) + 1);
    } else if (i < n_lambda(n)) {
        snprintf(buf, size, "lambda[%d]", i + 1);
    } else if (i < i_tk(n)) {
        snprintf(buf, size, "%s[%d]", p->kind == SJ_PARAM_PAPER ? "t" : "f", i - i_dur(n) + 1);
    } else {
        snprintf(buf, size, "T_k");
    }
    return buf;
}

int sj_param_init(SjParam *p, const SjParamSpec *spec, const char *field, SjErr *err)
{
    if (!field) field = "param";
    memset(p, 0, sizeof *p);
    if (!sj_param_kind_name(spec->kind))
        return sj_err(err, SJ_EINVAL, "%s.param: unknown parameterisation %d", field,
                      (int)spec->kind);
    int n = spec->burns;
    if (n < 1 || n > SJ_MAX_BURNS)
        return sj_err(err, SJ_EINVAL, "%s.burns: must be in 1..%d (got %d)", field,
                      SJ_MAX_BURNS, n);
    if (!(spec->horizon_s > 0) || !isfinite(spec->horizon_s))
        return sj_err(err, SJ_EINVAL, "%s.horizon: must be > 0 s and finite (got %g)", field,
                      spec->horizon_s);
    if (!(spec->burn_max_s > 0) || !isfinite(spec->burn_max_s))
        return sj_err(err, SJ_EINVAL, "%s.burn_max: must be > 0 s and finite (got %g)", field,
                      spec->burn_max_s);
    if (!(spec->burn_min_s >= 0) || !(spec->burn_min_s < spec->burn_max_s))
        return sj_err(err, SJ_EINVAL, "%s.burn_min: must be >= 0 and < burn_max %g s (got %g)",
                      field, spec->burn_max_s, spec->burn_min_s);
    if (!(spec->t0_s >= 0) || !isfinite(spec->t0_s))
        return sj_err(err, SJ_EINVAL, "%s.t0: must be >= 0 s and finite (got %g)", field,
                      spec->t0_s);
    if (!(spec->throttle_min >= 0 && spec->throttle_min <= 1))
        return sj_err(err, SJ_EINVAL, "%s.throttle_min: must be in (0, 1], 0 meaning 0.1 (got %g)", field,
                      sj_printable(spec->throttle_min));

    p->kind = spec->kind;
    p->burns = n;
    p->t0_s = spec->t0_s;
    p->horizon_s = spec->horizon_s;
    p->burn_max_s = spec->burn_max_s;
    p->burn_min_s = spec->burn_min_s > 0 ? spec->burn_min_s : spec->burn_max_s / 100;
    p->throttle_min = spec->throttle_min > 0 ? spec->throttle_min : 0.1;

    double bmin = p->burn_min_s, bmax = p->burn_max_s, h = p->horizon_s;
    if (is_direct(p)) {
        double g = fmax(2 * h / n, 2 * bmin);
        int k = per_burn(p);
        p->dim = k * n;
        for (int i = 0; i < n; i++) {
            p->lower[k * i] = i == 0 ? 0 : bmin;
            p->upper[k * i] = g;
            p->lower[k * i + 1] = bmin;
            p->upper[k * i + 1] = bmax;
            if (k == 3) p->lower[k * i + 2] = p->throttle_min, p->upper[k * i + 2] = 1;
        }
        return SJ_OK;
    }
    p->dim = i_tk(n) + (n >= 2);
    for (int i = 0; i < n_lambda(n); i++) {
        p->lower[i] = 0.2;
        p->upper[i] = 0.8;
    }
    for (int i = i_dur(n); i < i_tk(n); i++) {
        p->lower[i] = p->kind == SJ_PARAM_PAPER ? bmin : 0.05;
        p->upper[i] = p->kind == SJ_PARAM_PAPER ? bmax : 0.95;
    }
    if (n >= 2) {
        p->lower[i_tk(n)] = p->t0_s + 0.1 * h;
        p->upper[i_tk(n)] = p->t0_s + h;
    }
    return SJ_OK;
}

/* Domain of component i: the open/closed interval every x must lie in. */
static void domain(const SjParam *p, int i, double *lo, double *hi, int *lo_open, int *hi_open)
{
    int n = p->burns;
    *hi = HUGE_VAL;
    *hi_open = 0;
    if (is_direct(p)) {
        int c = i % per_burn(p);
        *lo = 0;
        *lo_open = c >= 1; /* durations and throttles > 0, gaps >= 0 */
        if (c == 2) *hi = 1; /* a throttle is at most full */
    } else if (i < n_lambda(n)) {
        *lo = 0, *hi = 1, *lo_open = *hi_open = 1;
    } else if (i < i_tk(n)) {
        *lo = 0, *lo_open = 1;
        if (p->kind == SJ_PARAM_DUTY) *hi = 1, *hi_open = 1;
    } else {
        *lo = p->t0_s, *lo_open = 1;
    }
}

static int in_domain(const SjParam *p, int i, double v)
{
    double lo, hi;
    int lo_open, hi_open;
    domain(p, i, &lo, &hi, &lo_open, &hi_open);
    if (!isfinite(v)) return 0;
    if (lo_open ? !(v > lo) : !(v >= lo)) return 0;
    if (hi_open ? !(v < hi) : !(v <= hi)) return 0;
    return 1;
}

static int domain_err(const SjParam *p, int i, const char *what, double v, SjErr *err)
{
    char name[32];
    double lo, hi;
    int lo_open, hi_open;
    domain(p, i, &lo, &hi, &lo_open, &hi_open);
    sj_param_name(p, i, name, sizeof name);
    if (isinf(hi))
        return sj_err(err, SJ_EINVAL, "%s[%d] (%s): must be finite and %s %g (got %g)", what,
                      i + 1, name, lo_open ? ">" : ">=", lo, v);
    return sj_err(err, SJ_EINVAL, "%s[%d] (%s): must be in %s%g, %g%s (got %g)", what, i + 1,
                  name, lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]", v);
}

int sj_param_check_bounds(const SjParam *p, SjErr *err)
{
    char name[32];
    for (int i = 0; i < p->dim; i++) {
        double lo = p->lower[i], hi = p->upper[i];
        sj_param_name(p, i, name, sizeof name);
        if (isnan(lo) || isnan(hi))
            return sj_err(err, SJ_EINVAL, "bounds[%d] (%s): NaN bound (got {%g, %g})", i + 1,
                          name, lo, hi);
        if (lo > hi)
            return sj_err(err, SJ_EINVAL, "bounds[%d] (%s): lower %g > upper %g", i + 1, name,
                          lo, hi);
        if (!in_domain(p, i, lo)) return domain_err(p, i, "bounds.lower", lo, err);
        if (!in_domain(p, i, hi)) return domain_err(p, i, "bounds.upper", hi, err);
    }
    return SJ_OK;
}

void sj_param_center(const SjParam *p, double *x)
{
    for (int i = 0; i < p->dim; i++) x[i] = 0.5 * (p->lower[i] + p->upper[i]);
}

static int check_x(const SjParam *p, const double *x, SjErr *err)
{
    for (int i = 0; i < p->dim; i++)
        if (!in_domain(p, i, x[i])) return domain_err(p, i, "x", x[i], err);
    return SJ_OK;
}

/* Instants of paper/duty; x already checked. */
static void instants(const SjParam *p, const double *x, double *T)
{
    int n = p->burns;
    T[0] = p->t0_s;
    if (n == 1) return;
    double tk = x[i_tk(n)];
    /* relative intervals d_1 = 1, d_{j+1} = d_j (1/lambda_j - 1); the
     * instants are T_0 plus the normalised partial sums, so they end at T_k */
    double d = 1, sum = 1;
    double cum[SJ_MAX_BURNS];
    cum[0] = 1;
    for (int j = 0; j < n - 2; j++) {
        d *= 1.0 / x[j] - 1.0;
        sum += d;
        cum[j + 1] = sum;
    }
    double span = tk - p->t0_s;
    for (int j = 1; j < n - 1; j++) T[j] = p->t0_s + span * (cum[j - 1] / sum);
    T[n - 1] = tk;
}

int sj_param_instants(const SjParam *p, const double *x, double *T, SjErr *err)
{
    int rc = check_x(p, x, err);
    if (rc < 0) return rc;
    if (is_direct(p)) {
        double t = p->t0_s;
        int k = per_burn(p);
        for (int i = 0; i < p->burns; i++) {
            t += x[k * i];
            T[i] = t;
            t += x[k * i + 1];
        }
    } else {
        instants(p, x, T);
    }
    return p->burns;
}

int sj_param_to_schedule(const SjParam *p, const double *x, SjSchedule *s, SjErr *err)
{
    int n = p->burns;
    int rc = check_x(p, x, err);
    if (rc < 0) return rc;
    s->n = n;
    if (is_direct(p)) {
        double t = p->t0_s;
        int k = per_burn(p);
        for (int i = 0; i < n; i++) {
            s->burn[i].on_s = t + x[k * i];
            s->burn[i].off_s = s->burn[i].on_s + x[k * i + 1];
            s->burn[i].throttle = k == 3 ? x[k * i + 2] : 0; /* 0: full */
            t = s->burn[i].off_s;
        }
    } else {
        double T[SJ_MAX_BURNS];
        instants(p, x, T);
        const double *dur = x + i_dur(n);
        for (int i = 0; i < n; i++) {
            double len = dur[i];
            if (p->kind == SJ_PARAM_DUTY) {
                double ref = n == 1 ? p->burn_max_s
                           : i < n - 1 ? T[i + 1] - T[i] : T[n - 1] - T[n - 2];
                len = dur[i] * ref;
            }
            double off = T[i] + len;
            /* keep the kind's promises under rounding: a burn has positive
             * length, and a duty burn ends before the next instant */
            if (!(off > T[i])) off = nextafter(T[i], HUGE_VAL);
            if (p->kind == SJ_PARAM_DUTY && i < n - 1 && !(off < T[i + 1]))
                off = nextafter(T[i + 1], -HUGE_VAL);
            s->burn[i].on_s = T[i];
            s->burn[i].off_s = off;
            s->burn[i].throttle = 0; /* full */
        }
    }
    return sj_schedule_normalize(s);
}

static double clampd(double v, double lo, double hi, int *count)
{
    if (v < lo) { (*count)++; return lo; }
    if (v > hi) { (*count)++; return hi; }
    return v;
}

int sj_param_from_schedule(const SjParam *p, const SjSchedule *s, double *x, SjErr *err)
{
    int rc = sj_schedule_check(s, "schedule", err);
    if (rc < 0) return rc;
    int n = p->burns;
    if (n < 1 || n > SJ_MAX_BURNS)
        return sj_err(err, SJ_EINVAL, "param.burns: not initialised (got %d)", n);
    if (s->n != n)
        return sj_err(err, SJ_EINVAL, "schedule: has %d burns, the parameterisation has %d",
                      s->n, n);
    int adjusted = 0;
    if (is_direct(p)) {
        double t = p->t0_s;
        int k = per_burn(p);
        for (int i = 0; i < n; i++) {
            x[k * i] = s->burn[i].on_s - t;
            x[k * i + 1] = s->burn[i].off_s - s->burn[i].on_s;
            if (k == 3) x[k * i + 2] = sj_burn_throttle(&s->burn[i]);
            t = s->burn[i].off_s;
        }
    } else {
        double T[SJ_MAX_BURNS];
        for (int i = 0; i < n; i++) T[i] = s->burn[i].on_s;
        if (T[0] != p->t0_s) {
            adjusted++;
            T[0] = p->t0_s;
            if (n >= 2 && !(T[1] > T[0]))
                return sj_err(err, SJ_EINVAL,
                              "schedule[2]: on time %g must be after the first instant T_0 = %g",
                              T[1], T[0]);
        }
        for (int j = 0; j + 2 < n; j++) {
            double r = (T[j + 2] - T[j + 1]) / (T[j + 1] - T[j]);
            x[j] = 1.0 / (1.0 + r);
        }
        for (int i = 0; i < n; i++) {
            double len = s->burn[i].off_s - s->burn[i].on_s;
            if (p->kind == SJ_PARAM_DUTY) {
                double ref = n == 1 ? p->burn_max_s
                           : i < n - 1 ? T[i + 1] - T[i] : T[n - 1] - T[n - 2];
                len /= ref;
            }
            x[i_dur(n) + i] = len;
        }
        if (n >= 2) x[i_tk(n)] = T[n - 1];
    }
    for (int i = 0; i < p->dim; i++) x[i] = clampd(x[i], p->lower[i], p->upper[i], &adjusted);
    return adjusted;
}

#include "penalty.h"

#include <math.h>
#include <string.h>

int sj_penalty_init(SjPenalty *p, int n, const SjConstraint *con, const char *field,
                    SjErr *err)
{
    if (!field) field = "constraints";
    if (n < 0 || n > SJ_MAX_CONSTRAINTS)
        return sj_err(err, SJ_EINVAL, "%s: at most %d constraints (got %d)", field,
                      SJ_MAX_CONSTRAINTS, n);
    if (n > 0 && !con)
        return sj_err(err, SJ_EINVAL, "%s: %d constraints declared but none given", field, n);
    memset(p, 0, sizeof *p);
    p->n = n;
    p->raise = 10.0;
    p->k_max = 1e12;
    for (int j = 0; j < n; j++) {
        const SjConstraint *c = &con[j];
        if (c->kind != SJ_CON_LE && c->kind != SJ_CON_EQ)
            return sj_err(err, SJ_EINVAL, "%s[%d].kind: must be 'le' or 'eq' (got %d)", field,
                          j + 1, (int)c->kind);
        if (!(c->eps > 0) || !isfinite(c->eps))
            return sj_err(err, SJ_EINVAL, "%s[%d].eps: must be > 0 and finite (got %g)", field,
                          j + 1, c->eps);
        if (!(c->k0 >= 0) || !isfinite(c->k0))
            return sj_err(err, SJ_EINVAL, "%s[%d].k0: must be >= 0 and finite, 0 meaning 1 (got %g)", field,
                          j + 1, c->k0);
        p->con[j] = *c;
        p->k[j] = c->k0 > 0 ? c->k0 : 1.0;
    }
    return SJ_OK;
}

double sj_penalty_sum(const SjPenalty *p, const double *c)
{
    double sum = 0;
    for (int j = 0; j < p->n; j++) {
        double a = c[j] / p->con[j].eps;
        if (p->con[j].kind == SJ_CON_EQ) {
            sum += p->k[j] * a * a;
        } else {
            double b = a + fabs(a); /* 2a when violated, 0 otherwise */
            sum += p->k[j] * b * b;
        }
    }
    return sum;
}

double sj_penalty_composite(const SjPenalty *p, double phi, const double *c)
{
    if (!isfinite(phi)) return HUGE_VAL;
    for (int j = 0; j < p->n; j++)
        if (!isfinite(c[j])) return HUGE_VAL;
    double phi0 = 1.0 + phi;
    double pen = sj_penalty_sum(p, c);
    double v = phi0 > 0 ? phi0 * (pen + 1.0) : phi0 + pen;
    return isfinite(v) ? v : HUGE_VAL;
}

int sj_penalty_holds(const SjPenalty *p, int j, double cj)
{
    if (!isfinite(cj)) return 0;
    if (p->con[j].kind == SJ_CON_EQ) return fabs(cj) <= p->con[j].eps;
    return cj <= p->con[j].eps;
}

int sj_penalty_feasible(const SjPenalty *p, const double *c)
{
    for (int j = 0; j < p->n; j++)
        if (!sj_penalty_holds(p, j, c[j])) return 0;
    return 1;
}

int sj_penalty_raise(SjPenalty *p, const double *c)
{
    int changed = 0;
    for (int j = 0; j < p->n; j++) {
        if (sj_penalty_holds(p, j, c[j]) || p->k[j] >= p->k_max) continue;
        double k = p->k[j] * p->raise;
        p->k[j] = k < p->k_max ? k : p->k_max;
        changed++;
    }
    return changed;
}

/* "nlopt:NAME": NLopt's derivative-free algorithms on the same composite
 * functional, bounds and budget as the adaptive method.
 *
 * NLopt minimises one fixed function, so the penalty coefficients are
 * raised between rounds: a round is one nlopt_optimize call started at the
 * best point so far; after it, coefficients of constraints that do not
 * hold at the best point are raised and another round starts. With
 * constraints, a round gets at most a third of the remaining evaluations
 * (but at least 50 (n + 1)), so the coefficients can rise within the
 * budget. A local method that converges is restarted from the best point
 * with a halved initial step; a round that brings no improvement ends the
 * run ("converged"), except for the stochastic global methods, which go on
 * with a new seed until the budget is spent. NLopt evaluates one point at
 * a time: thread index 0.
 *
 * A failed evaluation is handed to NLopt as a finite "very bad" value (the
 * worst composite seen so far plus ten times its magnitude plus 10), since
 * infinities break the model-based methods. */
#include <ctype.h>
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optim_internal.h"
#include "rng.h"

static int needs_local(nlopt_algorithm alg)
{
    return alg == NLOPT_GN_MLSL || alg == NLOPT_GN_MLSL_LDS || alg == NLOPT_LN_AUGLAG ||
           alg == NLOPT_LN_AUGLAG_EQ;
}

int sj_opt_nlopt_check(const char *name, char *canon, SjErr *err)
{
    char up[32];
    size_t len = name ? strlen(name) : 0;
    if (len == 0 || len >= sizeof up)
        return sj_err(err, SJ_EINVAL, "unknown NLopt algorithm '%s'", name ? name : "");
    for (size_t i = 0; i <= len; i++) up[i] = (char)toupper((unsigned char)name[i]);
    int alg = (int)nlopt_algorithm_from_string(up);
    if (alg < 0 || alg >= NLOPT_NUM_ALGORITHMS)
        return sj_err(err, SJ_EINVAL,
                      "unknown NLopt algorithm '%s' (derivative-free ones: LN_SBPLX, "
                      "LN_BOBYQA, LN_NELDERMEAD, LN_COBYLA, LN_PRAXIS, GN_CRS2_LM, GN_ISRES, "
                      "GN_ESCH, GN_DIRECT_L, ...)", name);
    if (strncmp(up, "GN_", 3) != 0 && strncmp(up, "LN_", 3) != 0)
        return sj_err(err, SJ_EINVAL,
                      "NLopt algorithm '%s' is not derivative-free (use a GN_ or LN_ one)",
                      name);
    if (strstr(nlopt_algorithm_name((nlopt_algorithm)alg), "NOT COMPILED"))
        return sj_err(err, SJ_EINVAL, "NLopt algorithm '%s' is not compiled into this NLopt",
                      name);
    if (canon) memcpy(canon, up, len + 1);
    return SJ_OK;
}

const char *sj_opt_nlopt_name(int i)
{
    /* the accepted ones, in NLopt's own order: the same test as the check */
    for (int alg = 0; alg < NLOPT_NUM_ALGORITHMS; alg++) {
        const char *name = nlopt_algorithm_to_string((nlopt_algorithm)alg);
        if (name && sj_opt_nlopt_check(name, NULL, NULL) == SJ_OK && i-- == 0) return name;
    }
    return NULL;
}

typedef struct NlCtx {
    SjOptRun *r;
    nlopt_opt opt;
    double *xc, *c;
    double worst;
    int have_worst;
} NlCtx;

static double fail_value(const NlCtx *k)
{
    return k->have_worst ? k->worst + 10 * fabs(k->worst) + 10 : 1e30;
}

static double nl_objective(unsigned n, const double *x, double *grad, void *data)
{
    NlCtx *k = data;
    SjOptRun *r = k->r;
    (void)grad;
    if (sj_optrun_check(r) != SJ_STOP_NONE) {
        nlopt_force_stop(k->opt);
        return fail_value(k);
    }
    memcpy(k->xc, x, n * sizeof *x);
    sj_optrun_clamp(r, k->xc);
    double obj = NAN;
    int rc = r->eval(r->ud, 0, k->xc, &obj, k->c);
    r->made++;
    double v = sj_optrun_record(r, k->xc, rc, obj, k->c);
    if (r->stop != SJ_STOP_NONE) nlopt_force_stop(k->opt);
    if (isfinite(v)) {
        if (!k->have_worst || v > k->worst) k->worst = v;
        k->have_worst = 1;
        return v;
    }
    return fail_value(k);
}

/* a round's share of the remaining evaluations */
static long round_budget(const SjOptRun *r)
{
    long left = sj_optrun_remaining(r);
    if (r->ncon <= 0) return left;
    long third = left / 3, floor_ = 50L * (r->dim + 1);
    return third > floor_ ? third : floor_ < left ? floor_ : left;
}

/* a configured optimiser for one round (and its local sub-optimiser in
 * *sub, or NULL); NULL when NLopt cannot create it */
static nlopt_opt make_round(NlCtx *k, nlopt_algorithm alg, int local, double step_frac,
                            const double *x, double *step, nlopt_opt *sub)
{
    SjOptRun *r = k->r;
    int dim = r->dim;
    long budget = round_budget(r);
    *sub = NULL;
    nlopt_opt opt = nlopt_create(alg, (unsigned)dim);
    if (!opt) return NULL;
    k->opt = opt;
    nlopt_set_lower_bounds(opt, r->lo);
    nlopt_set_upper_bounds(opt, r->hi);
    nlopt_set_min_objective(opt, nl_objective, k);
    nlopt_set_maxeval(opt, budget > 2000000000L ? 2000000000 : (int)budget);
    nlopt_set_xtol_rel(opt, 1e-10);
    for (int i = 0; i < dim; i++) step[i] = step_frac * (r->hi[i] - r->lo[i]);
    for (int i = 0; i < dim; i++)
        if (!(step[i] > 0)) step[i] = 1e-6 * (1 + fabs(x[i]));
    if (local) nlopt_set_initial_step(opt, step);
    if (needs_local(alg)) {
        *sub = nlopt_create(NLOPT_LN_SBPLX, (unsigned)dim);
        if (*sub) {
            nlopt_set_xtol_rel(*sub, 1e-8);
            nlopt_set_local_optimizer(opt, *sub);
        }
    }
    return opt;
}

/* after a round that ran: 1 to start another (penalties raised, or a
 * method that may still improve), 0 when the run has stopped or converged */
static int another_round(SjOptRun *r, const char *name, int local, double before,
                         long made_before)
{
    if (sj_optrun_check(r) != SJ_STOP_NONE) return 0;
    if (sj_optrun_raise(r) > 0) return 1;
    /* a stochastic global method may still find more from a new seed;
     * a local or deterministic one has converged when a round gives nothing */
    int rerun = !local && strncmp(name, "GN_DIRECT", 9) != 0 &&
                strncmp(name, "GN_ORIG_DIRECT", 14) != 0;
    int improved = r->have_best && (isinf(before) || r->best.val < before - 1e-12 * fabs(before));
    if ((!improved && !rerun) || r->made == made_before) {
        r->stop = SJ_STOP_CONVERGED;
        return 0;
    }
    r->restarts++;
    return 2;
}

int sj_opt_nlopt(SjOptRun *r, const double *x0, const char *name, SjErr *err)
{
    nlopt_algorithm alg = nlopt_algorithm_from_string(name);
    int dim = r->dim;
    int local = strncmp(name, "LN_", 3) == 0;
    NlCtx k = {.r = r};
    double *x = malloc((size_t)dim * sizeof *x);
    double *step = malloc((size_t)dim * sizeof *step);
    k.xc = malloc((size_t)dim * sizeof *k.xc);
    k.c = calloc((size_t)(r->ncon > 0 ? r->ncon : 1), sizeof *k.c);
    int rc = SJ_OK;
    if (!x || !step || !k.xc || !k.c) {
        rc = sj_err(err, SJ_ENOMEM, "opts: out of memory for nlopt:%s", name);
        goto done;
    }
    memcpy(x, x0, (size_t)dim * sizeof *x);
    uint64_t seed_state = r->o->seed;
    double step_frac = r->nlopt_step0 > 0 ? r->nlopt_step0 : 0.1;
    for (int go = sj_optrun_check(r) == SJ_STOP_NONE; go;) {
        nlopt_opt sub, opt = make_round(&k, alg, local, step_frac, x, step, &sub);
        if (!opt) {
            rc = sj_err(err, SJ_ENOMEM, "opts: NLopt could not create %s for %d parameters",
                        name, dim);
            goto done;
        }
        if (r->have_best) memcpy(x, r->best.x, (size_t)dim * sizeof *x);
        nlopt_srand((unsigned long)sj_splitmix64(&seed_state));
        double before = r->have_best ? r->best.val : HUGE_VAL;
        long made_before = r->made;
        double f = 0;
        nlopt_result res = nlopt_optimize(opt, x, &f);
        nlopt_destroy(opt);
        nlopt_destroy(sub);
        if (res < 0 && res != NLOPT_FORCED_STOP && res != NLOPT_ROUNDOFF_LIMITED &&
            r->made == made_before) {
            if (res == NLOPT_OUT_OF_MEMORY)
                rc = sj_err(err, SJ_ENOMEM, "opts.method: nlopt:%s ran out of memory", name);
            else
                rc = sj_err(err, SJ_EINVAL, "opts.method: nlopt:%s rejected the problem "
                            "(%s, %d parameters)", name, nlopt_result_to_string(res), dim);
            goto done;
        }
        go = another_round(r, name, local, before, made_before);
        if (go == 2) step_frac = fmax(step_frac * 0.5, 1e-6);
        if (go) go = sj_optrun_check(r) == SJ_STOP_NONE;
    }
done:
    free(x);
    free(step);
    free(k.xc);
    free(k.c);
    return rc;
}

/* The pagmo:NAME methods through sj_optimize, on problems with known optima:
 *   sphere  sum (x_i - c_i)^2, c_i = 0.3 i - 1.1, box [-5, 4]^n, minimum 0 at c;
 *   rosen   Rosenbrock, box [-2, 2]^n, minimum 0 at x = 1;
 *   plane   (x^2 + y^2 + z^2) / 100 subject to x + 2y + 3z = 14 (eps 1e-3,
 *           k0 = 1e-8: it only holds once the coefficient has been raised a
 *           few times), box [-5, 5]^3; optimum (1, 2, 3), objective 0.14;
 *   half    the sphere, but every evaluation with x_1 > 1 fails.
 * Tolerances are a few times what each algorithm reaches with seed 1.
 * Then: the same seed gives the same run whatever the thread count (islands
 * on the pool, batches on the pool), budgets are exact, progress and
 * cancel stop a run, bad options name the option. Without pagmo in the
 * build only the error that says how to build it is checked. */
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>

#include "minimize.h"
#include "tap.h"

static void bad(const SjOptOptions *o, const char *want, const char *what);

typedef struct Ctx {
    int n;
    atomic_int max_thread;
    int slow; /* busy work per evaluation, so that threads overlap */
} Ctx;

static void note_thread(Ctx *k, int thread)
{
    int m = atomic_load(&k->max_thread);
    while (thread > m && !atomic_compare_exchange_weak(&k->max_thread, &m, thread)) {
    }
}

static double shift(int i) { return 0.3 * i - 1.1; }

static int f_sphere(void *ud, int thread, const double *x, double *f, double *c)
{
    Ctx *k = ud;
    (void)c;
    note_thread(k, thread);
    volatile double spin = 0;
    for (int i = 0; i < k->slow; i++) spin += 1e-9 * i;
    double s = 0;
    for (int i = 0; i < k->n; i++) s += (x[i] - shift(i)) * (x[i] - shift(i));
    *f = s;
    return 0;
}

static int f_rosen(void *ud, int thread, const double *x, double *f, double *c)
{
    Ctx *k = ud;
    (void)thread, (void)c;
    double s = 0;
    for (int i = 0; i + 1 < k->n; i++) {
        double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
        s += 100 * a * a + b * b;
    }
    *f = s;
    return 0;
}

static int f_plane(void *ud, int thread, const double *x, double *f, double *c)
{
    (void)ud, (void)thread;
    *f = 0.01 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    c[0] = x[0] + 2 * x[1] + 3 * x[2] - 14;
    return 0;
}

static int f_half(void *ud, int thread, const double *x, double *f, double *c)
{
    if (x[0] > 1) return 1;
    return f_sphere(ud, thread, x, f, c);
}

typedef struct Row {
    const char *method;
    const char *problem;
    int dim;
    long evals;
    int islands;
    double tol_x, tol_f;
} Row;

static const Row rows[] = {
    {"pagmo:cmaes", "sphere", 10, 6000, 1, 5e-5, 1e-8},
    {"pagmo:cmaes", "rosen", 4, 20000, 1, 1e-4, 1e-8},
    {"pagmo:cmaes", "plane", 3, 8000, 1, 1e-3, 5e-5},
    {"pagmo:cmaes", "half", 5, 6000, 1, 5e-5, 1e-8},
    {"pagmo:xnes", "sphere", 10, 10000, 1, 1e-4, 1e-8},
    {"pagmo:sade", "sphere", 10, 10000, 1, 1e-3, 1e-6},
    {"pagmo:sade", "sphere", 10, 10000, 3, 1e-3, 1e-6},
    {"pagmo:de1220", "sphere", 10, 10000, 1, 1e-3, 1e-6},
    {"pagmo:de", "sphere", 5, 10000, 1, 1e-3, 1e-6},
    {"pagmo:pso", "sphere", 5, 10000, 1, 1e-3, 1e-6},
    {"pagmo:pso_gen", "sphere", 5, 10000, 1, 1e-3, 1e-6},
    {"pagmo:gaco", "sphere", 5, 10000, 1, 5e-2, 1e-3},
    {"pagmo:sga", "sphere", 5, 10000, 1, 1e-1, 1e-2},
    {"pagmo:sea", "sphere", 5, 10000, 1, 1e-1, 1e-2},
    {"pagmo:bee_colony", "sphere", 5, 10000, 1, 1e-2, 1e-4},
    {"pagmo:gwo", "sphere", 5, 10000, 1, 2e-1, 3e-2},
    {"pagmo:ihs", "sphere", 5, 10000, 1, 1e-1, 1e-2},
};

static void setup(SjOptOptions *o, const Row *row, double *lo, double *hi, SjConstraint *con)
{
    sj_opt_options_init(o);
    int plane = strcmp(row->problem, "plane") == 0;
    int n = plane ? 3 : row->dim;
    double l = strcmp(row->problem, "rosen") == 0 ? -2 : plane ? -5 : -5;
    double h = strcmp(row->problem, "rosen") == 0 ? 2 : plane ? 5 : 4;
    for (int i = 0; i < n; i++) lo[i] = l, hi[i] = h;
    o->dim = n;
    o->lower = lo;
    o->upper = hi;
    o->method = row->method;
    o->seed = 1;
    o->threads = 2;
    o->max_evals = row->evals;
    o->islands = row->islands;
    if (plane) {
        *con = (SjConstraint){SJ_CON_EQ, 1e-3, 1e-8, "x+2y+3z=14"};
        o->ncon = 1;
        o->con = con;
    }
}

static SjOptEvalFn problem_fn(const char *name)
{
    if (!strcmp(name, "rosen")) return f_rosen;
    if (!strcmp(name, "plane")) return f_plane;
    if (!strcmp(name, "half")) return f_half;
    return f_sphere;
}

static void run_row(const Row *row)
{
    SjOptOptions o;
    double lo[16], hi[16], xs[16];
    SjConstraint con;
    setup(&o, row, lo, hi, &con);
    int n = o.dim;
    for (int i = 0; i < n; i++)
        xs[i] = !strcmp(row->problem, "rosen") ? 1 : !strcmp(row->problem, "plane") ? i + 1
                                                                                  : shift(i);
    double fstar = !strcmp(row->problem, "plane") ? 0.14 : 0;
    Ctx k = {n, 0, 0};
    SjOptResult res;
    SjErr err = {0};
    int rc = sj_optimize(&o, problem_fn(row->problem), &k, &res, &err);
    if (!tap_ok(rc == SJ_OK, "%s on %s-%d runs%s%s", row->method, row->problem, n,
                rc ? ": " : "", rc ? err.msg : ""))
        return;
    double dx = 0;
    for (int i = 0; i < n; i++) dx = fmax(dx, fabs(res.x[i] - xs[i]));
    double df = fabs(res.objective - fstar);
    int ok = res.found && dx <= row->tol_x && df <= row->tol_f && res.evals <= row->evals &&
             (o.ncon == 0 || res.feasible) && !strcmp(res.method, row->method);
    tap_ok(ok, "%s on %s-%d, %d island(s): |x - x*| %.2e (tol %.0e), |f - f*| %.2e (tol %.0e), "
           "%s%ld evals, %d restarts, stop %s", row->method, row->problem, n, row->islands, dx,
           row->tol_x, df, row->tol_f, o.ncon ? (res.feasible ? "feasible, " : "INFEASIBLE, ") : "",
           res.evals, res.restarts, sj_opt_stop_name(res.stop));
    sj_opt_result_free(&res);
}

static int same_result(const SjOptResult *a, const SjOptResult *b)
{
    if (a->dim != b->dim || a->evals != b->evals || a->value != b->value ||
        a->n_history != b->n_history || a->restarts != b->restarts)
        return 0;
    for (int i = 0; i < a->dim; i++)
        if (a->x[i] != b->x[i]) return 0;
    for (long i = 0; i < a->n_history; i++)
        if (a->history[i].eval != b->history[i].eval || a->history[i].value != b->history[i].value)
            return 0;
    return 1;
}

/* the same seed whatever the thread count */
static void check_threads(const char *method, int islands)
{
    double lo[8], hi[8];
    for (int i = 0; i < 6; i++) lo[i] = -5, hi[i] = 4;
    SjOptResult res[3];
    int threads[3] = {1, 2, 3}, ok = 1, max_thread = 0;
    for (int t = 0; t < 3; t++) {
        SjOptOptions o;
        sj_opt_options_init(&o);
        o.dim = 6, o.lower = lo, o.upper = hi, o.method = method, o.seed = 7;
        o.max_evals = 1500, o.islands = islands, o.threads = threads[t];
        Ctx k = {6, 0, 20000};
        SjErr err = {0};
        if (sj_optimize(&o, f_sphere, &k, &res[t], &err) != SJ_OK) {
            tap_ok(0, "%s threads %d: %s", method, threads[t], err.msg);
            return;
        }
        if (t > 0) ok = ok && same_result(&res[0], &res[t]);
        if (t == 2) max_thread = atomic_load(&k.max_thread);
    }
    tap_ok(ok && max_thread >= 1 && max_thread < 3 && res[2].threads > 1,
           "%s, %d island(s), seed 7: threads 1, 2, 3 give the same x, value, evals (%ld) and "
           "history; 3 threads used thread indices up to %d", method, islands, res[0].evals,
           max_thread);
    for (int t = 0; t < 3; t++) sj_opt_result_free(&res[t]);
}

static int stop_at(void *ud, const SjOptProgress *p)
{
    return p->evals >= *(long *)ud;
}

static atomic_int cancel_flag;
static int cancel_at(void *ud, const SjOptProgress *p)
{
    if (p->evals >= *(long *)ud) cancel_flag = 1;
    return 0;
}

static void check_control(void)
{
    double lo[4] = {-5, -5, -5, -5}, hi[4] = {4, 4, 4, 4};
    SjOptOptions o;
    sj_opt_options_init(&o);
    o.dim = 4, o.lower = lo, o.upper = hi, o.method = "pagmo:sade", o.seed = 3;
    o.max_evals = 1234, o.islands = 3, o.threads = 2;
    Ctx k = {4, 0, 0};
    SjOptResult r;
    SjErr err = {0};
    int rc = sj_optimize(&o, f_sphere, &k, &r, &err);
    tap_ok(rc == SJ_OK && r.evals == 1234 && r.stop == SJ_STOP_EVALS,
           "budget of 1234 over 3 islands: %ld evaluations, stop %s", r.evals,
           sj_opt_stop_name(r.stop));
    sj_opt_result_free(&r);

    long at = 500;
    o.max_evals = 5000, o.progress = stop_at, o.progress_ud = &at, o.progress_every = 50;
    rc = sj_optimize(&o, f_sphere, &k, &r, &err);
    tap_ok(rc == SJ_OK && r.stop == SJ_STOP_PROGRESS && r.evals >= 500 && r.evals < 1000,
           "progress callback stops the run: stop %s after %ld evaluations",
           sj_opt_stop_name(r.stop), r.evals);
    sj_opt_result_free(&r);

    at = 300;
    cancel_flag = 0;
    o.progress = cancel_at, o.cancel = &cancel_flag;
    rc = sj_optimize(&o, f_sphere, &k, &r, &err);
    tap_ok(rc == SJ_OK && r.stop == SJ_STOP_CANCEL && r.found && r.evals < 1000,
           "cancel flag stops the run and keeps the best: stop %s after %ld evaluations",
           sj_opt_stop_name(r.stop), r.evals);
    sj_opt_result_free(&r);

    o.progress = NULL, o.cancel = NULL, o.target = 1e-3, o.islands = 1;
    o.method = "pagmo:cmaes";
    rc = sj_optimize(&o, f_sphere, &k, &r, &err);
    tap_ok(rc == SJ_OK && r.stop == SJ_STOP_TARGET && r.objective <= 1e-3,
           "target 1e-3 stops the run at %.2e after %ld evaluations", r.objective, r.evals);
    sj_opt_result_free(&r);
}

/* a polish from the global method's best, inside the same budget */
static void check_polish(void)
{
    double lo[4] = {-2, -2, -2, -2}, hi[4] = {2, 2, 2, 2};
    SjOptOptions o;
    sj_opt_options_init(&o);
    o.dim = 4, o.lower = lo, o.upper = hi, o.method = "pagmo:sade", o.seed = 1;
    o.max_evals = 4000, o.threads = 1;
    Ctx k = {4, 0, 0};
    SjOptResult a, b;
    SjErr err = {0};
    int rc = sj_optimize(&o, f_rosen, &k, &a, &err);
    o.polish = "nlopt:LN_BOBYQA";
    rc |= sj_optimize(&o, f_rosen, &k, &b, &err);
    if (!tap_ok(rc == SJ_OK, "sade with and without a polish run%s%s", rc ? ": " : "", err.msg))
        return;
    tap_ok(b.evals <= 4000 && b.polish_at == 3200 && !strcmp(b.method, "pagmo:sade+nlopt:LN_BOBYQA") &&
               b.objective < 1e-8 && b.objective < a.objective,
           "sade on rosen-4, 4000 evaluations: %.2e alone, %.2e with a BOBYQA polish from "
           "evaluation %ld (%s, %ld evaluations in all)", a.objective, b.objective, b.polish_at,
           b.method, b.evals);
    sj_opt_result_free(&a);
    sj_opt_result_free(&b);
    o.polish = "nlopt:GN_ESCH";
    bad(&o, "opts.polish: a local NLopt method", "a global method as polish");
    o.polish = "nlopt:LN_BOBYQA", o.polish_evals = 4000;
    bad(&o, "opts.polish_evals: must be in 0..3999", "a polish budget that leaves nothing");
}

static void bad(const SjOptOptions *o, const char *want, const char *what)
{
    Ctx k = {o->dim, 0, 0};
    SjOptResult r;
    SjErr err = {0};
    int rc = sj_optimize(o, f_sphere, &k, &r, &err);
    tap_ok(rc == SJ_EINVAL && strstr(err.msg, want), "%s: \"%s\"", what, err.msg);
    sj_opt_result_free(&r);
}

static void check_errors(void)
{
    double lo[2] = {-1, -1}, hi[2] = {1, 1};
    SjOptOptions o;
    sj_opt_options_init(&o);
    o.dim = 2, o.lower = lo, o.upper = hi, o.max_evals = 100;
    o.method = "pagmo:nosuch";
    bad(&o, "known: cmaes, xnes, sade", "unknown algorithm lists the known ones");
    o.method = "pagmo:cmaes", o.islands = -1;
    bad(&o, "opts.islands", "islands < 1");
    o.islands = 1, o.population = 3;
    bad(&o, "opts.population: pagmo:cmaes needs at least 5", "population below the algorithm's minimum");
    o.population = 0, o.method = "adaptive", o.islands = 2;
    bad(&o, "opts.islands: only for the pagmo", "islands with a non-pagmo method");
    o.islands = 1, o.method = "pagmo:nsga2";
    bad(&o, "multi-objective", "a multi-objective algorithm without objectives");
}

int main(void)
{
    SjErr err = {0};
    if (!sj_opt_pagmo_available()) {
        int rc = sj_opt_method_check("pagmo:cmaes", &err);
        tap_ok(rc == SJ_EINVAL && strstr(err.msg, "built without pagmo") &&
                   strstr(err.msg, "-Dpagmo=enabled"),
               "without pagmo, pagmo:cmaes says how to build it: \"%s\"", err.msg);
        return tap_done();
    }
    tap_ok(sj_opt_method_check("pagmo:CMAES", &err) == SJ_OK, "pagmo:CMAES is known (any case)");
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) run_row(&rows[i]);
    check_threads("pagmo:sade", 3);   /* islands on the pool */
    check_threads("pagmo:pso_gen", 1); /* batches on the pool */
    check_threads("pagmo:gaco", 1);
    check_control();
    check_polish();
    check_errors();
    return tap_done();
}

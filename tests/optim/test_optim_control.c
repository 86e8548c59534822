/* Run control of sj_optimize: the same seed gives bit-identical results
 * with 1 and 2 threads; each thread index is used by one evaluation at a
 * time; the progress callback is called every N evaluations and stops a
 * run keeping the best so far; the cancel flag, target, stall and time
 * budgets; failed evaluations; the history; bad options. */
#include <math.h>
#include <stdatomic.h>
#include <string.h>
#include <time.h>

#include "minimize.h"
#include "tap.h"

#define MAXT 8

typedef struct Ctx {
    int n;
    int slow;                  /* burn some time per evaluation, varying with x */
    atomic_int busy[MAXT];     /* an index used twice at once would show here */
    atomic_int clash;
    atomic_int bad_thread;
    atomic_long calls;
    long cancel_after;
    atomic_int *cancel;
    int fail_region;           /* fail when x[0] > 0.5 */
    int fail_all;
    int nan_region;            /* NaN objective when x[1] > 0.5 */
} Ctx;

static double spin(const double *x, int n)
{
    /* a data-dependent amount of work, so that with two threads the
     * evaluations finish in a different order from run to run */
    volatile double acc = 0;
    int reps = 200 + (int)(fabs(x[0]) * 2000) % 3000;
    for (int i = 0; i < reps; i++) acc += sin(acc + x[i % n]);
    return acc;
}

static int eval_rosen(void *ud, int thread, const double *x, double *f, double *c)
{
    Ctx *k = ud;
    (void)c;
    if (thread < 0 || thread >= MAXT) {
        atomic_store(&k->bad_thread, 1);
        return -1;
    }
    if (atomic_exchange(&k->busy[thread], 1) != 0) atomic_store(&k->clash, 1);
    long call = atomic_fetch_add(&k->calls, 1) + 1;
    if (k->slow) spin(x, k->n);
    int rc = 0;
    double s = 0;
    for (int i = 0; i + 1 < k->n; i++) {
        double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
        s += 100 * a * a + b * b;
    }
    *f = s;
    if (k->fail_all || (k->fail_region && x[0] > 0.5)) rc = -1;
    if (k->nan_region && x[1] > 0.5) *f = NAN;
    if (k->cancel && call >= k->cancel_after) *k->cancel = 1;
    atomic_store(&k->busy[thread], 0);
    return rc;
}

/* sphere with a constraint that moves its optimum: x_0 >= 0.5 */
static int eval_con(void *ud, int thread, const double *x, double *f, double *c)
{
    Ctx *k = ud;
    (void)thread;
    if (k->slow) spin(x, k->n);
    double s = 0;
    for (int i = 0; i < k->n; i++) s += (x[i] - 0.1 * i) * (x[i] - 0.1 * i);
    *f = s;
    c[0] = 0.5 - x[0];
    return 0;
}

static int eval_flat(void *ud, int thread, const double *x, double *f, double *c)
{
    (void)ud, (void)thread, (void)x, (void)c;
    *f = 1;
    return 0;
}

static int eval_sleepy(void *ud, int thread, const double *x, double *f, double *c)
{
    (void)ud, (void)thread, (void)c;
    struct timespec ts = {0, 1000000};
    nanosleep(&ts, NULL);
    *f = x[0] * x[0];
    return 0;
}

static void setup(SjOptOptions *o, int n, double *lo, double *hi, double l, double h)
{
    sj_opt_options_init(o);
    for (int i = 0; i < n; i++) lo[i] = l, hi[i] = h;
    o->dim = n;
    o->lower = lo;
    o->upper = hi;
    o->seed = 12345;
}

static int same_result(const SjOptResult *a, const SjOptResult *b)
{
    if (a->dim != b->dim || a->evals != b->evals || a->n_history != b->n_history ||
        a->restarts != b->restarts || a->stop != b->stop || a->failed_evals != b->failed_evals)
        return 0;
    if (memcmp(a->x, b->x, (size_t)a->dim * sizeof *a->x) != 0) return 0;
    if (memcmp(&a->value, &b->value, sizeof a->value) != 0) return 0;
    for (long i = 0; i < a->n_history; i++)
        if (a->history[i].eval != b->history[i].eval ||
            memcmp(&a->history[i].value, &b->history[i].value, sizeof(double)) != 0)
            return 0;
    for (int j = 0; j < a->ncon; j++)
        if (a->penalty_k[j] != b->penalty_k[j]) return 0;
    return 1;
}

static void test_threads(void)
{
    enum { N = 6 };
    double lo[N], hi[N];
    SjOptOptions o;
    setup(&o, N, lo, hi, -2, 2);
    o.max_evals = 3000;
    SjOptResult r1, r2, r2b;
    SjErr err = {0};
    Ctx k1 = {.n = N, .slow = 1}, k2 = {.n = N, .slow = 1}, k3 = {.n = N, .slow = 1};
    o.threads = 1;
    sj_optimize(&o, eval_rosen, &k1, &r1, &err);
    o.threads = 2;
    sj_optimize(&o, eval_rosen, &k2, &r2, &err);
    sj_optimize(&o, eval_rosen, &k3, &r2b, &err);
    tap_ok(r1.threads == 1 && r2.threads == 2, "runs used 1 and 2 threads");
    tap_ok(same_result(&r1, &r2), "adaptive, seed 12345: 1 and 2 threads give bit-identical "
           "x, value, history, evals (value %.17g, %ld history entries)", r1.value, r1.n_history);
    tap_ok(same_result(&r2, &r2b), "two runs with 2 threads are identical too");
    tap_ok(!atomic_load(&k2.clash) && !atomic_load(&k3.clash) && !atomic_load(&k2.bad_thread),
           "no thread index was used by two evaluations at once, all in 0..threads-1");
    tap_ok(atomic_load(&k2.calls) == r2.evals, "every evaluation made is counted (%ld)", r2.evals);
    sj_opt_result_free(&r2b);

    o.seed = 777;
    sj_optimize(&o, eval_rosen, &k3, &r2b, &err);
    tap_ok(!same_result(&r2, &r2b), "a different seed gives a different run");
    sj_opt_result_free(&r1);
    sj_opt_result_free(&r2);
    sj_opt_result_free(&r2b);

    /* with constraints (penalty raising), failures and a bigger batch */
    o.seed = 5;
    o.batch = 13;
    o.max_evals = 2000;
    SjConstraint con = {SJ_CON_LE, 1e-4, 1e-9, "x0>=0.5"};
    o.ncon = 1;
    o.con = &con;
    Ctx c1 = {.n = N, .slow = 1}, c2 = {.n = N, .slow = 1};
    o.threads = 1;
    sj_optimize(&o, eval_con, &c1, &r1, &err);
    o.threads = 2;
    sj_optimize(&o, eval_con, &c2, &r2, &err);
    tap_ok(same_result(&r1, &r2) && r1.penalty_k[0] > con.k0,
           "constrained, batch 13: identical with 1 and 2 threads (k raised to %g)",
           r1.penalty_k[0]);
    tap_ok(r1.feasible && fabs(r1.x[0] - 0.5) < 1e-3,
           "and the constraint holds with x0 on it (x0 = %.6f)", r1.x[0]);
    sj_opt_result_free(&r1);
    sj_opt_result_free(&r2);

    o.ncon = 0;
    o.batch = 0;
    Ctx f1 = {.n = N, .slow = 1, .fail_region = 1}, f2 = {.n = N, .slow = 1, .fail_region = 1};
    o.threads = 1;
    sj_optimize(&o, eval_rosen, &f1, &r1, &err);
    o.threads = 2;
    sj_optimize(&o, eval_rosen, &f2, &r2, &err);
    tap_ok(same_result(&r1, &r2) && r1.failed_evals > 0,
           "with failing evaluations: identical with 1 and 2 threads (%ld failed)",
           r1.failed_evals);
    sj_opt_result_free(&r1);
    sj_opt_result_free(&r2);
}

typedef struct Watch {
    long calls;
    long last_evals;
    double last_value;
    int every_ok;
    long stop_at;
    long every;
} Watch;

static int watch(void *ud, const SjOptProgress *p)
{
    Watch *w = ud;
    w->calls++;
    if (p->evals % w->every != 0) w->every_ok = 0;
    w->last_evals = p->evals;
    w->last_value = p->value;
    return w->stop_at > 0 && p->evals >= w->stop_at;
}

static void test_progress(const char *method)
{
    enum { N = 4 };
    double lo[N], hi[N];
    SjOptOptions o;
    setup(&o, N, lo, hi, -2, 2);
    o.method = method;
    o.threads = 2;
    o.max_evals = 1000;
    o.progress = watch;
    Watch w = {.every_ok = 1, .every = 100};
    o.progress_ud = &w;
    o.progress_every = 100;
    Ctx k = {.n = N};
    SjOptResult r;
    SjErr err = {0};
    sj_optimize(&o, eval_rosen, &k, &r, &err);
    tap_ok(w.calls >= 1 && w.calls <= 10 && w.every_ok,
           "%s: progress called %ld times, at multiples of 100 evaluations", method, w.calls);
    sj_opt_result_free(&r);

    Watch s = {.every_ok = 1, .every = 50, .stop_at = 300};
    o.progress_ud = &s;
    o.progress_every = 50;
    o.max_evals = 100000;
    sj_optimize(&o, eval_rosen, &k, &r, &err);
    tap_ok(r.stop == SJ_STOP_PROGRESS && s.last_evals == 300 && r.evals < 400,
           "%s: returning non-zero at 300 evaluations stops the run (stop %s, %ld evals)",
           method, sj_opt_stop_name(r.stop), r.evals);
    double f;
    eval_rosen(&k, 0, r.x, &f, NULL);
    tap_ok(r.found && r.value == s.last_value && fabs(1 + f - r.value) <= 1e-15 * r.value,
           "%s: the result is the best so far the callback saw (%.10g), and x gives it", method,
           r.value);
    sj_opt_result_free(&r);
}

static void test_stops(void)
{
    enum { N = 4 };
    double lo[N], hi[N];
    SjOptOptions o;
    SjOptResult r;
    SjErr err = {0};

    /* cancel flag set by "Ctrl-C" during the run */
    static const char *methods[] = {"adaptive", "nlopt:LN_SBPLX", "nlopt:GN_CRS2_LM"};
    for (int m = 0; m < 3; m++) {
        setup(&o, N, lo, hi, -2, 2);
        o.method = methods[m];
        o.threads = 2;
        o.max_evals = 100000;
        atomic_int cancel = 0;
        o.cancel = &cancel;
        Ctx k = {.n = N, .cancel = &cancel, .cancel_after = 500};
        int rc = sj_optimize(&o, eval_rosen, &k, &r, &err);
        tap_ok(rc == SJ_OK && r.stop == SJ_STOP_CANCEL && r.found && isfinite(r.value) &&
                   r.evals >= 500 && r.evals < 520,
               "%s: cancel flag stops after the evaluation in flight, best kept (%ld evals, "
               "value %.6g)", methods[m], r.evals, r.value);
        sj_opt_result_free(&r);
    }

    /* target */
    setup(&o, N, lo, hi, -2, 2);
    o.target = 1e-3;
    o.max_evals = 100000;
    Ctx k = {.n = N};
    sj_optimize(&o, eval_rosen, &k, &r, &err);
    tap_ok(r.stop == SJ_STOP_TARGET && r.objective <= 1e-3 && r.evals < 100000,
           "target 1e-3 reached: stop %s, objective %.3g after %ld evals",
           sj_opt_stop_name(r.stop), r.objective, r.evals);
    sj_opt_result_free(&r);

    /* stall */
    setup(&o, N, lo, hi, -2, 2);
    o.stall_evals = 200;
    o.max_evals = 100000;
    sj_optimize(&o, eval_flat, NULL, &r, &err);
    tap_ok(r.stop == SJ_STOP_STALL && r.evals >= 200 && r.evals <= 208,
           "a flat function stalls after 200 evaluations (%ld)", r.evals);
    sj_opt_result_free(&r);

    /* wall time (the reason is checked, never the duration) */
    setup(&o, 1, lo, hi, -1, 1);
    o.max_time_s = 0.05;
    o.max_evals = 1000000;
    o.threads = 2;
    sj_optimize(&o, eval_sleepy, NULL, &r, &err);
    tap_ok(r.stop == SJ_STOP_TIME && r.evals < 1000000, "a 0.05 s budget stops a 1 ms/eval run "
           "by time");
    sj_opt_result_free(&r);

    /* evals budget exactly */
    setup(&o, N, lo, hi, -2, 2);
    o.max_evals = 1001;
    sj_optimize(&o, eval_rosen, &k, &r, &err);
    tap_ok(r.stop == SJ_STOP_EVALS && r.evals == 1001, "max_evals 1001 -> exactly 1001 (%ld)",
           r.evals);
    /* history: decreasing values at increasing evaluation counts, ending at the best */
    int mono = r.n_history > 1;
    for (long i = 1; i < r.n_history; i++)
        if (!(r.history[i].eval > r.history[i - 1].eval) ||
            !(r.history[i].value < r.history[i - 1].value))
            mono = 0;
    tap_ok(mono && r.history[r.n_history - 1].value == r.value && r.history[0].eval == 1,
           "history: %ld improvements, strictly decreasing, last = result", r.n_history);
    sj_opt_result_free(&r);
}

static void test_failures(void)
{
    enum { N = 3 };
    double lo[N], hi[N];
    SjOptOptions o;
    SjOptResult r;
    SjErr err = {0};
    static const char *methods[] = {"adaptive", "nlopt:LN_BOBYQA", "nlopt:LN_NELDERMEAD",
                                    "nlopt:GN_DIRECT_L"};
    for (int m = 0; m < 4; m++) {
        setup(&o, N, lo, hi, -2, 2);
        o.method = methods[m];
        o.max_evals = 3000;
        Ctx k = {.n = N, .fail_region = 1, .nan_region = 1};
        int rc = sj_optimize(&o, eval_rosen, &k, &r, &err);
        tap_ok(rc == SJ_OK && r.found && r.x[0] <= 0.5 && r.x[1] <= 0.5 && r.failed_evals > 0 &&
                   isfinite(r.value),
               "%s: failed and NaN evaluations rank last; best x = (%.3f, %.3f, %.3f), "
               "%ld of %ld failed", methods[m], r.x[0], r.x[1], r.x[2], r.failed_evals, r.evals);
        sj_opt_result_free(&r);
    }
    setup(&o, N, lo, hi, -2, 2);
    o.max_evals = 200;
    Ctx all = {.n = N, .fail_all = 1};
    int rc = sj_optimize(&o, eval_rosen, &all, &r, &err);
    tap_ok(rc == SJ_OK && !r.found && isinf(r.value) && r.failed_evals == 200 && !r.feasible,
           "every evaluation failing: a result saying nothing was found (value inf)");
    sj_opt_result_free(&r);

    /* a parameter with equal bounds is held fixed */
    setup(&o, N, lo, hi, -2, 2);
    lo[1] = hi[1] = 0.25;
    o.max_evals = 2000;
    Ctx k = {.n = N};
    sj_optimize(&o, eval_rosen, &k, &r, &err);
    tap_ok(r.x[1] == 0.25 && r.found, "a parameter with lower = upper stays there");
    sj_opt_result_free(&r);
    for (int i = 0; i < N; i++) lo[i] = hi[i] = 0.5;
    sj_optimize(&o, eval_rosen, &k, &r, &err);
    tap_ok(r.found && r.evals == 1 && r.stop == SJ_STOP_CONVERGED && r.x[0] == 0.5,
           "every parameter fixed: one evaluation, stop 'converged'");
    sj_opt_result_free(&r);
}

static void expect_error(SjOptOptions *o, const char *what, const char *needle)
{
    SjOptResult r;
    SjErr err = {0};
    Ctx k = {.n = 2};
    int rc = sj_optimize(o, eval_rosen, &k, &r, &err);
    tap_ok(rc == SJ_EINVAL && strstr(err.msg, needle) && r.x == NULL, "%s: %s", what, err.msg);
    sj_opt_result_free(&r);
}

static void test_bad_options(void)
{
    double lo[2], hi[2];
    SjOptOptions o;
    setup(&o, 2, lo, hi, -1, 1);
    o.dim = 0;
    expect_error(&o, "0 parameters", "opts.dim: must be >= 1 parameter (got 0)");
    setup(&o, 2, lo, hi, -1, 1);
    o.method = "simplex";
    expect_error(&o, "unknown method", "unknown method 'simplex'");
    o.method = "nlopt:LN_FOO";
    expect_error(&o, "unknown NLopt algorithm", "'LN_FOO'");
    o.method = "nlopt:LD_LBFGS";
    expect_error(&o, "gradient-based NLopt algorithm", "not derivative-free");
    setup(&o, 2, lo, hi, -1, 1);
    o.max_evals = -5;
    expect_error(&o, "negative budget", "opts.evals: must be >= 0, 0 meaning 10000 (got -5)");
    setup(&o, 2, lo, hi, -1, 1);
    o.max_time_s = -1;
    expect_error(&o, "negative time", "opts.time");
    setup(&o, 2, lo, hi, -1, 1);
    lo[1] = 2;
    expect_error(&o, "bounds upside down", "opts.bounds[2]: lower 2 > upper 1");
    setup(&o, 2, lo, hi, -1, 1);
    hi[0] = NAN;
    expect_error(&o, "NaN bound", "opts.bounds[1]: NaN bound");
    setup(&o, 2, lo, hi, -1, 1);
    hi[0] = INFINITY;
    expect_error(&o, "infinite bound", "must be finite");
    setup(&o, 2, lo, hi, -1, 1);
    o.threads = -1;
    expect_error(&o, "negative threads", "opts.threads");
    setup(&o, 2, lo, hi, -1, 1);
    SjConstraint bad = {SJ_CON_LE, -1, 1, NULL};
    o.ncon = 1;
    o.con = &bad;
    expect_error(&o, "constraint eps < 0", "opts.constraints[1].eps: must be > 0");
    setup(&o, 2, lo, hi, -1, 1);
    o.lower = NULL;
    expect_error(&o, "no bounds", "opts.bounds");
    SjErr err = {0};
    tap_ok(sj_opt_method_check("nlopt:ln_sbplx", &err) == SJ_OK &&
               sj_opt_method_check("adaptive", &err) == SJ_OK &&
               sj_opt_method_check(NULL, &err) == SJ_OK,
           "method names: adaptive, NULL (default), nlopt:ln_sbplx (any case)");
    setup(&o, 2, lo, hi, -1, 1);
    o.method = "nlopt:ln_sbplx";
    o.max_evals = 50;
    SjOptResult r;
    Ctx k = {.n = 2};
    sj_optimize(&o, eval_rosen, &k, &r, &err);
    tap_ok(strcmp(r.method, "nlopt:LN_SBPLX") == 0, "result names the method canonically (%s)",
           r.method);
    sj_opt_result_free(&r);
}

int main(void)
{
    test_threads();
    test_progress("adaptive");
    test_progress("nlopt:LN_NELDERMEAD");
    test_stops();
    test_failures();
    test_bad_options();
    return tap_done();
}

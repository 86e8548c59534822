/* Every method on problems with known optima, through sj_optimize and the
 * composite functional:
 *   rosen    Rosenbrock, sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, box
 *            [-2, 2]^n, start at 0; minimum 0 at x = 1.
 *   sphere   shifted sphere, sum (x_i - c_i)^2 with c_i = 0.3 i - 1.1, box
 *            [-5, 4]^n; minimum 0 at x = c.
 *   ridge    (x - 1)^2 + (y - 2)^2 subject to x + y - 1 <= 0 (eps' 1e-6),
 *            box [-3, 3]^2; the optimum (0, 1), objective 2, lies on the
 *            constraint.
 *   plane    (x^2 + y^2 + z^2) / 100 subject to x + 2y + 3z - 14 = 0
 *            (eps 1e-3, starting coefficient k0 = 1e-8, so the constraint
 *            only holds once the coefficient has been raised about three
 *            times), box [-5, 5]^3; optimum (1, 2, 3), objective 0.14, on
 *            the constraint. Holding it to eps allows |f - f*| ~ 2e-5.
 *            The objective is kept of order 0.1, like the paper's 1/L: with
 *            the multiplicative composite (1 + Phi)(1 + P), a large penalty
 *            P acts like log P next to log(1 + Phi), so an objective that
 *            varies by orders of magnitude can hold the search at an
 *            infeasible point whatever the coefficients (x^2 + y^2 + z^2
 *            unscaled has such a point near 0.086 (1, 2, 3)).
 * Each row states its tolerance on max |x_i - x*_i| and on the objective.
 * Local methods get the 10-dimensional problems; NLopt's global methods
 * the smaller ones, with looser tolerances where they are weaker (CRS2 and
 * DIRECT-L converge tightly; ISRES and ESCH, evolution strategies with
 * default settings, only get close). Known weak spots, kept to say so:
 *   - NLopt's SBPLX does not finish 10-D Rosenbrock from 0 in 20000
 *     evaluations (it stalls near f = 2.8; the 4-D one it gets to 1e-3);
 *     COBYLA also gets the 4-D one only to ~1e-2 in x;
 *   - COBYLA and BOBYQA build linear or quadratic models that the
 *     penalty's kink at the constraint defeats: on `ridge` BOBYQA stops
 *     3e-3 above the optimum and COBYLA 0.8 above it (only checked to 1);
 *   - DIRECT-L restarts from scratch in every penalty round and ends 0.4
 *     away in x on `plane` (the valley along the plane is thin);
 *   - ESCH gets within 0.35 of Rosenbrock-2D's minimum in 20000
 *     evaluations and does not meet the plane's equality to 1e-3 (it is
 *     asked for the objective only). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "minimize.h"
#include "tap.h"

typedef struct Problem {
    const char *name;
    int dim;
    double lo, hi;
    int ncon;
    SjConstraint con;
    SjOptEvalFn fn;
    double fstar;
    void (*xstar)(int dim, double *x);
} Problem;

static int f_rosen(void *ud, int thread, const double *x, double *f, double *c)
{
    int n = *(const int *)ud;
    (void)thread, (void)c;
    double s = 0;
    for (int i = 0; i + 1 < n; i++) {
        double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
        s += 100 * a * a + b * b;
    }
    *f = s;
    return 0;
}
static void x_rosen(int n, double *x) { for (int i = 0; i < n; i++) x[i] = 1; }

static double shift(int i) { return 0.3 * i - 1.1; }
static int f_sphere(void *ud, int thread, const double *x, double *f, double *c)
{
    int n = *(const int *)ud;
    (void)thread, (void)c;
    double s = 0;
    for (int i = 0; i < n; i++) s += (x[i] - shift(i)) * (x[i] - shift(i));
    *f = s;
    return 0;
}
static void x_sphere(int n, double *x) { for (int i = 0; i < n; i++) x[i] = shift(i); }

static int f_ridge(void *ud, int thread, const double *x, double *f, double *c)
{
    (void)ud, (void)thread;
    *f = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    c[0] = x[0] + x[1] - 1;
    return 0;
}
static void x_ridge(int n, double *x) { (void)n; x[0] = 0, x[1] = 1; }

static int f_plane(void *ud, int thread, const double *x, double *f, double *c)
{
    (void)ud, (void)thread;
    *f = 0.01 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    c[0] = x[0] + 2 * x[1] + 3 * x[2] - 14;
    return 0;
}
static void x_plane(int n, double *x) { (void)n; x[0] = 1, x[1] = 2, x[2] = 3; }

static Problem problem(const char *name, int dim)
{
    if (strcmp(name, "rosen") == 0)
        return (Problem){name, dim, -2, 2, 0, {0}, f_rosen, 0, x_rosen};
    if (strcmp(name, "sphere") == 0)
        return (Problem){name, dim, -5, 4, 0, {0}, f_sphere, 0, x_sphere};
    if (strcmp(name, "ridge") == 0)
        return (Problem){name, 2, -3, 3, 1, {SJ_CON_LE, 1e-6, 1, "x+y<=1"}, f_ridge, 2, x_ridge};
    return (Problem){name, 3, -5, 5, 1, {SJ_CON_EQ, 1e-3, 1e-8, "x+2y+3z=14"}, f_plane, 0.14,
                     x_plane};
}

typedef struct Row {
    const char *method;
    const char *problem;
    int dim;
    long evals;
    double tol_x;  /* max |x_i - x*_i|; 0: not checked */
    double tol_f;  /* |objective - f*| */
    int infeasible_ok; /* the method is not asked to meet the constraint */
} Row;

/* Tolerances are a few times what each method reaches with seed 1. */
static const Row rows[] = {
    {"adaptive", "rosen", 10, 20000, 1e-4, 1e-8, 0},
    {"adaptive", "sphere", 10, 3000, 1e-6, 1e-12, 0},
    {"adaptive", "ridge", 2, 5000, 5e-3, 1e-5, 0},
    {"adaptive", "plane", 3, 5000, 1e-3, 5e-5, 0},
    {"nlopt:LN_SBPLX", "rosen", 4, 20000, 5e-3, 1e-6, 0},
    {"nlopt:LN_SBPLX", "sphere", 10, 5000, 1e-6, 1e-12, 0},
    {"nlopt:LN_SBPLX", "ridge", 2, 5000, 1e-4, 1e-6, 0},
    {"nlopt:LN_SBPLX", "plane", 3, 5000, 1e-3, 5e-5, 0},
    {"nlopt:LN_BOBYQA", "rosen", 10, 20000, 1e-4, 1e-8, 0},
    {"nlopt:LN_BOBYQA", "sphere", 10, 5000, 1e-6, 1e-12, 0},
    {"nlopt:LN_BOBYQA", "ridge", 2, 5000, 0, 1e-2, 0},
    {"nlopt:LN_BOBYQA", "plane", 3, 5000, 1e-3, 5e-5, 0},
    {"nlopt:LN_NELDERMEAD", "rosen", 10, 20000, 1e-4, 1e-8, 0},
    {"nlopt:LN_NELDERMEAD", "sphere", 10, 5000, 1e-6, 1e-12, 0},
    {"nlopt:LN_NELDERMEAD", "ridge", 2, 5000, 1e-4, 1e-6, 0},
    {"nlopt:LN_NELDERMEAD", "plane", 3, 5000, 1e-3, 5e-5, 0},
    {"nlopt:LN_COBYLA", "rosen", 4, 20000, 5e-2, 1e-4, 0},
    {"nlopt:LN_COBYLA", "sphere", 10, 5000, 1e-6, 1e-12, 0},
    {"nlopt:LN_COBYLA", "ridge", 2, 5000, 0, 1, 0},
    {"nlopt:LN_COBYLA", "plane", 3, 5000, 5e-2, 5e-5, 0},
    {"nlopt:LN_PRAXIS", "rosen", 10, 20000, 1e-4, 1e-8, 0},
    {"nlopt:LN_PRAXIS", "sphere", 10, 5000, 1e-6, 1e-12, 0},
    {"nlopt:GN_CRS2_LM", "rosen", 4, 20000, 1e-4, 1e-8, 0},
    {"nlopt:GN_CRS2_LM", "sphere", 4, 5000, 1e-5, 1e-10, 0},
    {"nlopt:GN_CRS2_LM", "ridge", 2, 5000, 1e-3, 1e-5, 0},
    {"nlopt:GN_CRS2_LM", "plane", 3, 20000, 1e-2, 5e-5, 0},
    {"nlopt:GN_DIRECT_L", "rosen", 4, 20000, 1e-4, 1e-8, 0},
    {"nlopt:GN_DIRECT_L", "sphere", 4, 5000, 1e-5, 1e-10, 0},
    {"nlopt:GN_DIRECT_L", "ridge", 2, 5000, 1e-3, 1e-5, 0},
    {"nlopt:GN_DIRECT_L", "plane", 3, 20000, 5e-1, 5e-3, 0},
    {"nlopt:GN_ISRES", "rosen", 2, 20000, 1e-4, 1e-8, 0},
    {"nlopt:GN_ISRES", "sphere", 4, 10000, 5e-2, 1e-3, 0},
    {"nlopt:GN_ISRES", "ridge", 2, 5000, 3e-1, 1e-1, 0},
    {"nlopt:GN_ISRES", "plane", 3, 20000, 5e-1, 1e-3, 0},
    {"nlopt:GN_ESCH", "rosen", 2, 20000, 1, 5e-1, 0},
    {"nlopt:GN_ESCH", "sphere", 4, 10000, 2e-1, 2e-2, 0},
    {"nlopt:GN_ESCH", "ridge", 2, 5000, 3e-1, 1e-1, 0},
    {"nlopt:GN_ESCH", "plane", 3, 20000, 0, 5e-3, 1},
};

static void run_row(const Row *row)
{
    Problem pb = problem(row->problem, row->dim);
    int n = pb.dim;
    double lo[16], hi[16], xs[16];
    for (int i = 0; i < n; i++) lo[i] = pb.lo, hi[i] = pb.hi;
    pb.xstar(n, xs);
    SjOptOptions o;
    sj_opt_options_init(&o);
    o.dim = n;
    o.lower = lo;
    o.upper = hi;
    o.method = row->method;
    o.seed = 1;
    o.threads = 2;
    o.max_evals = row->evals;
    o.ncon = pb.ncon;
    o.con = &pb.con;
    SjOptResult res;
    SjErr err = {0};
    int rc = sj_optimize(&o, pb.fn, &n, &res, &err);
    if (!tap_ok(rc == SJ_OK, "%s on %s-%d runs%s%s", row->method, row->problem, n,
                rc ? ": " : "", rc ? err.msg : ""))
        return;
    double dx = 0;
    for (int i = 0; i < n; i++) dx = fmax(dx, fabs(res.x[i] - xs[i]));
    double df = fabs(res.objective - pb.fstar);
    int ok = res.found && df <= row->tol_f && (row->tol_x == 0 || dx <= row->tol_x) &&
             res.evals <= row->evals && (pb.ncon == 0 || res.feasible || row->infeasible_ok) &&
             (pb.ncon == 0 || res.penalty_k[0] >= pb.con.k0);
    char tx[32] = "-";
    if (row->tol_x > 0) snprintf(tx, sizeof tx, "%.0e", row->tol_x);
    tap_ok(ok,
           "%s on %s-%d: |x - x*| %.2e (tol %s), |f - f*| %.2e (tol %.0e), %s, %ld evals, "
           "stop %s",
           row->method, row->problem, n, dx, tx, df, row->tol_f,
           pb.ncon ? (res.feasible ? "constraint holds" : "CONSTRAINT VIOLATED") : "unconstrained",
           res.evals, sj_opt_stop_name(res.stop));
    sj_opt_result_free(&res);
}

int main(void)
{
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) run_row(&rows[i]);
    return tap_done();
}

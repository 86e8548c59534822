/* Pareto fronts: the hypervolume (pagmo's exact algorithms) against
 * independent computations — a 2-D sweep line, and for 3-D slices along
 * the third objective, each an exact 2-D sweep — to 1e-12; the knee of a
 * known front; and multi-objective runs (pagmo:nsga2, moead, nspso) on
 * Schaffer's problem f1 = x^2, f2 = (x - 2)^2 (x in [-5, 5]), whose Pareto
 * set is x in [0, 2] and whose front dominates 40/3 of the box up to the
 * reference point (4, 4) (the integral of 4 - (sqrt(u) - 2)^2 over u in
 * [0, 4]): every front point non-dominated and in the Pareto set, the
 * hypervolume within 2 % below 40/3, and the same front for a seed
 * whatever the thread count. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "front.h"
#include "minimize.h"
#include "rng.h"
#include "tap.h"

typedef struct P2 {
    double a, b;
} P2;

static int cmp_a(const void *x, const void *y)
{
    const P2 *p = x, *q = y;
    return p->a < q->a ? -1 : p->a > q->a ? 1 : (p->b < q->b ? -1 : p->b > q->b);
}

/* area dominated by the points below ref, by a sweep along the first
 * objective: sorted by a, each point whose b improves on the best so far
 * adds the strip between its a and ref's, above its b, below that best */
static double hv2_sweep(const double *pts, int n, const double *ref)
{
    P2 *p = malloc((size_t)(n > 0 ? n : 1) * sizeof *p);
    int m = 0;
    for (int i = 0; i < n; i++)
        if (pts[2 * i] < ref[0] && pts[2 * i + 1] < ref[1]) p[m++] = (P2){pts[2 * i], pts[2 * i + 1]};
    qsort(p, (size_t)m, sizeof *p, cmp_a);
    double area = 0, bbest = ref[1];
    for (int i = 0; i < m; i++) {
        if (p[i].b >= bbest) continue;
        area += (ref[0] - p[i].a) * (bbest - p[i].b);
        bbest = p[i].b;
    }
    free(p);
    return area;
}

static int cmp_c(const void *x, const void *y)
{
    double a = ((const double *)x)[2], b = ((const double *)y)[2];
    return a < b ? -1 : a > b;
}

/* volume by slices along the third objective: between consecutive c
 * values the slice's area is the 2-D hypervolume of the points with
 * smaller c */
static double hv3_slices(const double *pts, int n, const double *ref)
{
    double *p = malloc((size_t)(n > 0 ? n : 1) * 3 * sizeof *p);
    double *q = malloc((size_t)(n > 0 ? n : 1) * 2 * sizeof *q);
    int m = 0;
    for (int i = 0; i < n; i++)
        if (pts[3 * i] < ref[0] && pts[3 * i + 1] < ref[1] && pts[3 * i + 2] < ref[2])
            memcpy(p + 3 * m++, pts + 3 * i, 3 * sizeof *p);
    qsort(p, (size_t)m, 3 * sizeof *p, cmp_c);
    double vol = 0;
    for (int i = 0; i < m; i++) {
        q[2 * i] = p[3 * i], q[2 * i + 1] = p[3 * i + 1];
        double top = i + 1 < m ? p[3 * (i + 1) + 2] : ref[2];
        vol += hv2_sweep(q, i + 1, ref) * (top - p[3 * i + 2]);
    }
    free(p);
    free(q);
    return vol;
}

static void check_hypervolume(void)
{
    SjRng g;
    sj_rng_seed(&g, 11);
    double pts[3 * 300], hv = 0, ref2[2] = {1.1, 1.3}, ref3[3] = {1.2, 1.1, 1.05};
    SjErr err = {0};
    for (int trial = 0; trial < 3; trial++) {
        int n = trial == 0 ? 7 : 300;
        /* points near the quarter circle, some dominated, some outside ref */
        for (int i = 0; i < n; i++) {
            double t = 1.5707963 * sj_rng_uniform(&g), r = 0.8 + 0.5 * sj_rng_uniform(&g);
            pts[2 * i] = r * cos(t), pts[2 * i + 1] = r * sin(t);
        }
        int rc = sj_front_hypervolume(pts, n, 2, ref2, &hv, "ref", &err);
        double want = hv2_sweep(pts, n, ref2);
        tap_ok(rc == SJ_OK && fabs(hv - want) <= 1e-12 * want,
               "2-D hypervolume of %d points: %.15g, sweep line %.15g (rel %.1e)", n, hv, want,
               fabs(hv - want) / want);
    }
    for (int trial = 0; trial < 2; trial++) {
        int n = trial == 0 ? 5 : 200;
        for (int i = 0; i < n; i++) {
            double u = sj_rng_uniform(&g), v = sj_rng_uniform(&g), w = sj_rng_uniform(&g);
            double s = 0.9 * (u + v + w) + 0.3;
            pts[3 * i] = u / s, pts[3 * i + 1] = v / s, pts[3 * i + 2] = w / s;
        }
        int rc = sj_front_hypervolume(pts, n, 3, ref3, &hv, "ref", &err);
        double want = hv3_slices(pts, n, ref3);
        tap_ok(rc == SJ_OK && fabs(hv - want) <= 1e-12 * want,
               "3-D hypervolume of %d points: %.15g, slices %.15g (rel %.1e)", n, hv, want,
               fabs(hv - want) / want);
    }
    double far[2] = {-1, -1};
    int rc = sj_front_hypervolume(pts, 10, 2, far, &hv, "opts.ref", &err);
    tap_ok(rc == SJ_EINVAL && strstr(err.msg, "opts.ref: no point of the front dominates"),
           "a reference point no point dominates: \"%s\"", err.msg);
}

static void check_knee(void)
{
    /* the convex quarter circle (1 - x)^2 + (1 - y)^2 = 1: nearest the
     * ideal (0, 0) after scaling is the point at 45 degrees; stretching
     * one objective does not move it */
    double pts[2 * 91];
    for (int i = 0; i <= 90; i++) {
        double t = i * 3.14159265358979 / 180;
        pts[2 * i] = 1 - cos(t), pts[2 * i + 1] = 1e9 * (1 - sin(t));
    }
    int k = sj_front_knee(pts, 91, 2);
    tap_ok(k == 45, "knee of a convex quarter circle at 45 degrees (got %d)", k);
}

static int f_schaffer(void *ud, int thread, const double *x, double *f, double *c)
{
    (void)ud, (void)thread, (void)c;
    f[0] = x[0] * x[0];
    f[1] = (x[0] - 2) * (x[0] - 2);
    return 0;
}

static int run_mo(const char *method, int threads, SjOptResult *res)
{
    double lo[1] = {-5}, hi[1] = {5};
    SjOptOptions o;
    sj_opt_options_init(&o);
    o.dim = 1, o.lower = lo, o.upper = hi, o.method = method, o.seed = 3;
    o.threads = threads, o.max_evals = 2500, o.nobj = 2;
    SjErr err = {0};
    int rc = sj_optimize(&o, f_schaffer, NULL, res, &err);
    if (rc < 0) tap_diag("%s: %s", method, err.msg);
    return rc;
}

static void check_run(const char *method)
{
    SjOptResult r;
    int rc = run_mo(method, 2, &r);
    if (!tap_ok(rc == SJ_OK && r.nobj == 2 && r.nfront > 10,
                "%s on Schaffer's problem: a front of %d points", method, rc ? 0 : r.nfront))
        return;
    /* the archive's extremes may lie a little outside [0, 2] when no point
     * closer to 0 or 2 was flown */
    int nondom = 1, inset = 1;
    double xmin = HUGE_VAL, xmax = -HUGE_VAL;
    for (int i = 0; i < r.nfront; i++) {
        xmin = fmin(xmin, r.front_x[i]), xmax = fmax(xmax, r.front_x[i]);
        inset = inset && r.front_x[i] >= -0.05 && r.front_x[i] <= 2.05;
        for (int j = 0; j < r.nfront; j++)
            if (j != i && sj_front_dominates(r.front_obj + 2 * j, r.front_obj + 2 * i, 2)) nondom = 0;
    }
    double ref[2] = {4, 4}, hv = 0;
    SjErr err = {0};
    sj_front_hypervolume(r.front_obj, r.nfront, 2, ref, &hv, "ref", &err);
    double want = 40.0 / 3;
    tap_ok(nondom && inset && hv <= want && hv >= 0.98 * want,
           "%s: non-dominated %d, x in [%.4f, %.4f] (Pareto set [0, 2]), hypervolume %.6f of "
           "%.6f", method, nondom, xmin, xmax, hv, want);
    sj_opt_result_free(&r);
}

static void check_threads(const char *method)
{
    SjOptResult a, b;
    if (run_mo(method, 1, &a) < 0 || run_mo(method, 3, &b) < 0) {
        tap_ok(0, "%s: runs", method);
        return;
    }
    int same = a.nfront == b.nfront && a.evals == b.evals &&
               !memcmp(a.front_x, b.front_x, (size_t)a.nfront * sizeof *a.front_x) &&
               !memcmp(a.front_obj, b.front_obj, 2 * (size_t)a.nfront * sizeof *a.front_obj);
    tap_ok(same, "%s, seed 3: 1 and 3 threads give the same front (%d points)", method, a.nfront);
    sj_opt_result_free(&a);
    sj_opt_result_free(&b);
}

int main(void)
{
    check_knee();
    if (!sj_opt_pagmo_available()) {
        double pts[2] = {0, 0}, ref[2] = {1, 1}, hv;
        SjErr err = {0};
        int rc = sj_front_hypervolume(pts, 1, 2, ref, &hv, "opts.ref", &err);
        tap_ok(rc == SJ_EINVAL && strstr(err.msg, "needs pagmo"), "without pagmo: \"%s\"", err.msg);
        return tap_done();
    }
    check_hypervolume();
    check_run("pagmo:nsga2");
    check_run("pagmo:moead");
    check_run("pagmo:nspso");
    check_threads("pagmo:nsga2");
    check_threads("pagmo:nspso");
    return tap_done();
}

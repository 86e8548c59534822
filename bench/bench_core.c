/* Core benchmark: one trajectory on one core, key=value lines (never a
 * test). Cases: the Fig. 7 skip flight with its cubic table, the same
 * schedule replayed on the bilinear table clamped at its edges, the Fig. 5
 * glide and the Fig. 6 cruise.
 *
 *   bench_core            per method and tolerance: time per flight, range
 *                         error against a tight reference, steps and
 *                         right-hand side calls, and where they went
 *   bench_core sweep      per case and method, the fastest tolerance that
 *                         reaches range errors of 2e-5 and 1e-6 (scripts/bench peer)
 *
 * SJ_BENCH_S sets the seconds spent timing each configuration (default 0.5). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dynamics.h"
#include "earth.h"
#include "flight.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void fig7(SjScenario *sc)
{
    sj_scenario_fig7(sc); /* H0 20 km, V0 1000 m/s, 600 kg, 360 kg fuel, K 3.5, 15 x 85 s every 280 s */
    strcpy(sc->name, "fig7");
}

static void replay(SjScenario *sc)
{
    fig7(sc);
    strcpy(sc->name, "replay");
    sc->engine.interp = SJ_INTERP_LINEAR;
    sc->engine.envelope = SJ_ENV_CLAMP;
}

static void fig5(SjScenario *sc)
{
    fig7(sc);
    strcpy(sc->name, "fig5_glide");
    sc->mode = SJ_MODE_GLIDE;
    sc->vehicle.fuel = 0;
    sc->start.V = 1500;
}

static void fig6(SjScenario *sc)
{
    fig7(sc);
    strcpy(sc->name, "fig6_cruise");
    sc->mode = SJ_MODE_CRUISE;
    sc->start.V = 1500;
}

typedef void (*Case)(SjScenario *);
static const Case cases[] = {fig7, replay, fig5, fig6};
enum { NCASES = sizeof cases / sizeof cases[0] };

static double budget_s(void)
{
    const char *e = getenv("SJ_BENCH_S");
    double b = e ? atof(e) : 0.5;
    return b > 0 ? b : 0.5;
}

/* Nanoseconds per right-hand side call at states along a skip. */
static double ns_per_rhs(void)
{
    SjIspModel isp;
    sj_isp_init(&isp, NULL, SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE, 0, NULL);
    SjDynamics d = {0};
    double S = SJ_PI * 0.25 * 0.25;
    d.aero = (SjAero){S, 0.3, 3.5, NULL, NULL, 0};
    d.ramjet = sj_ramjet_make(&isp, S, 1.0, 14.7);
    d.engine = SJ_ENG_RAMJET;
    d.throttle = 1;
    d.lift_on = 1;
    d.cache = sj_dyn_cache_new();
    double y[SJ_NY] = {0, 20000, 1000, 0.01, 500, 0}, dy[SJ_NY], acc = 0;
    long n = 2000000;
    double t0 = now();
    for (long i = 0; i < n; i++) {
        y[SJ_Y_H] = 20000 + (double)(i & 1023) * 20;
        sj_dyn_rhs(0, y, dy, &d);
        acc += dy[SJ_Y_V];
    }
    double t = now() - t0;
    sj_dyn_cache_free(d.cache);
    if (acc == 42) puts("");
    return t / (double)n * 1e9;
}

/* Microseconds per flight of sc, timed for the budget. */
static double time_flight(const SjScenario *sc, SjTrajectory *tr)
{
    double budget = budget_s(), t0 = now(), el;
    int reps = 0;
    do {
        sj_simulate(sc, NULL, tr, NULL);
        reps++;
        el = now() - t0;
    } while (el < budget);
    return el / reps * 1e6;
}

static double reference_range(Case c, SjTrajectory *tr)
{
    SjScenario ref;
    c(&ref);
    ref.output.dt = 0;
    ref.integrator.method = SJ_METHOD_DOP853;
    ref.integrator.rtol = ref.integrator.atol = 1e-13;
    sj_simulate(&ref, NULL, tr, NULL);
    return tr->sum.range;
}

static void print_work(const SjTrajectory *tr)
{
    const SjFlightWork *w = &tr->cost;
    const SjOdeStats *o = &w->ode;
    printf(" rejected=%ld rhs_steps=%ld rhs_rejected=%ld rhs_restart=%ld rhs_first=%ld rhs_roots=%ld rhs_cut=%ld rhs_dense=%ld"
           " steps_control=%ld steps_hmax=%ld steps_landing=%ld steps_root=%ld steps_cut=%ld steps_envelope=%ld"
           " steps_output=0 forces_rows=%ld air_events=%ld",
           o->rejected, o->rhs_steps, o->rhs_rejected, o->rhs_restart, o->rhs_first, o->rhs_roots, o->rhs_cut, o->rhs_dense,
           o->steps_control, o->steps_hmax, o->steps_landing, o->steps_root, o->steps_cut, w->steps_envelope,
           w->forces_rows, w->air_events);
}

typedef struct Run {
    SjMethod m;
    double dt, tol;
} Run;

static void method_name(const Run *r, char *buf, size_t n)
{
    if (r->tol > 0) snprintf(buf, n, "%s rtol=%g", sj_method_name(r->m), r->tol);
    else snprintf(buf, n, "%s dt=%g", sj_method_name(r->m), r->dt);
}

static void table(SjTrajectory *tr)
{
    double nsr = ns_per_rhs();
    printf("bench=core case=rhs ns_per_rhs=%.1f\n", nsr);
    static const Run runs[] = {
        {SJ_METHOD_RK2, 0.1, 0}, {SJ_METHOD_RK4, 0.5, 0}, {SJ_METHOD_DOPRI5, 0, 1e-5},
        {SJ_METHOD_DOPRI5, 0, 1e-6}, {SJ_METHOD_DOPRI5, 0, 1e-8}, {SJ_METHOD_DOP853, 0, 1e-6},
        {SJ_METHOD_DOP853, 0, 1e-8},
    };
    for (int c = 0; c < NCASES; c++) {
        double Lref = reference_range(cases[c], tr);
        for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++) {
            SjScenario sc;
            cases[c](&sc);
            sc.output.dt = 0;
            sc.integrator.method = runs[r].m;
            sc.integrator.dt = runs[r].dt;
            if (runs[r].tol > 0) sc.integrator.rtol = sc.integrator.atol = runs[r].tol;
            double us = time_flight(&sc, tr);
            char m[48];
            method_name(&runs[r], m, sizeof m);
            double L = tr->sum.range;
            printf("bench=core case=%s method=\"%s\" us_per_traj=%.1f traj_per_s=%.0f range_km=%.3f "
                   "range_rel_err=%.2e steps=%ld rhs_per_traj=%ld",
                   sc.name, m, us, 1e6 / us, L / 1e3, fabs(L - Lref) / Lref, tr->sum.steps, tr->sum.rhs_evals);
            print_work(tr);
            printf("\n");
            fflush(stdout);
        }
    }
}

/* For each case and adaptive method, the loosest tolerance of a sweep
 * whose range error stays within each target, and its time. */
static void sweep(SjTrajectory *tr)
{
    static const double targets[] = {2e-5, 1e-6};
    static const SjMethod methods[] = {SJ_METHOD_DOPRI5, SJ_METHOD_DOP853};
    for (int c = 0; c < NCASES; c++) {
        double Lref = reference_range(cases[c], tr);
        for (size_t m = 0; m < sizeof methods / sizeof methods[0]; m++)
            for (int k = 0; k < 2; k++) {
                /* tolerances from loose to tight in quarter decades: the first
                 * whose error and every tighter one's meet the target */
                double best_tol = NAN;
                for (double e10 = -3; e10 >= -11; e10 -= 0.25) {
                    SjScenario sc;
                    cases[c](&sc);
                    sc.output.dt = 0;
                    sc.integrator.method = methods[m];
                    sc.integrator.rtol = sc.integrator.atol = pow(10, e10);
                    sj_simulate(&sc, NULL, tr, NULL);
                    double err = fabs(tr->sum.range - Lref) / Lref;
                    if (err <= targets[k]) {
                        if (!isfinite(best_tol)) best_tol = sc.integrator.rtol;
                    } else {
                        best_tol = NAN;
                    }
                }
                SjScenario sc;
                cases[c](&sc);
                sc.output.dt = 0;
                sc.integrator.method = methods[m];
                double us = NAN, err = NAN;
                if (isfinite(best_tol)) {
                    sc.integrator.rtol = sc.integrator.atol = best_tol;
                    us = time_flight(&sc, tr);
                    err = fabs(tr->sum.range - Lref) / Lref;
                }
                printf("bench=sweep code=skipjet case=%s method=%s target=%g tol=%.3g us_per_traj=%.1f "
                       "range_rel_err=%.2e steps=%ld rhs_per_traj=%ld\n",
                       sc.name, sj_method_name(methods[m]), targets[k], best_tol, us, err, tr->sum.steps,
                       tr->sum.rhs_evals);
                fflush(stdout);
            }
    }
}

int main(int argc, char **argv)
{
    SjTrajectory tr;
    sj_traj_init(&tr);
    if (argc > 1 && strcmp(argv[1], "sweep") == 0) sweep(&tr);
    else table(&tr);
    sj_traj_free(&tr);
    return 0;
}

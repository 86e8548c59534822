/* Core benchmark: trajectories per second and accuracy for the Fig. 5
 * glide and the Fig. 7 skip flight, one line of key=value pairs per case.
 * Run by scripts/bench; never a test. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "dynamics.h"
#include "earth.h"
#include "flight.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void fig5(SjScenario *sc)
{
    sj_scenario_fig7(sc);
    strcpy(sc->name, "fig5_glide");
    sc->mode = SJ_MODE_GLIDE;
    sc->vehicle.fuel = 0;
    sc->start.V = 1500;
}

static void fig7(SjScenario *sc)
{
    sj_scenario_fig7(sc); /* H0 20 km, V0 1000 m/s, 600 kg, 360 kg fuel, K 3.5, 15 x 85 s every 280 s */
    strcpy(sc->name, "fig7_skip");
}

static double ns_per_rhs(void)
{
    SjScenario sc;
    fig7(&sc);
    SjIspModel isp;
    sj_isp_init(&isp, NULL, SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE, 0, NULL);
    SjDynamics d = {0};
    double S = SJ_PI * 0.25 * 0.25;
    d.aero = (SjAero){S, 0.3, 3.5};
    d.ramjet = (SjRamjet){&isp, S, 1.0, 14.7};
    d.engine = SJ_ENG_RAMJET;
    d.throttle = 1;
    d.lift_on = 1;
    double y[SJ_NY] = {0, 20000, 1000, 0.01, 500, 0}, dy[SJ_NY], acc = 0;
    long n = 2000000;
    double t0 = now();
    for (long i = 0; i < n; i++) {
        y[SJ_Y_H] = 20000 + (double)(i & 1023) * 20;
        sj_dyn_rhs(0, y, dy, &d);
        acc += dy[SJ_Y_V];
    }
    double t = now() - t0;
    if (acc == 42) puts("");
    return t / n * 1e9;
}

int main(void)
{
    SjTrajectory tr;
    sj_traj_init(&tr);
    double nsr = ns_per_rhs();
    void (*cases[2])(SjScenario *) = {fig5, fig7};
    for (int c = 0; c < 2; c++) {
        SjScenario ref;
        cases[c](&ref);
        ref.output.dt = 0;
        ref.integrator.rtol = ref.integrator.atol = 1e-12;
        sj_simulate(&ref, NULL, &tr, NULL);
        double Lref = tr.sum.range;
        struct { SjMethod m; double dt, tol; } runs[] = {
            {SJ_METHOD_RK2, 0.1, 0}, {SJ_METHOD_RK4, 0.5, 0}, {SJ_METHOD_DOPRI5, 0, 1e-6},
            {SJ_METHOD_DOPRI5, 0, 1e-8}, {SJ_METHOD_DOPRI5, 0, 1e-5},
        };
        for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++) {
            SjScenario sc = ref;
            sc.integrator.method = runs[r].m;
            sc.integrator.dt = runs[r].dt;
            if (runs[r].tol > 0) sc.integrator.rtol = sc.integrator.atol = runs[r].tol;
            sj_simulate(&sc, NULL, &tr, NULL);
            double L = tr.sum.range;
            long rhs = tr.sum.rhs_evals, steps = tr.sum.steps;
            int reps = 0;
            double t0 = now(), el;
            do {
                sj_simulate(&sc, NULL, &tr, NULL);
                reps++;
                el = now() - t0;
            } while (el < 1.0);
            double us = el / reps * 1e6;
            char m[48];
            if (runs[r].m == SJ_METHOD_DOPRI5)
                snprintf(m, sizeof m, "dopri5 rtol=%g", runs[r].tol);
            else
                snprintf(m, sizeof m, "%s dt=%g", sj_method_name(runs[r].m), runs[r].dt);
            printf("case=%s method=\"%s\" us_per_traj=%.1f traj_per_s=%.0f range_km=%.3f "
                   "range_rel_err=%.2e steps=%ld rhs_per_traj=%ld ns_per_rhs=%.1f\n",
                   ref.name, m, us, 1e6 / us, L / 1e3, fabs(L - Lref) / Lref, steps, rhs, nsr);
            fflush(stdout);
        }
    }
    sj_traj_free(&tr);
    return 0;
}

/* The cutoff policy at the Isp table's top Mach number: Fig. 7's burns
 * push the vehicle past M = 6 and, unpowered outside the table, it slows
 * back at once. The flight slides along the edge (Filippov's solution:
 * the share of full throttle that holds M there) instead of switching the
 * engine off and on at every step (922 164 steps at rtol 1e-8 before).
 * Checked: the work is bounded; the range converges to the DOP853 rtol
 * 1e-12 flight; the rows hold M = 6 at part throttle with P = Isp(6, H) G,
 * never thrust outside the table, and the mass lost along a slide is the
 * integral of its fuel flow. */
#include <math.h>
#include <string.h>

#include "earth.h"
#include "isp.h"
#include "run_flight.h"

static void cutoff_fig7(SjScenario *sc, SjMethod m, double tol)
{
    sj_scenario_fig7(sc);
    sc->engine.envelope = SJ_ENV_CUTOFF;
    sc->output.dt = 0;
    sc->integrator.method = m;
    sc->integrator.rtol = sc->integrator.atol = tol;
    sc->integrator.max_steps = 200000; /* the chatter took millions: stop it early */
}

static double reference_range(void)
{
    SjScenario sc;
    cutoff_fig7(&sc, SJ_METHOD_DOP853, 1e-12);
    int rc = run(&sc);
    tap_ok(rc == 0 && tr.sum.end_reason == SJ_END_GROUND,
           "reference (DOP853 rtol 1e-12) lands: %ld steps, range %.10g km", tr.sum.steps, tr.sum.range / 1e3);
    return tr.sum.range;
}

static void work_and_range(double ref)
{
    static const double tols[] = {1e-6, 1e-8, 1e-10};
    static const double bound[] = {1e-5, 1e-6, 1e-8};
    for (int i = 0; i < 3; i++) {
        SjScenario sc;
        cutoff_fig7(&sc, SJ_METHOD_DOPRI5, tols[i]);
        int rc = run(&sc);
        double err = fabs(tr.sum.range - ref) / ref;
        tap_ok(rc == 0 && tr.sum.end_reason == SJ_END_GROUND && tr.sum.steps < 5000 && tr.sum.rhs_evals < 40000,
               "dopri5 rtol %g: %ld steps, %ld RHS calls (bounds 5000, 40000)", tols[i], tr.sum.steps,
               tr.sum.rhs_evals);
        tap_ok(err <= bound[i], "dopri5 rtol %g: range %.10g km, %.2e from the reference (bound %g)", tols[i],
               tr.sum.range / 1e3, err, bound[i]);
    }
}

/* the rows of the engine's burns against the table's edge */
static void rows_on_the_edge(void)
{
    SjScenario sc;
    cutoff_fig7(&sc, SJ_METHOD_DOPRI5, 1e-10);
    sc.output.dt = 0.5;
    if (run(&sc)) {
        tap_ok(0, "rows flight");
        return;
    }
    SjIspModel isp;
    sj_isp_init(&isp, NULL, SJ_ISP_TABLE, sc.engine.interp, SJ_ENV_CUTOFF, 0, NULL);
    const double M_top = isp.tab.M[isp.tab.nM - 1];
    const double S = SJ_PI * sc.vehicle.diameter * sc.vehicle.diameter / 4;
    const double A = sc.engine.capture > 0 ? sc.engine.capture : S;
    double *const *c = tr.col;
    int held = 0, outside = 0, over = 0;
    double worst_P = 0, lost = 0, burnt = 0;
    for (size_t i = 0; i < tr.n; i++) {
        if (c[SJ_COL_ENGINE][i] != 1) continue;
        double full = c[SJ_COL_RHO][i] * c[SJ_COL_V][i] * A / (sc.engine.alpha * sc.engine.L0);
        double M = c[SJ_COL_MACH][i], G = c[SJ_COL_G][i];
        outside += M > M_top * (1 + 1e-9) && c[SJ_COL_P][i] > 0;
        over += G > full * (1 + 1e-12);
        if (!(fabs(M - M_top) <= 1e-7 && G > 0 && G < full * (1 - 1e-9))) continue;
        held++;
        double P = sj_isp_eval(&isp, M_top, c[SJ_COL_H][i], NULL) * G;
        worst_P = fmax(worst_P, fabs(c[SJ_COL_P][i] / P - 1));
        /* the mass lost between two held rows 0.5 s apart: the trapezoid of G */
        if (i > 0 && c[SJ_COL_T][i] - c[SJ_COL_T][i - 1] == 0.5 && fabs(c[SJ_COL_MACH][i - 1] - M_top) <= 1e-7 &&
            c[SJ_COL_G][i - 1] > 0) {
            lost += c[SJ_COL_M][i - 1] - c[SJ_COL_M][i];
            burnt += 0.25 * (G + c[SJ_COL_G][i - 1]);
        }
    }
    tap_ok(held > 40, "%d rows held at M = %g at part throttle", held, M_top);
    tap_ok(outside == 0, "no thrust beyond M = %g (%d rows)", M_top, outside);
    tap_ok(over == 0, "no fuel flow above full throttle's (%d rows)", over);
    tap_ok(worst_P < 1e-12, "held rows: P = Isp(M = %g, H) G (worst %.2g)", M_top, worst_P);
    tap_ok(burnt > 0 && fabs(lost / burnt - 1) < 1e-4, "mass lost along the slides %.6g kg, the flow's integral %.6g kg",
           lost, burnt);
}

int main(void)
{
    sj_traj_init(&tr);
    double ref = reference_range();
    work_and_range(ref);
    rows_on_the_edge();
    sj_traj_free(&tr);
    return tap_done();
}

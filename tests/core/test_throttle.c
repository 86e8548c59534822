/* Throttle per burn: full throttle given is the paper's on/off bit for bit;
 * a burn at throttle tau burns tau times the full flow rho V A_c/(alpha L0)
 * at every row and the thrust Isp times that; the mass lost is the
 * integral of the flow; a bad throttle is refused naming the burn. */
#include <string.h>

#include "earth.h"
#include "run_flight.h"

static void full_is_paper(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    run(&sc);
    SjSummary a = tr.sum;
    for (int i = 0; i < sc.schedule.n; i++) sc.schedule.burn[i].throttle = 1;
    run(&sc);
    tap_ok(a.range == tr.sum.range && a.steps == tr.sum.steps && a.Q == tr.sum.Q,
           "throttle 1 on every burn is the paper's flight (range %.17g)", tr.sum.range);
}

/* two burns, the second at 0.4 and the constant Isp: at every row of a
 * burn G = tau rho V S / (alpha L0) and P = Isp G */
static void flow_and_thrust(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.engine.isp = SJ_ISP_CONST;
    sc.engine.isp_const = 11000;
    sc.schedule.n = 2;
    sc.schedule.burn[0] = (SjBurn){.on_s = 0, .off_s = 60};
    sc.schedule.burn[1] = (SjBurn){.on_s = 300, .off_s = 400, .throttle = 0.4};
    sc.output.dt = 0.5;
    /* rows are the steps' cubic interpolants: short, accurate steps give
     * rows that follow the flight beyond the comparison's 1e-9 */
    sc.integrator.dt_max = 1;
    sc.integrator.rtol = sc.integrator.atol = 1e-12;
    tap_ok(run(&sc) == 0 && tr.sum.burns == 2, "two burns fly");
    double S = SJ_PI * 0.25 / 4, worst[2] = {0, 0};
    int rows[2] = {0, 0};
    for (size_t i = 0; i < tr.n; i++) {
        double t = tr.col[SJ_COL_T][i];
        if (tr.col[SJ_COL_ENGINE][i] != 1) continue;
        int b = t < 200 ? 0 : 1;
        double tau = b ? 0.4 : 1.0;
        double full = tr.col[SJ_COL_RHO][i] * tr.col[SJ_COL_V][i] * S / (sc.engine.alpha * sc.engine.L0);
        double eG = fabs(tr.col[SJ_COL_G][i] / (tau * full) - 1);
        double eP = fabs(tr.col[SJ_COL_P][i] / (11000 * tr.col[SJ_COL_G][i]) - 1);
        worst[b] = fmax(worst[b], fmax(eG, eP));
        rows[b]++;
    }
    tap_ok(rows[0] > 100 && rows[1] > 150 && worst[0] < 1e-14 && worst[1] < 1e-14,
           "G = tau rho V S/(alpha L0) and P = Isp G on %d full and %d throttled rows (worst %.2g, %.2g)", rows[0],
           rows[1], worst[0], worst[1]);
    /* mass lost = the integral of G, by Simpson's rule over the rows inside
     * the burn (the rows at its ends hold the state after the switch); G
     * has kinks where the flight crosses the atmosphere's layers (20 km),
     * where the rule is of second order only: 1e-6 */
    size_t i0 = 0, i1 = 0;
    for (size_t i = 0; i < tr.n; i++) {
        if (tr.col[SJ_COL_T][i] == 300.5) i0 = i;
        if (tr.col[SJ_COL_T][i] == 399.5) i1 = i;
    }
    double burnt = 0;
    const double *G = tr.col[SJ_COL_G];
    for (size_t i = i0; i + 2 <= i1; i += 2) burnt += 0.5 / 3 * (G[i] + 4 * G[i + 1] + G[i + 2]);
    tap_ok(i1 > i0 && (i1 - i0) % 2 == 0, "rows at 300.5 and 399.5, an even count between");
    tap_close(tr.col[SJ_COL_M][i0] - tr.col[SJ_COL_M][i1], burnt, 1e-6,
              "the throttled burn's mass loss is the integral of its flow");
}

static void bad_throttle(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    SjErr err = {0};
    const double bad[] = {-0.5, 1.5, NAN};
    for (int k = 0; k < 3; k++) {
        sc.schedule.burn[3].throttle = bad[k];
        tap_ok(sj_simulate(&sc, NULL, &tr, &err) == SJ_EINVAL && strstr(err.msg, "schedule[4].throttle: must be in (0, 1]"),
               "throttle %g refused: %s", bad[k], err.msg);
    }
}

int main(void)
{
    full_is_paper();
    flow_and_thrust();
    bad_throttle();
    sj_traj_free(&tr);
    return tap_done();
}

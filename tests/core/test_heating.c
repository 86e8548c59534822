/* Nose heating against independent truths: the Sutton-Graves flux and the
 * radiative-equilibrium temperature by hand, the heat load of a cruise
 * (constant flux: flux x time), the heat load of a skip flight against a
 * quadrature of its own rows, and the flight itself unchanged by the model
 * riding along. */
#include <string.h>

#include "atmosphere.h"
#include "heating.h"
#include "run_flight.h"

static void formulas(void)
{
    /* rho = 1.225 kg/m^3, R_n = 1 m, V = 1 km/s: 1.7415e-4 sqrt(1.225) 1e9 */
    double q = sj_nose_flux(sj_nose_factor(1.0), 1.225, 1000.0);
    tap_close(q, 1.7415e-4 * 1.1067971810589328 * 1e9, 1e-15, "Sutton-Graves flux at sea level, 1 km/s, R_n 1 m");
    /* a 4x smaller radius doubles the flux; the flux goes as V^3 */
    tap_close(sj_nose_flux(sj_nose_factor(0.25), 1.225, 1000.0), 2 * q, 1e-15, "flux ~ R_n^-1/2");
    tap_close(sj_nose_flux(sj_nose_factor(1.0), 1.225, 2000.0), 8 * q, 1e-15, "flux ~ V^3");
    tap_ok(sj_nose_flux(sj_nose_factor(1.0), 1.225, -5.0) == 0, "no flux flying backwards");
    /* T_w^4 eps sigma = q: 1 MW/m^2 at eps 0.8 */
    double T = sj_wall_temperature(1e6, 0.8);
    tap_close(0.8 * 5.670374419e-8 * T * T * T * T, 1e6, 1e-14, "eps sigma T_w^4 = q");
    tap_ok(fabs(T - 2166.8) < 0.1, "T_w(1 MW/m^2, eps 0.8) = %.2f K (2166.8 K)", T);
}

/* Level cruise at (H, V): the flux is constant, so the load is flux x time. */
static void cruise_load(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_CRUISE;
    sc.vehicle.nose_radius = 0.2;
    sc.vehicle.emissivity = 0.85;
    sc.stop.t_max = 1000; /* well before the fuel is spent: the flight ends in the cruise */
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_T_MAX, "cruise runs to t_max");
    SjAtmos at;
    sj_atmosphere(sc.start.H, &at);
    double q = 1.7415e-4 * sqrt(at.rho_kgm3 / 0.2) * pow(sc.start.V, 3);
    tap_close(tr.sum.q_nose_max, q, 1e-12, "cruise: q_nose_max = k sqrt(rho/R_n) V^3");
    tap_close(tr.sum.Q_nose, q * 1000, 1e-12, "cruise: Q_nose = q_nose x 1000 s");
    tap_close(tr.sum.T_wall_max, pow(q / (0.85 * 5.670374419e-8), 0.25), 1e-12, "cruise: T_wall_max");
    tap_ok((tr.sum.models & SJ_MODEL_NOSE) && sj_traj_has(&tr, SJ_COL_T_WALL) && tr.n > 2 &&
               tr.col[SJ_COL_QN][tr.n - 1] == tr.sum.Q_nose,
           "the nose columns are there, the last row's load is the summary's");
}

/* A skip flight: the load against a composite Simpson rule over its rows
 * (every 0.05 s; the engine switches on the whole seconds of the schedule
 * are row instants, so the rule never straddles a kink). The rows are the
 * steps' cubic interpolants, so the steps are kept short (0.5 s) for them
 * to follow the flight to better than the comparison's tolerance. */
static void skip_load(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.stop.t_max = 2000;
    sc.vehicle.nose_radius = 0.1;
    run(&sc);
    double Q_default = tr.sum.Q_nose;
    sc.output.dt = 0.05;
    sc.integrator.dt_max = 0.5;
    sc.integrator.rtol = sc.integrator.atol = 1e-11;
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_T_MAX, "skip flight to 2000 s with 0.05 s rows");
    const double *t = tr.col[SJ_COL_T], *q = tr.col[SJ_COL_Q_NOSE];
    double simpson = 0, qmax = 0;
    size_t i = 0;
    for (; i + 2 < tr.n; i += 2) {
        double h = t[i + 2] - t[i];
        if (fabs(t[i + 1] - t[i] - h / 2) > 1e-9) { /* an extra row at a switch: trapezoid over it */
            simpson += 0.5 * (q[i] + q[i + 1]) * (t[i + 1] - t[i]);
            i--;
            continue;
        }
        simpson += h / 6 * (q[i] + 4 * q[i + 1] + q[i + 2]);
    }
    for (; i + 1 < tr.n; i++) simpson += 0.5 * (q[i] + q[i + 1]) * (t[i + 1] - t[i]);
    for (size_t k = 0; k < tr.n; k++) qmax = fmax(qmax, q[k]);
    tap_close(tr.sum.Q_nose, simpson, 1e-9, "skip: Q_nose = Simpson's rule over the rows");
    /* the default tolerance's flight itself is this far from the tight one
     * at 2000 s (its range to 3e-6): the load follows it, no worse */
    tap_close(Q_default, tr.sum.Q_nose, 1e-5, "skip: Q_nose at the default tolerance");
    tap_ok(tr.sum.q_nose_max >= qmax && tr.sum.q_nose_max < qmax * (1 + 1e-6),
           "skip: q_nose_max %.9g is the rows' highest %.9g", tr.sum.q_nose_max, qmax);
}

/* The model rides along: the flight's state, steps and paper quantities
 * are those without it, bit for bit. */
static void rides_along(void)
{
    const char *const presets[] = {"fig7 with a boost", "glide", "cruise"};
    for (int p = 0; p < 3; p++) {
        SjScenario sc;
        sj_scenario_fig7(&sc);
        if (p == 0) sc.boost.kind = SJ_BOOST_HYBRID, sc.boost.fuel = 200, sc.boost.ramjet_fuel = 100,
                    sc.vehicle.mass = 1000;
        if (p == 1) sc.mode = SJ_MODE_GLIDE;
        if (p == 2) sc.mode = SJ_MODE_CRUISE;
        run(&sc);
        SjSummary a = tr.sum;
        size_t rows = tr.n;
        double H_last = tr.col[SJ_COL_H][tr.n - 1];
        sc.vehicle.nose_radius = 0.05;
        run(&sc);
        SjSummary b = tr.sum;
        tap_ok(a.range == b.range && a.steps == b.steps && a.rhs_evals == b.rhs_evals && a.Q == b.Q &&
                   a.t_end == b.t_end && rows == tr.n && H_last == tr.col[SJ_COL_H][tr.n - 1] &&
                   !(a.models & SJ_MODEL_NOSE) && (b.models & SJ_MODEL_NOSE) && b.Q_nose > 0,
               "%s: the same flight with the nose model (range %.17g, %ld steps)", presets[p], b.range, b.steps);
    }
    tap_ok(!sj_traj_has(&tr, SJ_COL_Q_NOSE) || tr.sum.models, "columns follow the model");
    SjScenario sc;
    sj_scenario_fig7(&sc);
    run(&sc);
    tap_ok(!sj_traj_has(&tr, SJ_COL_Q_NOSE) && !sj_traj_has(&tr, SJ_COL_T_WALL) && tr.col[SJ_COL_Q_NOSE] == NULL &&
               sj_traj_has(&tr, SJ_COL_ENGINE),
           "without a nose radius the trajectory reused from a nose flight holds the paper's columns only");
}

int main(void)
{
    formulas();
    cruise_load();
    skip_load();
    rides_along();
    sj_traj_free(&tr);
    return tap_done();
}

/* The flight model against analytic truths: a circular orbit, energy
 * conservation in drag-free flight, the Breguet cruise range with the
 * centripetal relief, and the Fig. 5 glide by two independent methods. */
#include <string.h>

#include "atmosphere.h"
#include "earth.h"
#include "flight.h"
#include "isp.h"
#include "run_flight.h"
#include "tap.h"
#include "trig.h"


static void circular_orbit(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    double H = 200e3, r = SJ_R_EARTH + H;
    double V = sqrt(sj_gravity(H) * r);
    double period = 2 * SJ_PI * r / V;
    sc.mode = SJ_MODE_GLIDE;
    sc.vehicle.cx = 0;
    sc.vehicle.fuel = 0;
    sc.start.H = H;
    sc.start.V = V;
    sc.start.theta = 0;
    sc.stop.t_max = period;
    sc.integrator.rtol = 1e-11;
    sc.integrator.atol = 1e-11;
    sc.output.dt = 5;
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_T_MAX, "circular orbit runs one period (%.1f s)", period);
    double dh = 0;
    for (size_t i = 0; i < tr.n; i++) dh = fmax(dh, fabs(tr.col[SJ_COL_H][i] - H));
    tap_ok(dh < 1.0, "circular orbit keeps H within 1 m (max |dH| = %.3g m)", dh);
    tap_close(tr.sum.range, 2 * SJ_PI * SJ_R_EARTH, 1e-6, "range after one revolution = 2 pi R");
}

static void energy(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_GLIDE;
    sc.vehicle.cx = 0; /* no drag, hence no lift */
    sc.vehicle.fuel = 0;
    sc.start.H = 100e3;
    sc.start.V = 3000;
    sc.start.theta = 30 * SJ_DEG;
    sc.integrator.rtol = 1e-12;
    sc.integrator.atol = 1e-12;
    sc.output.dt = 2;
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_GROUND, "ballistic flight reaches the ground");
    double mu = SJ_G0 * SJ_R_EARTH * SJ_R_EARTH;
    double E0 = 0.5 * 3000 * 3000 - mu / (SJ_R_EARTH + 100e3), worst = 0;
    for (size_t i = 0; i < tr.n; i++) {
        double V = tr.col[SJ_COL_V][i], H = tr.col[SJ_COL_H][i];
        double E = 0.5 * V * V - mu / (SJ_R_EARTH + H);
        worst = fmax(worst, fabs((E - E0) / E0));
    }
    tap_ok(worst < 1e-9, "drag-free flight conserves V^2/2 - mu/(R+H) (max rel drift %.2e over %zu rows)",
           worst, tr.n);
    /* vacuum ballistic range on a sphere from burn-out at altitude: the
     * conic's range angle from the vis-viva and flight-path relations */
    double r0 = SJ_R_EARTH + 100e3, v0 = 3000, g0 = 30 * SJ_DEG;
    double h = r0 * v0 * cos(g0), p = h * h / mu, e2 = 1 + 2 * E0 * h * h / (mu * mu), e = sqrt(e2);
    double nu0 = atan2(p / r0 * tan(g0), p / r0 - 1);  /* true anomaly at start */
    double nu1 = -acos((p / SJ_R_EARTH - 1) / e);       /* at impact (descending) */
    double psi = 2 * SJ_PI - nu0 + nu1;
    if (psi > 2 * SJ_PI) psi -= 2 * SJ_PI;
    tap_close(tr.sum.range, SJ_R_EARTH * psi, 1e-7, "ballistic range equals the Kepler conic's");
}

static void breguet(SjIspSource src)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_CRUISE;
    sc.engine.isp = src;
    sc.engine.isp_const = 10500;
    sc.start.H = 20000;
    sc.start.V = 1200;
    sc.integrator.rtol = 1e-11;
    sc.integrator.atol = 1e-11;
    tap_ok(run(&sc) == 0, "cruise runs (%s)", sj_isp_source_name(src));
    SjIspModel m;
    sj_isp_init(&m, NULL, src, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE, 10500, NULL);
    SjAtmos at;
    sj_atmosphere(20000, &at);
    double isp = sj_isp_eval(&m, 1200 / at.a_mps, 20000, NULL);
    double R = SJ_R_EARTH, H = 20000, V = 1200;
    double geff = sj_gravity(H) - V * V / (R + H);
    double L = V * (sc.vehicle.K * isp / geff) * log(600.0 / 240.0) * R / (R + H);
    tap_close(tr.sum.range_basic, L, 1e-6, "cruise range = Breguet with the centripetal relief");
    tap_close(tr.sum.fuel_used, 360, 1e-9, "cruise burns all of the marching fuel");
    tap_ok(tr.sum.range_descent > 0 && tr.sum.end_reason == SJ_END_GROUND,
           "cruise ends with a descent to the ground (%.1f km)", tr.sum.range_descent / 1e3);
    tap_ok(tr.sum.tau_max < 1, "cruise at 1200 m/s and 20 km needs throttle %.3f < 1", tr.sum.tau_max);
}

static void glide_methods(void)
{
    for (int i = 0; i < 3; i++) {
        double K = 1.5 + i;
        SjScenario sc;
        sj_scenario_fig7(&sc);
        sc.mode = SJ_MODE_GLIDE;
        sc.vehicle.K = K;
        sc.vehicle.fuel = 0;
        sc.start.H = 20000;
        sc.start.V = 1500;
        sc.output.dt = 0;
        sc.integrator.method = SJ_METHOD_RK2;
        sc.integrator.dt = 0.1;
        run(&sc);
        double r_rk2 = tr.sum.range;
        sc.integrator.method = SJ_METHOD_DOPRI5;
        sc.integrator.rtol = 1e-10;
        sc.integrator.atol = 1e-10;
        run(&sc);
        double r_dp = tr.sum.range;
        char what[64];
        snprintf(what, sizeof what, "Fig. 5 glide K = %.1f: rk2 (0.1 s) vs dopri5 range", K);
        tap_close(r_rk2, r_dp, 1e-3, what);
        int skips = 0;
        for (size_t e = 0; e < tr.nev; e++) skips += tr.ev[e].kind == SJ_EV_APOGEE;
        tap_diag("K = %.1f: glide range %.1f km, %d apogees", K, r_dp / 1e3, skips);
    }
}

/* The right-hand side's sine and cosine against libm's, over the flight
 * angles and beyond (the quadrant reduction). */
static void sincos_kernel(void)
{
    double worst = 0, at = 0;
    for (double x = -4; x <= 4; x += 1.37e-5) {
        double s, c;
        sj_sincos(x, &s, &c);
        double e = fmax(fabs(s - sin(x)), fabs(c - cos(x)));
        if (e > worst) worst = e, at = x;
    }
    double rel = 0;
    for (double x = -0.78; x <= 0.78; x += 1.1e-5) {
        double s, c;
        sj_sincos(x, &s, &c);
        if (x != 0) rel = fmax(rel, fabs(s - sin(x)) / fabs(sin(x)));
        rel = fmax(rel, fabs(c - cos(x)) / cos(x));
    }
    tap_ok(worst <= 4.5e-16 && rel <= 4.5e-16,
           "sin and cos of the flight-path angle within 2 ulp of libm (|err| %.2g at %.4f, %.2g relative within pi/4)",
           worst, at, rel);
}

int main(void)
{
    sincos_kernel();
    sj_traj_init(&tr);
    circular_orbit();
    energy();
    breguet(SJ_ISP_CONST);
    breguet(SJ_ISP_TABLE);
    glide_methods();
    sj_traj_free(&tr);
    return tap_done();
}

/* The 3-DOF model over a rotating sphere against analytic truths: a
 * circular orbit in the inertial frame keeps its radius and period; with
 * no drag and no thrust the Jacobi integral (the energy in the rotating
 * frame) is conserved, over the pole too; a drag-free flight due east or
 * due west from the equator lands where Kepler's orbit in the inertial
 * frame meets the turning Earth (east gains the range that rotation
 * explains); a great circle without rotation, over the pole; bank with
 * rotation off is the paper's flight at K cos(bank) plus a turn, and left
 * and right banks are mirror images. */
#include <string.h>

#include "dynamics_rotating.h"
#include "earth.h"
#include "run_flight.h"

static const double MU = SJ_G0 * SJ_R_EARTH * SJ_R_EARTH;

/* a drag-free glide from (H, V, theta) over the rotating Earth */
static void vacuum(SjScenario *sc, double H, double V, double theta_deg)
{
    sj_scenario_default(sc);
    sc->mode = SJ_MODE_GLIDE;
    sc->vehicle.cx = 0;
    sc->earth.rotation = 1;
    sc->start.H = H, sc->start.V = V, sc->start.theta = theta_deg * SJ_DEG;
    sc->integrator.rtol = 1e-12, sc->integrator.atol = 1e-12;
    sc->output.dt = 0;
}

static double jacobi(double V, double H, double lat)
{
    double r = SJ_R_EARTH + H, rc = r * cos(lat) * SJ_OMEGA_EARTH;
    return V * V / 2 - MU / r - rc * rc / 2;
}

/* Circular equatorial orbits, prograde and retrograde: the speed relative
 * to the Earth is the inertial sqrt(mu/r) less (more) omega r. After one
 * inertial period the inertial longitude lon + omega t is back. */
static void circular_orbit(void)
{
    for (int east = 1; east >= 0; east--) {
        SjScenario sc;
        double H = 400e3, r = SJ_R_EARTH + H, vi = sqrt(MU / r);
        vacuum(&sc, H, east ? vi - SJ_OMEGA_EARTH * r : vi + SJ_OMEGA_EARTH * r, 0);
        sc.earth.azimuth = (east ? 90 : 270) * SJ_DEG;
        double T = 2 * SJ_PI * r / vi;
        sc.stop.t_max = T;
        sc.output.dt = 60;
        tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_T_MAX, "%s circular orbit flown for one period",
               east ? "prograde" : "retrograde");
        double dH = 0;
        for (size_t i = 0; i < tr.n; i++) dH = fmax(dH, fabs(tr.col[SJ_COL_H][i] - H));
        tap_ok(dH < 1e-3, "%s orbit: the radius holds to %.3g m over the period", east ? "prograde" : "retrograde",
               dH);
        double lon_inertial = remainder(tr.sum.lon_end + (east ? 1 : -1) * 0 + SJ_OMEGA_EARTH * T, 2 * SJ_PI);
        tap_ok(fabs(lon_inertial) < 1e-9, "%s orbit: back at inertial longitude 0 after T = %.3f s (off %.3g rad)",
               east ? "prograde" : "retrograde", T, lon_inertial);
        tap_ok(fabs(tr.sum.lat_end) < 1e-12, "%s orbit stays on the equator", east ? "prograde" : "retrograde");
    }
}

/* No drag, no thrust: J = V^2/2 - mu/r - (omega r cos lat)^2/2 is
 * constant; the flight starts at 80 deg N heading north and crosses the
 * pole. */
static void jacobi_integral(void)
{
    SjScenario sc;
    vacuum(&sc, 50e3, 4000, 20);
    sc.earth.lat0 = 80 * SJ_DEG, sc.earth.lon0 = 10 * SJ_DEG, sc.earth.azimuth = 0;
    sc.output.dt = 5;
    tap_ok(run(&sc) == 0 && tr.sum.end_reason == SJ_END_GROUND, "polar ballistic flight to the ground");
    double J0 = jacobi(sc.start.V, sc.start.H, sc.earth.lat0), dJ = 0, lat_max = -1;
    for (size_t i = 0; i < tr.n; i++) {
        double J = jacobi(tr.col[SJ_COL_V][i], tr.col[SJ_COL_H][i], tr.col[SJ_COL_LAT][i]);
        dJ = fmax(dJ, fabs(J - J0) / fabs(J0));
        lat_max = fmax(lat_max, tr.col[SJ_COL_LAT][i]);
    }
    tap_ok(dJ < 1e-10, "Jacobi integral conserved over %zu rows to %.3g relative (rtol 1e-12)", tr.n, dJ);
    tap_close(jacobi(tr.sum.V_end, tr.sum.H_end, tr.sum.lat_end), J0, 1e-10, "Jacobi integral at the end");
    /* Coriolis bends the track off the meridian: it passes the pole a few
     * kilometres away and comes down on the far side */
    tap_ok(lat_max > 89.5 * SJ_DEG && tr.sum.lat_end < 88 * SJ_DEG && fabs(tr.sum.lon_end) > 150 * SJ_DEG &&
               isfinite(tr.sum.heading_end),
           "past the pole: latitude up to %.4f deg, down to %.3f deg on the far side (lon %.2f deg)",
           lat_max / SJ_DEG, tr.sum.lat_end / SJ_DEG, tr.sum.lon_end / SJ_DEG);
}

/* Kepler: the inertial orbit from the equator at r0 with radial speed vr
 * and eastward inertial speed vt, down to r = R. Returns the time of
 * flight; *dtheta the inertial angle travelled eastward. */
static double kepler(double r0, double vr, double vt, double *dtheta)
{
    double h = r0 * fabs(vt), p = h * h / MU;
    double ec = p / r0 - 1, es = vr * h / MU, e = hypot(ec, es);
    double nu0 = atan2(es, ec), nu1 = 2 * SJ_PI - acos((p / SJ_R_EARTH - 1) / e);
    double a = p / (1 - e * e), n = sqrt(MU / (a * a * a));
    double E0 = 2 * atan(sqrt((1 - e) / (1 + e)) * tan(nu0 / 2));
    double E1 = 2 * atan(sqrt((1 - e) / (1 + e)) * tan(nu1 / 2));
    if (E1 < E0) E1 += 2 * SJ_PI;
    *dtheta = (vt > 0 ? 1 : -1) * (nu1 - nu0);
    return (E1 - e * sin(E1) - (E0 - e * sin(E0))) / n;
}

static void east_west(void)
{
    double H = 20e3, V = 3000, th = 30, r0 = SJ_R_EARTH + H, L[2], K[2];
    for (int east = 1; east >= 0; east--) {
        SjScenario sc;
        vacuum(&sc, H, V, th);
        sc.earth.azimuth = (east ? 90 : 270) * SJ_DEG;
        run(&sc);
        double dir = east ? 1 : -1, dth;
        double t = kepler(r0, V * sin(th * SJ_DEG), dir * V * cos(th * SJ_DEG) + SJ_OMEGA_EARTH * r0, &dth);
        double dlon = dth - SJ_OMEGA_EARTH * t; /* the ground turns east under the orbit */
        L[east] = tr.sum.range;
        K[east] = SJ_R_EARTH * fabs(dlon);
        char what[96];
        snprintf(what, sizeof what, "due %s from the equator: time of flight (Kepler)", east ? "east" : "west");
        tap_close(tr.sum.t_end, t, 1e-9, what);
        snprintf(what, sizeof what, "due %s: range = R |dlon| (Kepler less the Earth's turn)", east ? "east" : "west");
        tap_close(tr.sum.range, SJ_R_EARTH * fabs(dlon), 1e-9, what);
        tap_ok(fabs(remainder(tr.sum.lon_end - dlon, 2 * SJ_PI)) < 1e-9 && fabs(tr.sum.lat_end) < 1e-12,
               "due %s: lands at longitude %.6f deg on the equator", east ? "east" : "west", dlon / SJ_DEG);
    }
    /* without rotation both fly the same: the difference is all the
     * rotation's */
    SjScenario sc;
    vacuum(&sc, H, V, th);
    sc.earth.rotation = 0;
    sc.earth.track = 1;
    run(&sc);
    tap_diag("drag-free, 3000 m/s at 30 deg from 20 km: east %.1f km, west %.1f km, still Earth %.1f km",
             L[1] / 1e3, L[0] / 1e3, tr.sum.range / 1e3);
    tap_close(L[1] - L[0], K[1] - K[0], 1e-7, "east flies further than west by Kepler's 68.44 km");
    tap_ok(fabs(K[1] - K[0] - 68.44e3) < 10, "the figure: %.2f km", (K[1] - K[0]) / 1e3);
}

/* Without rotation the track is a great circle: from the pole's side,
 * straight over it, the end is where spherical trigonometry puts it. */
static void great_circle_over_the_pole(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_GLIDE;
    sc.earth.track = 1;
    sc.earth.lat0 = 88.5 * SJ_DEG, sc.earth.lon0 = 20 * SJ_DEG, sc.earth.azimuth = 0;
    tap_ok(run(&sc) == 0, "glide over the north pole");
    double arc = tr.sum.range / SJ_R_EARTH;
    tap_close(tr.sum.lat_end, SJ_PI / 2 - (arc - 1.5 * SJ_DEG), 1e-9, "latitude past the pole: 90 - (L/R - 1.5 deg)");
    tap_close(tr.sum.lon_end, -160 * SJ_DEG, 1e-9, "longitude: the far meridian, -160 deg");
    tap_close(tr.sum.heading_end, SJ_PI, 1e-9, "heading due south after the pole");
    tap_close(tr.sum.downrange, tr.sum.range, 1e-9, "downrange = range on a great circle");
    int flips = 0;
    double lat_max = 0;
    for (size_t i = 1; i < tr.n; i++) {
        double d = remainder(tr.col[SJ_COL_HEADING][i] - tr.col[SJ_COL_HEADING][i - 1], 2 * SJ_PI);
        if (fabs(d) > 1e-9) flips += fabs(fabs(d) - SJ_PI) < 1e-9 ? 1 : 100;
        lat_max = fmax(lat_max, tr.col[SJ_COL_LAT][i]);
    }
    tap_ok(flips == 1 && lat_max > 89.99 * SJ_DEG, "the heading turns 0 to 180 deg once, at the pole, and nowhere "
           "else (lat up to %.5f deg)", lat_max / SJ_DEG);
}

/* Bank sigma with rotation off: the vertical lift is K cos(sigma) X, so
 * the planar components are the paper's flight at K cos(sigma); the side
 * force only turns the track, left as right. */
static void bank(void)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_GLIDE;
    sc.vehicle.bank = 40 * SJ_DEG;
    run(&sc);
    SjSummary right = tr.sum;
    sc.vehicle.bank = -40 * SJ_DEG;
    run(&sc);
    SjSummary left = tr.sum;
    sc.vehicle.bank = 0;
    sc.vehicle.K *= cos(40 * SJ_DEG);
    run(&sc);
    tap_close(right.range, tr.sum.range, 1e-7, "bank 40 deg: the range of a wings-level flight at K cos(40 deg)");
    tap_close(right.lat_end, -left.lat_end, 1e-9, "bank right and left: mirror latitudes");
    tap_close(right.heading_end - SJ_PI / 2, SJ_PI / 2 - left.heading_end, 1e-9, "mirror headings");
    tap_ok(right.lat_end < 0 && right.heading_end > SJ_PI / 2 && right.downrange < right.range,
           "banked right from heading east: turns south (heading %.2f deg), downrange %.1f km < range %.1f km",
           right.heading_end / SJ_DEG, right.downrange / 1e3, right.range / 1e3);
}

/* psi (heading from north), phi, lambda of a state */
static void angles(const SjRotating *R, const double *y, double *a)
{
    sj_rot_ground(y + R->iu, y + R->iu + 3, &a[1], &a[2], &a[0]);
}

/* The vector right-hand side against Vinh, Busemann & Culp's component
 * equations (share/doc/model.md, heading from north) at states away from
 * the poles; the rates of heading, latitude and longitude by central
 * differences of the state along its derivative (error ~ h^2). Each rate
 * is compared on its terms' scale: g, g/V, V/r. */
static void component_equations(void)
{
    SjDynamics d = {.aero = {0.2, 0.3, 3.5}, .engine = SJ_ENG_OFF, .lift_on = 1};
    SjRotating R = {.dyn = &d, .omega = SJ_OMEGA_EARTH, .iu = SJ_NY};
    double worst = 0;
    unsigned seed = 12345;
    for (int k = 0; k < 200; k++) {
        double q[6];
        for (int i = 0; i < 6; i++) seed = seed * 1103515245u + 12345u, q[i] = (seed >> 8) / 16777216.0;
        double phi = (q[0] - 0.5) * 2.6, lam = (q[1] - 0.5) * 6, psi = q[2] * 2 * SJ_PI;
        double th = (q[3] - 0.5) * 1.2, V = 500 + 3000 * q[4], H = 1e4 + 6e4 * q[5], sg = (q[0] - 0.3) * 1.5;
        R.cos_bank = cos(sg), R.sin_bank = sin(sg);
        double y[SJ_NY + 6] = {0, H, V, th, 500, 0}, dy[SJ_NY + 6];
        sj_rot_place(phi, lam, psi, y + SJ_NY, y + SJ_NY + 3);
        sj_rot_rhs(0, y, dy, &R);
        SjForces f;
        sj_dyn_forces(&d, y, &f);
        double r = SJ_R_EARTH + H, m = 500, W = SJ_OMEGA_EARTH, sp = sin(phi), cp = cos(phi);
        double st = sin(th), ct = cos(th), ss = sin(psi), cs = cos(psi);
        double dV = -f.X / m - f.g * st + W * W * r * cp * (st * cp - ct * sp * cs);
        double dth = (f.Y * cos(sg) / m - f.g * ct + V * V * ct / r + 2 * W * V * cp * ss +
                      W * W * r * cp * (ct * cp + st * sp * cs)) / V;
        double dpsi = (f.Y * sin(sg) / m + V * V * ct * ct * ss * tan(phi) / r + 2 * W * V * (ct * sp - st * cp * cs) +
                       W * W * r * sp * cp * ss) / (V * ct);
        double dphi = V * ct * cs / r, dlam = V * ct * ss / (r * cp);
        double h = 1e-4, yp[SJ_NY + 6], ym[SJ_NY + 6], ap[3], am[3];
        for (int i = 0; i < SJ_NY + 6; i++) yp[i] = y[i] + h * dy[i], ym[i] = y[i] - h * dy[i];
        angles(&R, yp, ap), angles(&R, ym, am);
        double got[5] = {dy[SJ_Y_V], dy[SJ_Y_TH], remainder(ap[0] - am[0], 2 * SJ_PI) / (2 * h),
                         (ap[1] - am[1]) / (2 * h), remainder(ap[2] - am[2], 2 * SJ_PI) / (2 * h)};
        double want[5] = {dV, dth, dpsi, dphi, dlam};
        for (int i = 0; i < 5; i++) {
            double scale = i == 0 ? fabs(f.g) : i == 1 ? fabs(f.g) / V : V / r;
            worst = fmax(worst, fabs(got[i] - want[i]) / scale);
        }
    }
    tap_ok(worst < 1e-7, "Vinh's component equations = the direction-cosine right-hand side at 200 states "
           "(worst %.3g of the terms' scale)", worst);
}

int main(void)
{
    component_equations();
    circular_orbit();
    jacobi_integral();
    east_west();
    great_circle_over_the_pole();
    bank();
    sj_traj_free(&tr);
    return tap_done();
}

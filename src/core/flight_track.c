/* Which steps' row instants the summary's extremes must look at. The
 * summary takes in the flight condition at the instants of the rows at
 * output.dt (flight.c, on_step); a step whose interpolant cannot reach
 * past any extreme so far changes none of them, so its instants are
 * skipped: the summary is the same number for number, for a fraction of
 * the work (most steps lie well inside the extremes). The bounds are the
 * cubic Hermite's exact range on the step, widened to cover rounding and
 * the atmosphere's layer joins. */
#include <math.h>

#include "atmosphere.h"
#include "flight_internal.h"
#include "heating.h"

/* The widening: rounding of the cubic's two forms (some 1e-16 of its
 * terms) and any density step at a layer join are far below it. */
#define BOUND_SLACK 1e-3

/* The range [lo, hi] of the cubic Hermite of component i on the step
 * (h = t1 - t0): its ends and its interior stationary points. */
static void cubic_range(int i, double h, const double *y0, const double *f0, const double *y1, const double *f1,
                        double *lo, double *hi)
{
    double a = y0[i], b = h * f0[i], d1 = y1[i] - a, hf1 = h * f1[i];
    double c = 3 * d1 - 2 * b - hf1, d = -2 * d1 + b + hf1; /* p(s) = a + b s + c s^2 + d s^3 */
    double l = fmin(a, y1[i]), u = fmax(a, y1[i]);
    double A = 3 * d, B = 2 * c, C = b, s[2];
    int n = 0;
    if (fabs(A) > 1e-300) {
        double disc = B * B - 4 * A * C;
        if (disc >= 0) {
            double r = sqrt(disc);
            s[n++] = (-B + r) / (2 * A);
            s[n++] = (-B - r) / (2 * A);
        }
    } else if (fabs(B) > 1e-300) {
        s[n++] = -C / B;
    }
    for (int k = 0; k < n; k++) {
        if (!(s[k] > 0 && s[k] < 1)) continue;
        double v = a + s[k] * (b + s[k] * (c + s[k] * d));
        l = fmin(l, v), u = fmax(u, v);
    }
    double w = BOUND_SLACK * 1e-6 * (fabs(a) + fabs(b) + fabs(c) + fabs(d)) + 1e-300;
    *lo = l - w, *hi = u + w;
}

/* Could a row instant inside the step (t0, y0, f0)-(t1, y1, f1) change an
 * extreme of the summary (flight.c: track)? 1 when it could or when this
 * cannot tell. */
int sj_flight_step_may_track(const Flight *F, double t0, const double *y0, const double *f0, double t1,
                             const double *y1, const double *f1)
{
    if (F->dyn.engine == SJ_ENG_RAMJET && F->isp->source != SJ_ISP_CONST) return 1; /* the envelope's M, H */
    if (!F->after_boost) return 0; /* nothing else is tracked before the boost ends */
    const SjSummary *s = F->s;
    double h = t1 - t0, Hlo, Hhi, Vlo, Vhi, Tlo, Thi;
    cubic_range(SJ_Y_H, h, y0, f0, y1, f1, &Hlo, &Hhi);
    cubic_range(SJ_Y_V, h, y0, f0, y1, f1, &Vlo, &Vhi);
    cubic_range(SJ_Y_TH, h, y0, f0, y1, f1, &Tlo, &Thi);
    if (!(Hhi <= s->H_max && Vhi <= s->V_max && Thi <= s->theta_max && Tlo >= s->theta_min)) return 1;
    if (F->phase == PH_BASIC && !(Thi <= s->theta_max_basic && Tlo >= s->theta_min_basic)) return 1;
    if (F->cruise) return 0; /* the flight condition is the cruise's, the same at every instant */
    /* q, rho V^3 / 2 and the nose's flux grow with rho and V: bounded by
     * the densest air (lowest altitude) and the fastest speed of the step */
    double rho, inv_a;
    sj_air(Hlo, &rho, &inv_a);
    double V = fmax(fabs(Vlo), fabs(Vhi)), k = 1 + BOUND_SLACK;
    double q = 0.5 * rho * V * V * k;
    if (!(q <= s->q_max && q * V <= s->heat_rate_max)) return 1;
    if (F->mod.i_qn >= 0 && !(sj_nose_flux(F->mod.nose_factor, rho, V) * k <= s->q_nose_max)) return 1;
    return 0;
}

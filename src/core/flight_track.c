/* The summary's extremes between a step's ends: on the step's dense
 * output (the cubic Hermite of its ends, from which the rows are made
 * too), so that they are the flight's and do not depend on output.dt.
 * The ends themselves are taken in by the flight (flight.c: track).
 *   H, V, theta: the cubic's interior stationary points, exactly.
 *   q, heat_rate, the nose's flux, the envelope's Mach number: functions
 *   of (H, V) through the air. A step whose bound (the densest air and the
 *   fastest speed on it; the air's layer bases end steps, so a and rho are
 *   monotone in H on a step) cannot pass the extreme so far is skipped;
 *   else the slopes at its ends (differences over 1e-6 of the step) tell
 *   whether it has an interior maximum, and Brent's minimiser finds it.
 * Most steps are skipped after the bound, and it needs no air of its own:
 * the air at the step's ends is the flight's (its end forces) or the
 * step before's. */
#include <math.h>
#include <string.h>

#include "atmosphere.h"
#include "flight_internal.h"
#include "heating.h"

/* The bound's widening, relative: far above rounding and the density's
 * slope at a layer join a step may overshoot by its event tolerance. */
#define BOUND_SLACK 1e-6
/* The end slopes' difference step (in s = (t - t0) / h). */
#define SLOPE_DS 1e-6
/* Brent's tolerance in s: the maximum's value is then exact to ~1e-16. */
#define BRENT_TOL 1e-9

/* p(s) = a + b s + c s^2 + d s^3 on s in [0, 1]: the cubic Hermite of a
 * component over a step of length h */
typedef struct Cubic {
    double a, b, c, d;
} Cubic;

static Cubic cubic_of(int i, double h, const double *y0, const double *f0, const double *y1, const double *f1)
{
    double a = y0[i], b = h * f0[i], d1 = y1[i] - a, hf1 = h * f1[i];
    return (Cubic){a, b, 3 * d1 - 2 * b - hf1, -2 * d1 + b + hf1};
}

static double cubic_at(const Cubic *p, double s) { return p->a + s * (p->b + s * (p->c + s * p->d)); }

/* The cubic's least and greatest interior stationary values (NAN: none). */
typedef struct Inner {
    double lo, hi;
} Inner;

static Inner inner_extremes(const Cubic *p)
{
    Inner e = {NAN, NAN};
    double A = 3 * p->d, B = 2 * p->c, C = p->b, s[2];
    int n = 0;
    if (fabs(A) > 1e-300) {
        double disc = B * B - 4 * A * C;
        if (disc < 0) return e;
        /* p'(s) = A s^2 + B s + C: roots in the stable form */
        double r = sqrt(disc), qq = -0.5 * (B + copysign(r, B));
        if (qq != 0) s[n++] = C / qq;
        s[n++] = qq / A;
    } else if (fabs(B) > 1e-300) {
        s[n++] = -C / B;
    }
    for (int k = 0; k < n; k++) {
        if (!(s[k] > 0 && s[k] < 1)) continue;
        double v = cubic_at(p, s[k]);
        if (!(v >= e.lo)) e.lo = v;
        if (!(v <= e.hi)) e.hi = v;
    }
    return e;
}

/* {==== the flight condition on the step ====} */

/* The quantities of (H, V) whose extremes are tracked, each as a maximum
 * (the envelope's least Mach number as -M). */
enum { Q_Q, Q_HEAT, Q_NOSE, Q_MMAX, Q_MMIN, Q_COUNT };

/* the quantities at speed V in air (rho, 1/a), as the dynamics' flight
 * condition has them (dynamics.c) */
static void quantities(const Flight *F, double rho, double inv_a, double V, double *g)
{
    double q = 0.5 * rho * V * V, M = V * inv_a;
    g[Q_Q] = q;
    g[Q_HEAT] = q * V;
    g[Q_NOSE] = F->mod.i_qn >= 0 ? sj_nose_flux(F->mod.nose_factor, rho, V) : 0;
    g[Q_MMAX] = M;
    g[Q_MMIN] = -M;
}

typedef struct Probe {
    const Flight *F;
    Cubic H, V;
} Probe;

static void probe_at(const Probe *p, double s, double *g)
{
    double rho, inv_a;
    sj_air(cubic_at(&p->H, s), &rho, &inv_a);
    quantities(p->F, rho, inv_a, cubic_at(&p->V, s), g);
}

/* The greatest value of quantity j on (0, 1): Brent's minimiser of -g
 * (golden sections and parabolas). */
static double brent_max(const Probe *p, int j)
{
    const double cg = 0.3819660112501051;
    double a = 0, b = 1, x = 0.5, w = x, v = x, g[Q_COUNT], e = 0, d = 0;
    probe_at(p, x, g);
    double fx = -g[j], fw = fx, fv = fx;
    for (int it = 0; it < 100; it++) {
        double m = 0.5 * (a + b), tol = BRENT_TOL, t2 = 2 * tol;
        if (fabs(x - m) <= t2 - 0.5 * (b - a)) break;
        int golden = 1;
        if (fabs(e) > tol) { /* a parabola through x, w, v */
            double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), pp = (x - v) * q - (x - w) * r;
            q = 2 * (q - r);
            if (q > 0) pp = -pp;
            q = fabs(q);
            double et = e;
            e = d;
            if (fabs(pp) < fabs(0.5 * q * et) && pp > q * (a - x) && pp < q * (b - x)) {
                d = pp / q, golden = 0;
                double u = x + d;
                if (u - a < t2 || b - u < t2) d = x < m ? tol : -tol;
            }
        }
        if (golden) e = (x < m ? b : a) - x, d = cg * e;
        double u = fabs(d) >= tol ? x + d : x + (d > 0 ? tol : -tol);
        probe_at(p, u, g);
        double fu = -g[j];
        if (fu <= fx) {
            if (u < x) b = x;
            else a = x;
            v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
        } else {
            if (u < x) a = u;
            else b = u;
            if (fu <= fw || w == x) v = w, fv = fw, w = u, fw = fu;
            else if (fu <= fv || v == x || v == w) v = u, fv = fu;
        }
    }
    return -fx;
}

/* The air at y0 (the end of the step before when this step starts
 * there) and at y1 (its forces: rho, and 1/a = M / V where V != 0);
 * y1's is kept for the next step. */
static void end_air(Flight *F, const double *y0, const double *y1, const SjForces *f1, double *air0, double *air1)
{
    SjTrackEnd *e = &F->track_end;
    if (e->valid && e->H == y0[SJ_Y_H]) air0[0] = e->rho, air0[1] = e->inv_a;
    else sj_air(y0[SJ_Y_H], &air0[0], &air0[1]);
    air1[0] = f1->rho;
    if (y1[SJ_Y_V] != 0) air1[1] = f1->M / y1[SJ_Y_V];
    else sj_air(y1[SJ_Y_H], &air1[0], &air1[1]);
    e->valid = 1, e->H = y1[SJ_Y_H], e->rho = air1[0], e->inv_a = air1[1];
}

/* min and max without libm's calls (the arguments are never NaN here) */
static inline double lesser(double a, double b) { return a < b ? a : b; }
static inline double greater(double a, double b) { return a > b ? a : b; }

/* A component's cubic on the step lies in the hull of its Bernstein
 * control points y0, y0 + h f0 / 3, y1 - h f1 / 3, y1: its range at the
 * cost of two products; the roots only where the inner two reach past an
 * extreme so far (y0 was taken in before, y1 is after). */
typedef struct Step {
    double h;
    const double *y0, *f0, *y1, *f1;
    double lo[SJ_NY], hi[SJ_NY]; /* the inner control points' least and greatest (H, V, theta) */
} Step;

static inline void inner_points(Step *st, int i, double h3)
{
    double p1 = st->y0[i] + h3 * st->f0[i], p2 = st->y1[i] - h3 * st->f1[i];
    st->lo[i] = lesser(p1, p2), st->hi[i] = greater(p1, p2);
}

static Inner inner_of(const Step *st, int i)
{
    Cubic c = cubic_of(i, st->h, st->y0, st->f0, st->y1, st->f1);
    return inner_extremes(&c);
}

/* The air at H's least and greatest value on the step (rho falls with
 * H; a is monotone in H on a step, which ends at the air's layer bases):
 * the ends' unless H turns inside. */
static void air_range(const Step *st, const double *air0, const double *air1, double *lo, double *hi)
{
    double H0 = st->y0[SJ_Y_H], H1 = st->y1[SJ_Y_H], Hl = lesser(H0, H1), Hh = greater(H0, H1);
    const double *al = H0 <= H1 ? air0 : air1, *ah = H0 <= H1 ? air1 : air0;
    lo[0] = al[0], lo[1] = al[1], hi[0] = ah[0], hi[1] = ah[1];
    if (st->lo[SJ_Y_H] >= Hl && st->hi[SJ_Y_H] <= Hh) return;
    Inner e = inner_of(st, SJ_Y_H);
    if (e.lo < Hl) sj_air(e.lo, &lo[0], &lo[1]);
    if (e.hi > Hh) sj_air(e.hi, &hi[0], &hi[1]);
}

/* The candidates among the quantities (bit j: quantity j could pass its
 * extreme on the step) from bounds: the densest air and the fastest
 * speed for q, the heat rate and the nose's flux, the air's range and the
 * speed's for M. */
static unsigned candidates(Flight *F, const Step *st, const double *air0, const double *air1, int env)
{
    const SjSummary *s = F->s;
    double lo[2], hi[2], k = 1 + BOUND_SLACK;
    double V0 = st->y0[SJ_Y_V], V1 = st->y1[SJ_Y_V];
    double Vlo = lesser(lesser(V0, V1), st->lo[SJ_Y_V]), Vhi = greater(greater(V0, V1), st->hi[SJ_Y_V]);
    air_range(st, air0, air1, lo, hi);
    unsigned c = 0;
    if (F->after_boost) {
        double V = greater(fabs(Vlo), fabs(Vhi)), q = 0.5 * lo[0] * V * V * k;
        if (!(q <= s->q_max)) c |= 1u << Q_Q;
        if (!(q * V <= s->heat_rate_max)) c |= 1u << Q_HEAT;
        if (F->mod.i_qn >= 0 && !(sj_nose_flux(F->mod.nose_factor, lo[0], V) * k <= s->q_nose_max))
            c |= 1u << Q_NOSE;
    }
    if (env) {
        double ia = lesser(lo[1], hi[1]) / k, ib = greater(lo[1], hi[1]) * k;
        double m1 = Vlo * ia, m2 = Vlo * ib, m3 = Vhi * ia, m4 = Vhi * ib;
        if (!(greater(greater(m1, m2), greater(m3, m4)) <= s->envelope_M_max)) c |= 1u << Q_MMAX;
        if (!(lesser(lesser(m1, m2), lesser(m3, m4)) >= s->envelope_M_min)) c |= 1u << Q_MMIN;
    }
    return c;
}

static double *target(Flight *F, int j)
{
    SjSummary *s = F->s;
    double *t[Q_COUNT] = {&s->q_max, &s->heat_rate_max, &s->q_nose_max, &s->envelope_M_max, &s->envelope_M_min};
    return t[j];
}

/* q, heat rate, the nose's flux and the envelope's Mach number between
 * the step's ends: the candidates' slopes at the ends, then the interior
 * maximum of those that rise from both ends. */
static void track_condition(Flight *F, const Step *st, const SjForces *f1, int env)
{
    const double *y0 = st->y0, *y1 = st->y1;
    double air0[2], air1[2];
    end_air(F, y0, y1, f1, air0, air1);
    unsigned c = candidates(F, st, air0, air1, env);
    if (!c) return;
    Probe p = {F, cubic_of(SJ_Y_H, st->h, y0, st->f0, y1, st->f1), cubic_of(SJ_Y_V, st->h, y0, st->f0, y1, st->f1)};
    double g0[Q_COUNT], g1[Q_COUNT], ga[Q_COUNT], gb[Q_COUNT];
    quantities(F, air0[0], air0[1], y0[SJ_Y_V], g0);
    quantities(F, air1[0], air1[1], y1[SJ_Y_V], g1);
    probe_at(&p, SLOPE_DS, ga);
    probe_at(&p, 1 - SLOPE_DS, gb);
    for (int j = 0; j < Q_COUNT; j++) {
        if (!(c >> j & 1u) || !(ga[j] > g0[j] && gb[j] > g1[j])) continue;
        double m = brent_max(&p, j), *t = target(F, j);
        if (j == Q_MMIN) {
            if (-m < *t) *t = -m;
        } else if (m > *t) {
            *t = m;
        }
    }
}

/* H, V and theta after the boost: their interior extremes. */
static void track_state(Flight *F, const Step *st)
{
    SjSummary *s = F->s;
    if (st->hi[SJ_Y_H] > s->H_max) {
        Inner e = inner_of(st, SJ_Y_H);
        if (e.hi > s->H_max) s->H_max = e.hi;
    }
    if (st->hi[SJ_Y_V] > s->V_max) {
        Inner e = inner_of(st, SJ_Y_V);
        if (e.hi > s->V_max) s->V_max = e.hi;
    }
    /* the basic segment's extremes lie inside the flight's */
    int basic = F->phase == PH_BASIC;
    double tmax = basic ? s->theta_max_basic : s->theta_max, tmin = basic ? s->theta_min_basic : s->theta_min;
    if (!(st->hi[SJ_Y_TH] > tmax || st->lo[SJ_Y_TH] < tmin)) return;
    Inner e = inner_of(st, SJ_Y_TH);
    if (e.hi > s->theta_max) s->theta_max = e.hi;
    if (e.lo < s->theta_min) s->theta_min = e.lo;
    if (!basic) return;
    if (e.hi > s->theta_max_basic) s->theta_max_basic = e.hi;
    if (e.lo < s->theta_min_basic) s->theta_min_basic = e.lo;
}

void sj_flight_track_step(Flight *F, double t0, const double *y0, const double *f0, double t1, const double *y1,
                          const double *f1, const SjForces *force1)
{
    int env = F->dyn.engine == SJ_ENG_RAMJET && F->isp->source != SJ_ISP_CONST;
    if (!env && !F->after_boost) return;
    double h = t1 - t0, h3 = h / 3;
    Step st; /* not zeroed: only H, V and theta's points are set and read */
    st.h = h, st.y0 = y0, st.f0 = f0, st.y1 = y1, st.f1 = f1;
    inner_points(&st, SJ_Y_H, h3);
    inner_points(&st, SJ_Y_V, h3);
    inner_points(&st, SJ_Y_TH, h3);
    if (F->after_boost) track_state(F, &st);
    if (env && (st.hi[SJ_Y_H] > F->s->envelope_H_max || st.lo[SJ_Y_H] < F->s->envelope_H_min)) {
        Inner e = inner_of(&st, SJ_Y_H);
        if (e.hi > F->s->envelope_H_max) F->s->envelope_H_max = e.hi;
        if (e.lo < F->s->envelope_H_min) F->s->envelope_H_min = e.lo;
    }
    if (F->cruise) return; /* the condition is the cruise's, the same at every instant */
    track_condition(F, &st, force1, env);
}

/* Schedule parameterisations (src/core/optim/param.h): the paper's lambda
 * transformation (instants increasing, ending exactly at T_k, lambda = 0.5
 * spacing them equally, successive intervals scaling by 1/lambda - 1),
 * duty burns that never merge, direct gaps and durations, round trips
 * x -> schedule -> x and schedule -> x -> schedule, and bad input. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "param.h"
#include "rng.h"
#include "tap.h"

static SjParam make(SjParamKind kind, int burns, double horizon, double tmax, double t0)
{
    SjParam p;
    SjParamSpec spec = {.kind = kind, .burns = burns, .horizon_s = horizon,
                        .burn_max_s = tmax, .t0_s = t0};
    SjErr err = {0};
    int rc = sj_param_init(&p, &spec, "opts", &err);
    if (rc < 0) tap_diag("init failed: %s", err.msg);
    return p;
}

/* a uniformly random point of the box */
static void random_x(const SjParam *p, SjRng *rng, double *x)
{
    for (int i = 0; i < p->dim; i++)
        x[i] = p->lower[i] + sj_rng_uniform(rng) * (p->upper[i] - p->lower[i]);
}

static double max_rel_diff(const double *a, const double *b, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]) / fmax(1, fabs(b[i])));
    return m;
}

static void test_layout(void)
{
    SjParam p = make(SJ_PARAM_PAPER, 15, 4000, 200, 0);
    tap_ok(p.dim == 29, "paper, 15 burns: 13 lambdas + 15 durations + T_k = 29 (got %d)", p.dim);
    char a[32], b[32], c[32];
    tap_ok(strcmp(sj_param_name(&p, 0, a, sizeof a), "lambda[1]") == 0 &&
               strcmp(sj_param_name(&p, 13, b, sizeof b), "t[1]") == 0 &&
               strcmp(sj_param_name(&p, 28, c, sizeof c), "T_k") == 0,
           "paper names: %s, %s, %s", a, b, c);
    SjErr err = {0};
    tap_ok(sj_param_check_bounds(&p, &err) == SJ_OK, "paper default bounds are valid");
    tap_ok(p.lower[0] == 0.2 && p.upper[0] == 0.8 && p.lower[13] == 2 && p.upper[13] == 200 &&
               p.lower[28] == 400 && p.upper[28] == 4000,
           "paper default box: lambda [0.2, 0.8], t [t_d/100, t_d], T_k [h/10, h]");

    SjParam d = make(SJ_PARAM_DUTY, 15, 4000, 200, 0);
    tap_ok(d.dim == 29 && strcmp(sj_param_name(&d, 13, a, sizeof a), "f[1]") == 0 &&
               d.lower[13] == 0.05 && d.upper[13] == 0.95,
           "duty: 29 parameters, f[i] in [0.05, 0.95]");
    SjParam r = make(SJ_PARAM_DIRECT, 15, 4000, 200, 0);
    tap_ok(r.dim == 30 && strcmp(sj_param_name(&r, 0, a, sizeof a), "gap[1]") == 0 &&
               strcmp(sj_param_name(&r, 29, b, sizeof b), "dur[15]") == 0 && r.lower[0] == 0 &&
               r.lower[2] == 2,
           "direct: 30 parameters gap/dur, gap[1] may be 0, later gaps >= burn_min");
    SjParam one = make(SJ_PARAM_PAPER, 1, 100, 50, 0);
    SjParam two = make(SJ_PARAM_PAPER, 2, 100, 50, 0);
    tap_ok(one.dim == 1 && two.dim == 3, "paper with 1 burn has x = [t_1], with 2: [t_1, t_2, T_k]");
}

static void test_paper_instants(void)
{
    SjParam p = make(SJ_PARAM_PAPER, 15, 4000, 200, 0);
    double x[SJ_PARAM_MAX_DIM], T[SJ_MAX_BURNS];
    sj_param_center(&p, x);
    x[28] = 3920;
    SjErr err = {0};
    int n = sj_param_instants(&p, x, T, &err);
    double worst = 0;
    for (int i = 0; i < n; i++) worst = fmax(worst, fabs(T[i] - 280.0 * i));
    tap_ok(n == 15 && worst < 1e-9,
           "lambda = 0.5 everywhere: T_i = (i-1) T_k/(n-1) equally spaced (max error %.2g s)",
           worst);

    /* random lambdas: increasing, start at T_0, end exactly at T_k, and each
     * interval is the previous one times (1/lambda - 1) */
    SjRng rng;
    sj_rng_seed(&rng, 42);
    int mono = 1, ends = 1, ratio_ok = 1;
    double worst_ratio = 0;
    SjParam q = make(SJ_PARAM_PAPER, 12, 5000, 100, 30);
    for (int trial = 0; trial < 200; trial++) {
        random_x(&q, &rng, x);
        n = sj_param_instants(&q, x, T, &err);
        if (n != 12) mono = 0;
        if (T[0] != 30 || T[n - 1] != x[q.dim - 1]) ends = 0;
        for (int i = 1; i < n; i++)
            if (!(T[i] > T[i - 1])) mono = 0;
        for (int j = 0; j + 2 < n; j++) {
            double r = (T[j + 2] - T[j + 1]) / (T[j + 1] - T[j]);
            double want = 1 / x[j] - 1;
            double rel = fabs(r - want) / want;
            worst_ratio = fmax(worst_ratio, rel);
            if (rel > 1e-9) ratio_ok = 0;
        }
    }
    tap_ok(mono, "200 random lambda vectors: instants strictly increasing");
    tap_ok(ends, "first instant is T_0 = 30 s and the last is exactly T_k (bitwise)");
    tap_ok(ratio_ok, "interval_{j+1} / interval_j = 1/lambda_j - 1 (worst rel %.2g)", worst_ratio);

    /* extreme lambdas near the domain edges still give increasing instants */
    SjParam e = make(SJ_PARAM_PAPER, 30, 5000, 100, 0);
    for (int i = 0; i < 28; i++) e.lower[i] = 1e-3, e.upper[i] = 0.999;
    tap_ok(sj_param_check_bounds(&e, &err) == SJ_OK, "lambda bounds [0.001, 0.999] accepted");
    for (int i = 0; i < 28; i++) x[i] = (i % 2) ? 0.999 : 0.001;
    for (int i = 28; i < 58; i++) x[i] = 1;
    x[58] = 5000;
    n = sj_param_instants(&e, x, T, &err);
    mono = n == 30 && T[29] == 5000;
    for (int i = 1; i < n; i++)
        if (!(T[i] > T[i - 1])) mono = 0;
    tap_ok(mono, "alternating lambda 0.001 / 0.999 over 30 burns: still increasing, ends at T_k");
}

static void test_paper_schedule(void)
{
    SjParam p = make(SJ_PARAM_PAPER, 5, 1000, 200, 0);
    double x[SJ_PARAM_MAX_DIM], back[SJ_PARAM_MAX_DIM];
    SjSchedule s;
    SjErr err = {0};
    /* lambda 0.5: instants 0, 200, 400, 600, 800; short burns stay apart */
    double x1[] = {0.5, 0.5, 0.5, 50, 60, 70, 80, 90, 800};
    int n = sj_param_to_schedule(&p, x1, &s, &err);
    tap_ok(n == 5 && s.burn[1].on_s == 200 && s.burn[1].off_s == 260 && s.burn[4].on_s == 800 &&
               s.burn[4].off_s == 890,
           "paper -> schedule: burns [T_i, T_i + t_i) (burn 2 {%g, %g})", s.burn[1].on_s,
           s.burn[1].off_s);
    tap_ok(sj_schedule_check(&s, "schedule", &err) == SJ_OK, "the schedule is valid");
    int adj = sj_param_from_schedule(&p, &s, back, &err);
    tap_ok(adj == 0 && max_rel_diff(back, x1, p.dim) < 1e-12,
           "schedule -> x gives the same x back (clamped %d, max rel diff %.2g)", adj,
           max_rel_diff(back, x1, p.dim));

    /* long burns overlap the next instant and merge: burns 1-3 become one */
    double x2[] = {0.5, 0.5, 0.5, 200, 200, 150, 80, 90, 800};
    n = sj_param_to_schedule(&p, x2, &s, &err);
    tap_ok(n == 3 && s.n == 3 && s.burn[0].on_s == 0 && s.burn[0].off_s == 550,
           "overlapping burns merge and the real count is reported (%d burns, first {%g, %g})",
           n, s.burn[0].on_s, s.burn[0].off_s);
    tap_ok(sj_schedule_check(&s, "schedule", &err) == SJ_OK, "the merged schedule is valid");
    tap_ok(sj_param_from_schedule(&p, &s, back, &err) == SJ_EINVAL && strstr(err.msg, "3 burns"),
           "a merged schedule has fewer burns than the parameterisation: %s", err.msg);

    /* random round trips over the box where the burns do not overlap */
    SjRng rng;
    sj_rng_seed(&rng, 7);
    SjParam q = make(SJ_PARAM_PAPER, 15, 4000, 100, 0);
    int trips = 0, good = 0;
    double worst = 0;
    for (int trial = 0; trial < 300; trial++) {
        random_x(&q, &rng, x);
        if (sj_param_to_schedule(&q, x, &s, &err) != 15) continue;
        trips++;
        if (sj_param_from_schedule(&q, &s, back, &err) != 0) continue;
        double d = max_rel_diff(back, x, q.dim);
        worst = fmax(worst, d);
        if (d < 1e-9) good++;
    }
    tap_ok(trips > 20 && good == trips,
           "paper x -> schedule -> x on %d random non-merging points (worst rel %.2g)", trips,
           worst);
}

static void test_duty(void)
{
    SjParam p = make(SJ_PARAM_DUTY, 15, 4000, 100, 0);
    /* widen f to the edge of its domain: burns still must not merge */
    for (int i = 13; i < 28; i++) p.lower[i] = 1e-6, p.upper[i] = 1 - 1e-12;
    SjErr err = {0};
    tap_ok(sj_param_check_bounds(&p, &err) == SJ_OK, "duty f bounds (1e-6, 1 - 1e-12) accepted");
    SjRng rng;
    sj_rng_seed(&rng, 99);
    double x[SJ_PARAM_MAX_DIM], back[SJ_PARAM_MAX_DIM];
    SjSchedule s;
    int never = 1, valid = 1;
    for (int trial = 0; trial < 2000; trial++) {
        random_x(&p, &rng, x);
        if (trial % 3 == 0)
            for (int i = 13; i < 28; i++) x[i] = p.upper[i];
        if (sj_param_to_schedule(&p, x, &s, &err) != 15) never = 0;
        if (sj_schedule_check(&s, "schedule", &err) != SJ_OK) valid = 0;
    }
    tap_ok(never, "duty: 2000 random points (a third with every f at 1 - 1e-12) keep 15 burns");
    tap_ok(valid, "duty schedules are valid (sorted, no overlap, positive lengths)");

    SjParam q = make(SJ_PARAM_DUTY, 4, 900, 100, 0);
    double x1[] = {0.5, 0.5, 0.25, 0.5, 0.75, 0.1, 900};
    int n = sj_param_to_schedule(&q, x1, &s, &err);
    tap_ok(n == 4 && s.burn[0].off_s == 75 && s.burn[1].off_s == 450 && s.burn[2].off_s == 825 &&
               s.burn[3].on_s == 900 && s.burn[3].off_s == 930,
           "duty: burn i lasts f_i (T_{i+1} - T_i); the last uses the interval before it");
    tap_ok(sj_param_from_schedule(&q, &s, back, &err) == 0 && max_rel_diff(back, x1, q.dim) < 1e-12,
           "duty: schedule -> x round trip");
    SjParam one = make(SJ_PARAM_DUTY, 1, 900, 100, 5);
    double x2[] = {0.4};
    n = sj_param_to_schedule(&one, x2, &s, &err);
    tap_ok(n == 1 && s.burn[0].on_s == 5 && s.burn[0].off_s == 45,
           "duty with one burn: f times t_d, starting at T_0");
}

static void test_direct(void)
{
    SjParam p = make(SJ_PARAM_DIRECT, 15, 4000, 200, 0);
    SjRng rng;
    sj_rng_seed(&rng, 3);
    double x[SJ_PARAM_MAX_DIM], back[SJ_PARAM_MAX_DIM];
    SjSchedule s, s2;
    SjErr err = {0};
    int all = 1;
    double worst = 0;
    for (int trial = 0; trial < 500; trial++) {
        random_x(&p, &rng, x);
        if (sj_param_to_schedule(&p, x, &s, &err) != 15 ||
            sj_schedule_check(&s, "schedule", &err) != SJ_OK ||
            sj_param_from_schedule(&p, &s, back, &err) != 0) {
            all = 0;
            continue;
        }
        worst = fmax(worst, max_rel_diff(back, x, p.dim));
    }
    tap_ok(all && worst < 1e-9,
           "direct: 500 random x give valid 15-burn schedules and round-trip (worst rel %.2g)",
           worst);

    /* a schedule typed in by a user: schedule -> x -> schedule */
    SjParam q = make(SJ_PARAM_DIRECT, 3, 1000, 200, 0);
    SjSchedule typed = {3, {{0, 85, 0}, {280, 365, 0}, {560, 640, 0}}};
    int adj = sj_param_from_schedule(&q, &typed, x, &err);
    tap_ok(adj == 0 && x[0] == 0 && x[1] == 85 && x[2] == 195 && x[3] == 85,
           "direct: {0,85},{280,365},{560,640} -> gap/dur 0, 85, 195, 85, ...");
    sj_param_to_schedule(&q, x, &s2, &err);
    int same = s2.n == 3;
    for (int i = 0; i < 3 && same; i++)
        same = s2.burn[i].on_s == typed.burn[i].on_s && s2.burn[i].off_s == typed.burn[i].off_s;
    tap_ok(same, "direct: and back to the same on/off times");

    /* a schedule outside the box is clamped, and says so */
    SjSchedule wide = {3, {{0, 85, 0}, {280, 665, 0}, {900, 950, 0}}};
    adj = sj_param_from_schedule(&q, &wide, x, &err);
    tap_ok(adj == 1 && x[3] == 200, "direct: a 385 s burn is clamped to t_d = 200 (%d clamped)",
           adj);

    /* paper from a schedule that does not start at T_0 */
    SjParam r = make(SJ_PARAM_PAPER, 3, 1000, 200, 0);
    SjSchedule late = {3, {{10, 85, 0}, {280, 365, 0}, {560, 640, 0}}};
    adj = sj_param_from_schedule(&r, &late, x, &err);
    tap_ok(adj == 1 && x[4] == 560, "paper: a first burn at 10 s is moved to T_0 (1 adjusted)");
}

static void test_bad(void)
{
    SjParam p;
    SjErr err = {0};
    SjParamSpec spec = {.kind = SJ_PARAM_PAPER, .burns = 0, .horizon_s = 1000, .burn_max_s = 100};
    tap_ok(sj_param_init(&p, &spec, "opts", &err) == SJ_EINVAL && strstr(err.msg, "opts.burns") &&
               strstr(err.msg, "got 0"),
           "0 burns: %s", err.msg);
    spec.burns = 5;
    spec.horizon_s = -1;
    tap_ok(sj_param_init(&p, &spec, "opts", &err) == SJ_EINVAL && strstr(err.msg, "horizon"),
           "negative horizon: %s", err.msg);
    spec.horizon_s = 1000;
    spec.burn_max_s = NAN;
    tap_ok(sj_param_init(&p, &spec, "opts", &err) == SJ_EINVAL && strstr(err.msg, "burn_max"),
           "NaN burn_max: %s", err.msg);
    spec.burn_max_s = 100;
    SjParamKind kind;
    tap_ok(sj_param_kind_parse("spline", &kind, "opts.param", &err) == SJ_EINVAL &&
               strstr(err.msg, "'spline'"),
           "unknown kind: %s", err.msg);
    tap_ok(sj_param_kind_parse("duty", &kind, "opts.param", &err) == SJ_OK && kind == SJ_PARAM_DUTY,
           "'duty' parses");

    sj_param_init(&p, &spec, "opts", &err);
    p.lower[0] = 0.7;
    p.upper[0] = 0.3;
    tap_ok(sj_param_check_bounds(&p, &err) == SJ_EINVAL && strstr(err.msg, "lambda[1]") &&
               strstr(err.msg, "lower 0.7 > upper 0.3"),
           "bounds upside down: %s", err.msg);
    p.lower[0] = 0;
    p.upper[0] = 0.8;
    tap_ok(sj_param_check_bounds(&p, &err) == SJ_EINVAL && strstr(err.msg, "(0, 1)"),
           "lambda bound 0 is outside (0, 1): %s", err.msg);
    p.lower[0] = NAN;
    tap_ok(sj_param_check_bounds(&p, &err) == SJ_EINVAL && strstr(err.msg, "NaN"),
           "NaN bound: %s", err.msg);
    sj_param_init(&p, &spec, "opts", &err);
    double x[SJ_PARAM_MAX_DIM];
    sj_param_center(&p, x);
    x[3] = -5;
    SjSchedule s;
    tap_ok(sj_param_to_schedule(&p, x, &s, &err) == SJ_EINVAL && strstr(err.msg, "t[1]"),
           "negative duration in x: %s", err.msg);
}

/* direct_throttle: direct's times and a throttle per burn */
static void test_direct_throttle(void)
{
    SjParam p = make(SJ_PARAM_DIRECT_THROTTLE, 3, 1000, 200, 0);
    char a[32];
    tap_ok(p.dim == 9 && !strcmp(sj_param_name(&p, 5, a, sizeof a), "throttle[2]") && p.lower[2] == 0.1 &&
               p.upper[2] == 1 && p.lower[1] == 2 && p.upper[1] == 200,
           "direct_throttle, 3 burns: 9 parameters, throttle[i] in [0.1, 1] (%s)", a);
    double x[9] = {10, 50, 0.5, 20, 30, 1, 5, 40, 0.25};
    SjSchedule s;
    memset(&s, 0, sizeof s);
    SjErr err = {0};
    int n = sj_param_to_schedule(&p, x, &s, &err);
    tap_ok(n == 3 && s.burn[0].on_s == 10 && s.burn[0].off_s == 60 && s.burn[0].throttle == 0.5 &&
               s.burn[1].on_s == 80 && s.burn[1].off_s == 110 && s.burn[1].throttle == 1 &&
               s.burn[2].on_s == 115 && s.burn[2].off_s == 155 && s.burn[2].throttle == 0.25,
           "x -> schedule: on/off as direct, each burn at its throttle");
    double back[9];
    tap_ok(sj_param_from_schedule(&p, &s, back, &err) == 0 && max_rel_diff(back, x, 9) == 0,
           "schedule -> x gives x back exactly");
    SjParam d = make(SJ_PARAM_DIRECT, 3, 1000, 200, 0);
    double xd[6];
    sj_param_center(&d, xd);
    n = sj_param_to_schedule(&d, xd, &s, &err);
    tap_ok(n == 3 && s.burn[0].throttle == 0 && s.burn[2].throttle == 0 && sj_burn_throttle(&s.burn[2]) == 1,
           "direct writes full throttle over a throttled schedule");
    SjSchedule full = {3, {{0, 85, 0}, {280, 365, 0}, {560, 640, 0}}};
    tap_ok(sj_param_from_schedule(&p, &full, back, &err) >= 0 && back[2] == 1 && back[8] == 1,
           "an on/off schedule reads as full throttle");

    p.upper[5] = 1.5;
    tap_ok(sj_param_check_bounds(&p, &err) == SJ_EINVAL && strstr(err.msg, "throttle[2]") && strstr(err.msg, "1]"),
           "a throttle bound above 1: %s", err.msg);
    p.upper[5] = 1;
    p.lower[5] = 0;
    tap_ok(sj_param_check_bounds(&p, &err) == SJ_EINVAL && strstr(err.msg, "throttle[2]"),
           "a throttle bound of 0: %s", err.msg);
    x[8] = 0;
    tap_ok(sj_param_to_schedule(&p, x, &s, &err) == SJ_EINVAL && strstr(err.msg, "throttle[3]"),
           "a throttle of 0 in x: %s", err.msg);

    SjParamSpec spec = {.kind = SJ_PARAM_DIRECT_THROTTLE, .burns = 2, .horizon_s = 100, .burn_max_s = 10,
                        .throttle_min = 0.3};
    tap_ok(sj_param_init(&p, &spec, "opts", &err) == SJ_OK && p.lower[2] == 0.3 && p.lower[5] == 0.3,
           "throttle_min sets the throttles' lower bound");
    spec.throttle_min = 1.5;
    tap_ok(sj_param_init(&p, &spec, "opts", &err) == SJ_EINVAL && strstr(err.msg, "opts.throttle_min"),
           "throttle_min above 1: %s", err.msg);
    spec.throttle_min = NAN;
    tap_ok(sj_param_init(&p, &spec, "opts", &err) == SJ_EINVAL && strstr(err.msg, "(got nan)"),
           "throttle_min NaN: %s", err.msg);
    SjParamKind kind;
    tap_ok(sj_param_kind_parse("direct_throttle", &kind, "opts.param", &err) == SJ_OK &&
               kind == SJ_PARAM_DIRECT_THROTTLE,
           "'direct_throttle' parses");

    /* merging burns: only at one throttle; at another the later starts where the earlier ends */
    SjSchedule m = {3, {{0, 100, 0.5}, {50, 150, 0.5}, {120, 200, 1}}};
    n = sj_schedule_normalize(&m);
    tap_ok(n == 2 && m.burn[0].off_s == 150 && m.burn[1].on_s == 150 && m.burn[1].off_s == 200 &&
               m.burn[1].throttle == 1 && sj_schedule_check(&m, "schedule", &err) == SJ_OK,
           "normalize merges burns at one throttle only");
}

int main(void)
{
    test_layout();
    test_paper_instants();
    test_paper_schedule();
    test_duty();
    test_direct();
    test_bad();
    test_direct_throttle();
    return tap_done();
}

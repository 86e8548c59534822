/* Engine-schedule parameterisations: a box-bounded vector x <-> an
 * SjSchedule (times in s from the start of the basic segment). Every x in
 * the bounds maps to a valid schedule, so a minimiser can search the box
 * freely. Three kinds:
 *
 *   paper   x = [lambda_1..lambda_{n-2}, t_1..t_n, T_k]
 *           The paper's transformation. The n on-instants run from
 *           T_1 = T_0 to T_n = T_k; successive intervals scale by
 *           (1/lambda_j - 1): (T_{j+2} - T_{j+1}) = (T_{j+1} - T_j)
 *           (1/lambda_j - 1), so lambda = 0.5 everywhere spaces them
 *           equally, and the last instant is exactly T_k. Burn i runs
 *           [T_i, T_i + t_i), 0 < t_i <= t_d; long burns may overlap and
 *           merge, and sj_param_to_schedule returns the real number.
 *           n = 1 has x = [t_1] (one burn at T_0); n = 2 has no lambda.
 *   duty    x = [lambda_1..lambda_{n-2}, f_1..f_n, T_k]
 *           The same instants; burn i lasts f_i (T_{i+1} - T_i) with
 *           0 < f_i < 1, so the n burns never touch. The last burn has no
 *           next instant: its reference interval is the one before it,
 *           T_n - T_{n-1} (the spacing continued); with n = 1 it is t_d.
 *   direct  x = [gap_1, dur_1, gap_2, dur_2, ..., gap_n, dur_n]
 *           Explicit on/off times: on_1 = T_0 + gap_1,
 *           off_i = on_i + dur_i, on_{i+1} = off_i + gap_{i+1}.
 *   direct_throttle
 *           x = [gap_1, dur_1, thr_1, ..., gap_n, dur_n, thr_n]
 *           direct's times, and each burn's throttle thr_i in (0, 1]
 *           (the fraction of the full fuel flow it burns at).
 *
 * The schedules of paper, duty and direct are at full throttle, the
 * paper's on/off.
 *
 * T_0 (t0_s) is fixed, 0 by default. Pure C, no allocation. */
#ifndef SJ_PARAM_H
#define SJ_PARAM_H

#include <stddef.h>

#include "schedule.h"
#include "sj_error.h"

#define SJ_PARAM_MAX_DIM (3 * SJ_MAX_BURNS)

typedef enum SjParamKind {
    SJ_PARAM_PAPER = 0,
    SJ_PARAM_DUTY = 1,
    SJ_PARAM_DIRECT = 2,
    SJ_PARAM_DIRECT_THROTTLE = 3
} SjParamKind;

/* The scenario-level numbers the default bounds come from. */
typedef struct SjParamSpec {
    SjParamKind kind;
    int burns;         /* n: 1 .. SJ_MAX_BURNS */
    double horizon_s;  /* > 0: span after T_0 where the instants lie (T_k <= T_0 + horizon) */
    double burn_max_s; /* t_d > 0: longest single burn */
    double burn_min_s; /* shortest burn, 0 <= .. < t_d; 0 means t_d / 100 */
    double t0_s;       /* T_0 >= 0: first instant (paper, duty) or origin of gap_1 (direct) */
    double throttle_min; /* direct_throttle: the lowest throttle, in (0, 1]; 0 means 0.1 */
} SjParamSpec;

typedef struct SjParam {
    SjParamKind kind;
    int burns;
    int dim;
    double t0_s;
    double horizon_s;
    double burn_max_s;
    double burn_min_s;
    double throttle_min;
    /* The box. sj_param_init sets the defaults below; a caller may
     * overwrite entries and must then call sj_param_check_bounds.
     *   lambda in [0.2, 0.8] (interval ratios 1/4 .. 4)
     *   t_i, dur_i in [burn_min, t_d];  f_i in [0.05, 0.95]
     *   T_k in [T_0 + horizon/10, T_0 + horizon]
     *   gap_1 in [0, G], gap_i in [burn_min, G], G = max(2 horizon/n, 2 burn_min)
 *   thr_i in [throttle_min, 1] */
    double lower[SJ_PARAM_MAX_DIM];
    double upper[SJ_PARAM_MAX_DIM];
} SjParam;

/* "paper", "duty", "direct", "direct_throttle"; NULL for an unknown kind. */
const char *sj_param_kind_name(SjParamKind kind);

/* Parses a kind name; errors name `field` ("opts.param: unknown
 * parameterisation 'x' (paper, duty, direct)"). */
int sj_param_kind_parse(const char *name, SjParamKind *kind, const char *field, SjErr *err);

/* Checks the spec and fills p with the dimension and the default box.
 * `field` prefixes messages ("opts"). */
int sj_param_init(SjParam *p, const SjParamSpec *spec, const char *field, SjErr *err);

/* Checks p->lower/upper: finite, lower <= upper, and inside the domain of
 * the kind (lambda and f in (0, 1), t and dur > 0, gaps >= 0, T_k > T_0),
 * so every x in the box is a valid schedule. Messages name
 * "bounds[i] (lambda[2])". */
int sj_param_check_bounds(const SjParam *p, SjErr *err);

/* Name of component i of x: "lambda[1]", "t[3]", "f[2]", "T_k", "gap[1]",
 * "dur[4]", "throttle[2]" (1-based, as a user reads them). Returns buf. */
const char *sj_param_name(const SjParam *p, int i, char *buf, size_t size);

/* The n on-instants T_1..T_n in s (paper and duty: increasing, T_1 = T_0,
 * T_n = T_k exactly; direct: on_i). Returns n, or SJ_EINVAL when x lies
 * outside the kind's domain. */
int sj_param_instants(const SjParam *p, const double *x, double *T, SjErr *err);

/* x -> schedule: builds the n burns and merges overlapping ones (paper
 * only; the other kinds cannot overlap inside their domain). Returns the
 * resulting number of burns (>= 1), or SJ_EINVAL for an x outside the
 * domain (the message names the component). */
int sj_param_to_schedule(const SjParam *p, const double *x, SjSchedule *s, SjErr *err);

/* schedule -> x, for an initial point: the schedule must be valid and have
 * exactly p->burns burns. The result is clamped into p->lower/upper; for
 * paper and duty a first on-time different from T_0 is replaced by T_0.
 * Returns how many components were clamped or replaced (0: the schedule is
 * represented exactly, so x -> schedule gives it back), or a negative
 * error. */
int sj_param_from_schedule(const SjParam *p, const SjSchedule *s, double *x, SjErr *err);

/* The middle of the box (paper/duty: lambda = 0.5, equal spacing). */
void sj_param_center(const SjParam *p, double *x);

#endif

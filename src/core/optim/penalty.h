/* The paper's composite penalty functional (Fomin, Aulchenko, Zvegintsev,
 * "Skip trajectory flight of a ramjet-powered hypersonic vehicle"):
 *
 *   Phi_comp = Phi0 [ sum_j k_j (phi_j/eps_j)^2
 *                   + sum_j k'_j (psi_j/eps'_j + |psi_j/eps'_j|)^2 + 1 ],
 *   Phi0 = 1 + Phi,
 *
 * for equality constraints phi_j(x) = 0 and inequality constraints
 * psi_j(x) <= 0. A constraint "holds" when |phi_j| <= eps_j, or
 * psi_j <= eps'_j. The coefficients k start at k0 and are raised (times
 * `raise`, at most k_max) while their constraint does not hold at the best
 * point, so the optimum of the composite moves onto the feasible set.
 * Pure arithmetic: no allocation, no I/O. */
#ifndef SJ_PENALTY_H
#define SJ_PENALTY_H

#include "sj_error.h"

#define SJ_MAX_CONSTRAINTS 64

typedef enum SjConKind {
    SJ_CON_LE = 0, /* psi(x) <= 0 */
    SJ_CON_EQ = 1  /* phi(x) = 0 */
} SjConKind;

/* One constraint as the caller declares it. The evaluation callback of a
 * minimiser returns its value (phi_j or psi_j) in constraints[j]. */
typedef struct SjConstraint {
    SjConKind kind;
    double eps;       /* accuracy eps_j (> 0), in the constraint's units */
    double k0;        /* initial penalty coefficient (>= 0; 0 means 1) */
    const char *name; /* for messages and reports; may be NULL; not owned */
} SjConstraint;

typedef struct SjPenalty {
    int n;
    SjConstraint con[SJ_MAX_CONSTRAINTS];
    double k[SJ_MAX_CONSTRAINTS]; /* current coefficients */
    double raise;                 /* factor applied by sj_penalty_raise (> 1) */
    double k_max;                 /* coefficients never exceed this */
} SjPenalty;

/* Copies n constraint declarations (n may be 0) and sets k = k0,
 * raise = 10, k_max = 1e12. Checks each declaration; errors name
 * `field`[j] ("constraints[2].eps: must be > 0 (got 0)"). */
int sj_penalty_init(SjPenalty *p, int n, const SjConstraint *con, const char *field,
                    SjErr *err);

/* Phi_comp for objective value phi and constraint values c[0..n-1].
 * The formula assumes Phi0 = 1 + phi > 0 (true for the paper's Phi = 1/L);
 * when Phi0 <= 0 the penalty is added instead (Phi0 + P), so a violation
 * still costs rather than pays. Non-finite phi or c give +HUGE_VAL. */
double sj_penalty_composite(const SjPenalty *p, double phi, const double *c);

/* The bracket's penalty sum P alone (0 when every constraint is met). */
double sj_penalty_sum(const SjPenalty *p, const double *c);

/* 1 when constraint j holds to its epsilon at value cj. */
int sj_penalty_holds(const SjPenalty *p, int j, double cj);

/* 1 when every constraint holds. */
int sj_penalty_feasible(const SjPenalty *p, const double *c);

/* Raises k_j (times p->raise, capped at k_max) for every constraint that
 * does not hold at c; returns how many coefficients changed. */
int sj_penalty_raise(SjPenalty *p, const double *c);

#endif

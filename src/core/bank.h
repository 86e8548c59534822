/* The bank angle: a constant, or a schedule of nodes in time (seconds from
 * the basic segment's start, the engine schedule's clock) interpolated
 * linearly and held at the ends.
 *
 * Why linear nodes rather than piecewise constant: a vehicle rolls at a
 * finite rate, and a continuous sigma(t) keeps the right-hand side
 * continuous, so the only irregularities are the slope's jumps at the
 * nodes; the flight's integrator ends a step at each of them (a cut event,
 * as at the atmosphere's layer bases) instead of stepping over a jump.
 * Before the basic segment (a boost) the first node's bank holds. */
#ifndef SJ_BANK_H
#define SJ_BANK_H

#include "sj_error.h"

/* The most nodes a schedule may have. */
#define SJ_BANK_MAXN 32

typedef struct SjBankSchedule {
    int n;                      /* 0: no schedule, the constant bank */
    double t[SJ_BANK_MAXN];     /* s from the basic segment's start, increasing, >= 0 */
    double sigma[SJ_BANK_MAXN]; /* rad, |sigma| < 90 deg */
} SjBankSchedule;

/* sigma at time tau (s from the basic segment's start; NaN: before it),
 * for a schedule with n >= 1. */
double sj_bank_at(const SjBankSchedule *b, double tau);

/* The nodes where sigma's slope jumps (a node between two equal slopes,
 * or an end node next to a flat piece, is none): their times into t
 * (SJ_BANK_MAXN), their number returned. */
int sj_bank_kinks(const SjBankSchedule *b, double *t);

/* Is the bank anything but 0, the constant c or any node? */
int sj_bank_nonzero(double c, const SjBankSchedule *b);

/* Checks the nodes: at most SJ_BANK_MAXN, finite, times >= 0 and
 * increasing, |sigma| < 90 deg. The message names field[i] and the value
 * (degrees, seconds). */
int sj_bank_check(const SjBankSchedule *b, const char *field, SjErr *err);

#endif

/* The peer benchmark's cases and skipjet's side of it, behind a C
 * interface the C++ peer can include (flight.h needs C's stdatomic.h). */
#ifndef SJ_PEER_CASES_H
#define SJ_PEER_CASES_H

#include "scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { PEER_NCASES = 4 };

/* Case c (0 replay, 1 Fig. 7, 2 Fig. 5 glide, 3 Fig. 6 cruise) into sc
 * with output.dt = 0; its name. */
const char *peer_case(int c, SjScenario *sc);

/* The work of one flight. */
typedef struct PeerRun {
    double range; /* m */
    long steps, rhs;
} PeerRun;

/* sc flown by skipjet's dopri5 (dop853 != 0: DOP853) at rtol = atol = tol. */
PeerRun peer_skipjet(const SjScenario *sc, int dop853, double tol);

/* Frees what peer_skipjet keeps between flights. */
void peer_skipjet_done(void);

/* Seconds of this thread's CPU time. */
double peer_cpu_s(void);

#ifdef __cplusplus
}
#endif

#endif

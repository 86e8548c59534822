/* A whole flight: boost (solid or hybrid, optional), basic segment
 * (constant-parameter cruise, skip flight with an engine schedule, or
 * none for a glide) and descent to the ground with the engine off. The
 * driver composes the dynamics, the integrator and the events, and fills a
 * trajectory: rows every output.dt (plus one at each engine switch and at
 * the end), the events, and the summary. */
#ifndef SJ_FLIGHT_H
#define SJ_FLIGHT_H

#include <stdatomic.h>

#include "scenario.h"
#include "trajectory.h"

/* Runs sc into tr (cleared first). cancel may be NULL; a non-zero value
 * stops the run (SJ_EINTR, end reason "interrupted"). Returns SJ_OK when
 * the flight ended by one of its stop conditions (see the summary's
 * end_reason), or a negative code with err naming the problem; the
 * trajectory then holds what was computed up to that point. */
int sj_simulate(const SjScenario *sc, atomic_int *cancel, SjTrajectory *tr, SjErr *err);

/* Bytes of the work space sj_simulate keeps in tr->work (allocated on the
 * first run when NULL). A caller that makes many trajectories may lend one
 * buffer of this size to each run and take it back afterwards. */
size_t sj_flight_work_size(void);

#endif

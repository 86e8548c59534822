/* Shared by the flight tests: one trajectory reused across runs, and a run
 * (with its rows made) that reports a failure as a TAP comment. */
#ifndef SJ_TEST_RUN_FLIGHT_H
#define SJ_TEST_RUN_FLIGHT_H

#include "flight.h"
#include "tap.h"

static SjTrajectory tr;

static int run(const SjScenario *sc)
{
    SjErr err = {0};
    int rc = sj_simulate(sc, NULL, &tr, &err);
    if (rc) tap_diag("simulate: %s", err.msg);
    /* the rows the tests read, made from the flight's steps */
    int rrc = sj_traj_rows(&tr, &err);
    if (rrc) tap_diag("rows: %s", err.msg);
    return rc ? rc : rrc;
}

#endif

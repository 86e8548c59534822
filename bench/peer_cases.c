/* skipjet's side of the peer benchmark (bench_peer.cpp): the cases, and a
 * flight through sj_simulate. */
#define _POSIX_C_SOURCE 200809L
#include "peer_cases.h"

#include <string.h>
#include <time.h>

#include "flight.h"

const char *peer_case(int c, SjScenario *sc)
{
    /* Fig. 7: H0 20 km, V0 1000 m/s, 600 kg with 360 kg fuel, K 3.5,
     * 15 burns of 85 s every 280 s, the cubic Table 1 */
    sj_scenario_fig7(sc);
    sc->output.dt = 0;
    switch (c) {
    case 0: /* the fixed-schedule replay: bilinear table, the edge value outside it */
        sc->engine.interp = SJ_INTERP_LINEAR;
        sc->engine.envelope = SJ_ENV_CLAMP;
        return "replay";
    case 2:
        sc->mode = SJ_MODE_GLIDE;
        sc->vehicle.fuel = 0;
        sc->start.V = 1500;
        return "fig5_glide";
    case 3:
        sc->mode = SJ_MODE_CRUISE;
        sc->start.V = 1500;
        return "fig6_cruise";
    default: return "fig7";
    }
}

static SjTrajectory tr;
static int tr_ready;

PeerRun peer_skipjet(const SjScenario *sc, int dop853, double tol)
{
    if (!tr_ready) sj_traj_init(&tr), tr_ready = 1;
    SjScenario s = *sc;
    s.integrator.method = dop853 ? SJ_METHOD_DOP853 : SJ_METHOD_DOPRI5;
    s.integrator.rtol = s.integrator.atol = tol;
    PeerRun r = {-1, 0, 0};
    if (sj_simulate(&s, NULL, &tr, NULL) == SJ_OK) r.range = tr.sum.range;
    r.steps = tr.sum.steps;
    r.rhs = tr.sum.rhs_evals;
    return r;
}

void peer_skipjet_done(void)
{
    if (tr_ready) sj_traj_free(&tr);
    tr_ready = 0;
}

double peer_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The scheduled bank angle: its interpolation (linear between nodes, held
 * at the ends) and its kinks (nodes where the slope jumps) against values
 * worked by hand, and a flight whose steps end at every kink instead of
 * straddling one (the integrator's cut events), the schedule's clock
 * starting with the basic segment. */
#include <math.h>
#include <string.h>

#include "bank.h"
#include "earth.h"
#include "row_store.h"
#include "run_flight.h"

static SjBankSchedule nodes(int n, const double *t, const double *deg)
{
    SjBankSchedule b = {.n = n};
    for (int i = 0; i < n; i++) b.t[i] = t[i], b.sigma[i] = deg[i] * SJ_DEG;
    return b;
}

static void interpolation(void)
{
    const double t[] = {100, 200, 400, 500}, d[] = {0, 20, 20, -10};
    SjBankSchedule b = nodes(4, t, d);
    tap_ok(sj_bank_at(&b, NAN) == 0 && sj_bank_at(&b, 0) == 0 && sj_bank_at(&b, 100) == 0,
           "before the first node (and before the basic segment) the first node's bank holds");
    tap_close(sj_bank_at(&b, 150), 10 * SJ_DEG, 1e-15, "half way from 0 to 20 deg: 10 deg");
    tap_ok(sj_bank_at(&b, 300) == b.sigma[1], "a flat piece is exactly its value");
    tap_close(sj_bank_at(&b, 475), -2.5 * SJ_DEG, 1e-14, "3/4 of the way from 20 to -10 deg: -2.5 deg");
    tap_ok(sj_bank_at(&b, 500) == b.sigma[3] && sj_bank_at(&b, 1e6) == b.sigma[3], "after the last node it holds");
    double k[SJ_BANK_MAXN];
    int nk = sj_bank_kinks(&b, k);
    tap_ok(nk == 4 && k[0] == 100 && k[1] == 200 && k[2] == 400 && k[3] == 500, "four kinks: every node (%d)", nk);
    const double t2[] = {0, 100, 200, 300}, d2[] = {5, 5, 15, 25};
    b = nodes(4, t2, d2);
    nk = sj_bank_kinks(&b, k);
    tap_ok(nk == 2 && k[0] == 100 && k[1] == 300, "a node inside a straight line or a flat end is no kink (%d)", nk);
    const double t3[] = {0, 50}, d3[] = {7, 7};
    b = nodes(2, t3, d3);
    tap_ok(sj_bank_kinks(&b, k) == 0, "a constant schedule has no kinks");
    tap_ok(!sj_bank_nonzero(0, &(SjBankSchedule){.n = 2}) && sj_bank_nonzero(0, &b) && sj_bank_nonzero(0.1, &(SjBankSchedule){0}),
           "zero nodes are no bank, a non-zero node or constant is");
}

/* Is there a step end within tol of every kink, and no step across one? */
static int steps_end_at(const double *kink, int nk, double t_basic, double tol, int *straddles)
{
    const SjRowStore *st = tr.store;
    int found = 0;
    *straddles = 0;
    for (int j = 0; j < nk; j++) {
        double tk = t_basic + kink[j];
        int at = 0;
        for (size_t i = 0; i < st->nk; i++) {
            double t1 = st->knot[i * (size_t)st->stride];
            if (fabs(t1 - tk) <= tol) at = 1;
            if (i > 0 && (st->meta[i] & 3) == SJ_KNOT_STEP) {
                double t0 = st->knot[(i - 1) * (size_t)st->stride];
                if (t0 < tk - tol && t1 > tk + tol) (*straddles)++;
            }
        }
        found += at;
    }
    return found;
}

static void flight_cuts(int late)
{
    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.mode = SJ_MODE_GLIDE;
    const double t[] = {0, 73.3, 211.7, 350.1}, d[] = {0, 30, 30, -15};
    sc.vehicle.bank_nodes = nodes(4, t, d);
    if (late) sc.start.t = 1000; /* the schedule's clock starts with the basic segment */
    sc.output.dt = 10;
    tap_ok(run(&sc) == 0, "%s: a glide with a scheduled bank flies", late ? "start.t = 1000 s" : "start.t = 0");
    double k[SJ_BANK_MAXN];
    int nk = sj_bank_kinks(&sc.vehicle.bank_nodes, k), straddles;
    int at = steps_end_at(k, nk, tr.sum.t_basic, 1e-6, &straddles);
    /* the first kink is where the segment starts: a step starts there */
    tap_ok(at == nk && straddles == 0 && tr.cost.ode.steps_cut >= nk - 1,
           "%s: a step ends at each of the %d kinks (%d), none straddles one (%d), %ld steps cut", late ? "start.t = 1000 s" : "start.t = 0",
           nk, at, straddles, tr.cost.ode.steps_cut);
}

int main(void)
{
    interpolation();
    flight_cuts(0);
    flight_cuts(1);
    return tap_done();
}

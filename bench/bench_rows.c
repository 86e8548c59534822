/* Rows on demand (key=value lines, never a test): the Fig. 7 flight at
 * output.dt 0, 1 and 0.1 s without and with its rows made, the time to
 * make the rows of a flown trajectory (warm: the trajectory's buffers kept
 * from a run before; cold: a new trajectory, its buffers allocated), and
 * the bytes a trajectory holds with its steps only and with its rows.
 * CPU time; SJ_BENCH_S sets the seconds spent timing each case (0.5). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "flight.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double budget_s(void)
{
    const char *s = getenv("SJ_BENCH_S");
    double b = s ? atof(s) : 0.5;
    return b > 0 ? b : 0.5;
}

/* microseconds per flight of sc into tr (its buffers kept), rows made when rows */
static double us_per_flight(const SjScenario *sc, SjTrajectory *tr, int rows)
{
    double b = budget_s(), t0 = now(), t;
    long n = 0;
    do {
        sj_simulate(sc, NULL, tr, NULL);
        if (rows) sj_traj_rows(tr, NULL);
        n++;
    } while ((t = now() - t0) < b);
    return t / (double)n * 1e6;
}

/* milliseconds to make the rows of a flown trajectory: warm (tr's rows
 * made again in the buffers of the time before) or cold (a new trajectory
 * each time; its flight not timed) */
static double ms_rows(const SjScenario *sc, int cold, size_t *rows)
{
    double b = budget_s(), spent = 0;
    long n = 0;
    SjTrajectory tr;
    sj_traj_init(&tr);
    sj_simulate(sc, NULL, &tr, NULL);
    do {
        if (cold) {
            sj_traj_free(&tr);
            sj_simulate(sc, NULL, &tr, NULL);
        } else {
            tr.lazy = 1; /* the knots are still there: make the rows again */
        }
        double t0 = now();
        sj_traj_rows(&tr, NULL);
        spent += now() - t0;
        n++;
    } while (spent < b);
    *rows = tr.n;
    sj_traj_free(&tr);
    return spent / (double)n * 1e3;
}

int main(void)
{
    SjScenario sc;
    SjTrajectory tr;
    sj_traj_init(&tr);
    const double dts[] = {0, 1, 0.1};
    sj_scenario_fig7(&sc);
    sc.output.dt = 0;
    double alone = us_per_flight(&sc, &tr, 0);
    for (int i = 0; i < 3; i++) {
        sj_scenario_fig7(&sc);
        sc.output.dt = dts[i];
        double lazy = i ? us_per_flight(&sc, &tr, 0) : alone;
        double made = us_per_flight(&sc, &tr, 1);
        SjTrajectory one;
        sj_traj_init(&one);
        sj_simulate(&sc, NULL, &one, NULL);
        size_t b_steps = sj_traj_bytes(&one);
        sj_traj_rows(&one, NULL);
        printf("case=fig7_rows via=c output_dt=%g us_per_flight=%.1f us_with_rows=%.1f ratio_to_no_rows=%.3f "
               "ratio_with_rows=%.3f rows=%zu steps=%ld bytes_steps=%zu bytes_with_rows=%zu\n",
               dts[i], lazy, made, lazy / alone, made / alone, one.n, one.sum.steps, b_steps, sj_traj_bytes(&one));
        sj_traj_free(&one);
    }
    sj_scenario_fig7(&sc);
    sc.output.dt = 0.1;
    size_t rows;
    double warm = ms_rows(&sc, 0, &rows);
    double cold = ms_rows(&sc, 1, &rows);
    printf("case=fig7_materialise output_dt=0.1 rows=%zu ms_warm=%.3f ms_cold=%.3f ns_per_row_warm=%.1f\n", rows, warm,
           cold, warm * 1e6 / (double)rows);
    sj_traj_free(&tr);
    return 0;
}

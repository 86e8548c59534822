/* skipjet command line (placeholder until the Lua front end lands):
 * runs the default scenario and prints its summary. */
#include <stdio.h>
#include <string.h>

#include "earth.h"
#include "flight.h"

int main(int argc, char **argv)
{
    if (argc > 1 && (!strcmp(argv[1], "--version") || !strcmp(argv[1], "-V"))) {
        printf("skipjet %s\n", SKIPJET_VERSION);
        return 0;
    }
    SjScenario sc;
    sj_scenario_default(&sc);
    SjTrajectory tr;
    sj_traj_init(&tr);
    SjErr err = {0};
    int rc = sj_simulate(&sc, NULL, &tr, &err);
    if (rc) {
        fprintf(stderr, "skipjet: %s\n", err.msg);
        return 1;
    }
    const SjSummary *s = &tr.sum;
    printf("scenario %s: %s, end %s\n", sc.name, sj_mode_name(sc.mode), sj_end_names[s->end_reason]);
    printf("range %.1f km (basic %.1f, descent %.1f), duration %.1f s\n", s->range / 1e3,
           s->range_basic / 1e3, s->range_descent / 1e3, s->duration);
    printf("burns %d, burn time %.1f s, fuel used %.2f kg, mean speed %.1f m/s\n", s->burns,
           s->burn_time, s->fuel_used, s->mean_speed);
    printf("H %.2f..%.2f km, V max %.1f m/s, theta %.2f..%.2f deg, Q %.4g J/m^2\n", s->H_min / 1e3,
           s->H_max / 1e3, s->V_max, s->theta_min / SJ_DEG, s->theta_max / SJ_DEG, s->Q);
    printf("steps %ld, rhs %ld, rows %zu, events %zu\n", s->steps, s->rhs_evals, tr.n, tr.nev);
    sj_traj_free(&tr);
    return 0;
}

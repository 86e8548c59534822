/* Aerodynamic tables: exact on the nodes, exact for bilinear data (both
 * interpolations, 1-D and 2-D), a constant table the constant bit for
 * bit, the envelope policies, and the schema's checks of a table. */
#include <string.h>

#include "aero_table.h"
#include "scenario.h"
#include "tap.h"

static double bilinear(double M, double H) { return 0.2 + 0.05 * M + 1e-5 * H + 3e-6 * M * H; }

static void grid2(SjGrid *g)
{
    static const double M[] = {0.5, 1, 2, 3.5, 6}, H[] = {0, 5000, 12000, 30000};
    memset(g, 0, sizeof *g);
    g->nM = 5, g->nH = 4;
    for (int i = 0; i < 5; i++) g->M[i] = M[i];
    for (int j = 0; j < 4; j++) g->H_m[j] = H[j];
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < 4; j++) g->v[i][j] = bilinear(M[i], H[j]);
}

int main(void)
{
    SjGrid g;
    grid2(&g);
    for (int k = 0; k < 2; k++) {
        SjInterp in = k ? SJ_INTERP_LINEAR : SJ_INTERP_CUBIC;
        SjAeroTable t;
        sj_aero_table_init(&t, &g, in, SJ_ENV_CLAMP);
        double node = 0, inside = 0;
        for (int i = 0; i < g.nM; i++)
            for (int j = 0; j < g.nH; j++) node = fmax(node, fabs(sj_aero_table_eval(&t, g.M[i], g.H_m[j], NULL) - g.v[i][j]));
        for (double M = 0.5; M <= 6; M += 0.173)
            for (double H = 0; H <= 30000; H += 1231)
                inside = fmax(inside, fabs(sj_aero_table_eval(&t, M, H, NULL) - bilinear(M, H)) / bilinear(M, H));
        tap_ok(node == 0, "%s 2-D: exact on the 20 nodes (max error %.3g)", k ? "linear" : "cubic", node);
        tap_ok(inside < 1e-14, "%s 2-D: bilinear data reproduced between the nodes (max rel %.3g)", k ? "linear" : "cubic",
               inside);
    }
    /* 1-D: linear data exact, the envelope policies */
    SjGrid l = {.nM = 4, .nH = 0, .M = {1, 2, 4, 8}, .v = {{1.2}, {1.4}, {1.8}, {2.6}}}; /* 1 + 0.2 M */
    SjAeroTable c, e;
    sj_aero_table_init(&c, &l, SJ_INTERP_CUBIC, SJ_ENV_CLAMP);
    sj_aero_table_init(&e, &l, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE);
    double worst = 0;
    for (double M = 1; M <= 8; M += 0.01) worst = fmax(worst, fabs(sj_aero_table_eval(&c, M, 1e4, NULL) - (1 + 0.2 * M)));
    tap_ok(worst < 1e-14, "cubic 1-D: linear data reproduced (max error %.3g)", worst);
    int out = 0;
    tap_ok(sj_aero_table_eval(&c, 10, 0, &out) == 2.6 && out == 1, "clamp: the edge value beyond the last M, outside");
    tap_ok(sj_aero_table_eval(&c, 0.2, 0, &out) == 1.2 && out == 1, "clamp: the edge value before the first M");
    tap_close(sj_aero_table_eval(&e, 10, 0, &out), 3.0, 1e-14, "extrapolate: the edge cell's line continues");
    tap_ok(sj_aero_table_eval(&e, 1, 1e9, &out) == 1.2 && out == 0, "a 1-D table ignores H");
    SjGrid down = {.nM = 2, .nH = 0, .M = {1, 2}, .v = {{1}, {0.5}}};
    sj_aero_table_init(&e, &down, SJ_INTERP_LINEAR, SJ_ENV_EXTRAPOLATE);
    tap_ok(sj_aero_table_eval(&e, 5, 0, NULL) == 0, "extrapolate is floored at zero");
    /* a constant table: the constant, bit for bit, everywhere */
    SjGrid k = {.nM = 3, .nH = 2, .M = {0, 3.3, 10}, .H_m = {0, 7e4}};
    for (int i = 0; i < 3; i++) k.v[i][0] = k.v[i][1] = 0.3;
    int same = 1;
    for (int q = 0; q < 2; q++) {
        SjAeroTable t;
        sj_aero_table_init(&t, &k, q ? SJ_INTERP_LINEAR : SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE);
        for (double M = -1; M <= 12; M += 0.0137)
            for (double H = -1000; H <= 8e4; H += 3701) same &= sj_aero_table_eval(&t, M, H, NULL) == 0.3;
    }
    tap_ok(same, "a constant table gives the constant bit for bit, inside and outside");
    /* the schema checks a given table */
    SjScenario sc;
    sj_scenario_fig7(&sc);
    SjErr err = {0};
    sc.vehicle.has_K_table = 1;
    sc.vehicle.K_table = (SjGrid){.nM = 2, .M = {1, 2}, .v = {{2}, {-1}}};
    tap_ok(sj_scenario_check(&sc, &err) && strstr(err.msg, "vehicle.K_table.K[2]: must be in [0, 100] (got -1)"),
           "a negative K in a table: %s", err.msg);
    sc.vehicle.K_table = (SjGrid){.nM = 1, .M = {1}, .v = {{2}}};
    tap_ok(sj_scenario_check(&sc, &err) && strstr(err.msg, "vehicle.K_table: needs 2 to 32 nodes per axis"),
           "one node: %s", err.msg);
    sc.vehicle.has_K_table = 0;
    sc.vehicle.has_cx_table = 1;
    sc.vehicle.cx_table = (SjGrid){.nM = 2, .nH = 2, .M = {1, 2}, .H_m = {0, 0}, .v = {{0.3, 0.3}, {0.3, 0.3}}};
    tap_ok(sj_scenario_check(&sc, &err) && strstr(err.msg, "vehicle.cx_table.H[2]: must be in [0, 1e+06] m and increasing"),
           "an altitude axis not increasing: %s", err.msg);
    return tap_done();
}

/* A trajectory's columns in one block (row_block.h): rows pushed past the
 * block's growth keep their values, a column taken up later keeps the
 * others', and a new trajectory's rows go into the block a freed one gave
 * back (fresh memory's page faults were most of the time of making many
 * rows). */
#include <string.h>

#include "flight.h"
#include "tap.h"

static double value(int c, size_t i) { return (double)c * 1e6 + (double)i; }

static int all_kept(const SjTrajectory *tr)
{
    for (int c = 0; c < SJ_NCOLS; c++)
        for (size_t i = 0; sj_traj_has(tr, c) && i < tr->n; i++)
            if (tr->col[c][i] != value(c, i)) return 0;
    return 1;
}

int main(void)
{
    SjTrajectory tr;
    sj_traj_init(&tr);
    double row[SJ_NCOLS];
    int ok = 1;
    for (size_t i = 0; i < 5000 && ok; i++) {
        for (int c = 0; c < SJ_NCOLS; c++) row[c] = value(c, i);
        ok = sj_traj_push_row(&tr, row) == SJ_OK;
    }
    tap_ok(ok && tr.n == 5000 && all_kept(&tr), "5000 rows pushed through the block's growth keep their values");
    tap_ok(sj_traj_set_columns(&tr, SJ_COLS_PAPER | SJ_COLS_NOSE) == SJ_OK && sj_traj_has(&tr, SJ_COL_Q_NOSE) &&
               tr.n == 5000,
           "a column taken up later has its buffer");
    for (int c = 0; c < SJ_NCOLS; c++) /* the new columns' rows */
        for (size_t i = 0; !(SJ_COLS_PAPER >> c & 1u) && sj_traj_has(&tr, c) && i < tr.n; i++) tr.col[c][i] = value(c, i);
    tap_ok(all_kept(&tr), "and the other columns kept their rows in the new layout");
    tap_ok(sj_traj_set_columns(&tr, SJ_COLS_PAPER) == SJ_OK && tr.col[SJ_COL_Q_NOSE] == NULL && all_kept(&tr),
           "a column given up has no buffer, the others keep their rows");
    sj_traj_free(&tr);

    SjScenario sc;
    sj_scenario_fig7(&sc);
    sc.output.dt = 0.1;
    SjTrajectory a, b;
    sj_traj_init(&a);
    sj_traj_init(&b);
    int rc = sj_simulate(&sc, NULL, &a, NULL) || sj_traj_rows(&a, NULL);
    double *block = a.block, H = a.col[SJ_COL_H][a.n / 2];
    size_t n = a.n;
    sj_traj_free(&a);
    rc = rc || sj_simulate(&sc, NULL, &b, NULL) || sj_traj_rows(&b, NULL);
    tap_ok(!rc && b.n == n && b.block == block && b.col[SJ_COL_H][n / 2] == H,
           "a new trajectory's %zu rows go into the block the freed one gave back, the same rows", n);
    sj_traj_free(&b);
    return tap_done();
}

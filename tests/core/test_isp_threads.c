/* The Isp patches built once per table (isp_patches.h) and the cell of the
 * last evaluation, from several threads at once (build-tsan runs this in
 * the 'threads' suite): every model's patches are the ones built afresh
 * for its table, bit for bit, while threads prepare models of Table 1 and
 * of more other tables than are kept (so kept ones are replaced under
 * them), and each thread's walk with its own cell gives the values of the
 * same walk alone. */
#include <math.h>
#include <pthread.h>
#include <string.h>

#include "isp.h"
#include "isp_patches.h"
#include "tap.h"

enum { NTHREADS = 4, NTABLES = 12, ROUNDS = 60, WALK = 3000 };

static SjIspTable tables[NTABLES];
static double walk_alone[NTABLES][WALK];

/* Table 1 (k = 0) and Table 1 scaled by 1 + k / 100 */
static void make_tables(void)
{
    for (int k = 0; k < NTABLES; k++) {
        tables[k] = *sj_isp_table1();
        for (int i = 0; i < tables[k].nM; i++)
            for (int j = 0; j < tables[k].nH; j++) tables[k].isp[i][j] *= 1 + k / 100.0;
    }
}

static int same_patches(const SjIspModel *a, const SjIspModel *b)
{
    for (int i = 0; i + 1 < a->tab.nM; i++)
        if (memcmp(a->patch[i], b->patch[i], sizeof(double) * 16 * (size_t)(a->tab.nH - 1))) return 0;
    return 1;
}

static void walk(const SjIspModel *m, double *out)
{
    SjIspCell c = {0, 0};
    for (int s = 0; s < WALK; s++) {
        double M = 4.5 + 1.8 * sin(0.021 * s), H = 21000 + 20000 * sin(0.013 * s);
        out[s] = sj_isp_eval_near(m, M, H, NULL, &c);
    }
}

typedef struct {
    int id, bad_patches, bad_walks, inits;
} Job;

static void *worker(void *arg)
{
    Job *j = arg;
    static __thread SjIspModel m, fresh;
    static __thread double got[WALK];
    for (int r = 0; r < ROUNDS; r++) {
        int k = (r * 5 + j->id * 3) % NTABLES;
        if (sj_isp_init(&m, &tables[k], SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE, 0, NULL)) continue;
        fresh = m;
        sj_isp_patches_build(&fresh);
        j->bad_patches += !same_patches(&m, &fresh);
        walk(&m, got);
        j->bad_walks += memcmp(got, walk_alone[k], sizeof got) != 0;
        j->inits++;
    }
    return NULL;
}

int main(void)
{
    make_tables();
    /* the walks alone, on models whose patches are built afresh */
    static SjIspModel m;
    for (int k = 0; k < NTABLES; k++) {
        sj_isp_init(&m, &tables[k], SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE, 0, NULL);
        sj_isp_patches_build(&m);
        walk(&m, walk_alone[k]);
    }
    pthread_t th[NTHREADS];
    Job jobs[NTHREADS];
    for (int i = 0; i < NTHREADS; i++) {
        jobs[i] = (Job){i, 0, 0, 0};
        pthread_create(&th[i], NULL, worker, &jobs[i]);
    }
    int bad_p = 0, bad_w = 0, inits = 0;
    for (int i = 0; i < NTHREADS; i++) {
        pthread_join(th[i], NULL);
        bad_p += jobs[i].bad_patches, bad_w += jobs[i].bad_walks, inits += jobs[i].inits;
    }
    tap_ok(inits == NTHREADS * ROUNDS, "%d models prepared on %d threads", inits, NTHREADS);
    tap_ok(bad_p == 0, "every model's patches equal its table's built afresh (%d differ)", bad_p);
    tap_ok(bad_w == 0, "every thread's walk with its own cell equals the walk alone (%d differ)", bad_w);
    /* the built-in table through NULL: Table 1's patches */
    sj_isp_init(&m, NULL, SJ_ISP_TABLE, SJ_INTERP_CUBIC, SJ_ENV_EXTRAPOLATE, 0, NULL);
    SjIspModel fresh = m;
    sj_isp_patches_build(&fresh);
    tap_ok(same_patches(&m, &fresh), "Table 1 (tab NULL): the patches built once equal fresh ones");
    return tap_done();
}

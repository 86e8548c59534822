/* The parts of `skipjet sweep` (sweep_cmd.c) that the MPI work queue
 * (sweep_mpi.c) shares: the run's state, the plan's reading, the output
 * folder, the evaluation of a point, the sink that appends rows and
 * checkpoints, and the closing statistics. */
#ifndef SJ_SWEEP_RUN_H
#define SJ_SWEEP_RUN_H

#include <lua.h>

#include "batch.h"
#include "config.h"
#include "lbatch.h"
#include "lprogress.h"
#include "sweep_files.h"
#include "sweep_lua.h"
#include "sweep_shard.h"

typedef struct Sweep {
    const char *plan_path, *out, *shard_spec;
    int threads, resume, quiet, shards_opt;
    long chunk;
    char dir[4096], points[4200];
    lua_State *L;
    LPlan *lp;
    SjShard shard;
    SjManifest m;
    int fd;
    long base;             /* index of the engine's item 0 */
    SjPlanWork *work;
    int nwork;
    SjSweepWorkers *workers;
    char *buf;             /* one chunk's rows */
    size_t bufcap;
    SjlProgress prog;
    SjCancelFlag *cancel;
    double last_commit;    /* when the manifest was last rewritten */
    double checkpoint_s;   /* at most this often (SKIPJET_CHECKPOINT_S, default 1 s) */
} Sweep;

double sj_now(void);
/* Each returns 0 or an exit status, the message printed. */
int sj_sweep_read_plan(Sweep *s);
int sj_sweep_prepare(Sweep *s);
/* Fills b for the points s->m.next .. s->m.end - 1 (the engine's item k
 * is point s->base + k) and the per-thread work spaces. */
int sj_sweep_setup(Sweep *s, SjBatch *b);
int sj_sweep_finish(Sweep *s);
/* SjBatch callbacks with a Sweep as ud. */
int sj_sweep_eval(void *ud, int thread, long i, void *rec, SjErr *err);
int sj_sweep_sink(void *ud, long first, long count, const void *recs, SjErr *err);
void sj_sweep_progress(void *ud, long done, long n);

#if SJ_HAVE_MPI
/* Under an MPI launcher with more than one rank: the work queue (rank 0
 * hands out chunks and writes, every rank computes). Returns the exit
 * status, or -1 when this is not an MPI run of several ranks (then the
 * ordinary path runs; MPI is finalised by sj_sweep_mpi_end). */
int sj_sweep_mpi_init(int *argc, char ***argv, int *rank, int *size);
int sj_sweep_mpi_run(Sweep *s, int rank, int size, int status);
void sj_sweep_mpi_end(void);
#endif

#endif

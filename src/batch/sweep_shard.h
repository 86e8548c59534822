/* Which shard of a plan this process runs: --shard K/N, or the job
 * engine's environment when none is given: Slurm job arrays
 * (SLURM_ARRAY_TASK_ID, _MIN, _STEP, _COUNT), Kubernetes indexed jobs
 * (JOB_COMPLETION_INDEX, 0-based, with the count from --shards N or
 * SKIPJET_SHARDS), MPI launchers' rank and size (OMPI_COMM_WORLD_RANK /
 * _SIZE, PMI_RANK / PMI_SIZE) when the MPI work queue is not in use. */
#ifndef SJ_SWEEP_SHARD_H
#define SJ_SWEEP_SHARD_H

#include "sj_error.h"

typedef struct SjShard {
    int k, count;       /* 1-based k of count */
    char source[64];    /* "--shard", "SLURM_ARRAY_TASK_ID", ..., "" for 1/1 */
} SjShard;

/* "K/N" with 1 <= K <= N. */
int sj_shard_parse(const char *spec, SjShard *s, SjErr *err);

/* spec may be NULL (then the environment decides); shards_opt is --shards
 * (0: not given); use_mpi_env 0 when the MPI queue owns the ranks. */
int sj_shard_resolve(const char *spec, int shards_opt, int use_mpi_env, SjShard *s, SjErr *err);

#endif

#include "sweep_shard.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int parse_int(const char *s, long *v)
{
    if (!s || !*s) return -1;
    char *end;
    errno = 0;
    *v = strtol(s, &end, 10);
    return (*end || errno || *v < INT_MIN || *v > INT_MAX) ? -1 : 0;
}

static int check(SjShard *s, long k, long n, const char *what, SjErr *err)
{
    if (n < 1) return sj_err(err, SJ_EINVAL, "%s: the shard count must be >= 1 (got %ld)", what, n);
    if (k < 1 || k > n) return sj_err(err, SJ_EINVAL, "%s: shard %ld of %ld: K must be in 1..N", what, k, n);
    s->k = (int)k;
    s->count = (int)n;
    snprintf(s->source, sizeof s->source, "%s", what);
    return SJ_OK;
}

int sj_shard_parse(const char *spec, SjShard *s, SjErr *err)
{
    const char *slash = strchr(spec, '/');
    char a[32];
    long k, n;
    if (!slash || (size_t)(slash - spec) >= sizeof a)
        return sj_err(err, SJ_EINVAL, "--shard %s: expected K/N (e.g. 2/8)", spec);
    memcpy(a, spec, (size_t)(slash - spec));
    a[slash - spec] = 0;
    if (parse_int(a, &k) || parse_int(slash + 1, &n))
        return sj_err(err, SJ_EINVAL, "--shard %s: expected K/N with whole numbers (e.g. 2/8)", spec);
    char what[64];
    snprintf(what, sizeof what, "--shard %.40s", spec);
    return check(s, k, n, what, err);
}

static int env_int(const char *name, long *v, SjErr *err)
{
    const char *s = getenv(name);
    if (!s) return 1;
    if (parse_int(s, v)) return sj_err(err, SJ_EINVAL, "%s=%s: not a whole number", name, s);
    return 0;
}

int sj_shard_resolve(const char *spec, int shards_opt, int use_mpi_env, SjShard *s, SjErr *err)
{
    memset(s, 0, sizeof *s);
    s->k = s->count = 1;
    if (spec) return sj_shard_parse(spec, s, err);
    long id, lo = 0, step = 1, n;
    int rc = env_int("SLURM_ARRAY_TASK_ID", &id, err);
    if (rc < 0) return rc;
    if (rc == 0) {
        if ((rc = env_int("SLURM_ARRAY_TASK_COUNT", &n, err)) != 0)
            return rc < 0 ? rc : sj_err(err, SJ_EINVAL, "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
        if (env_int("SLURM_ARRAY_TASK_MIN", &lo, err) < 0 || env_int("SLURM_ARRAY_TASK_STEP", &step, err) < 0)
            return SJ_EINVAL;
        if (step < 1 || (id - lo) % step)
            return sj_err(err, SJ_EINVAL, "SLURM_ARRAY_TASK_ID=%ld is not on the array's steps (min %ld, step %ld)",
                          id, lo, step);
        return check(s, (id - lo) / step + 1, n, "SLURM_ARRAY_TASK_ID", err);
    }
    if ((rc = env_int("JOB_COMPLETION_INDEX", &id, err)) < 0) return rc;
    if (rc == 0) {
        n = shards_opt;
        if (n == 0 && (rc = env_int("SKIPJET_SHARDS", &n, err)) != 0)
            return rc < 0 ? rc
                          : sj_err(err, SJ_EINVAL, "JOB_COMPLETION_INDEX=%ld is set but not the shard count: "
                                                   "give --shards N (the job's completions) or SKIPJET_SHARDS", id);
        return check(s, id + 1, n, "JOB_COMPLETION_INDEX", err);
    }
    if (shards_opt) return sj_err(err, SJ_EINVAL, "--shards %d needs JOB_COMPLETION_INDEX (or use --shard K/N)", shards_opt);
    if (!use_mpi_env) return SJ_OK;
    static const char *const ranks[][2] = {{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, {"PMI_RANK", "PMI_SIZE"}};
    for (int i = 0; i < 2; i++) {
        if ((rc = env_int(ranks[i][0], &id, err)) < 0) return rc;
        if (rc) continue;
        if ((rc = env_int(ranks[i][1], &n, err)) != 0)
            return rc < 0 ? rc : sj_err(err, SJ_EINVAL, "%s is set but %s is not", ranks[i][0], ranks[i][1]);
        return check(s, id + 1, n, ranks[i][0], err);
    }
    return SJ_OK;
}

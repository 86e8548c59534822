/* skipjet sweep: a plan's points (or one shard of them) run on the batch
 * engine and written to an output folder chunk by chunk, resumable. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <lauxlib.h>

#include "batch.h"
#include "config.h"
#include "lbatch.h"
#include "lprogress.h"
#include "plan_csv.h"
#include "script.h"
#include "sweep.h"
#include "sweep_files.h"
#include "sweep_lua.h"
#include "sweep_run.h"
#include "sweep_shard.h"

const char sj_sweep_usage[] =
    "usage: skipjet sweep PLAN.lua --out DIR [--threads N] [--shard K/N | --shards N] [--resume]\n"
    "                     [--chunk N] [--quiet]\n"
    "       skipjet merge [--out DIR] DIR...\n";



double sj_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "skipjet: sweep: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n%s", sj_sweep_usage);
    return 2;
}

static int parse_args(Sweep *s, int argc, char **argv)
{
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        int has = i + 1 < argc;
        if (!strcmp(a, "--out") && has) s->out = argv[++i];
        else if (!strcmp(a, "--threads") && has) {
            char *end;
            long v = strtol(argv[++i], &end, 10);
            if (*end || v < 1 || v > 256) return usage_error("--threads %s: a whole number in 1..256", argv[i]);
            s->threads = (int)v;
        } else if (!strcmp(a, "--chunk") && has) {
            char *end;
            long v = strtol(argv[++i], &end, 10);
            if (*end || v < 1 || v > 100000) return usage_error("--chunk %s: a whole number in 1..100000", argv[i]);
            s->chunk = v;
        } else if (!strcmp(a, "--shard") && has) s->shard_spec = argv[++i];
        else if (!strcmp(a, "--shards") && has) {
            char *end;
            long v = strtol(argv[++i], &end, 10);
            if (*end || v < 1 || v > 1000000) return usage_error("--shards %s: a whole number >= 1", argv[i]);
            s->shards_opt = (int)v;
        } else if (!strcmp(a, "--resume")) s->resume = 1;
        else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) s->quiet = 1;
        else if (a[0] == '-' && a[1]) return usage_error("unknown option or missing value: %s", a);
        else if (!s->plan_path) s->plan_path = a;
        else return usage_error("one plan only (got also %s)", a);
    }
    if (!s->plan_path) return usage_error("%s", "a plan file is needed");
    if (!s->out) return usage_error("%s", "--out DIR is needed");
    return 0;
}

static int fail(const char *fmt, const char *a, const char *b)
{
    fprintf(stderr, "skipjet: sweep: ");
    fprintf(stderr, fmt, a, b);
    fputc('\n', stderr);
    return 1;
}

/* the plan file's text, for the hash */
static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, len = 0;
    char *b = malloc(cap);
    size_t k;
    while (b && (k = fread(b + len, 1, cap - len, f)) > 0) {
        len += k;
        if (len == cap && len < (64u << 20)) {
            char *nb = realloc(b, cap *= 2);
            if (!nb) free(b);
            b = nb;
        } else if (len == cap) {
            break;
        }
    }
    fclose(f);
    *n = len;
    return b;
}

/* protected part of the plan's reading: the file in the sandbox, then the plan */
static int read_plan_body(lua_State *L)
{
    const char *path = lua_tostring(L, 1);
    size_t len;
    const char *text = lua_tolstring(L, 2, &len);
    if (sj_plan_load(L, path) != LUA_OK) return lua_error(L);
    sjl_toplan(L, -1, text, len);
    return 1;
}

int sj_sweep_read_plan(Sweep *s)
{
    size_t len = 0;
    char *text = slurp(s->plan_path, &len);
    if (!text) return fail("cannot read %s: %s", s->plan_path, strerror(errno));
    lua_pushcfunction(s->L, read_plan_body);
    lua_pushstring(s->L, s->plan_path);
    lua_pushlstring(s->L, text, len);
    free(text);
    if (sj_script_pcall(s->L, 2, 1) != LUA_OK) {
        const char *m = lua_tostring(s->L, -1);
        const char *nl = m ? strchr(m, '\n') : NULL; /* the message without the traceback */
        fprintf(stderr, "skipjet: sweep: %.*s\n", nl ? (int)(nl - m) : (int)strlen(m ? m : ""), m ? m : "");
        return 1;
    }
    s->lp = sjl_checkplan(s->L, -1);
    return 0;
}

/* {==== the output folder ====} */

static int open_points(Sweep *s, long long size)
{
    s->fd = open(s->points, O_WRONLY | O_CLOEXEC);
    if (s->fd < 0 || ftruncate(s->fd, size) != 0 || lseek(s->fd, 0, SEEK_END) != size)
        return fail("cannot write %s: %s", s->points, strerror(errno));
    return 0;
}

/* a fresh run: the header alone, and its manifest */
static int start_fresh(Sweep *s)
{
    char header[SJ_PLAN_CSV_LINE];
    size_t n = sj_plan_csv_header(&s->lp->p, header, sizeof header);
    SjErr e = {0};
    s->m.bytes = (long long)n;
    if (sj_write_atomic(s->points, header, n, &e) || sj_manifest_write(s->dir, &s->m, 1, &e))
        return fail("%s%s", e.msg, "");
    return open_points(s, s->m.bytes);
}

/* --resume: same plan, same shard; cut off what the manifest does not vouch for */
static int start_resume(Sweep *s, const SjManifest *old)
{
    if (strcmp(old->hash, s->m.hash)) {
        fprintf(stderr, "skipjet: sweep: %s: the plan has changed since this run started (plan hash %s in the "
                        "manifest, %s now): not resumed; use another --out, or remove the folder\n",
                s->dir, old->hash, s->m.hash);
        return 1;
    }
    if (old->first != s->m.first || old->end != s->m.end || old->shard_n != s->m.shard_n)
        return fail("%s: the run there is another shard (%s); not resumed", s->dir, "check --shard");
    struct stat st;
    if (stat(s->points, &st) != 0 || st.st_size < old->bytes)
        return fail("%s: points.csv is shorter than its manifest says (%s); remove the folder to start again",
                    s->dir, "damaged");
    s->m.next = old->next;
    s->m.bytes = old->bytes;
    SjErr e = {0};
    if (sj_points_recover(s->points, &s->lp->p, s->m.end, &s->m.next, &s->m.bytes, &e)) return fail("%s%s", e.msg, "");
    return open_points(s, s->m.bytes);
}

int sj_sweep_prepare(Sweep *s)
{
    if (s->shard.count > 1) {
        int w = snprintf(NULL, 0, "%d", s->shard.count);
        snprintf(s->dir, sizeof s->dir, "%s/shard-%0*d-of-%d", s->out, w, s->shard.k, s->shard.count);
    } else {
        snprintf(s->dir, sizeof s->dir, "%s", s->out);
    }
    snprintf(s->points, sizeof s->points, "%s/points.csv", s->dir);
    const char *cp = getenv("SKIPJET_CHECKPOINT_S");
    s->checkpoint_s = cp && atof(cp) >= 0 ? atof(cp) : 1.0;
    SjErr e = {0};
    if (sj_mkdir_p(s->dir, &e)) return fail("%s%s", e.msg, "");
    sj_manifest_from_plan(&s->m, &s->lp->p, s->lp->hash_hex, s->plan_path);
    s->m.shard_k = s->shard.k;
    s->m.shard_n = s->shard.count;
    sj_shard_range(s->lp->p.n, s->shard.k, s->shard.count, &s->m.first, &s->m.end);
    s->m.next = s->m.first;
    SjManifest old;
    int rc = sj_manifest_read(s->dir, &old, &e);
    if (rc == SJ_ENOTFOUND) return start_fresh(s);
    if (rc) return fail("%s%s", e.msg, "");
    if (!s->resume)
        return fail("%s holds a run already: --resume continues it (the same plan), or use another --out%s", s->dir, "");
    return start_resume(s, &old);
}

/* {==== the run ====} */

int sj_sweep_eval(void *ud, int thread, long i, void *rec, SjErr *err)
{
    Sweep *s = ud;
    int rc = sj_plan_eval(&s->lp->p, &s->work[thread], thread, s->base + i, rec, s->cancel);
    if (rc == SJ_EINTR) sj_err(err, SJ_EINTR, "interrupted");
    return rc;
}

int sj_sweep_sink(void *ud, long first, long count, const void *recs, SjErr *err)
{
    Sweep *s = ud;
    const SjPlan *p = &s->lp->p;
    size_t rs = sj_plan_record_size(p), n = 0;
    size_t need = (size_t)count * SJ_PLAN_CSV_LINE;
    if (need > s->bufcap) {
        char *b = realloc(s->buf, need);
        if (!b) return sj_err(err, SJ_ENOMEM, "out of memory for a chunk of rows");
        s->buf = b;
        s->bufcap = need;
    }
    for (long k = 0; k < count; k++)
        n += sj_plan_csv_row(p, s->base + first + k, (const char *)recs + (size_t)k * rs, s->buf + n, s->bufcap - n);
    /* one write per chunk, then the manifest that vouches for it */
    size_t done = 0;
    while (done < n) {
        ssize_t w = write(s->fd, s->buf + done, n - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return sj_err(err, SJ_EIO, "cannot write %s: %s", s->points, strerror(errno));
        done += (size_t)w;
    }
    s->m.bytes += (long long)n;
    s->m.next = s->base + first + count;
    /* a checkpoint at most once a second: a resume finds the rows after it */
    double t = sj_now();
    if (t - s->last_commit < s->checkpoint_s) return SJ_OK;
    s->last_commit = t;
    return sj_manifest_write(s->dir, &s->m, 0, err);
}

void sj_sweep_progress(void *ud, long done, long n)
{
    (void)n;
    Sweep *s = ud;
    sjl_progress_update(&s->prog, s->base - s->m.first + done);
}

int sj_sweep_setup(Sweep *s, SjBatch *b)
{
    const SjPlan *p = &s->lp->p;
    b->n = s->m.end - s->m.next;
    b->rec_size = sj_plan_record_size(p);
    b->threads = s->threads;
    b->chunk = s->chunk;
    b->eval = sj_sweep_eval;
    b->sink = sj_sweep_sink;
    b->progress = sj_sweep_progress;
    b->ud = s;
    b->cancel = s->cancel;
    s->base = s->m.next;
    s->nwork = sj_batch_threads(b);
    s->work = calloc((size_t)s->nwork, sizeof *s->work);
    if (!s->work) return fail("out of memory%s%s", "", "");
    for (int t = 0; t < s->nwork; t++) sj_plan_work_init(&s->work[t]);
    if (p->run == SJ_RUN_USER) {
        SjErr e = {0};
        s->workers = sj_workers_new(p, s->plan_path, s->nwork, s->cancel, &e);
        if (!s->workers) return fail("%s%s", e.msg, "");
        s->lp->p.user = sj_workers_point;
        s->lp->p.user_ud = s->workers;
    }
    return 0;
}

/* points.csv read back: stats.csv, events.csv, the manifest completed */
int sj_sweep_finish(Sweep *s)
{
    const SjPlan *p = &s->lp->p;
    SjPlanStats st;
    sj_plan_stats_init(&st, p, 0);
    SjErr e = {0};
    int rc = fsync(s->fd) != 0 ? sj_err(&e, SJ_EIO, "cannot write %s: %s", s->points, strerror(errno)) : SJ_OK;
    if (!rc) rc = sj_points_read(s->points, p, s->m.first, s->m.end, &st, NULL, &e);
    if (!rc) rc = sj_stats_write(s->dir, p, &st, &e);
    if (!rc) {
        s->m.failed = st.failed;
        s->m.complete = 1;
        rc = sj_manifest_write(s->dir, &s->m, 1, &e);
    }
    sj_plan_stats_free(&st);
    if (rc) return fail("%s%s", e.msg, "");
    if (!s->quiet)
        fprintf(stderr, "skipjet: sweep: %s: %ld points (%ld failed), points.csv, stats.csv, events.csv\n", s->dir,
                s->m.end - s->m.first, s->m.failed);
    return 0;
}

static int run(Sweep *s)
{
    SjBatch b = {0};
    if (sj_sweep_setup(s, &b)) return 1;
    long total = s->m.end - s->m.first;
    sjl_progress_start(&s->prog, "sweep", total, s->m.next - s->m.first, s->quiet ? 0 : -1);
    long done = 0;
    SjErr e = {0};
    int rc = sj_batch_run(&b, &done, &e);
    sjl_progress_end(&s->prog, s->m.next - s->m.first);
    if (rc == SJ_EINTR || rc == SJ_OK) {
        /* the checkpoint of what was written */
        SjErr me = {0};
        if (sj_manifest_write(s->dir, &s->m, 0, &me)) return fail("%s%s", me.msg, "");
    }
    if (rc == SJ_EINTR) {
        fprintf(stderr, "skipjet: sweep: interrupted: %ld of %ld points written to %s; --resume goes on from there\n",
                s->m.next - s->m.first, total, s->dir);
        return 130;
    }
    if (rc) return fail("%s%s", e.msg, "");
    return sj_sweep_finish(s);
}

static void on_term(int sig)
{
    signal(sig, SIG_DFL);
    sj_script_interrupt();
}

int sj_cmd_sweep(int argc, char **argv)
{
    Sweep s;
    memset(&s, 0, sizeof s);
    s.fd = -1;
    int status = parse_args(&s, argc, argv);
    if (status) return status;
    int mpi = 0, rank = 0, size = 1;
#if SJ_HAVE_MPI
    mpi = sj_sweep_mpi_init(&argc, &argv, &rank, &size);
    if (mpi && !s.threads) s.threads = 1; /* the ranks are the parallelism */
#endif
    SjErr e = {0};
    if (sj_shard_resolve(s.shard_spec, s.shards_opt, !mpi, &s.shard, &e)) {
        if (rank == 0) fprintf(stderr, "skipjet: sweep: %s\n", e.msg);
        status = 2;
    }
    s.L = status ? NULL : sj_script_new();
    if (!status && !s.L) status = fail("cannot create a Lua state (out of memory)%s%s", "", "");
    if (!status) {
        sj_script_catch_sigint(s.L);
        signal(SIGTERM, on_term); /* job engines stop jobs with SIGTERM: end as on Ctrl-C */
        s.cancel = sjl_get_cancel(s.L);
        s.quiet |= rank != 0;
        status = sj_sweep_read_plan(&s);
    }
#if SJ_HAVE_MPI
    if (mpi) status = sj_sweep_mpi_run(&s, rank, size, status);
#endif
    if (!mpi && !status) status = sj_sweep_prepare(&s);
    if (!mpi && !status) status = run(&s);
    if (s.fd >= 0) close(s.fd);
    for (int t = 0; t < s.nwork; t++) sj_plan_work_free(&s.work[t]);
    free(s.work);
    sj_workers_free(s.workers);
    free(s.buf);
    if (s.L) lua_close(s.L);
#if SJ_HAVE_MPI
    sj_sweep_mpi_end();
#endif
    (void)size;
    return status;
}

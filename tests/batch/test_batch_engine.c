/* The batch engine: records reach the sink in index order, whole, once,
 * whatever the thread count and however slow some items are; the window
 * bounds what is held; cancel and errors stop it. */
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "batch.h"
#include "crng.h"
#include "tap.h"

typedef struct Rec {
    long i;
    double v;
} Rec;

typedef struct Ctx {
    long next;          /* next index the sink expects */
    int in_order;
    int concurrent_sinks;
    atomic_int in_sink;
    atomic_long evaluated;
    double sum;
    long fail_at;       /* eval error at this index (-1: none) */
    long sink_fail_at;
    SjCancelFlag *cancel;
    long cancel_at;
    uint64_t hash;
} Ctx;

static void busy(long i)
{
    /* uneven work: some items take 50x longer */
    long spins = (sj_crng_bits(1, (uint64_t)i, 0, 0) % 17 == 0) ? 200000 : 4000;
    volatile double x = 0;
    for (long k = 0; k < spins; k++) x += 1e-9 * (double)k;
}

static int eval(void *ud, int thread, long i, void *rec, SjErr *err)
{
    Ctx *c = ud;
    (void)thread;
    if (i == c->fail_at) return sj_err(err, SJ_EUSER, "item %ld failed", i);
    if (c->cancel && i == c->cancel_at) *c->cancel = 1;
    busy(i);
    Rec *r = rec;
    r->i = i;
    r->v = sj_crng_uniform(9, (uint64_t)i, 0, 0);
    atomic_fetch_add(&c->evaluated, 1);
    return 0;
}

static int sink(void *ud, long first, long count, const void *recs, SjErr *err)
{
    Ctx *c = ud;
    if (atomic_fetch_add(&c->in_sink, 1) != 0) c->concurrent_sinks = 1;
    const Rec *r = recs;
    if (first != c->next) c->in_order = 0;
    for (long k = 0; k < count; k++) {
        if (r[k].i != first + k) c->in_order = 0;
        c->sum += r[k].v;
        c->hash = (c->hash ^ (uint64_t)r[k].i) * 1099511628211ULL ^ (uint64_t)(r[k].v * 1e15);
    }
    c->next = first + count;
    atomic_fetch_sub(&c->in_sink, 1);
    if (c->sink_fail_at >= 0 && c->next > c->sink_fail_at) return sj_err(err, SJ_EIO, "disk full (test)");
    return 0;
}

static void ctx_init(Ctx *c)
{
    memset(c, 0, sizeof *c);
    c->in_order = 1;
    c->fail_at = -1;
    c->sink_fail_at = -1;
    c->cancel_at = -1;
    c->hash = 1469598103934665603ULL;
}

static SjBatch batch_of(Ctx *c, long n, int threads)
{
    SjBatch b = {0};
    b.n = n;
    b.rec_size = sizeof(Rec);
    b.threads = threads;
    b.eval = eval;
    b.sink = sink;
    b.ud = c;
    return b;
}

int main(void)
{
    const long n = 3001;
    uint64_t h1 = 0;
    for (int threads = 1; threads <= 4; threads++) {
        Ctx c;
        ctx_init(&c);
        SjBatch b = batch_of(&c, n, threads);
        b.chunk = 7;
        long done = -1;
        SjErr e = {0};
        int rc = sj_batch_run(&b, &done, &e);
        if (threads == 1) h1 = c.hash;
        tap_ok(rc == SJ_OK && done == n && c.next == n && c.in_order && !c.concurrent_sinks && c.evaluated == n,
               "%d thread(s): %ld items sunk once, in order, one sink call at a time", threads, done);
        tap_ok(c.hash == h1, "%d thread(s): the same records as one thread", threads);
    }
    {
        /* a pool of the caller's, reused over several batches; automatic chunks */
        SjPool *pool = sj_pool_new(3);
        int ok = 1;
        for (int rep = 0; rep < 3; rep++) {
            Ctx c;
            ctx_init(&c);
            SjBatch b = batch_of(&c, 1000 + rep, 0);
            b.pool = pool;
            ok &= sj_batch_run(&b, NULL, NULL) == SJ_OK && c.next == 1000 + rep && c.in_order;
        }
        tap_ok(ok, "one pool serves successive batches (chunk %ld for 1000 items on 3 threads)",
               sj_batch_chunk(&(SjBatch){.n = 1000, .pool = pool}));
        sj_pool_free(pool);
    }
    {
        Ctx c;
        ctx_init(&c);
        c.fail_at = 1234;
        SjBatch b = batch_of(&c, n, 2);
        b.chunk = 10;
        long done;
        SjErr e = {0};
        int rc = sj_batch_run(&b, &done, &e);
        tap_ok(rc == SJ_EUSER && done <= 1230 && done % 10 == 0 && c.in_order && strstr(e.msg, "item 1234"),
               "an evaluation error stops the batch: %s (%ld sunk, whole chunks before it)", e.msg, done);
    }
    {
        Ctx c;
        ctx_init(&c);
        c.sink_fail_at = 500;
        SjBatch b = batch_of(&c, n, 2);
        b.chunk = 50;
        long done;
        SjErr e = {0};
        int rc = sj_batch_run(&b, &done, &e);
        tap_ok(rc == SJ_EIO && done == 500 && strstr(e.msg, "disk full"), "a sink error stops the batch: %s (%ld sunk)",
               e.msg, done);
    }
    {
        SjCancelFlag flag = 0;
        Ctx c;
        ctx_init(&c);
        c.cancel = &flag;
        c.cancel_at = 800;
        SjBatch b = batch_of(&c, n, 2);
        b.chunk = 16;
        b.cancel = &flag;
        long done;
        int rc = sj_batch_run(&b, &done, NULL);
        tap_ok(rc == SJ_EINTR && done < n && done % 16 == 0 && c.next == done && c.in_order,
               "cancel stops it; %ld items sunk, all in order (of %ld evaluated)", done, (long)c.evaluated);
    }
    {
        Ctx c;
        ctx_init(&c);
        SjBatch b = batch_of(&c, 0, 2);
        tap_ok(sj_batch_run(&b, NULL, NULL) == SJ_OK && c.next == 0, "an empty batch is fine");
        SjErr e = {0};
        b.eval = NULL;
        b.n = 5;
        tap_ok(sj_batch_run(&b, NULL, &e) == SJ_EINVAL, "no evaluation function: %s", e.msg);
    }
    return tap_done();
}

#include "batch.h"

#include <limits.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct Run {
    const SjBatch *b;
    long chunk, nchunks;
    int window;
    unsigned char *buf;   /* window slots of chunk * rec_size bytes */
    long *slot_done;      /* chunk id + 1 when the slot holds a finished chunk */
    pthread_mutex_t mu;
    pthread_cond_t space; /* the sink moved on */
    long flushed;         /* chunks sunk */
    int flushing;
    atomic_int stop;      /* also read unlocked by evaluating threads */
    int rc;
    SjErr err;
} Run;

int sj_batch_threads(const SjBatch *b)
{
    if (b->pool) return sj_pool_threads(b->pool);
    if (b->threads > 0) return b->threads;
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > 256 ? 256 : (int)n;
}

long sj_batch_chunk(const SjBatch *b)
{
    if (b->chunk > 0) return b->chunk;
    long c = b->n / (16L * sj_batch_threads(b));
    return c < 1 ? 1 : c > 256 ? 256 : c;
}

/* first error wins; called with mu held */
static void fail(Run *r, int rc, const SjErr *e)
{
    if (!r->rc) {
        r->rc = rc;
        if (e) r->err = *e;
        else sj_err(&r->err, rc, "%s", sj_strerror(rc));
    }
    r->stop = 1;
    pthread_cond_broadcast(&r->space);
}

/* sinks every finished chunk at the front; called with mu held */
static void flush_front(Run *r)
{
    const SjBatch *b = r->b;
    if (r->flushing) return;
    r->flushing = 1;
    while (!r->rc) {
        int slot = (int)(r->flushed % r->window);
        if (r->slot_done[slot] != r->flushed + 1) break;
        long first = r->flushed * r->chunk;
        long count = b->n - first < r->chunk ? b->n - first : r->chunk;
        pthread_mutex_unlock(&r->mu);
        SjErr e = {0};
        int rc = b->sink ? b->sink(b->ud, first, count, r->buf + (size_t)slot * r->chunk * b->rec_size, &e)
                         : SJ_OK;
        if (!rc && b->progress) b->progress(b->ud, first + count, b->n);
        pthread_mutex_lock(&r->mu);
        if (rc) {
            fail(r, rc, &e);
            break;
        }
        r->slot_done[slot] = 0;
        r->flushed++;
        pthread_cond_broadcast(&r->space);
    }
    r->flushing = 0;
}

static void run_chunk(void *ctx, int thread, int c)
{
    Run *r = ctx;
    const SjBatch *b = r->b;
    if (r->stop) return;
    pthread_mutex_lock(&r->mu);
    while (!r->stop && c >= r->flushed + r->window) pthread_cond_wait(&r->space, &r->mu);
    int stop = r->stop;
    pthread_mutex_unlock(&r->mu);
    if (stop) return;
    int slot = (int)(c % r->window);
    unsigned char *recs = r->buf + (size_t)slot * r->chunk * b->rec_size;
    long first = (long)c * r->chunk;
    long count = b->n - first < r->chunk ? b->n - first : r->chunk;
    memset(recs, 0, (size_t)count * b->rec_size);
    for (long k = 0; k < count; k++) {
        if (r->stop) return;
        if (b->cancel && *b->cancel) {
            pthread_mutex_lock(&r->mu);
            fail(r, SJ_EINTR, NULL);
            pthread_mutex_unlock(&r->mu);
            return;
        }
        SjErr e = {0};
        int rc = b->eval(b->ud, thread, first + k, recs + (size_t)k * b->rec_size, &e);
        if (rc) {
            pthread_mutex_lock(&r->mu);
            fail(r, rc, &e);
            pthread_mutex_unlock(&r->mu);
            return;
        }
    }
    pthread_mutex_lock(&r->mu);
    r->slot_done[slot] = (long)c + 1;
    flush_front(r);
    pthread_mutex_unlock(&r->mu);
}

int sj_batch_run(const SjBatch *b, long *done, SjErr *err)
{
    if (done) *done = 0;
    if (!b || !b->eval || b->rec_size == 0 || b->n < 0)
        return sj_err(err, SJ_EINVAL, "batch: needs n >= 0, a record size and an evaluation function");
    if (b->n == 0) return SJ_OK;
    Run r = {.b = b};
    int threads = sj_batch_threads(b);
    r.chunk = sj_batch_chunk(b);
    r.nchunks = (b->n + r.chunk - 1) / r.chunk;
    if (r.nchunks > INT_MAX) return sj_err(err, SJ_EINVAL, "batch: %ld chunks is too many (chunk %ld)", r.nchunks, r.chunk);
    r.window = b->window > 0 ? b->window : 4 * threads;
    if (r.window > r.nchunks) r.window = (int)r.nchunks;
    r.buf = malloc((size_t)r.window * r.chunk * b->rec_size);
    r.slot_done = calloc((size_t)r.window, sizeof *r.slot_done);
    SjPool *own = b->pool ? NULL : sj_pool_new(threads);
    if (!r.buf || !r.slot_done || (!b->pool && !own)) {
        free(r.buf);
        free(r.slot_done);
        sj_pool_free(own);
        return sj_err(err, SJ_ENOMEM, "batch: out of memory for %d chunks of %ld records", r.window, r.chunk);
    }
    pthread_mutex_init(&r.mu, NULL);
    pthread_cond_init(&r.space, NULL);
    sj_pool_run(b->pool ? b->pool : own, (int)r.nchunks, run_chunk, &r);
    pthread_mutex_destroy(&r.mu);
    pthread_cond_destroy(&r.space);
    sj_pool_free(own);
    free(r.buf);
    free(r.slot_done);
    long sunk = r.flushed * r.chunk;
    if (done) *done = sunk < b->n ? sunk : b->n;
    if (r.rc && err) *err = r.err;
    return r.rc;
}

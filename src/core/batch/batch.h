/* The batch engine: n evaluations of any work over a pool of threads,
 * their records handed to a sink in index order, chunk by chunk.
 *
 *   eval(ud, thread, i, rec)  fills the record of item i (rec_size bytes,
 *       zeroed first). Called concurrently from the pool's threads, with
 *       thread in 0 .. threads-1 so the caller can keep one workspace per
 *       thread. Its result must depend on i alone (and read-only state),
 *       never on the thread or the order: then the records, and whatever
 *       the sink makes of them, are the same for any thread count. A
 *       failure of the item itself belongs in its record; a non-zero
 *       return stops the whole batch (the message in err).
 *   sink(ud, first, count, recs)  receives items first .. first+count-1,
 *       in order, one chunk per call and never two calls at once (from
 *       whichever thread completed the chunk that made them contiguous). A
 *       non-zero return stops the batch.
 *   progress(ud, done, n)  after each sink call (same thread rules).
 *
 * Items are handed out a chunk at a time from a counter; at most `window`
 * chunks are evaluated ahead of the sink, so memory stays bounded by
 * window * chunk * rec_size whatever n is, and a slow item only holds the
 * others back by the window. A non-zero *cancel stops handing out and
 * evaluating; the chunks already sunk stay (*done says how many items).
 *
 * The pool (pool.h) may be the caller's own, shared with other batches
 * (one batch at a time on a pool), or made for the run from `threads`.
 * Pure core: no I/O. */
#ifndef SJ_BATCH_H
#define SJ_BATCH_H

#include <stddef.h>

#include "pool.h"
#include "sj_cancel.h"
#include "sj_error.h"

typedef int (*SjBatchEvalFn)(void *ud, int thread, long i, void *rec, SjErr *err);
typedef int (*SjBatchSinkFn)(void *ud, long first, long count, const void *recs, SjErr *err);
typedef void (*SjBatchProgressFn)(void *ud, long done, long n);

typedef struct SjBatch {
    long n;              /* items 0 .. n-1 */
    size_t rec_size;     /* bytes of one record (>= 1) */
    long chunk;          /* items per chunk; 0: n / (16 threads), within 1 .. 256 */
    int window;          /* chunks in flight at most; 0: 4 threads */
    int threads;         /* when pool is NULL; 0: the online cores */
    SjPool *pool;        /* optional: run on this pool (its thread count) */
    SjBatchEvalFn eval;
    SjBatchSinkFn sink;  /* may be NULL (the records are dropped) */
    SjBatchProgressFn progress; /* may be NULL */
    void *ud;
    SjCancelFlag *cancel; /* may be NULL */
} SjBatch;

/* The thread count a run of b would use (eval's thread < this). */
int sj_batch_threads(const SjBatch *b);

/* The chunk size a run of b would use. */
long sj_batch_chunk(const SjBatch *b);

/* Runs the batch. SJ_OK when all n were sunk; SJ_EINTR when cancelled;
 * the eval's or sink's code when one of them stopped it; SJ_EINVAL,
 * SJ_ENOMEM. *done (may be NULL) gets the number of items sunk. */
int sj_batch_run(const SjBatch *b, long *done, SjErr *err);

#endif

/* A small fixed pool of POSIX threads for evaluating a batch of points:
 * sj_pool_run calls fn(ctx, thread, i) for every i in [0, n), spread over
 * the threads (the calling thread takes part as thread 0), and returns
 * when all are done. Items are handed out one at a time from an atomic
 * counter, so slow evaluations balance; where an item runs never affects
 * its result. Shared by the optimiser and the batch engine (batch.h). */
#ifndef SJ_POOL_H
#define SJ_POOL_H

typedef void (*SjPoolFn)(void *ctx, int thread, int i);

typedef struct SjPool SjPool;

/* Starts threads - 1 workers (threads >= 1). If the system refuses some,
 * the pool runs with fewer: sj_pool_threads says how many. NULL when out
 * of memory. */
SjPool *sj_pool_new(int threads);

int sj_pool_threads(const SjPool *p);

void sj_pool_run(SjPool *p, int n, SjPoolFn fn, void *ctx);

/* Stops and joins the workers; accepts NULL. */
void sj_pool_free(SjPool *p);

#endif

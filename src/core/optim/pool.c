#include "pool.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>

typedef struct Worker {
    SjPool *pool;
    int index;
    pthread_t tid;
} Worker;

struct SjPool {
    int threads; /* including the caller */
    Worker *workers;
    pthread_mutex_t mu;
    pthread_cond_t work_cv, done_cv;
    unsigned long generation; /* bumped for every batch */
    int quit;
    int pending;              /* workers still busy with the current batch */
    SjPoolFn fn;
    void *ctx;
    int n;
    atomic_int next;
};

static void drain(SjPool *p, int thread)
{
    for (;;) {
        int i = atomic_fetch_add_explicit(&p->next, 1, memory_order_relaxed);
        if (i >= p->n) break;
        p->fn(p->ctx, thread, i);
    }
}

static void *worker_main(void *arg)
{
    Worker *w = arg;
    SjPool *p = w->pool;
    unsigned long seen = 0;
    pthread_mutex_lock(&p->mu);
    for (;;) {
        while (!p->quit && p->generation == seen) pthread_cond_wait(&p->work_cv, &p->mu);
        if (p->quit) break;
        seen = p->generation;
        pthread_mutex_unlock(&p->mu);
        drain(p, w->index);
        pthread_mutex_lock(&p->mu);
        if (--p->pending == 0) pthread_cond_signal(&p->done_cv);
    }
    pthread_mutex_unlock(&p->mu);
    return NULL;
}

SjPool *sj_pool_new(int threads)
{
    if (threads < 1) threads = 1;
    SjPool *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->threads = 1;
    atomic_init(&p->next, 0);
    if (threads == 1) return p;
    p->workers = calloc((size_t)threads, sizeof *p->workers);
    if (!p->workers) {
        free(p);
        return NULL;
    }
    pthread_mutex_init(&p->mu, NULL);
    pthread_cond_init(&p->work_cv, NULL);
    pthread_cond_init(&p->done_cv, NULL);
    for (int t = 1; t < threads; t++) {
        Worker *w = &p->workers[t];
        w->pool = p;
        w->index = t;
        if (pthread_create(&w->tid, NULL, worker_main, w) != 0) break;
        p->threads++;
    }
    return p;
}

int sj_pool_threads(const SjPool *p)
{
    return p->threads;
}

void sj_pool_run(SjPool *p, int n, SjPoolFn fn, void *ctx)
{
    p->fn = fn;
    p->ctx = ctx;
    p->n = n;
    atomic_store(&p->next, 0);
    if (p->threads == 1 || n <= 1) {
        drain(p, 0);
        return;
    }
    pthread_mutex_lock(&p->mu);
    p->pending = p->threads - 1;
    p->generation++;
    pthread_cond_broadcast(&p->work_cv);
    pthread_mutex_unlock(&p->mu);
    drain(p, 0);
    pthread_mutex_lock(&p->mu);
    while (p->pending > 0) pthread_cond_wait(&p->done_cv, &p->mu);
    pthread_mutex_unlock(&p->mu);
}

void sj_pool_free(SjPool *p)
{
    if (!p) return;
    if (p->workers) {
        pthread_mutex_lock(&p->mu);
        p->quit = 1;
        pthread_cond_broadcast(&p->work_cv);
        pthread_mutex_unlock(&p->mu);
        for (int t = 1; t < p->threads; t++) pthread_join(p->workers[t].tid, NULL);
        pthread_mutex_destroy(&p->mu);
        pthread_cond_destroy(&p->work_cv);
        pthread_cond_destroy(&p->done_cv);
        free(p->workers);
    }
    free(p);
}

/* skipjet sweep under an MPI launcher: a dynamic work queue. Rank 0 reads
 * the plan, owns the output folder, hands out chunks of points (two in
 * flight per rank, at most a window ahead of what is written, so a slow
 * optimisation holds no one up) and computes chunks itself; the other
 * ranks compute what they are given and send the records back. Rank 0
 * writes them in index order through the same sink as a single process,
 * so the files are the same bytes. Every rank reads the plan file itself
 * and must find the same plan hash. Records cross as bytes: the ranks must
 * run the same build on machines of one kind.
 *
 * Every rank computes on a thread of its own (the compute thread, with the
 * rank's pool) while its main thread, the only one that calls MPI
 * (MPI_THREAD_FUNNELED), keeps the messages moving: rank 0 answers a
 * result with the next chunk at once, and a rank's result is sent while it
 * computes the next chunk. (When rank 0 computed on its main thread, a
 * rank that finished both its chunks waited for rank 0's own chunk to end
 * before it got more, and a result larger than MPI's eager limit moved
 * only when its sender next called MPI: 2 ranks ran 1.52-1.70 x one.) The
 * main threads poll with MPI_Test and sleep 1 ms between polls, so they
 * take no core from the compute threads; a compute thread starts the next
 * chunk it has been given as soon as one ends. */
#include <mpi.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sweep_run.h"

enum { TAG_ASSIGN = 1, TAG_RESULT = 2, DEPTH = 2 };

int sj_sweep_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
    *rank = 0;
    *size = 1;
    if (!getenv("OMPI_COMM_WORLD_SIZE") && !getenv("PMI_SIZE") && !getenv("PMIX_RANK")) return 0;
    int provided;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return 0;
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    return *size > 1;
}

void sj_sweep_mpi_end(void)
{
    int init = 0, fin = 0;
    MPI_Initialized(&init);
    MPI_Finalized(&fin);
    if (init && !fin) MPI_Finalize();
}

/* the main thread's pause when a poll found nothing to do */
static void idle(void)
{
    struct timespec ts = {0, 1000000};
    nanosleep(&ts, NULL);
}

/* {==== one chunk on this rank's threads ====} */

typedef struct Chunk {
    Sweep *s;
    long first;
    unsigned char *recs;
    size_t rs;
} Chunk;

static int chunk_eval(void *ud, int thread, long i, void *rec, SjErr *err)
{
    Chunk *c = ud;
    int rc = sj_plan_eval(&c->s->lp->p, &c->s->work[thread], thread, c->first + i, rec, c->s->cancel);
    if (rc == SJ_EINTR) sj_err(err, SJ_EINTR, "interrupted");
    return rc;
}

static int chunk_sink(void *ud, long first, long count, const void *recs, SjErr *err)
{
    Chunk *c = ud;
    (void)err;
    memcpy(c->recs + (size_t)first * c->rs, recs, (size_t)count * c->rs);
    return SJ_OK;
}

static int compute(Sweep *s, SjPool *pool, long first, long count, unsigned char *recs, SjErr *err)
{
    Chunk c = {s, first, recs, sj_plan_record_size(&s->lp->p)};
    SjBatch b = {.n = count, .rec_size = c.rs, .pool = pool, .eval = chunk_eval, .sink = chunk_sink, .ud = &c,
                 .cancel = s->cancel};
    return sj_batch_run(&b, NULL, err);
}

/* {==== the compute thread ====} */

/* Chunks queued by the main thread, computed one after the other (the
 * next starts as soon as one ends, without waiting for the main thread's
 * next poll), and collected by the main thread when done. */
enum { WQ = 8 };

typedef struct Job {
    long chunk, first, count;
    unsigned char *recs;
    int rc;
    SjErr err;
} Job;

typedef struct Worker {
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    Sweep *s;
    SjPool *pool;
    Job todo[WQ], done[WQ];
    int ntodo, ndone, quit;
} Worker;

static void *worker_main(void *ud)
{
    Worker *w = ud;
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (!w->ntodo && !w->quit) pthread_cond_wait(&w->cv, &w->mu);
        if (!w->ntodo) break;
        Job j = w->todo[0];
        pthread_mutex_unlock(&w->mu);
        memset(&j.err, 0, sizeof j.err);
        j.rc = compute(w->s, w->pool, j.first, j.count, j.recs, &j.err);
        pthread_mutex_lock(&w->mu);
        memmove(w->todo, w->todo + 1, (size_t)--w->ntodo * sizeof *w->todo);
        w->done[w->ndone++] = j;
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

static int worker_open(Worker *w, Sweep *s, SjPool *pool)
{
    memset(w, 0, sizeof *w);
    w->s = s;
    w->pool = pool;
    pthread_mutex_init(&w->mu, NULL);
    pthread_cond_init(&w->cv, NULL);
    if (pthread_create(&w->th, NULL, worker_main, w) == 0) return 0;
    pthread_cond_destroy(&w->cv);
    pthread_mutex_destroy(&w->mu);
    return -1;
}

/* queues the chunk (the callers keep at most DEPTH < WQ queued or uncollected) */
static void worker_push(Worker *w, long chunk, long first, long count, unsigned char *recs)
{
    pthread_mutex_lock(&w->mu);
    w->todo[w->ntodo++] = (Job){.chunk = chunk, .first = first, .count = count, .recs = recs};
    pthread_cond_signal(&w->cv);
    pthread_mutex_unlock(&w->mu);
}

/* 1 with the oldest finished chunk in *j */
static int worker_collect(Worker *w, Job *j)
{
    pthread_mutex_lock(&w->mu);
    int any = w->ndone > 0;
    if (any) {
        *j = w->done[0];
        memmove(w->done, w->done + 1, (size_t)--w->ndone * sizeof *w->done);
    }
    pthread_mutex_unlock(&w->mu);
    return any;
}

/* finishes the chunks queued and ends the thread */
static void worker_close(Worker *w)
{
    pthread_mutex_lock(&w->mu);
    w->quit = 1;
    pthread_cond_signal(&w->cv);
    pthread_mutex_unlock(&w->mu);
    pthread_join(w->th, NULL);
    pthread_cond_destroy(&w->cv);
    pthread_mutex_destroy(&w->mu);
}

/* {==== rank 0 ====} */

typedef struct Queue {
    Sweep *s;
    Worker local;           /* rank 0's own compute thread */
    int local_n;            /* the chunks it has, queued or done and not collected */
    int size, window;
    long chunk, nchunks, next, flushed;
    size_t rs;
    unsigned char *slots;   /* window chunks of records */
    long *slot_chunk;       /* the chunk a slot holds, -1: none */
    char *slot_done;
    int *inflight;
    unsigned char *msg;     /* one result message */
    size_t msg_cap;
    MPI_Request rreq;       /* the posted receive of a result */
    MPI_Status rst;
    int stop, rc;
    SjErr err;
} Queue;

static long chunk_count(const Queue *q, long c)
{
    long first = q->s->base + c * q->chunk, end = q->s->m.end;
    return end - first < q->chunk ? end - first : q->chunk;
}

static unsigned char *slot_recs(const Queue *q, long c)
{
    return q->slots + (size_t)(c % q->window) * (size_t)q->chunk * q->rs;
}

static int take(Queue *q, long *c)
{
    if (q->stop || q->next >= q->nchunks || q->next >= q->flushed + q->window) return 0;
    *c = q->next++;
    int slot = (int)(*c % q->window);
    q->slot_chunk[slot] = *c;
    q->slot_done[slot] = 0;
    return 1;
}

static void fail_queue(Queue *q, int rc, const SjErr *e)
{
    if (!q->rc) {
        q->rc = rc;
        q->err = *e;
    }
    q->stop = 1;
}

static int assign(Queue *q, int w)
{
    long c;
    int sent = 0;
    while (q->inflight[w] < DEPTH && take(q, &c)) {
        MPI_Send(&c, 1, MPI_LONG, w, TAG_ASSIGN, MPI_COMM_WORLD); /* one long: eager, returns at once */
        q->inflight[w]++;
        sent = 1;
    }
    return sent;
}

static void post_receive(Queue *q)
{
    MPI_Irecv(q->msg, (int)q->msg_cap, MPI_BYTE, MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &q->rreq);
}

/* a result that has arrived, into its slot; 1 when one did */
static int receive(Queue *q)
{
    int flag = 0;
    MPI_Test(&q->rreq, &flag, &q->rst);
    if (!flag) return 0;
    int from = q->rst.MPI_SOURCE;
    q->inflight[from]--;
    long head[2];
    memcpy(head, q->msg, sizeof head);
    if (head[1] != SJ_OK) {
        SjErr e = {0};
        sj_err(&e, (int)head[1], "rank %d: %s", from,
               head[1] == SJ_EINTR ? "interrupted" : (const char *)q->msg + sizeof head);
        fail_queue(q, (int)head[1], &e);
    } else {
        memcpy(slot_recs(q, head[0]), q->msg + sizeof head, (size_t)chunk_count(q, head[0]) * q->rs);
        q->slot_done[head[0] % q->window] = 1;
    }
    post_receive(q);
    return 1;
}

/* rank 0's own chunks: DEPTH queued on its compute thread, as a rank
 * has; those done marked in their slots. 1 when something changed. */
static int local_step(Queue *q)
{
    int any = 0;
    Job j;
    while (worker_collect(&q->local, &j)) {
        q->local_n--;
        if (j.rc) fail_queue(q, j.rc, &j.err);
        else q->slot_done[j.chunk % q->window] = 1;
        any = 1;
    }
    long c;
    while (q->local_n < DEPTH && take(q, &c)) {
        worker_push(&q->local, c, q->s->base + c * q->chunk, chunk_count(q, c), slot_recs(q, c));
        q->local_n++;
        any = 1;
    }
    return any;
}

static int flush(Queue *q)
{
    int any = 0;
    while (!q->stop && q->flushed < q->nchunks) {
        int slot = (int)(q->flushed % q->window);
        if (q->slot_chunk[slot] != q->flushed || !q->slot_done[slot]) break;
        long first = q->flushed * q->chunk, count = chunk_count(q, q->flushed);
        SjErr e = {0};
        int rc = sj_sweep_sink(q->s, first, count, slot_recs(q, q->flushed), &e);
        if (rc) {
            fail_queue(q, rc, &e);
            break;
        }
        sj_sweep_progress(q->s, first + count, q->s->m.end - q->s->base);
        q->slot_chunk[slot] = -1;
        q->flushed++;
        any = 1;
    }
    return any;
}

static int waiting(const Queue *q)
{
    int n = q->local_n;
    for (int w = 1; w < q->size; w++) n += q->inflight[w];
    return n;
}

static void stop_ranks(int size)
{
    for (int w = 1; w < size; w++) {
        long stop = -1;
        MPI_Send(&stop, 1, MPI_LONG, w, TAG_ASSIGN, MPI_COMM_WORLD);
    }
}

static int coordinate(Queue *q)
{
    post_receive(q);
    for (int w = 1; w < q->size; w++) assign(q, w);
    /* until everything is written, or after a failure until nothing is out */
    while (q->stop ? waiting(q) > 0 : q->flushed < q->nchunks) {
        int busy = receive(q);
        busy |= local_step(q);
        busy |= flush(q);
        for (int w = 1; w < q->size; w++) busy |= assign(q, w);
        if (!busy) idle();
    }
    stop_ranks(q->size);
    MPI_Cancel(&q->rreq);
    MPI_Wait(&q->rreq, MPI_STATUS_IGNORE);
    return q->rc;
}

/* {==== the other ranks ====} */

/* A rank's state: the chunks given and not yet queued (no buffer free),
 * the compute thread's queue, the results being sent. A buffer is busy
 * from its chunk's queueing to the end of its result's send. */
enum { NBUF = 2 * DEPTH };

typedef struct Rank {
    Sweep *s;
    Worker wk;
    long chunk;
    size_t rs, cap;
    long given[DEPTH + 1];
    int ngiven, stop, queued;
    long assign_msg;
    MPI_Request areq;          /* the posted receive of an assignment */
    unsigned char *buf[NBUF];
    int busy[NBUF];            /* queued on the compute thread */
    MPI_Request sreq[NBUF];
} Rank;

static long rank_count(const Rank *r, long c)
{
    long first = r->s->base + c * r->chunk;
    return r->s->m.end - first < r->chunk ? r->s->m.end - first : r->chunk;
}

/* a buffer neither computed into nor being sent, or -1 */
static int free_buffer(Rank *r)
{
    for (int k = 0; k < NBUF; k++) {
        int flag = 1;
        if (r->busy[k]) continue;
        if (r->sreq[k] != MPI_REQUEST_NULL) MPI_Test(&r->sreq[k], &flag, MPI_STATUS_IGNORE);
        if (flag) return k;
    }
    return -1;
}

static int rank_receive(Rank *r)
{
    int flag = 0;
    if (r->stop) return 0;
    MPI_Test(&r->areq, &flag, MPI_STATUS_IGNORE);
    if (!flag) return 0;
    if (r->assign_msg < 0) r->stop = 1;
    else r->given[r->ngiven++] = r->assign_msg;
    if (!r->stop) MPI_Irecv(&r->assign_msg, 1, MPI_LONG, 0, TAG_ASSIGN, MPI_COMM_WORLD, &r->areq);
    return 1;
}

static int buffer_of(const Rank *r, const unsigned char *recs)
{
    for (int k = 0; k < NBUF; k++)
        if (recs == r->buf[k] + 2 * sizeof(long)) return k;
    return 0;
}

/* finished chunks sent back; given ones queued where a buffer is free */
static int rank_step(Rank *r)
{
    int any = 0;
    Job j;
    while (worker_collect(&r->wk, &j)) {
        int k = buffer_of(r, j.recs);
        unsigned char *b = r->buf[k];
        long head[2] = {j.chunk, j.rc};
        size_t len = sizeof head + (j.rc ? strlen(j.err.msg) + 1 : (size_t)j.count * r->rs);
        if (j.rc) memcpy(b + sizeof head, j.err.msg, strlen(j.err.msg) + 1);
        memcpy(b, head, sizeof head);
        MPI_Isend(b, (int)len, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD, &r->sreq[k]);
        r->busy[k] = 0;
        r->queued--;
        any = 1;
    }
    int k;
    while (r->ngiven && (k = free_buffer(r)) >= 0) {
        long c = r->given[0];
        memmove(r->given, r->given + 1, (size_t)--r->ngiven * sizeof *r->given);
        r->busy[k] = 1;
        r->queued++;
        worker_push(&r->wk, c, r->s->base + c * r->chunk, rank_count(r, c), r->buf[k] + 2 * sizeof(long));
        any = 1;
    }
    return any;
}

/* without memory or a thread: every chunk given comes back as a failure */
static int refuse(Rank *r)
{
    if (!r->ngiven) return 0;
    long head[2] = {r->given[--r->ngiven], SJ_ENOMEM};
    char m[sizeof head + 16];
    memcpy(m, head, sizeof head);
    memcpy(m + sizeof head, "out of memory", 14);
    MPI_Send(m, (int)sizeof m, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
    return 1;
}

static int work(Sweep *s, SjPool *pool, long chunk, size_t rs)
{
    Rank r = {.s = s, .chunk = chunk, .rs = rs};
    r.cap = 2 * sizeof(long) + (size_t)chunk * rs + SJ_ERRMSG_MAX;
    int thread = worker_open(&r.wk, s, pool) == 0, ok = thread;
    for (int k = 0; k < NBUF; k++) {
        r.sreq[k] = MPI_REQUEST_NULL;
        if (!(r.buf[k] = malloc(r.cap))) ok = 0;
    }
    MPI_Irecv(&r.assign_msg, 1, MPI_LONG, 0, TAG_ASSIGN, MPI_COMM_WORLD, &r.areq);
    while (!r.stop || r.ngiven || r.queued) {
        int busy = rank_receive(&r);
        busy |= ok ? rank_step(&r) : refuse(&r);
        if (!busy) idle();
    }
    MPI_Waitall(NBUF, r.sreq, MPI_STATUSES_IGNORE);
    if (thread) worker_close(&r.wk);
    for (int k = 0; k < NBUF; k++) free(r.buf[k]);
    return 0;
}

/* {==== the run ====} */

/* every rank must have read the same plan */
static int agree(Sweep *s, int rank, int status)
{
    int ok = status == 0, all;
    MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (!all) return status ? status : 1;
    char hash[20] = {0};
    if (rank == 0) snprintf(hash, sizeof hash, "%s", s->lp->hash_hex);
    MPI_Bcast(hash, sizeof hash, MPI_CHAR, 0, MPI_COMM_WORLD);
    ok = !strcmp(hash, s->lp->hash_hex);
    if (!ok)
        fprintf(stderr, "skipjet: sweep: rank %d read another plan (hash %s, rank 0's %s): is %s the same file on every node?\n",
                rank, s->lp->hash_hex, hash, s->plan_path);
    MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all ? 0 : 1;
}

/* rank 0's part: the queue's memory and compute thread, the run, the
 * other ranks stopped */
static int queue_run(Queue *q, SjPool *pool)
{
    Sweep *s = q->s;
    q->nchunks = (s->m.end - s->base + q->chunk - 1) / q->chunk;
    q->slots = malloc((size_t)q->window * (size_t)q->chunk * q->rs);
    q->slot_chunk = malloc((size_t)q->window * sizeof *q->slot_chunk);
    q->slot_done = calloc((size_t)q->window, 1);
    q->inflight = calloc((size_t)q->size, sizeof *q->inflight);
    q->msg_cap = 2 * sizeof(long) + (size_t)q->chunk * q->rs + SJ_ERRMSG_MAX;
    q->msg = malloc(q->msg_cap);
    int thread = 0;
    if (q->slots && q->slot_chunk && q->slot_done && q->inflight && q->msg) thread = worker_open(&q->local, s, pool) == 0;
    if (thread) {
        for (int i = 0; i < q->window; i++) q->slot_chunk[i] = -1;
        coordinate(q);
        worker_close(&q->local);
    } else {
        q->rc = sj_err(&q->err, SJ_ENOMEM, "out of memory for the work queue");
        stop_ranks(q->size);
    }
    free(q->slots), free(q->slot_chunk), free(q->slot_done), free(q->inflight), free(q->msg);
    return q->rc;
}

int sj_sweep_mpi_run(Sweep *s, int rank, int size, int status)
{
    if ((status = agree(s, rank, status))) return status;
    /* rank 0 prepares the folder and tells the others the range and chunk */
    long info[4] = {0, 0, 0, 0};
    if (rank == 0) {
        info[0] = sj_sweep_prepare(s);
        info[1] = s->m.next;
        info[2] = s->m.end;
        /* 64 chunks per thread: the last chunk, which one rank computes
         * while the others have nothing left, is 1/64 of a thread's share
         * (a message per chunk costs microseconds) */
        long n = info[2] - info[1], c = s->chunk ? s->chunk : n / (64L * size * (s->threads ? s->threads : 1));
        info[3] = c < 1 ? 1 : (s->chunk ? c : (c > 256 ? 256 : c));
    }
    MPI_Bcast(info, 4, MPI_LONG, 0, MPI_COMM_WORLD);
    if (info[0]) return rank == 0 ? (int)info[0] : 0;
    s->m.next = info[1];
    s->m.end = info[2];
    SjBatch b = {0};
    status = sj_sweep_setup(s, &b);
    int ok = status == 0, all;
    MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (!all) return rank == 0 ? 1 : 0;
    SjPool *pool = sj_pool_new(s->nwork);
    size_t rs = sj_plan_record_size(&s->lp->p);
    if (rank != 0) {
        work(s, pool, info[3], rs);
        sj_pool_free(pool);
        return 0;
    }
    Queue q = {.s = s, .size = size, .window = 4 * size, .chunk = info[3], .rs = rs};
    long total = s->m.end - s->m.first;
    sjl_progress_start(&s->prog, "sweep", total, s->m.next - s->m.first, s->quiet ? 0 : -1);
    int rc = queue_run(&q, pool);
    sjl_progress_end(&s->prog, s->m.next - s->m.first);
    SjErr me = {0};
    if (sj_manifest_write(s->dir, &s->m, 0, &me) && !rc) rc = q.rc = sj_err(&q.err, SJ_EIO, "%s", me.msg);
    sj_pool_free(pool);
    if (rc == SJ_EINTR) {
        fprintf(stderr, "skipjet: sweep: interrupted: %ld of %ld points written to %s; --resume goes on from there\n",
                s->m.next - s->m.first, total, s->dir);
        return 130;
    }
    if (rc) {
        fprintf(stderr, "skipjet: sweep: %s\n", q.err.msg);
        return 1;
    }
    return sj_sweep_finish(s);
}

/* skipjet sweep under an MPI launcher: a dynamic work queue. Rank 0 reads
 * the plan, owns the output folder, hands out chunks of points (two in
 * flight per rank, at most a window ahead of what is written, so a slow
 * optimisation holds no one up) and computes chunks itself between the
 * messages; the other ranks compute what they are given and send the
 * records back. Rank 0 writes them in index order through the same sink as
 * a single process, so the files are the same bytes. Every rank reads the
 * plan file itself and must find the same plan hash. Only the main thread
 * of a rank calls MPI (MPI_THREAD_FUNNELED). Records cross as bytes: the
 * ranks must run the same build on machines of one kind. */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

/* {==== rank 0 ====} */

typedef struct Queue {
    Sweep *s;
    SjPool *pool;
    int size, window;
    long chunk, nchunks, next, flushed;
    size_t rs;
    unsigned char *slots;   /* window chunks of records */
    long *slot_chunk;       /* the chunk a slot holds, -1: none */
    char *slot_done;
    int *inflight;
    unsigned char *msg;     /* one result message */
    int stop, rc;
    SjErr err;
} Queue;

static long chunk_count(const Queue *q, long c)
{
    long first = q->s->base + c * q->chunk, end = q->s->m.end;
    return end - first < q->chunk ? end - first : q->chunk;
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

static void assign(Queue *q, int w)
{
    long c;
    while (q->inflight[w] < DEPTH && take(q, &c)) {
        MPI_Send(&c, 1, MPI_LONG, w, TAG_ASSIGN, MPI_COMM_WORLD);
        q->inflight[w]++;
    }
}

static void receive(Queue *q, int blocking)
{
    for (;;) {
        int flag = 1;
        MPI_Status st;
        if (blocking) MPI_Probe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &st);
        else MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &st);
        if (!flag) return;
        blocking = 0;
        int bytes;
        MPI_Get_count(&st, MPI_BYTE, &bytes);
        MPI_Recv(q->msg, bytes, MPI_BYTE, st.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        q->inflight[st.MPI_SOURCE]--;
        long head[2];
        memcpy(head, q->msg, sizeof head);
        if (head[1] != SJ_OK) {
            if (!q->rc) {
                q->rc = (int)head[1];
                sj_err(&q->err, q->rc, "rank %d: %s", st.MPI_SOURCE,
                       head[1] == SJ_EINTR ? "interrupted" : (const char *)q->msg + sizeof head);
            }
            q->stop = 1;
            continue;
        }
        int slot = (int)(head[0] % q->window);
        memcpy(q->slots + (size_t)slot * q->chunk * q->rs, q->msg + sizeof head, (size_t)chunk_count(q, head[0]) * q->rs);
        q->slot_done[slot] = 1;
    }
}

static void flush(Queue *q)
{
    while (!q->stop && q->flushed < q->nchunks) {
        int slot = (int)(q->flushed % q->window);
        if (q->slot_chunk[slot] != q->flushed || !q->slot_done[slot]) return;
        long first = q->flushed * q->chunk, count = chunk_count(q, q->flushed);
        SjErr e = {0};
        int rc = sj_sweep_sink(q->s, first, count, q->slots + (size_t)slot * q->chunk * q->rs, &e);
        if (rc) {
            q->rc = rc;
            q->err = e;
            q->stop = 1;
            return;
        }
        sj_sweep_progress(q->s, first + count, q->s->m.end - q->s->base);
        q->slot_chunk[slot] = -1;
        q->flushed++;
    }
}

static int coordinate(Queue *q)
{
    for (int w = 1; w < q->size; w++) assign(q, w);
    while (!q->stop && q->flushed < q->nchunks) {
        long c;
        int local = take(q, &c);
        if (local) {
            int slot = (int)(c % q->window);
            SjErr e = {0};
            int rc = compute(q->s, q->pool, q->s->base + c * q->chunk, chunk_count(q, c),
                             q->slots + (size_t)slot * q->chunk * q->rs, &e);
            if (rc) {
                q->rc = rc;
                q->err = e;
                q->stop = 1;
                break;
            }
            q->slot_done[slot] = 1;
        }
        flush(q);
        int waiting = 0;
        for (int w = 1; w < q->size; w++) waiting += q->inflight[w];
        /* block only when there is nothing to do here and something out there */
        receive(q, !local && waiting > 0);
        flush(q);
        for (int w = 1; w < q->size; w++) assign(q, w);
    }
    /* collect what is still out, then stop every rank */
    for (int w = 1; w < q->size; w++) {
        while (q->inflight[w] > 0) receive(q, 1);
        long stop = -1;
        MPI_Send(&stop, 1, MPI_LONG, w, TAG_ASSIGN, MPI_COMM_WORLD);
    }
    return q->rc;
}

/* {==== the other ranks ====} */

static int work(Sweep *s, SjPool *pool, long chunk, size_t rs)
{
    size_t cap = 2 * sizeof(long) + (size_t)chunk * rs;
    unsigned char *buf[2] = {malloc(cap), malloc(cap)};
    MPI_Request req[2] = {MPI_REQUEST_NULL, MPI_REQUEST_NULL};
    int k = 0, rc = buf[0] && buf[1] ? SJ_OK : SJ_ENOMEM;
    for (;;) {
        long c;
        MPI_Recv(&c, 1, MPI_LONG, 0, TAG_ASSIGN, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (c < 0) break;
        MPI_Wait(&req[k], MPI_STATUS_IGNORE);
        long first = s->base + c * chunk, count = s->m.end - first < chunk ? s->m.end - first : chunk;
        long head[2] = {c, rc};
        SjErr e = {0};
        size_t len = sizeof head;
        if (!rc && buf[k]) {
            head[1] = compute(s, pool, first, count, buf[k] + sizeof head, &e);
            len += head[1] ? strlen(e.msg) + 1 : (size_t)count * rs;
            if (head[1]) memcpy(buf[k] + sizeof head, e.msg, strlen(e.msg) + 1);
        }
        unsigned char *out = buf[k] ? buf[k] : (unsigned char *)head;
        memcpy(out, head, sizeof head);
        MPI_Isend(out, (int)len, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD, &req[k]);
        k ^= 1;
    }
    MPI_Waitall(2, req, MPI_STATUSES_IGNORE);
    free(buf[0]);
    free(buf[1]);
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

int sj_sweep_mpi_run(Sweep *s, int rank, int size, int status)
{
    if ((status = agree(s, rank, status))) return status;
    /* rank 0 prepares the folder and tells the others the range and chunk */
    long info[4] = {0, 0, 0, 0};
    if (rank == 0) {
        info[0] = sj_sweep_prepare(s);
        info[1] = s->m.next;
        info[2] = s->m.end;
        long n = info[2] - info[1], c = s->chunk ? s->chunk : n / (16L * size * (s->threads ? s->threads : 1));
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
    Queue q = {.s = s, .pool = pool, .size = size, .window = 4 * size, .chunk = info[3], .rs = rs};
    q.nchunks = (s->m.end - s->base + q.chunk - 1) / q.chunk;
    q.slots = malloc((size_t)q.window * q.chunk * rs);
    q.slot_chunk = malloc((size_t)q.window * sizeof *q.slot_chunk);
    q.slot_done = calloc((size_t)q.window, 1);
    q.inflight = calloc((size_t)size, sizeof *q.inflight);
    q.msg = malloc(2 * sizeof(long) + (size_t)q.chunk * rs + SJ_ERRMSG_MAX);
    int rc;
    if (!q.slots || !q.slot_chunk || !q.slot_done || !q.inflight || !q.msg) {
        q.stop = 1;
        q.rc = sj_err(&q.err, SJ_ENOMEM, "out of memory for the work queue");
    }
    for (int i = 0; q.slot_chunk && i < q.window; i++) q.slot_chunk[i] = -1;
    long total = s->m.end - s->m.first;
    sjl_progress_start(&s->prog, "sweep", total, s->m.next - s->m.first, s->quiet ? 0 : -1);
    rc = coordinate(&q);
    sjl_progress_end(&s->prog, s->m.next - s->m.first);
    SjErr me = {0};
    if (sj_manifest_write(s->dir, &s->m, 0, &me) && !rc) rc = q.rc = sj_err(&q.err, SJ_EIO, "%s", me.msg);
    free(q.slots), free(q.slot_chunk), free(q.slot_done), free(q.inflight), free(q.msg);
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

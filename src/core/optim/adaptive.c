/* The "adaptive" method: a gradient-free random search with adaptation in
 * the spirit of the paper's optimiser (rotating coordinates, random
 * steps, adaptive step lengths; Latypov and Nikulichev 1985 via Fomin et
 * al.), arranged in batches so that it can evaluate in parallel.
 *
 * It works in the unit cube u = (x - lower) / (upper - lower) over the
 * parameters whose bounds differ. State: a centre u_c (the best point of
 * the current local run), an orthonormal basis d_1..d_n, a signed step
 * length s_k along each d_k, and a scale sigma for random steps.
 *
 * Each batch of B points (all generated from the seed by this thread,
 * before any is evaluated) holds
 *   - a pattern point u_c + g * (last move), when the last batch moved;
 *   - Rosenbrock probes u_c + s_k d_k for the next directions in turn
 *     (a quarter of the batch, at most n);
 *   - random points u_c + sigma * sum_k z_k |s_k| d_k, z ~ N(0, 1).
 * The first batch, and the one after a kick, starts with the start point
 * itself, which becomes the centre the others are judged against.
 * Points are clamped into the cube. After the batch is evaluated (in
 * parallel) the results are taken in index order: a probe that beats the
 * centre's value lengthens its step (s_k *= 3), one that does not
 * reverses and halves it (s_k *= -1/2), as in Rosenbrock's method; the
 * random steps follow the one-fifth success rule on sigma; the best point
 * of the batch, if better, becomes the centre. When every direction has
 * had a success and a failure (or after 3n probes),
 * the basis is rotated onto the progress made since the last rotation
 * (Rosenbrock's construction, with Gram-Schmidt). When a local run stalls
 * (all steps tiny, or no improvement for a while), it restarts: mostly
 * with a kick from the global best (basin hopping: a Gaussian jump of 5,
 * 10 or 20 % of the box, taken as the new centre even when worse), every
 * fourth time from the best of a batch of uniform random points. Penalty
 * coefficients are raised (every 25 n evaluations, and at restarts) while
 * the best point violates a constraint.
 *
 * Nothing here depends on the number of threads: the batch contents come
 * from the seeded generator and the results are consumed in order. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "optim_internal.h"
#include "pool.h"
#include "rng.h"

enum { SLOT_START, SLOT_PATTERN, SLOT_PROBE, SLOT_RANDOM, SLOT_UNIFORM };

#define STEP_INIT 0.1     /* initial probe step, fraction of the box */
#define STEP_GROW 3.0     /* Rosenbrock's alpha */
#define STEP_SHRINK 0.5   /* Rosenbrock's beta */
#define STEP_TINY 1e-9    /* a local run whose steps are all below this has converged */
#define SIGMA_UP 1.2214   /* exp(0.2): random-step success */
#define SIGMA_DOWN 0.9512 /* exp(-0.05): failure; balance at 1/5 success */

typedef struct Slot {
    double *u;   /* point in the unit cube (active parameters) */
    double *x;   /* the full parameter vector handed to eval */
    double *c;   /* constraint values */
    double obj;
    int rc;
    int done;
    int kind;
    int dir;     /* probe direction */
} Slot;

typedef struct Adaptive {
    SjOptRun *r;
    int n;        /* active parameters */
    int *act;     /* their indices in x */
    double *base; /* x with the inactive parameters at their (fixed) value */
    int B;
    SjRng rng;
    SjPool *pool;

    double *D;    /* basis: direction k is D[k*n .. k*n + n - 1] */
    double *s;    /* signed steps */
    char *succ, *fail;
    double *acc;  /* displacement since the last rotation */
    double *move; /* last accepted move */
    double *lam;
    int *ord;
    double sigma;
    double pattern_gain;
    int have_move;
    int next_dir;
    int probes_since_rot;

    /* centre of the local run */
    double *uc;
    double fc, objc;
    double *cc;
    int okc;
    int uniform_next; /* the next batch is a uniform restart sample */
    int kick_next;    /* the next batch starts at kick[] */
    double *kick;
    double *start;    /* the start point in the cube */
    long since_improve;
    long patience;
    long raise_at;
    long raise_every;

    Slot *slot;
    int nslot; /* allocated slots (B may shrink to 1) */
} Adaptive;

/* {==== helpers ====} */

static double dot(const double *a, const double *b, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += a[i] * b[i];
    return s;
}

static void to_x(const Adaptive *a, const double *u, double *x)
{
    const SjOptRun *r = a->r;
    memcpy(x, a->base, (size_t)r->dim * sizeof *x);
    for (int k = 0; k < a->n; k++) {
        int i = a->act[k];
        double v = r->lo[i] + u[k] * (r->hi[i] - r->lo[i]);
        x[i] = v < r->lo[i] ? r->lo[i] : v > r->hi[i] ? r->hi[i] : v;
    }
}

static void clamp01(double *u, int n)
{
    for (int k = 0; k < n; k++) u[k] = u[k] < 0 ? 0 : u[k] > 1 ? 1 : u[k];
}

/* Orthonormalises v against the first m directions of D (twice, for
 * stability); returns its remaining norm (v normalised when > 0). */
static double orthonormalise(double *v, const double *D, int m, int n)
{
    double before = sqrt(dot(v, v, n));
    for (int pass = 0; pass < 2; pass++)
        for (int l = 0; l < m; l++) {
            double p = dot(v, D + (size_t)l * n, n);
            for (int i = 0; i < n; i++) v[i] -= p * D[(size_t)l * n + i];
        }
    double norm = sqrt(dot(v, v, n));
    if (!(norm > 1e-10 * before) || norm == 0) return 0;
    for (int i = 0; i < n; i++) v[i] /= norm;
    return norm;
}

static void reset_stage(Adaptive *a)
{
    memset(a->succ, 0, (size_t)a->n);
    memset(a->fail, 0, (size_t)a->n);
    memset(a->acc, 0, (size_t)a->n * sizeof *a->acc);
    a->probes_since_rot = 0;
}

/* A random orthonormal basis (Gram-Schmidt of Gaussian vectors). */
static void random_basis(Adaptive *a)
{
    int n = a->n, m = 0;
    while (m < n) {
        double *v = a->D + (size_t)m * n;
        for (int i = 0; i < n; i++) v[i] = sj_rng_normal(&a->rng);
        if (orthonormalise(v, a->D, m, n) > 0) m++;
    }
}

static void identity_basis(Adaptive *a)
{
    int n = a->n;
    memset(a->D, 0, (size_t)n * n * sizeof *a->D);
    for (int k = 0; k < n; k++) a->D[(size_t)k * n + k] = 1;
}

/* Sorts ord[0..n) by |lam| descending, ties by index (insertion sort:
 * n is small, and qsort has no context argument in C11). */
static void sort_by_progress(int *ord, const double *lam, int n)
{
    for (int i = 0; i < n; i++) ord[i] = i;
    for (int i = 1; i < n; i++) {
        int v = ord[i], j = i;
        while (j > 0 && fabs(lam[ord[j - 1]]) < fabs(lam[v])) {
            ord[j] = ord[j - 1];
            j--;
        }
        ord[j] = v;
    }
}

/* Rosenbrock's rotation: with lam_k the progress along d_k since the last
 * rotation, sorted by |lam| descending, A_i = sum_{j >= i} lam_j d_j and
 * the new basis is Gram-Schmidt of A_1, A_2, ...; the first new direction
 * points along the total progress. Directions with no progress keep their
 * old direction (orthogonalised). */
static void rotate(Adaptive *a)
{
    int n = a->n;
    double total = sqrt(dot(a->acc, a->acc, n));
    if (!(total > 0)) {
        reset_stage(a);
        return;
    }
    double *newD = malloc((size_t)n * n * sizeof *newD);
    if (!newD) {
        reset_stage(a);
        return;
    }
    for (int k = 0; k < n; k++) a->lam[k] = dot(a->acc, a->D + (size_t)k * n, n);
    sort_by_progress(a->ord, a->lam, n);
    int m = 0;
    for (int i = 0; i < n; i++) {
        double *v = newD + (size_t)m * n;
        memset(v, 0, (size_t)n * sizeof *v);
        int significant = fabs(a->lam[a->ord[i]]) > 1e-9 * total;
        if (significant) {
            for (int j = i; j < n; j++) {
                int k = a->ord[j];
                for (int q = 0; q < n; q++) v[q] += a->lam[k] * a->D[(size_t)k * n + q];
            }
        } else {
            memcpy(v, a->D + (size_t)a->ord[i] * n, (size_t)n * sizeof *v);
        }
        if (orthonormalise(v, newD, m, n) > 0) m++;
    }
    /* fill up (numerically degenerate cases) from the old basis, then the axes */
    for (int k = 0; m < n && k < 2 * n; k++) {
        double *v = newD + (size_t)m * n;
        if (k < n) {
            memcpy(v, a->D + (size_t)k * n, (size_t)n * sizeof *v);
        } else {
            memset(v, 0, (size_t)n * sizeof *v);
            v[k - n] = 1;
        }
        if (orthonormalise(v, newD, m, n) > 0) m++;
    }
    if (m == n) {
        memcpy(a->D, newD, (size_t)n * n * sizeof *newD);
        /* steps: the mean magnitude, and the progress direction gets at
         * least a third of the distance just travelled */
        double mean = 0;
        for (int k = 0; k < n; k++) mean += fabs(a->s[k]);
        mean /= n;
        for (int k = 0; k < n; k++) a->s[k] = mean;
        if (a->s[0] < total / 3) a->s[0] = total / 3;
        if (a->s[0] > 1) a->s[0] = 1;
    }
    free(newD);
    a->next_dir = 0;
    reset_stage(a);
}

static void reset_steps(Adaptive *a, double step)
{
    for (int k = 0; k < a->n; k++) a->s[k] = step;
    a->sigma = 1;
    a->pattern_gain = 1;
    a->have_move = 0;
    a->next_dir = 0;
    a->since_improve = 0;
    reset_stage(a);
}

/* {==== batches ====} */

static void eval_slot(void *ctx, int thread, int i)
{
    Adaptive *a = ctx;
    SjOptRun *r = a->r;
    Slot *sl = &a->slot[i];
    if (r->o->cancel && *r->o->cancel) {
        sl->done = 0;
        return;
    }
    sl->obj = NAN;
    sl->rc = r->eval(r->ud, thread, sl->x, &sl->obj, sl->c);
    sl->done = 1;
}

/* Fills m slots around the centre (or uniformly for a restart sample). */
static int generate(Adaptive *a, int m, const double *start)
{
    int n = a->n, i = 0;
    if (start) {
        /* the start point, and the others around it */
        Slot *sl = &a->slot[i++];
        memcpy(sl->u, start, (size_t)n * sizeof *sl->u);
        memcpy(a->uc, start, (size_t)n * sizeof *a->uc);
        sl->kind = SLOT_START;
    }
    if (a->uniform_next) {
        for (; i < m; i++) {
            Slot *sl = &a->slot[i];
            for (int k = 0; k < n; k++) sl->u[k] = sj_rng_uniform(&a->rng);
            sl->kind = SLOT_UNIFORM;
        }
        return m;
    }
    if (i < m && a->have_move) {
        Slot *sl = &a->slot[i++];
        for (int k = 0; k < n; k++) sl->u[k] = a->uc[k] + a->pattern_gain * a->move[k];
        sl->kind = SLOT_PATTERN;
    }
    int left = m - i;
    /* a quarter of the batch probes (the random steps explore; the probes
     * shape the step lengths they are drawn with) */
    int nprobe = m / 4 > 1 ? m / 4 : 1;
    if (nprobe > left) nprobe = left;
    if (nprobe > n) nprobe = n;
    for (int p = 0; p < nprobe; p++) {
        Slot *sl = &a->slot[i++];
        int k = a->next_dir;
        a->next_dir = (a->next_dir + 1) % n;
        const double *d = a->D + (size_t)k * n;
        for (int q = 0; q < n; q++) sl->u[q] = a->uc[q] + a->s[k] * d[q];
        sl->kind = SLOT_PROBE;
        sl->dir = k;
    }
    for (; i < m; i++) {
        Slot *sl = &a->slot[i];
        memcpy(sl->u, a->uc, (size_t)n * sizeof *sl->u);
        for (int k = 0; k < n; k++) {
            double z = sj_rng_normal(&a->rng) * a->sigma * fabs(a->s[k]);
            const double *d = a->D + (size_t)k * n;
            for (int q = 0; q < n; q++) sl->u[q] += z * d[q];
        }
        sl->kind = SLOT_RANDOM;
    }
    return m;
}

/* Takes the evaluated batch in index order: records each point, adapts
 * the steps, and moves the centre to the best point when it improves. */
static void consume(Adaptive *a, int m)
{
    SjOptRun *r = a->r;
    int n = a->n;
    double f0 = a->fc;
    int best = -1;
    double fbest = a->fc;
    for (int i = 0; i < m && r->stop == SJ_STOP_NONE; i++) {
        Slot *sl = &a->slot[i];
        if (!sl->done) continue;
        double v = sj_optrun_record(r, sl->x, sl->rc, sl->obj, sl->c);
        if (sl->kind == SLOT_START) {
            /* the start point is the centre the others are judged against */
            memcpy(a->uc, sl->u, (size_t)n * sizeof *a->uc);
            a->fc = f0 = fbest = v;
            a->objc = sl->obj;
            memcpy(a->cc, sl->c, (size_t)r->ncon * sizeof *a->cc);
            a->okc = isfinite(v);
            continue;
        }
        int better = v < f0;
        if (sl->kind == SLOT_PROBE) {
            int k = sl->dir;
            if (better) {
                a->s[k] *= STEP_GROW;
                if (fabs(a->s[k]) > 1) a->s[k] = a->s[k] > 0 ? 1 : -1;
                a->succ[k] = 1;
            } else {
                a->s[k] *= -STEP_SHRINK;
                if (a->succ[k]) a->fail[k] = 1;
            }
            a->probes_since_rot++;
        } else if (sl->kind == SLOT_RANDOM) {
            a->sigma *= better ? SIGMA_UP : SIGMA_DOWN;
            if (a->sigma < 0.01) a->sigma = 0.01;
            if (a->sigma > 100) a->sigma = 100;
        }
        if (v < fbest) {
            fbest = v;
            best = i;
        }
    }
    a->uniform_next = 0;
    if (best >= 0) {
        Slot *sl = &a->slot[best];
        for (int k = 0; k < n; k++) {
            a->move[k] = sl->u[k] - a->uc[k];
            a->acc[k] += a->move[k];
        }
        if (!a->okc) {
            /* first centre of a uniform restart: no move to learn from */
            memset(a->move, 0, (size_t)n * sizeof *a->move);
            memset(a->acc, 0, (size_t)n * sizeof *a->acc);
        }
        a->pattern_gain = sl->kind == SLOT_PATTERN ? fmin(2 * a->pattern_gain, 8) : 1;
        a->have_move = a->okc;
        double gain = a->fc - fbest;
        if (!(isfinite(a->fc)) || gain > 1e-12 * fabs(a->fc) + 1e-300) a->since_improve = 0;
        else a->since_improve += m;
        memcpy(a->uc, sl->u, (size_t)n * sizeof *a->uc);
        a->fc = fbest;
        a->objc = sl->obj;
        memcpy(a->cc, sl->c, (size_t)r->ncon * sizeof *a->cc);
        a->okc = 1;
    } else {
        a->have_move = 0;
        a->pattern_gain = 1;
        a->since_improve += m;
    }
}

static int stalled(const Adaptive *a)
{
    if (!a->okc) return a->since_improve >= a->patience;
    double smax = 0;
    for (int k = 0; k < a->n; k++) smax = fmax(smax, fabs(a->s[k]));
    return smax * fmax(a->sigma, 1) < STEP_TINY || a->since_improve >= a->patience;
}

static int all_tried(const Adaptive *a)
{
    for (int k = 0; k < a->n; k++)
        if (!a->succ[k] || !a->fail[k]) return 0;
    return 1;
}

/* A new local run. Mostly a kick (basin hopping): the global best moved
 * by a Gaussian step of 5, 10 or 20 % of the box in turn, evaluated as the
 * first point of the next batch and taken as the new centre even if it is
 * worse; every fourth restart a batch of uniform random points instead.
 * The global best is kept by the run bookkeeping whatever happens. */
static void restart(Adaptive *a)
{
    SjOptRun *r = a->r;
    r->restarts++;
    int type = r->restarts % 4;
    a->okc = 0;
    a->fc = HUGE_VAL;
    if (type == 0 || !r->have_best) {
        a->uniform_next = 1;
        identity_basis(a);
        reset_steps(a, STEP_INIT);
        return;
    }
    static const double kick[] = {0, 0.05, 0.1, 0.2};
    for (int k = 0; k < a->n; k++) {
        int i = a->act[k];
        double u = (r->best.x[i] - r->lo[i]) / (r->hi[i] - r->lo[i]);
        a->kick[k] = u + kick[type] * sj_rng_normal(&a->rng);
    }
    clamp01(a->kick, a->n);
    a->kick_next = 1;
    random_basis(a);
    reset_steps(a, kick[type]);
}

/* {==== the method ====} */

static void adaptive_free(Adaptive *a)
{
    if (a->slot)
        for (int i = 0; i < a->nslot; i++) {
            free(a->slot[i].u);
            free(a->slot[i].x);
            free(a->slot[i].c);
        }
    free(a->slot);
    sj_pool_free(a->pool);
    free(a->act);
    free(a->base);
    free(a->D);
    free(a->s);
    free(a->succ);
    free(a->fail);
    free(a->acc);
    free(a->move);
    free(a->lam);
    free(a->ord);
    free(a->uc);
    free(a->cc);
    free(a->kick);
    free(a->start);
}

/* a's arrays for n active parameters (at least 1) of r->dim, and the pool */
static int adaptive_alloc(Adaptive *a, const double *x0)
{
    SjOptRun *r = a->r;
    int dim = r->dim;
    size_t nc = (size_t)(r->ncon > 0 ? r->ncon : 1);
    a->act = calloc((size_t)dim, sizeof *a->act);
    a->base = calloc((size_t)dim, sizeof *a->base);
    if (!a->act || !a->base) return -1;
    for (int i = 0; i < dim; i++) {
        a->base[i] = x0[i];
        if (r->hi[i] > r->lo[i]) a->act[a->n++] = i;
    }
    int n = a->n > 0 ? a->n : 1;
    a->B = r->o->batch > 0 ? r->o->batch : 8;
    a->D = calloc((size_t)n * n, sizeof *a->D);
    a->s = calloc((size_t)n, sizeof *a->s);
    a->succ = calloc((size_t)n, 1);
    a->fail = calloc((size_t)n, 1);
    a->acc = calloc((size_t)n, sizeof *a->acc);
    a->move = calloc((size_t)n, sizeof *a->move);
    a->lam = calloc((size_t)n, sizeof *a->lam);
    a->ord = calloc((size_t)n, sizeof *a->ord);
    a->uc = calloc((size_t)n, sizeof *a->uc);
    a->kick = calloc((size_t)n, sizeof *a->kick);
    a->start = calloc((size_t)n, sizeof *a->start);
    a->cc = calloc(nc, sizeof *a->cc);
    a->nslot = a->B;
    a->slot = calloc((size_t)a->nslot, sizeof *a->slot);
    if (!a->D || !a->s || !a->succ || !a->fail || !a->acc || !a->move || !a->lam || !a->ord ||
        !a->uc || !a->cc || !a->slot || !a->kick || !a->start)
        return -1;
    for (int i = 0; i < a->B; i++) {
        a->slot[i].u = calloc((size_t)n, sizeof(double));
        a->slot[i].x = calloc((size_t)dim, sizeof(double));
        a->slot[i].c = calloc(nc, sizeof(double));
        if (!a->slot[i].u || !a->slot[i].x || !a->slot[i].c) return -1;
    }
    a->pool = sj_pool_new(r->threads);
    if (!a->pool) return -1;
    r->threads = sj_pool_threads(a->pool);
    return 0;
}

/* the start point in the cube, the first basis and steps, the patience */
static void adaptive_start(Adaptive *a, const double *x0)
{
    SjOptRun *r = a->r;
    int n = a->n > 0 ? a->n : 1;
    sj_rng_seed(&a->rng, r->o->seed);
    for (int k = 0; k < a->n; k++) {
        int i = a->act[k];
        a->start[k] = (x0[i] - r->lo[i]) / (r->hi[i] - r->lo[i]);
    }
    clamp01(a->start, a->n);
    a->fc = HUGE_VAL;
    a->patience = 30L * n > 300 ? 30L * n : 300;
    a->raise_every = 25L * n > 250 ? 25L * n : 250;
    a->raise_at = a->raise_every;
    identity_basis(a);
    reset_steps(a, STEP_INIT);
    if (a->n == 0) a->B = 1; /* nothing to vary: evaluate the one point */
}

/* one batch: generate, evaluate in parallel, consume in order */
static void run_batch(Adaptive *a, const double *from)
{
    SjOptRun *r = a->r;
    long left = sj_optrun_remaining(r);
    int m = left < a->B ? (int)left : a->B;
    generate(a, m, from);
    a->kick_next = 0;
    for (int i = 0; i < m; i++) {
        clamp01(a->slot[i].u, a->n);
        to_x(a, a->slot[i].u, a->slot[i].x);
        a->slot[i].done = 0;
    }
    sj_pool_run(a->pool, m, eval_slot, a);
    for (int i = 0; i < m; i++) r->made += a->slot[i].done;
    consume(a, m);
}

/* after a batch: raise penalties while the best violates a constraint,
 * rotate the basis, restart a stalled local run */
static void adapt(Adaptive *a)
{
    SjOptRun *r = a->r;
    if (r->ncon > 0 && r->evals >= a->raise_at) {
        a->raise_at = r->evals + a->raise_every;
        if (sj_optrun_raise(r) > 0 && a->okc) a->fc = sj_optrun_value(r, a->objc, a->cc, 1);
    }
    if (a->okc && (all_tried(a) || a->probes_since_rot >= 3 * a->n)) rotate(a);
    if (stalled(a)) {
        if (r->ncon > 0 && sj_optrun_raise(r) > 0 && a->okc)
            a->fc = sj_optrun_value(r, a->objc, a->cc, 1);
        restart(a);
    }
}

int sj_opt_adaptive(SjOptRun *r, const double *x0, SjErr *err)
{
    Adaptive a;
    memset(&a, 0, sizeof a);
    a.r = r;
    if (adaptive_alloc(&a, x0) < 0) {
        adaptive_free(&a);
        return sj_err(err, SJ_ENOMEM, "opts: out of memory for the adaptive method (%d parameters)",
                      r->dim);
    }
    adaptive_start(&a, x0);
    int first = 1;
    while (sj_optrun_check(r) == SJ_STOP_NONE) {
        run_batch(&a, first ? a.start : a.kick_next ? a.kick : NULL);
        first = 0;
        if (r->stop != SJ_STOP_NONE) break;
        if (a.n == 0) {
            r->stop = SJ_STOP_CONVERGED;
            break;
        }
        adapt(&a);
    }
    adaptive_free(&a);
    return SJ_OK;
}

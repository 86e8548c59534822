/* A flight's rows made from its knots when first asked for (row_store.h):
 * the states at the knots and at output.dt inside the steps by the
 * steps' cubic Hermite (sj_hermite, as the flight's own events use it),
 * the derived columns from the state through the dynamics' force
 * functions (sj_dyn_forces, sj_cruise_forces) and the models' rows. The
 * flight that recorded rows as it went computed the same functions of the
 * same numbers, so the rows are the ones it gave. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero.h"
#include "flight_models.h"
#include "flight_slide.h"
#include "row_store.h"

int sj_flight_dynamics(const SjScenario *sc, SjIspModel *isp, SjAeroTables *aero, SjDynamics *dyn, SjErr *err)
{
    int rc = sj_isp_init(isp, sc->engine.has_table ? &sc->engine.table : NULL, sc->engine.isp,
                         sc->engine.interp, sc->engine.envelope, sc->engine.isp_const, err);
    if (rc) return rc;
    double S = sj_midsection_area(sc->vehicle.diameter);
    dyn->aero = (SjAero){S, sc->vehicle.cx, sc->vehicle.K, NULL, NULL, 0};
    if (sc->vehicle.has_cx_table) {
        sj_aero_table_init(&aero->cx, &sc->vehicle.cx_table, sc->vehicle.cx_interp, sc->vehicle.cx_envelope);
        dyn->aero.cx_table = &aero->cx;
    }
    if (sc->vehicle.has_K_table) {
        sj_aero_table_init(&aero->K, &sc->vehicle.K_table, sc->vehicle.K_interp, sc->vehicle.K_envelope);
        dyn->aero.K_table = &aero->K;
    }
    dyn->aero.tables = dyn->aero.cx_table || dyn->aero.K_table;
    dyn->ramjet = sj_ramjet_make(isp, sc->engine.capture > 0 ? sc->engine.capture : S, sc->engine.alpha,
                                 sc->engine.L0);
    return SJ_OK;
}

typedef struct Maker {
    SjTrajectory *tr;
    const SjRowStore *st;
    long out_made;       /* rows at output.dt made so far: at most st->out_rows */
    SjDynamics dyn;
    SjFlightModels mod;
    const SjRowModel *m; /* the model dyn is set to */
    double *col[SJ_NCOLS];
} Maker;

static void use_model(Maker *k, const SjRowModel *m)
{
    if (k->m == m) return;
    k->m = m;
    k->dyn.engine = m->engine;
    k->dyn.lift_on = m->lift_on;
    k->dyn.throttle = m->throttle;
    k->dyn.cruise_H = m->cruise_H;
    k->dyn.cruise_V = m->cruise_V;
    k->dyn.booster_thrust_N = m->booster_thrust_N;
    k->dyn.booster_flow_kgs = m->booster_flow_kgs;
}

/* The row at (t, y) under the current model, as the flight made it: a
 * second row at one instant (a switch) replaces the first. */
static void make_row(Maker *k, double t, const double *y)
{
    int cruise = k->m->cruise;
    SjForces f;
    if (cruise) {
        sj_cruise_forces(&k->dyn, y, &f);
    } else if (k->m->slide_M > 0) {
        /* held on the Isp table's top Mach edge: the thrust that holds it */
        void *ud;
        double dy[SJ_ODE_MAXDIM], share;
        SjRhs rhs = sj_models_rhs(&k->mod, sj_dyn_rhs, &ud);
        sj_slide_eval(&k->dyn, rhs, ud, k->m->slide_M, t, y, dy, &f, &share);
    } else {
        sj_dyn_forces(&k->dyn, y, &f);
    }
    double r[SJ_NCOLS];
    r[SJ_COL_T] = t;
    r[SJ_COL_L] = y[SJ_Y_L];
    r[SJ_COL_H] = cruise ? k->dyn.cruise_H : y[SJ_Y_H];
    r[SJ_COL_V] = cruise ? k->dyn.cruise_V : y[SJ_Y_V];
    r[SJ_COL_THETA] = y[SJ_Y_TH];
    r[SJ_COL_M] = y[SJ_Y_M];
    r[SJ_COL_MACH] = f.M;
    r[SJ_COL_QDYN] = f.q;
    r[SJ_COL_RHO] = f.rho;
    r[SJ_COL_P] = f.P;
    r[SJ_COL_X] = f.X;
    r[SJ_COL_Y] = f.Y;
    r[SJ_COL_G] = f.G;
    r[SJ_COL_HEAT] = f.heat_rate;
    r[SJ_COL_Q] = y[SJ_Y_Q];
    r[SJ_COL_ENGINE] = k->m->engine == SJ_ENG_RAMJET ? 1.0 : k->m->engine == SJ_ENG_BOOSTER ? 2.0 : 0.0;
    sj_models_row(&k->mod, y, r[SJ_COL_V], &f, r);
    SjTrajectory *tr = k->tr;
    size_t i = tr->n > 0 && k->col[SJ_COL_T][tr->n - 1] == t ? tr->n - 1 : tr->n;
    if (i >= tr->cap) return; /* never past what row_count reserved */
    if (i == tr->n) tr->n++;
    for (int c = 0; c < SJ_NCOLS; c++)
        if (k->col[c]) k->col[c][i] = r[c];
}

/* The rows at output.dt in the step from knot a to knot b (out_k: the
 * next output instant's index, as the flight counted them). A flight
 * cancelled inside a step stored the whole step but passed only some of
 * its instants: the rows stop where the flight's count (out_rows) does. */
static void step_rows(Maker *k, const double *a, const double *b, long *out_k)
{
    const SjRowStore *st = k->st;
    int ny = st->ny;
    double t0 = a[0], t1 = b[0];
    for (;;) {
        double to = st->out_t0 + (double)*out_k * st->out_dt;
        if (to > t1 || k->out_made >= st->out_rows) break;
        if (to > t0) {
            k->out_made++;
            double y[SJ_ODE_MAXDIM];
            sj_hermite(ny, t0, a + 1, a + 1 + ny, t1, b + 1, b + 1 + ny, to, y);
            make_row(k, to, y);
        }
        (*out_k)++;
    }
}

static void make_rows(Maker *k)
{
    const SjRowStore *st = k->st;
    const double *from = NULL;
    long out_k = 1;
    for (size_t i = 0; i < st->nk; i++) {
        const double *kn = st->knot + i * (size_t)st->stride;
        unsigned kind = st->meta[i] & 3u;
        use_model(k, &st->model[st->meta[i] >> 2]);
        if (kind == SJ_KNOT_ROW) {
            make_row(k, kn[0], kn + 1);
            continue;
        }
        if (kind == SJ_KNOT_STEP && from) step_rows(k, from, kn, &out_k);
        from = kn;
    }
}

/* The rows the knots make at most (the ROW knots and the output instants
 * the flight passed), refused past output.max_rows as the flight's
 * scenario check refuses them. */
static int row_count(const SjRowStore *st, size_t *n, SjErr *err)
{
    size_t rows = (size_t)st->out_rows;
    for (size_t i = 0; i < st->nk; i++) rows += (st->meta[i] & 3u) == SJ_KNOT_ROW;
    *n = rows;
    if (st->out_rows <= st->max_rows) return SJ_OK;
    return sj_err(err, SJ_EINVAL, "output.dt: %g s gives %ld rows, more than output.max_rows = %ld; raise output.dt "
                  "or output.max_rows", st->out_dt, st->out_rows, st->max_rows);
}

int sj_traj_rows(SjTrajectory *tr, SjErr *err)
{
    if (!tr->lazy) return SJ_OK;
    const SjRowStore *st = tr->store;
    size_t rows;
    int rc = row_count(st, &rows, err);
    if (rc) return rc;
    tr->n = 0;
    if (sj_traj_reserve(tr, rows)) return sj_err(err, SJ_ENOMEM, "out of memory making %zu trajectory rows", rows);
    SjScenario *sc = malloc(sizeof *sc);
    SjIspModel *isp = malloc(sizeof *isp);
    SjAeroTables *aero = sc && (st->vehicle.has_cx_table || st->vehicle.has_K_table) ? malloc(sizeof *aero) : NULL;
    Maker k = {.tr = tr, .st = st};
    rc = sc && isp && (aero || !(st->vehicle.has_cx_table || st->vehicle.has_K_table)) ? SJ_OK : sj_err(err, SJ_ENOMEM, "out of memory making the trajectory's rows");
    if (!rc) {
        memset(sc, 0, sizeof *sc);
        sc->vehicle = st->vehicle;
        sc->engine = st->engine;
        sc->earth = st->earth;
        rc = sj_flight_dynamics(sc, isp, aero, &k.dyn, err);
    }
    if (!rc && !(k.dyn.cache = sj_dyn_cache_new())) rc = sj_err(err, SJ_ENOMEM, "out of memory making rows");
    if (!rc) {
        sj_models_init(&k.mod, sc, &k.dyn);
        for (int c = 0; c < SJ_NCOLS; c++) k.col[c] = sj_traj_has(tr, c) ? tr->col[c] : NULL;
        make_rows(&k);
        tr->lazy = 0;
    }
    sj_dyn_cache_free(k.dyn.cache);
    free(aero);
    free(isp);
    free(sc);
    return rc;
}

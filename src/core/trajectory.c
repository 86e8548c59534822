#include "trajectory.h"

#include <stdlib.h>
#include <string.h>

#include "row_block.h"
#include "row_store.h"
#include "sj_error.h"

const SjColumnInfo sj_columns[SJ_NCOLS] = {
    {"t", "s", "time", 0, NULL},
    {"L", "m", "ground range", 0, NULL},
    {"H", "m", "altitude", 0, NULL},
    {"V", "m/s", "speed", 0, NULL},
    {"theta", "deg", "flight-path angle", 1, NULL},
    {"m", "kg", "mass", 0, NULL},
    {"M", "-", "Mach number", 0, NULL},
    {"q", "Pa", "dynamic pressure", 0, NULL},
    {"rho", "kg/m^3", "air density", 0, NULL},
    {"P", "N", "thrust", 0, NULL},
    {"X", "N", "drag", 0, NULL},
    {"Y", "N", "lift", 0, NULL},
    {"G", "kg/s", "fuel flow", 0, NULL},
    {"heat_rate", "W/m^2", "heat-rate bound rho V^3 / 2", 0, NULL},
    {"Q", "J/m^2", "heat-load bound", 0, NULL},
    {"engine", "-", "engine state (0 off, 1 ramjet, 2 booster)", 0, NULL},
    {"q_nose", "W/m^2", "stagnation-point heat flux (Sutton-Graves)", 0, "vehicle.nose_radius > 0"},
    {"Q_nose", "J/m^2", "stagnation-point heat load (integral of q_nose)", 0, "vehicle.nose_radius > 0"},
    {"T_wall", "K", "radiative-equilibrium nose temperature", 0, "vehicle.nose_radius > 0"},
    {"lat", "deg", "latitude", 1, SJ_EARTH_NEEDS},
    {"lon", "deg", "longitude (-180, 180]", 1, SJ_EARTH_NEEDS},
    {"heading", "deg", "heading of the velocity, clockwise from north [0, 360)", 1, SJ_EARTH_NEEDS},
};

int sj_column_find(const char *name)
{
    for (int i = 0; i < SJ_NCOLS; i++)
        if (strcmp(sj_columns[i].name, name) == 0) return i;
    return -1;
}

const char *const sj_event_names[SJ_NEVKINDS] = {
    "launch", "guide_clear", "booster_out", "intake_open", "boost_end",
    "engine_on", "engine_off", "fuel_out", "apogee", "perigee",
    "envelope_exit", "envelope_enter", "thrust_short", "descent",
    "impact", "stop",
};

const char *const sj_end_names[SJ_NENDS] = {
    "ground", "t_max", "V_min", "theta_max", "max_steps", "interrupted", "error",
};

const char *const sj_segment_names[SJ_NSEGS] = {"boost", "basic", "descent"};

void sj_traj_init(SjTrajectory *tr)
{
    memset(tr, 0, sizeof *tr);
    tr->cols = SJ_COLS_PAPER;
}

void sj_traj_free(SjTrajectory *tr)
{
    sj_block_put(tr->block, tr->block_bytes);
    free(tr->ev);
    free(tr->work);
    sj_rows_free(tr->store);
    sj_traj_init(tr); /* empty, as new: the paper's columns with no rows */
}

void sj_traj_clear(SjTrajectory *tr)
{
    tr->n = 0;
    tr->nev = 0;
    tr->lazy = 0;
    if (tr->store) tr->store->nk = tr->store->nm = tr->store->last_state = 0;
    memset(&tr->sum, 0, sizeof tr->sum);
    memset(&tr->cost, 0, sizeof tr->cost);
}

/* The columns cols with room for cap rows (or more, when the block got
 * is larger) in one new block, the n rows made so far copied into those
 * held before; the old block goes back. A column not held has no
 * buffer. */
static int layout(SjTrajectory *tr, unsigned cols, size_t cap)
{
    size_t nc = (size_t)__builtin_popcount(cols), got = 0;
    double *b = cap && nc ? sj_block_get((cap + 16) * nc * sizeof *b, &got) : NULL;
    if (cap && nc && !b) return SJ_ENOMEM;
    if (nc) {
        /* columns a cache line apart, never a multiple of 4 kB: rows are
         * written across all columns at once, and columns at one offset
         * modulo 4 kB would share the cache's sets (25 % slower rows) */
        cap = got / (nc * sizeof *b);
        cap -= cap % 8;
        if (cap % 512 == 0) cap -= 8;
    }
    double *col[SJ_NCOLS] = {0};
    for (int i = 0, k = 0; i < SJ_NCOLS && b; i++) {
        if (!(cols >> i & 1u)) continue;
        col[i] = b + (size_t)k++ * cap;
        if (tr->col[i] && tr->n) memcpy(col[i], tr->col[i], tr->n * sizeof *b);
    }
    sj_block_put(tr->block, tr->block_bytes);
    memcpy(tr->col, col, sizeof col);
    tr->block = b, tr->block_bytes = got;
    tr->cols = cols;
    tr->cap = b ? cap : 0;
    return SJ_OK;
}

int sj_traj_reserve(SjTrajectory *tr, size_t cap)
{
    return cap <= tr->cap && tr->cap ? SJ_OK : layout(tr, tr->cols, cap > tr->n ? cap : tr->n + 1);
}

int sj_traj_set_columns(SjTrajectory *tr, unsigned cols)
{
    cols &= (1u << SJ_NCOLS) - 1;
    if (cols == tr->cols) return SJ_OK;
    if (!tr->cap) { /* no buffers yet: the next reserve lays them out */
        tr->cols = cols;
        return SJ_OK;
    }
    if (layout(tr, cols, tr->cap) == SJ_OK) return SJ_OK; /* a column taken up by a later run */
    sj_block_put(tr->block, tr->block_bytes); /* never a held column without its buffer: none at all */
    memset(tr->col, 0, sizeof tr->col);
    tr->block = NULL, tr->block_bytes = 0, tr->cap = tr->n = 0;
    tr->cols = cols;
    return SJ_ENOMEM;
}

int sj_traj_push_row(SjTrajectory *tr, const double *row)
{
    if (tr->n == tr->cap && layout(tr, tr->cols, tr->cap ? tr->cap * 2 : 1024)) return SJ_ENOMEM;
    for (int i = 0; i < SJ_NCOLS; i++)
        if (sj_traj_has(tr, i)) tr->col[i][tr->n] = row[i];
    tr->n++;
    return SJ_OK;
}

int sj_traj_push_event(SjTrajectory *tr, const SjEvent *e)
{
    if (tr->nev == tr->evcap) {
        size_t cap = tr->evcap ? tr->evcap * 2 : 64;
        SjEvent *p = realloc(tr->ev, cap * sizeof *p);
        if (!p) return SJ_ENOMEM;
        tr->ev = p;
        tr->evcap = cap;
    }
    tr->ev[tr->nev++] = *e;
    return SJ_OK;
}

size_t sj_traj_bytes(const SjTrajectory *tr)
{
    size_t b = sizeof *tr + tr->evcap * sizeof *tr->ev;
    b += tr->block_bytes;
    const SjRowStore *st = tr->store;
    if (st)
        b += sizeof *st + st->kcap * ((size_t)st->stride * sizeof(double) + sizeof *st->meta) +
             st->mcap * sizeof *st->model;
    return b;
}

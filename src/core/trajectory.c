#include "trajectory.h"

#include <stdlib.h>
#include <string.h>

#include "sj_error.h"

const SjColumnInfo sj_columns[SJ_NCOLS] = {
    {"t", "s", "time", 0},
    {"L", "m", "ground range", 0},
    {"H", "m", "altitude", 0},
    {"V", "m/s", "speed", 0},
    {"theta", "deg", "flight-path angle", 1},
    {"m", "kg", "mass", 0},
    {"M", "-", "Mach number", 0},
    {"q", "Pa", "dynamic pressure", 0},
    {"rho", "kg/m^3", "air density", 0},
    {"P", "N", "thrust", 0},
    {"X", "N", "drag", 0},
    {"Y", "N", "lift", 0},
    {"G", "kg/s", "fuel flow", 0},
    {"heat_rate", "W/m^2", "heat-rate bound rho V^3 / 2", 0},
    {"Q", "J/m^2", "heat-load bound", 0},
    {"engine", "-", "engine state (0 off, 1 ramjet, 2 booster)", 0},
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
}

void sj_traj_free(SjTrajectory *tr)
{
    for (int i = 0; i < SJ_NCOLS; i++) free(tr->col[i]);
    free(tr->ev);
    free(tr->work);
    memset(tr, 0, sizeof *tr);
}

void sj_traj_clear(SjTrajectory *tr)
{
    tr->n = 0;
    tr->nev = 0;
    memset(&tr->sum, 0, sizeof tr->sum);
    memset(&tr->cost, 0, sizeof tr->cost);
}

int sj_traj_push_row(SjTrajectory *tr, const double *row)
{
    if (tr->n == tr->cap) {
        size_t cap = tr->cap ? tr->cap * 2 : 1024;
        for (int i = 0; i < SJ_NCOLS; i++) {
            double *p = realloc(tr->col[i], cap * sizeof *p);
            if (!p) return SJ_ENOMEM;
            tr->col[i] = p;
        }
        tr->cap = cap;
    }
    for (int i = 0; i < SJ_NCOLS; i++) tr->col[i][tr->n] = row[i];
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

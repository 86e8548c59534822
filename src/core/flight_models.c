#include "flight_models.h"

#include <math.h>
#include <string.h>

#include "earth.h"
#include "heating.h"

unsigned sj_models_of(const SjScenario *sc)
{
    int earth = sc->earth.track || sc->earth.rotation || sj_bank_nonzero(sc->vehicle.bank, &sc->vehicle.bank_nodes);
    return (sc->vehicle.nose_radius > 0 ? SJ_MODEL_NOSE : 0) | (earth ? SJ_MODEL_EARTH : 0) |
           (sc->vehicle.has_cx_table ? SJ_MODEL_CX_TABLE : 0) | (sc->vehicle.has_K_table ? SJ_MODEL_K_TABLE : 0);
}

static void earth_init(SjFlightModels *m, const SjScenario *sc, SjDynamics *dyn)
{
    m->models |= SJ_MODEL_EARTH;
    m->cols |= SJ_COLS_EARTH;
    m->rot = (SjRotating){.dyn = dyn, .omega = sc->earth.rotation ? SJ_OMEGA_EARTH : 0, .iu = m->ny};
    sj_rot_set_bank(&m->rot, sc->vehicle.bank, &sc->vehicle.bank_nodes);
    m->ny += 6;
    m->coupled = sc->earth.rotation || sj_bank_nonzero(sc->vehicle.bank, &sc->vehicle.bank_nodes);
    m->lat0 = sc->earth.lat0, m->lon0 = sc->earth.lon0, m->azimuth = sc->earth.azimuth;
}

void sj_models_init(SjFlightModels *m, const SjScenario *sc, SjDynamics *dyn)
{
    memset(m, 0, sizeof *m);
    m->ny = SJ_NY;
    m->cols = SJ_COLS_PAPER;
    m->dyn = dyn;
    m->i_qn = -1;
    if (sj_models_of(sc) & SJ_MODEL_NOSE) {
        m->models |= SJ_MODEL_NOSE;
        m->cols |= SJ_COLS_NOSE;
        m->i_qn = m->ny++;
        m->nose_factor = sj_nose_factor(sc->vehicle.nose_radius);
        m->emissivity = sc->vehicle.emissivity;
    }
    m->rot.iu = -1;
    if (sj_models_of(sc) & SJ_MODEL_EARTH) earth_init(m, sc, dyn);
    m->models |= sj_models_of(sc) & (SJ_MODEL_CX_TABLE | SJ_MODEL_K_TABLE); /* no component, no column */
}

void sj_models_scale(const SjFlightModels *m, double *scale)
{
    if (m->i_qn >= 0) scale[m->i_qn] = INFINITY; /* rides along: never shapes a step */
    /* coupled: the position to L's 10 km over the radius, the heading to
     * theta's 1 rad; else they ride along */
    for (int i = 0; m->rot.iu >= 0 && i < 6; i++)
        scale[m->rot.iu + i] = !m->coupled ? INFINITY : i < 3 ? 1e4 / SJ_R_EARTH : 1.0;
}

static int cruising(const SjFlightModels *m) { return m->inner == sj_cruise_rhs; }

static double speed(const SjFlightModels *m, const double *y)
{
    return cruising(m) ? m->dyn->cruise_V : y[SJ_Y_V];
}

/* the dynamics' derivatives, then the models' from the forces of that call */
static int models_rhs(double t, const double *y, double *dy, void *ud)
{
    SjFlightModels *m = ud;
    int earth = m->rot.iu >= 0, cruise = cruising(m);
    int rc = earth && !cruise ? sj_rot_rhs(t, y, dy, &m->rot) : m->inner(t, y, dy, m->dyn);
    if (rc) return rc;
    if (earth && cruise) sj_rot_great_circle(&m->rot, y, m->dyn->cruise_V, m->dyn->cruise_H, dy);
    const SjForces *f = sj_dyn_cached(m->dyn, y);
    SjForces local;
    if (!f) {
        sj_dyn_forces_at(m->dyn, cruising(m), y, &local);
        f = &local;
    }
    if (m->i_qn >= 0) dy[m->i_qn] = sj_nose_flux(m->nose_factor, f->rho, speed(m, y));
    return 0;
}

SjRhs sj_models_rhs(SjFlightModels *m, SjRhs inner, void **ud)
{
    m->inner = inner;
    if (m->ny == SJ_NY) {
        *ud = m->dyn;
        return inner;
    }
    *ud = m;
    return models_rhs;
}

void sj_models_start(const SjFlightModels *m, double *y)
{
    if (m->i_qn >= 0) y[m->i_qn] = 0;
    if (m->rot.iu >= 0) sj_rot_place(m->lat0, m->lon0, m->azimuth, y + m->rot.iu, y + m->rot.iu + 3);
}

void sj_models_basic(SjFlightModels *m, const double *y)
{
    if (m->i_qn >= 0) m->qn_basic = y[m->i_qn];
    if (m->rot.iu >= 0) memcpy(m->u_basic, y + m->rot.iu, sizeof m->u_basic);
}

void sj_models_basic_start(SjFlightModels *m, double t)
{
    if (m->rot.iu >= 0) sj_rot_bank_start(&m->rot, t);
}

void sj_models_row(const SjFlightModels *m, const double *y, double V, const SjForces *f, double *row)
{
    if (m->i_qn >= 0) {
        double q = sj_nose_flux(m->nose_factor, f->rho, V);
        row[SJ_COL_Q_NOSE] = q;
        row[SJ_COL_QN] = y[m->i_qn];
        row[SJ_COL_T_WALL] = sj_wall_temperature(q, m->emissivity);
    }
    if (m->rot.iu >= 0)
        sj_rot_ground(y + m->rot.iu, y + m->rot.iu + 3, &row[SJ_COL_LAT], &row[SJ_COL_LON], &row[SJ_COL_HEADING]);
}

void sj_models_track(const SjFlightModels *m, double V, const SjForces *f, SjSummary *s)
{
    if (m->i_qn >= 0) {
        double q = sj_nose_flux(m->nose_factor, f->rho, V);
        if (q > s->q_nose_max) s->q_nose_max = q;
    }
}

void sj_models_finish(const SjFlightModels *m, const double *y, SjSummary *s)
{
    s->models = m->models;
    if (m->i_qn >= 0) {
        s->Q_nose = y[m->i_qn] - m->qn_basic;
        s->T_wall_max = sj_wall_temperature(s->q_nose_max, m->emissivity); /* T_w grows with q */
    }
    if (m->rot.iu >= 0) {
        const double *u = y + m->rot.iu;
        s->downrange = SJ_R_EARTH * sj_rot_angle(m->u_basic, u);
        sj_rot_ground(u, u + 3, &s->lat_end, &s->lon_end, &s->heading_end);
    }
}

/* sj.optimize's result table: the best scenario and its trajectory, the
 * search's history, the constraints with their final values, and how the
 * run went. */
#include <math.h>

#include "earth.h"
#include "loptimize.h"

static void setnum(lua_State *L, const char *k, double v)
{
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k);
}

static void setint(lua_State *L, const char *k, lua_Integer v)
{
    lua_pushinteger(L, v);
    lua_setfield(L, -2, k);
}

static void setstr(lua_State *L, const char *k, const char *v)
{
    lua_pushstring(L, v);
    lua_setfield(L, -2, k);
}

/* best_scenario: the given scenario, normalised, with the schedule written
 * out; trajectory and summary: its flight */
static void push_best(lua_State *L, int R, int sc_idx, SjSchedResult *r)
{
    sjl_pushscenario_from(L, sc_idx);
    sjl_pushschedule(L, &r->schedule);
    lua_setfield(L, -2, "schedule");
    lua_pushvalue(L, -1);
    lua_setfield(L, R, "best_scenario");
    int B = lua_gettop(L);
    sjl_pushtrajectory(L, &r->trajectory, &r->best, B);
    lua_setfield(L, R, "trajectory");
    lua_pop(L, 1);
    lua_getfield(L, R, "trajectory");
    lua_getfield(L, -1, "summary");
    lua_setfield(L, R, "summary");
    lua_pop(L, 1);
}

/* x and the names of its components */
static void push_point(lua_State *L, int R, const SjSchedResult *r)
{
    const SjOptResult *op = &r->opt;
    lua_createtable(L, op->dim, 0);
    for (int i = 0; i < op->dim; i++) {
        lua_pushnumber(L, op->x[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, R, "x");
    lua_createtable(L, op->dim, 0);
    for (int i = 0; i < op->dim; i++) {
        char name[32];
        lua_pushstring(L, sj_param_name(&r->param, i, name, sizeof name));
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, R, "x_names");
}

static void push_history(lua_State *L, int R, const SjOptResult *op, const SjSchedOptions *o,
                         const LOpt *lo)
{
    lua_createtable(L, (int)op->n_history, 0);
    for (long i = 0; i < op->n_history; i++) {
        lua_createtable(L, 0, 5);
        setint(L, "eval", op->history[i].eval);
        setnum(L, "value", op->history[i].value);
        setnum(L, "objective", op->history[i].objective);
        setnum(L, "wall_s", op->history[i].wall_s);
        if (o->objective == SJ_SOBJ_RANGE && o->nobj < 2 && op->history[i].objective < 10)
            setnum(L, "range", lo->unit / op->history[i].objective);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    lua_setfield(L, R, "history");
}

/* constraint j's quantity, kind, bound and actual value; returns the
 * factor from core to user units */
static double push_constraint_bound(lua_State *L, const SjSchedResult *r, const SjSchedOptions *o,
                                    int j)
{
    if (o->objective == SJ_SOBJ_FUEL && j == o->ncon) {
        setstr(L, "quantity", "range");
        setstr(L, "kind", "min");
        setnum(L, "bound", o->required_range_m);
        setnum(L, "actual", o->required_range_m - r->con_value[j]);
    }
    if (j >= o->ncon) return 1;
    static const char *const kind_names[] = {"min", "max", "eq"};
    const SjSchedConstraint *q = &o->con[j];
    double scale = sj_summary_is_angle(q->qty) ? 1 / SJ_DEG : 1;
    setstr(L, "quantity", sj_summary_name(q->qty));
    setnum(L, "bound", q->bound * scale);
    double actual = q->kind == SJ_SCON_MIN ? q->bound - r->con_value[j] : r->con_value[j] + q->bound;
    setnum(L, "actual", actual * scale);
    setstr(L, "kind", kind_names[q->kind]);
    return scale;
}

static void push_constraints(lua_State *L, int R, const SjSchedResult *r, const SjSchedOptions *o)
{
    lua_createtable(L, r->ncon, 0);
    for (int j = 0; j < r->ncon; j++) {
        lua_createtable(L, 0, 8);
        setstr(L, "name", r->con_name[j]);
        double scale = push_constraint_bound(L, r, o, j);
        setnum(L, "value", r->con_value[j] * scale);
        setnum(L, "eps", r->con[j].eps * scale);
        setnum(L, "k", r->opt.penalty_k[j]);
        lua_pushboolean(L, r->con_holds[j]);
        lua_setfield(L, -2, "holds");
        lua_rawseti(L, -2, j + 1);
    }
    lua_setfield(L, R, "constraints");
}

/* how the run went: budget used, method, seed, why it stopped */
static void push_run(lua_State *L, const SjSchedResult *r)
{
    const SjOptResult *op = &r->opt;
    lua_pushboolean(L, r->feasible);
    lua_setfield(L, -2, "feasible");
    lua_pushboolean(L, r->flight_ok);
    lua_setfield(L, -2, "flight_ok");
    setint(L, "evals", op->evals);
    setint(L, "failed_evals", op->failed_evals);
    setnum(L, "wall_s", op->wall_s);
    setstr(L, "method", op->method);
    setint(L, "seed", (lua_Integer)op->seed);
    setint(L, "threads", op->threads);
    setstr(L, "param", sj_param_kind_name(r->param.kind));
    setint(L, "burns", r->param.burns);
    setint(L, "dim", op->dim);
    setstr(L, "stop", sj_opt_stop_name(op->stop));
    setint(L, "restarts", op->restarts);
    if (op->polish_at > 0) setint(L, "polish_at", op->polish_at);
    if (isfinite(r->initial_range_m)) setnum(L, "initial_range", r->initial_range_m);
    lua_createtable(L, r->start_warning[0] ? 1 : 0, 0);
    if (r->start_warning[0]) {
        lua_pushstring(L, r->start_warning);
        lua_rawseti(L, -2, 1);
    }
    lua_setfield(L, -2, "warnings");
}

void lopt_push_result(lua_State *L, int sc_idx, SjSchedResult *r, const SjSchedOptions *o,
                      const LOpt *lo)
{
    lua_createtable(L, 0, 24);
    int R = lua_gettop(L);
    push_best(L, R, sc_idx, r);
    setnum(L, "value", r->opt.value);
    setnum(L, "objective", r->opt.objective);
    push_point(L, R, r);
    push_history(L, R, &r->opt, o, lo);
    push_constraints(L, R, r, o);
    push_run(L, r);
    lopt_push_front(L, R, sc_idx, &r->front);
}

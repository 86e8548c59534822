/* The peer benchmark: the flights of bench_core on Boost.Odeint, as a C++
 * user would write them without skipjet, against skipjet on the same
 * cases in the same run (key=value lines, never a test).
 *
 * The peer is make_dense_output(tol, tol, runge_kutta_dopri5) on skipjet's
 * own right-hand side (sj_dyn_rhs, sj_cruise_rhs: the same US76 air, Isp
 * table and interpolation, booster, ramjet and aerodynamics), so the two
 * differ only in how they integrate. It flies piecewise between engine
 * switches (a step that passes a switch is cut back to it on the dense
 * output and the stepper started again there), and finds fuel-out, ground
 * impact, V_min and theta_max by bisection on the dense output.
 *
 * Per case and range-error target (2e-5, 1e-6 against skipjet's DOP853 at
 * rtol 1e-12), each code's loosest tolerance in a quarter-decade sweep from
 * 1e-3 to 1e-11 whose error and every tighter one's meet the target, then
 * the time per flight at it: skipjet and the peer timed in turns, the best
 * of SJ_PEER_REPEATS (default 5) rounds of SJ_PEER_S seconds (default
 * 0.1) each, on this thread's CPU clock. SJ_PEER_DEBUG=1: each
 * tolerance's range error on stderr. */
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include <boost/numeric/odeint.hpp>

extern "C" {
#include "dynamics.h"
#include "earth.h"
#include "peer_cases.h"
}

namespace odeint = boost::numeric::odeint;
using State = std::array<double, SJ_NY>;

namespace {

/* The model of one flight: skipjet's dynamics, set up from the scenario
 * as the flight driver does it. */
struct Model {
    SjIspModel isp;
    SjDynamics dyn{};
    int cruise = 0;
    long rhs = 0;

    explicit Model(const SjScenario *sc)
    {
        sj_isp_init(&isp, sc->engine.has_table ? &sc->engine.table : nullptr, sc->engine.isp,
                    sc->engine.interp, sc->engine.envelope, sc->engine.isp_const, nullptr);
        double S = SJ_PI * sc->vehicle.diameter * sc->vehicle.diameter / 4;
        dyn.aero = SjAero{S, sc->vehicle.cx, sc->vehicle.K, nullptr, nullptr, 0};
        dyn.ramjet = sj_ramjet_make(&isp, sc->engine.capture > 0 ? sc->engine.capture : S, sc->engine.alpha,
                                    sc->engine.L0);
        dyn.throttle = 1;
        dyn.lift_on = 1;
        dyn.engine = SJ_ENG_OFF;
        dyn.cache = sj_dyn_cache_new();
    }
    ~Model() { sj_dyn_cache_free(dyn.cache); }
    Model(const Model &) = delete;
    Model &operator=(const Model &) = delete;
};

struct System {
    Model *m;
    void operator()(const State &x, State &dxdt, double t) const
    {
        m->rhs++;
        if (m->cruise) sj_cruise_rhs(t, x.data(), dxdt.data(), &m->dyn);
        else sj_dyn_rhs(t, x.data(), dxdt.data(), &m->dyn);
    }
};

using Stepper = decltype(odeint::make_dense_output(1e-6, 1e-6, odeint::runge_kutta_dopri5<State>()));

enum End { END_TIME, END_FUEL, END_STOP };

/* The flight in progress. */
struct Peer {
    const SjScenario *sc;
    Model m;
    Stepper st;
    State x{};
    double t = 0, dt = 0.1, m_fuel_out = 0;
    long steps = 0;

    Peer(const SjScenario *s, double tol)
        : sc(s), m(s), st(odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<State>()))
    {
        x = {sc->start.L, sc->start.H, sc->start.V, sc->start.theta, sc->vehicle.mass, 0};
        t = sc->start.t;
        dt = sc->integrator.dt > 0 ? sc->integrator.dt : 0.1;
        m_fuel_out = sc->vehicle.mass - sc->vehicle.fuel;
    }

    /* The terminal events' functions at x (negative: past the event). */
    double g(int k, const State &s) const
    {
        switch (k) {
        case 0: return s[SJ_Y_H];
        case 1: return s[SJ_Y_V] - sc->stop.V_min;
        case 2: return sc->stop.theta_max - std::fabs(s[SJ_Y_TH]);
        default: return s[SJ_Y_M] - m_fuel_out;
        }
    }

    /* Bisection of event k on the last step's dense output over [a, b]
     * (g >= 0 at a, < 0 at b): the first time it is < 0, to 1e-12 s. */
    double root(int k, double a, double b)
    {
        State s;
        while (b - a > 1e-12 * (1 + std::fabs(b))) {
            double c = 0.5 * (a + b);
            st.calc_state(c, s);
            if (g(k, s) < 0) b = c;
            else a = c;
        }
        return b;
    }

    /* Flies to t_end or the first event (fuel: fuel-out watched too). */
    End segment(double t_end, bool fuel)
    {
        System sys{&m};
        st.initialize(x, t, dt);
        int nev = fuel ? 4 : 3;
        for (;;) {
            std::pair<double, double> span = st.do_step(sys);
            steps++;
            double t0 = span.first, t1 = span.second, te = t1 < t_end ? t1 : t_end;
            State s;
            if (te < t1) st.calc_state(te, s);
            else s = st.current_state();
            int first = -1;
            double tf = te;
            for (int k = 0; k < nev; k++)
                if (g(k, s) < 0) {
                    double r = root(k, t0, te);
                    if (first < 0 || r < tf) first = k, tf = r;
                }
            if (first >= 0 || te == t_end) {
                if (first >= 0) st.calc_state(tf, x);
                else x = s;
                t = first >= 0 ? tf : te;
                dt = st.current_time_step();
                return first < 0 ? END_TIME : first == 3 ? END_FUEL : END_STOP;
            }
        }
    }

    void engine(SjEngineMode e, double throttle = 1)
    {
        m.dyn.engine = e;
        m.dyn.throttle = throttle;
        sj_dyn_forget(&m.dyn);
    }

    /* The whole flight; the range. */
    double fly()
    {
        double t_max = sc->start.t + sc->stop.t_max;
        if (sc->mode == SJ_MODE_CRUISE) {
            m.cruise = 1;
            m.dyn.cruise_H = x[SJ_Y_H];
            m.dyn.cruise_V = x[SJ_Y_V];
            x[SJ_Y_TH] = 0;
            engine(SJ_ENG_RAMJET);
            End e = segment(t_max, true);
            if (e != END_FUEL) return x[SJ_Y_L] - sc->start.L;
            x[SJ_Y_H] = m.dyn.cruise_H;
            x[SJ_Y_V] = m.dyn.cruise_V;
            x[SJ_Y_TH] = 0;
            m.cruise = 0;
            engine(SJ_ENG_OFF);
            /* free flight is another system: the cruise's long steps would
             * throw the first one far off (Boost accepts a NaN error) */
            dt = sc->integrator.dt > 0 ? sc->integrator.dt : 0.1;
        } else if (sc->mode == SJ_MODE_SKIP) {
            for (int i = 0; i < sc->schedule.n; i++) {
                const SjBurn &b = sc->schedule.burn[i];
                double on = sc->start.t + b.on_s, off = sc->start.t + b.off_s;
                if (on > t && segment(on < t_max ? on : t_max, false) != END_TIME) return x[SJ_Y_L] - sc->start.L;
                if (t >= t_max) return x[SJ_Y_L] - sc->start.L;
                engine(SJ_ENG_RAMJET, sj_burn_throttle(&b));
                End e = segment(off < t_max ? off : t_max, true);
                engine(SJ_ENG_OFF);
                if (e == END_STOP || t >= t_max) return x[SJ_Y_L] - sc->start.L;
                if (e == END_FUEL) break;
            }
        }
        segment(t_max, false);
        return x[SJ_Y_L] - sc->start.L;
    }
};

PeerRun peer_fly(const SjScenario *sc, double tol)
{
    Peer p(sc, tol);
    PeerRun r;
    r.range = p.fly();
    r.steps = p.steps;
    r.rhs = p.m.rhs;
    return r;
}

using Code = std::function<PeerRun(const SjScenario *, double)>;

double env_or(const char *name, double dflt)
{
    const char *e = std::getenv(name);
    double v = e ? std::atof(e) : 0;
    return v > 0 ? v : dflt;
}

/* The loosest tolerance of the sweep whose error and every tighter one's
 * are within target; NaN when none is. */
double best_tol(const Code &code, const SjScenario *sc, double Lref, double target)
{
    double best = NAN;
    for (double e10 = -3; e10 >= -11; e10 -= 0.25) {
        double tol = std::pow(10, e10);
        double err = std::fabs(code(sc, tol).range - Lref) / Lref;
        if (std::getenv("SJ_PEER_DEBUG")) std::fprintf(stderr, "tol=%.3g err=%.3g\n", tol, err);
        if (!(err <= target)) best = NAN;
        else if (!std::isfinite(best)) best = tol;
    }
    return best;
}

/* Seconds per flight of code at tol over one round of the budget. */
double round_s(const Code &code, const SjScenario *sc, double tol, double budget)
{
    double t0 = peer_cpu_s(), el;
    long n = 0;
    do {
        code(sc, tol);
        n++;
        el = peer_cpu_s() - t0;
    } while (el < budget);
    return el / (double)n;
}

enum { NCODES = 3, PEER = 2 }; /* skipjet dopri5, skipjet DOP853, the peer */

void run_case(int c, const Code codes[NCODES], const char *const names[NCODES])
{
    SjScenario sc;
    const char *name = peer_case(c, &sc);
    double Lref = peer_skipjet(&sc, 1, 1e-12).range;
    /* the peer's own tight flight: agrees with the reference when the two
     * fly the same model */
    double Lpeer = peer_fly(&sc, 1e-12).range;
    std::printf("bench=peer case=%s ref_range_m=%.4f peer_tight_range_m=%.4f peer_tight_rel_diff=%.2e\n", name, Lref,
                Lpeer, std::fabs(Lpeer - Lref) / Lref);
    static const double targets[2] = {2e-5, 1e-6};
    int repeats = (int)env_or("SJ_PEER_REPEATS", 5);
    double budget = env_or("SJ_PEER_S", 0.1);
    for (double target : targets) {
        double tol[NCODES], best[NCODES];
        for (int k = 0; k < NCODES; k++) tol[k] = best_tol(codes[k], &sc, Lref, target), best[k] = INFINITY;
        for (int r = 0; r < repeats; r++)
            for (int k = 0; k < NCODES; k++)
                if (std::isfinite(tol[k])) best[k] = std::fmin(best[k], round_s(codes[k], &sc, tol[k], budget));
        for (int k = 0; k < NCODES; k++) {
            PeerRun run = std::isfinite(tol[k]) ? codes[k](&sc, tol[k]) : PeerRun{NAN, 0, 0};
            std::printf("bench=peer case=%s target=%g code=%s tol=%.3g us_per_traj=%.1f range_rel_err=%.2e "
                        "steps=%ld rhs_per_traj=%ld\n",
                        name, target, names[k], tol[k], best[k] * 1e6, std::fabs(run.range - Lref) / Lref, run.steps,
                        run.rhs);
        }
        /* skipjet's fastest method against the peer */
        int fast = best[1] < best[0] ? 1 : 0;
        std::printf("bench=peer case=%s target=%g skipjet_best=%s speedup_vs_peer=%.2f\n", name, target, names[fast],
                    best[PEER] / best[fast]);
        std::fflush(stdout);
    }
}

} // namespace

int main()
{
    const Code codes[NCODES] = {[](const SjScenario *sc, double tol) { return peer_skipjet(sc, 0, tol); },
                                [](const SjScenario *sc, double tol) { return peer_skipjet(sc, 1, tol); }, peer_fly};
    const char *const names[NCODES] = {"skipjet_dopri5", "skipjet_dop853", "odeint_dopri5"};
    for (int c = 0; c < PEER_NCASES; c++) run_case(c, codes, names);
    peer_skipjet_done();
    return 0;
}

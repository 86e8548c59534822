-- sj.optimize through the real `skipjet run`: result fields, the best
-- scenario re-flown, reproducibility across thread counts, constraints,
-- bounds, progress stopping a run, function objectives, bad options.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/../lua/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local sc = sj.preset("fig7")

-- a short run and its result
local r = sj.optimize(sc, { evals = 160, seed = 5, threads = 2 })
T.ok(r.evals == 160 and r.method == "adaptive" and r.seed == 5 and r.threads == 2 and r.stop == "evals",
  "result: evals, method, seed, threads, stop")
T.ok(r.param == "paper" and r.burns == 15 and r.dim == 29 and #r.x == 29 and r.x_names[29] == "T_k",
  "paper parameterisation, 15 burns, 29 parameters named")
T.ok(r.summary.range >= r.initial_range, ("starts from the preset's schedule: %.1f km >= %.1f km"):format(
  r.summary.range / 1e3, r.initial_range / 1e3))
T.ok(r.flight_ok and r.feasible and #r.constraints == 0, "the flight lands; no constraints")
T.ok(#r.history >= 1 and r.history[1].eval == 1 and r.history[#r.history].range == r.summary.range,
  "history of improvements ends at the result's range")
local sched = r.best_scenario.schedule
T.ok(#sched >= 1 and sched[1][1] == 0 and sched[1][2] > 0, "best_scenario has the schedule as {on, off} pairs")
local again = sj.simulate(r.best_scenario)
T.ok(again.summary.range == r.summary.range, "sj.simulate(best_scenario) flies the same range")
T.ok(r.trajectory:column("H") ~= nil and r.trajectory.summary.range == r.summary.range,
  "r.trajectory is a trajectory object")

-- same seed, 1 thread: the same result
local r1 = sj.optimize(sc, { evals = 160, seed = 5, threads = 1 })
local same = r1.value == r.value
for i = 1, #r.x do same = same and r1.x[i] == r.x[i] end
T.ok(same, "threads = 1 and 2 give identical x and value")

-- parameterisations and bounds
local d = sj.optimize(sc, { evals = 40, param = "direct", bounds = { dur = { 10, 120 } } })
T.ok(d.param == "direct" and d.dim == 30 and d.x_names[2] == "dur[1]", "direct: 30 parameters")
local okb = true
for i = 2, 30, 2 do okb = okb and d.x[i] >= 10 and d.x[i] <= 120 end
T.ok(okb, "bounds by group keep every dur[i] in [10, 120]")
-- a group's members are interleaved with the other group's (gap[1], dur[1],
-- gap[2], ...): bounds for one group leave the other's alone
local okg, g = pcall(sj.optimize, sc, { evals = 40, param = "direct", bounds = { gap = { 0, 900 } } })
local gap_in = okg
for i = 1, 30, 2 do gap_in = gap_in and g.x[i] >= 0 and g.x[i] <= 900 end
T.ok(gap_in, "bounds.gap alone: every gap in [0, 900], the durations keep their box (" .. tostring(okg and "" or g) .. ")")
local okd, dd = pcall(sj.optimize, sc, { evals = 40, param = "direct", bounds = { gap = { 0, 900 }, dur = { 1, 400 } } })
local dur_in = okd
for i = 2, 30, 2 do dur_in = dur_in and dd.x[i] >= 1 and dd.x[i] <= 400 end
for i = 1, 30, 2 do dur_in = dur_in and dd.x[i] <= 900 end
T.ok(dur_in, "bounds.gap and bounds.dur together, in any order (" .. tostring(okd and "" or dd) .. ")")
local u = sj.optimize(sc, { evals = 40, param = "duty", burns = 8 })
T.ok(u.burns == 8 and u.dim == 15 and u.summary.burns <= 8, "duty with 8 burns: 15 parameters")

-- constraints: named, with values of the final flight
local c = sj.optimize(sc, { evals = 120, constraints = { H_max = 60000, H_min = { min = 15000, eps = 50 },
  envelope = false, { fn = function(s) return s.theta_max_basic - 30 end, eps = 0.5 } } })
T.ok(#c.constraints == 3 and c.constraints[1].name == "H_max <= 60000" and c.constraints[2].name == "H_min >= 15000"
  and c.constraints[3].name == "constraints[1]", "constraints sorted by name, then functions")
local h = c.constraints[1]
T.ok(h.quantity == "H_max" and h.kind == "max" and h.actual == c.summary.H_max and h.value == h.actual - 60000
  and h.eps == 60 and h.holds == (h.value <= h.eps), "a constraint reports quantity, actual, value, eps, holds")
T.ok(c.constraints[2].eps == 50 and c.constraints[3].holds, "given eps kept; the function constraint holds")
local th = sj.optimize(sc, { evals = 40, constraints = { theta_max_basic = 30, theta_min_basic = -30 } })
T.ok(th.constraints[1].name == "theta_max_basic <= 30" and th.constraints[2].name == "theta_min_basic >= -30"
  and math.abs(th.constraints[1].actual - th.summary.theta_max_basic) < 1e-9, "theta bounds in degrees")

-- objectives
local f = sj.optimize(sc, { evals = 120, seed = 3, objective = "fuel", range = 5000e3 })
T.ok(f.constraints[1].quantity == "range" and f.constraints[1].holds and f.summary.fuel_used < 360,
  ("fuel objective: %.1f kg for %.0f km"):format(f.summary.fuel_used, f.summary.range / 1e3))
local g = sj.optimize(sc, { evals = 64, seed = 2, objective = function(s, schedule)
  assert(type(schedule) == "table" and #schedule >= 1)
  return 1e6 / s.range
end })
local g0 = sj.optimize(sc, { evals = 64, seed = 2 })
T.ok(g.value == g0.value and g.summary.range == g0.summary.range, "a function objective equal to the default gives the same run")

-- progress: called, can stop the run, keeps the best so far
local calls, last = 0, nil
local p = sj.optimize(sc, { evals = 100000, progress_every = 20, progress = function(q)
  calls = calls + 1
  last = q
  return q.evals < 60
end })
T.ok(p.stop == "progress" and last.evals == 60 and calls == 3 and p.evals < 70,
  "progress returning false at 60 evaluations stops the run")
T.ok(p.summary.range == last.range and type(last.x) == "table" and #last.x == 29, "the best so far is returned")
local flown = sj.simulate(sc:with { schedule = last.schedule })
T.ok(type(last.schedule) == "table" and #last.schedule == #p.best_scenario.schedule
  and flown.summary.range == last.range, "progress.schedule is the best point as on/off pairs: flown, it gives progress.range")

-- target
local t = sj.optimize(sc, { evals = 100000, target = 5800e3 })
T.ok(t.stop == "target" and t.summary.range >= 5800e3 and t.evals < 100000, "target range stops the run")

-- errors name the option and the value
T.raises(function() sj.optimize(sc, { burns = 0 }) end, "opts.burns: must be in 1..256 (got 0)", "0 burns")
T.raises(function() sj.optimize(sc, { method = "simplex" }) end, "unknown method 'simplex'", "unknown method")
T.raises(function() sj.optimize(sc, { evals = -5 }) end, "opts.evals: must be >= 1 (got -5)", "negative budget")
T.raises(function() sj.optimize(sc, { bounds = { T_k = { 5000, 1000 } } }) end, "lower 5000 > upper 1000",
  "bounds upside down")
T.raises(function() sj.optimize(sc, { evls = 10 }) end, "opts.evls: unknown option", "unknown option")
T.raises(function() sj.optimize(sc, { param = "spline" }) end, "unknown parameterisation 'spline'", "unknown param")
T.raises(function() sj.optimize(sc, { constraints = { H_mim = 1 } }) end, "opts.constraints.H_mim: unknown quantity",
  "unknown constraint quantity")
T.raises(function() sj.optimize(sc, { objective = "speed" }) end, "opts.objective", "unknown objective")
T.raises(function() sj.optimize(sc, { objective = "fuel" }) end, "opts.range", "fuel without a range")
T.raises(function() sj.optimize(sc:with { mode = "cruise" }) end, "scenario.mode", "cruise scenario")
T.raises(function() sj.optimize(sc, { evals = 30, objective = function() error("boom") end }) end, "boom",
  "an error in the objective is raised after the run")
T.raises(function() sj.optimize(sc, { evals = 30, objective = function() return "x" end }) end,
  "must return a number", "an objective must return a number")
T.raises(function() sj.optimize(sc, { evals = 100, progress_every = 10, progress = function() error("pboom") end }) end,
  "pboom", "an error in progress is raised")

-- pagmo methods behind the same options and result
local okp, perr = pcall(sj.optimize, sc, { method = "pagmo:cmaes", evals = 1 })
if not okp and tostring(perr):find("built without pagmo", 1, true) then
  T.ok(tostring(perr):find("-Dpagmo=enabled", 1, true), "without pagmo the error says how to build it")
else
  local a = sj.optimize(sc, { method = "pagmo:sade", islands = 2, evals = 300, seed = 4, threads = 2 })
  local b = sj.optimize(sc, { method = "pagmo:sade", islands = 2, evals = 300, seed = 4, threads = 1 })
  T.ok(a.method == "pagmo:sade" and a.evals == 300 and a.stop == "evals" and a.summary.range >= a.initial_range,
    ("pagmo:sade, 2 islands: 300 evaluations, %.1f km from %.1f km"):format(a.summary.range / 1e3,
      a.initial_range / 1e3))
  T.ok(a.value == b.value and a.summary.range == b.summary.range, "pagmo:sade: threads 1 and 2 give the same run")
  -- a multi-objective run's progress carries its front so far (schedules);
  -- the run is the same with and without the callback
  local fronts, single = {}, 0
  local mo = { method = "pagmo:nsga2", objectives = { "range", "Q" }, burns = 3, evals = 960, seed = 3 }
  local mp = {}
  for k, v in pairs(mo) do mp[k] = v end
  mp.progress = function(p) if p.front then fronts[#fronts + 1] = p.front end end
  local rm, rq = sj.optimize(sc, mp), sj.optimize(sc, mo)
  sj.optimize(sc, { method = "pagmo:sade", evals = 300, seed = 4,
    progress = function(p) if p.front then single = single + 1 end end })
  local lastf = fronts[#fronts]
  local burns_ok = lastf and #lastf >= 1
  for _, s in ipairs(lastf or {}) do burns_ok = burns_ok and #s == 3 and s[1][2] > s[1][1] end
  T.ok(#fronts >= 5 and burns_ok and single == 0,
    ("progress p.front: %d calls, the last with %d schedules of 3 burns; none for one objective"):format(#fronts,
      lastf and #lastf or 0))
  local samef = #rm.front.points == #rq.front.points
  for i = 1, samef and #rm.front.points or 0 do
    samef = samef and rm.front.points[i].values.range == rq.front.points[i].values.range
  end
  T.ok(samef, "the front is the same with the progress callback as without")
  local flownp = sj.simulate(a.best_scenario)
  T.ok(flownp.summary.range == a.summary.range, "pagmo: best_scenario flies the result's range")
  local cp = sj.optimize(sc, { method = "pagmo:pso_gen", evals = 400, seed = 2,
    constraints = { theta_max_basic = 10, theta_min_basic = -10 } })
  T.ok(#cp.constraints == 2 and cp.constraints[1].k ~= nil, "pagmo:pso_gen with constraints reports them")
  local pol = sj.optimize(sc, { method = "pagmo:cmaes", polish = "nlopt:LN_BOBYQA", evals = 400, seed = 1 })
  T.ok(pol.method == "pagmo:cmaes+nlopt:LN_BOBYQA" and pol.polish_at == 320 and pol.evals <= 400,
    ("polish: %s from evaluation %d, %d in all"):format(pol.method, pol.polish_at or -1, pol.evals))
  T.raises(function() sj.optimize(sc, { method = "pagmo:cmaes", polish = "nlopt:GN_ESCH" }) end,
    "opts.polish: a local NLopt method", "a global polish")
  T.raises(function() sj.optimize(sc, { method = "pagmo:simplex" }) end, "known: cmaes, xnes, sade",
    "unknown pagmo algorithm lists the known ones")
  T.raises(function() sj.optimize(sc, { method = "pagmo:cmaes", islands = 0 }) end,
    "opts.islands: must be in 1..256 (got 0)", "islands < 1")
  T.raises(function() sj.optimize(sc, { islands = 2 }) end, "opts.islands: only for the pagmo", "islands with adaptive")

  -- multi-objective: a Pareto front of range against heat load
  local mo = sj.optimize(sc, { method = "pagmo:nsga2", objectives = { "range", { "Q", "min" } }, evals = 480,
    seed = 1, threads = 2 })
  local fr = mo.front
  T.ok(fr and #fr.points >= 2 and fr.objectives[1].name == "range" and fr.objectives[1].sense == "max"
    and fr.objectives[2].name == "Q" and fr.objectives[2].sense == "min",
    ("nsga2 on {range, Q}: a front of %d points"):format(fr and #fr.points or 0))
  local nd = true
  for i, p in ipairs(fr.points) do
    for j, q in ipairs(fr.points) do
      if i ~= j and q.values.range >= p.values.range and q.values.Q <= p.values.Q
        and (q.values.range > p.values.range or q.values.Q < p.values.Q) then nd = false end
    end
    nd = nd and p.values.range == p.summary.range and p.values.Q == p.summary.Q
  end
  T.ok(nd, "no point of the front dominates another; values are the points' summaries")
  local sweep, best_q = 0, fr.ref.Q
  for i = #fr.points, 1, -1 do -- by range, longest first: Q falls along the front
    local p = fr.points[i]
    if p.values.Q < best_q then
      sweep = sweep + (p.values.range - fr.ref.range) * (best_q - p.values.Q)
      best_q = p.values.Q
    end
  end
  T.ok(math.abs(fr.hypervolume - sweep) <= 1e-12 * sweep and not fr.ref_given,
    ("hypervolume %.6g against the default reference point matches a sweep line"):format(fr.hypervolume))
  local kp = fr.points[fr.knee]
  local flownk = sj.simulate(kp.scenario)
  T.ok(flownk.summary.range == kp.values.range and flownk.summary.Q == kp.values.Q,
    "the knee's scenario flies its values")
  local okplot, pres = pcall(sj.plot, fr, { text = { w = 64, h = 18 } })
  local ptext = okplot and table.concat(pres, "\n") or tostring(pres)
  T.ok(okplot and ptext:find("knee", 1, true) and ptext:find("range [km]", 1, true) and ptext:find("Q [", 1, true),
    "sj.plot(r.front) draws Q against range with the knee marked")
  T.raises(function() sj.optimize(sc, { method = "pagmo:nsga2", objectives = { "range", "Q" }, evals = 48,
    ref = { range = 1e9, Q = 0 } }) end, "opts.ref: no point of the front dominates", "a reference point nothing dominates")
  T.raises(function() sj.optimize(sc, { method = "pagmo:nsga2", objectives = { "range", "heat" } }) end,
    "opts.objectives[2]: 'heat' is not a summary quantity", "an objective that is not a summary quantity")
  T.raises(function() sj.optimize(sc, { method = "pagmo:cmaes", objectives = { "range", "Q" } }) end,
    "pagmo:cmaes is single-objective", "objectives with a single-objective method")
  T.raises(function() sj.optimize(sc, { objectives = { "range", "Q" } }) end,
    "need a multi-objective method", "objectives with the adaptive method")
  T.raises(function() sj.optimize(sc, { method = "pagmo:nsga2", objectives = { "range" } }) end,
    "give 2 or 3 quantities", "one objective")
  T.raises(function() sj.optimize(sc, { method = "pagmo:nsga2", objectives = { { "Q", "least" }, "range" } }) end,
    "sense \"max\" or \"min\"", "a bad sense")
end

-- from_scenario with a start schedule outside the bounds box: the search
-- starts from it clamped, and the result says so (before, silently)
local wide = sc:with { schedule = { { 0, 85 }, { 280, 600 }, { 700, 785 } } }
local rw = sj.optimize(wide, { burns = 3, evals = 20, seed = 1, burn_max = 100 })
T.ok(#rw.warnings == 1 and rw.warnings[1]:find("from_scenario: the scenario's schedule is outside the bounds box", 1, true)
  and rw.warnings[1]:find("320 -> 100", 1, true), "a start schedule outside the box: a warning naming it: " .. tostring(rw.warnings[1]))
local late = sc:with { schedule = { { 10, 85 }, { 280, 365 }, { 700, 785 } } }
local rl = sj.optimize(late, { burns = 3, evals = 20, seed = 1 })
T.ok(#rl.warnings == 1 and rl.warnings[1]:find("first burn starts at 10 s, the parameterisation's at T_0 = 0 s", 1, true),
  "a first burn off T_0: a warning naming both")
T.ok(#r.warnings == 0 and #sj.optimize(wide, { burns = 3, evals = 20, seed = 1, from_scenario = false }).warnings == 0,
  "no warning when the start is in the box, or not the scenario's")
T.done()

-- The models beyond the paper's through the Lua API: their fields refused
-- with a message naming them, their columns and summary quantities only
-- with the model, optimiser constraints on them.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local base = sj.preset("fig7")

-- {==== nose heating ====}

local bad = {
  { { vehicle = { nose_radius = -0.1 } }, "vehicle.nose_radius: must be >= 0 (0: no nose-heating model) (got -0.1)" },
  { { vehicle = { nose_radius = 0 / 0 } }, "vehicle.nose_radius: must be a finite number" },
  { { vehicle = { nose_radius = math.huge } }, "vehicle.nose_radius: must be a finite number" },
  { { vehicle = { nose_radius = "0.1" } }, 'vehicle.nose_radius: expected a number (got string "0.1")' },
  { { vehicle = { nose_radius = true } }, "vehicle.nose_radius: expected a number (got true)" },
  { { vehicle = { emissivity = 0 } }, "vehicle.emissivity: must be in (0, 1] (got 0)" },
  { { vehicle = { emissivity = 1.5 } }, "vehicle.emissivity: must be in (0, 1] (got 1.5)" },
  { { vehicle = { emissivity = -1 } }, "vehicle.emissivity: must be in (0, 1] (got -1)" },
  { { vehicle = { emissivity = {} } }, "vehicle.emissivity: expected a number (got table" },
  { { vehicle = { nose_raduis = 0.1 } }, "vehicle.nose_raduis" },
}
for _, c in ipairs(bad) do T.raises(function() sj.scenario(c[1]) end, c[2]) end

local plain = sj.simulate(base)
local nose = sj.simulate(base:with { vehicle = { nose_radius = 0.1, emissivity = 0.9 } })
local s = nose.summary
T.ok(plain.summary.q_nose_max == nil and plain.summary.Q_nose == nil and plain.summary.T_wall_max == nil,
  "no nose quantities in the summary without a nose radius")
T.ok(s.q_nose_max > 0 and s.Q_nose > 0 and s.T_wall_max > 1000 and s.T_wall_max < 3000,
  ("nose quantities with one: q %.4g W/m^2, Q %.4g J/m^2, T %.1f K"):format(s.q_nose_max, s.Q_nose, s.T_wall_max))
T.ok(s.range == plain.summary.range and s.Q == plain.summary.Q and s.heat_rate_max == plain.summary.heat_rate_max,
  "the paper's range and its rho V^3/2 quantities are unchanged beside them")
T.close(s.T_wall_max, (s.q_nose_max / (0.9 * 5.670374419e-8)) ^ 0.25, 1e-12, "T_wall_max = (q_nose_max / eps sigma)^1/4")
T.raises(function() plain:column("T_wall") end, 'column: this trajectory has no column "T_wall" (it needs vehicle.nose_radius > 0)')
T.ok(nose:column("T_wall"):max() > 1000 and #nose:column("q_nose") == #nose, "nose columns with the model")
local row1 = nil
for r in nose:rows() do row1 = r break end
local prow = nil
for r in plain:rows() do prow = r break end
T.ok(row1.q_nose ~= nil and row1.Q_nose == 0 and prow.q_nose == nil and prow.heat_rate ~= nil,
  "rows carry the columns the trajectory holds")
local needs = {}
for _, c in ipairs(sj.columns()) do needs[c.name] = c.needs end
T.ok(needs.T_wall == "vehicle.nose_radius > 0" and needs.H == nil, "sj.columns() says what a column needs")
local qf = {}
for _, q in ipairs(sj.summary_fields()) do qf[q.name] = q end
T.ok(qf.q_nose_max.needs == "vehicle.nose_radius > 0" and qf.q_nose_max.quantity and qf.T_wall_max.unit == "K"
  and qf.range.needs == nil, "sj.summary_fields() says what a quantity needs")

local dir = os.tmpname()
os.remove(dir)
assert(os.execute("mkdir -p '" .. dir .. "'"))
nose:csv(dir .. "/nose.csv")
plain:csv(dir .. "/plain.csv")
local function header(path)
  local f = assert(io.open(path))
  local h = f:read("l")
  f:close()
  return h
end
local nh = header(dir .. "/nose.csv")
T.ok(nh:sub(-#",q_nose [W/m^2],Q_nose [J/m^2],T_wall [K]") == ",q_nose [W/m^2],Q_nose [J/m^2],T_wall [K]"
  and not header(dir .. "/plain.csv"):find("nose"), "CSV: the nose columns only with the model")
os.execute("rm -rf '" .. dir .. "'")

T.raises(function() sj.optimize(base, { constraints = { q_nose_max = 5e5 }, evals = 10 }) end,
  "opts.constraints[1]: q_nose_max needs vehicle.nose_radius > 0 in the scenario")
T.raises(function() sj.optimize(base, { objectives = { "range", "T_wall_max" }, method = "nlopt:GN_DIRECT", evals = 10 }) end,
  "T_wall_max needs vehicle.nose_radius > 0")
local cap = s.T_wall_max - 150
local r = sj.optimize(base:with { vehicle = { nose_radius = 0.1, emissivity = 0.9 } },
  { constraints = { T_wall_max = cap }, evals = 300, threads = 1 })
T.ok(r.summary.T_wall_max <= cap + 1, ("a T_wall_max constraint holds: %.1f K <= %.1f K"):format(r.summary.T_wall_max, cap))

-- {==== throttle per burn ====}

local thr_bad = {
  { { schedule = { { 0, 10, throttle = 0 } } }, "schedule[1].throttle: must be in (0, 1] (got 0)" },
  { { schedule = { { 0, 10, throttle = 1.5 } } }, "schedule[1].throttle: must be in (0, 1] (got 1.5)" },
  { { schedule = { { 0, 10 }, { 20, 30, throttle = -1 } } }, "schedule[2].throttle: must be in (0, 1] (got -1)" },
  { { schedule = { { 0, 10, throttle = 0 / 0 } } }, "schedule[1].throttle: must be in (0, 1] (got nan)" },
  { { schedule = { { 0, 10, throttle = "0.5" } } }, 'schedule[1].throttle: expected a number in (0, 1] (got string "0.5")' },
  { { schedule = { { 0, 10, thrust = 1 } } }, 'schedule[1]: unexpected key string "thrust" (expected {on, off} or {on, off, throttle = x})' },
  { { schedule = { { 0, 10, 0.5 } } }, "schedule[1]: expected {on, off}" },
}
for _, c in ipairs(thr_bad) do T.raises(function() sj.scenario(c[1]) end, c[2]) end

local full, half = {}, {}
for i, b in ipairs(base.schedule) do
  full[i] = { b[1], b[2], throttle = 1 }
  half[i] = { b[1], b[2], throttle = 0.5 }
end
T.ok(sj.simulate(base:with { schedule = full }).summary.range == plain.summary.range,
  "throttle = 1 on every burn is the paper's flight")
local hs = base:with { schedule = half }
local h = sj.simulate(hs).summary
T.ok(h.range < plain.summary.range and h.burns == 15, ("half throttle flies %.0f km (full: %.0f km)"):format(
  h.range / 1e3, plain.summary.range / 1e3))
local back = sj.load and load(tostring(hs))()
T.ok(back.schedule[3].throttle == 0.5 and sj.scenario(back).schedule[3].throttle == 0.5,
  "tostring(sc) keeps each burn's throttle")
T.ok(sj.scenario { schedule = { { 0, 10 } } }.schedule[1].throttle == nil, "a burn without a throttle stays {on, off}")

T.raises(function() sj.optimize(base, { param = "direct_throttle", throttle_min = 0, evals = 10 }) end,
  "opts.throttle_min: must be in (0, 1] (got 0")
T.raises(function() sj.optimize(base, { param = "direct_throttle", throttle_min = 2, evals = 10 }) end,
  "opts.throttle_min: must be in (0, 1]")
T.raises(function() sj.optimize(base, { param = "throttle", evals = 10 }) end, "direct_throttle")
local ro = sj.optimize(base, { param = "direct_throttle", burns = 4, throttle_min = 0.3, evals = 60, threads = 1 })
local rs = ro.best_scenario.schedule
local ok = #rs == 4
for _, b in ipairs(rs) do ok = ok and (b.throttle == nil or (b.throttle >= 0.3 and b.throttle <= 1)) end
T.ok(ok and ro.param == "direct_throttle", "direct_throttle optimises each burn's throttle within [throttle_min, 1]")

T.done()

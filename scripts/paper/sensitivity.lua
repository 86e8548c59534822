-- How the results move with the model choices a reader will ask about:
-- the envelope policy outside the Isp table (extrapolate, clamp, cutoff),
-- the Isp interpolation (cubic, linear, fit) and the integrator (the paper's
-- RK2 at dt = 0.1 s against adaptive Dormand-Prince), for the Fig. 7 flight
-- with its fixed schedule, a schedule optimised once (with the defaults),
-- and the best Fig. 6b cruise (K = 3.5, 480 kg of fuel).
local P = require "paper"
local sj = P.sj
local report = require "skipjet.report"
local out, quick = P.args(...)

local fixed = sj.preset("fig7"):with { output = { dt = 0 } }
local opt = sj.optimize(fixed, { burns = 15, seed = 1, evals = quick and 200 or 6000 })
local optimised = opt.best_scenario:with { output = { dt = 0 } }
local cruise = sj.preset("fig6"):with { vehicle = { fuel = 480 }, output = { dt = 0 } }

local function cruise_best(patch)
  local best, bestV = 0, 0
  for V = 1000, 2500, quick and 500 or 100 do
    local s = sj.simulate(cruise:with(patch):with { start = { V = V } }).summary
    if s.range > best then best, bestV = s.range, V end
  end
  return best, bestV
end

local variants = {
  { "extrapolate, cubic, dopri5 (defaults)", {} },
  { "envelope clamp", { engine = { envelope = "clamp" } } },
  { "envelope cutoff", { engine = { envelope = "cutoff" } } },
  { "interp linear", { engine = { interp = "linear" } } },
  { "isp fit", { engine = { isp = "fit" } } },
  { "rk2, dt = 0.1 s (the paper's)", { integrator = { method = "rk2", dt = 0.1 } } },
  { "dopri5 rtol 1e-6", { integrator = { rtol = 1e-6, atol = 1e-6 } } },
  { "dopri5 rtol 1e-10", { integrator = { rtol = 1e-10, atol = 1e-10 } } },
}
local rows, key = {}, {}
local data = { variant = {}, fixed = {}, optimised = {}, cruise = {}, cruise_V = {} }
for _, v in ipairs(variants) do
  local f = sj.simulate(fixed:with(v[2])).summary.range
  local o = sj.simulate(optimised:with(v[2])).summary.range
  local c, cV = cruise_best(v[2])
  rows[#rows + 1] = { variant = v[1], fixed = f, optimised = o, cruise = c, cruise_V = cV }
  data.variant[#data.variant + 1] = '"' .. v[1] .. '"'
  data.fixed[#data.fixed + 1] = f
  data.optimised[#data.optimised + 1] = o
  data.cruise[#data.cruise + 1] = c
  data.cruise_V[#data.cruise_V + 1] = cV
  key[#key + 1] = { what = "Fig. 7 schedule optimised once: " .. v[1], skipjet = o / 1e3, unit = "km" }
end
report.table(rows, { "variant", { "fixed", "Fig. 7 fixed [km]", 1e-3, "%.1f" },
                     { "optimised", "Fig. 7 optimised [km]", 1e-3, "%.1f" },
                     { "cruise", "Fig. 6b best cruise [km]", 1e-3, "%.0f" }, { "cruise_V", "at V [m/s]" } })
P.csv(out .. "/sensitivity.csv", { "variant", "fixed", "optimised", "cruise", "cruise_V" }, data)

-- (theta held within the paper's +-10 deg by constraints: fig7.lua, run 7b)
-- the first burn alone: theta reached in the first skip with the engine on from t = 0
local first = sj.simulate(fixed:with { schedule = { { 0, 30 } }, stop = { t_max = 400 } }).summary
key[#key + 1] = { what = "one 30 s burn from t = 0: theta max in the first skip", skipjet = first.theta_max_basic, unit = "deg" }
return P.key("Sensitivity", key)

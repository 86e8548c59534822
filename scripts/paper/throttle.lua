-- Does a throttled schedule beat bang-bang on Fig. 7? From the best-known
-- 15-burn schedule of the benchmark set (tests/optim/best_known.lua,
-- fig7-paper-15), the same local search with the same budget twice:
-- param = "direct" (on/off times, full throttle: bang-bang) and
-- param = "direct_throttle" (on/off times and each burn's throttle in
-- [throttle_min, 1]). Both start at the same point (throttle 1 everywhere),
-- so the throttled search can only do better if throttling pays. The box
-- holds the start (gaps in [0, 400] s, burns in [1, 300] s); the throttled
-- optimum is also flown again at full throttle, which tells a gain of the
-- throttles from a gain of the search's different path.
local P = require "paper"
local sj = P.sj
local report = require "skipjet.report"
local out, quick = P.args(...)

local here = arg and arg[0] and arg[0]:match("^(.*)/") or "scripts/paper"
local best = dofile(here .. "/../../tests/optim/best_known.lua")["fig7-paper-15"]
local base = sj.preset("fig7"):with { schedule = best.schedule, output = { dt = 0 } }
local start = sj.simulate(base).summary.range
local evals = quick and 300 or 6000
local rows, key = {}, {}
local data = { search = {}, method = {}, range = {}, gain = {}, evals = {}, throttle_min_used = {} }
for _, method in ipairs { "nlopt:LN_SBPLX", "nlopt:LN_BOBYQA" } do
  for _, param in ipairs { "direct", "direct_throttle" } do
    local r = sj.optimize(base, { burns = #best.schedule, param = param, method = method, evals = evals,
                                  seed = 1, from_scenario = true,
                                  bounds = { gap = { 0, 400 }, dur = { 1, 300 } } })
    local tmin, full = 1, {}
    for i, b in ipairs(r.best_scenario.schedule) do
      tmin = math.min(tmin, b.throttle or 1)
      full[i] = { b[1], b[2] }
    end
    local at_full = sj.simulate(r.best_scenario:with { schedule = full }).summary.range
    rows[#rows + 1] = { search = param, method = method, range = r.summary.range,
                        gain = r.summary.range - start, evals = r.evals, tmin = tmin,
                        at_full = at_full, first = r.history[1].range }
    local d = data
    d.search[#d.search + 1], d.method[#d.method + 1] = '"' .. param .. '"', '"' .. method .. '"'
    d.range[#d.range + 1], d.gain[#d.gain + 1] = r.summary.range, r.summary.range - start
    d.evals[#d.evals + 1], d.throttle_min_used[#d.throttle_min_used + 1] = r.evals, tmin
  end
end
print(("start: the best-known bang-bang schedule, %.3f km"):format(start / 1e3))
report.table(rows, { "search", "method", { "range", "range [km]", 1e-3, "%.3f" },
                     { "gain", "gain over the start [km]", 1e-3, "%.3f" }, "evals",
                     { "tmin", "lowest throttle", 1, "%.3f" },
                     { "at_full", "the same at throttle 1 [km]", 1e-3, "%.3f" },
                     { "first", "first evaluation [km]", 1e-3, "%.3f" } })
P.csv(out .. "/throttle.csv", { "search", "method", "range", "gain", "evals", "throttle_min_used" }, data)
for _, row in ipairs(rows) do
  key[#key + 1] = { what = ("Fig. 7, 15 burns, %s from the best known (%s)"):format(row.search, row.method),
                    skipjet = row.range / 1e3, unit = "km" }
end
return P.key("Throttle", key)

-- The stored best-known optima (tests/optim/best_known.lua) flown again:
-- each stored schedule flies the stored range (to 1e-9: the flight is
-- deterministic; a change of the physics shows here and means the
-- best-knowns need to be established again), the flight lands, and the
-- case's constraints hold. Every stored name must be a case of the set;
-- cases with no feasible result yet are listed.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. (arg[0]:match("^(.*)/") or ".") ..
  "/../lua/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"
local cases = require "cases"
local known = require "best_known"

local names = {}
for _, case in ipairs(cases.list(sj)) do names[case.name] = true end
local stray = {}
for name in pairs(known) do if not names[name] then stray[#stray + 1] = name end end
T.ok(#stray == 0, "every stored best-known belongs to a case of the set " .. table.concat(stray, ", "))

for _, case in ipairs(cases.list(sj)) do
  local e = known[case.name]
  if not e then
    print(("# %s: no feasible result stored yet"):format(case.name))
  else
    local tr = sj.simulate(case.scenario:with { schedule = e.schedule })
    local s = tr.summary
    local holds = s.end_reason == "ground"
    local con = case.opts.constraints or {}
    if con.theta_max_basic then holds = holds and s.theta_max_basic <= con.theta_max_basic + 0.1 end
    if con.theta_min_basic then holds = holds and s.theta_min_basic >= con.theta_min_basic - 0.1 end
    T.ok(math.abs(s.range / 1e3 - e.range_km) <= 1e-9 * e.range_km and holds and #e.schedule <= case.opts.burns,
      ("%s: %.3f km stored, %.3f km flown (%s, %d evaluations), constraints hold"):format(case.name,
        e.range_km, s.range / 1e3, e.method, e.evals))
  end
end
T.done()

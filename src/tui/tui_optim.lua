-- The TUI's background optimisation: runs sj.optimize on the scenario
-- given as Lua source, in a Lua state of its own on the optimiser's thread
-- (embedded in the program at build time; testable in a stock lua5.4 with
-- skipjet.so). Arguments: the scenario's source, the options typed at the
-- prompt ("key=value ..."), the progress function and a `prepare(sc, o)`
-- hook called with the scenario and the options before the run.
-- Returns the best scenario, its range (m) and the number of evaluations.
local src, opts, progress, prepare = ...
local sj = require "skipjet"

local sc = sj.scenario(assert(load(src, "=scenario", "t", {}))())
local o = { progress = progress }
for k, v in opts:gmatch("([%w_]+)%s*=%s*([^%s]+)") do
  o[k] = tonumber(v) or (v == "true" and true) or (v ~= "false" and v) or false
end
if prepare then prepare(sc, o) end
local r = sj.optimize(sc, o)
local best = r.best_scenario or r.scenario
local range = r.trajectory and r.trajectory.summary and r.trajectory.summary.range
return best, range, r.evals

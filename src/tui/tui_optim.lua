-- The TUI's background optimisation: runs sj.optimize on the scenario
-- given as Lua source, in a Lua state of its own on the optimiser's thread
-- (embedded in the program at build time; testable in a stock lua5.4 with
-- skipjet.so). Arguments: the scenario's source, the options typed at the
-- prompt (the inside of a table constructor), the parser of those options
-- (tui_options.lua), and show(p, best): called with each progress table p
-- of sj.optimize, and with the scenario of a new best point (its schedule
-- is p.schedule) when there is one; it returns false to stop.
-- Returns the best scenario, its range (m) and the number of evaluations.
local src, text, options, show = ...
local sj = require "skipjet"

local sc = sj.scenario(assert(load(src, "=scenario", "t", {}))())
local o = options(text)
-- the objective is minimised: a smaller one is a new best to show
local shown = math.huge
function o.progress(p)
  local best
  if p.schedule and p.objective and p.objective < shown then
    local ok, s = pcall(sc.with, sc, { schedule = p.schedule })
    if ok then best, shown = s, p.objective end
  end
  return show(p, best)
end
local ok, r = pcall(sj.optimize, sc, o)
if not ok then error((tostring(r):gsub("^tui_optim%.lua:%d+: ", "")), 0) end
local best = r.best_scenario or r.scenario
local range = r.trajectory and r.trajectory.summary and r.trajectory.summary.range
return best, range, r.evals

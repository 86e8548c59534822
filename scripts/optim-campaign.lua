-- The optimiser benchmark campaign (share/doc/optimisers.md): every method
-- on every case of tests/optim/cases.lua at the given budgets and seeds.
--
--   skipjet run scripts/optim-campaign.lua OUT [small|full] [case-pattern] [method-pattern]
--
-- Resumable: one line per run is appended to OUT/runs.tsv as soon as the
-- run ends (whole lines, flushed), and runs already there are skipped, so
-- a stopped campaign goes on where it was. Columns: case, method, budget,
-- seed, best_km (the range of the best feasible result, "nan" when the run
-- found none), evals, wall_s, trace (the best feasible range so far every
-- 100 evaluations, as "evals:km" pairs where it improved).
--   small  3000 evaluations, seeds 1-2 (minutes per method; for checking)
--   full   3000, 20000 and 100000 evaluations, seeds 1-5
-- Run it with nice -n 19 on a shared machine; it uses one thread per run
-- (results do not depend on the thread count).
package.path = (arg and arg[0] and arg[0]:match("^(.*)/") or "scripts") .. "/../tests/optim/?.lua;" .. package.path
local sj = require "skipjet"
local cases = require "cases"

local out, scale, case_pat, method_pat = ...
assert(out, "usage: skipjet run scripts/optim-campaign.lua OUT [small|full] [case-pattern] [method-pattern]")
scale = scale or "small"
local budgets = scale == "full" and { 3000, 20000, 100000 } or { 3000 }
local seeds = scale == "full" and 5 or 2

-- name -> options of sj.optimize
local methods = {
  { "adaptive", {} },
  { "nlopt:LN_SBPLX", {} },
  { "nlopt:LN_BOBYQA", {} },
  { "nlopt:GN_CRS2_LM", {} },
  { "nlopt:GN_ESCH", {} },
  { "pagmo:cmaes", {} },
  { "pagmo:xnes", {} },
  { "pagmo:sade", {} },
  { "pagmo:de1220", {} },
  { "pagmo:pso_gen", {} },
  { "pagmo:gaco", {} },
  { "pagmo:sade/islands4", { method = "pagmo:sade", islands = 4 } },
  { "pagmo:cmaes/islands4", { method = "pagmo:cmaes", islands = 4 } },
}

os.execute(("mkdir -p '%s'"):format(out:gsub("'", "'\\''")))
local path = out .. "/runs.tsv"
local done = {}
do
  local f = io.open(path, "r")
  if f then
    for line in f:lines() do
      local c, m, b, s = line:match("^([^\t]+)\t([^\t]+)\t(%d+)\t(%d+)\t")
      if c then done[c .. "|" .. m .. "|" .. b .. "|" .. s] = true end
    end
    f:close()
  else
    f = assert(io.open(path, "w"))
    f:write("case\tmethod\tbudget\tseed\tbest_km\tevals\twall_s\ttrace\n")
    f:close()
  end
end

local function run(case, name, mopts, budget, seed)
  local trace, last = {}, -math.huge
  local o = cases.options(case, mopts)
  o.method = o.method or name
  o.evals, o.seed, o.threads, o.progress_every = budget, seed, 1, 100
  o.progress = function(p)
    if p.feasible and p.range and p.range > last then
      last = p.range
      trace[#trace + 1] = ("%d:%.3f"):format(p.evals, p.range / 1e3)
    end
  end
  local r = sj.optimize(case.scenario, o)
  local best = (r.feasible and r.flight_ok) and r.summary.range / 1e3 or 0 / 0
  return ("%s\t%s\t%d\t%d\t%.3f\t%d\t%.2f\t%s\n"):format(case.name, name, budget, seed, best, r.evals,
    r.wall_s, table.concat(trace, ","))
end

local todo, made = 0, 0
for _, case in ipairs(cases.list(sj)) do
  if not case_pat or case.name:find(case_pat) then
    for _, m in ipairs(methods) do
      if not method_pat or m[1]:find(method_pat, 1, true) then
        for _, budget in ipairs(budgets) do
          for seed = 1, seeds do
            local key = case.name .. "|" .. m[1] .. "|" .. budget .. "|" .. seed
            if not done[key] then
              todo = todo + 1
              local line = run(case, m[1], m[2], budget, seed)
              local f = assert(io.open(path, "a"))
              f:write(line)
              f:close()
              made = made + 1
              io.write(line)
              io.flush()
            end
          end
        end
      end
    end
  end
end
print(("campaign: %d runs made, results in %s"):format(made, path))

-- Establishes best-known optima of the benchmark set (tests/optim/cases.lua)
-- by long runs, and stores each with its schedule in
-- tests/optim/best_known.lua (replayed by tests/optim/test_best_known.lua).
--
--   skipjet run scripts/optim-best-known.lua EVALS [case-pattern] [method ...]
--
-- For every case: each method (default: pagmo:cmaes with 4 islands,
-- pagmo:sade with 4 islands, adaptive, nlopt:LN_SBPLX), seeds 1 and 2,
-- EVALS evaluations, each polished with nlopt:LN_BOBYQA (a fifth of the
-- budget); the best feasible result replaces the stored one when it flies
-- further. The file is rewritten whole after every case that improved (a
-- temporary file renamed over it), so a stopped run keeps what it found.
-- Run with nice -n 19 on a shared machine.
--
--   skipjet run scripts/optim-best-known.lua refly
--
-- After a change of the numerics that is the point: flies each stored
-- schedule again and stores the range it flies now (the schedules stay;
-- a case whose flight no longer lands is an error, nothing is written).
local here = arg and arg[0] and arg[0]:match("^(.*)/") or "scripts"
package.path = here .. "/../tests/optim/?.lua;" .. package.path
local sj = require "skipjet"
local cases = require "cases"

local args = { ... }
local refly = args[1] == "refly"
local evals = refly and 0 or tonumber(args[1]) or
  error("usage: skipjet run scripts/optim-best-known.lua EVALS [case-pattern] [method ...] | refly")
local pat = args[2]
local methods = {}
for i = 3, #args do methods[#methods + 1] = { name = args[i], opts = { method = args[i] } } end
if #methods == 0 then
  methods = {
    { name = "pagmo:cmaes/islands4", opts = { method = "pagmo:cmaes", islands = 4 } },
    { name = "pagmo:sade/islands4", opts = { method = "pagmo:sade", islands = 4 } },
    { name = "adaptive", opts = { method = "adaptive" } },
    { name = "nlopt:LN_SBPLX", opts = { method = "nlopt:LN_SBPLX" } },
  }
end

local path = here .. "/../tests/optim/best_known.lua"
local ok, known = pcall(dofile, path)
known = ok and known or {}

local function write()
  local names = {}
  for k in pairs(known) do names[#names + 1] = k end
  table.sort(names)
  local lines = { "-- Best-known optima of the optimiser benchmark set (tests/optim/cases.lua),",
    "-- from scripts/optim-best-known.lua: the range in km of the best feasible",
    "-- schedule found, how, and the schedule as {on, off} pairs in s.",
    "-- tests/optim/test_best_known.lua flies each again. Do not edit by hand.", "return {" }
  for _, n in ipairs(names) do
    local e = known[n]
    local sch = {}
    for _, b in ipairs(e.schedule) do sch[#sch + 1] = ("{%.17g, %.17g}"):format(b[1], b[2]) end
    lines[#lines + 1] = ("  [%q] = { range_km = %.6f, method = %q, evals = %d, seed = %d,"):format(n, e.range_km,
      e.method, e.evals, e.seed)
    lines[#lines + 1] = ("    schedule = { %s } },"):format(table.concat(sch, ", "))
  end
  lines[#lines + 1] = "}"
  local tmp = path .. ".tmp"
  local f = assert(io.open(tmp, "w"))
  f:write(table.concat(lines, "\n"), "\n")
  assert(f:close())
  assert(os.rename(tmp, path))
end

if refly then
  for _, case in ipairs(cases.list(sj)) do
    local e = known[case.name]
    if e then
      local s = sj.simulate(case.scenario:with { schedule = e.schedule }).summary
      if s.end_reason ~= "ground" then error(case.name .. ": the stored schedule no longer lands (" .. s.end_reason .. ")") end
      print(("%s: %.6f km stored, %.6f km flown now"):format(case.name, e.range_km, s.range / 1e3))
      e.range_km = s.range / 1e3
    end
  end
  write()
  return
end

for _, case in ipairs(cases.list(sj)) do
  if not pat or case.name:find(pat) then
    local improved = false
    for _, m in ipairs(methods) do
      for seed = 1, 2 do
        local o = cases.options(case, m.opts)
        o.evals, o.seed, o.polish = evals, seed, "nlopt:LN_BOBYQA"
        local r = sj.optimize(case.scenario, o)
        local km = r.summary.range / 1e3
        print(("%s %s seed %d: %.3f km%s"):format(case.name, m.name, seed, km,
          (r.feasible and r.flight_ok) and "" or " (infeasible)"))
        io.flush()
        local e = known[case.name]
        if r.feasible and r.flight_ok and (not e or km > e.range_km) then
          known[case.name] = { range_km = km, method = r.method .. (m.opts.islands and ("/islands" .. m.opts.islands) or ""),
            evals = r.evals, seed = seed, schedule = r.best_scenario.schedule }
          improved = true
        end
      end
    end
    if improved then write() end
  end
end

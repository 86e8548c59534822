-- The TUI's background optimisation: runs sj.optimize on the scenario
-- given as Lua source, in a Lua state of its own on the optimiser's thread
-- (embedded in the program at build time; testable in a stock lua5.4 with
-- skipjet.so). Arguments: the scenario's source, the options typed at the
-- prompt (the inside of a table constructor), the parser of those options
-- (tui_options.lua), and show(p, best, front): called with each progress
-- table p of sj.optimize, with the scenario of a new best point (its
-- schedule is p.schedule) when there is one, and for a multi-objective run
-- with its front so far; it returns false to stop.
-- Returns the best scenario, its range (m), the number of evaluations and,
-- for a multi-objective run, the result's front.
-- A front is {names = {..}, maximise = {..}, final = bool, {v = {..},
-- schedule = {..}}, ...}, sorted by the first objective.
local src, text, options, show = ...
local sj = require "skipjet"

local sc = sj.scenario(assert(load(src, "=scenario", "t", {}))())
local o = options(text)

-- the objectives' names and senses, as sj.optimize reads them
local names, maximise
if type(o.objectives) == "table" then
  names, maximise = {}, {}
  local larger = { range = true, range_basic = true, range_descent = true, mean_speed = true }
  for i, q in ipairs(o.objectives) do
    local name, sense = q, nil
    if type(q) == "table" then name, sense = q[1], q[2] end
    names[i] = tostring(name)
    if sense == nil then maximise[i] = larger[names[i]] or false else maximise[i] = sense == "max" end
  end
end

local function sorted(f)
  table.sort(f, function(a, b) return a.v[1] < b.v[1] end)
  return f
end

-- the values of a live front point: its schedule flown once (the archive
-- gives parameters only), remembered by schedule
local flown = {}
local function values(s)
  local parts = {}
  for i, b in ipairs(s) do parts[i] = ("%.17g:%.17g:%s"):format(b[1], b[2], b.throttle or "") end
  local key = table.concat(parts, ",")
  local v = flown[key]
  if v == nil then
    v = false
    local ok, tr = pcall(function() return sj.simulate(sc:with { schedule = s }) end)
    if ok and tr and tr.summary then
      v = {}
      for i, n in ipairs(names) do v[i] = tr.summary[n] end
    end
    flown[key] = v
  end
  return v or nil
end

local function live(p)
  if not names or not p.front then return nil end
  local f = { names = names, maximise = maximise, final = false }
  for _, s in ipairs(p.front) do
    local v = values(s)
    if v then f[#f + 1] = { v = v, schedule = s } end
  end
  return sorted(f)
end

-- the objective is minimised: a smaller one is a new best to show
local shown = math.huge
function o.progress(p)
  local best
  if p.schedule and p.objective and p.objective < shown then
    local ok, s = pcall(sc.with, sc, { schedule = p.schedule })
    if ok then best, shown = s, p.objective end
  end
  return show(p, best, live(p))
end
local ok, r = pcall(sj.optimize, sc, o)
if not ok then error((tostring(r):gsub("^tui_optim%.lua:%d+: ", "")), 0) end
local best = r.best_scenario or r.scenario
local range = r.trajectory and r.trajectory.summary and r.trajectory.summary.range
local front
if names and r.front and r.front.points then
  front = { names = names, maximise = maximise, final = true }
  for _, pt in ipairs(r.front.points) do
    local v = {}
    for i, n in ipairs(names) do v[i] = pt.values[n] end
    front[#front + 1] = { v = v, schedule = pt.scenario.schedule }
  end
  sorted(front)
end
return best, range, r.evals, front

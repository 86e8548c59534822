-- The TUI's Monte Carlo (key m): the prompt's settings, checked, and the
-- plan of the batch engine they stand for (the plan sj.montecarlo makes).
-- Embedded in the program at build time and loaded into the UI's state
-- (to check what was typed) and into the Monte Carlo thread's (to build
-- the plan); testable in a stock lua5.4 with skipjet.so. Returns
-- {text = the default settings, parse = fn(text) -> settings,
--  plan = fn(scenario source, settings) -> plan table}.
local load, pcall, error, sethook, type, pairs, ipairs, tostring, math, string =
  load, pcall, error, debug.sethook, type, pairs, ipairs, tostring, math, string
local require = require
local _ENV <const> = nil

local M = {}
-- the dispersed fields, in the order they are shown: setting -> path
local order = { "mass", "cx", "K", "isp", "V0" }
local paths = { mass = "vehicle.mass", cx = "vehicle.cx", K = "vehicle.K", isp = "engine.isp_scale",
                V0 = "start.V" }
local SD_MAX, SAMPLES_MAX, SEED_MAX = 0.5, 100000, 2147483647

M.text = 'mass=0.01, cx=0.05, K=0.05, isp=0.03, V0=0.01, dist="normal", samples=500, seed=1'

local function budget() error("the settings take too long to evaluate", 0) end

local function fail(fmt, ...) error(string.format(fmt, ...), 0) end

local function integer(o, k, lo, hi)
  local v = o[k]
  if math.type(v) ~= "integer" or v < lo or v > hi then
    fail("%s = %s: an integer in %d .. %d required", k, tostring(v), lo, hi)
  end
end

-- The settings typed at the prompt: the inside of a table constructor,
-- evaluated with no global in reach and under an instruction budget.
function M.parse(text)
  local f, err = load("return {" .. text .. " }", "=montecarlo settings", "t", {})
  if not f then error(err, 0) end
  sethook(budget, "", 1000000)
  local ok, o = pcall(f)
  sethook()
  if not ok then error(o, 0) end
  for k in pairs(o) do
    if type(k) ~= "string" or not (paths[k] or k == "dist" or k == "samples" or k == "seed") then
      fail("unknown setting %s (mass, cx, K, isp, V0, dist, samples, seed)", tostring(k))
    end
  end
  for _, k in ipairs(order) do
    local v = o[k]
    if v == nil then v = 0 end
    if type(v) ~= "number" or v ~= v or v < 0 or v > SD_MAX then
      fail("%s = %s: a fraction of the nominal in 0 .. %g required", k, tostring(o[k]), SD_MAX)
    end
    o[k] = v
  end
  if o.mass + o.cx + o.K + o.isp + o.V0 == 0 then fail("every dispersion is 0: nothing to vary") end
  o.dist = o.dist or "normal"
  if o.dist ~= "normal" and o.dist ~= "uniform" then
    fail("dist = %s: \"normal\" (the fractions are sd) or \"uniform\" (half-widths) required", tostring(o.dist))
  end
  o.samples = o.samples or 500
  o.seed = o.seed or 1
  integer(o, "samples", 1, SAMPLES_MAX)
  integer(o, "seed", 0, SEED_MAX)
  return o
end

-- The plan: the scenario (Lua source) dispersed by the settings; its one
-- output is the range.
function M.plan(src, o)
  local sj = require "skipjet"
  local sc = sj.scenario(load(src, "=scenario", "t", {})())
  local d = {}
  for _, k in ipairs(order) do
    if o[k] > 0 then
      d[paths[k]] = o.dist == "normal" and { "normal", o[k], relative = true }
                    or { "uniform", -o[k], o[k], relative = true }
    end
  end
  return { base = sc, montecarlo = { samples = o.samples, seed = o.seed, dispersions = d },
           outputs = { "range" } }
end

return M

-- What sj.optimize accepts from a function objective or constraint: NaN,
-- an objective of -inf or an infinite constraint would silently steer the
-- search (NaN compares false with everything, -inf beats every real point,
-- an infinite constraint's penalty is NaN), so they stop the run with a
-- message naming the function; an objective of +inf (a point no one wants)
-- is an ordinary value.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/../lua/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local sc = sj.preset("fig7")
local small = { evals = 40, seed = 3, threads = 1 }
local function with(t)
  local o = {}
  for k, v in pairs(small) do o[k] = v end
  for k, v in pairs(t) do o[k] = v end
  return o
end

T.raises(function() sj.optimize(sc, with { objective = function() return 0 / 0 end }) end,
  "opts.objective: must return a number that is not NaN or -inf (got nan)", "an objective returning NaN")
T.raises(function() sj.optimize(sc, with { objective = function() return -math.huge end }) end,
  "opts.objective: must return a number that is not NaN or -inf (got -inf)", "an objective returning -inf")
local n = 0
T.raises(function()
  sj.optimize(sc, with { objective = function(s) n = n + 1 return n == 7 and 0 / 0 or 1e6 / s.range end })
end, "(got nan)", "a NaN in the middle of a run")
T.raises(function()
  sj.optimize(sc, with { constraints = { { fn = function() return 0 / 0 end } } })
end, "opts.constraints[1].fn: must return a finite number (got nan)", "a constraint returning NaN")
T.raises(function()
  sj.optimize(sc, with { constraints = { { fn = function() return -math.huge end } } })
end, "opts.constraints[1].fn: must return a finite number (got -inf)", "a constraint returning -inf (its penalty would be NaN)")
local ok, r = pcall(sj.optimize, sc, with { objective = function(s) return s.burns > 14 and math.huge or 1e6 / s.range end })
T.ok(ok and r.evals == 40, "an objective may return math.huge: " .. tostring(ok and r.evals or r))
ok, r = pcall(sj.optimize, sc, with { constraints = { { fn = function() return -1 end } } })
T.ok(ok and r.feasible, "a finite constraint still works: " .. tostring(ok and r.feasible or r))
T.done()

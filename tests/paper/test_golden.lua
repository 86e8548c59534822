-- The presets' summaries against golden values, to a tight tolerance, so
-- that an unintended change of the model or the numerics fails here: every
-- summary field, the number of rows and events, and the sum of the H
-- column of fig7 (5757.3 km, 13 burns), fig5, fig6, burya and variants of
-- fig7 that take the other steppers and model options.
-- The values are in tests/paper/golden_presets.lua. After a change of
-- numerics that is the point (say so, with figures), regenerate them:
--   build/src/skipjet run tests/paper/test_golden.lua --print > tests/paper/golden_presets.lua
package.path = (arg[0]:match("^(.*)/") or ".") .. "/../lua/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local RTOL = 1e-9 -- relative, on every number; counts and names exactly
local ATOL = 1e-6 -- for values that are 0 up to round-off (H at impact)

local fig7 = sj.preset("fig7")
local cases = {
  { "fig7", sj.preset("fig7") },
  { "fig5", sj.preset("fig5") },
  { "fig6", sj.preset("fig6") },
  { "burya", sj.preset("burya") },
  { "fig7_rk2", fig7:with { integrator = { method = "rk2", dt = 0.1 } } },
  { "fig7_rk4", fig7:with { integrator = { method = "rk4", dt = 0.5 } } },
  { "fig7_lin", fig7:with { engine = { interp = "linear" } } },
  { "fig7_cutoff", fig7:with { engine = { envelope = "cutoff" } } },
  { "fig7_solid", fig7:with { boost = { kind = "solid", fuel = 100 }, vehicle = { mass = 1000 } } },
  { "cruise", fig7:with { mode = "cruise" } },
  { "glide", fig7:with { mode = "glide" } },
}

-- the flight's numbers as one flat table: summary fields (envelope.* for
-- the nested table), rows, events, sumH
local function flatten(tr)
  local out = {}
  for k, v in pairs(tr.summary) do
    if type(v) == "table" then
      for kk, vv in pairs(v) do out[k .. "." .. kk] = vv end
    else
      out[k] = v
    end
  end
  out.rows = #tr
  out.events = #tr.events
  local H, acc = tr:column("H"), 0
  for i = 1, #H do acc = acc + H[i] end
  out.sumH = acc
  return out
end

local function sorted_keys(t)
  local ks = {}
  for k in pairs(t) do ks[#ks + 1] = k end
  table.sort(ks)
  return ks
end

local function lit(v)
  if type(v) == "number" then
    if v ~= v then return "0/0" end
    if math.type(v) == "integer" then return tostring(v) end
    return ("%.17g"):format(v)
  end
  return ("%q"):format(v)
end

if arg[1] == "--print" then
  print("-- Golden summaries of the presets (tests/paper/test_golden.lua), made by")
  print("--   skipjet run tests/paper/test_golden.lua --print")
  print("return {")
  for _, c in ipairs(cases) do
    local f = flatten(sj.simulate(c[2]))
    print(("  %s = {"):format(c[1]))
    for _, k in ipairs(sorted_keys(f)) do print(("    [%q] = %s,"):format(k, lit(f[k]))) end
    print("  },")
  end
  print("}")
  os.exit(0)
end

local golden = dofile((arg[0]:match("^(.*)/") or ".") .. "/golden_presets.lua")

local function same(got, want)
  if type(want) ~= "number" then return got == want end
  if type(got) ~= "number" then return false end
  if want ~= want then return got ~= got end
  if math.type(want) == "integer" then return got == want end
  return math.abs(got - want) <= RTOL * math.abs(want) + ATOL
end

for _, c in ipairs(cases) do
  local name, want = c[1], golden[c[1]]
  if not want then
    T.ok(false, name .. ": has golden values")
  else
    local got = flatten(sj.simulate(c[2]))
    local bad = {}
    for _, k in ipairs(sorted_keys(want)) do
      if not same(got[k], want[k]) then
        bad[#bad + 1] = k
        T.diag(("%s.%s: got %s, golden %s"):format(name, k, lit(got[k] or "missing"), lit(want[k])))
      end
    end
    local new = {}
    for _, k in ipairs(sorted_keys(got)) do if want[k] == nil then new[#new + 1] = k end end
    if #new > 0 then T.diag(name .. ": not in the golden file (regenerate to check them): " .. table.concat(new, ", ")) end
    T.ok(#bad == 0, ("%s: %d numbers as golden (range %.1f km, %s burns)%s"):format(name, #sorted_keys(want),
      (got.range or 0) / 1e3, tostring(got.burns), #bad > 0 and (": differ: " .. table.concat(bad, ", ")) or ""))
  end
end

-- the headline numbers, stated in the paper's units (README, paper.md)
local s = sj.simulate(fig7).summary
T.ok(("%.1f"):format(s.range / 1e3) == "5757.3" and s.burns == 13,
  ("fig7: 5757.3 km and 13 burns (got %.1f km, %d burns)"):format(s.range / 1e3, s.burns))
T.done()

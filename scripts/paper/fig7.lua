-- The paper's Fig. 7 and 8: the skip flight from H0 = 20 km, V0 = 1000 m/s,
-- theta0 = 0, 600 kg with 360 kg of fuel, K = 3.5, with its 15-burn engine
-- schedule optimised for range (sj.optimize, the default method), printed
-- beside the paper's numbers. Writes the optimised scenario
-- (fig7_optimized.lua, loadable with sj.load), the trajectory (fig7.csv)
-- and the plots (fig7.png: H over L with the engine-on intervals shaded;
-- fig8.png: H, V, theta over the first 1500 s).
--   skipjet run scripts/paper/fig7.lua [OUTDIR] [--quick] [--seed=N] [--evals=N]
--                                      [--method=NAME] [--threads=N]
package.path = (arg and arg[0] and arg[0]:match("^(.*)/") or "scripts/paper") .. "/?.lua;" .. package.path
local P = require "paper"
local sj = P.sj
local out, quick = P.args(...)

local opts = { burns = 15, seed = 1, evals = quick and 300 or 20000 }
for _, a in ipairs { ... } do
  local k, v = a:match("^%-%-(%w+)=(.+)$")
  if k == "seed" or k == "evals" or k == "threads" then opts[k] = math.tointeger(tonumber(v))
  elseif k == "method" then opts.method = v end
end

local sc = sj.preset("fig7")
local r = sj.optimize(sc, opts)
local s = r.summary

-- the evaluation at which the search first reached 6000 km
local at6000
for _, h in ipairs(r.history) do
  if h.range and h.range >= 6000e3 then at6000 = h.eval; break end
end

-- the optimised scenario as a Lua file (numbers written to read back exactly)
local function num(x)
  if math.type(x) == "integer" then return tostring(x) end
  for p = 15, 17 do
    local f = ("%." .. p .. "g"):format(x)
    if tonumber(f) == x then return f end
  end
  return ("%.17g"):format(x)
end
local function ser(v, ind)
  local t = type(v)
  if t == "number" then return num(v) end
  if t == "string" then return ("%q"):format(v) end
  if t ~= "table" then return tostring(v) end
  local n, keys = #v, {}
  for k in pairs(v) do
    if type(k) == "string" then keys[#keys + 1] = k end
  end
  table.sort(keys)
  local parts = {}
  for i = 1, n do parts[#parts + 1] = ser(v[i], ind .. "  ") end
  for _, k in ipairs(keys) do parts[#parts + 1] = k .. " = " .. ser(v[k], ind .. "  ") end
  if #keys == 0 and type(v[1]) ~= "table" then return "{ " .. table.concat(parts, ", ") .. " }" end
  return "{\n" .. ind .. "  " .. table.concat(parts, ",\n" .. ind .. "  ") .. ",\n" .. ind .. "}"
end
local path = out .. "/fig7_optimized.lua"
local f = assert(io.open(path .. ".tmp", "w"))
f:write(("-- The Fig. 7 case with an engine schedule optimised by sj.optimize\n" ..
         "-- (%s, seed %d, %d evaluations): %.1f km.\nreturn "):format(r.method, r.seed, r.evals, s.range / 1e3))
f:write(ser(r.best_scenario, ""), "\n")
assert(f:close())
assert(os.rename(path .. ".tmp", path))
local reflown = sj.simulate(sj.load(path)).summary.range
assert(reflown == s.range, ("fig7: %s flies %.3f km, not %.3f km"):format(path, reflown / 1e3, s.range / 1e3))

-- trajectory and plots
local tr = r.trajectory
local names = { "t", "L", "H", "V", "theta", "m", "Q", "engine" }
P.csv(out .. "/fig7.csv", names, P.columns(tr, names))
local title = ("Fig. 7: optimised skip flight, %.0f km, %d burns (%s, %d evaluations)"):format(
  s.range / 1e3, s.burns, r.method, r.evals)
local ok, err = pcall(sj.plot, tr, { panels = "L:H", png = out .. "/fig7.png", title = title })
if ok then
  local early = P.columns(tr, { "t", "H", "V", "theta", "engine" }, 0, 1500)
  ok, err = pcall(sj.plot, early, { panels = { "t:H", "t:V", "t:theta" }, style = "lines", png = out .. "/fig8.png",
    title = "Fig. 8: H, V and theta over the first 1500 s of the optimised flight" })
end
if not ok then io.stderr:write("fig7: no plots: ", tostring(err), "\n") end

local key = {
  { what = "7: range of the optimised schedule", paper = 6000, skipjet = s.range / 1e3, unit = "km",
    note = ("basic %.0f + descent %.0f km"):format(s.range_basic / 1e3, s.range_descent / 1e3) },
  { what = "7: range of the preset's fixed schedule", skipjet = (r.initial_range or 0) / 1e3, unit = "km",
    note = "15 x 85 s every 280 s" },
  { what = "7: flight duration", paper = 4217, skipjet = s.duration, unit = "s" },
  { what = "7: engine actuations", paper = 15, skipjet = s.burns, unit = "",
    note = ("%d scheduled; the fuel runs out at t = %.0f s"):format(#r.best_scenario.schedule, s.t_descent) },
  { what = "7: total engine-on time", paper = 1276, skipjet = s.burn_time, unit = "s" },
  { what = "8: mean horizontal speed", paper = 1423, skipjet = s.mean_speed, unit = "m/s" },
  { what = "8: theta max, basic segment", paper = 10, skipjet = s.theta_max_basic, unit = "deg" },
  { what = "8: theta min, basic segment", paper = -10, skipjet = s.theta_min_basic, unit = "deg" },
  { what = "7: maximum speed", paper = 1500, skipjet = s.V_max, unit = "m/s", note = "paper: 'approximately'" },
  { what = "7: lowest dip", skipjet = s.H_min / 1e3, unit = "km" },
  { what = "7: ramjet time outside its Isp table", skipjet = s.envelope.time, unit = "s",
    note = "extrapolated (envelope policy)" },
  { what = "optimiser: evaluations", skipjet = r.evals, unit = "", note = r.method .. ", seed " .. r.seed },
  { what = "optimiser: evaluations to reach 6000 km", skipjet = at6000 or -1, unit = "",
    note = at6000 and "" or "not reached" },
  { what = "optimiser: wall time", skipjet = r.wall_s, unit = "s", note = ("%d threads"):format(r.threads) },
}
return P.key("Fig. 7", key)

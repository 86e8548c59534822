-- The paper's Fig. 7 and 8: the skip flight from H0 = 20 km, V0 = 1000 m/s,
-- theta0 = 0, 600 kg with 360 kg of fuel, K = 3.5, with its 15-burn engine
-- schedule optimised for range by sj.optimize (the default method), twice:
-- (a) range only, with the paper's parameterisation (the first burn at
-- t = 0); (b) with the trajectory angle held within the paper's +-10 deg
-- over the basic segment, with direct on/off times (so the first burn may
-- start later). Prints both beside the paper's numbers and writes the
-- optimised scenarios (fig7_optimized.lua, fig7_theta10.lua: loadable with
-- sj.load), the trajectories (fig7.csv, fig7_theta10.csv) and the plots
-- (fig7.png: H over L of both, engine-on intervals shaded; fig8.png: H, V,
-- theta of (b) over the first 1500 s).
--   skipjet run scripts/paper/fig7.lua [OUTDIR] [--quick] [--seed=N] [--evals=N]
--                                      [--method=NAME] [--threads=N]
local P = require "paper"
local sj = P.sj
local out, quick = P.args(...)

local opts = { burns = 15, seed = 1, evals = quick and 300 or 20000 }
for _, a in ipairs { ... } do
  local k, v = a:match("^%-%-(%w+)=(.+)$")
  if k == "seed" or k == "evals" or k == "threads" then opts[k] = math.tointeger(tonumber(v))
  elseif k == "method" then opts.method = v end
end
local opts10 = {}
for k, v in pairs(opts) do opts10[k] = v end
opts10.param = "direct"
opts10.constraints = { theta_max_basic = 10, theta_min_basic = -10 }

local sc = sj.preset("fig7")
local r = sj.optimize(sc, opts)
local r10 = sj.optimize(sc, opts10)
local s, s10 = r.summary, r10.summary

-- the evaluation at which the search first reached 6000 km
local function reached(res)
  for _, h in ipairs(res.history) do
    if h.range and h.range >= 6000e3 then return h.eval end
  end
end
local at6000 = reached(r)

-- the optimised scenario as a Lua file (tostring writes numbers that read back exactly)
local function write_scenario(res, name, what)
  local path = out .. "/" .. name
  sj.write_file(path, {
    ("-- The Fig. 7 case with an engine schedule optimised by sj.optimize\n" ..
     "-- (%s; %s, %s, seed %d, %d evaluations): %.1f km.\nreturn "):format(
      what, res.method, res.param, res.seed, res.evals, res.summary.range / 1e3),
    (tostring(res.best_scenario):gsub("^return ", "")) })
  local reflown = sj.simulate(sj.load(path)).summary.range
  assert(reflown == res.summary.range,
    ("fig7: %s flies %.3f km, not %.3f km"):format(path, reflown / 1e3, res.summary.range / 1e3))
end
write_scenario(r, "fig7_optimized.lua", "range only")
write_scenario(r10, "fig7_theta10.lua", "range, theta within +-10 deg over the basic segment")

-- trajectories and plots
local names = { "t", "L", "H", "V", "theta", "m", "Q", "engine" }
P.csv(out .. "/fig7.csv", names, P.columns(r.trajectory, names))
P.csv(out .. "/fig7_theta10.csv", names, P.columns(r10.trajectory, names))
local title = ("Fig. 7: optimised skip flights: %.0f km (range only), %.0f km (theta within +-10 deg)"):format(
  s.range / 1e3, s10.range / 1e3)
local ok, err = pcall(sj.plot, { r.trajectory, r10.trajectory }, { panels = "L:H", png = out .. "/fig7.png",
  title = title, labels = { "range only", "theta within +-10 deg" } })
if ok then
  local early = P.columns(r10.trajectory, { "t", "H", "V", "theta", "engine" }, 0, 1500)
  ok, err = pcall(sj.plot, { early }, { panels = { "t:H", "t:V", "t:theta" }, labels = { "fig7" }, key = false,
    png = out .. "/fig8.png",
    title = "Fig. 8: H, V and theta over the first 1500 s (theta within +-10 deg)" })
end
if not ok then io.stderr:write("fig7: no plots: ", tostring(err), "\n") end

-- the same rows for both runs: (a) range only, (b) theta within +-10 deg
local function rows(tag, res)
  local q = res.summary
  local at = reached(res)
  return {
    { what = tag .. " range", paper = 6000, skipjet = q.range / 1e3, unit = "km",
      note = ("basic %.0f + descent %.0f km"):format(q.range_basic / 1e3, q.range_descent / 1e3) },
    { what = tag .. " flight duration", paper = 4217, skipjet = q.duration, unit = "s" },
    { what = tag .. " engine actuations", paper = 15, skipjet = q.burns, unit = "",
      note = ("%d scheduled; fuel out at t = %.0f s"):format(#res.best_scenario.schedule, q.t_descent) },
    { what = tag .. " total engine-on time", paper = 1276, skipjet = q.burn_time, unit = "s" },
    { what = tag .. " mean horizontal speed", paper = 1423, skipjet = q.mean_speed, unit = "m/s" },
    { what = tag .. " theta max, basic segment", paper = 10, skipjet = q.theta_max_basic, unit = "deg" },
    { what = tag .. " theta min, basic segment", paper = -10, skipjet = q.theta_min_basic, unit = "deg" },
    { what = tag .. " maximum speed (whole flight)", paper = 1500, skipjet = q.V_max, unit = "m/s",
      note = "paper: 'approximately 1500'" },
    { what = tag .. " lowest dip", skipjet = q.H_min / 1e3, unit = "km" },
    { what = tag .. " ramjet time outside its Isp table", skipjet = q.envelope.time, unit = "s",
      note = "extrapolated (the envelope policy)" },
    { what = tag .. " evaluations to reach 6000 km", skipjet = at or -1, unit = "",
      note = at and ("of %d, %s, seed %d"):format(res.evals, res.method, res.seed) or "not reached" },
    { what = tag .. " optimiser wall time", skipjet = res.wall_s, unit = "s",
      note = ("%d evaluations, %d threads"):format(res.evals, res.threads) },
  }
end
local key = {
  { what = "7: range of the preset's fixed schedule", skipjet = (r.initial_range or 0) / 1e3, unit = "km",
    note = "15 x 85 s every 280 s" },
}
for _, k in ipairs(rows("7a:", r)) do key[#key + 1] = k end
for _, k in ipairs(rows("7b (theta +-10):", r10)) do key[#key + 1] = k end
key[#key + 1] = { what = "7b: theta bounds hold (eps 0.1 deg)", skipjet = r10.feasible and 1 or 0, unit = "",
                  note = "1 = yes" }
return P.key("Fig. 7", key)

-- The batch API from Lua: sj.batch, sj.sweep, sj.sample, sj.montecarlo,
-- sj.sensitivity. Results the same on any thread count, statistics
-- against a direct computation from the rows, failures recorded and
-- counted, errors that name what is wrong.
package.path = "tests/lua/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local function same_rows(a, b, keys)
  if #a ~= #b then return false end
  for i = 1, #a do
    for _, k in ipairs(keys) do
      if a[i][k] ~= b[i][k] and not (a[i][k] ~= a[i][k] and b[i][k] ~= b[i][k]) then return false end
    end
  end
  return true
end

local disp = { ["vehicle.K"] = { "normal", 0.05 }, ["vehicle.cx"] = { "uniform", 0.28, 0.32 },
               ["start.V"] = { "normal", 10 }, ["vehicle.mass"] = { "normal", 0.01, relative = true } }
local outs = { "range", "Q", "H_min" }
local mc1 = sj.montecarlo("fig7", { samples = 64, seed = 11, dispersions = disp, outputs = outs, threads = 1,
                                    events = { "range < 5700e3", "H_min < 15e3" } })
local mc2 = sj.montecarlo("fig7", { samples = 64, seed = 11, dispersions = disp, outputs = outs, threads = 2,
                                    events = { "range < 5700e3", "H_min < 15e3" } })
T.ok(#mc1 == 64 and mc1.n == 64 and mc1.failed == 0, "64 Monte Carlo samples of fig7, none failed")
T.ok(same_rows(mc1, mc2, { "vehicle.K", "vehicle.cx", "start.V", "vehicle.mass", "range", "Q", "H_min" }),
  "1 and 2 threads give the same rows bit for bit")
T.ok(mc1.stats.range.mean == mc2.stats.range.mean and mc1.stats.Q.p95 == mc2.stats.Q.p95, "and the same statistics")
local mc3 = sj.montecarlo("fig7", { samples = 64, seed = 12, dispersions = disp, outputs = outs })
T.ok(mc3[1].range ~= mc1[1].range, "another seed, other samples")

-- statistics against a direct computation from the rows
local xs = {}
for i, r in ipairs(mc1) do xs[i] = r.range end
local n, s = #xs, 0
for _, x in ipairs(xs) do s = s + x end
local mean, ss = s / n, 0
for _, x in ipairs(xs) do ss = ss + (x - mean) ^ 2 end
local sd = math.sqrt(ss / (n - 1))
table.sort(xs)
local function q7(p) local h = p * (n - 1); local lo = math.floor(h); return xs[lo + 1] + (h - lo) * ((xs[lo + 2] or xs[lo + 1]) - xs[lo + 1]) end
local st = mc1.stats.range
T.close(st.mean, mean, 1e-12, "mean against the rows")
T.close(st.sd, sd, 1e-9, "sd against the rows")
T.close(st.se, sd / math.sqrt(n), 1e-9, "standard error")
T.ok(st.min == xs[1] and st.max == xs[n] and st.exact, "min and max, exact quantiles")
T.close(st.p05, q7(0.05), 1e-13, "p05 (type 7)")
T.close(st.p50, q7(0.5), 1e-13, "median")
T.close(st.p99, q7(0.99), 1e-13, "p99")
local below = 0
for _, x in ipairs(xs) do if x < 5700e3 then below = below + 1 end end
T.ok(mc1.events["range < 5700e3"].p == below / n and mc1.events["range < 5700e3"].count == below,
  ("P(range < 5700 km) = %d/%d"):format(below, n))

-- inputs follow their distributions: each sample's K within 5 sd, cx in bounds, mass about 600 kg
local inb = true
for _, r in ipairs(mc1) do
  inb = inb and r["vehicle.cx"] >= 0.28 and r["vehicle.cx"] <= 0.32 and math.abs(r["vehicle.K"] - 3.5) < 0.25
    and math.abs(r["vehicle.mass"] - 600) < 6 * 5
end
T.ok(inb, "samples of cx in [0.28, 0.32], K near 3.5, mass near 600 kg (1 % relative)")
T.ok(mc1.units.range == "m" and mc1.units["start.V"] == "m/s" and mc1.inputs[1] == "start.V",
  "units and inputs (alphabetical order of the paths)")

-- a known distribution: a glide's range is near-linear in K over +- 2 %
local g = sj.preset("fig5"):with { output = { dt = 0 } }
local function range_at(K) return sj.simulate(g:with { vehicle = { K = K } }).summary.range end
local h, sK = 0.02, 0.035
local r0, rm, rp = range_at(3.5), range_at(3.5 - h), range_at(3.5 + h)
local d1, d2 = (rp - rm) / (2 * h), (rp - 2 * r0 + rm) / (h * h)
local gmc = sj.montecarlo(g, { samples = 1500, seed = 5, dispersions = { ["vehicle.K"] = { "normal", sK } },
                               outputs = { "range" }, keep = 0 })
local gs = gmc.stats.range
local want_mean, want_sd = r0 + d2 * sK ^ 2 / 2, math.abs(d1) * sK
T.ok(math.abs(gs.mean - want_mean) < 3 * gs.se,
  ("glide: mean range %.1f m against %.1f m predicted (se %.1f m)"):format(gs.mean, want_mean, gs.se))
T.ok(math.abs(gs.sd - want_sd) < 3 * gs.sd / math.sqrt(2 * (gs.n - 1)),
  ("glide: sd %.1f m against |dr/dK| sd_K = %.1f m"):format(gs.sd, want_sd))
T.ok(#gmc == 0 and not gmc.rows_kept and gs.n == 1500, "keep = 0: statistics without rows")

-- failures: fuel above the mass for some samples
local mf = sj.montecarlo("fig7", { samples = 100, seed = 3, dispersions = { ["vehicle.mass"] = { "uniform", 300, 700 } },
                                   outputs = { "range" } })
local nf, msg = 0, nil
for _, r in ipairs(mf) do
  if not r.ok then nf = nf + 1; msg = msg or r.error end
  if (r["vehicle.mass"] <= 360) == r.ok then nf = -1000 end
end
T.ok(nf > 0 and nf == mf.failed and mf.stats.range.failed == nf and mf.stats.range.n == 100 - nf,
  ("%d samples with fuel >= mass recorded as failures, counted in the statistics"):format(nf))
T.ok(msg and msg:find("vehicle.fuel", 1, true), "with the scenario's message: " .. tostring(msg))

-- bad input
T.raises(function() sj.montecarlo("fig7", { samples = 10, dispersions = { ["vehicle.KK"] = { "normal", 1 } } }) end,
  '"vehicle.KK": unknown field path')
T.raises(function() sj.montecarlo("fig7", { samples = 10, dispersions = { ["vehicle.K"] = { "normal", -1 } } }) end,
  'dispersions["vehicle.K"]: normal sd must be finite and >= 0 (got -1)')
T.raises(function() sj.montecarlo("fig7", { samples = 10, dispersions = { ["vehicle.cx"] = { "uniform", 0.32, 0.28 } } }) end,
  'uniform lo must be <= hi (got lo 0.32 > hi 0.28)')
T.raises(function() sj.montecarlo("fig7", { samples = 10, dispersions = { ["vehicle.K"] = { "gauss", 1 } } }) end,
  'unknown distribution "gauss"')
T.raises(function() sj.montecarlo("fig7", { samples = 0, dispersions = { ["vehicle.K"] = { "normal", 1 } } }) end,
  "montecarlo.samples")
T.raises(function() sj.montecarlo("fig7", { samples = 5, dispersions = { mode = { "normal", 1 } } }) end,
  "not a numeric field")
T.raises(function() sj.sweep("fig7", { { "vehicle.K", { 3 } } }, { outputs = { "rnage" } }) end, '"rnage": unknown output')
T.raises(function() sj.batch { base = "fig7", grid = { { "vehicle.K", { 3 } } }, bogus = 1 } end, 'unknown key "bogus"')
T.raises(function() sj.batch { base = "fig7" } end, "give one of grid, montecarlo, sample, points")
T.raises(function() sj.batch { base = "nosuch", grid = { { "vehicle.K", { 3 } } } } end, 'unknown preset "nosuch"')
T.raises(function() sj.montecarlo("fig7", { samples = 5, dispersions = { ["vehicle.K"] = { "normal", 1 } }, events = { "range <> 5" } }) end,
  'expected "OUTPUT OP NUMBER"')

-- grids: the last axis fastest, the rows equal their own flights, kept values
local sw = sj.sweep("fig5", { { "vehicle.K", { 2.5, 3.5 } }, { "start.V", { 1000, 1500, 2000 } } }, { threads = 2 })
local direct = sj.simulate(sj.preset("fig5"):with { vehicle = { K = 3.5 }, start = { V = 1500 }, output = { dt = 0 } }).summary
T.ok(#sw == 6 and sw[5]["vehicle.K"] == 3.5 and sw[5]["start.V"] == 1500 and sw[5].range == direct.range
  and sw[5].theta_max == direct.theta_max, "grid point 5 is K 3.5, V 1500 and equals its own flight (angles in degrees)")
local sw2 = sj.sweep("fig5", { ["start.V"] = { 1000, 2000 }, ["vehicle.K"] = { 3 } })
T.ok(sw2.inputs[1] == "start.V" and sw2[2]["start.V"] == 2000, "a map of axes: alphabetical order of the paths")
T.raises(function() sj.sweep("fig7", { { "vehicle.mass", { 100 } } }) end, "sweep: point 1 of 1")
local kg = sj.sweep("fig7", { { "vehicle.mass", { 100, 600 } } }, { keep_going = true, outputs = { "range" } })
T.ok(not kg[1].ok and kg[2].ok and kg.failed == 1, "keep_going: the failing point is a row with its error")

-- designs
local lhs = sj.sample("fig5", { ["vehicle.K"] = { 2.5, 3.5 }, ["start.V"] = { 1000, 2000 } }, { n = 10, seed = 4, outputs = { "range" } })
local strata = {}
local okl = true
for _, r in ipairs(lhs) do
  local k = math.floor((r["vehicle.K"] - 2.5) / 0.1)
  okl = okl and not strata[k] and k >= 0 and k < 10
  strata[k] = true
end
T.ok(#lhs == 10 and okl, "sj.sample lhs: one K in each tenth of [2.5, 3.5]")
local sob = sj.sample("fig5", { ["vehicle.K"] = { 2, 4 } }, { n = 8, design = "sobol", outputs = { "range" } })
local cells = {}
for _, r in ipairs(sob) do cells[math.floor((r["vehicle.K"] - 2) / 0.25)] = true end
local nc = 0
for _ in pairs(cells) do nc = nc + 1 end
T.ok(nc == 8, "sj.sample sobol: 8 points in 8 different eighths")
T.raises(function() sj.sample("fig5", { ["vehicle.K"] = { 2, 4 } }, { n = 8, design = "halton" }) end, "sample.design")

-- a point function
local pf = sj.sweep("fig5", { ["vehicle.K"] = { 2, 3 } }, {
  outputs = { "range", "twice" },
  run = function(sc, p)
    local s = sj.simulate(sc).summary
    return { range = s.range, twice = 2 * s.range + p["vehicle.K"] }
  end })
T.ok(pf[2].twice == 2 * pf[2].range + 3 and pf.units.range == "m" and pf.units.twice == "",
  "run = function: its outputs, summary units where the name is a summary field")
local pe = sj.sweep("fig5", { ["vehicle.K"] = { 2, 3 } }, { outputs = { "range" }, keep_going = true,
  run = function(sc, p) if p.index == 1 then error("boom") end return sj.simulate(sc) end })
T.ok(pe[1].ok and not pe[2].ok and pe[2].error:find("boom"), "a failing point function is a recorded failure")

-- an optimisation per point
local op = sj.sweep("fig7", { { "vehicle.K", { 3.0, 3.5 } } }, {
  run = "optimize", optimize = { burns = 3, evals = 60, seed = 2 }, outputs = { "range", "burns" } })
T.ok(#op == 2 and op[1].ok and op[2].ok and op[2].range > op[1].range, ("run = optimize: K 3.5 flies further (%.0f km > %.0f km)"):format(op[2].range / 1e3, op[1].range / 1e3))
T.raises(function() sj.sweep("fig7", { { "vehicle.K", { 3 } } }, { run = "optimize", optimize = { objective = function() return 1 end } }) end,
  "cannot call Lua functions")

-- sensitivities
local sens = sj.sensitivity("fig7", { "vehicle.K", "vehicle.cx", "vehicle.mass" }, { outputs = { "range", "Q" } })
T.ok(#sens.rows == 3 and sens.rows[1].field == "vehicle.mass" and sens.rows[1].effects.range.effect < 0,
  "one-at-a-time: the mass matters most for range, and it lowers it")
local kr = nil
for _, r in ipairs(sens.rows) do if r.field == "vehicle.K" then kr = r end end
local rK = sj.simulate(sj.preset("fig7"):with { vehicle = { K = 3.5 * 1.01 }, output = { dt = 0 } }).summary.range
T.ok(kr and kr.delta == 0.035 and kr.effects.range.plus == rK, "the +delta point is the flight at K (1 + 1 %)")
local sig = sj.sensitivity("fig7", { "vehicle.K" }, { sigma = { ["vehicle.K"] = { "uniform", 3.4, 3.6 } } })
T.close(sig.rows[1].delta, 0.2 / math.sqrt(12), 1e-12, "sigma of a uniform dispersion: (hi - lo) / sqrt(12)")
local rc = sj.sensitivity(mc1)
T.ok(rc.rho["vehicle.K"].range > 0.5 and rc.rho["vehicle.cx"].range < 0 and rc.rows[1].input ~= nil,
  ("rank correlations: K %.2f, cx %.2f with range"):format(rc.rho["vehicle.K"].range, rc.rho["vehicle.cx"].range))

-- opts.csv: points.csv's header and rows, written whole or not at all
do
  local path = os.tmpname()
  local cv = sj.sweep("fig5", { ["vehicle.K"] = { 2, 3 } }, { outputs = { "range", "burns" }, csv = path })
  local lines = {}
  for l in io.lines(path) do lines[#lines + 1] = l end
  local good = #lines == 3 and lines[1] == "index,vehicle.K [-],range [m],burns,status"
  for i = 1, 2 do
    local c = {}
    for x in (lines[i + 1] or ""):gmatch("[^,]+") do c[#c + 1] = x end
    good = good and tonumber(c[1]) == i - 1 and tonumber(c[2]) == cv[i]["vehicle.K"] and tonumber(c[3]) == cv[i].range
      and tonumber(c[4]) == cv[i].burns and c[5] == "ok"
  end
  T.ok(good, "opts.csv: the header (units from the schemas), one row per point, the status: " .. (lines[1] or ""))
  sj.write_file(path, "old\n")
  T.raises(function()
    sj.sweep("fig5", { ["vehicle.K"] = { 2, 3, 3.5 } }, { outputs = { "range" }, csv = path,
      run = function(sc, p) if p.index == 2 then error("interrupted!") end return sj.simulate(sc) end })
  end, "interrupted!", "a batch stopped by an interrupt")
  local f = io.open(path)
  local after = f:read("a")
  f:close()
  T.ok(after == "old\n", "an interrupted batch leaves the old opts.csv file as it was")
  os.remove(path)
end

-- pictures of results (through the plot module's gnuplot)
local have_gnuplot = pcall(sj.gnuplot, "print 1")
if have_gnuplot then
  local dir = os.tmpname()
  os.remove(dir)
  os.execute("mkdir -p " .. dir)
  local function size(p) local f = io.open(p, "rb"); if not f then return 0 end local n = f:seek("end"); f:close(); return n end
  local files = {
    { mc1, { kind = "histogram", output = "range", png = dir .. "/h.png", title = "it's a \"histogram\"" } },
    { mc1, { kind = "ecdf", output = "Q", svg = dir .. "/e.svg" } },
    { mc1, { kind = "scatter", input = "vehicle.K", output = "range", pdf = dir .. "/s.pdf" } },
    { sens, { output = "range", png = dir .. "/t.png" } },
    { rc, { output = "range", png = dir .. "/r.png" } },
    { sw, { kind = "map", output = "range", png = dir .. "/m.png" } },
  }
  local okp = true
  for _, f in ipairs(files) do
    local path = f[1]:plot(f[2])
    local p = f[2].png or f[2].svg or f[2].pdf
    okp = okp and path == p and size(p) > 1000
  end
  T.ok(okp, "histogram, ECDF, scatter, tornado (effects and ranks), map: PNG/SVG/PDF files written")
  local lines = sj.plot(mc1, { text = { w = 70, h = 20 } })
  T.ok(type(lines) == "table" and #lines == 20 and lines[#lines]:find("range") == nil or #lines > 10,
    "sj.plot of a result: a histogram as text")
  local joined = table.concat(lines, "\n")
  T.ok(joined:find("p05") and joined:find("p95"), "with its percentiles marked")
  T.raises(function() mc1:plot { kind = "pie" } end, 'unknown kind "pie"')
  T.raises(function() gmc:plot {} end, "kept no rows")
  T.raises(function() mc1:plot { png = dir .. "/x.gif" } end, "use .png, .svg or .pdf")
  local rows = sj.sweep("fig6", { { "vehicle.K", { 1.5, 3.5 } }, { "start.V", { 1000, 2000 } } })
  for _, r in ipairs(rows) do r.K, r.V = r["vehicle.K"], r["start.V"] end
  T.ok(sj.plot(rows, { panels = "V:range", group = "K", png = dir .. "/rows.png" }) == dir .. "/rows.png",
    "rows of a sweep still plot as a table with panels")
  os.execute("rm -rf " .. dir)
else
  T.skip("pictures of results", "no gnuplot")
end

T.done()

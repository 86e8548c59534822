-- A Monte Carlo of the Fig. 7 optimum: the engine schedule optimised for
-- range (dips above 18 km), then flown with dispersions of mass, drag,
-- lift-to-drag ratio, Isp, start speed and each burn's timing; the range
-- and heat-load distributions, the probability of falling short, and which
-- dispersion matters most.
-- usage: skipjet run scripts/examples/montecarlo_fig7.lua [OUTDIR] [SAMPLES]
--        (writes histogram, ECDF, scatter and a rank-correlation tornado as PNG; default ./out, 400)
local sj = require "skipjet"
local plot = require "skipjet.batchplot"
local out = arg and arg[1] or "out"
local samples = tonumber(arg and arg[2]) or 400
os.execute(("mkdir -p '%s'"):format(out))

local opt = sj.optimize(sj.preset("fig7"), { burns = 15, seed = 1, evals = 600, constraints = { H_min = 18000 } })
local best = opt.best_scenario:with { output = { dt = 0 } }
print(("optimum: %.0f km with %d burns (%s)"):format(opt.summary.range / 1e3, opt.summary.burns,
  opt.feasible and "dips above 18 km" or "constraint violated"))

local mc = sj.montecarlo(best, {
  samples = samples, seed = 7,
  dispersions = {
    ["vehicle.mass"] = { "normal", 0.01, relative = true },   -- 1 %
    ["vehicle.cx"] = { "normal", 0.05, relative = true },     -- 5 %
    ["vehicle.K"] = { "normal", 0.05, relative = true },      -- 5 %
    ["engine.isp_scale"] = { "normal", 0.03 },                -- the Isp table +- 3 %
    ["start.V"] = { "normal", 0.01, relative = true },        -- 1 %
    ["schedule.on"] = { "normal", 1.0 },                      -- each ignition +- 1 s
  },
  outputs = { "range", "Q", "H_min", "fuel_used" },
  events = { ("range < %.0f"):format(0.95 * opt.summary.range), "H_min < 15000" },
})
for _, name in ipairs { "range", "Q", "H_min" } do
  local s = mc.stats[name]
  print(("%-6s mean %.6g  sd %.4g  se %.3g  p05 %.6g  p50 %.6g  p95 %.6g  (%d points, %d failed)"):format(
    name, s.mean, s.sd, s.se, s.p05, s.p50, s.p95, s.n, s.failed))
end
for text, e in pairs(mc.events) do print(("P(%s) = %.3f (%d of %d)"):format(text, e.p, e.count, e.n)) end
local ranks = sj.sensitivity(mc)
print(("largest rank correlation: %s with %s, rho = %.2f"):format(ranks.rows[1].input, ranks.rows[1].output, ranks.rows[1].rho))

local t = ("Fig. 7 optimum, %d dispersed flights"):format(samples)
print("wrote " .. plot(mc, { kind = "histogram", output = "range", png = out .. "/mc_range_hist.png", title = t }))
print("wrote " .. plot(mc, { kind = "ecdf", output = "Q", png = out .. "/mc_Q_ecdf.png", title = t }))
print("wrote " .. plot(mc, { kind = "scatter", input = "vehicle.K", output = "range", png = out .. "/mc_K_range.png", title = t }))
print("wrote " .. plot(ranks, { output = "range", png = out .. "/mc_ranks.png", title = t .. ": rank correlations with range" }))

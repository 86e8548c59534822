-- Optimises the engine schedule of the Fig. 7 case for range, with the dips
-- kept above 22 km, and compares it with the preset's fixed schedule.
-- usage: skipjet run scripts/examples/optimise_schedule.lua [OUTDIR]   (writes the scenario and a figure; default ./out)
local sj = require "skipjet"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
sj.mkdir(out)

local sc = sj.preset("fig7")
local fixed = sj.simulate(sc)
local r = sj.optimize(sc, {
  burns = 15, seed = 1, evals = 3000,
  constraints = { H_min = 22000 },
  progress = function(p)
    io.stderr:write(("\r%5d evaluations, best %.1f km  "):format(p.evals, (p.range or 0) / 1e3))
  end,
})
io.stderr:write("\n")
report.table({
  { flight = "fixed 15 x 85 s", range = fixed.summary.range, burns = fixed.summary.burns,
    burn_time = fixed.summary.burn_time, H_min = fixed.summary.H_min },
  { flight = "optimised", range = r.summary.range, burns = r.summary.burns,
    burn_time = r.summary.burn_time, H_min = r.summary.H_min },
}, { "flight", "range", "burns", { "burn_time", "on [s]", 1, "%.0f" }, "H_min" })
for _, c in ipairs(r.constraints) do print(("constraint %s: %s"):format(c.name, c.holds and "holds" or "violated")) end
print(("%d evaluations in %.1f s (%s, seed %d)"):format(r.evals, r.wall_s, r.method, r.seed))

sj.write_file(out .. "/fig7_optimised.lua", tostring(r.best_scenario))
print("wrote " .. out .. "/fig7_optimised.lua (skipjet " .. out .. "/fig7_optimised.lua opens it)")
print("wrote " .. sj.plot({ fixed, r.trajectory }, { panels = "L:H", labels = { "fixed schedule", "optimised" },
  refs = { { "H", 22000, "H min" } }, png = out .. "/optimise_schedule.png",
  title = "Fig. 7 case: fixed and optimised engine schedules" }))

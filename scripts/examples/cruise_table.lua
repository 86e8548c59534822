-- Constant-parameter cruise range against speed at H = 20 km for K = 1.5,
-- 2.5, 3.5 (the data of the paper's Fig. 6a), with the descent included.
-- usage: skipjet run scripts/examples/cruise_table.lua [OUTDIR]   (writes cruise.csv and cruise.png; default ./out)
local sj = require "skipjet"
local sweep = require "skipjet.sweep"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
sj.mkdir(out)

local base = sj.preset("fig6"):with { output = { dt = 0 } }
local rows = sweep(base, {
  { "vehicle.K", { 1.5, 2.5, 3.5 } },
  { "start.V", { 500, 750, 1000, 1250, 1500, 1750, 2000, 2250, 2500 } },
}, { csv = out .. "/cruise.csv" })
report.table(rows, { "vehicle.K", "start.V", "range", "range_descent",
                     { "tau_max", "throttle", 1, "%.2f" }, { "duration", "time [s]", 1, "%.0f" } },
             { title = "Cruise at 20 km, 600 kg with 360 kg of fuel (Fig. 6a)" })
local best = {}
for _, r in ipairs(rows) do
  local K = r["vehicle.K"]
  if not best[K] or r.range > best[K].range then best[K] = r end
end
for _, K in ipairs { 1.5, 2.5, 3.5 } do
  print(("K = %.1f: longest range %.0f km at %d m/s"):format(K, best[K].range / 1e3, best[K]["start.V"]))
end
for _, r in ipairs(rows) do r.K, r.V = r["vehicle.K"], r["start.V"] end
print("wrote " .. sj.plot(rows, { panels = "V:range", group = "K", style = "linespoints", png = out .. "/cruise.png",
                                 title = "Cruise range at 20 km against speed (600 kg, 360 kg of fuel)" }))

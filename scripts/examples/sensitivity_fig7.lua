-- Which parameters matter for the Fig. 7 case: one-at-a-time effects of
-- +-1 % (tornado charts of range and heat load), and a map of the range
-- over the lift-to-drag ratio and the start speed (the kind of the paper's
-- Figs. 6 and 9).
-- usage: skipjet run scripts/examples/sensitivity_fig7.lua [OUTDIR]   (writes two tornado charts and a map as PNG; default ./out)
local sj = require "skipjet"
local plot = require "skipjet.batchplot"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
os.execute(("mkdir -p '%s'"):format(out))

local base = sj.preset("fig7"):with { output = { dt = 0 } }
local fields = { "vehicle.mass", "vehicle.fuel", "vehicle.cx", "vehicle.K", "vehicle.diameter", "start.V",
                 "start.H", "engine.isp_scale" }
local sens = sj.sensitivity(base, fields, { delta = 0.01, outputs = { "range", "Q" } })
local rows = {}
for _, r in ipairs(sens.rows) do
  rows[#rows + 1] = { field = r.field, delta = r.delta, range = r.effects.range.effect,
                      elasticity = r.effects.range.elasticity, Q = r.effects.Q.effect / 1e9 }
end
report.table(rows, { "field", { "delta", "+-delta", 1, "%.4g" }, { "range", "range [km]", 1e-3, "%+.1f" },
                     { "elasticity", "elasticity", 1, "%+.2f" }, { "Q", "Q [GJ/m2]", 1, "%+.2f" } },
             { title = ("Fig. 7 case, nominal range %.0f km: effects of +-1 %%"):format(sens.nominal.range / 1e3) })
print("wrote " .. plot(sens, { output = "range", png = out .. "/sens_range.png", title = "Fig. 7: effect of +-1 % on the range" }))
print("wrote " .. plot(sens, { output = "Q", png = out .. "/sens_Q.png", title = "Fig. 7: effect of +-1 % on the heat load" }))

local grid = sj.sweep(base, { { "vehicle.K", { 2.5, 2.75, 3, 3.25, 3.5 } }, { "start.V", { 900, 1000, 1100, 1200 } } },
  { outputs = { "range", "Q" } })
print(("map: %d flights, range %.0f to %.0f km"):format(#grid, grid.stats.range.min / 1e3, grid.stats.range.max / 1e3))
print("wrote " .. plot(grid, { kind = "map", output = "range", png = out .. "/sens_map_K_V.png",
  title = "Fig. 7 schedule: range over K and the start speed" }))

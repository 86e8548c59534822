-- Glides with the engine off (the paper's Fig. 5: m = 600 kg, V0 = 1500 m/s,
-- theta0 = 0, H0 = 20 km) for three lift-to-drag ratios: range, skips, time.
-- usage: skipjet run scripts/examples/glide_k.lua [OUTDIR]   (writes OUTDIR/glide_k.png; default ./out)
local sj = require "skipjet"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
sj.mkdir(out)

local rows, trs, labels = {}, {}, {}
for _, K in ipairs { 1.5, 2.5, 3.5 } do
  local tr = sj.simulate(sj.preset("fig5"):with { vehicle = { K = K } })
  local skips = 0
  for _, e in ipairs(tr.events) do
    if e.kind == "apogee" then skips = skips + 1 end
  end
  trs[#trs + 1], labels[#labels + 1] = tr, ("K = %.1f"):format(K)
  local s = tr.summary
  rows[#rows + 1] = { K = K, range = s.range, duration = s.duration, skips = skips, H_max = s.H_max,
                      V_end = s.V_end }
end
report.table(rows, { "K", "range", { "duration", "duration [s]", 1, "%.0f" }, "skips", "H_max",
                     { "V_end", "V at impact [m/s]", 1, "%.0f" } },
             { title = "Glide from 20 km at 1500 m/s, m = 600 kg" })
print("wrote " .. sj.plot(trs, { panels = "L:H", labels = labels, png = out .. "/glide_k.png",
                                title = "Glides from 20 km at 1500 m/s, m = 600 kg" }))

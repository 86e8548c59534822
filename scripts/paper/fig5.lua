-- The paper's Fig. 5: glides with the engine off, m = 600 kg, V0 = 1500 m/s,
-- theta0 = 0, K = 1.5, 2.5, 3.5 (H0 is not given in the paper: 20 km here).
local P = require "paper"
local sj = P.sj
local out = P.args(...)

local trs, labels, key, data = {}, {}, {}, { K = {}, range = {}, duration = {}, apogees = {} }
for _, K in ipairs(P.K) do
  local tr = sj.simulate(sj.preset("fig5"):with { vehicle = { K = K } })
  local skips = 0
  for _, e in ipairs(tr.events) do if e.kind == "apogee" then skips = skips + 1 end end
  trs[#trs + 1] = tr
  labels[#labels + 1] = ("K = %.1f"):format(K)
  local s = tr.summary
  key[#key + 1] = { what = ("K = %.1f: glide range"):format(K), skipjet = s.range / 1e3, unit = "km",
                    note = ("%d skips, %.0f s"):format(skips, s.duration) }
  data.K[#data.K + 1] = K
  data.range[#data.range + 1] = s.range
  data.duration[#data.duration + 1] = s.duration
  data.apogees[#data.apogees + 1] = skips
end
sj.plot(trs, { panels = "L:H", labels = labels, png = out .. "/fig5.png",
               title = "Fig. 5: glides, m = 600 kg, V0 = 1500 m/s, theta0 = 0, H0 = 20 km" })
P.csv(out .. "/fig5.csv", { "K", "range", "duration", "apogees" }, data)
for i, tr in ipairs(trs) do tr:csv(("%s/fig5_K%.1f.csv"):format(out, P.K[i])) end
return P.key("Fig. 5", key)

-- The paper's Figs. 2 and 3: boost trajectories from the ground with the
-- solid booster alone (1) and the booster followed by the ramjet (2); the
-- altitude over range, and the speed over altitude, to the apogee.
local P = require "paper"
local sj = P.sj
local out = P.args(...)

-- 1000 kg at launch, 60 deg; solid: 400 kg of booster fuel; hybrid: 200 kg
-- for the booster and 100 kg for the ramjet (more ramjet fuel is burnt on a
-- ballistic arc far above the Isp table: see share/doc/paper.md).
-- No lift during the boost and the coast (K = 0: the boost is a gravity turn).
local base = sj.scenario { name = "boost", mode = "glide",
  vehicle = { mass = 1000, fuel = 0, K = 0 }, output = { dt = 0.2 }, stop = { theta_max = 90 } }
local cases = {
  { "(1) solid booster", base:with { boost = { kind = "solid", fuel = 400, theta0 = 60 } } },
  { "(2) booster + ramjet", base:with { boost = { kind = "hybrid", fuel = 200, ramjet_fuel = 100, theta0 = 60 } } },
}
local series, key = {}, {}
for i, c in ipairs(cases) do
  local tr = sj.simulate(c[2])
  local s = tr.summary
  local t_apo = s.boost_end.t -- the coast to the first apogee after the boost, if there is one
  for _, e in ipairs(tr.events) do
    if e.kind == "apogee" then t_apo = e.t; break end
  end
  local cols = P.columns(tr, { "t", "L", "H", "V", "theta", "m", "engine" }, nil, t_apo)
  series[i] = cols
  P.csv(("%s/fig2_3_%s.csv"):format(out, i == 1 and "solid" or "hybrid"), { "t", "L", "H", "V", "theta", "m", "engine" }, cols)
  local apo_H = 0
  for _, h in ipairs(cols.H) do apo_H = math.max(apo_H, h) end
  key[#key + 1] = { what = c[1] .. ": speed at engine shutdown", skipjet = s.boost_end.V, unit = "m/s" }
  key[#key + 1] = { what = c[1] .. ": altitude at engine shutdown", skipjet = s.boost_end.H / 1e3, unit = "km" }
  key[#key + 1] = { what = c[1] .. ": apogee", skipjet = apo_H / 1e3, unit = "km" }
end
local labels = { cases[1][1], cases[2][1] }
sj.plot(series, { panels = "L:H", labels = labels, png = out .. "/fig2.png",
                  title = "Fig. 2: boost from 1000 kg at 60 deg: solid 400 kg; booster 200 kg + ramjet 100 kg" })
sj.plot(series, { panels = "H:V", labels = labels, engine = false, png = out .. "/fig3.png",
                  title = "Fig. 3: speed against altitude during the boost and the coast to the apogee" })
return P.key("Figs. 2-3", key)

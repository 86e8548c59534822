-- The paper's Fig. 6: constant-parameter cruise range (descent included)
-- against velocity at H = 20 km for K = 1.5, 2.5, 3.5, from 600 kg with
-- 360 kg (a: 36 % of the launch mass) or 480 kg (b: 48 %) of marching fuel.
local P = require "paper"
local sj = P.sj
local sweep = require "skipjet.sweep"
local out, quick = P.args(...)

local speeds = {}
for V = 500, 2500, quick and 500 or 100 do speeds[#speeds + 1] = V end
local key, all = {}, {}
for _, case in ipairs { { "a", 360, 0.76 }, { "b", 480, 0.88 } } do
  local tag, fuel = case[1], case[2]
  local base = sj.preset("fig6"):with { vehicle = { fuel = fuel }, output = { dt = 0 } }
  local rows = sweep(base, { { "vehicle.K", P.K }, { "start.V", speeds } })
  for _, r in ipairs(rows) do
    r.K = r["vehicle.K"]; r.V = r["start.V"]; r.case = tag
    all[#all + 1] = r
  end
  sj.plot(rows, { panels = "V:range", group = "K", style = "linespoints", png = ("%s/fig6%s.png"):format(out, tag),
                  title = ("Fig. 6%s: cruise at H = 20 km, 600 kg with %d kg of fuel (m_f = %.2f m_0)"):format(tag, fuel, case[3]) })
  for _, K in ipairs(P.K) do
    local best
    for _, r in ipairs(rows) do
      if r.K == K and (not best or r.range > best.range) then best = r end
    end
    local paper = (tag == "b" and K == 3.5) and 12000 or nil
    key[#key + 1] = { what = ("6%s K = %.1f: longest cruise range"):format(tag, K), paper = paper,
                      skipjet = best.range / 1e3, unit = "km", note = ("at %d m/s"):format(best.V) }
    key[#key + 1] = { what = ("6%s K = %.1f: best speed"):format(tag, K), paper = "1500-2000",
                      skipjet = best.V, unit = "m/s" }
    if tag == "b" and K == 3.5 then
      key[#key + 1] = { what = "6b K = 3.5: descent share of the basic segment", paper = "3-6 %",
                        skipjet = 100 * best.range_descent / best.range_basic, unit = "%" }
    end
  end
end
local cols = { "case", "K", "V", "range", "range_basic", "range_descent", "duration", "Q", "tau_max", "fuel_used" }
local data = {}
for _, c in ipairs(cols) do data[c] = {} end
for _, r in ipairs(all) do for _, c in ipairs(cols) do data[c][#data[c] + 1] = r[c] end end
P.csv(out .. "/fig6.csv", cols, data)
return P.key("Fig. 6", key)

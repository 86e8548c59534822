-- The paper's Fig. 9: optimised skip-flight range against the initial
-- velocity for K = 1.5, 2.5, 3.5 from H0 = 20 km, theta0 = 0, 600 kg with
-- 360 kg (a) or 480 kg (b) of fuel: each point is an engine schedule
-- optimised for range (sj.optimize, the default method). The paper gives no
-- number of burns for Fig. 9; 8 burns (16 parameters) reach longer ranges
-- within the budget than 15 do (share/doc/paper.md).
local P = require "paper"
local sj = P.sj
local out, quick = P.args(...)

local speeds = quick and { 1000, 2000 } or { 500, 1000, 1500, 2000, 2500 }
local Ks = quick and { 1.5, 3.5 } or P.K
local opts = { burns = quick and 6 or 8, evals = quick and 150 or 4000, seed = 1 }
local data = { case = {}, K = {}, V = {}, range = {}, range_descent = {}, duration = {}, burns = {},
               burn_time = {}, Q = {}, mean_speed = {}, evals = {} }
local key, rows = {}, { a = {}, b = {} }
local t0 = os.time()
for _, case in ipairs { { "a", 360 }, { "b", 480 } } do
  local tag, fuel = case[1], case[2]
  for _, K in ipairs(Ks) do
    for _, V in ipairs(speeds) do
      local sc = sj.preset("fig7"):with { name = ("fig9%s K%.1f V%d"):format(tag, K, V),
        vehicle = { K = K, fuel = fuel }, start = { V = V } }
      local r = sj.optimize(sc, opts)
      local s = r.summary
      local row = { case = tag, K = K, V = V, range = s.range, range_descent = s.range_descent,
                    duration = s.duration, burns = s.burns, burn_time = s.burn_time, Q = s.Q,
                    mean_speed = s.mean_speed, evals = r.evals }
      for k, v in pairs(row) do data[k][#data[k] + 1] = v end
      rows[tag][#rows[tag] + 1] = row
    end
  end
  sj.plot(rows[tag], { panels = "V:range", group = "K", style = "linespoints", png = ("%s/fig9%s.png"):format(out, tag),
    title = ("Fig. 9%s: optimised skip flight from 20 km, 600 kg with %d kg of fuel"):format(tag, fuel) })
  for _, K in ipairs(Ks) do
    local best
    for _, r in ipairs(rows[tag]) do if r.K == K and (not best or r.range > best.range) then best = r end end
    key[#key + 1] = { what = ("9%s K = %.1f: longest optimised skip range"):format(tag, K),
                      paper = (tag == "b" and K == 3.5) and 11000 or nil, skipjet = best.range / 1e3, unit = "km",
                      note = ("at V0 = %d m/s, mean speed %.0f m/s"):format(best.V, best.mean_speed) }
  end
end
P.csv(out .. "/fig9.csv", { "case", "K", "V", "range", "range_descent", "duration", "burns", "burn_time", "Q",
                            "mean_speed", "evals" }, data)
local ms = {}
for _, r in ipairs(rows.a) do if r.K == Ks[#Ks] then ms[#ms + 1] = r.mean_speed end end
local lo, hi = math.huge, 0
for _, v in ipairs(ms) do lo = math.min(lo, v); hi = math.max(hi, v) end
key[#key + 1] = { what = ("9a K = %.1f: mean speed over V0 (low)"):format(Ks[#Ks]), paper = 1500, skipjet = lo, unit = "m/s" }
key[#key + 1] = { what = ("9a K = %.1f: mean speed over V0 (high)"):format(Ks[#Ks]), paper = 1500, skipjet = hi, unit = "m/s" }
key[#key + 1] = { what = "wall time of the sweep", skipjet = os.time() - t0, unit = "s" }
return P.key("Fig. 9", key)

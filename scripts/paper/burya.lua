-- The paper's Burya check: the Burya cruise missile's marching stage
-- (33 520 kg, 27 200 kg of kerosene, M 3.1-3.2 at 17.5-25.5 km) through the
-- constant-parameter cruise model with K = 3.5, against 6500 km flown and
-- 8000 km planned; also at the band's ends, 17.5 and 25.5 km.
local P = require "paper"
local sj = P.sj
local out = P.args(...)

local base = sj.preset("burya")
local data = { H = {}, M = {}, V = {}, range = {}, range_descent = {}, tau_max = {} }
local key = {}
local mid
for _, H in ipairs { 17500, 21500, 25500 } do
  for _, M in ipairs { 3.1, 3.2 } do
    local V = M * sj.atmosphere(H).a
    local tr = sj.simulate(base:with { start = { H = H, V = V }, output = { dt = 10 } })
    local s = tr.summary
    data.H[#data.H + 1] = H; data.M[#data.M + 1] = M; data.V[#data.V + 1] = V
    data.range[#data.range + 1] = s.range; data.range_descent[#data.range_descent + 1] = s.range_descent
    data.tau_max[#data.tau_max + 1] = s.tau_max
    if H == 21500 and M == 3.1 then mid = tr end
  end
end
local preset = sj.simulate(base)
P.csv(out .. "/burya.csv", { "H", "M", "V", "range", "range_descent", "tau_max" }, data)
sj.plot(preset, { panels = { "t:H", "t:m" }, png = out .. "/burya.png",
                  title = "Burya marching stage in the cruise model (K = 3.5, M 3.15 at 21.5 km)" })
local lo, hi = math.huge, 0
for _, r in ipairs(data.range) do lo = math.min(lo, r); hi = math.max(hi, r) end
key[#key + 1] = { what = "Burya: cruise range at 21.5 km, M 3.15 (preset)", paper = 6500,
                  skipjet = preset.summary.range / 1e3, unit = "km", note = "flown 6500, planned 8000" }
key[#key + 1] = { what = "Burya: against the planned range", paper = 8000, skipjet = preset.summary.range / 1e3, unit = "km" }
key[#key + 1] = { what = "Burya: range over H 17.5-25.5 km, M 3.1-3.2 (low)", skipjet = lo / 1e3, unit = "km" }
key[#key + 1] = { what = "Burya: range over H 17.5-25.5 km, M 3.1-3.2 (high)", skipjet = hi / 1e3, unit = "km" }
key[#key + 1] = { what = "Burya: throttle needed at the start", skipjet = preset.summary.tau_max, unit = "" }
return P.key("Burya", key)

-- The paper's Fig. 4: speed and altitude at the end of the boost against
-- the fuel used for it (fraction of the 1000 kg launch mass), for the
-- solid booster at 60-90 deg and the booster + ramjet at 50-70 deg; and the
-- fraction that reaches 2000 m/s (paper: > 70 % solid, < 40 % hybrid).
local P = require "paper"
local sj = P.sj
local out, quick = P.args(...)

local base = sj.scenario { name = "boost", mode = "glide", vehicle = { mass = 1000, fuel = 0, K = 0 },
                           output = { dt = 0 }, stop = { theta_max = 90 } }
local fractions = {}
for f = 0.1, 0.901, quick and 0.2 or 0.05 do fractions[#fractions + 1] = f end
-- hybrid: the boost fuel split evenly between the booster and the ramjet
local cases = {}
for _, th in ipairs { 60, 70, 80, 90 } do cases[#cases + 1] = { "solid", th } end
for _, th in ipairs { 50, 60, 70 } do cases[#cases + 1] = { "hybrid", th } end
local data = { case = {}, theta0 = {}, m_b = {}, V = {}, H = {} }
local need = { solid = math.huge, hybrid = math.huge }
local need_at = {}
local lost = {} -- the first boost fuel fraction whose flight hit the ground during the boost
for _, c in ipairs(cases) do
  local kind, th = c[1], c[2]
  local fs, vs = {}, {}
  for _, f in ipairs(fractions) do
    local fuel = 1000 * f
    local b = kind == "solid" and { kind = "solid", fuel = fuel - 1e-6, theta0 = th }
      or { kind = "hybrid", fuel = fuel / 2, ramjet_fuel = fuel / 2 - 1e-6, theta0 = th }
    local ok, tr = pcall(sj.simulate, base:with { boost = b })
    if not (ok and tr.summary.boost_end) then
      -- no end of boost: the flight came down first; a curve stops here
      local label = ("%s %d deg"):format(kind, th)
      if not lost[label] and #fs > 0 then lost[label] = f end
    elseif lost[("%s %d deg"):format(kind, th)] then
      lost[("%s %d deg"):format(kind, th)] = nil -- it went on after a gap: not a stop
    end
    if ok and tr.summary.boost_end then
      local be = tr.summary.boost_end
      local label = ("%s %d deg"):format(kind, th)
      data.case[#data.case + 1] = label
      data.theta0[#data.theta0 + 1] = th
      data.m_b[#data.m_b + 1] = f
      data.V[#data.V + 1] = be.V
      data.H[#data.H + 1] = be.H
      fs[#fs + 1] = f
      vs[#vs + 1] = be.V
    end
  end
  local f2000 = P.crossing(fs, vs, 2000)
  if f2000 and f2000 < need[kind] then need[kind], need_at[kind] = f2000, th end
end
P.csv(out .. "/fig4.csv", { "case", "theta0", "m_b", "V", "H" }, data)
local rows = {}
for i = 1, #data.case do
  -- a curve that stops because the flight hit the ground says so
  local case = data.case[i]
  if lost[case] then case = ("%s (ground from %.0f %%)"):format(case, 100 * lost[case]) end
  rows[i] = { case = case, fuel = 100 * data.m_b[i], V = data.V[i], H = data.H[i] }
end
sj.plot(rows, { panels = { "fuel:V", "fuel:H" }, group = "case", style = "linespoints", png = out .. "/fig4.png",
                refs = { { "V", 2000, "2000 m/s" } }, xlabel = "boost fuel m_b [% of the 1000 kg launch mass]",
                title = "Fig. 4: end of the boost against the boost fuel (\"ground\": the flight hits it first)" })
return P.key("Fig. 4", {
  { what = "solid: boost fuel fraction for 2000 m/s", paper = "> 70 %", skipjet = 100 * need.solid, unit = "%",
    note = need_at.solid and ("best at theta0 = %d deg"):format(need_at.solid) },
  { what = "hybrid: boost fuel fraction for 2000 m/s", paper = "< 40 %", skipjet = 100 * need.hybrid, unit = "%",
    note = need_at.hybrid and ("best at theta0 = %d deg, booster:ramjet 1:1"):format(need_at.hybrid) },
})

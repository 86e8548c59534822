-- The paper's Fig. 7 case (the default scenario): skip flight from
-- H0 = 20 km, V0 = 1000 m/s, theta0 = 0, m0 = 600 kg with 360 kg of
-- ramjet fuel (36 % of the 1000 kg launch mass), K = 3.5, with a fixed
-- engine schedule of 15 burns, on for 85 s every 280 s from t = 0.
-- sj.optimize() finds better schedules (scripts/paper/fig7.lua).
local schedule = {}
for i = 0, 14 do schedule[#schedule + 1] = {280 * i, 280 * i + 85} end
return {
  name = "fig7",
  mode = "skip",
  vehicle = { mass = 600, fuel = 360, diameter = 0.5, cx = 0.3, K = 3.5 },
  engine = { isp = "table", interp = "cubic", envelope = "extrapolate" },
  start = { H = 20000, V = 1000, theta = 0 },
  schedule = schedule,
  integrator = { method = "dopri5", rtol = 1e-8, atol = 1e-8 },
  output = { dt = 1 },
}

-- skipjet's side of bench/scipy_fig7.py: the Fig. 7 preset's parameters,
-- its reference range (DOP853 at rtol 1e-12), and the CPU time of the
-- default call sj.simulate(sj.preset("fig7")) over arg[1] seconds
-- (default 0.3). key=value lines.
local sj = require "skipjet"

local budget = tonumber(arg and arg[1]) or 0.3
local sc = sj.preset("fig7")
local v, e, s = sc.vehicle, sc.engine, sc.start
print(("params mass=%.17g fuel=%.17g diameter=%.17g cx=%.17g K=%.17g alpha=%.17g L0=%.17g capture=%.17g " ..
  "H0=%.17g V0=%.17g theta0=%.17g interp=%s envelope=%s isp=%s"):format(v.mass, v.fuel, v.diameter, v.cx, v.K,
  e.alpha, e.L0, e.capture, s.H, s.V, s.theta, e.interp, e.envelope, e.isp))
local burns = {}
for i, b in ipairs(sc.schedule) do burns[i] = ("%.17g:%.17g"):format(b[1], b[2]) end
print("schedule " .. table.concat(burns, ","))
local ref = sj.simulate(sc:with { output = { dt = 0 }, integrator = { method = "dop853", rtol = 1e-12, atol = 1e-12 } })
print(("reference range_m=%.6f"):format(ref.summary.range))

local n, t0, range = 0, os.clock(), 0
repeat
  range = sj.simulate(sc).summary.range
  n = n + 1
until os.clock() - t0 >= budget
print(("default us_per_call=%.3f range_m=%.6f"):format((os.clock() - t0) / n * 1e6, range))

-- Benchmark of the Lua binding (run by scripts/bench): the Fig. 7 case
-- through sj.simulate against the same runs in a C loop, and reading a
-- 40 000-row column from Lua. Prints key=value lines.
local sj = require "skipjet"

local function now() return os.clock() end

local function per_call(fn, budget)
  local n, t0 = 0, now()
  repeat
    fn()
    n = n + 1
  until now() - t0 >= budget
  return (now() - t0) / n * 1e6, n
end

-- CPU time on both sides (os.clock and the process CPU clock), alternated
-- and the best of five kept, so other load on the machine cancels out
for _, tol in ipairs { 1e-6, 1e-8 } do
  local sc = sj.preset("fig7"):with { output = { dt = 0 }, integrator = { rtol = tol, atol = tol } }
  local c_us, lua_us = math.huge, math.huge
  for _ = 1, 5 do
    c_us = math.min(c_us, (sj._time_core(sc, 0.3)))
    lua_us = math.min(lua_us, (per_call(function() return sj.simulate(sc).summary.range end, 0.3)))
  end
  print(("case=fig7_skip via=lua method=\"dopri5 rtol=%g\" us_per_traj=%.1f traj_per_s=%.0f c_us_per_traj=%.1f overhead_pct=%.2f")
    :format(tol, lua_us, 1e6 / lua_us, c_us, 100 * (lua_us - c_us) / c_us))
end

-- a long trajectory: 0.1 s rows
local tr = sj.simulate(sj.preset("fig7"):with { output = { dt = 0.1 } })
local H = tr:column("H")
local n = #H
local reps, t0, sum = 0, now(), 0
repeat
  for i = 1, n do sum = sum + H[i] end
  reps = reps + 1
until now() - t0 >= 0.5
local ms = (now() - t0) / reps * 1e3
local t1 = now()
local copy = H:table()
local ms_copy = (now() - t1) * 1e3
print(("case=column_read rows=%d ms_per_column_read=%.2f ms_per_column_copy=%.2f check=%d"):format(
  n, ms, ms_copy, #copy))

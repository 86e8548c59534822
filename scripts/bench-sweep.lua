-- scripts/bench sweep, in-process part: the batch engine's overhead per
-- flight (CPU time of sj.batch on one thread against sj_simulate in a C
-- loop, both without trajectory rows) as key=value lines.
local sj = require "skipjet"
local base = sj.preset("fig7"):with { output = { dt = 0 } }
local n = tonumber(arg and arg[1]) or 2000
-- the core alone: microseconds of CPU per flight, the same scenario
local core_us = sj._time_core(base, 2.0)
local t0 = os.clock()
local res = sj.batch({ base = base, montecarlo = { samples = n, seed = 1,
                        dispersions = { ["vehicle.K"] = { "normal", 0 } } }, outputs = { "range" } },
                     { threads = 1, keep = 0, progress = false })
local batch_us = (os.clock() - t0) / n * 1e6
print(("bench=sweep case=engine_overhead scenario=fig7 points=%d core_us_per_flight=%.1f batch_us_per_point=%.1f overhead_pct=%.2f target_pct=5")
  :format(res.n, core_us, batch_us, (batch_us - core_us) / core_us * 100))

-- A skip flight with a hand-written engine schedule: the Fig. 7 vehicle
-- with 12 burns of 100 s every 300 s; the summary and the engine events.
-- usage: skipjet run scripts/examples/skip_schedule.lua [OUTDIR]   (writes skip_schedule.png; default ./out)
local sj = require "skipjet"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
sj.mkdir(out)

local schedule = {}
for i = 0, 11 do schedule[#schedule + 1] = { 300 * i, 300 * i + 100 } end
local tr = sj.simulate(sj.preset("fig7"):with { name = "hand schedule", schedule = schedule })
report.summary(tr)
print()
print("   t [s]  event         H [km]  V [m/s]  m [kg]")
for _, e in ipairs(tr.events) do
  if e.kind == "engine_on" or e.kind == "engine_off" or e.kind == "fuel_out" or e.kind == "impact" then
    print(("%8.1f  %-12s %7.2f  %7.1f  %6.1f"):format(e.t, e.kind, e.H / 1e3, e.V, e.m))
  end
end
print("wrote " .. sj.plot(tr, { panels = { "t:H", "t:V", "t:theta" }, png = out .. "/skip_schedule.png",
                               title = "Skip flight with 12 burns of 100 s every 300 s" }))

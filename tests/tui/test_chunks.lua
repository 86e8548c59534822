-- The TUI's Lua chunks (src/tui/tui_model.lua and tui_optim.lua) in a
-- stock lua5.4 with skipjet.so: the editor's rows and operations, their
-- messages, independence from globals, and the optimiser's runner.
-- usage: lua5.4 tests/tui/test_chunks.lua BUILD/src/lua SRC_ROOT
package.path = (arg[0]:match("^(.*)/") or ".") .. "/../lua/?.lua;" .. package.path
local T = require "tap"
if os.getenv("SKIPJET_SANITIZED") == "1" then
  T.skip("the TUI's chunks in a stock lua5.4", "sanitizer build")
  T.done()
end
package.cpath = arg[1] .. "/?.so;" .. package.cpath
local src = arg[2] .. "/src/tui/"
local sj = require "skipjet"
local M = assert(loadfile(src .. "tui_model.lua"))(sj)

local fig7 = sj.preset("fig7")
local rows = M.rows(fig7, fig7)
local by = {}
local nburn, nfield = 0, 0
for _, r in ipairs(rows) do
  if r.kind == "burn" then nburn = nburn + 1 end
  if r.kind == "field" then nfield = nfield + 1; by[r.path] = r end
end
T.ok(nburn == #fig7.schedule, "a row per burn: " .. nburn)
T.ok(by["vehicle.K"] and by["vehicle.K"].value == "3.5" and by["vehicle.mass"].unit == "kg",
  "field rows show value and unit")
T.ok(by["boost.kind"] and by["boost.kind"].value == "none" and not by["boost.fuel"],
  "without a boost only boost.kind = none is shown")
local modified = 0
for _, r in ipairs(rows) do if r.modified then modified = modified + 1 end end
T.ok(modified == 0, "nothing is modified against itself")

local a = M.nudge(fig7, { path = "vehicle.K", dir = 1 })
T.ok(a.vehicle.K == 3.6, "nudge K: 3.5 -> " .. a.vehicle.K)
local changed = {}
for _, r in ipairs(M.rows(a, fig7)) do if r.modified then changed[#changed + 1] = r.path end end
T.ok(#changed == 1 and changed[1] == "vehicle.K", "only K is modified: " .. table.concat(changed, ","))
T.ok(M.edit(fig7, { path = "vehicle.K", text = " 2*1.25 " }).vehicle.K == 2.5, "edit takes a Lua expression")
T.ok(M.edit(fig7, { path = "vehicle.mass", text = "sqrt(360000)" }).vehicle.mass == 600, "edit: sqrt works")
T.raises(function() M.edit(fig7, { path = "vehicle.K", text = "-1" }) end, "vehicle.K: must be >= 0",
  "a bad value raises the binding's message")
T.raises(function() M.edit(fig7, { path = "vehicle.K", text = "abc" }) end,
  'vehicle.K: expected a number (got "abc")', "text that is no number is refused")
T.ok(M.cycle(fig7, { path = "mode", dir = 1 }).mode ~= "skip", "cycle changes an enum")
T.ok(M.default(a, { path = "vehicle.K" }).vehicle.K == 3.5, "default restores the default")
local b = M.burn_add(fig7, { burn = 1 })
T.ok(#b.schedule == #fig7.schedule + 1 and b.schedule[2][1] > fig7.schedule[1][2]
  and b.schedule[2][2] < fig7.schedule[2][1], "burn_add puts a burn into the gap after burn 1")
T.ok(#M.burn_del(fig7, { burn = 1 }).schedule == #fig7.schedule - 1, "burn_del removes one")
T.ok(M.nudge(fig7, { path = "schedule", burn = 1, col = 1, dir = 1 }).schedule[1][2] == fig7.schedule[1][2] + 1,
  "nudge a burn's off time by 1 s")
T.ok(M.edit_text(fig7, { path = "vehicle.K" }) == "3.5", "edit text of K")
-- a burn's throttle survives the editor's burn operations
local thr = fig7:with { schedule = { { 0, 40, throttle = 0.6 }, { 100, 130 } } }
local function thr1(sc) return sc.schedule[1].throttle end
T.ok(thr1(M.edit(thr, { path = "schedule", text = "5, 45", burn = 1, col = 0 })) == 0.6,
  "editing a burn's on and off keeps its throttle")
T.ok(thr1(M.edit(thr, { path = "schedule", text = "5", burn = 1, col = 0 })) == 0.6, "editing its on time keeps it")
T.ok(thr1(M.nudge(thr, { path = "schedule", burn = 1, col = 1, dir = 1 })) == 0.6, "nudging its off time keeps it")
T.ok(thr1(M.burn_shift(thr, { burn = 1, dir = 1 })) == 0.6, "shifting the burn keeps it")
local added = M.burn_add(thr, { burn = 1 })
T.ok(thr1(M.burn_del(thr, { burn = 2 })) == 0.6 and thr1(added) == 0.6 and added.schedule[2].throttle == nil,
  "deleting or adding another burn keeps it (a new burn is full throttle)")
local sc, source = M.accept({ vehicle = { K = 3 } })
T.ok(sc.vehicle.K == 3 and source == tostring(sc), "accept validates a table and gives its source")
T.raises(function() M.accept(5) end, "scenario: expected a scenario (got number)", "accept refuses a number")

-- the helpers keep what they need: a console user may remove globals
local saved = {}
for _, k in ipairs { "tostring", "tonumber", "type", "pairs", "ipairs", "error", "pcall", "load", "string",
  "math", "table", "setmetatable", "require" } do
  saved[k] = _G[k]; _G[k] = nil
end
local ok, r = saved.pcall(M.nudge, fig7, { path = "vehicle.K", dir = -1 })
local ok2, r2 = saved.pcall(M.rows, fig7, fig7)
local ok3, r3 = saved.pcall(M.edit, fig7, { path = "vehicle.K", text = "pi" })
for k, v in saved.pairs(saved) do _G[k] = v end
T.ok(ok and r.vehicle.K == 3.4, "nudge with the globals gone: " .. tostring(ok and r.vehicle.K or r))
T.ok(ok2 and #r2 == #rows, "rows with the globals gone: " .. tostring(ok2 or r2))
T.ok(ok3 and math.abs(r3.vehicle.K - math.pi) < 1e-12, "expressions with the globals gone: " .. tostring(ok3 or r3))

-- numbers as typed
T.raises(function() M.edit(fig7, { path = "vehicle.K", text = "3,5" }) end,
  [[vehicle.K: one number expected (got "3,5"; the decimal separator is '.')]], "a decimal comma is refused")
T.raises(function() M.edit(fig7, { path = "vehicle.K", text = "1, 2" }) end,
  [[vehicle.K: one number expected (got "1, 2")]], "two numbers for one field are refused")
T.ok(M.edit(fig7, { path = "vehicle.K", text = "math.pi" }).vehicle.K == math.pi, "math.pi works as pi does")
T.raises(function() M.edit(fig7, { path = "vehicle.K", text = "(function() while true do end end)()" }) end,
  'vehicle.K: expected a number', "an endless expression is stopped by its budget")
T.raises(function() M.edit(fig7, { path = "vehicle.K", text = "#('x'):rep(1e9)" }) end,
  'vehicle.K: expected a number', "no strings in expressions (no string methods in reach)")
local function burn1(text) return M.edit(fig7, { path = "schedule", text = text, burn = 1, col = 0 }).schedule[1] end
T.ok(burn1("150, 200")[1] == 150 and burn1("150, 200")[2] == 200, "a burn takes \"on, off\"")
T.ok(burn1("150 200")[1] == 150 and burn1("150 200")[2] == 200, "a burn takes \"on off\"")
T.ok(burn1("10")[1] == 10 and burn1("10")[2] == fig7.schedule[1][2], "one number sets the selected time")

-- the optimiser's options: the inside of a table constructor
local options = assert(loadfile(src .. "tui_options.lua"))()
local o = options('burns = 3, method = "adaptive", constraints = { theta_max_basic = 10, theta_min_basic = -10 }')
T.ok(o.burns == 3 and o.method == "adaptive" and o.constraints.theta_min_basic == -10, "options with a table")
T.raises(function() options("burns=") end, "optimiser options:1:", "a syntax error names the options, not a chunk")
T.raises(function() options("x = (function() while true do end end)()") end, "take too long",
  "an endless option is stopped by its budget")
T.raises(function() options("x = os.exit()") end, "optimiser options:1:", "no globals in reach")

-- the optimiser's runner: progress with the scenario of each new best
local run = assert(loadfile(src .. "tui_optim.lua"))
local calls, bests, last = 0, 0, nil
local best, range, evals = run(tostring(fig7), 'burns=3, evals=300, seed=1, method="adaptive"', options,
  function(p, b)
    calls = calls + 1
    if b then
      bests = bests + 1
      last = { range = p.range, sc = b }
    end
    return true
  end)
T.ok(getmetatable(best) == getmetatable(fig7) and #best.schedule == 3, "the runner returns the best scenario")
T.ok(type(range) == "number" and range > 0 and math.abs(range - sj.simulate(best).summary.range) < 1e-6,
  ("the range it returns is the best scenario's (%.1f km)"):format((range or 0) / 1e3))
T.ok(evals and evals > 0 and evals <= 350 and calls > 0, ("evaluations %s, progress calls %d"):format(evals, calls))
T.ok(bests >= 1 and #last.sc.schedule == 3 and last.sc.vehicle.K == fig7.vehicle.K,
  ("a new best comes with its scenario (%d of %d calls)"):format(bests, calls))
T.ok(last and math.abs(sj.simulate(last.sc).summary.range - last.range) <= 1e-6 * last.range,
  "the best scenario flies the range the progress reports")
local stops = 0
run(tostring(fig7), "burns=3, evals=100000, seed=1", options, function() stops = stops + 1; return false end)
T.ok(stops == 1, "returning false stops the run at the first progress call")
local ok5, err5 = pcall(run, tostring(fig7), 'burns=3, method="nope"', options, function() return true end)
T.ok(not ok5 and err5:find("^optimize: opts.method") ~= nil, "sj.optimize's message without a chunk position: " .. tostring(err5))
-- a multi-objective run: its front so far at the progress calls, then the result's
if pcall(sj.optimize, fig7, { method = "pagmo:cmaes", evals = 10 }) then
  local mo = 'burns=3, evals=800, seed=1, method="pagmo:nsga2", objectives={"range", "Q"}'
  local lives, lastf = 0, nil
  local _, _, _, final = run(tostring(fig7), mo, options, function(_, _, f)
    if f then lives, lastf = lives + 1, f end
    return true
  end)
  local function is_sorted(f)
    for i = 2, #f do if f[i].v[1] < f[i - 1].v[1] then return false end end
    return true
  end
  T.ok(lives > 0 and #lastf >= 1 and not lastf.final and lastf.names[1] == "range" and lastf.names[2] == "Q"
    and lastf.maximise[1] == true and lastf.maximise[2] == false and is_sorted(lastf),
    ("the live front comes with the progress, named and sorted by range (%d calls, %d points)"):format(lives,
      lastf and #lastf or 0))
  local s1 = lastf and sj.simulate(fig7:with { schedule = lastf[1].schedule }).summary
  T.ok(s1 and s1.range == lastf[1].v[1] and s1.Q == lastf[1].v[2], "a live point's values are its schedule's flight")
  local r = sj.optimize(fig7, options(mo))
  local same = final and final.final and #final == #r.front.points
  for i = 1, same and #final or 0 do
    same = same and final[i].v[1] == r.front.points[i].values.range and final[i].v[2] == r.front.points[i].values.Q
  end
  T.ok(same, ("the final front is sj.optimize's r.front for the same options (%d points)"):format(final and #final or 0))
else
  T.skip("the live front", "built without pagmo")
  T.skip("a live point's values", "built without pagmo")
  T.skip("the final front", "built without pagmo")
end
-- the Monte Carlo's settings (m) and the plan they stand for
local MC = assert(loadfile(src .. "tui_montecarlo.lua"))()
local d = MC.parse(MC.text)
T.ok(d.mass == 0.01 and d.cx == 0.05 and d.K == 0.05 and d.isp == 0.03 and d.V0 == 0.01 and d.dist == "normal"
  and d.samples == 500 and d.seed == 1, "the Monte Carlo's defaults: " .. MC.text)
for _, bad in ipairs { { "K=-0.05", "K = -0.05: a fraction" }, { "cx=0.6", "cx = 0.6: a fraction" },
                      { "mass=0/0", "nan: a fraction" }, { "K=0.1, samples=1.5", "samples = 1.5: an integer" },
                      { "K=0.1, samples=100001", "samples = 100001: an integer" },
                      { 'K=0.1, dist="beta"', "dist = beta" }, { "Kk=0.1", "unknown setting Kk" },
                      { "seed=2", "every dispersion is 0" }, { "K=", "montecarlo settings:1:" },
                      { "K=(function() while true do end end)()", "take too long" } } do
  T.raises(function() MC.parse(bad[1]) end, bad[2], "refused: " .. bad[1])
end
local plan = MC.plan(tostring(fig7), MC.parse('K=0.05, isp=0.03, dist="uniform", samples=7, seed=9'))
local dk, di = plan.montecarlo.dispersions["vehicle.K"], plan.montecarlo.dispersions["engine.isp_scale"]
T.ok(plan.montecarlo.samples == 7 and plan.montecarlo.seed == 9 and dk[1] == "uniform" and dk[2] == -0.05
  and dk[3] == 0.05 and dk.relative and di[3] == 0.03 and not plan.montecarlo.dispersions["vehicle.mass"],
  "uniform half-widths as relative bounds, fields at 0 left out")
local res = sj.batch(plan)
T.ok(res.n == 7 and res.stats.range.n == 7 and res.stats.range.min < res.stats.range.max,
  "the plan flies with sj.batch")
T.done()

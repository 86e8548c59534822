-- The C module skipjet.so in a stock lua5.4: the same API as the program.
-- usage: lua5.4 tests/lua/test_module.lua BUILD/src/lua
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
if os.getenv("SKIPJET_SANITIZED") == "1" then
  -- a sanitized module cannot load into an unsanitized interpreter
  T.skip("stock lua5.4 loads skipjet.so", "sanitizer build")
  T.done()
end
package.cpath = arg[1] .. "/?.so;" .. package.cpath
local ok, sj = pcall(require, "skipjet")
T.ok(ok and type(sj) == "table", "require 'skipjet' from stock lua5.4: " .. tostring(ok and _VERSION or sj))
if not ok then T.done() end
T.ok(package.loaded.skipjet == sj and sj.version, "module version " .. tostring(sj.version))
for _, fn in ipairs { "atmosphere", "gravity", "isp", "scenario", "simulate", "load", "preset", "fields", "columns" } do
  T.ok(type(sj[fn]) == "function", "sj." .. fn)
end
local tr = sj.simulate(sj.preset("fig7"))
T.ok(tr.summary.end_reason == "ground" and tr.summary.burns == 13, ("fig7 from the module: %.1f km"):format(tr.summary.range / 1e3))
T.ok(#tr:column("V") == #tr, "columns work")
T.ok(require("skipjet.sweep") ~= nil and sj.report ~= nil, "the Lua library is found from the module")
T.ok(not pcall(sj.scenario, { vehicle = { mass = -5 } }), "validation raises")
local _, msg = pcall(sj.scenario, { vehicle = { Kk = 1 } })
T.ok(tostring(msg):find("vehicle.Kk: unknown field (did you mean K?)", 1, true), "same messages: " .. tostring(msg))
T.done()

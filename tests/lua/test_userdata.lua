-- The binding's userdata cannot be misused from Lua, even by trusted code
-- with the debug library: every metatable is hidden behind __metatable,
-- every method checks its argument's type, and a trajectory whose __gc was
-- called by hand is empty (its columns with it), not freed memory.
-- usage: skipjet run tests/lua/test_userdata.lua
local T = require "tap"
local sj = require "skipjet"

local tr = sj.simulate(sj.preset("fig5"):with { stop = { t_max = 50 } })
local col = tr:column("V")
T.ok(getmetatable(tr) == "skipjet.Trajectory" and getmetatable(col) == "skipjet.Column",
  "getmetatable gives the type's name, not the metatable")
T.ok(not pcall(setmetatable, tr, {}), "setmetatable refuses a trajectory")

local mt, cmt = debug.getmetatable(tr), debug.getmetatable(col)
for name, fn in pairs { ["Trajectory.__index"] = mt.__index, ["Trajectory.__len"] = mt.__len,
  ["Trajectory.__gc"] = mt.__gc, ["Trajectory.__tostring"] = mt.__tostring, ["Column.__index"] = cmt.__index,
  ["Column.__len"] = cmt.__len, ["Column.__tostring"] = cmt.__tostring, ["Column.table"] = cmt.methods.table,
  ["Column.min"] = cmt.methods.min, ["Trajectory.csv"] = mt.methods.csv, ["Trajectory.rows"] = mt.methods.rows,
  ["Trajectory.column"] = mt.methods.column } do
  local ok, err = pcall(fn, 42, 1)
  T.ok(not ok and tostring(err):find("expected, got number", 1, true), name .. " with a number: " .. tostring(err))
  ok, err = pcall(fn, io.stdout, 1)
  T.ok(not ok, name .. " with another userdata: " .. tostring(err))
end

-- __gc called by hand: the trajectory and its columns are empty
local n = #col
mt.__gc(tr)
T.ok(n > 10 and #tr == 0 and #col == 0 and col[1] == nil and col[n] == nil,
  "after tr's __gc by hand, the column it gave is empty (#col " .. #col .. ", was " .. n .. ")")
T.ok(col:min() == nil and #col:table() == 0 and tr:column("H")[1] == nil, "and its methods see no rows")
mt.__gc(tr)
T.ok(#tr == 0, "a second __gc is harmless")

-- every skipjet userdata with a finalizer in the registry checks its argument
-- (the plotter's box appears with the first plot, gnuplot or not)
if sj.plot then pcall(sj.plot, tr, { text = true }) end
local checked = 0
for k, v in pairs(debug.getregistry()) do
  local umt = type(v) == "userdata" and debug.getmetatable(v)
  if type(umt) == "table" and umt.__gc and tostring(umt.__name):find("^skipjet%.") then
    T.ok(umt.__metatable ~= nil, "registry userdata " .. tostring(k) .. " has a __metatable")
    T.ok(not pcall(umt.__gc, 42), "and its __gc refuses a number")
    checked = checked + 1
  end
end
T.ok(checked >= (sj.plot and 1 or 0), ("%d such userdata checked"):format(checked))
T.done()

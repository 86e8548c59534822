-- Scenario files are untrusted data: the sandbox's environment and its
-- three budgets (instructions, memory, wall-clock time), none of which a
-- file can catch, outlast or reach around.
-- usage: skipjet run tests/lua/test_sandbox.lua
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local dir, write = T.tmpdir()
-- each budget tested alone: the other two out of reach
local only_instructions = { seconds = 1e6 }
local only_time = { instructions = 1e15, seconds = 0.2 }
local only_memory = { instructions = 1e15, seconds = 1e6 }

-- the instruction budget cannot be caught
T.raises(function()
  sj.load(write("pcall_loop.lua", "while true do pcall(function() while true do end end) end"), only_instructions)
end, "pcall_loop.lua: scenario file exceeded its budget of 10000000 instructions",
  "an endless loop inside the file's own pcall, itself in a loop, is stopped")
T.raises(function()
  sj.load(write("pcall_nest.lua", "local function f() while true do end end\nwhile true do pcall(pcall, f) end"),
    only_instructions)
end, "exceeded its budget of 10000000 instructions", "pcall(pcall, f) does not catch it either")
T.raises(function()
  sj.load(write("pcall_after.lua", "pcall(function() while true do end end)\nreturn { name = 'escaped' }"),
    { instructions = 100000, seconds = 1e6 })
end, "exceeded its budget of 100000 instructions", "a spent budget is raised again when the protected call returns")
T.raises(function() sj.load(write("loop.lua", "while true do end"), { instructions = 5000, seconds = 1e6 }) end,
  "exceeded its budget of 5000 instructions", "the instruction budget can be lowered")

-- pcall still works as pcall for everything else
local okp = sj.load(write("pcall_ok.lua", [[
local ok, a, b = pcall(function() return 1, 2 end)
local ok2, e = pcall(error, "boom", 0)
local ok3 = pcall(function() local x = nil; return x.y end)
return { name = tostring(ok) .. a .. b .. tostring(ok2) .. e .. tostring(ok3) }]]))
T.ok(okp.name == "true12falseboomfalse", "pcall returns results and errors as usual: " .. okp.name)

-- no function of the sandbox can run for long: the costly ones are not there
for _, case in ipairs {
  { "rep.lua", 'local s=("a"):rep(25) s:find(("a*"):rep(25).."b")', "method 'rep'" },
  { "rep_loop.lua", 'for i=1,1e7 do local s=("x"):rep(4e6) end', "method 'rep'" },
  { "gsub.lua", 'local s="ab" for i=1,20 do s=s..s end for i=1,1e7 do s:gsub("a","a") end', "method 'gsub'" },
  { "find.lua", 'local s="a" for i=1,20 do s=s..s end s:find(s:sub(2).."b", 1, true)', "method 'find'" },
  { "match.lua", 'return { name = string.match("x", "x") }', "field 'match'" },
  { "dump.lua", 'return { name = string.dump(function() end) }', "field 'dump'" },
  { "sort.lua", 'local t={} for i=1,10 do t[i]=-i end table.sort(t)', "field 'sort'" },
} do
  T.raises(function() sj.load(write(case[1], case[2])) end, case[3], case[1] .. ": " .. case[3] .. " is nil")
end
-- the string metatable does not lead to the real string table
local leak = sj.load(write("meta.lua", 'return { name = type(("x").rep) .. type(("x").dump) .. type(("x").gsub) }'))
T.ok(leak.name == "nilnilnil", "(\"x\").rep, .dump, .gsub are nil in a scenario file: " .. leak.name)
T.ok(("x"):rep(3) == "xxx" and ("x").dump == string.dump, "and string methods are back after the load")
local methods = sj.load(write("methods.lua", 'local n = ("fig"):upper() .. ("%d"):format(7) .. #("abc")\nreturn { name = n }'))
T.ok(methods.name == "FIG73", "the sandbox's string methods work: " .. methods.name)

-- the wall-clock budget stops loops of C functions on large data
T.raises(function()
  sj.load(write("upper.lua", 'local s="ab" for i=1,22 do s=s..s end for i=1,1e7 do s=s:upper():lower() end'), only_time)
end, "upper.lua: scenario file exceeded its budget of 0.2 s of wall-clock time", "loops of upper/lower on 8 MB")
T.raises(function()
  sj.load(write("concat.lua", 'local t={} for i=1,1e6 do t[i]="abcdefgh" end for i=1,1e7 do local x=table.concat(t) end'),
    only_time)
end, "exceeded its budget of 0.2 s of wall-clock time", "loops of table.concat on 8 MB")
T.raises(function() sj.load(write("spin.lua", "while true do pcall(error) end"), only_time) end,
  "exceeded its budget of 0.2 s of wall-clock time", "a pcall(error) loop")

-- the memory budget
T.raises(function() sj.load(write("double.lua", 'local s="x" for i=1,40 do s=s..s end return {}'), only_memory) end,
  "double.lua: scenario file exceeded its memory budget of 64 MiB", "a string doubled to a gigabyte")
T.raises(function()
  sj.load(write("mem_pcall.lua", 'local s="x" for i=1,40 do pcall(function() s=s..s end) end return {}'), only_memory)
end, "exceeded its memory budget of 64 MiB", "a memory error is not the file's to catch")
T.raises(function()
  sj.load(write("mem_small.lua", 'local t={} for i=1,1e6 do t[i]=i end return {}'), { memory = 1e6, instructions = 1e15, seconds = 1e6 })
end, "exceeded its memory budget of 1000000 bytes", "the memory budget can be lowered")
T.raises(function() sj.load(write("b.lua", "return {}"), { speed = 1 }) end, "unknown budget speed", "budgets are checked")
T.raises(function() sj.load(write("b.lua", "return {}"), { seconds = -1 }) end, "budgets.seconds must be a positive number",
  "a budget must be positive")

-- the host's finalizers do not run inside the sandbox
local seen
do
  local probe = setmetatable({}, { __gc = function() seen = type(("x").rep) end })
  probe = nil
end
sj.load(write("garbage.lua", 'local t for i=1,2e5 do t={i} end return {}'))
collectgarbage()
T.ok(seen == "function", "a finalizer of the host ran outside the sandbox (saw rep as " .. tostring(seen) .. ")")

-- what a scenario file is
T.raises(function() sj.load(dir) end, "not a regular file", "a folder is refused")
if os.execute("mkfifo '" .. dir .. "/fifo.lua' 2>/dev/null") then
  T.raises(function() sj.load(dir .. "/fifo.lua") end, "not a regular file", "a FIFO is refused without blocking")
else
  T.skip("a FIFO is refused without blocking", "mkfifo failed")
end
local big = assert(io.open(dir .. "/big.lua", "w"))
big:write("return { name = '", ("x"):rep(5 * 2^20), "' }")
big:close()
T.raises(function() sj.load(dir .. "/big.lua") end, "at most 4 MiB of source", "a file over 4 MiB is refused")
T.raises(function() sj.load(write("bin.lua", string.dump(function() return {} end))) end, "attempt to load a binary chunk",
  "precompiled chunks are refused")

os.execute("rm -rf '" .. dir .. "'")
T.done()

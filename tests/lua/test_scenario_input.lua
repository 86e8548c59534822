-- Scenario input from anyone: junk keys at any depth, hostile strings and
-- keys, metatables, cycles and deep nesting are refused with a message or
-- written as data, never followed into a crash or run as code.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local tab = function() return { M = { 3, 6 }, H = { 2000, 40000 }, isp = { { 1, 1 }, { 1, 1 } } } end

-- junk inside lists and tables that used to be copied unchecked
local junk = {
  { { schedule = { { 0, 85, junk = { { { { { { { {} } } } } } } } } } }, 'schedule[1]: unexpected key string "junk" (expected {on, off} or {on, off, throttle = x})' },
  { { schedule = { { 0, 85, 7 } } }, "schedule[1]: expected {on, off}" },
  { { schedule = { { 0, 85 }, x = 1 } }, 'schedule: unexpected key string "x"' },
  { { engine = { isp_table = (function() local t = tab(); t.junk = {} return t end)() } },
    'engine.isp_table: unexpected key string "junk" (expected M, H and isp)' },
  { { engine = { isp_table = (function() local t = tab(); t.M.x = 1 return t end)() } },
    'engine.isp_table.M: unexpected key string "x"' },
  { { engine = { isp_table = (function() local t = tab(); t.isp[2].x = {} return t end)() } },
    'engine.isp_table.isp[2]: unexpected key string "x"' },
  { { engine = { isp_table = (function() local t = tab(); t.M[1] = "3" return t end)() } },
    'engine.isp_table.M[1]: expected a number (got string "3")' },
  { { engine = { isp_table = (function() local t = tab(); t.isp[1][2] = "1" return t end)() } },
    'engine.isp_table.isp[1][2]: expected a number (got string "1")' },
}
for _, c in ipairs(junk) do
  T.raises(function() sj.scenario(c[1]) end, c[2])
end

-- a scenario file with junk is refused too (through the sandbox)
local dir = os.tmpname()
os.remove(dir)
assert(os.execute("mkdir -p '" .. dir .. "'"))
local function write(name, text)
  local path = dir .. "/" .. name
  local f = assert(io.open(path, "w"))
  f:write(text)
  f:close()
  return path
end
T.raises(function() sj.load(write("junk.lua", "return { schedule = { { 0, 85, junk = {{{{{{{{}}}}}}}} } } }")) end,
  'schedule[1]: unexpected key string "junk"', "sj.load refuses a burn with junk")

-- the stack: an Isp table through :with (an API-checked Lua asserted here)
local sc = sj.scenario { engine = { isp_table = tab() } }:with { vehicle = { K = 3 } }
T.ok(sc.vehicle.K == 3 and sc.engine.isp_table.isp[2][2] == 1, ":with on a scenario with an Isp table")

-- metatables are not followed: what the validation did not see is not kept
local via_index = sj.scenario(setmetatable({}, { __index = { vehicle = { mass = -1 }, name = "x\ny" } }))
T.ok(via_index.vehicle.mass == 600 and via_index.name == "unnamed", "__index of the scenario table is not read")
local group_index = sj.scenario { vehicle = setmetatable({}, { __index = { mass = -1 } }) }
T.ok(group_index.vehicle.mass == 600, "__index of a group is not read")
local len_lies = setmetatable({ { 0, 10 } }, { __len = function() return 2 end })
T.ok(#sj.scenario({ schedule = len_lies }).schedule == 1, "__len of the schedule is not believed")

-- :with neither writes into its scenario nor keeps the patch's tables
local p = sj.preset("fig7")
local patch = { schedule = { { 0, 10 } }, vehicle = { K = 2 } }
local w = p:with(patch)
patch.schedule[1][2] = 99
patch.vehicle.K = 5
T.ok(w.schedule[1][2] == 10 and w.vehicle.K == 2 and p.vehicle.K == 3.5 and #p.schedule == 15,
  ":with copies what it keeps and leaves its scenario alone")
T.ok(p:with { ["vehicle.K"] = 2 }.vehicle.K == 2 and p.vehicle.K == 3.5, ":with a path leaves its scenario alone")

-- names: control characters are refused, anything else round-trips
for _, bad in ipairs { "two\nlines", "cr\r", "nul\0byte", "esc\27[2J", "tab\t" } do
  T.raises(function() sj.scenario { name = bad } end, "name: must not contain control characters",
    ("name %s refused"):format((("%q"):format(bad):gsub("%c", "?"))))
end
for _, good in ipairs { 'a "quoted" name', "back\\slash\\", "]]--[[ ]==]", "caf\u{e9} \u{2014} ok", "x = os.exit(1), y" } do
  local s = sj.scenario { name = good }
  local back = sj.scenario(load(tostring(s), "=scenario", "t", {})())
  T.ok(back.name == good and tostring(back) == tostring(s), ("name %q round-trips"):format(good))
end

-- keys are written as data: a hostile key is a quoted string, not code
local hostile = 'x = (function() INJECTED = true end)(), y'
T.raises(function() sj.scenario { engine = { isp_table = (function() local t = tab(); t[hostile] = 1 return t end)() } } end,
  "engine.isp_table: unexpected key", "sj.scenario refuses a hostile key in the Isp table")
local edited = sj.scenario { engine = { isp_table = tab() } }
edited.engine.isp_table[hostile] = 1 -- an object is an ordinary table: edits go past the validation
edited.engine.isp_table["end"] = 2
local src = tostring(edited)
local env = {}
local chunk = load(src, "=scenario", "t", env)
local loaded = chunk and chunk()
T.ok(loaded and env.INJECTED == nil and INJECTED == nil and loaded.engine.isp_table[hostile] == 1
  and loaded.engine.isp_table["end"] == 2, "tostring writes a hostile key as [\"...\"] and it stays data")
T.raises(function() sj.scenario(loaded) end, "engine.isp_table: unexpected key", "and reading it back refuses it")

-- cycles and deep nesting are refused, not followed
local cyc = sj.scenario { engine = { isp_table = tab() } }
cyc.engine.isp_table.self = cyc.engine.isp_table
T.raises(function() return tostring(cyc) end, "tostring: a table of the scenario holds itself")
local deep = {}
for _ = 1, 100 do deep = { deep } end
local d = sj.scenario {}
d.schedule = deep
T.raises(function() return tostring(d) end, "tostring: tables nested deeper than 8")
T.raises(function() sj.scenario { schedule = deep } end, "schedule[1]: expected {on, off}")
local wide = sj.scenario {}
wide.engine.isp_table = { M = { 1 / 0, -1 / 0, 0 / 0, math.mininteger } }
local wsrc = tostring(wide)
local wl = load(wsrc, "=s", "t", { math = math })()
local M = wl.engine.isp_table.M
T.ok(M[1] == 1 / 0 and M[2] == -1 / 0 and M[3] ~= M[3] and M[4] == math.mininteger and math.type(M[4]) == "integer",
  "tostring writes inf, -inf, nan and the smallest integer as numbers")

-- messages name the field and print values the user can read
T.raises(function() sj.scenario { start = { V = 0 / 0 } } end, "start.V: must be a finite number (got nan)")
T.raises(function() sj.scenario { vehicle = { mass = 1000 }, boost = { fuel = 5000 } } end,
  "boost.fuel: vehicle.fuel + boost.fuel + boost.dry_mass = 5360 kg must be less than vehicle.mass (1000 kg)")
T.raises(function() sj.scenario { vehicle = { K = ("x"):rep(100) } } end,
  'vehicle.K: expected a number (got string "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx...")', "a long value is cut in the message")
T.raises(function() sj.scenario { vehicle = { ["K\27[2J"] = 1 } } end, "vehicle.K?[2J: unknown field",
  "control characters of a key are not echoed")

-- every number of the schema at both ends of its range, the others as in
-- Fig. 7 (the boost's in a hybrid boost): a flight, or a message naming a
-- field; never an error without one ("step size underflow at t = 0 s")
local paths = {}
for _, f in ipairs(sj.fields()) do paths[f.path] = true end
local skip = sj.preset("fig7"):with { output = { dt = 0 } }
local hybrid = skip:with { vehicle = { mass = 2000, fuel = 300 }, boost = { kind = "hybrid", fuel = 400, ramjet_fuel = 100 } }
local flown, refused, unnamed = 0, 0, {}
for _, f in ipairs(sj.fields()) do
  if f.min ~= nil then
    local near = function(b, open, dir) return open and b + dir * 1e-9 * math.max(1, math.abs(b)) or b end
    for _, v in ipairs { near(f.min, f.min_open, 1), near(f.max, f.max_open, -1) } do
      if f.type == "integer" then v = math.tointeger(v) end
      local ok, r = pcall(function() return sj.simulate((f.group == "boost" and hybrid or skip):with { [f.path] = v }) end)
      local field = not ok and tostring(r):gsub("^simulate: ", ""):match("^([%w_.]+)")
      if ok then flown = flown + 1
      elseif paths[field] then refused = refused + 1
      else unnamed[#unnamed + 1] = ("%s = %s: %s"):format(f.path, v, r) end
    end
  end
end
T.ok(#unnamed == 0 and flown > 50, ("every number at both ends: %d flights, %d refused naming a field%s"):format(
  flown, refused, #unnamed > 0 and (", unnamed: " .. table.concat(unnamed, "; ")) or ""))

-- a file named after itself: a long stem is cut to a valid name
local stem = ("n"):rep(70)
local long = sj.load(write(stem .. ".lua", "return { mode = 'glide', vehicle = { fuel = 0 } }"))
T.ok(long.name == ("n"):rep(63), "a file stem over 63 characters gives a name of 63")
local odd = sj.load(write("odd\tname.lua", "return {}"))
T.ok(odd.name == "odd_name", "control characters of a file stem become _ in its name: " .. odd.name)

os.execute("rm -rf '" .. dir .. "'")
T.done()

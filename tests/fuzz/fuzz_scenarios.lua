-- Fuzzing of scenario files: generates random and mutated scenario files
-- (valid ones, presets with their text mutated, and hostile shapes: deep
-- nesting, cycles, junk keys, huge numbers, NaN, infinities, hostile
-- strings and keys, budget bombs), then for each one: sj.load, tostring,
-- the round trip through load() with an empty environment (the text must
-- be pure data), sc:with, and sj.simulate, checking that fuel used never
-- exceeds fuel on board and that results are finite.
--
-- usage: skipjet run tests/fuzz/fuzz_scenarios.lua SEED FIRST COUNT DIR
-- Case i is the same file for the same SEED on any machine. Prints, per
-- case, "BEGIN i" before and "END i" after (run_fuzz.py watches them for
-- crashes and hangs), and "VIOLATION i what: detail" for a broken rule.
local sj = require "skipjet"
local seed, first, count, dir = tonumber(arg[1]), tonumber(arg[2]), tonumber(arg[3]), arg[4]
assert(seed and first and count and dir, "usage: fuzz_scenarios.lua SEED FIRST COUNT DIR")
sj.mkdir(dir)

-- {==== random helpers (xorshift, so that the files do not depend on the
-- platform's math.random) ====}
local state
local function reseed(i)
  state = (seed * 1000003 + i * 7919 + 12345) & 0x7fffffffffffffff
  if state == 0 then state = 88172645463325252 end
end
local function rnd(n) -- 1..n, or [0,1) without n
  state = state ~ (state << 13)
  state = state ~ (state >> 7)
  state = state ~ (state << 17)
  local u = (state >> 11) / 9007199254740992.0
  if n then return 1 + math.floor(u * n) end
  return u
end
local function chance(p) return rnd() < p end
local function pick(t) return t[rnd(#t)] end

local fields = sj.fields()
local by_group = {}
for _, f in ipairs(fields) do
  local g = f.group ~= "" and f.group or "_"
  by_group[g] = by_group[g] or {}
  table.insert(by_group[g], f)
end

-- {==== values as Lua source ====}
local hostile_numbers = { "0", "-0.0", "1", "-1", "0.5", "1e-300", "4.9e-324", "1e300", "1e308", "-1e308",
  "1/0", "-1/0", "0/0", "-(0/0)", "math.huge", "-math.huge", "2^53", "2^63", "math.maxinteger",
  "math.mininteger", "1e-14", "1e-9", "1e12", "1e15", "-1e12", "0x7fffffffffffffff", "3", "360", "600",
  "1e-6", "100000", "-5" }
local hostile_strings = { '"x\\ny = os.exit(1)\\n"', '"a\\"b"', '"]]"', '"\\0"', '"\\27[2J\\27[H"', '"\\255\\254"',
  '"%s%s%s%n"', '"\\\\"', '"\'"', '"table"', '"cubic"', '"skip"', '"3.5"', '"nan"', '"-nan"', '""',
  '"' .. ("x"):rep(70) .. '"', '"unnamed"', '"fig7"', '"a b\\tc"', '"-- comment"', '"return {}"' }
local hostile_keys = { '["x = os.execute(\\"touch marker\\"), y"]', '["\\n"]', '["]]"]', '[1]', '[0]', '[-1]',
  '[1.5]', '["mass "]', '["K"]', '["vehicle.K"]', '[true]', 'junk', '__index', '["\\0"]',
  '["' .. ("k"):rep(300) .. '"]' }

local clean -- this file's fields are all plausible (no junk): most flights are flown
local function number_src(f)
  if clean and f and type(f.default) == "number" then
    local v = f.default * (0.5 + rnd())
    if math.type(f.default) == "integer" or f.default == math.floor(f.default) and f.key == "max_steps" then
      return ("%d"):format(math.floor(v))
    end
    return ("%.17g"):format(v)
  end
  if f and f.min and f.max and chance(0.6) then
    local lo, hi = f.min, f.max
    if hi > 1e9 then hi = 1e9 end
    if lo < -1e9 then lo = -1e9 end
    return ("%.17g"):format(lo + (hi - lo) * rnd())
  end
  if f and type(f.default) == "number" and chance(0.5) then
    return ("%.17g"):format(f.default * (chance(0.5) and (0.5 + rnd()) or 1))
  end
  return pick(hostile_numbers)
end

local function nest(depth, inner)
  return ("{"):rep(depth) .. (inner or "") .. ("}"):rep(depth)
end

local value_src -- forward
local function junk_value(depth)
  local k = rnd(9)
  if k == 1 then return nest(rnd(depth or 40)) end
  if k == 2 then return pick(hostile_numbers) end
  if k == 3 then return pick(hostile_strings) end
  if k == 4 then return "function() end" end
  if k == 5 then return chance(0.5) and "true" or "false" end
  if k == 6 then return "nil" end
  if k == 7 then return "{" .. pick(hostile_keys) .. " = " .. pick(hostile_numbers) .. "}" end
  if k == 8 then return "{1, 2, {3, {4}}, x = {y = {}}}" end
  return pick(hostile_numbers)
end

function value_src(f)
  if not clean and chance(0.1) then return junk_value() end
  if f.type == "number" then return number_src(f) end
  if f.type == "enum" and f.values and (clean or chance(0.85)) then return ("%q"):format(pick(f.values)) end
  if f.type == "boolean" then return chance(0.5) and "true" or "false" end
  if f.type == "string" then
    if chance(0.6) then return ("%q"):format("case " .. rnd(1000)) end
    return pick(hostile_strings)
  end
  return pick(hostile_numbers)
end

-- {==== the shapes of a scenario file ====}
local function isp_table_src()
  local nm, nh = rnd(6), rnd(6)
  if chance(0.05) then nm, nh = rnd(200), rnd(200) end
  local M, H, rows = {}, {}, {}
  local m, h = 1 + rnd() * 2, rnd() * 10000
  for i = 1, nm do
    m = m + (chance(0.9) and 0.1 + rnd() * 2 or -rnd())
    M[i] = chance(0.97) and ("%.6g"):format(m) or pick(hostile_numbers)
  end
  for j = 1, nh do
    h = h + (chance(0.9) and 100 + rnd() * 10000 or -rnd() * 1000)
    H[j] = chance(0.97) and ("%.6g"):format(h) or pick(hostile_numbers)
  end
  for i = 1, nm + (chance(0.05) and 1 or 0) do
    local row = {}
    for j = 1, nh + (chance(0.05) and -1 or 0) do
      row[j] = chance(0.97) and ("%.6g"):format(500 + rnd() * 2500) or pick(hostile_numbers)
    end
    rows[i] = "{" .. table.concat(row, ", ") .. "}"
  end
  local extra = chance(0.1) and (", " .. pick(hostile_keys) .. " = " .. junk_value()) or ""
  return ("{ M = {%s}, H = {%s}, isp = {%s}%s }"):format(table.concat(M, ", "), table.concat(H, ", "),
    table.concat(rows, ", "), extra)
end

local function group_src(g, list)
  local parts = {}
  for _, f in ipairs(list) do
    if f.key == "isp_table" then
      if not clean and chance(0.3) then parts[#parts + 1] = "isp_table = " .. isp_table_src() end
    elseif chance(0.5) then
      parts[#parts + 1] = f.key .. " = " .. value_src(f)
    end
  end
  if not clean and chance(0.08) then parts[#parts + 1] = pick(hostile_keys) .. " = " .. junk_value() end
  return "{ " .. table.concat(parts, ", ") .. " }"
end

local function schedule_src()
  local n = not clean and chance(0.05) and rnd(20000) or rnd(20) - 1
  local parts, t = {}, 0
  for _ = 1, n do
    local on, off
    if clean or chance(0.9) then
      on = t + rnd() * 200
      off = on + rnd() * 150
      t = off
      on, off = ("%.6g"):format(on), ("%.6g"):format(off)
    else
      on, off = pick(hostile_numbers), pick(hostile_numbers)
    end
    local burn = "{ " .. on .. ", " .. off
    if not clean and chance(0.05) then burn = burn .. ", junk = " .. junk_value() end
    if not clean and chance(0.03) then burn = burn .. ", " .. on end
    parts[#parts + 1] = burn .. " }"
  end
  if not clean and chance(0.05) then parts[#parts + 1] = junk_value() end
  return "{ " .. table.concat(parts, ", ") .. " }"
end

-- a random scenario, field by field (mostly in range)
local group_names = {}
for g in pairs(by_group) do group_names[#group_names + 1] = g end
table.sort(group_names) -- pairs' order changes from run to run

local function random_scenario()
  clean = chance(0.6)
  local parts = {}
  for _, g in ipairs(group_names) do
    local list = by_group[g]
    if g == "_" then
      for _, f in ipairs(list) do
        if f.key ~= "schedule" and chance(0.5) then parts[#parts + 1] = f.key .. " = " .. value_src(f) end
      end
    elseif g ~= "boost" or chance(0.3) then
      if chance(0.7) then parts[#parts + 1] = g .. " = " .. group_src(g, list) end
    end
  end
  if chance(0.7) then parts[#parts + 1] = "schedule = " .. schedule_src() end
  if not clean and chance(0.15) then parts[#parts + 1] = "engine = { isp_table = " .. isp_table_src() .. " }" end
  if chance(0.05) then parts[#parts + 1] = "boost = false" end
  -- keep most flights short, so that a case takes milliseconds
  if chance(0.8) then parts[#parts + 1] = ("stop = { t_max = %d }"):format(rnd(3000)) end
  return "return { " .. table.concat(parts, ",\n  ") .. " }\n"
end

-- a preset's text with a few edits
local preset_src = {}
for _, p in ipairs { "fig5", "fig6", "fig7", "burya" } do preset_src[#preset_src + 1] = tostring(sj.preset(p)) end
local function mutate(src)
  for _ = 1, rnd(4) do
    local n = #src
    local a = rnd(n)
    local b = math.min(n, a + rnd(40))
    local k = rnd(7)
    if k == 1 then src = src:sub(1, a - 1) .. src:sub(b + 1) -- delete a span
    elseif k == 2 then src = src:sub(1, b) .. src:sub(a, b) .. src:sub(b + 1) -- duplicate it
    elseif k == 3 then -- a number replaced
      local s, e = src:find("%-?%d[%d%.e%+%-]*", a)
      if s then src = src:sub(1, s - 1) .. pick(hostile_numbers) .. src:sub(e + 1) end
    elseif k == 4 then -- a junk key inserted after a brace
      local s = src:find("{", a, true)
      if s then src = src:sub(1, s) .. " " .. pick(hostile_keys) .. " = " .. junk_value() .. ", " .. src:sub(s + 1) end
    elseif k == 5 then -- a byte changed
      src = src:sub(1, a - 1) .. string.char(rnd(256) - 1) .. src:sub(a + 1)
    elseif k == 6 then -- a string value replaced
      local s, e = src:find('"[^"\n]*"', a)
      if s then src = src:sub(1, s - 1) .. pick(hostile_strings) .. src:sub(e + 1) end
    else -- a nested table in place of a value
      local s, e = src:find("= [^,\n]+", a)
      if s then src = src:sub(1, s + 1) .. nest(rnd(60), pick(hostile_numbers)) .. src:sub(e + 1) end
    end
  end
  return src
end

-- the hostile shapes, each a whole file
local hostile = {
  function() return "return { schedule = { { 0, 85, junk = " .. nest(rnd(12)) .. " } } }" end,
  function() return "return { engine = { isp_table = { M = {3, 6}, H = {2000, 40000}, isp = {{1, 1}, {1, 1}}, junk = " ..
      nest(rnd(30)) .. " } } }" end,
  function() return "local t = {} t.x = t\nreturn { engine = { isp_table = t } }" end,
  function() return "local t = { M = {3, 6}, H = {2000, 40000} } t.isp = { t, t }\nreturn { engine = { isp_table = t } }" end,
  function() return "local s = {} s[1] = s\nreturn { schedule = s }" end,
  function() return "local v = {} v.vehicle = v\nreturn v" end,
  function() return "return " .. nest(rnd(190)) end,
  function() return "return { name = " .. nest(rnd(100), "'x'") .. " }" end,
  function() return "return { " .. pick(hostile_keys) .. " = 1, vehicle = { " .. pick(hostile_keys) .. " = 2 } }" end,
  function() return "return { name = " .. pick(hostile_strings) .. " }" end,
  function() return "return { engine = { isp_table = { M = {1, 2}, H = {0, 1}, isp = {{1, 1}, {1, 1}}, " ..
      pick(hostile_keys) .. " = 1 } } }" end,
  function() return "return { vehicle = { mass = 0/0, fuel = 0/0, K = 0/0 } }" end,
  function() return ("return { vehicle = { fuel = %s }, boost = { kind = 'hybrid', fuel = %s, ramjet_fuel = %s } }"):format(
      pick { "1e-14", "0", "1e-300", "1e-10", "4.9e-324" }, pick { "400", "1e-300", "1e12", "0" },
      pick { "1e-14", "1e-300", "0", "1" }) end,
  function() return "return { output = { dt = " .. pick { "1e-9", "1e-5", "1e-3", "0", "-1", "1e300" } .. " } }" end,
  function() return "return { start = { V = " .. pick(hostile_numbers) .. ", H = " .. pick(hostile_numbers) .. " } }" end,
  function() return "while true do pcall(function() while true do end end) end" end,
  function() return 'local s = "x" for i = 1, 40 do s = s .. s end return { name = s }' end,
  function() return 'local s = ("a"):rep(25) return { name = s }' end,
  function() return 'local t = {} for i = 1, 1e6 do t[i] = {i, i + 1} end return { schedule = t }' end,
  function() return "error({})" end,
  function() return "error(setmetatable({}, {__tostring = function() return 'x' end}))" end,
  function() return "return 5" end,
  function() return "return nil" end,
  function() return "" end,
  function() return string.dump(function() return {} end) end,
  function() return "return { mode = " .. pick { "'cruise'", "'glide'", "'skip'", "'x'", "1" } .. ", schedule = " ..
      schedule_src() .. " }" end,
  function() return "return { integrator = { method = " .. pick { "'rk2'", "'rk4'", "'dopri5'" } ..
      ", dt = " .. pick(hostile_numbers) .. ", max_steps = " .. pick(hostile_numbers) .. " } }" end,
  function() return "return { schedule = " .. schedule_src() .. ", stop = { t_max = " .. pick(hostile_numbers) .. " } }" end,
}

local function generate(i)
  reseed(i)
  clean = false
  local k = rnd(10)
  if k <= 4 then return random_scenario() end
  if k <= 7 then return mutate(pick(preset_src)) end
  return pick(hostile)()
end

-- {==== the checks ====}
local out = io.stdout
local function say(...) out:write(...) out:write("\n") out:flush() end
local violations = 0
local function violation(i, what, detail)
  violations = violations + 1
  say(("VIOLATION %d %s: %s"):format(i, what, (tostring(detail):gsub("\n", "\\n"):sub(1, 300))))
end

-- an error must be a message (a string), or the program cannot show it
local function try(i, what, fn, ...)
  local ok, a, b = pcall(fn, ...)
  if not ok and type(a) ~= "string" then violation(i, what, "error object is a " .. type(a)) end
  if not ok and a == "" then violation(i, what, "empty error message") end
  return ok, a, b
end

local function finite(v) return v == v and v ~= math.huge and v ~= -math.huge end

local patches = {
  { vehicle = { K = 3 } }, { ["vehicle.K"] = 2.5 }, { schedule = { { 0, 50 } } }, { boost = false },
  { name = "patched" }, { engine = { isp = 2000 } }, { vehicle = { junk = 1 } }, { stop = { t_max = 0 / 0 } },
  { ["no.such"] = 1 }, { boost = { kind = "solid" } }, { output = { dt = 0 } },
}

local function check_flight(i, sc, tr)
  local s = tr.summary
  for k, v in pairs(s) do
    -- tau_max = inf is documented: no thrust at a cruise's start (cutoff outside the table), no cruise flown
    local no_cruise = k == "tau_max" and v == math.huge and s.burns == 0 and s.fuel_used == 0 and s.range_basic == 0
    if type(v) == "number" and not finite(v) and not no_cruise then
      violation(i, "non-finite summary", k .. " = " .. tostring(v))
    end
  end
  local env = s.envelope
  if type(env) == "table" and env.time and env.time > 0 then
    for k, v in pairs(env) do
      if type(v) == "number" and not finite(v) then violation(i, "non-finite envelope", k .. " = " .. tostring(v)) end
    end
  end
  -- in floats: an integer mass of 2^63 - 1 must not wrap around
  local v = sc.vehicle
  local b = sc.boost or {}
  local mass = v.mass + 0.0
  local ramjet = v.fuel + (b.ramjet_fuel or 0) + 0.0
  local tol = 1e-9 * (1 + ramjet)
  if type(s.fuel_used) == "number" and s.fuel_used > ramjet + tol then
    violation(i, "fuel", ("fuel_used %.17g > ramjet fuel on board %.17g"):format(s.fuel_used, ramjet))
  end
  local floor = mass - ramjet - (b.fuel or 0) - (b.dry_mass or 0) - 1e-9 * (1 + mass)
  if type(s.m_end) == "number" and (s.m_end < floor or s.m_end > mass * (1 + 1e-12)) then
    violation(i, "mass", ("m_end %.17g outside [%.17g, %.17g]"):format(s.m_end, floor, mass))
  end
  if #tr > 0 then
    local m = tr:column("m")
    for r = 2, #m do
      -- within the integrator's tolerances (rtol 1e-8 on the mass, atol
      -- 1e-8 of 100 kg) the mass may wobble by micrograms where the fuel
      -- flow is near zero; a real gain of mass (negative flow) is far larger
      if not (m[r] <= m[r - 1] * (1 + 1e-6)) then
        violation(i, "mass grows", ("row %d: m %.17g after %.17g"):format(r, m[r], m[r - 1]))
        break
      end
    end
    for _, c in ipairs { "t", "L", "H", "V", "theta", "m" } do
      local col = tr:column(c)
      for r = 1, #col do
        if not finite(col[r]) then
          violation(i, "non-finite trajectory", ("%s[%d] = %s"):format(c, r, tostring(col[r])))
          break
        end
      end
    end
  end
end

-- the first path where two plain values differ (numbers by ==), or nil
local function differ(a, b, path)
  if type(a) ~= type(b) then return path .. " (" .. type(a) .. " / " .. type(b) .. ")" end
  if type(a) ~= "table" then return a ~= b and path or nil end
  for k, v in pairs(a) do
    local d = differ(v, b[k], path .. "." .. tostring(k))
    if d then return d end
  end
  for k in pairs(b) do
    if a[k] == nil then return path .. "." .. tostring(k) end
  end
end

local function check(i, path)
  local ok, sc = try(i, "load", sj.load, path)
  if not ok then return "refused" end
  local ok2, src = try(i, "tostring", tostring, sc)
  if not ok2 then return "tostring" end
  -- the text of a scenario is data: it runs with no globals at all
  local chunk, lerr = load(src, "=tostring", "t", {})
  if not chunk then
    violation(i, "round trip", "tostring output does not parse: " .. tostring(lerr))
  else
    local rok, t = pcall(chunk)
    if not rok or type(t) ~= "table" then
      violation(i, "round trip", "tostring output is not a pure table constructor: " .. tostring(t))
    else
      local sok, sc2 = try(i, "round trip", sj.scenario, t)
      if not sok then violation(i, "round trip", "sj.scenario refuses tostring's output: " .. tostring(sc2))
      elseif tostring(sc2) ~= src then
        -- the promise is an equal scenario; equal text is more
        local a, b = load(src, "=a", "t", {})(), load(tostring(sc2), "=b", "t", {})()
        local diff = differ(a, b, "")
        if diff then violation(i, "round trip", "a different scenario after the round trip at " .. diff)
        else say(("NOTE %d round trip: equal values, other text"):format(i)) end
      end
    end
  end
  try(i, "with", sc.with, sc, patches[1 + i % #patches])
  -- simulate with the step budget capped, so that a case stays short
  local capped_ok, capped = try(i, "with", sc.with, sc, { integrator = { max_steps = math.min(sc.integrator.max_steps, 200000) } })
  if not capped_ok then return "with" end
  local fok, tr = try(i, "simulate", sj.simulate, capped)
  if not fok then return "simulate error" end
  check_flight(i, capped, tr)
  return "flown"
end

local counts = {}
for i = first, first + count - 1 do
  local src = generate(i)
  local path = ("%s/case_%d.lua"):format(dir, i)
  sj.write_file(path, src)
  say("BEGIN ", i)
  local what = check(i, path)
  counts[what] = (counts[what] or 0) + 1
  say("END ", i, " ", what)
  os.remove(path)
end
local parts = {}
for k, v in pairs(counts) do parts[#parts + 1] = ("%s=%d"):format(k:gsub(" ", "_"), v) end
table.sort(parts)
say("DONE ", table.concat(parts, " "), " violations=", violations)

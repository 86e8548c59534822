-- The TUI editor's model helpers: rows of the parameter editor, edits,
-- nudges, burns, and the scenario's source. Every change goes through
-- sc:with, so the binding validates it and names the field in its message.
--
-- Loaded once into the TUI's Lua state with the skipjet module as its
-- argument (embedded in the program at build time); for tests, in a stock
-- lua5.4 with skipjet.so: `local T = loadfile("src/tui/tui_model.lua")()`.
--
-- The console's user shares this Lua state and owns its globals: this file
-- keeps every function it needs from the moment it is loaded, and after
-- the prologue it reads no global at all (_ENV is nil).
local sj = ... or require "skipjet"

local function copy(t)
  local c = {}
  for k, v in pairs(t) do c[k] = v end
  return c
end
local string, math, table = copy(string), copy(math), copy(table)
local type, pairs, ipairs, tostring, tonumber, error, pcall, load, setmetatable, getmetatable, rawget =
  type, pairs, ipairs, tostring, tonumber, error, pcall, load, setmetatable, getmetatable, rawget
local fmt, smatch, slower, gmatch = string.format, string.match, string.lower, string.gmatch
local sethook = debug.sethook
local scenario, load_file, preset, optimize = sj.scenario, sj.load, sj.preset, sj.optimize
local fields = sj.fields()
local _ENV <const> = nil

local T = {}
local byp = {}
for _, f in ipairs(fields) do byp[f.path] = f end

-- nudge steps: fixed for these fields, by unit for the others, else 1 % rounded
local steps = {
  ['vehicle.mass'] = 10, ['vehicle.fuel'] = 5, ['vehicle.diameter'] = 0.01, ['vehicle.cx'] = 0.01,
  ['vehicle.K'] = 0.1, ['engine.isp'] = 10, ['engine.L0'] = 0.1, ['engine.alpha'] = 0.05,
  ['engine.capture'] = 0.01, ['boost.fuel'] = 10, ['boost.theta0'] = 1, ['boost.thrust_ratio'] = 0.5,
  ['boost.isp'] = 10, ['boost.delay'] = 0.1, ['boost.ramjet_fuel'] = 5, ['boost.guide_speed'] = 1,
  ['boost.dry_mass'] = 1, ['start.H'] = 500, ['start.V'] = 10, ['start.theta'] = 1,
  ['start.L'] = 1000, ['start.t'] = 1, ['integrator.dt'] = 0.01, ['integrator.dt_max'] = 1,
  ['stop.t_max'] = 1000, ['stop.V_min'] = 10, ['stop.theta_max'] = 1, ['output.dt'] = 0.5,
  schedule = 1,
}
local factor = { ['integrator.rtol'] = 10, ['integrator.atol'] = 10, ['integrator.max_steps'] = 2 }
local unitstep = { ['m/s'] = 10, deg = 1, s = 1, kg = 10, m = 100 }

local function num(v) return fmt('%.12g', v) end

local function show(v)
  if math.type(v) == 'integer' then return tostring(v) end
  if type(v) == 'number' then return fmt('%.6g', v) end
  if v == nil then return '' end
  if type(v) == 'table' then return 'custom table' end
  return tostring(v)
end

-- a bank schedule as the editor shows and reads it: "t:deg, t:deg, ..."
local function show_bank(v)
  local parts = {}
  for i, n in ipairs(v) do parts[i] = fmt('%.6g:%.6g', n.t, n[1]) end
  return table.concat(parts, ', ')
end

local function show_field(f, v)
  if f.type == 'bank' and type(v) == 'table' then return show_bank(v) end
  return show(v)
end

local function get(sc, path)
  local g, k = smatch(path, '^([^.]+)%.(.+)$')
  if not g then return sc[path] end
  local t = sc[g]
  if type(t) ~= 'table' then return nil end
  return t[k]
end
T.get = get

-- A group with a `kind` field may be absent (no boost): its kind shows as
-- 'none', and choosing 'none' removes the group.
local function is_switch(f) return f.key == 'kind' and f.group ~= '' end

-- the value shown for a field ('none' for the kind of an absent group)
local function value_of(sc, path)
  local f = byp[path]
  if f and is_switch(f) and sc[f.group] == nil then return 'none' end
  local v = get(sc, path)
  -- an absent table: what flies instead (Enter on the row takes a file)
  if v == nil and f and f.type == 'aero_table' then return 'none (the constant)' end
  if v == nil and f and f.type == 'isp_table' then return 'none (Table 1)' end
  return v
end

-- equal values, tables compared by content (to a depth)
local function same(x, y, depth)
  if type(x) ~= 'table' or type(y) ~= 'table' then return type(x) == type(y) and x == y end
  if depth > 4 then return false end
  for k, v in pairs(x) do if not same(v, y[k], depth + 1) then return false end end
  for k in pairs(y) do if x[k] == nil then return false end end
  return true
end

local function field_row(rows, sc, saved, f, top)
  local v = value_of(sc, f.path)
  local sv = saved and value_of(saved, f.path)
  local unit = (f.unit ~= '-' and f.unit) or ''
  if type(v) ~= 'number' then unit = '' end
  rows[#rows + 1] = { kind = 'field', path = f.path, label = f.key, value = show_field(f, v), unit = unit,
    type = f.type, modified = saved ~= nil and not same(v, sv, 0), top = top }
end

local function schedule_rows(rows, sc, saved)
  local s = sc.schedule or {}
  local on = 0
  for _, b in ipairs(s) do on = on + (b[2] - b[1]) end
  rows[#rows + 1] = { kind = 'group', label = fmt('schedule  %d burns, %s s on', #s, show(on)) }
  local ss = saved and saved.schedule or {}
  for i, b in ipairs(s) do
    local o = ss[i]
    rows[#rows + 1] = { kind = 'burn', path = 'schedule', burn = i, on = show(b[1]), off = show(b[2]),
      unit = 's', type = 'number', modified = saved ~= nil and not (o and o[1] == b[1] and o[2] == b[2]) }
  end
  rows[#rows + 1] = { kind = 'add', path = 'schedule', burn = #s + 1, label = '+ add burn' }
end

-- The editor's rows for sc, in the order of the scenario's schema
-- (sj.fields()): top-level fields, then each group under its name, the
-- schedule as a row per burn; `modified` compares with saved. An absent
-- group shows only its kind; an absent table (isp_table, cx_table, K_table)
-- shows what flies instead, and Enter on it takes a file as for a table.
function T.rows(sc, saved)
  local rows, group = {}, nil
  for _, f in ipairs(fields) do
    if f.type == 'schedule' then
      schedule_rows(rows, sc, saved)
      group = nil
    elseif f.group == '' then
      field_row(rows, sc, saved, f, true)
      group = nil
    else
      if f.group ~= group then
        rows[#rows + 1] = { kind = 'group', label = f.group }
        group = f.group
      end
      local hide = (sc[f.group] == nil and not is_switch(f))
        or (f.type == 'isp_table' and type(get(sc, 'engine.isp')) == 'number') -- a constant Isp reads no table
      if not hide then field_row(rows, sc, saved, f) end
    end
  end
  return rows
end

-- A group added by choosing its kind (a boost): its defaults, with the
-- booster's fuel (and a hybrid's ramjet fuel) made to fit the vehicle when
-- the defaults do not; else the binding's message, which names the field.
local function add_group(sc, f, kind)
  local ok, r = pcall(sc.with, sc, { [f.group] = { kind = kind } })
  if ok then return r end
  if f.group ~= 'boost' then error(r, 0) end
  local v = sc.vehicle
  local room = v.mass - v.fuel - byp['boost.dry_mass'].default
  local b = { kind = kind, fuel = math.floor(room / 2) }
  if kind == 'hybrid' then b.ramjet_fuel = math.max(1, math.floor(v.fuel / 10)) end
  local ok2, r2 = pcall(sc.with, sc, { boost = b })
  if not ok2 then error(r, 0) end
  return r2, fmt('boost.fuel %d kg to fit vehicle.mass%s', b.fuel,
    b.ramjet_fuel and fmt(', boost.ramjet_fuel %d kg', b.ramjet_fuel) or '')
end

local function set(sc, path, v)
  local f = byp[path]
  if f and is_switch(f) then
    if v == 'none' then return sc:with { [f.group] = false } end
    if sc[f.group] == nil then return add_group(sc, f, v) end
  end
  return sc:with { [path] = v }
end

-- Numbers as typed: a Lua expression each ("2*3.5", "pi", "math.pi",
-- "sqrt(2)"), evaluated with only the math library in reach, under an
-- instruction budget, from text without quotes, brackets or colons (so no
-- string can be made and no method called).
local env = setmetatable({ math = math }, { __index = math })
local NUMBER_CHARS = '^[%w%s%.%+%-%*/%^%%(),_]*$'
local function budget() error('takes too long to evaluate', 0) end
local function eval(text, path)
  if not smatch(text, NUMBER_CHARS) then return nil end
  local f = load('return ' .. text, '=' .. path, 't', env)
  if not f then return nil end
  sethook(budget, '', 1000000)
  local r = table.pack(pcall(f))
  sethook()
  if not r[1] then return nil end
  local vs = {}
  for i = 2, r.n do
    if type(r[i]) ~= 'number' then return nil end
    vs[#vs + 1] = r[i]
  end
  return vs
end

-- the numbers a text stands for: "a, b", "a b" or one expression
local function numbers(text, path)
  local v = tonumber(text)
  if v then return { v } end
  local vs = eval(text, path)
  if vs then return vs end
  vs = {}
  for w in gmatch(text, '%S+') do
    local x = eval(w, path)
    if not x or #x ~= 1 then return nil end
    vs[#vs + 1] = x[1]
  end
  return #vs > 0 and vs or nil
end

local function one_number(text, path)
  local vs = numbers(text, path)
  if vs and #vs == 1 then return vs[1] end
  if vs and #vs > 1 then
    local hint = smatch(text, '^%d*%.?%d+,%d+$') and "; the decimal separator is '.'" or ''
    error(fmt('%s: one number expected (got "%s"%s)', path, text, hint), 0)
  end
  error(fmt('%s: expected a number (got "%s")', path, text), 0)
end

-- the bank as typed: one angle (deg), or nodes "t:deg, t:deg, ..." (s, deg)
local function bank_value(text, path)
  if not smatch(text, ':') then return one_number(text, path) end
  local nodes = {}
  for item in gmatch(text, '[^,;]+') do
    local t, d = smatch(item, '^%s*([^:%s]+)%s*:%s*([^:%s]+)%s*$')
    t, d = t and tonumber(t), d and tonumber(d)
    if not (t and d) then
      error(fmt('%s: expected an angle in deg, or nodes "t:deg, t:deg, ..." (got "%s")', path, text), 0)
    end
    nodes[#nodes + 1] = { t = t, d }
  end
  return nodes
end

local function copy_sched(sc)
  local s = {}
  for i, b in ipairs(sc.schedule or {}) do s[i] = { b[1], b[2], throttle = b.throttle } end
  return s
end

-- a burn's on or off time, or both as "on, off"
local function edit_burn(sc, text, burn, col)
  local s = copy_sched(sc)
  if not s[burn] then error('schedule: no burn ' .. burn, 0) end
  local path = fmt('schedule[%d]', burn)
  local vs = numbers(text, path)
  if vs and #vs == 2 then s[burn] = { vs[1], vs[2], throttle = s[burn].throttle }
  elseif vs and #vs == 1 then s[burn][col + 1] = vs[1]
  else error(fmt('%s: expected a time in s, or "on, off" (got "%s")', path, text), 0) end
  return sc:with { schedule = s }
end

local booleans = { ['true'] = true, yes = true, on = true, ['1'] = true,
  ['false'] = false, no = false, off = false, ['0'] = false }

-- The operations of the editor: op(sc, a) -> a new scenario (and a note on
-- what else changed), where a holds path, text (typed), dir (+1 or -1),
-- burn (1-based) and col (0 on, 1 off).

-- the text typed for a field (or a burn's on/off time)
function T.edit(sc, a)
  local path, burn, col = a.path, a.burn, a.col
  local text = smatch(a.text, '^%s*(.-)%s*$')
  if path == 'schedule' then return edit_burn(sc, text, burn, col) end
  local f = byp[path]
  local v
  if f.type == 'number' then v = one_number(text, path)
  elseif f.type == 'integer' then
    v = math.tointeger(one_number(text, path))
    if not v then error(path .. ': expected an integer (got "' .. text .. '")', 0) end
  elseif f.type == 'boolean' then
    v = booleans[slower(text)]
    if v == nil then error(path .. ': expected true or false (got "' .. text .. '")', 0) end
  elseif f.type == 'isp' then v = tonumber(text) or text
  elseif f.type == 'bank' then v = bank_value(text, path)
  else v = text end
  return set(sc, path, v)
end

local function values(f)
  if is_switch(f) then return { 'none', table.unpack(f.values) } end
  if f.type == 'boolean' then return { false, true } end
  if f.type == 'isp' then return { 'table', 'fit' } end
  return f.values
end

local function cycle(sc, f, dir)
  local vs = values(f)
  local cur = value_of(sc, f.path)
  local i = 0
  for k, v in ipairs(vs) do if v == cur then i = k end end
  i = (i - 1 + dir) % #vs + 1
  return set(sc, f.path, vs[i])
end

local function stepof(path, f, v)
  if steps[path] then return steps[path] end
  if f and unitstep[f.unit] then return unitstep[f.unit] end
  local a = math.abs(v) * 0.01
  if a == 0 then return 0.01 end
  local e = 10 ^ math.floor(math.log(a, 10))
  return math.floor(a / e + 0.5) * e
end

-- one step up (dir 1) or down (-1); enums and booleans cycle
function T.nudge(sc, a)
  local path, dir, burn, col = a.path, a.dir, a.burn, a.col
  if path == 'schedule' then
    local s = copy_sched(sc)
    if not s[burn] then error('schedule: no burn ' .. burn, 0) end
    s[burn][col + 1] = tonumber(num(s[burn][col + 1] + dir * steps.schedule))
    return sc:with { schedule = s }
  end
  local f = byp[path]
  local v = get(sc, path)
  if f.type == 'enum' or f.type == 'boolean' or (f.type == 'isp' and type(v) ~= 'number') then
    return cycle(sc, f, dir)
  end
  if type(v) ~= 'number' then error(path .. ': cannot nudge this field (Enter edits it)', 0) end
  if factor[path] then
    local fa = factor[path]
    v = dir > 0 and v * fa or v / fa
    if f.type == 'integer' then v = math.max(1, math.floor(v + 0.5)) end
  else
    v = tonumber(num(v + dir * stepof(path, f, v)))
  end
  if f.type == 'integer' then v = math.tointeger(v) or v end
  return set(sc, path, v)
end

function T.cycle(sc, a)
  return cycle(sc, byp[a.path], a.dir)
end

function T.default(sc, a)
  local path = a.path
  local f = byp[path]
  if not f or f.type == 'schedule' then error('no default for ' .. path, 0) end
  if is_switch(f) then return sc:with { [f.group] = false } end
  return set(sc, path, f.default)
end

-- a new burn after burn i: in the middle of the gap to the next one, or one
-- period after the last
function T.burn_add(sc, a)
  local i = a.burn
  local s = copy_sched(sc)
  local p, n = s[i], s[i + 1]
  local b
  if not p then
    local last = s[#s]
    if last then p = last; i = #s end
  end
  if not p then b = { 0, 60 }
  elseif n then
    local gap = n[1] - p[2]
    b = { tonumber(num(p[2] + gap / 3)), tonumber(num(p[2] + 2 * gap / 3)) }
  else
    local q = s[i - 1]
    local period = q and (p[1] - q[1]) or 2 * (p[2] - p[1])
    b = { p[1] + period, p[1] + period + (p[2] - p[1]) }
  end
  table.insert(s, i + 1, b)
  return sc:with { schedule = s }
end

-- the whole burn a.dir steps later (both ends)
function T.burn_shift(sc, a)
  local s = copy_sched(sc)
  local b = s[a.burn]
  if not b then error('schedule: no burn ' .. a.burn, 0) end
  local d = a.dir * steps.schedule
  s[a.burn] = { tonumber(num(b[1] + d)), tonumber(num(b[2] + d)), throttle = b.throttle }
  return sc:with { schedule = s }
end

function T.burn_del(sc, a)
  local i = a.burn
  local s = copy_sched(sc)
  if not s[i] then error('schedule: no burn ' .. i, 0) end
  table.remove(s, i)
  return sc:with { schedule = s }
end

-- the text an edit prompt starts with
function T.edit_text(sc, a)
  local path, burn, col = a.path, a.burn, a.col
  if path == 'schedule' then
    local b = (sc.schedule or {})[burn]
    return b and num(b[col + 1]) or ''
  end
  local v = value_of(sc, path)
  if type(v) == 'number' and math.type(v) ~= 'integer' then return num(v) end
  if v == nil then return '' end
  if byp[path] and byp[path].type == 'bank' and type(v) == 'table' then return show_bank(v) end
  if type(v) == 'table' then return '' end -- a table: a file name is typed
  return tostring(v)
end

-- a candidate (scenario object or table) -> the validated scenario object
-- and its source (tostring(sc), which sj.load reads back)
function T.accept(v)
  if type(v) ~= 'table' then error('scenario: expected a scenario (got ' .. type(v) .. ')', 0) end
  local sc = scenario(v)
  return sc, tostring(sc)
end

function T.source(sc) return tostring(sc) end
-- a scenario file; a file that is a script rather than a scenario is told
-- where scripts run
function T.load(path)
  local ok, r = pcall(load_file, path)
  if ok then return r end
  r = tostring(r)
  if smatch(r, "%(global '[%w_]+'%)") or smatch(r, "not available in scenario files") then
    r = r .. ' (scenario files are sandboxed; to run a script: skipjet run ' .. path .. ')'
  end
  error(r, 0)
end

-- a new scenario for a file that is not there yet: the defaults, named
-- after the file
function T.new(path)
  local stem = smatch(path, '([^/]*)$')
  stem = smatch(stem, '^(.-)%.lua$') or stem
  if stem == '' then stem = 'scenario' end
  return scenario { name = string.sub(stem, 1, 63) }
end
function T.preset(name) return preset(name) end
function T.copy(sc) return sc:copy() end
T.can_optimize = optimize ~= nil

function T.burns(sc) return #(sc.schedule or {}) end

-- what differs in a from b, briefly: "K 3.5", "K 3.5, mass 650 kg",
-- "K 3.5 and 2 more", "" when nothing does
function T.diff(a, b)
  local parts, more = {}, 0
  for _, f in ipairs(fields) do
    local va, vb = value_of(a, f.path), value_of(b, f.path)
    if not same(va, vb, 0) then
      if #parts < 2 then
        local unit = (type(va) == 'number' and f.unit ~= '-' and f.unit ~= '') and ' ' .. f.unit or ''
        parts[#parts + 1] = f.type == 'schedule' and fmt('schedule (%d burns)', #(va or {}))
          or (f.key .. ' ' .. show_field(f, va) .. unit)
      else more = more + 1 end
    end
  end
  local s = table.concat(parts, ', ')
  if more > 0 then s = s .. fmt(' and %d more', more) end
  return s
end

-- {==== the console's values, readably ====}

local REPR_DEPTH, REPR_ITEMS, REPR_LEN = 3, 40, 4000

local function is_ident(k) return type(k) == 'string' and smatch(k, '^[%a_][%w_]*$') ~= nil end

local repr
local function repr_table(v, depth, seen)
  if seen[v] then return '<cycle>' end
  if depth == 0 then return '{...}' end
  seen[v] = true
  local parts, n = {}, #v
  for i = 1, n do
    if #parts >= REPR_ITEMS then break end
    parts[#parts + 1] = repr(v[i], depth - 1, seen, true)
  end
  local keys = {}
  for k in pairs(v) do
    if not (math.type(k) == 'integer' and k >= 1 and k <= n) then keys[#keys + 1] = k end
  end
  table.sort(keys, function(a, b) return tostring(a) < tostring(b) end)
  for _, k in ipairs(keys) do
    if #parts >= REPR_ITEMS then parts[#parts + 1] = '...'; break end
    local key = is_ident(k) and k or '[' .. repr(k, 1, seen, true) .. ']'
    parts[#parts + 1] = key .. ' = ' .. repr(v[k], depth - 1, seen, true)
  end
  seen[v] = nil
  return '{' .. table.concat(parts, ', ') .. '}'
end

-- a value as the console shows it: tables nested to a depth, strings
-- quoted inside tables, anything with __tostring by it
repr = function(v, depth, seen, nested)
  local mt = type(v) == 'table' and getmetatable(v)
  if type(v) == 'string' then return nested and fmt('%q', v) or v end
  if type(v) ~= 'table' or (type(mt) == 'table' and rawget(mt, '__tostring')) or type(mt) == 'string' then
    return tostring(v)
  end
  return repr_table(v, depth, seen)
end

function T.repr(v)
  local s = repr(v, REPR_DEPTH, {}, false)
  if #s > REPR_LEN then s = string.sub(s, 1, REPR_LEN) .. ' ...' end
  return s
end

return T

--- skipjet.sensitivity (sj.sensitivity): which inputs matter.
--
-- sj.sensitivity(base, fields [, opts]): one-at-a-time effects. Each field
-- is moved to nominal - delta and nominal + delta with the others at their
-- nominal, on the batch engine (1 + 2 k flights for k fields).
--   fields  a list of paths (delta = opts.delta times |nominal|, default
--           0.01), or path -> delta (absolute, in the field's unit)
--   opts.sigma  a dispersions table as sj.montecarlo takes: delta = 1 sd
--           (normal, truncnormal) or the uniform's sd (hi - lo)/sqrt(12)
--   opts.outputs  default {"range"}; threads, run, optimize as sj.sweep
-- Returns {outputs, nominal = {output = value}, rows = {...}} with one row
-- per field, sorted by the size of its effect on the first output (the
-- order of a tornado chart): {field, nominal, delta, low, high, effects =
-- {output = {minus, plus, effect, elasticity}}}: effect = (plus - minus)/2,
-- elasticity = effect / nominal output * nominal input / delta.
--
-- sj.sensitivity(mc): rank correlations of a Monte Carlo result (its rows
-- kept): {outputs, inputs, rows = {{input, output, rho}, ...}} sorted by
-- |rho|, and rho[input][output] (Spearman's, ties at their mean rank).
local sj = require "skipjet"

local function resolve(base)
  if type(base) == "string" then
    if base:find("/") or base:match("%.lua$") then return sj.load(base) end
    return sj.preset(base)
  end
  return sj.scenario(base)
end

local function nominal_of(sc, path)
  if path == "engine.isp_scale" then return 1 end
  if path == "schedule.on" or path == "schedule.off" then return 0 end
  local g, k = path:match("^([%w_]+)%.([%w_]+)$")
  local v = g and type(sc[g]) == "table" and sc[g][k] or sc[path]
  if type(v) ~= "number" then error(("sensitivity: \"%s\" is not a numeric field"):format(path), 3) end
  return v
end

local function sd_of(spec, nominal, path)
  if type(spec) ~= "table" then error(("sensitivity: sigma[\"%s\"]: expected a dispersion"):format(path), 3) end
  local kind, rel = spec[1], spec.relative and math.abs(nominal) or 1
  if kind == "normal" or kind == "truncnormal" then return spec[2] * rel end
  if kind == "uniform" then
    if spec.relative then return (spec[3] - spec[2]) * math.abs(nominal) / math.sqrt(12) end
    return (spec[3] - spec[2]) / math.sqrt(12)
  end
  error(("sensitivity: sigma[\"%s\"]: unknown distribution %s"):format(path, tostring(kind)), 3)
end

local function ranks(v)
  local idx = {}
  for i = 1, #v do idx[i] = i end
  table.sort(idx, function(a, b) return v[a] < v[b] end)
  local r, i = {}, 1
  while i <= #idx do
    local j = i
    while j < #idx and v[idx[j + 1]] == v[idx[i]] do j = j + 1 end
    for k = i, j do r[idx[k]] = (i + j) / 2 end
    i = j + 1
  end
  return r
end

local function pearson(a, b)
  local n, ma, mb = #a, 0, 0
  for i = 1, n do ma, mb = ma + a[i], mb + b[i] end
  ma, mb = ma / n, mb / n
  local sab, saa, sbb = 0, 0, 0
  for i = 1, n do
    local da, db = a[i] - ma, b[i] - mb
    sab, saa, sbb = sab + da * db, saa + da * da, sbb + db * db
  end
  if saa == 0 or sbb == 0 then return 0 / 0 end
  return sab / math.sqrt(saa * sbb)
end

local function rank_correlations(mc)
  if not mc.rows_kept then error("sensitivity: the Monte Carlo result kept no rows (raise its keep)", 3) end
  local out = { inputs = mc.inputs, outputs = mc.outputs, rows = {}, rho = {}, units = mc.units }
  for _, inp in ipairs(mc.inputs) do
    out.rho[inp] = {}
    for _, o in ipairs(mc.outputs) do
      local xs, ys = {}, {}
      for _, r in ipairs(mc) do
        if r.ok then xs[#xs + 1], ys[#ys + 1] = r[inp], r[o] end
      end
      local rho = #xs > 2 and pearson(ranks(xs), ranks(ys)) or 0 / 0
      out.rho[inp][o] = rho
      out.rows[#out.rows + 1] = { input = inp, output = o, rho = rho }
    end
  end
  setmetatable(out, getmetatable(mc))
  table.sort(out.rows, function(a, b)
    local x, y = math.abs(a.rho), math.abs(b.rho)
    if x ~= x then x = -1 end
    if y ~= y then y = -1 end
    if x ~= y then return x > y end
    return a.input .. a.output < b.input .. b.output
  end)
  return out
end

local function one_at_a_time(base, fields, opts)
  opts = opts or {}
  local sc = resolve(base)
  local list = {}
  if fields[1] ~= nil then
    for _, p in ipairs(fields) do list[#list + 1] = { field = p } end
  else
    for p, d in pairs(fields) do list[#list + 1] = { field = p, delta = d } end
    table.sort(list, function(a, b) return a.field < b.field end)
  end
  if #list == 0 then error("sensitivity: no fields given", 3) end
  local inputs, nominal = {}, {}
  for j, f in ipairs(list) do
    inputs[j] = f.field
    nominal[j] = nominal_of(sc, f.field)
    f.nominal = nominal[j]
    if opts.sigma and opts.sigma[f.field] then f.delta = sd_of(opts.sigma[f.field], f.nominal, f.field) end
    f.delta = f.delta or (opts.delta or 0.01) * math.abs(f.nominal)
    if not (f.delta > 0) then
      error(("sensitivity: \"%s\": delta must be > 0 (got %s; give one for a zero nominal)"):format(f.field, tostring(f.delta)), 3)
    end
  end
  local values = { nominal }
  for j, f in ipairs(list) do
    for _, s in ipairs { -1, 1 } do
      local row = {}
      for k = 1, #list do row[k] = nominal[k] end
      row[j] = f.nominal + s * f.delta
      values[#values + 1] = row
    end
  end
  local outputs = opts.outputs or { "range" }
  local res = sj.batch({ base = sc, points = { inputs = inputs, values = values }, outputs = outputs, run = opts.run,
                         optimize = opts.optimize }, { threads = opts.threads, progress = opts.progress or false })
  if not res[1].ok then error("sensitivity: the nominal point failed: " .. res[1].error, 3) end
  local result = { outputs = outputs, nominal = {}, rows = {}, units = res.units }
  for _, o in ipairs(outputs) do result.nominal[o] = res[1][o] end
  for j, f in ipairs(list) do
    local lo, hi = res[2 * j], res[2 * j + 1]
    local row = { field = f.field, nominal = f.nominal, delta = f.delta, low = f.nominal - f.delta,
                  high = f.nominal + f.delta, effects = {}, ok = lo.ok and hi.ok, error = lo.error or hi.error }
    for _, o in ipairs(outputs) do
      local m, p = lo[o], hi[o]
      local e = (m and p) and (p - m) / 2 or 0 / 0
      local base_o = result.nominal[o]
      row.effects[o] = { minus = m, plus = p, effect = e,
                         elasticity = (base_o ~= 0 and f.nominal ~= 0) and e / base_o * f.nominal / f.delta or 0 / 0 }
    end
    result.rows[#result.rows + 1] = row
  end
  setmetatable(result, getmetatable(res))
  local first = outputs[1]
  table.sort(result.rows, function(a, b)
    local x, y = math.abs(a.effects[first].effect), math.abs(b.effects[first].effect)
    if x ~= x then x = -1 end
    if y ~= y then y = -1 end
    if x ~= y then return x > y end
    return a.field < b.field
  end)
  return result
end

return function(a, ...)
  if type(a) == "table" and a.stats and a.inputs then return rank_correlations(a) end
  return one_at_a_time(a, ...)
end

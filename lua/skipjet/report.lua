--- skipjet.report: print summaries and sweep rows as aligned tables.
--
--   local report = require "skipjet.report"
--   report.summary(tr)                       -- one flight, the main fields
--   report.table(rows, {"vehicle.K", "start.V", "range"})
--   report.table(rows, { {"range", "range [km]", 1e-3, "%.1f"}, "burns" })
--
-- A column is a field name, or {field, header, scale, format}. Values are
-- printed as given unless a scale or format is set. A name's header carries
-- its unit from the schemas (sj.summary_fields(), sj.fields(), sj.columns()):
-- "duration [s]"; lengths in metres (range, H_min, L, start.H, ...) are
-- shown in km.
-- opts.out: a file handle (default io.stdout); opts.title: a heading line.
local units = require "skipjet.units"

local M = {}

local function spec(c)
  if type(c) == "table" then
    return { field = c[1], header = c[2] or c[1], scale = c[3], fmt = c[4] }
  end
  local unit = units.of(c)
  if unit == "m" then return { field = c, header = c .. " [km]", scale = 1e-3, fmt = "%.1f" } end
  if unit and unit ~= "" and unit ~= "-" then return { field = c, header = ("%s [%s]"):format(c, unit) } end
  return { field = c, header = c }
end

local function cell(v, s)
  if v == nil then return "-" end
  if type(v) == "number" then
    if s.scale then v = v * s.scale end
    if s.fmt then return s.fmt:format(v) end
    if math.type(v) == "integer" then return tostring(v) end
    return ("%.6g"):format(v)
  end
  return tostring(v)
end

--- Prints rows (a list of tables) under the given columns.
function M.table(rows, columns, opts)
  opts = opts or {}
  local out = opts.out or io.stdout
  if not columns then
    columns = {}
    for k in pairs(rows[1] or {}) do columns[#columns + 1] = k end
    table.sort(columns)
  end
  local specs, width, cells = {}, {}, {}
  for i, c in ipairs(columns) do
    specs[i] = spec(c)
    width[i] = #specs[i].header
  end
  for r, row in ipairs(rows) do
    cells[r] = {}
    for i, s in ipairs(specs) do
      local t = cell(row[s.field], s)
      cells[r][i] = t
      if #t > width[i] then width[i] = #t end
    end
  end
  if opts.title then out:write(opts.title, "\n") end
  local line, rule = {}, {}
  for i, s in ipairs(specs) do
    line[i] = ("%" .. width[i] .. "s"):format(s.header)
    rule[i] = ("-"):rep(width[i])
  end
  out:write(table.concat(line, "  "), "\n", table.concat(rule, "  "), "\n")
  for r = 1, #rows do
    for i = 1, #specs do line[i] = ("%" .. width[i] .. "s"):format(cells[r][i]) end
    out:write(table.concat(line, "  "), "\n")
  end
end

--- Prints the main fields of a trajectory's (or a summary table's) summary.
function M.summary(tr, opts)
  opts = opts or {}
  local out = opts.out or io.stdout
  local s = type(tr) == "userdata" and tr.summary or tr.summary or tr
  local name = type(tr) == "userdata" and tr.scenario.name or opts.name or ""
  local lines = {
    { "range", ("%.1f km (basic %.1f, descent %.1f)"):format(s.range / 1e3, s.range_basic / 1e3, s.range_descent / 1e3) },
    { "duration", ("%.1f s"):format(s.duration) },
    { "burns", ("%d, %.1f s on, %.2f kg of fuel"):format(s.burns, s.burn_time, s.fuel_used) },
    { "mean speed", ("%.1f m/s"):format(s.mean_speed) },
    { "altitude", ("%.2f .. %.2f km"):format(s.H_min / 1e3, s.H_max / 1e3) },
    { "speed max", ("%.1f m/s"):format(s.V_max) },
    { "theta", ("%.2f .. %.2f deg"):format(s.theta_min, s.theta_max) },
    { "heat load Q", ("%.4g J/m^2 (q max %.4g Pa)"):format(s.Q, s.q_max) },
    { "end", s.end_reason },
  }
  if s.envelope and s.envelope.exits and s.envelope.exits > 0 then
    lines[#lines + 1] = { "envelope", ("outside the Isp table %d times, %.1f s (M %.2f..%.2f)"):format(
      s.envelope.exits, s.envelope.time, s.envelope.M_min, s.envelope.M_max) }
  end
  if name ~= "" then out:write(name, "\n") end
  for _, l in ipairs(lines) do out:write(("  %-12s %s\n"):format(l[1], l[2])) end
end

return M

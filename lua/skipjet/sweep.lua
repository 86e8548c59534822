--- skipjet.sweep: run a scenario over a grid of parameter values.
--
--   local sweep = require "skipjet.sweep"
--   local rows = sweep(sj.preset("fig6"), {
--       {"vehicle.K", {1.5, 2.5, 3.5}},
--       {"start.V", {500, 1000, 1500, 2000, 2500}},
--   }, { csv = "out/fig6.csv" })
--   for _, r in ipairs(rows) do print(r["vehicle.K"], r["start.V"], r.range) end
--
-- axes: a list of {path, values} (the first axis varies slowest), or a
-- table path -> values (axes then in alphabetical order of their paths).
-- opts:
--   run      function(scenario) -> trajectory or summary table; default sj.simulate
--   fields   summary fields to keep (default: all numeric and string fields)
--   csv      write the rows to this file (whole or not at all): the axes, then
--            `fields` or the summary's main quantities (sj.summary_fields()
--            with main = true), each header with its unit ("range [m]")
--   progress true/false; default: a progress line on stderr when the sweep
--            has more than 20 points and stderr is a terminal or SKIPJET_PROGRESS=1
--   keep_going  true: a failing point gives a row with ok = false and its
--            error message instead of stopping the sweep (default false)
-- Each row holds the axis values under their paths, the summary fields,
-- and ok = true.
local sj = require "skipjet"
local units = require "skipjet.units"

local M = {}

local function normalise_axes(axes)
  local list = {}
  if axes[1] ~= nil then
    for i, a in ipairs(axes) do
      if type(a) ~= "table" or type(a[1]) ~= "string" or type(a[2]) ~= "table" then
        error(("sweep: axis %d: expected {path, {values...}}"):format(i), 3)
      end
      list[#list + 1] = { path = a[1], values = a[2] }
    end
  else
    local paths = {}
    for p in pairs(axes) do paths[#paths + 1] = p end
    table.sort(paths)
    for _, p in ipairs(paths) do
      if type(axes[p]) ~= "table" then error(("sweep: axis %s: expected a list of values"):format(p), 3) end
      list[#list + 1] = { path = p, values = axes[p] }
    end
  end
  if #list == 0 then error("sweep: no axes given", 3) end
  for _, a in ipairs(list) do
    if #a.values == 0 then error(("sweep: axis %s has no values"):format(a.path), 3) end
  end
  return list
end

local function summary_of(result)
  if type(result) == "userdata" then return result.summary end
  if type(result) == "table" then return result.summary or result end
  error("sweep: run must return a trajectory or a summary table", 0)
end

local function is_tty_stderr()
  if os.getenv("SKIPJET_PROGRESS") == "1" then return true end
  if os.getenv("SKIPJET_PROGRESS") == "0" then return false end
  local ok, p = pcall(io.popen, "test -t 2 && echo y")
  if not ok or not p then return false end
  local r = p:read("*l")
  p:close()
  return r == "y"
end

--- Writes rows to path as CSV with a header (the given column order), each
--- column named with its unit when it has one.
function M.csv(rows, path, columns)
  if not columns then
    columns = {}
    local seen = {}
    for _, r in ipairs(rows) do
      for k, v in pairs(r) do
        if not seen[k] and (type(v) == "number" or type(v) == "string" or type(v) == "boolean") then
          seen[k] = true
          columns[#columns + 1] = k
        end
      end
    end
    table.sort(columns)
  end
  local tmp = path .. ".tmp"
  local f, err = io.open(tmp, "w")
  if not f then error(("sweep.csv: cannot write '%s': %s"):format(path, err), 2) end
  local head = {}
  for i, c in ipairs(columns) do
    local h = units.header(c)
    head[i] = h:find('[",\n]') and '"' .. h:gsub('"', '""') .. '"' or h
  end
  local out = { table.concat(head, ",") }
  for _, r in ipairs(rows) do
    local cells = {}
    for i, c in ipairs(columns) do
      local v = r[c]
      if type(v) == "number" then cells[i] = ("%.10g"):format(v)
      elseif v == nil then cells[i] = ""
      else cells[i] = '"' .. tostring(v):gsub('"', '""') .. '"' end
    end
    out[#out + 1] = table.concat(cells, ",")
  end
  local ok, werr = f:write(table.concat(out, "\n"), "\n")
  local cok = f:close()
  if not ok or not cok then
    os.remove(tmp)
    error(("sweep.csv: cannot write '%s': %s"):format(path, werr or "close failed"), 2)
  end
  local rok, rerr = os.rename(tmp, path)
  if not rok then
    os.remove(tmp)
    error(("sweep.csv: cannot write '%s': %s"):format(path, rerr), 2)
  end
  return #rows
end

function M.run(scenario, axes, opts)
  opts = opts or {}
  local list = normalise_axes(axes)
  local run = opts.run or sj.simulate
  local total = 1
  for _, a in ipairs(list) do total = total * #a.values end
  local progress = opts.progress
  if progress == nil then progress = total > 20 and is_tty_stderr() end
  local rows, idx, t0 = {}, {}, os.clock()
  for i = 1, #list do idx[i] = 1 end
  for n = 1, total do
    local patch, row = {}, {}
    for i, a in ipairs(list) do
      local v = a.values[idx[i]]
      patch[a.path] = v
      row[a.path] = v
    end
    local ok, res = pcall(function()
      return summary_of(run(scenario:with(patch)))
    end)
    if ok then
      row.ok = true
      for k, v in pairs(res) do
        if (not opts.fields) and (type(v) == "number" or type(v) == "string") then row[k] = v end
      end
      if opts.fields then for _, k in ipairs(opts.fields) do row[k] = res[k] end end
    elseif opts.keep_going then
      row.ok, row.error = false, tostring(res)
    else
      if progress then io.stderr:write("\n") end
      error(("sweep: point %d of %d (%s): %s"):format(n, total, tostring(scenario:with(patch).name), tostring(res)), 2)
    end
    rows[n] = row
    if progress then
      local el = os.clock() - t0
      io.stderr:write(("\rsweep %d/%d  %.0f%%  %.1f s elapsed, %.1f s left   "):format(
        n, total, 100 * n / total, el, el / n * (total - n)))
      if n == total then io.stderr:write("\n") end
    end
    -- next grid point: the last axis varies fastest
    for i = #list, 1, -1 do
      idx[i] = idx[i] + 1
      if idx[i] <= #list[i].values then break end
      idx[i] = 1
    end
  end
  if opts.csv then
    local cols = {}
    for _, a in ipairs(list) do cols[#cols + 1] = a.path end
    local extra = opts.fields
    if not extra then
      extra = {}
      for _, q in ipairs(sj.summary_fields()) do
        if q.main then extra[#extra + 1] = q.name end
      end
    end
    for _, k in ipairs(extra) do cols[#cols + 1] = k end
    if opts.keep_going then cols[#cols + 1] = "ok"; cols[#cols + 1] = "error" end
    M.csv(rows, opts.csv, cols)
  end
  return rows
end

return setmetatable(M, { __call = function(_, ...) return M.run(...) end })

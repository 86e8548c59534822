--- skipjet.sweep (sj.sweep): a scenario over a full grid of parameter
-- values, on the batch engine (sj.batch): every thread of the machine,
-- the same rows whatever the thread count.
--
--   local rows = sj.sweep(sj.preset("fig6"), {
--       {"vehicle.K", {1.5, 2.5, 3.5}},
--       {"start.V", {500, 1000, 1500, 2000, 2500}},
--   }, { csv = "out/fig6.csv" })
--   for _, r in ipairs(rows) do print(r["vehicle.K"], r["start.V"], r.range) end
--
-- axes: a list of {path, values} (the first axis varies slowest), or a
-- table path -> values (axes then in alphabetical order of their paths).
-- opts:
--   outputs (or fields)  summary fields to keep (default: the numeric ones
--            with main = true in sj.summary_fields())
--   run      "flight" (default), "optimize" (with opts.optimize, the options
--            of sj.optimize), or function(scenario, point) returning a
--            trajectory, a summary or a table of outputs (runs on one thread)
--   csv      write points.csv's rows to this file
--   threads, keep, progress, events: as sj.batch
--   keep_going  true: failing points give rows with ok = false and their
--            error; false (default): an error naming the first failing point
-- The result is a list of rows (each: index, the axis values under their
-- paths, the outputs, ok) with sj.batch's fields besides (stats, ...).
local sj = require "skipjet"
local opts_of = require "skipjet.batch_opts"
local units = require "skipjet.units"
local csv = require "skipjet.csv"

local M = {}

local numeric, main = {}, {}
for _, name in ipairs(sj._batch_outputs()) do numeric[name] = true end
for _, q in ipairs(sj.summary_fields()) do
  if q.main and numeric[q.name] then main[#main + 1] = q.name end
end

function M.run(scenario, axes, opts)
  opts = opts or {}
  if type(axes) ~= "table" then error("sweep: axes: expected a list of {path, values}", 2) end
  local plan = { base = scenario, grid = axes }
  local run = opts_of.split("sweep", opts, plan, { fields = true, keep_going = true })
  if not plan.outputs then
    local outs = {}
    for _, f in ipairs(opts.fields or main) do
      if numeric[f] then outs[#outs + 1] = f end
    end
    plan.outputs = outs
  end
  if run.progress == nil then run.progress = false end
  local res = sj.batch(plan, run)
  if not opts.keep_going and res.failed > 0 then
    for i, r in ipairs(res) do
      if not r.ok then error(("sweep: point %d of %d: %s"):format(i, res.n, r.error), 2) end
    end
  end
  return res
end

local function head_of(columns)
  local head = {}
  for i, c in ipairs(columns) do head[i] = units.header(c) end
  return head
end

--- Writes rows to path as CSV (skipjet.csv: whole or not at all, symlinks
--- written through, modes kept) with a header (the given column order),
--- each column named with its unit when it has one.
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
  -- one quoting rule and one way of writing files for every skipjet CSV
  local out = { csv.line(head_of(columns), #columns), "\n" }
  for _, r in ipairs(rows) do
    local cells = {}
    for i, c in ipairs(columns) do cells[i] = r[c] end
    out[#out + 1] = csv.line(cells, #columns)
    out[#out + 1] = "\n"
  end
  local ok, err = pcall(sj.write_file, path, out)
  if not ok then error("sweep.csv: " .. (tostring(err):gsub("^.-write_file: ", "")), 2) end
  return #rows
end

return setmetatable(M, { __call = function(_, ...) return M.run(...) end })

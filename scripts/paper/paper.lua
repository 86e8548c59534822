-- Shared by the scripts that reproduce the paper's figures: command-line
-- arguments, output files, and the key numbers each script reports.
--   skipjet run scripts/paper/figN.lua [OUTDIR] [--quick]
-- OUTDIR defaults to ./out/paper; --quick runs reduced grids and budgets
-- through the same code paths (the tests use it).
local sj = require "skipjet"

local P = {}

function P.args(...)
  local out, quick = "out/paper", false
  for _, a in ipairs { ... } do
    if a == "--quick" then quick = true elseif a:sub(1, 2) ~= "--" then out = a end
  end
  if os.getenv("SKIPJET_PAPER_QUICK") == "1" then quick = true end
  sj.mkdir(out)
  return out, quick
end

--- Writes a CSV file whole or not at all (sj.csv): columns is a list of
-- names, data a table of equal-length lists (by name).
function P.csv(path, columns, data)
  local rows = {}
  for i = 1, #data[columns[1]] do
    local r = {}
    for j, c in ipairs(columns) do r[j] = data[c][i] end
    rows[i] = r
  end
  sj.csv.write(path, columns, rows)
  return path
end

--- Columns of a trajectory as plain tables, rows with t in [t0, t1].
function P.columns(tr, names, t0, t1)
  local out = {}
  local t = tr:column("t")
  local cols = {}
  for _, n in ipairs(names) do out[n] = {}; cols[n] = tr:column(n) end
  for i = 1, #t do
    local ti = t[i]
    if (not t0 or ti >= t0) and (not t1 or ti <= t1) then
      for _, n in ipairs(names) do out[n][#out[n] + 1] = cols[n][i] end
    end
  end
  return out
end

--- The key numbers of a figure: a list of
-- {what=, paper= (number or string or nil), skipjet= (number), unit=, note=}.
function P.key(figure, rows)
  print(("== %s"):format(figure))
  for _, r in ipairs(rows) do
    local paper = r.paper == nil and "-" or tostring(r.paper)
    local ratio = ""
    if type(r.paper) == "number" and r.paper ~= 0 then ratio = ("  (x%.2f)"):format(r.skipjet / r.paper) end
    print(("  %-46s paper %-10s skipjet %10.4g %s%s"):format(r.what, paper, r.skipjet, r.unit or "", ratio))
  end
  return { figure = figure, rows = rows }
end

--- First x where y crosses level (linear interpolation), or nil.
function P.crossing(xs, ys, level)
  for i = 2, #xs do
    if (ys[i - 1] - level) * (ys[i] - level) <= 0 and ys[i] ~= ys[i - 1] then
      return xs[i - 1] + (level - ys[i - 1]) * (xs[i] - xs[i - 1]) / (ys[i] - ys[i - 1])
    end
  end
end

--- Reads a CSV written by P.csv: a list of rows (numbers converted).
function P.read_csv(path)
  local f = io.open(path)
  if not f then return nil end
  local header, rows = nil, {}
  for line in f:lines() do
    local cells = {}
    for c in (line .. ","):gmatch("([^,]*),") do cells[#cells + 1] = c end
    if not header then header = cells else
      local r = {}
      for i, h in ipairs(header) do r[h] = tonumber(cells[i]) or cells[i] end
      rows[#rows + 1] = r
    end
  end
  f:close()
  return rows
end

--- Runs another figure's script (same folder) with the same arguments.
function P.run(name, ...)
  local dir = arg and arg[0] and arg[0]:match("^(.*)/") or "scripts/paper"
  local chunk = assert(loadfile(dir .. "/" .. name .. ".lua"))
  return chunk(...)
end

P.K = { 1.5, 2.5, 3.5 }
P.sj = sj
return P

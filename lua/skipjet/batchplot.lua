--- skipjet.batchplot: pictures of batch results (sj.batch, sj.sweep,
-- sj.sample, sj.montecarlo, sj.sensitivity), drawn by the gnuplot that
-- sj.plot uses (through sj.gnuplot, every string quoted, the data inline).
--
--   plot(result, spec) -> lines (text), the file name, then gnuplot's warnings
--
-- spec.kind:
--   "histogram" (default for samples) an output's histogram with its p05,
--               p50, p95 and mean marked; spec.bins (default sqrt(n) in 10..60)
--   "ecdf"      its empirical distribution function, the same marks
--   "scatter"   an output against an input (spec.input, default the first)
--   "tornado"   (default for sj.sensitivity results) the one-at-a-time
--               effects on an output, largest on top; of rank correlations too
--   "map"       (default for a grid of two inputs) an output over the grid
--               as a coloured map with contours (spec.x, spec.y: the inputs)
-- spec.output: the output drawn (default the first); spec.title; spec.png,
-- spec.svg, spec.pdf or spec.path: a file (whole or not at all); spec.text =
-- true or {w =, h =}: the picture as text lines (default 80 x 24); spec.size =
-- {w, h} in pixels (default 1000 x 700). Ranges are drawn in km, heat loads
-- in GJ/m^2, pressures in kPa, as sj.plot does.
local sj = require "skipjet"

local M = {}

local scales = { m = { 1e3, "km" }, ["J/m^2"] = { 1e9, "GJ/m^2" }, Pa = { 1e3, "kPa" } }

local function quote(s)
  s = tostring(s):gsub("[%c]", " ")
  if not s:find("'", 1, true) then return "'" .. s .. "'" end
  local parts = {}
  for piece in (s .. "'"):gmatch("([^']*)'") do parts[#parts + 1] = "'" .. piece .. "'" end
  return "(" .. table.concat(parts, ".\"'\".") .. ")"
end
M.quote = quote

local function num(v) return ("%.17g"):format(v) end

-- lengths in km only for ranges and altitudes (L, H), as sj.plot does
local function unit_of(res, name)
  local u = res.units and res.units[name] or ""
  local s = scales[u]
  local key = name:match("([^.]+)$")
  if s and (u ~= "m" or key:match("^range") or key:match("^H") or key:match("^L")) then return s[1], s[2] end
  return 1, u
end

local function label(res, name)
  local _, u = unit_of(res, name)
  return (u ~= "" and u ~= "-") and ("%s [%s]"):format(name, u) or name
end

local function values(res, name)
  if not res.rows_kept and #res == 0 then
    error(("batchplot: the result kept no rows to draw (run it with a larger keep)"), 3)
  end
  local f = unit_of(res, name)
  local v = {}
  for _, r in ipairs(res) do
    if r.ok and r[name] == r[name] and r[name] then v[#v + 1] = r[name] / f end
  end
  if #v == 0 then error(("batchplot: no values of \"%s\" (every point failed?)"):format(name), 3) end
  return v
end

local function quantile(sorted, p)
  local n = #sorted
  local h = p * (n - 1)
  local lo = math.floor(h)
  local a, b = sorted[lo + 1], sorted[math.min(lo + 2, n)]
  return a + (h - lo) * (b - a)
end

-- terminal and output lines of a spec: returns the commands, the file (or nil), its temporary
local function terminal(spec)
  local path = spec.png or spec.svg or spec.pdf or spec.path
  local w, h = 1000, 700
  if type(spec.size) == "table" then w, h = spec.size[1] or w, spec.size[2] or h end
  if path then
    local ext = path:match("%.(%w+)$")
    ext = ext and ext:lower()
    local tmp = path .. ".tmp"
    local term
    if ext == "png" then term = ("set term pngcairo size %d,%d noenhanced font 'sans,11'"):format(w, h)
    elseif ext == "svg" then term = ("set term svg size %d,%d noenhanced background rgb 'white'"):format(w, h)
    elseif ext == "pdf" then term = ("set term pdfcairo size %.3fin,%.3fin noenhanced"):format(w / 150, h / 150)
    else error(("batchplot: %s: use .png, .svg or .pdf"):format(path), 3) end
    return { term, "set output " .. quote(tmp) }, path, tmp
  end
  local tw, th = 80, 24
  if type(spec.text) == "table" then tw, th = spec.text.w or tw, spec.text.h or th end
  return { ("set term dumb size %d,%d mono feed noenhanced"):format(tw, th), "set output" }, nil, nil
end

local function datablock(name, rows)
  local out = { name .. " << EOD" }
  for _, r in ipairs(rows) do
    local cells = {}
    for i, v in ipairs(r) do cells[i] = type(v) == "number" and num(v) or v end
    out[#out + 1] = table.concat(cells, " ")
  end
  out[#out + 1] = "EOD"
  return table.concat(out, "\n")
end

local function marks(cmds, sorted, mean)
  local p = { { "p05", quantile(sorted, 0.05) }, { "p50", quantile(sorted, 0.5) }, { "p95", quantile(sorted, 0.95) },
              { "mean", mean } }
  for i, m in ipairs(p) do
    cmds[#cmds + 1] = ("set arrow %d from %s, graph 0 to %s, graph 1 nohead dt %d lw 1.5 lc rgb '%s'")
      :format(i, num(m[2]), num(m[2]), m[1] == "mean" and 1 or 2, m[1] == "mean" and "#c00000" or "#404040")
    cmds[#cmds + 1] = ("set label %d %s at %s, graph %.2f offset 1,0 front"):format(i, quote(("%s %.5g"):format(m[1], m[2])),
      num(m[2]), 0.95 - 0.06 * (i - 1))
  end
end

local function histogram(res, spec, cmds)
  local name = spec.output or res.outputs[1]
  local v = values(res, name)
  table.sort(v)
  local n = #v
  local nb = spec.bins or math.max(10, math.min(60, math.floor(math.sqrt(n))))
  local lo, hi = v[1], v[n]
  if hi == lo then lo, hi = lo - 0.5, hi + 0.5 end
  local w = (hi - lo) / nb
  local counts = {}
  for i = 1, nb do counts[i] = 0 end
  local s = 0
  for _, x in ipairs(v) do
    local k = math.min(nb, math.floor((x - lo) / w) + 1)
    counts[k] = counts[k] + 1
    s = s + x
  end
  local rows = {}
  for i = 1, nb do rows[i] = { lo + (i - 0.5) * w, counts[i] } end
  cmds[#cmds + 1] = datablock("$hist", rows)
  marks(cmds, v, s / n)
  cmds[#cmds + 1] = "set xlabel " .. quote(label(res, name))
  cmds[#cmds + 1] = "set ylabel 'points'"
  cmds[#cmds + 1] = ("set boxwidth %s\nset style fill solid 0.5 border -1\nset yrange [0:*]"):format(num(w * 0.95))
  cmds[#cmds + 1] = ("plot $hist using 1:2 with boxes lc rgb '#4a78b0' title %s"):format(quote(("%d points"):format(n)))
end

local function ecdf(res, spec, cmds)
  local name = spec.output or res.outputs[1]
  local v = values(res, name)
  table.sort(v)
  local rows, s = {}, 0
  for i, x in ipairs(v) do rows[i] = { x, i / #v }; s = s + x end
  cmds[#cmds + 1] = datablock("$ecdf", rows)
  marks(cmds, v, s / #v)
  cmds[#cmds + 1] = "set xlabel " .. quote(label(res, name))
  cmds[#cmds + 1] = "set ylabel 'fraction of points at or below'\nset yrange [0:1]\nset key bottom right"
  cmds[#cmds + 1] = "plot $ecdf using 1:2 with steps lw 2 lc rgb '#4a78b0' title 'empirical CDF'"
end

local function scatter(res, spec, cmds)
  local name = spec.output or res.outputs[1]
  local inp = spec.input or res.inputs[1]
  if not inp then error("batchplot: scatter needs an input (the result has none)", 3) end
  local fx, fy = unit_of(res, inp), unit_of(res, name)
  local rows = {}
  for _, r in ipairs(res) do
    if r.ok then rows[#rows + 1] = { r[inp] / fx, r[name] / fy } end
  end
  if #rows == 0 then error("batchplot: no rows to draw", 3) end
  cmds[#cmds + 1] = datablock("$pts", rows)
  cmds[#cmds + 1] = "set xlabel " .. quote(label(res, inp))
  cmds[#cmds + 1] = "set ylabel " .. quote(label(res, name))
  cmds[#cmds + 1] = ("plot $pts using 1:2 with points pt 7 ps 0.5 lc rgb '#4a78b0' title %s"):format(quote(("%d points"):format(#rows)))
end

local function tornado(res, spec, cmds)
  local rows, ylab = {}, {}
  local xl
  if res.rho then
    local name = spec.output or res.outputs[1]
    local list = {}
    for _, r in ipairs(res.rows) do if r.output == name then list[#list + 1] = r end end
    for i, r in ipairs(list) do
      local y = #list - i
      rows[#rows + 1] = { 0, r.rho, y }
      ylab[#ylab + 1] = ("%s %d"):format(quote(r.input), y)
    end
    xl = ("rank correlation with %s"):format(name)
  else
    local name = spec.output or res.outputs[1]
    local f, u = unit_of(res, name)
    for i, r in ipairs(res.rows) do
      local e = r.effects[name]
      local y = #res.rows - i
      local lo, hi = (e.minus - res.nominal[name]) / f, (e.plus - res.nominal[name]) / f
      rows[#rows + 1] = { lo, hi, y }
      ylab[#ylab + 1] = ("%s %d"):format(quote(("%s -/+ %.3g"):format(r.field, r.delta)), y)
    end
    xl = ("change of %s%s from its nominal"):format(name, (u ~= "" and u ~= "-") and (" [" .. u .. "]") or "")
  end
  if #rows == 0 then error("batchplot: nothing to draw in the tornado", 3) end
  cmds[#cmds + 1] = datablock("$bars", rows)
  cmds[#cmds + 1] = "set ytics (" .. table.concat(ylab, ", ") .. ")"
  cmds[#cmds + 1] = ("set yrange [-0.7:%s]\nset xlabel %s\nset style fill solid 0.6 border -1\nset grid xtics\nset xzeroaxis lw 1.5")
    :format(num(#rows - 0.3), quote(xl))
  cmds[#cmds + 1] = "plot $bars using (($1+$2)/2):3:1:2:($3-0.35):($3+0.35) with boxxyerror lc rgb '#4a78b0' notitle"
end

local function map(res, spec, cmds)
  local name = spec.output or res.outputs[1]
  local xn, yn = spec.x or res.inputs[1], spec.y or res.inputs[2]
  if not (xn and yn) then error("batchplot: a map needs a grid of two inputs", 3) end
  local fx, fy, fz = unit_of(res, xn), unit_of(res, yn), unit_of(res, name)
  -- gnuplot's grid format: one block per x value, blank lines between
  local out, lastx = { "$grid << EOD" }, nil
  local ordered = {}
  for _, r in ipairs(res) do ordered[#ordered + 1] = r end
  table.sort(ordered, function(a, b)
    if a[xn] ~= b[xn] then return a[xn] < b[xn] end
    return a[yn] < b[yn]
  end)
  for _, r in ipairs(ordered) do
    if lastx ~= nil and r[xn] ~= lastx then out[#out + 1] = "" end
    lastx = r[xn]
    local z = r.ok and r[name] and num(r[name] / fz) or "NaN"
    out[#out + 1] = ("%s %s %s"):format(num(r[xn] / fx), num(r[yn] / fy), z)
  end
  out[#out + 1] = "EOD"
  cmds[#cmds + 1] = table.concat(out, "\n")
  cmds[#cmds + 1] = "set xlabel " .. quote(label(res, xn))
  cmds[#cmds + 1] = "set ylabel " .. quote(label(res, yn))
  cmds[#cmds + 1] = "set cblabel " .. quote(label(res, name))
  cmds[#cmds + 1] = "set view map\nset pm3d at b corners2color c1\nset contour base\nset cntrparam levels 8\nunset surface\nset key off"
  cmds[#cmds + 1] = "splot $grid using 1:2:3 with pm3d, $grid using 1:2:3 with lines lc rgb 'black'"
end

local kinds = { histogram = histogram, ecdf = ecdf, scatter = scatter, tornado = tornado, map = map }

function M.plot(res, spec)
  spec = spec or {}
  if type(res) ~= "table" then error("batchplot: a batch result is needed", 2) end
  local kind = spec.kind
  if not kind then
    if res.nominal or res.rho then kind = "tornado"
    elseif res.inputs and #res.inputs == 2 and res.kind == "grid" then kind = "map"
    else kind = "histogram" end
  end
  local draw = kinds[kind]
  if not draw then error(("batchplot: unknown kind \"%s\" (histogram, ecdf, scatter, tornado, map)"):format(tostring(kind)), 2) end
  local cmds, path, tmp = terminal(spec)
  table.insert(cmds, 1, "reset")
  if spec.title then cmds[#cmds + 1] = "set title " .. quote(spec.title) end
  cmds[#cmds + 1] = "set grid"
  draw(res, spec, cmds)
  cmds[#cmds + 1] = "set output\nreset"
  local ok, out, warn = pcall(sj.gnuplot, table.concat(cmds, "\n") .. "\n")
  if not ok then
    if tmp then os.remove(tmp) end
    error(out, 2)
  end
  if path then
    local rok, rerr = os.rename(tmp, path)
    if not rok then os.remove(tmp); error(("batchplot: cannot write %s: %s"):format(path, rerr), 2) end
    return path, warn
  end
  local lines = {}
  for line in tostring(out):gmatch("[^\n]*") do if #lines < ((type(spec.text) == "table" and spec.text.h) or 24) then lines[#lines + 1] = line end end
  while #lines > 0 and lines[#lines] == "" do lines[#lines] = nil end
  return lines, warn
end

return setmetatable(M, { __call = function(_, ...) return M.plot(...) end })

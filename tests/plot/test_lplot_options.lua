-- sj.plot's axis and style options through every output: gnuplot's dumb
-- text, braille text, PNG, SVG and PDF. The text outputs and the SVG (whose
-- labels are text) are read back; the PNG and PDF must be written whole.
-- User strings in the new fields stay inert (injection).
local here = arg[0]:match("^(.*)/") or "."
package.path = here .. "/../lua/?.lua;" .. package.path
local T = require "tap"
if arg[1] then package.cpath = arg[1] .. "/?.so;" .. package.cpath end
local sj = require "skipjet"
if not pcall(sj.gnuplot, "print 1") then
  T.skip("sj.plot options", "no gnuplot")
  T.done()
end

local dir = ("%s/skipjet-lplot-opt-%d"):format(os.getenv("TMPDIR") or "/tmp", math.random(1, 1e9))
os.execute("mkdir -p '" .. dir .. "'")
local function read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end

-- y = 10^(u/25) over u = 1..100: four decades
local u, w, w2 = {}, {}, {}
for i = 1, 100 do u[i] = i; w[i] = 10 ^ (i / 25); w2[i] = 2 * 10 ^ (i / 25) end
local one = { u = u, w = w, label = "first" }
local two = { u = u, w = w2, label = "second" }

-- every output kind: returns the text (lines joined, or the SVG) and a
-- description; PNG and PDF are checked for their signature
local kinds = { "dumb", "braille", "png", "svg", "pdf" }
local function draw(kind, data, spec)
  local s = {}
  for k, v in pairs(spec) do s[k] = v end
  s.panels = s.panels or "u:w"
  if kind == "dumb" or kind == "braille" then
    s.text = { w = 100, h = 30, braille = kind == "braille" }
    local l = sj.plot(data, s)
    return table.concat(l, "\n")
  end
  local path = ("%s/opt.%s"):format(dir, kind)
  os.remove(path)
  s[kind] = path
  s.size = { 900, 600 }
  sj.plot(data, s)
  local body = read(path) or ""
  if kind == "png" then return body:sub(1, 8) == "\137PNG\r\n\26\n" and "png" or "" end
  if kind == "pdf" then return body:sub(1, 5) == "%PDF-" and body:find("%%EOF", -1024, true) and "pdf" or "" end
  return body
end
local function svg_texts(svg)
  local t = {}
  for s in svg:gmatch("<text[^>]*>(.-)</text>") do t[#t + 1] = (s:gsub("<[^>]+>", "")) end
  return table.concat(t, "\n")
end
local function has(s, needle) return s:find(needle, 1, true) ~= nil end
-- a tic label as a whole number (not a part of a longer one)
local function tic(s, n) return s:find("%f[%d%.]" .. n .. "%f[^%d%.]") ~= nil end

for _, kind in ipairs(kinds) do
  local textual = kind == "dumb" or kind == "braille" or kind == "svg"
  local function view(s) return kind == "svg" and svg_texts(s) or s end

  -- logscale: powers of ten on y, no linear 2000/4000 steps
  local out = view(draw(kind, { one }, { logscale = "y" }))
  if textual then
    T.ok(tic(out, "100") and tic(out, "1000") and not tic(out, "2000") and not tic(out, "4000"),
         kind .. ": logscale = \"y\" labels powers of ten")
    local lin = view(draw(kind, { one }, {}))
    T.ok(tic(lin, "2000") or tic(lin, "4000"), kind .. ": and the linear axis does not")
  else
    T.ok(out == kind, kind .. ": logscale = \"y\" written")
  end

  -- xrange: the x axis from 20 to 60 only
  out = view(draw(kind, { one }, { xrange = { 20, 60 } }))
  if textual then
    T.ok(tic(out, "30") and tic(out, "50") and not tic(out, "80") and not tic(out, "90"),
         kind .. ": xrange = {20, 60}")
  else
    T.ok(out == kind, kind .. ": xrange written")
  end
  -- yrange with an open end, and nothing else changed
  out = view(draw(kind, { one }, { yrange = { nil, 2000 } }))
  if textual then T.ok(not tic(out, "8000") and not tic(out, "6000"), kind .. ": yrange = {nil, 2000}")
  else T.ok(out == kind, kind .. ": yrange written") end

  -- axis labels
  out = view(draw(kind, { one }, { xlabel = "the x label", ylabel = "the y label" }))
  if textual then
    T.ok(has(out, "the x label") and has(out, "the y label"), kind .. ": xlabel and ylabel drawn")
  else
    T.ok(out == kind, kind .. ": xlabel and ylabel written")
  end

  -- per-series style and markers: SVG names the point symbols it uses
  out = draw(kind, { one, two }, { style = { "points", "lines" } })
  local plain = draw(kind, { one, two }, { style = "lines" })
  if kind == "svg" then
    -- (the symbols' definitions refer to the odd-numbered ones)
    T.ok(out:find("#gpPt6", 1, true) and not plain:find("#gpPt6", 1, true), "svg: style per series puts points on one")
    local mk = draw(kind, { one, two }, { points = { "square", "triangle" } })
    T.ok(mk:find("#gpPt4", 1, true) and mk:find("#gpPt8", 1, true), "svg: markers per series (square, triangle)")
  elseif kind == "dumb" or kind == "braille" then
    T.ok(out ~= plain, kind .. ": style per series changes the drawing")
    -- (a marker is smaller than a braille cell: there, points alone show)
    local mk = draw(kind, { one, two }, kind == "dumb" and { points = true } or { style = "points" })
    T.ok(mk ~= plain, kind .. (kind == "dumb" and ": points = true" or ": style = \"points\"") .. " changes the drawing")
  else
    T.ok(out == kind and draw(kind, { one, two }, { points = { "square", "cross" } }) == kind,
         kind .. ": style and markers written")
  end

  -- grid on and off
  local on, off = draw(kind, { one }, { grid = true }), draw(kind, { one }, { grid = false })
  if kind == "svg" then
    T.ok(on:find("rgb(224, 224, 224)", 1, true) and not off:find("rgb(224, 224, 224)", 1, true),
         "svg: grid = true draws the grid, false does not")
  elseif kind == "dumb" or kind == "braille" then
    T.ok(on ~= off, kind .. ": grid = true draws a grid")
  else
    T.ok(on == kind and off == kind, kind .. ": grid written")
  end

  -- key position: the legend's first label left or right
  local function key_x(s)
    if kind == "svg" then
      local x = s:match("translate%((%d+)[^>]*>%s*<text[^>]*>first<") or s:match("translate%((%d+)[^)]*%)\"?[^>]*>first<")
      return tonumber(x), 900
    end
    for line in s:gmatch("[^\n]+") do
      local at = line:find("first", 1, true)
      if at then return utf8.len(line:sub(1, at)), 100 end
    end
  end
  local left = draw(kind, { one, two }, { key = "top left" })
  local right = draw(kind, { one, two }, { key = "top right" })
  if textual then
    local xl, wl = key_x(left)
    local xr = key_x(right)
    T.ok(xl and xr and xl < wl / 2 and xr > wl / 2,
         ("%s: key = \"top left\" / \"top right\" (at %s and %s)"):format(kind, xl, xr))
  else
    T.ok(left == kind and right == kind and draw(kind, { one, two }, { key = "below" }) == kind,
         kind .. ": key positions written")
  end

  -- injection through the new string fields: drawn, never run
  local pwned = dir .. "/pwned"
  local p = "x'; system('touch " .. pwned .. "'); '"
  out = view(draw(kind, { one }, { xlabel = p, ylabel = "''" .. p }))
  T.ok(not read(pwned) and (not textual or has(out, "system(")),
       kind .. ": a payload in xlabel/ylabel is drawn, not run")
end

-- engine bars of several flights stay inside the data's range: the H axis
-- of two flights that end on the ground starts at 0, not below it (the
-- bars once pushed it to -5 km), and the legend swatch is a bar colour
do
  local a = sj.simulate(sj.preset("fig7"))
  local b = sj.simulate(sj.preset("fig7"):with { vehicle = { K = 2.5 } })
  local svg = draw("svg", { a, b }, { panels = "L:H", labels = { "K = 3.5", "K = 2.5" } })
  local texts = svg_texts(svg)
  local negative = false
  -- (gnuplot writes a true minus, U+2212, in SVG tic labels)
  for t in texts:gmatch("[^\n]+") do
    if t:match("^%s*%-%d") or t:match("^%s*\226\136\146%d") then negative = true end
  end
  T.ok(has(texts, "engine on") and not negative, "svg: the bars of two flights leave the axes at 0 and above")
  T.ok(not svg:find("rgb(128, 128, 128)", 1, true), "svg: no grey swatch: the legend shows a bar colour")
  local lines = draw("dumb", { a, b }, { panels = "L:H", labels = { "K = 3.5", "K = 2.5" } })
  T.ok(not lines:find("%s%-%d+%s*|"), "dumb: no negative tic on the H axis")
end

-- errors name the field and the value
T.raises(function() sj.plot(one, { panels = "u:w", logscale = "z" }) end, "plot.logscale: unknown value \"z\"", "bad logscale")
T.raises(function() sj.plot(one, { panels = "u:w", xrange = { 5, 1 } }) end, "plot.xrange: the minimum must be below the maximum", "reversed xrange")
T.raises(function() sj.plot(one, { panels = "u:w", yrange = { 0 / 0, 1 } }) end, "plot.yrange.min: must be a finite number", "NaN yrange")
T.raises(function() sj.plot(one, { panels = "u:w", style = { "lines", "dots" } }) end, "plot.style[2]: unknown value \"dots\"", "bad style in a list")
T.raises(function() sj.plot(one, { panels = "u:w", points = { "blob" } }) end, "plot.points[1]: unknown value \"blob\"", "bad marker")
T.raises(function() sj.plot(one, { panels = "u:w", key = "middle" }) end, "plot.key: unknown value \"middle\"", "bad key position")
T.raises(function() sj.plot(one, { panels = "u:w", grid = "yes" }) end, "plot.grid: expected a boolean", "bad grid")

os.execute("rm -rf '" .. dir .. "'")
T.done()

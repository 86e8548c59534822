-- sj.plot and sj.gnuplot through the real program (`skipjet run`) or a
-- stock lua5.4 with the C module (arg[1] = the folder of skipjet.so):
-- files of the requested size and format, the text terminal, a Fig. 8
-- stack of the Fig. 7 preset, injection, gnuplot errors, a killed gnuplot,
-- tables and sweep rows, spec errors.
local here = arg[0]:match("^(.*)/") or "."
package.path = here .. "/../lua/?.lua;" .. package.path
local T = require "tap"
if arg[1] and os.getenv("SKIPJET_SANITIZED") == "1" then
  -- a sanitized module cannot load into an unsanitized interpreter
  T.skip("sj.plot from stock lua5.4", "sanitizer build")
  T.done()
end
if arg[1] then package.cpath = arg[1] .. "/?.so;" .. package.cpath end
local sj = require "skipjet"

if not pcall(sj.gnuplot, "print 1") then
  T.skip("sj.plot", "no gnuplot")
  T.done()
end

local dir = os.getenv("TMPDIR") or "/tmp"
dir = ("%s/skipjet-lplot-%d"):format(dir, math.random(1, 1e9))
os.execute("mkdir -p '" .. dir .. "'")

local function read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end

local function exists(path) return read(path) ~= nil end

local function png_size(path)
  local s = read(path)
  if not s or s:sub(1, 8) ~= "\137PNG\r\n\26\n" or s:sub(13, 16) ~= "IHDR" then return nil end
  return (">I4"):unpack(s, 17), (">I4"):unpack(s, 21)
end

local tr = sj.simulate(sj.preset("fig7"))

-- PNG of the requested size, SVG and PDF signatures
local out = dir .. "/lh.png"
local got = sj.plot(tr, { png = out, size = { 800, 600 }, title = "fig7" })
local w, h = png_size(out)
T.ok(got == out and w == 800 and h == 600, ("PNG 800x600 (IHDR %sx%s)"):format(w, h))
T.ok(sj.plot(tr, { path = dir .. "/d.png" }) and png_size(dir .. "/d.png") == 1200,
     "path by extension, default 1200 px wide")
sj.plot(tr, { svg = dir .. "/f.svg", panels = { "t:V" } })
local svg = read(dir .. "/f.svg") or ""
T.ok(svg:find("^<%?xml") and svg:find("<svg") and svg:find("</svg>%s*$"), "SVG header and end")
sj.plot(tr, { pdf = dir .. "/f.pdf", panels = { "t:V" } })
local pdf = read(dir .. "/f.pdf") or ""
T.ok(pdf:sub(1, 5) == "%PDF-" and pdf:find("%%EOF", -1024, true), "PDF signature and %%EOF")

-- Fig. 8: H, V and theta over t, stacked, of the Fig. 7 preset
local f8 = dir .. "/fig8.png"
sj.plot(tr, { panels = { "t:H", "t:V", "t:theta" }, png = f8, size = { 1200, 1000 },
              title = "Fig. 8: the Fig. 7 preset", refs = { { "H", 20000, "H min" }, { "theta", 10 } } })
w, h = png_size(f8)
T.ok(w == 1200 and h == 1000, "Fig. 8 stack written at 1200x1000")

-- text terminal: exactly h lines of w characters, control characters only with colour
local lines, log = sj.plot(tr, { text = { w = 90, h = 28, braille = false }, panels = { "L:H" } })
local okw, clean = true, true
for _, l in ipairs(lines) do
  if #l ~= 90 then okw = false end
  if l:find("[%c]") then clean = false end
end
T.ok(#lines == 28 and okw, ("text 90x28: %d lines, all 90 wide"):format(#lines))
T.ok(clean, "no control characters in a mono text plot")
T.ok(type(log) == "string", "the warnings come back as a string")
lines = sj.plot(tr, { text = { w = 70, h = 20, color = "ansi" } })
local esc = false
for _, l in ipairs(lines) do if l:find("\27[", 1, true) then esc = true end end
T.ok(#lines == 20 and esc, "colour asked: escape sequences present")
lines = sj.plot(tr, { text = { braille = false } })
T.ok(#lines == 24 and #lines[1] == 80, "text = {braille = false} is 80x24")
T.ok(not table.concat(lines):find("\226[\160-\163]"), "and has no braille characters")

-- braille (the default for text in a UTF-8 locale without NO_COLOR, as
-- the tests run): h lines of w cells, braille dots, labels as text
local utf8_ok = (os.getenv("LC_ALL") or os.getenv("LC_CTYPE") or os.getenv("LANG") or ""):lower():find("utf%-?8")
if utf8_ok and not os.getenv("NO_COLOR") then
  lines = sj.plot(tr, { text = true })
  local cells_ok, dots = true, 0
  for _, l in ipairs(lines) do
    if utf8.len(l) ~= 80 then cells_ok = false end
    for _ in l:gmatch("\226[\160-\163][\128-\191]") do dots = dots + 1 end
  end
  T.ok(#lines == 24 and cells_ok, "text = true: braille, 24 lines of 80 cells")
  local all = table.concat(lines, "\n")
  T.ok(dots > 500 and all:find("altitude H [km]", 1, true) and all:find("range L [km]", 1, true),
       ("braille dots (%d cells) with the axis labels as text"):format(dots))
  lines = sj.plot(tr, { text = { w = 100, h = 30, color = "ansi" } })
  T.ok(table.concat(lines):find("\27[34m", 1, true), "braille in colour: the series in blue")
else
  T.skip("braille by default", "not a UTF-8 locale, or NO_COLOR")
end
T.raises(function() sj.plot(tr, { text = { braille = 1 } }) end, "plot.text.braille: expected a boolean", "braille must be a boolean")

-- several trajectories overlaid, legend from labels
local k25 = sj.simulate(sj.preset("fig7"):with { vehicle = { K = 2.5 } })
lines = sj.plot({ tr, k25 }, { text = { w = 120, h = 30 }, labels = { "K = 3.5", "K = 2.5" } })
local legend = table.concat(lines, "\n")
T.ok(legend:find("K = 3.5", 1, true) and legend:find("K = 2.5", 1, true), "two flights with a legend")

-- injection: these titles draw as text and run nothing
local pwned = dir .. "/pwned"
local payloads = {
  "x'; system(\"touch " .. pwned .. "\"); '",
  "x\"; system(\"touch " .. pwned .. "\"); print \"",
  "x`touch " .. pwned .. "`y",
  "a\nsystem(\"touch " .. pwned .. "\")\n",
}
for i, p in ipairs(payloads) do
  local l = sj.plot(tr, { text = { w = 200, h = 30 }, title = p, labels = { p },
                          refs = { { "H", 30000, p } } })
  local all = table.concat(l, "\n")
  local shown = i == 3 and "x`touch" or "system("
  T.ok(not exists(pwned) and all:find(shown, 1, true), ("injection %d: drawn, not run"):format(i))
  sj.plot(tr, { png = dir .. "/inj.png", size = { 400, 300 }, title = p, font = p })
  T.ok(not exists(pwned), ("injection %d in a PNG runs nothing"):format(i))
end

-- gnuplot's errors come back as Lua errors with gnuplot's message
T.raises(function() sj.gnuplot("plot foo(x)") end, "undefined function: foo", "sj.gnuplot error")
local csv = dir .. "/h.dat"
local f = io.open(csv, "w")
f:write("V range\n1 2\n3 4\n")
f:close()
T.raises(function() sj.gnuplot({ "set term dumb", "set key autotitle columnhead",
                                 ("plot '%s' using 'V':'nosuch'"):format(csv) }) end,
         "gnuplot:", "a bad column name in sj.gnuplot")
T.ok(sj.gnuplot("print 6*7") == "42\n", "sj.gnuplot returns what gnuplot prints")

-- kill gnuplot between two plots: the second plot still works
local pid = tonumber((sj.gnuplot('print system("echo $PPID")')))
T.ok(pid and pid > 1, "gnuplot's pid " .. tostring(pid))
os.execute("kill -9 " .. pid)
local ok, l2 = pcall(sj.plot, tr, { text = { w = 60, h = 20 } })
T.ok(ok and #l2 == 20, "after kill -9 the next plot works" .. (ok and "" or (": " .. tostring(l2))))
local pid2 = tonumber((sj.gnuplot('print system("echo $PPID")')))
T.ok(pid2 and pid2 ~= pid, "on a new gnuplot")

-- tables: columns with a group, sweep rows
local V, range, K = {}, {}, {}
for _, k in ipairs { 1.5, 2.5, 3.5 } do
  for _, v in ipairs { 500, 1000, 1500, 2000, 2500 } do
    V[#V + 1], K[#K + 1] = v, k
    range[#range + 1] = k * 2e6 * math.sin(v / 3000 * math.pi)
  end
end
local sw = dir .. "/fig6.png"
sj.plot({ V = V, range = range, K = K }, { panels = "V:range", group = "K", png = sw,
                                           title = "range against speed" })
T.ok(png_size(sw) == 1200, "a table of columns grouped by K")
local rows = {}
for i = 1, #V do rows[i] = { ["start.V"] = V[i], range = range[i], ["vehicle.K"] = K[i], fuel = i > 7 and "48 %" or "36 %" } end
lines = sj.plot(rows, { panels = "start.V:range", group = "vehicle.K", text = { w = 100, h = 30 } })
local all = table.concat(lines, "\n")
T.ok(all:find("vehicle.K = 3.5", 1, true) and (all:find("V0 [m/s]", 1, true) or all:find("V₀ [m/s]", 1, true)),
     "sweep rows grouped by vehicle.K")
lines = sj.plot(rows, { panels = "start.V:range", group = "fuel", text = { w = 100, h = 30 } })
T.ok(table.concat(lines):find("48 %", 1, true), "rows grouped by a string field")
local cols = { t = tr:column("t"), H = tr:column("H") }
lines = sj.plot(cols, { panels = "t:H", text = { w = 60, h = 20 } })
T.ok(#lines == 20, "trajectory columns as a table")

-- spec errors name the field
T.raises(function() sj.plot(tr, { pnls = "L:H" }) end, "plot.pnls: unknown field", "unknown spec field")
T.raises(function() sj.plot(tr, { panels = "L:Hx", text = true }) end, "no series has a column 'Hx'", "unknown column")
T.raises(function() sj.plot(tr, { panels = "LH", text = true }) end, "must be \"x:y\"", "panel without a colon")
T.raises(function() sj.plot({ V = V, range = range }, { text = true }) end, "plot.panels: a table needs its panels", "table without panels")
T.raises(function() sj.plot(tr, { path = dir .. "/x.jpg" }) end, "cannot tell the format", "unknown extension")
T.raises(function() sj.plot(tr, { png = dir .. "/missing/x.png" }) end, "No such file or directory", "missing folder")
T.ok(not exists(dir .. "/missing/x.png"), "and nothing written")
T.raises(function() sj.plot(tr, { text = { w = 3, h = 20 } }) end, "plot.text.w", "too narrow")
T.raises(function() sj.plot({ V = { 1, 2 }, range = { 1 } }, { panels = "V:range" }) end, "differ in length", "ragged columns")
-- numbers that become C ints are range-checked first, with the value shown
-- (a cast of 1e300 is undefined; 2^33 + 80 must not wrap to 80)
T.raises(function() sj.plot(tr, { text = { w = 2^33 + 80, h = 24 } }) end, "plot.text: width 8589934672", "text width beyond int")
T.raises(function() sj.plot(tr, { text = { w = 80, h = 1e300 } }) end, "plot.text: height 1e+300", "text height of 1e300")
T.raises(function() sj.plot(tr, { text = { w = 80.5, h = 24 } }) end, "plot.text: width 80.5", "fractional text width")
T.raises(function() sj.plot(tr, { png = dir .. "/big.png", size = { 1e300, 100 } }) end, "plot.size: width 1e+300", "size of 1e300")
T.raises(function() sj.plot(tr, { png = dir .. "/big.png", size = { 600, -2^40 } }) end, "plot.size: height -1099511627776", "size of -2^40")
T.raises(function() sj.plot(tr, { text = true, layout = 1e300 }) end, "plot.layout: 1e+300", "layout of 1e300")
T.raises(function() sj.plot(tr, { text = true, layout = 0 / 0 }) end, "plot.layout: nan", "layout NaN")
T.raises(function() sj.plot(tr, { text = true, max_points = -1e19 }) end, "plot.max_points: -1e+19", "max_points of -1e19")
T.raises(function() sj.plot(tr, { text = true, font_size = 1 / 0 }) end, "plot.font_size: inf", "font_size of inf")
T.ok(not exists(dir .. "/big.png"), "and nothing written")
T.raises(function() sj.plot(42) end, "bad argument #1", "not plottable data")

os.execute("rm -rf '" .. dir .. "'")
T.done()

-- The paper scripts in quick mode (reduced grids and budgets, the same code
-- paths as the full runs): every PNG and CSV is written, and every key
-- number meets its own bound in tests/paper/expect_quick.lua (a golden
-- value; where skipjet agrees with the paper, also the paper's band). The
-- full-budget numbers are in share/doc/paper.md.
local here = arg[0]:match("^(.*)/") or "."
package.path = here .. "/../lua/?.lua;" .. package.path
local T = require "tap"
-- the scripts' own reports become TAP comments
local raw_print = print
print = function(...)
  local parts = {}
  for i = 1, select("#", ...) do parts[i] = tostring((select(i, ...))) end
  for line in (table.concat(parts, "\t") .. "\n"):gmatch("([^\n]*)\n") do raw_print("# " .. line) end
end
local pending = ""
io.stdout = setmetatable({
  write = function(self, ...)
    pending = pending .. table.concat({ ... })
    for line in pending:gmatch("([^\n]*)\n") do raw_print("# " .. line) end
    pending = pending:match("[^\n]*$")
    return self
  end,
}, { __index = function() return function() end end })
local root = arg[1] or "."
-- the paper's scripts run here in-process: their modules as `skipjet run` finds them
package.path = root .. "/scripts/paper/?.lua;" .. package.path
local dir = os.tmpname()
os.remove(dir)
assert(os.execute("mkdir -p " .. dir))
arg = { [0] = root .. "/scripts/paper/all.lua", dir, "--quick" }
local chunk = assert(loadfile(root .. "/scripts/paper/all.lua"))
local ok, results = pcall(chunk, dir, "--quick")
T.ok(ok and type(results) == "table", "all.lua --quick runs: " .. (ok and "ok" or tostring(results)))
if not ok then results = {} end

local function file(name)
  local f = io.open(dir .. "/" .. name, "rb")
  if not f then return nil end
  local s = f:read("*a")
  f:close()
  return s
end
for _, png in ipairs { "fig2.png", "fig3.png", "fig4.png", "fig5.png", "fig6a.png", "fig6b.png", "fig7.png",
                       "fig8.png", "fig9a.png", "fig9b.png", "fig10.png", "burya.png" } do
  local s = file(png)
  T.ok(s and s:sub(1, 8) == "\137PNG\r\n\26\n" and #s > 10000, png .. " is a PNG" .. (s and (" of %d bytes"):format(#s) or " (missing)"))
end
for _, csv in ipairs { "fig2_3_solid.csv", "fig2_3_hybrid.csv", "fig4.csv", "fig5.csv", "fig6.csv", "fig9.csv",
                       "fig10.csv", "burya.csv" } do
  local s = file(csv)
  local lines = s and select(2, s:gsub("\n", "")) or 0
  T.ok(s and lines >= 3, csv .. (" has a header and %d lines"):format(lines))
end
local summary = file("summary.md") or ""
T.ok(summary:find("| figure | quantity | paper | skipjet |", 1, true), "summary.md has the comparison table")

-- every key number against its bound; every bound has its number
local RTOL = 1e-9
local expect = dofile(here .. "/expect_quick.lua")
local seen = {}
local function full(v) return type(v) == "number" and ("%.17g"):format(v) or tostring(v) end
for _, r in ipairs(results) do
  local fe = expect[r.figure] or {}
  for _, k in ipairs(r.rows) do
    local id, v, e = r.figure .. ": " .. k.what, k.skipjet, fe[k.what]
    seen[id] = true
    local num = type(v) == "number" and v == v
    if not e then
      T.ok(false, ("%s = %s %s has a bound in expect_quick.lua"):format(id, full(v), k.unit or ""))
    elseif e.timing then
      T.ok(num and v >= 0, ("%s = %s %s (a timing: reported, never bounded)"):format(id, full(v), k.unit or ""))
    else
      local g = e.golden
      T.ok(num and math.abs(v - g) <= RTOL * math.abs(g),
        ("%s = %s %s, golden %s (rtol %g)"):format(id, full(v), k.unit or "", full(g), RTOL))
      if e.paper then
        local lo, hi, says = table.unpack(e.paper)
        T.ok(num and v >= lo and v <= hi, ("%s = %.4g %s within the paper's %s [%g, %g]"):format(id, v, k.unit or "",
          says, lo, hi))
      end
    end
  end
end
local figures = {}
for fig in pairs(expect) do figures[#figures + 1] = fig end
table.sort(figures)
for _, fig in ipairs(figures) do
  local whats = {}
  for what in pairs(expect[fig]) do whats[#whats + 1] = what end
  table.sort(whats)
  for _, what in ipairs(whats) do
    local id = fig .. ": " .. what
    if not seen[id] then T.ok(false, id .. ": the scripts report this key number") end
  end
end
os.execute("rm -rf " .. dir)
T.done()

-- The paper scripts in quick mode (reduced grids and budgets, the same code
-- paths as the full runs): every PNG and CSV is written, and every key
-- number is finite and in a plausible range. The full-budget numbers are in
-- share/doc/paper.md, not here.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/../lua/?.lua;" .. package.path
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
local dir = os.tmpname()
os.remove(dir)
assert(os.execute("mkdir -p " .. dir))
arg = { [0] = root .. "/scripts/paper/all.lua", dir, "--quick" }
local chunk = assert(loadfile(root .. "/scripts/paper/all.lua"))
local ok, err = pcall(chunk, dir, "--quick")
T.ok(ok, "all.lua --quick runs: " .. tostring(err or "ok"))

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

-- the key numbers: finite, and in the range the physics allows
local P = dofile(root .. "/scripts/paper/paper.lua")
local bounds = {
  ["Fig. 4"] = { 10, 100 }, ["Fig. 5"] = { 100, 1000 }, ["Fig. 6"] = { 1, 20000 },
  ["Fig. 9"] = { 0, 20000 }, ["Fig. 10"] = { 0.5, 100 }, ["Burya"] = { 0.1, 15000 },
}
for _, name in ipairs { "fig4", "fig5", "fig6", "fig9", "fig10", "burya" } do
  arg[0] = root .. "/scripts/paper/" .. name .. ".lua"
  local r = P.run(name, dir, "--quick")
  local b = bounds[r.figure]
  for _, k in ipairs(r.rows) do
    local v = k.skipjet
    local finite = type(v) == "number" and v == v and v > -math.huge and v < math.huge
    T.ok(finite and (not b or (v >= b[1] and v <= b[2])), ("%s %s = %s %s"):format(r.figure, k.what, tostring(v), k.unit or ""))
  end
end
os.execute("rm -rf " .. dir)
T.done()

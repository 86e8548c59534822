-- Runs every script that reproduces a figure of the paper and writes
-- summary.md (the key numbers, paper against skipjet) into the output folder.
-- Returns the key numbers (a list of {figure=, script=, rows=}; the tests
-- check them).
--   skipjet run scripts/paper/all.lua [OUTDIR] [--quick]
local P = require "paper"
local out, quick = P.args(...)
local args = { ... }

local scripts = { "fig2_3", "fig4", "fig5", "fig6", "fig7", "fig9", "fig10", "burya", "sensitivity", "throttle" }
local results, failed = {}, {}
for _, name in ipairs(scripts) do
  local t0 = os.clock()
  local ok, res = pcall(P.run, name, table.unpack(args))
  if not ok then
    io.stderr:write(("all: %s failed: %s\n"):format(name, tostring(res)))
    failed[#failed + 1] = name
  elseif type(res) == "table" and res.rows then
    res.script = name
    res.cpu_s = os.clock() - t0
    results[#results + 1] = res
  end
end

local function fmt(v)
  if type(v) == "number" then
    if v ~= v then return "nan" end
    return math.abs(v) >= 100 and ("%.0f"):format(v) or ("%.3g"):format(v)
  end
  return v == nil and "–" or tostring(v)
end
local lines = {
  "# skipjet against the paper" .. (quick and " (quick mode: reduced grids and budgets)" or ""),
  "",
  "Made by `skipjet run scripts/paper/all.lua` with skipjet " .. P.sj.version .. ".",
  "",
  "| figure | quantity | paper | skipjet | unit | ratio | note | script |",
  "|---|---|---|---|---|---|---|---|",
}
for _, r in ipairs(results) do
  for _, k in ipairs(r.rows) do
    local ratio = type(k.paper) == "number" and k.paper ~= 0 and ("%.2f"):format(k.skipjet / k.paper) or ""
    lines[#lines + 1] = ("| %s | %s | %s | %s | %s | %s | %s | %s.lua |"):format(r.figure, k.what, fmt(k.paper),
      fmt(k.skipjet), k.unit or "", ratio, k.note or "", r.script)
  end
end
if #failed > 0 then
  lines[#lines + 1] = ""
  lines[#lines + 1] = "Failed: " .. table.concat(failed, ", ")
end
local path = out .. "/summary.md"
P.sj.write_file(path, { table.concat(lines, "\n"), "\n" })
print("wrote " .. path)
if #failed > 0 then error("scripts failed: " .. table.concat(failed, ", "), 0) end
return results

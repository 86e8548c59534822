-- The flights whose rows tests/lua/test_rows.lua checks, and their rows
-- as text: `skipjet run tests/lua/rows_cases.lua` prints, per flight and
-- column, the row count and 13 rows spread over it (and the last) at full
-- precision. tests/lua/data/rows-eager.txt is this output as the flight
-- recorded rows while it flew (before rows were made on demand).
local sj = require "skipjet"

local M = {}

function M.cases()
  local b = sj.preset("fig7")
  local list = {}
  for _, p in ipairs { "fig7", "fig5", "fig6", "burya" } do list[#list + 1] = { p, sj.preset(p) } end
  local v = {
    { "rk2", { integrator = { method = "rk2", dt = 0.1 } }, fixed = true },
    { "rk4", { integrator = { method = "rk4", dt = 0.5 } }, fixed = true },
    { "rk4_rows_at_steps", { integrator = { method = "rk4", dt = 0.5 }, output = { dt = 0.5 } }, fixed = true },
    { "dop853", { integrator = { method = "dop853" } } },
    { "linear", { engine = { interp = "linear" } } },
    { "cutoff", { engine = { envelope = "cutoff" }, output = { dt = 5 } } },
    { "solid", { boost = { kind = "solid", fuel = 100 }, vehicle = { mass = 1000 }, output = { dt = 0.1 } } },
    { "cruise", { mode = "cruise" } },
    { "glide", { mode = "glide" } },
    { "nose", { vehicle = { nose_radius = 0.1 } } },
    { "dense", { output = { dt = 0.1 } } },
    { "coarse", { output = { dt = 37 } } },
  }
  for _, c in ipairs(v) do list[#list + 1] = { "fig7_" .. c[1], b:with(c[2]), fixed = c.fixed } end
  return list
end

-- lines "name column n" and "name column i value" for one trajectory
function M.lines(name, tr, out)
  for _, col in ipairs(sj.columns()) do
    local ok, c = pcall(tr.column, tr, col.name)
    if ok then
      local n = #c
      out[#out + 1] = ("%s %s n %d"):format(name, col.name, n)
      for i = 1, n, math.max(1, n // 13) do out[#out + 1] = ("%s %s %d %.17g"):format(name, col.name, i, c[i]) end
      if n > 0 then out[#out + 1] = ("%s %s %d %.17g"):format(name, col.name, n, c[n]) end
    end
  end
end

if arg and arg[0] and arg[0]:match("rows_cases%.lua$") then
  local out = {}
  for _, c in ipairs(M.cases()) do M.lines(c[1], sj.simulate(c[2]), out) end
  print(table.concat(out, "\n"))
end

return M

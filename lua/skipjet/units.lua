--- skipjet.units: the unit of a name, from the schemas.
--
--   local units = require "skipjet.units"
--   units.of("range")       --> "m"   (a summary quantity, sj.summary_fields())
--   units.of("vehicle.K")   --> "-"   (a scenario field, sj.fields())
--   units.of("theta")       --> "deg" (a trajectory column, sj.columns())
--   units.header("range")   --> "range [m]"; names without a unit stay as they are
local sj = require "skipjet"

local M = {}
local by_name

function M.of(name)
  if not by_name then
    by_name = {}
    for _, c in ipairs(sj.columns()) do by_name[c.name] = c.unit end
    for _, f in ipairs(sj.fields()) do by_name[f.path] = f.unit end
    for _, q in ipairs(sj.summary_fields()) do by_name[q.name] = q.unit end
  end
  return by_name[name]
end

function M.header(name)
  local u = M.of(name)
  if u and u ~= "" then return ("%s [%s]"):format(name, u) end
  return name
end

return M

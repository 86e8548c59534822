-- The optimiser prompt's options: the inside of a Lua table constructor,
-- as sj.optimize takes them (burns = 15, method = "adaptive",
-- constraints = { theta_max_basic = 10, theta_min_basic = -10 }),
-- evaluated with no global in reach and under an instruction budget.
-- Loaded into the UI's state (to check what was typed) and into the
-- optimiser's (to run it); returns the parsing function.
local load, pcall, error, sethook = load, pcall, error, debug.sethook
local _ENV <const> = nil

local function budget() error("optimiser options: take too long to evaluate", 0) end

return function(text)
  local f, err = load("return {" .. text .. " }", "=optimiser options", "t", {})
  if not f then error(err, 0) end
  sethook(budget, "", 1000000)
  local ok, r = pcall(f)
  sethook()
  if not ok then error(r, 0) end
  return r
end

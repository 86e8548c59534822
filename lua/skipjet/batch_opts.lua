--- skipjet.batch_opts (internal): splits the option tables of sj.sweep,
-- sj.sample and sj.montecarlo into a plan and sj.batch's run options.
local M = {}

local plan_keys = { outputs = true, events = true, run = true, optimize = true }
local run_keys = { threads = true, keep = true, csv = true, progress = true }

--- Copies the plan keys of opts into plan and returns the run options;
-- `own` lists the keys the caller reads itself; any other key is an error.
function M.split(what, opts, plan, own)
  local run = {}
  for k, v in pairs(opts or {}) do
    if plan_keys[k] then plan[k] = v
    elseif run_keys[k] then run[k] = v
    elseif not (own and own[k]) then
      error(("%s: unknown option \"%s\""):format(what, tostring(k)), 3)
    end
  end
  return run
end

return M

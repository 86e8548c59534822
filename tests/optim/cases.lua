-- The optimiser benchmark set (share/doc/optimisers.md): each case is a
-- scenario and the sj.optimize options that define the problem (burns,
-- parameterisation, constraints); methods, budgets and seeds are added by
-- whoever runs it (scripts/optim-campaign.lua, tests/optim/test_best_known.lua,
-- bench/bench_optim). Every case maximises the range.
--   fig7-{paper,direct}-{5,10,15}        the paper's Fig. 7 vehicle and start
--   fig7-{paper,direct}-{5,10,15}-theta  the same with theta held within
--                                        +-10 deg on the basic segment
--   fig9-v2500                           Fig. 9a's K = 3.5 curve at V0 2500 m/s
--                                        (360 kg of fuel), 8 burns
--   glide-ext                            Fig. 5's K = 3.5 glide (V0 1500 m/s,
--                                        H0 20 km) given 120 kg of fuel and
--                                        6 burns: the engine extends a glide,
--                                        no cruise
local M = {}

function M.list(sj)
  local fig7 = sj.preset("fig7")
  local cases = {}
  for _, theta in ipairs { false, true } do
    for _, param in ipairs { "paper", "direct" } do
      for _, burns in ipairs { 5, 10, 15 } do
        local name = ("fig7-%s-%d%s"):format(param, burns, theta and "-theta" or "")
        local opts = { burns = burns, param = param }
        if theta then opts.constraints = { theta_max_basic = 10, theta_min_basic = -10 } end
        cases[#cases + 1] = { name = name, scenario = fig7, opts = opts }
      end
    end
  end
  cases[#cases + 1] = { name = "fig9-v2500",
    scenario = fig7:with { name = "fig9a K3.5 V2500", vehicle = { K = 3.5, fuel = 360 }, start = { V = 2500 } },
    opts = { burns = 8, param = "paper" } }
  cases[#cases + 1] = { name = "glide-ext",
    scenario = fig7:with { name = "glide extension", vehicle = { K = 3.5, fuel = 120 }, start = { V = 1500 } },
    opts = { burns = 6, param = "paper" } }
  return cases
end

function M.find(sj, name)
  for _, c in ipairs(M.list(sj)) do if c.name == name then return c end end
  error(("no benchmark case '%s'"):format(name))
end

-- the options of one run: the case's, then the run's own
function M.options(case, extra)
  local o = {}
  for k, v in pairs(case.opts) do o[k] = v end
  for k, v in pairs(extra or {}) do o[k] = v end
  return o
end

return M

--- skipjet.montecarlo (sj.montecarlo): dispersions of scenario fields
-- about their nominal values, on the batch engine.
--
--   local mc = sj.montecarlo(sj.preset("fig7"), {
--     samples = 2000, seed = 11,
--     dispersions = {
--       ["vehicle.K"] = {"normal", 0.05},            -- sd about the nominal
--       ["vehicle.cx"] = {"uniform", 0.28, 0.32},    -- absolute bounds
--       ["vehicle.mass"] = {"normal", 0.01, relative = true},  -- 1 % of the nominal
--       ["engine.isp_scale"] = {"normal", 0.03},     -- the whole Isp table
--       ["schedule.on"] = {"normal", 2} },           -- each burn's on-time, s
--     outputs = {"range", "Q", "H_min"},
--     events = {"range < 5500e3", "H_min < 15e3"} })
--   print(mc.stats.range.mean, mc.stats.range.p05, mc.events["range < 5500e3"].p)
--
-- The table takes samples (required), seed (default 1), design "random"
-- (default), "lhs" or "sobol", dispersions (path -> {"normal", sd},
-- {"uniform", lo, hi} or {"truncnormal", sd, lo, hi}, relative = true for
-- fractions of the nominal), and sj.sweep's outputs, run, optimize,
-- events, threads, keep, csv, progress.
local sj = require "skipjet"
local opts_of = require "skipjet.batch_opts"

return function(base, mc)
  mc = mc or {}
  local plan = { base = base, montecarlo = { samples = mc.samples, seed = mc.seed, design = mc.design,
                                             dispersions = mc.dispersions } }
  local run = opts_of.split("montecarlo", mc, plan, { samples = true, seed = true, design = true, dispersions = true })
  return sj.batch(plan, run)
end

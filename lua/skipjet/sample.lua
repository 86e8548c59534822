--- skipjet.sample (sj.sample): a design of experiments over ranges of
-- scenario fields, on the batch engine.
--
--   local res = sj.sample(sj.preset("fig7"), {
--       ["vehicle.K"] = {2.5, 3.5}, ["start.V"] = {900, 1100} },
--     { n = 64, design = "lhs", seed = 3, outputs = {"range", "Q"} })
--
-- ranges: path -> {lo, hi} (inputs in alphabetical order of their paths),
-- each sampled uniformly. opts: n (required), design "lhs" (default),
-- "sobol" or "random", seed (default 1), and sj.sweep's outputs, run,
-- optimize, events, threads, keep, csv, progress.
local sj = require "skipjet"
local opts_of = require "skipjet.batch_opts"

return function(base, ranges, opts)
  opts = opts or {}
  local plan = { base = base, sample = { ranges = ranges, n = opts.n, design = opts.design, seed = opts.seed } }
  local run = opts_of.split("sample", opts, plan, { n = true, design = true, seed = true })
  return sj.batch(plan, run)
end

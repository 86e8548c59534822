-- Range against nose temperature: the Fig. 7 vehicle with a 10 cm nose
-- (vehicle.nose_radius; stagnation-point heating by Sutton-Graves and the
-- radiative-equilibrium wall temperature, share/doc/model.md), its engine
-- schedule optimised for range with no limit, then with the wall
-- temperature held below lower and lower limits (the optimiser's
-- T_wall_max constraint): how much range each limit costs, and where the
-- flight is when its nose is hottest.
-- usage: skipjet run scripts/examples/nose_temperature.lua [OUTDIR [EVALS]]
--        (writes OUTDIR/nose_temperature.png and .csv; default ./out, 4000
--        evaluations per optimisation: about 15 s on two cores)
local sj = require "skipjet"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
local evals = tonumber(arg and arg[2]) or 4000
sj.mkdir(out)

local sc = sj.preset("fig7"):with { vehicle = { nose_radius = 0.1, emissivity = 0.8 } }
local function optimise(limit)
  return sj.optimize(sc, { burns = 15, seed = 1, evals = evals, threads = 2,
                           constraints = limit and { T_wall_max = limit } or nil })
end

-- no limit first: the hottest nose the best range asks for, then limits
-- 50, 100 and 150 K below it (rounded to 10 K)
local free = optimise(nil)
local T_free = free.summary.T_wall_max
local runs = { { limit = nil, r = free } }
for _, below in ipairs { 50, 100, 150 } do
  local limit = math.floor((T_free - below) / 10) * 10
  runs[#runs + 1] = { limit = limit, r = optimise(limit) }
end

-- the time and altitude of the hottest row
local function hottest(tr)
  local T, t, H = tr:column("T_wall"), tr:column("t"), tr:column("H")
  local k = 1
  for i = 2, #T do if T[i] > T[k] then k = i end end
  return t[k], H[k]
end

local rows, csv_rows, trs, labels, refs = {}, {}, {}, {}, {}
for _, c in ipairs(runs) do
  local s = c.r.summary
  local t_hot, H_hot = hottest(c.r.trajectory)
  local lost = free.summary.range - s.range
  local label = c.limit and ("T_wall <= %d K"):format(c.limit) or "no limit"
  rows[#rows + 1] = { case = label, T_wall_max = s.T_wall_max, range = s.range, lost = lost,
                      lost_pct = 100 * lost / free.summary.range, H_min = s.H_min, t_hot = t_hot, H_hot = H_hot,
                      feasible = c.r.feasible and "yes" or "no" }
  csv_rows[#csv_rows + 1] = { c.limit or "", s.T_wall_max, s.range, lost, s.H_min, t_hot, H_hot, s.burns,
                              c.r.feasible and 1 or 0 }
  trs[#trs + 1] = c.r.trajectory
  labels[#labels + 1] = label
  if c.limit then refs[#refs + 1] = { "T_wall", c.limit, label } end
end
report.table(rows, { "case", { "T_wall_max", "T_wall max [K]", 1, "%.0f" }, "range",
                     { "lost", "range given up [km]", 1e-3, "%.1f" }, { "lost_pct", "[%]", 1, "%.1f" },
                     "H_min", { "t_hot", "hottest at t [s]", 1, "%.0f" }, { "H_hot", "H [km]", 1e-3, "%.1f" },
                     "feasible" },
             { title = ("fig7, nose radius 0.1 m, %d evaluations per optimisation"):format(evals) })
sj.csv.write(out .. "/nose_temperature.csv",
  { "T_wall_limit [K]", "T_wall_max [K]", "range [m]", "range_given_up [m]", "H_min [m]", "t_hottest [s]", "H_hottest [m]",
    "burns", "feasible" }, csv_rows)
print("wrote " .. out .. "/nose_temperature.csv")
for i = 2, #runs do -- a feasible optimum keeps its limit (to the constraint's eps)
  assert(not runs[i].r.feasible or runs[i].r.summary.T_wall_max <= runs[i].limit + 10, labels[i] .. ": the limit holds")
end
print("wrote " .. sj.plot(trs, { panels = { "L:H", "L:T_wall" }, labels = labels, refs = refs,
  png = out .. "/nose_temperature.png", title = "fig7: optimised range under nose-temperature limits" }))

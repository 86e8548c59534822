-- The paper's Fig. 10: heat load Q (the integral of rho V^3 / 2) against
-- range for constant-parameter cruise (Fig. 6) and optimised skip flight
-- (Fig. 9), K = 1.5, 2.5, 3.5; and the ratio (paper: about 10x lower for skip).
local P = require "paper"
local sj = P.sj
local out, quick = P.args(...)

-- reuse the Fig. 6 and Fig. 9 results of this output folder, or make them
local cruise = P.read_csv(out .. "/fig6.csv")
if not cruise then P.run("fig6", ...); cruise = P.read_csv(out .. "/fig6.csv") end
local skip = P.read_csv(out .. "/fig9.csv")
if not skip then P.run("fig9", ...); skip = P.read_csv(out .. "/fig9.csv") end

local rows, data = {}, { kind = {}, case = {}, K = {}, V = {}, range = {}, Q = {} }
local fuel_kg = { a = 360, b = 480 }
local function add(kind, r)
  -- one curve per kind, K and fuel load
  rows[#rows + 1] = { label = ("%s K = %.1f, %d kg fuel"):format(kind, r.K, fuel_kg[r.case] or 0),
                      kind = kind, K = r.K, case = r.case, range = r.range, Q = r.Q }
  for k, v in pairs { kind = kind, case = r.case, K = r.K, V = r.V, range = r.range, Q = r.Q } do
    data[k][#data[k] + 1] = v
  end
end
-- the cruise points of the K values and fuel cases that Fig. 9 has
local have = {}
for _, r in ipairs(skip) do have[r.K .. r.case] = true end
for _, r in ipairs(cruise) do if have[r.K .. r.case] then add("cruise", r) end end
for _, r in ipairs(skip) do add("skip", r) end
P.csv(out .. "/fig10.csv", { "kind", "case", "K", "V", "range", "Q" }, data)
table.sort(rows, function(a, b) return a.label < b.label or (a.label == b.label and a.range < b.range) end)
-- as in the paper: open markers for cruise, filled for skip flight; a
-- colour per K; circles for the smaller fuel load, squares for the larger;
-- a log axis so that the skip points, ten times lower, are not squashed
local colors, markers, seen = {}, {}, {}
local kcolor = { ["1.5"] = "#0072B2", ["2.5"] = "#D55E00", ["3.5"] = "#009E73" }
for _, r in ipairs(rows) do
  if not seen[r.label] then
    seen[r.label] = true
    colors[#colors + 1] = kcolor[("%.1f"):format(r.K)] or "#000000"
    markers[#markers + 1] = (r.kind == "cruise" and "open " or "") .. (r.case == "a" and "circle" or "square")
  end
end
sj.plot(rows, { panels = "range:Q", group = "label", style = "linespoints", points = markers, colors = colors,
                logscale = "y", key = "below", png = out .. "/fig10.png",
                title = "Fig. 10: heat load against range: cruise (open) and optimised skip flight (filled)" })

-- the heat load per km, cruise over skip: (1) between the longest-range
-- flight of each kind (same K and fuel: the cruise at its best speed, the
-- skip flight from its best V0), and (2) case by case at the same V0
local function best(list, K, case)
  local b
  for _, r in ipairs(list) do
    if r.K == K and r.case == case and (not b or r.range > b.range) then b = r end
  end
  return b
end
local key = {}
for _, K in ipairs(P.K) do
  for _, case in ipairs { "a", "b" } do
    local c, s = best(cruise, K, case), best(skip, K, case)
    if c and s and s.Q > 0 then
      key[#key + 1] = { what = ("%s K = %.1f: heat per km, cruise / skip, best flights"):format(case, K),
                        paper = 10, skipjet = (c.Q / c.range) / (s.Q / s.range), unit = "x",
                        note = ("cruise %.0f km at %d m/s, skip %.0f km from %d m/s"):format(
                          c.range / 1e3, c.V, s.range / 1e3, s.V) }
    end
  end
  local ratios = {}
  for _, s in ipairs(skip) do
    for _, c in ipairs(cruise) do
      if s.K == K and c.K == K and c.V == s.V and c.case == s.case and s.Q > 0 then
        ratios[#ratios + 1] = (c.Q / c.range) / (s.Q / s.range)
      end
    end
  end
  if #ratios > 0 then
    table.sort(ratios)
    key[#key + 1] = { what = ("K = %.1f: heat per km, cruise / skip, same V0 (median)"):format(K), paper = 10,
                      skipjet = ratios[math.ceil(#ratios / 2)], unit = "x", note = ("%d cases"):format(#ratios) }
  end
end
return P.key("Fig. 10", key)

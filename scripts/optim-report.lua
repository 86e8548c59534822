-- Tables and data profiles from a campaign's runs (scripts/optim-campaign.lua):
--
--   skipjet run scripts/optim-report.lua OUT
--
-- reads OUT/runs.tsv and tests/optim/best_known.lua and writes OUT/report.md
-- (per case and budget: each method's median best range, its spread over
-- the seeds, how many seeds reached 99 % and 99.9 % of the best known, the
-- median evaluations to get there, taken from the largest budget's runs)
-- and OUT/data-profile-99.png, OUT/data-profile-999.png: for each method the
-- fraction of (case, seed) problems solved to that level against
-- evaluations, the COCO/BBOB way of comparing optimisers. The best known of
-- a case is the larger of the stored one and the best of the runs.
package.path = (arg and arg[0] and arg[0]:match("^(.*)/") or "scripts") .. "/../tests/optim/?.lua;" .. package.path
local sj = require "skipjet"
local out = ...
assert(out, "usage: skipjet run scripts/optim-report.lua OUT")

local ok_bk, stored = pcall(require, "best_known")
stored = ok_bk and stored or {}

local runs, best, order_c, order_m, seen_c, seen_m = {}, {}, {}, {}, {}, {}
for line in io.lines(out .. "/runs.tsv") do
  local c, m, b, s, km, ev, wall, trace = line:match("^([^\t]+)\t([^\t]+)\t(%d+)\t(%d+)\t([^\t]+)\t(%d+)\t([^\t]+)\t?(.*)$")
  if c then
    local r = { case = c, method = m, budget = tonumber(b), seed = tonumber(s), km = tonumber(km), trace = {} }
    if r.km ~= r.km then r.km = nil end
    for e, v in (trace or ""):gmatch("(%d+):([%d.]+)") do r.trace[#r.trace + 1] = { tonumber(e), tonumber(v) } end
    runs[#runs + 1] = r
    if not seen_c[c] then seen_c[c] = true; order_c[#order_c + 1] = c end
    if not seen_m[m] then seen_m[m] = true; order_m[#order_m + 1] = m end
    if r.km and r.km > (best[c] or 0) then best[c] = r.km end
  end
end
for c, e in pairs(stored) do
  if type(e) == "table" and e.range_km and e.range_km > (best[c] or 0) then best[c] = e.range_km end
end

local function median(v)
  if #v == 0 then return nil end
  table.sort(v)
  local n = #v
  return n % 2 == 1 and v[(n + 1) / 2] or 0.5 * (v[n / 2] + v[n / 2 + 1])
end

local function first_reach(r, level)
  for _, p in ipairs(r.trace) do if p[2] >= level then return p[1] end end
  return nil
end

local budgets, seen_b = {}, {}
for _, r in ipairs(runs) do
  if not seen_b[r.budget] then seen_b[r.budget] = true; budgets[#budgets + 1] = r.budget end
end
table.sort(budgets)
local top = budgets[#budgets]

local md = { "# Optimiser campaign", "",
  ("%d runs; best known per case = max(stored, best of the runs). `reach` counts seeds at 99 %% / 99.9 %% " ..
   "of the best known; `evals99`, `evals999`: median evaluations to get there in the %d-evaluation runs " ..
   "(`-` when fewer than half the seeds got there)."):format(#runs, top), "" }
for _, c in ipairs(order_c) do
  md[#md + 1] = ("## %s (best known %.1f km)"):format(c, best[c] or 0)
  md[#md + 1] = ""
  md[#md + 1] = "| method | budget | median km | min–max km | reach 99 % | reach 99.9 % | evals99 | evals999 |"
  md[#md + 1] = "|---|---|---|---|---|---|---|---|"
  for _, m in ipairs(order_m) do
    for _, b in ipairs(budgets) do
      local kms, n, r99, r999, e99, e999 = {}, 0, 0, 0, {}, {}
      for _, r in ipairs(runs) do
        if r.case == c and r.method == m and r.budget == b then
          n = n + 1
          kms[#kms + 1] = r.km or 0
          if r.km and r.km >= 0.99 * best[c] then r99 = r99 + 1 end
          if r.km and r.km >= 0.999 * best[c] then r999 = r999 + 1 end
          if b == top then
            e99[#e99 + 1] = first_reach(r, 0.99 * best[c]) or math.huge
            e999[#e999 + 1] = first_reach(r, 0.999 * best[c]) or math.huge
          end
        end
      end
      if n > 0 then
        local lo, hi = math.huge, -math.huge
        for _, v in ipairs(kms) do lo = math.min(lo, v); hi = math.max(hi, v) end
        local function ev(v)
          local x = median(v)
          return (x and x < math.huge) and ("%d"):format(x) or "-"
        end
        md[#md + 1] = ("| %s | %d | %.1f | %.1f–%.1f | %d/%d | %d/%d | %s | %s |"):format(m, b, median(kms), lo, hi,
          r99, n, r999, n, b == top and ev(e99) or "", b == top and ev(e999) or "")
      end
    end
  end
  md[#md + 1] = ""
end
local f = assert(io.open(out .. "/report.md", "w"))
f:write(table.concat(md, "\n"), "\n")
f:close()

-- data profiles over the largest budget's runs
for _, lv in ipairs { { 0.99, "99" }, { 0.999, "999" } } do
  local series, labels = {}, {}
  for _, m in ipairs(order_m) do
    local reach, total = {}, 0
    for _, r in ipairs(runs) do
      if r.method == m and r.budget == top then
        total = total + 1
        reach[#reach + 1] = first_reach(r, lv[1] * best[r.case]) or math.huge
      end
    end
    if total > 0 then
      local evals, frac = {}, {}
      local e = 100
      while true do
        local k = 0
        for _, x in ipairs(reach) do if x <= e then k = k + 1 end end
        evals[#evals + 1] = e
        frac[#frac + 1] = k / total
        if e >= top then break end
        e = math.min(e * 10 ^ 0.1, top)
      end
      series[#series + 1] = { evals = evals, solved = frac }
      labels[#labels + 1] = m
    end
  end
  if #series > 0 then
    sj.plot(series, { panels = "evals:solved", labels = labels, style = "lines",
      png = ("%s/data-profile-%s.png"):format(out, lv[2]),
      title = ("Data profile: fraction of (case, seed) problems within %s %% of the best known"):format(lv[1] * 100) })
  end
end
print(("report: %s/report.md, %s/data-profile-99.png, %s/data-profile-999.png"):format(out, out, out))

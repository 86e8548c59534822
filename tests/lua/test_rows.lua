-- Rows on demand: a trajectory keeps its flight's steps and makes its rows
-- when they are first asked for. They must be the rows the flight
-- recorded as it flew (tests/lua/data/rows-eager.txt, written by
-- rows_cases.lua before rows were made on demand): bit for bit for the
-- fixed-step methods (their rows at their dt are step ends), within the
-- integrator's tolerance for the adaptive ones (the same interpolant of the
-- same steps: bit for bit too, unless the steps themselves change).
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"
local rows_cases = require "rows_cases"

local dir = arg[0]:match("^(.*)/") or "."
local want = {}
for line in io.lines(dir .. "/data/rows-eager.txt") do want[line:match("^(%S+ %S+ %S+)")] = line:match("(%S+)$") end

for _, c in ipairs(rows_cases.cases()) do
  local name, sc = c[1], c[2]
  local out = {}
  rows_cases.lines(name, sj.simulate(sc), out)
  local worst, same, values, missing, scale = 0, 0, 0, 0, {}
  for _, line in ipairs(out) do
    local key, col, idx = line:match("^(%S+ (%S+) (%S+))")
    local w = want[key]
    if idx ~= "n" and w then
      scale[col] = math.max(scale[col] or 0, math.abs(tonumber(w)))
    end
  end
  for _, line in ipairs(out) do
    local key, col, idx = line:match("^(%S+ (%S+) (%S+))")
    local got, w = tonumber(line:match("(%S+)$")), want[key]
    if not w then
      missing = missing + 1
    elseif idx == "n" then
      if tonumber(w) ~= got then missing = missing + 1 end
    else
      w = tonumber(w)
      values = values + 1
      if w == got then same = same + 1 end
      local s = scale[col] > 0 and scale[col] or 1
      worst = math.max(worst, math.abs(got - w) / s)
    end
  end
  local tol = c.fixed and 0 or sc.integrator.rtol
  T.ok(missing == 0 and worst <= tol,
    ("%s: rows as the flight recorded them: counts equal, max relative difference %.3g (bound %g), %d of %d values bit-identical")
      :format(name, worst, tol, same, values))
end

-- rows at common instants of two output.dt are the same numbers: the
-- steps do not depend on the rows, and a row is the step's interpolant
for _, m in ipairs { { "rk4", { method = "rk4", dt = 0.5 } }, { "dopri5", { method = "dopri5" } } } do
  local base = sj.preset("fig7"):with { integrator = m[2] }
  local a = sj.simulate(base:with { output = { dt = 1 } })
  local b = sj.simulate(base:with { output = { dt = 0.5 } })
  local ta, tb = a:column("t"), b:column("t")
  local at = {}
  for i = 1, #tb do at[tb[i]] = i end
  local checked, diff = 0, 0
  for _, col in ipairs(sj.columns()) do
    local okc, ca = pcall(a.column, a, col.name)
    if okc then
      local cb = b:column(col.name)
      for i = 1, #ta do
        local j = at[ta[i]]
        if j then
          checked = checked + 1
          if ca[i] ~= cb[j] then diff = diff + 1 end
        end
      end
    end
  end
  T.ok(checked > 16 * 4000 and diff == 0,
    ("%s: rows at 1 s and at 0.5 s agree bit for bit at their %d common values (%d differ)"):format(m[1], checked, diff))
end

-- the summary is the flight's, made before any row; rows made once
do
  local sc = sj.preset("fig7")
  local early = sj.simulate(sc)
  local s0 = {}
  for k, v in pairs(early.summary) do s0[k] = v end
  local n = #early
  local H1 = early:column("H")[100]
  local late = sj.simulate(sc)
  local H2 = late:column("H")[100]
  local same = true
  for k, v in pairs(late.summary) do
    if type(v) == "number" and v ~= s0[k] then same = false end
  end
  T.ok(same and n == #late and n > 4000 and H1 == H2 and early.n == n,
    ("the summary does not depend on when rows are made (%d rows)"):format(n))
  T.ok(#sj.simulate(sc:with { output = { dt = 0 } }) == 0, "output.dt = 0: no rows")
  local count = 0
  for _ in early:rows() do count = count + 1 end
  T.ok(count == n and early[n].t == early:column("t")[n] and early[n + 1] == nil, "tr:rows(), tr[i] and #tr agree")
  T.ok(tostring(sj.simulate(sc)):find(n .. " rows", 1, true) ~= nil, "tostring(tr) counts the rows")
end

T.done()

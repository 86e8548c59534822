-- vehicle.bank as a schedule of nodes in time: bad input refused with a
-- message naming the node and its value; a schedule of one value flies the
-- constant bank bit for bit and a zero schedule the wings-level flight; the
-- heading change of a scheduled banked glide against an independent
-- quadrature of Vinh's heading equation along its rows; tostring round
-- trips; the TUI editor's row shows and edits it (its model, from the
-- schema's field type); plans vary a constant bank.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local big = {}
for i = 1, 33 do big[i] = { t = i, 1 } end
local bad = {
  { { { t = 0, 0 }, { t = 0, 5 } }, "vehicle.bank[2].t: times must increase (got 0 s after 0 s)" },
  { { { t = 10, 0 }, { t = 5, 5 } }, "vehicle.bank[2].t: times must increase (got 5 s after 10 s)" },
  { { { t = 0, 0 }, { t = 60, 90 } }, "vehicle.bank[2]: must be in (-90, 90) deg (got 90)" },
  { { { t = 0, -95 } }, "vehicle.bank[1]: must be in (-90, 90) deg (got -95)" },
  { { { t = 0, 0 / 0 } }, "vehicle.bank[1]: must be in (-90, 90) deg (got nan)" },
  { { { t = 0 / 0, 0 } }, "vehicle.bank[1].t: must be a finite time >= 0 s from the basic segment's start (got nan)" },
  { { { t = -1, 0 } }, "vehicle.bank[1].t: must be a finite time >= 0 s" },
  { big, "vehicle.bank: a schedule has 1 to 32 nodes (got 33)" },
  { {}, "vehicle.bank: a schedule has 1 to 32 nodes (got 0)" },
  { { { 10 } }, "vehicle.bank[1].t: expected a time in s (got nil)" },
  { { { t = 0 } }, "vehicle.bank[1][1]: expected a bank angle in deg (got nil)" },
  { { { t = 0, "10" } }, 'vehicle.bank[1][1]: expected a bank angle in deg (got string "10")' },
  { { { t = 0, 1, 2 } }, "vehicle.bank[1]: unexpected key 2 (expected {t = s, deg})" },
  { { { t = 0, 1, deg = 2 } }, 'vehicle.bank[1]: unexpected key string "deg" (expected {t = s, deg})' },
  { { 5 }, "vehicle.bank[1]: expected {t = s, deg} (got 5)" },
  { { x = 1 }, "vehicle.bank: a schedule has 1 to 32 nodes (got 0)" },
}
for _, c in ipairs(bad) do T.raises(function() sj.scenario { vehicle = { bank = c[1] } } end, c[2]) end
T.raises(function() sj.scenario { mode = "cruise", vehicle = { bank = { { t = 0, 0 }, { t = 9, 3 } } } } end,
  "vehicle.bank: a cruise flies wings level (got a schedule of 2 nodes not 0 throughout)")
local ok = pcall(sj.scenario, { mode = "cruise", vehicle = { bank = { { t = 0, 0 } } } })
T.ok(ok, "a cruise takes a schedule that is 0 throughout")
T.ok(pcall(sj.scenario, { vehicle = { bank = { { t = 0, 89.999 }, { t = 1, -89.999 } } } }), "a bank just short of 90 deg")

-- one value: the constant bank, bit for bit (the same summary and rows)
local glide = sj.preset("fig5")
local function same(a, b)
  for k, v in pairs(a.summary) do
    if type(v) == "number" and not (v == b.summary[k] or (v ~= v and b.summary[k] ~= b.summary[k])) then return false, k end
  end
  for _, c in ipairs { "t", "L", "H", "V", "theta", "lat", "lon", "heading" } do
    local x, y = a:column(c), b:column(c)
    if #x ~= #y then return false, c end
    for i = 1, #x do if x[i] ~= y[i] then return false, c end end
  end
  return true
end
local const = sj.simulate(glide:with { vehicle = { bank = 17.5 } })
for _, nodes in ipairs { { { t = 0, 17.5 } }, { { t = 250, 17.5 } }, { { t = 0, 17.5 }, { t = 100, 17.5 }, { t = 900, 17.5 } } } do
  local r, k = same(const, sj.simulate(glide:with { vehicle = { bank = nodes } }))
  T.ok(r, ("a schedule of %d node(s) all at 17.5 deg flies bank = 17.5 bit for bit%s"):format(#nodes,
    k and (" (differs in " .. k .. ")") or ""))
end
-- zero throughout: bank = 0, with rotation on (so both fly the 3-DOF model)
local rot = glide:with { earth = { rotation = true, lat0 = 40, azimuth = 30 } }
local r, k = same(sj.simulate(rot:with { vehicle = { bank = 0 } }),
  sj.simulate(rot:with { vehicle = { bank = { { t = 0, 0 }, { t = 300, 0 }, { t = 600, 0 } } } }))
T.ok(r, "a zero schedule flies bank = 0 bit for bit (rotating Earth)" .. (k and (" (differs in " .. k .. ")") or ""))
local flat = sj.simulate(glide:with { vehicle = { bank = { { t = 0, 0 }, { t = 300, 0 } } } })
T.ok(flat.summary.range == sj.simulate(glide).summary.range and flat.summary.lat_end == nil,
  "a zero schedule without rotation is the paper's flight (no 3-DOF model)")

-- the heading change against Vinh's heading equation over a sphere at rest,
--   V cos(theta) dpsi/dt = Y sin(sigma) / m + V^2 cos^2(theta) sin(psi) tan(lat) / r,
-- integrated by the trapezoidal rule along the rows with sigma(t) from the
-- nodes (linear, held at the ends): an integration independent of the
-- flight's direction cosines
local nodes = { { t = 0, 0 }, { t = 100, 25 }, { t = 300, 25 }, { t = 400, -10 } }
local tr = sj.simulate(glide:with { vehicle = { bank = nodes }, output = { dt = 0.5 } })
local s = tr.summary
local function sigma(tau)
  if tau <= nodes[1].t then return nodes[1][1] end
  for i = 2, #nodes do
    local a, b = nodes[i - 1], nodes[i]
    if tau <= b.t then return a[1] + (b[1] - a[1]) * (tau - a.t) / (b.t - a.t) end
  end
  return nodes[#nodes][1]
end
local R, d = 6371000, math.rad
local t, V, th, m, Y, H, lat, hd = tr:column("t"), tr:column("V"), tr:column("theta"), tr:column("m"),
  tr:column("Y"), tr:column("H"), tr:column("lat"), tr:column("heading")
local function rate(i)
  local c = math.cos(d(th[i]))
  return (Y[i] * math.sin(d(sigma(t[i] - s.t_basic))) / m[i]
    + V[i] ^ 2 * c * c * math.sin(d(hd[i])) * math.tan(d(lat[i])) / (R + H[i])) / (V[i] * c)
end
local psi = 0
for i = 2, #tr do psi = psi + 0.5 * (t[i] - t[i - 1]) * (rate(i) + rate(i - 1)) end
T.close(hd[#tr] - hd[1], math.deg(psi), 1e-4,
  ("heading change of the scheduled banked glide (%.4f deg) = the quadrature of Vinh's equation"):format(hd[#tr] - hd[1]))
-- and the turn follows the schedule: right while the bank is positive, left after
local i300 = 1
while t[i300] < s.t_basic + 300 do i300 = i300 + 1 end
T.ok(hd[i300] > 90 + 10 and hd[#tr] < hd[i300], ("right to %.1f deg at 300 s, back left to %.1f deg at the end"):format(
  hd[i300], hd[#tr]))

-- tostring round trips the nodes; sj.fields() tells the type
local sc = glide:with { vehicle = { bank = { { t = 0, 0 }, { t = 600, 20.5 }, { t = 1500, -3 } } } }
local back = sj.scenario(load(tostring(sc))())
T.ok(#back.vehicle.bank == 3 and back.vehicle.bank[2].t == 600 and back.vehicle.bank[2][1] == 20.5
  and back.vehicle.bank[3][1] == -3, "tostring(sc) round-trips the schedule")
T.ok(glide:with { vehicle = { bank = 5 } }.vehicle.bank == 5, "a number stays a number")
local info
for _, f in ipairs(sj.fields()) do if f.path == "vehicle.bank" then info = f end end
T.ok(info.type == "bank" and info.unit == "deg" and info.min == -90 and info.min_open and info.max_open,
  "sj.fields(): vehicle.bank is of type bank, deg, in (-90, 90)")

-- the TUI editor's model: the row shows the nodes, Enter edits them
local M = loadfile((arg[0]:match("^(.*)/tests/") or ".") .. "/src/tui/tui_model.lua")(sj)
local function row(x)
  for _, rw in ipairs(M.rows(x)) do if rw.path == "vehicle.bank" then return rw end end
end
T.ok(row(sc).value == "0:0, 600:20.5, 1500:-3" and row(glide).value == "0" and row(glide).unit == "deg",
  "the editor row shows a schedule as t:deg nodes, a constant in deg")
local e = M.edit(glide, { path = "vehicle.bank", text = "0:0, 600:20, 1500:0" })
T.ok(#e.vehicle.bank == 3 and e.vehicle.bank[2][1] == 20 and e.vehicle.bank[3].t == 1500, "typing nodes sets a schedule")
T.ok(M.edit_text(e, { path = "vehicle.bank" }) == "0:0, 600:20, 1500:0", "the edit prompt starts from the nodes")
T.ok(M.edit(e, { path = "vehicle.bank", text = "12" }).vehicle.bank == 12, "typing a number sets a constant again")
T.ok(M.nudge(glide:with { vehicle = { bank = 3 } }, { path = "vehicle.bank", dir = 1 }).vehicle.bank == 4,
  "a constant bank nudges by 1 deg")
T.raises(function() M.nudge(e, { path = "vehicle.bank", dir = 1 }) end, "vehicle.bank: cannot nudge this field")
T.raises(function() M.edit(glide, { path = "vehicle.bank", text = "0:0, 600:95" }) end,
  "vehicle.bank[2]: must be in (-90, 90) deg (got 95)")
T.raises(function() M.edit(glide, { path = "vehicle.bank", text = "0:0, x" }) end,
  'vehicle.bank: expected an angle in deg, or nodes "t:deg, t:deg, ..." (got "0:0, x")')
T.ok(M.diff(e, glide) == "bank 0:0, 600:20, 1500:0", "the change note names the nodes: " .. M.diff(e, glide))
-- a plan varies a constant bank; a base with a schedule is refused by name
local sw = sj.sweep(glide, { { "vehicle.bank", { 0, 10 } } }, { threads = 1 })
T.ok(sw.done == 2, "sj.sweep over vehicle.bank flies its points")
T.raises(function() sj.sweep(glide:with { vehicle = { bank = { { t = 0, 1 }, { t = 9, 2 } } } }, { { "vehicle.bank", { 0, 10 } } }) end,
  '"vehicle.bank": the base scenario\'s bank is a schedule of 2 nodes; a plan varies a constant bank')
T.done()

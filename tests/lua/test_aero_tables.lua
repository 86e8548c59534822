-- vehicle.cx_table / vehicle.K_table: a constant table flies as the
-- constant bit for bit; a glide with K linear in M against an independent
-- integration of the same equations (a classical RK4 written here); tables
-- from files; the summary's excursions; bad tables refused by name.
-- usage: skipjet run tests/lua/test_aero_tables.lua   (from the source root)
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local function same_flight(a, b)
  local ta, tb = sj.simulate(a), sj.simulate(b)
  if ta.summary.range ~= tb.summary.range or ta.summary.duration ~= tb.summary.duration then return false, "summary" end
  if #ta ~= #tb then return false, "row count" end
  for i = 1, #ta do
    for k, v in pairs(ta[i]) do if v ~= tb[i][k] then return false, ("row %d %s"):format(i, k) end end
  end
  return true, #ta .. " rows"
end

-- {==== constant tables: the constants, bit for bit ====}
local fig7 = sj.preset("fig7")
local ok, why = same_flight(fig7, fig7:with { vehicle = { K_table = { M = { 0, 4, 10 }, K = { 3.5, 3.5, 3.5 } } } })
T.ok(ok, "fig7 with a K table constant in M: the constant-K flight bit for bit (" .. why .. ")")
ok, why = same_flight(fig7, fig7:with { vehicle = { cx_table = { M = { 0, 10 }, H = { 0, 1e5 }, cx = { { 0.3, 0.3 }, { 0.3, 0.3 } } },
  cx_interp = "linear", cx_envelope = "extrapolate" } })
T.ok(ok, "and with a 2-D Cx table constant in M and H (" .. why .. ")")
local glide = sj.scenario { mode = "glide", vehicle = { fuel = 0, K = 2.5 }, start = { H = 30000, V = 1800 } }
ok, why = same_flight(glide, glide:with { vehicle = { K_table = { M = { 1, 2, 7 }, K = { 2.5, 2.5, 2.5 } } } })
T.ok(ok, "a glide with a constant K table: bit for bit (" .. why .. ")")

-- {==== a glide with K linear in M against an independent RK4 ====}
local R, S, cx, m = 6371000.0, math.pi * 0.5 ^ 2 / 4, 0.3, 600
local function K_of(M) return 1.5 + 0.4 * M end -- the table's line: nodes M 0 and 10
local function rhs(y)
  local L, H, V, th = y[1], y[2], y[3], y[4]
  local air, g = sj.atmosphere(H), sj.gravity(H)
  local X = cx * 0.5 * air.rho * V * V * S
  local Y = K_of(V / air.a) * X
  return { V * math.cos(th) * R / (R + H), V * math.sin(th), -X / m - g * math.sin(th),
    (Y / m - g * math.cos(th)) / V + V * math.cos(th) / (R + H) }
end
local y, dt, t_end = { 0, 30000, 1800, 0 }, 0.01, 150
for _ = 1, math.floor(t_end / dt + 0.5) do
  local k1 = rhs(y)
  local k2 = rhs { y[1] + dt / 2 * k1[1], y[2] + dt / 2 * k1[2], y[3] + dt / 2 * k1[3], y[4] + dt / 2 * k1[4] }
  local k3 = rhs { y[1] + dt / 2 * k2[1], y[2] + dt / 2 * k2[2], y[3] + dt / 2 * k2[3], y[4] + dt / 2 * k2[4] }
  local k4 = rhs { y[1] + dt * k3[1], y[2] + dt * k3[2], y[3] + dt * k3[3], y[4] + dt * k3[4] }
  for i = 1, 4 do y[i] = y[i] + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) end
end
local lin = glide:with { vehicle = { K_table = { M = { 0, 10 }, K = { 1.5, 5.5 } }, K_interp = "linear" },
  stop = { t_max = t_end }, integrator = { rtol = 1e-11, atol = 1e-11 } }
local tr = sj.simulate(lin)
local last = tr[#tr]
T.ok(last.t == t_end, "the glide flies to t = " .. t_end .. " s")
T.close(last.L, y[1], 1e-8, "range at 150 s against the RK4 of K = 1.5 + 0.4 M")
T.close(last.V, y[3], 1e-8, "speed at 150 s")
T.close(last.H, y[2], 1e-7, "altitude at 150 s")
T.close(math.rad(last.theta), y[4], 1e-6, "path angle at 150 s")
local cubic = sj.simulate(lin:with { vehicle = { K_interp = "cubic" } })
T.close(cubic[#cubic].L, y[1], 1e-8, "the cubic interpolation of the same line: the same flight")
local const = sj.simulate(glide:with { stop = { t_max = t_end }, integrator = { rtol = 1e-11, atol = 1e-11 } })
T.ok(math.abs(const[#const].L - y[1]) > 100, "(the constant K = 2.5 flies elsewhere: the table is in use)")

-- {==== the summary's excursions ====}
local s = tr.summary
T.ok(s.K_table and s.K_table.outside_time == 0 and s.cx_table == nil, "a K table's excursions in summary.K_table only")
local narrow = sj.simulate(glide:with { vehicle = { cx_table = { M = { 4, 6 }, cx = { 0.3, 0.3 } } } }).summary
T.ok(narrow.cx_table.outside_time > 0 and narrow.cx_table.M_min < 4 and narrow.cx_table.M_max > 5,
  ("a glide below the Cx table's M 4: time outside %.1f s, M %.2f to %.2f"):format(narrow.cx_table.outside_time,
    narrow.cx_table.M_min, narrow.cx_table.M_max))
T.ok(sj.simulate(glide).summary.K_table == nil, "no table, no excursion rows")

-- {==== files ====}
local dir, write = T.tmpdir()
write("cx.csv", "# Cx of M\nM,cx\n0,0.3\n10,0.3\n")
write("k2.csv", "M \\ H_km,0,100\n0,1.5,1.5\n10,5.5,5.5\n")
write("v.lua", 'return { mode = "glide", vehicle = { fuel = 0, cx_table = "cx.csv", K_table = "k2.csv", K_interp = "linear" },'
  .. ' start = { H = 30000, V = 1800 }, stop = { t_max = 150 }, integrator = { rtol = 1e-11, atol = 1e-11 } }')
local loaded = sj.load(dir .. "/v.lua")
T.ok(loaded.vehicle.cx_table.cx[2] == 0.3 and loaded.vehicle.K_table.H[2] == 1e5 and #loaded.vehicle.K_table.K[1] == 2,
  "tables of M and of M and H from a scenario file's folder")
local ftr = sj.simulate(loaded)
T.close(ftr[#ftr].L, y[1], 1e-8, "the file-table glide against the same RK4")
T.raises(function() sj.load(write("up.lua", 'return { vehicle = { cx_table = "../x.csv" } }')) end,
  'vehicle.cx_table: "../x.csv": a scenario or plan file reads tables only from its own folder and below (no ..)', "a path with ..")

-- {==== bad tables ====}
local bad = {
  { { M = { 1, 2 }, K = { 1, 2 } }, "vehicle.cx_table: unexpected key string \"K\" (expected M, cx and optionally H)" },
  { { M = { 1 }, cx = { 1 } }, "vehicle.cx_table.M: needs 2 to 32 values (got 1)" },
  { { M = { 2, 1 }, cx = { 1, 1 } }, "vehicle.cx_table.M[2]: must be in [0, 100] and increasing (got 1)" },
  { { M = { 1, 2 }, cx = { 0.3 } }, "vehicle.cx_table.cx: expected 2 values (one per M)" },
  { { M = { 1, 2 }, cx = { 0.3, 0 / 0 } }, "vehicle.cx_table.cx[2]: must be in [0, 10] (got nan)" },
  { { M = { 1, 2 }, cx = { 0.3, -1 } }, "vehicle.cx_table.cx[2]: must be in [0, 10] (got -1)" },
  { { M = { 1, 2 }, H = { 0, 1 }, cx = { { 1, 1 }, { 1 } } }, "vehicle.cx_table.cx[2]: expected 2 values (one per H)" },
  { { M = { 1, 2 }, H = { 0 }, cx = { { 1 }, { 1 } } }, "vehicle.cx_table.H: needs 2 to 32 values (got 1)" },
  { { M = { 1, "2" }, cx = { 1, 1 } }, 'vehicle.cx_table.M[2]: expected a number (got string "2")' },
  { 3, "vehicle.cx_table: expected a table {M=, cx=} or {M=, H=, cx=}, or a file name (got 3)" },
}
for _, b in ipairs(bad) do
  T.raises(function() sj.scenario { vehicle = { cx_table = b[1] } } end, b[2], b[2])
end
T.raises(function() sj.scenario { vehicle = { cx_envelope = "cutoff" } } end,
  'vehicle.cx_envelope: unknown value "cutoff" (expected extrapolate or clamp)', "no cutoff for a drag table")
T.raises(function() sj.scenario { vehicle = { K_table = write("k1.csv", "M,K\n1,2\n2,200\n") } } end,
  "vehicle.K_table.K[2]: must be in [0, 100] (got 200)", "a K out of range in a file")
T.raises(function() sj.scenario { vehicle = { K_table = dir .. "/missing.csv" } } end,
  'vehicle.K_table: cannot open "', "a missing file")
-- the TUI editor shows every table row, set or not, and Enter with a file's name sets it
local M = loadfile((arg[0]:match("^(.*)/tests/") or ".") .. "/src/tui/tui_model.lua")(sj)
local function row(sc, path)
  for _, r in ipairs(M.rows(sc)) do if r.path == path then return r end end
end
local f7 = sj.preset("fig7")
T.ok(row(f7, "vehicle.cx_table") and row(f7, "vehicle.cx_table").value == "none (the constant)",
  "an absent Cx table is a row of the editor, showing what flies instead")
T.ok(row(f7, "vehicle.K_table") and row(f7, "vehicle.K_table").value == "none (the constant)",
  "an absent K table is a row of the editor")
T.ok(row(f7, "engine.isp_table") and row(f7, "engine.isp_table").value == "none (Table 1)",
  "the Isp table row shows the built-in Table 1 when none is given")
T.ok(row(f7:with { engine = { isp = 3000 } }, "engine.isp_table") == nil, "a constant Isp has no table row")
local edited = M.edit(f7, { path = "vehicle.cx_table", text = dir .. "/cx.csv" })
T.ok(edited.vehicle.cx_table ~= nil and row(edited, "vehicle.cx_table").value == "custom table",
  "Enter on the absent table's row with a file's name sets the table")
T.ok(sj.simulate(edited).summary.range == sj.simulate(f7).summary.range,
  "a constant Cx table from the editor flies as the constant 0.3")
os.execute("rm -rf '" .. dir .. "'")
-- a plan that varies the constant a table replaces is refused by name (it would change nothing)
local ktab = glide:with { vehicle = { K_table = { M = { 1, 2, 7 }, K = { 2.5, 2.6, 2.7 } } } }
T.raises(function() sj.sweep(ktab, { { "vehicle.K", { 2, 3 } } }) end,
  '"vehicle.K": the base scenario has a vehicle.K_table, which replaces the constant; vary the table\'s values in the base instead')
T.raises(function() sj.montecarlo(glide:with { vehicle = { cx_table = { M = { 0, 10 }, cx = { 0.3, 0.3 } } } },
  { samples = 4, seed = 1, dispersions = { ["vehicle.cx"] = { "normal", 0.01 } } }) end,
  '"vehicle.cx": the base scenario has a vehicle.cx_table')
local sw = sj.sweep(ktab, { { "vehicle.cx", { 0.3, 0.31 } } }, { threads = 1 })
T.ok(sw.done == 2, "the constant that no table replaces is still varied")
T.done()

-- The Lua API through the real `skipjet run`: behaviour, error messages,
-- round trips, CSV files, the sandbox.
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

T.ok(type(sj.version) == "string" and sj.version:match("^%d+%.%d+%.%d+$"), "sj.version " .. sj.version)
T.ok(skipjet == sj, "skipjet is preloaded and global in mission scripts")

-- models
local a = sj.atmosphere(11000)
T.close(a.T, 216.774, 1e-4, "atmosphere T at 11 km")
T.close(a.rho, 0.364801, 1e-4, "atmosphere rho at 11 km")
T.close(sj.gravity(0), 9.80665, 1e-12, "gravity at sea level")
T.close(sj.isp(3.0, 2000), 11300, 1e-12, "isp at a table node")
T.close(sj.isp(3.0, 2000, "linear"), 11300, 1e-12, "isp linear at a node")
local v, out = sj.isp(8, 20000, { envelope = "cutoff" })
T.ok(v == 0 and out == true, "isp with an engine table: cutoff outside")
T.ok(select(2, sj.isp(4, 20000)) == false, "isp inside the table is not flagged")

-- scenarios: defaults, normalisation
local sc = sj.scenario { mode = "glide", vehicle = { fuel = 0 }, start = { V = 1500 } }
T.ok(sc.vehicle.mass == 600 and sc.vehicle.K == 3.5 and sc.stop.theta_max == 85, "defaults are filled")
T.ok(sc.start.V == 1500 and sc.mode == "glide", "given values are kept")
T.ok(sc.boost == nil, "no boost unless asked")
local b = sj.scenario { vehicle = { mass = 1000, fuel = 360 }, boost = { fuel = 400 } }
T.ok(b.boost.kind == "solid" and b.boost.theta0 == 60 and b.boost.thrust_ratio == 10, "boost defaults")

-- the schema: sj.fields() gives the defaults sj.scenario fills in
local plain, boosted = sj.scenario {}, sj.scenario { vehicle = { mass = 1000 }, boost = {} }
local agree, described, nfields = true, true, 0
for _, f in ipairs(sj.fields()) do
  nfields = nfields + 1
  local from = f.group == "boost" and boosted or plain
  local v = f.group == "" and from[f.key] or from[f.group][f.key]
  if f.type ~= "schedule" and f.type ~= "isp_table" and v ~= f.default then
    agree = false
    T.diag(f.path, tostring(v), tostring(f.default))
  end
  if type(f.doc) ~= "string" or #f.doc < 8 or type(f.unit) ~= "string" then described = false end
  if (f.type == "number" or f.type == "integer") and not (f.min <= f.default and f.default <= f.max)
    and not (f.zero and f.default == 0) then
    described = false
  end
end
T.ok(agree and nfields > 30, "sj.fields() defaults are sj.scenario{}'s (" .. nfields .. " fields)")
T.ok(described, "every field has a doc line and a unit; every number's default lies in [min, max]")
local fmass = sj.fields()[3]
T.ok(fmass.path == "vehicle.mass" and fmass.min == 0 and fmass.min_open and fmass.unit == "kg",
  "sj.fields() entries carry bounds and units")

-- tostring round trip
local p = sj.preset("fig7")
local src = tostring(p)
local back = sj.scenario(load(src)())
T.ok(tostring(back) == src, "tostring(sc) loads back to an equal scenario")
T.ok(#back.schedule == 15 and back.schedule[15][2] == 280 * 14 + 85, "schedule survives the round trip")
local weird = sj.scenario { name = 'a "quoted" [[name]]\\ ]==]', start = { theta = 1 / 3 } }
T.ok(tostring(sj.scenario(load(tostring(weird))())) == tostring(weird), "round trip with odd strings and numbers")
local nz = sj.scenario { start = { theta = -0.0 }, schedule = { { -0.0, 85 } } }
local nzback = sj.scenario(load(tostring(nz))())
T.ok(1 / nzback.start.theta == -math.huge and 1 / nzback.schedule[1][1] == -math.huge
  and tostring(nzback) == tostring(nz), "-0.0 keeps its sign through the round trip: " .. tostring(nz):match("theta = [^,]*"))
local long = {}
for i = 0, 14 do long[#long + 1] = { 280 * i + 0.123456789012345, 280 * i + 85.98765432109876 } end
local lsc = sj.scenario { schedule = long }
local lsrc = tostring(lsc)
local lback = sj.scenario(load(lsrc)())
T.ok(tostring(lback) == lsrc and lback.schedule[15][2] == long[15][2], "round trip of a long full-precision schedule")

-- :with leaves the original untouched
local k2 = p:with { vehicle = { K = 2.5 } }
T.ok(k2.vehicle.K == 2.5 and p.vehicle.K == 3.5, ":with changes the copy, not the original")
T.ok(k2.vehicle.mass == 600, ":with merges groups key by key")
local k3 = p:with { ["vehicle.K"] = 1.5, ["start.V"] = 1200 }
T.ok(k3.vehicle.K == 1.5 and k3.start.V == 1200 and p.start.V == 1000, ":with takes dotted paths")
local s2 = p:with { schedule = { { 0, 10 } } }
T.ok(#s2.schedule == 1 and #p.schedule == 15, ":with replaces the schedule")
local nb = b:with { boost = false }
T.ok(nb.boost == nil and b.boost ~= nil, ":with{boost = false} removes the boost")
T.raises(function() p:with { vehicle = { K = -2 } } end, "vehicle.K: must be >= 0 (got -2)", ":with validates")

-- bad inputs, each with its message
local bad = {
  { { vehicle = { mass = -5 } }, "vehicle.mass: must be > 0 (got -5)" },
  { { vehicle = { Kk = 3 } }, "vehicle.Kk: unknown field (did you mean K?)" },
  { { vehicl = {} }, "vehicl: unknown field (did you mean vehicle?)" },
  { { vehicle = { K = "x" } }, 'vehicle.K: expected a number (got string "x")' },
  { { mode = "skp" }, 'mode: unknown value "skp" (expected skip, cruise or glide)' },
  { { integrator = { method = "rk45" } }, 'integrator.method: unknown value "rk45" (expected rk2, rk4, dopri5 or dop853)' },
  { { schedule = { { 10, 5 } } }, "schedule[1]: off time must be > on time" },
  { { schedule = { { 0, 10 }, { 5, 20 } } }, "schedule[2]: intervals must be sorted and must not overlap" },
  { { schedule = { 5 } }, "schedule[1]: expected {on, off} (got 5)" },
  { { schedule = { { 0, "x" } } }, 'schedule[1][2]: expected a number (s) (got string "x")' },
  { { vehicle = { fuel = 700 } }, "vehicle.fuel: fuel (700 kg) must be less than vehicle.mass (600 kg)" },
  { { vehicle = { diameter = 0 } }, "vehicle.diameter: must be > 0 (got 0)" },
  { { vehicle = { K = -1 } }, "vehicle.K: must be >= 0 (got -1)" },
  { { start = { V = 0 / 0 } }, "start.V: must be a finite number" },
  { { start = { H = math.huge } }, "start.H: must be a finite number (got inf)" },
  { { integrator = { method = "rk2", dt = 0 } }, "integrator.dt: must be > 0 (got 0)" },
  { { engine = { isp = "foo" } }, 'engine.isp: unknown value "foo"' },
  { { engine = { isp = -3 } }, "engine.isp: must be >= 1 (got -3)" },
  -- below 1 m/s a cruise's fuel flow P / Isp overflowed: tau_max = inf
  { { engine = { isp = 4.9e-324 } }, "engine.isp: must be >= 1 (got 4.94066e-324)" },
  { { engine = { isp_table = { M = { 0, 10 }, H = { 0, 1e5 }, isp = { { 1e4, 1e4 }, { 1e4, 0.5 } } } } },
    "engine.isp_table.isp[2][2]: must be in [1, 100000] m/s (got 0.5)" },
  { { engine = { envelope = "cut" } }, 'engine.envelope: unknown value "cut" (expected extrapolate, clamp or cutoff)' },
  { { boost = { kind = "liquid" } }, 'boost.kind: unknown value "liquid" (expected solid or hybrid)' },
  { { vehicle = { mass = 1000 }, boost = { theta0 = 0 } }, "boost.theta0: must be in (0, 90] deg (got 0)" },
  { { vehicle = { mass = 1000 }, boost = { lift = "yes" } }, 'boost.lift: expected a boolean (got string "yes")' },
  { { stop = { theta_max = 120 } }, "stop.theta_max: must be in (0, 90] deg (got 120)" },
  { { start = { theta = 100 } }, "start.theta: must be in (-90, 90) deg (got 100)" },
  { { output = { dt = -1 } }, "output.dt: must be >= 0" },
  { { integrator = { max_steps = 1.5 } }, "integrator.max_steps: expected an integer (got 1.5)" },
  { { name = 5 }, "name: expected a string (got 5)" },
  { { [1] = 2 }, "scenario: field names must be strings (got 1)" },
  { { vehicle = 3 }, "vehicle: expected a table (got 3)" },
  { { vehicle = { mass = 1000 }, mode = "cruise", boost = {} }, "mode: cruise flies at start.H and start.V" },
  { { engine = { isp_table = { M = { 3 }, H = { 1, 2 }, isp = {} } } }, "engine.isp_table.M: needs 2 to 16 values" },
}
for _, c in ipairs(bad) do
  T.raises(function() sj.scenario(c[1]) end, c[2])
end
local slowest = sj.simulate(sj.scenario { mode = "cruise", engine = { isp = 1 } }).summary
T.ok(slowest.tau_max > 1 and slowest.tau_max < math.huge, "a cruise at the smallest Isp, 1 m/s, has a finite throttle: " .. slowest.tau_max)
T.raises(function() sj.scenario("x") end, "bad argument #1 to 'scenario'", "a non-table scenario")
T.raises(function() sj.simulate({ vehicle = { mass = -1 } }) end, "vehicle.mass: must be > 0 (got -1)",
  "simulate validates plain tables")
T.raises(function() sj.isp(3, 1000, "quad") end, 'isp: unknown model "quad"')
T.raises(function() sj.preset("nope") end, 'preset: unknown preset "nope"')
T.raises(function() sj.simulate(p):column("Hx") end, 'column: unknown column "Hx"')

-- simulation and trajectory objects
local tr = sj.simulate(p)
local s = tr.summary
for _, k in ipairs { "range", "range_basic", "range_descent", "duration", "burns", "burn_time", "fuel_used",
  "mean_speed", "H_min", "H_max", "V_max", "theta_min", "theta_max", "Q", "q_max", "heat_rate_max", "end_reason" } do
  T.ok(s[k] ~= nil, "summary." .. k .. " = " .. tostring(s[k]))
end
T.close(s.range, s.range_basic + s.range_descent, 1e-12, "range = basic + descent")
-- the summary's schema: every entry of the table has a row and every row an entry
local rows_of, in_table, described = {}, 0, true
for _, q in ipairs(sj.summary_fields()) do
  rows_of[q.path] = q
  if type(q.doc) ~= "string" or #q.doc < 5 or type(q.unit) ~= "string" then described = false end
end
local covered = true
for k, v in pairs(s) do
  if type(v) == "table" then
    for kk in pairs(v) do covered = covered and rows_of[k .. "." .. kk] ~= nil; in_table = in_table + 1 end
  else
    covered = covered and rows_of[k] ~= nil
    in_table = in_table + 1
  end
end
local present = true
for path, q in pairs(rows_of) do
  local g, key = path:match("^(.-)%.(.+)$")
  local v = g and (s[g] or {})[key] or s[path]
  if not q.boost and not q.needs and v == nil then present = false end
  if v ~= nil and (q.type == "integer") ~= (math.type(v) == "integer") then present = false end
end
T.ok(covered and present and described, ("sj.summary_fields() describes the summary's %d entries"):format(in_table))
T.ok(rows_of["envelope.time"].name == "envelope_time" and rows_of["theta_max"].unit == "deg"
  and rows_of["boost_end.V"].boost and rows_of["range"].main and rows_of["range"].quantity
  and not rows_of["end_reason"].quantity, "summary rows carry name, path, unit and flags")
T.close(s.mean_speed, s.range / s.duration, 1e-12, "mean speed = range / duration")
T.ok(s.end_reason == "ground" and s.burns == 13, "fig7 preset: ends on the ground after 13 burns")
do -- a hybrid boost too weak to climb: the summary says the flight ended in it
  local w = sj.simulate(p:with { vehicle = { mass = 1000, fuel = 100 },
    boost = { kind = "hybrid", fuel = 50, ramjet_fuel = 300, theta0 = 30 } }).summary
  T.ok(s.end_segment == "descent" and w.end_segment == "boost" and w.end_reason == "ground" and
    w.boost_end == nil and w.range == 0,
    ("impact during the boost at t = %.1f s: end_segment %s, no boost_end"):format(w.t_end, w.end_segment))
end
T.ok(#tr == tr.n and #tr > 4000, "#tr rows: " .. #tr)
local H = tr:column("H")
T.ok(#H == #tr and H.unit == "m" and H.name == "H", "a column view has the rows' length and a unit")
T.close(H[1], 20000, 1e-12, "H[1] is the start altitude")
T.ok(H[#H] < 1e-3 and H[#H + 1] == nil and H[0] == nil, "column bounds")
local mx, imx = H:max()
T.close(mx, s.H_max, 1e-3, "column max is the summary's H_max (within dense output)")
T.ok(tr:column("theta")[1] == 0 and math.abs(tr:column("theta"):max() - s.theta_max) < 0.05, "theta column in degrees")
local n = 0
for row in tr:rows() do
  n = n + 1
  if n == 2 then T.ok(row.t == 1 and row.H > 0 and row.engine == 1, "rows(): a table per row") end
end
T.ok(n == #tr, "rows() visits every row")
T.ok(tr[1].t == 0 and tr[#tr].t == s.t_end, "tr[i] is row i")
local kinds = {}
for _, e in ipairs(tr.events) do kinds[e.kind] = (kinds[e.kind] or 0) + 1 end
T.ok(kinds.engine_on == 13 and kinds.fuel_out == 1 and kinds.impact == 1 and (kinds.apogee or 0) > 5,
  "events: engine_on, fuel_out, apogee, impact")
T.ok(tr.events[1].kind == "launch" and tr.events[#tr.events].kind == "impact", "events in time order")
T.ok(tr.scenario == p, "tr.scenario is the scenario object")
T.ok(tostring(tr):find("skipjet.Trajectory", 1, true), "tostring(tr)")

-- CSV: content and the all-or-nothing write
local dir = os.tmpname()
os.remove(dir)
os.execute("mkdir -p " .. dir)
local path = dir .. "/fig7.csv"
local rows = tr:csv(path)
local f = io.open(path)
local header = f:read("*l")
local lines = 0
local first
for l in f:lines() do
  lines = lines + 1
  if lines == 1 then first = l end
end
f:close()
T.ok(header:find("^t %[s%],L %[m%],H %[m%],V %[m/s%],theta %[deg%]"), "CSV header names columns with units")
T.ok(lines == #tr and rows == #tr, "CSV has one line per row")
T.ok(first:match("^0,0,20000,1000,0,600,"), "CSV first row: " .. first:sub(1, 40))
T.raises(function() tr:csv(dir .. "/missing/x.csv") end, "cannot write '" .. dir .. "/missing/x.csv'",
  "CSV into a missing folder fails clearly")
local p2 = io.popen("ls -A " .. dir)
local listing = p2:read("*a")
p2:close()
T.ok(listing == "fig7.csv\n", "nothing is left behind by a failed write")

-- the sandbox of scenario files
local function write(name, text)
  local fh = io.open(dir .. "/" .. name, "w")
  fh:write(text)
  fh:close()
  return dir .. "/" .. name
end
local ok_file = write("mine.lua", "local K = 2.5\nreturn { mode = 'glide', vehicle = { K = K, fuel = 0 } }\n")
local loaded = sj.load(ok_file)
T.ok(loaded.vehicle.K == 2.5 and loaded.name == "mine", "sj.load reads a scenario file (name from the file)")
local evil = write("evil.lua", "os.execute('touch " .. dir .. "/pwned')\nreturn {}\n")
T.raises(function() sj.load(evil) end, "global 'os'", "a scenario file cannot call os.execute")
local f3 = io.open(dir .. "/pwned")
T.ok(f3 == nil, "and it had no effect")
if f3 then f3:close() end
local loop = write("loop.lua", "while true do end\n")
T.raises(function() sj.load(loop) end, "exceeded its budget", "an endless scenario file is stopped")
T.raises(function() sj.load(write("io.lua", "return io.open('/etc/passwd')")) end, "global 'io'", "no io in the sandbox")
T.raises(function() sj.load(write("mem.lua", "local s = 'x'\nfor i = 1, 30 do s = s .. s end\nreturn { name = s }"), { seconds = 1e6 }) end,
  "exceeded its memory budget of 64 MiB", "a scenario file that allocates a gigabyte is stopped")
T.ok(#string.rep("y", 100e6) == 100e6, "and the budget is gone after the load")
T.raises(function() sj.load(write("req.lua", "return require('os')")) end, "global 'require'", "no require in the sandbox")
T.raises(function() sj.load(write("num.lua", "return 5")) end, "must return a table (got number)", "a file must return a table")
T.raises(function() sj.load(write("bad.lua", "return { vehicle = { mass = 0 } }")) end, "bad.lua: vehicle.mass: must be > 0 (got 0)",
  "a bad file names itself and the field")
T.raises(function() sj.load(dir .. "/none.lua") end, "cannot open", "a missing file")

-- presets
for _, name in ipairs { "fig5", "fig6", "fig7", "burya" } do
  local ps = sj.preset(name)
  local st = sj.simulate(ps).summary
  T.ok(ps.name == name and st.end_reason == "ground" and st.range > 1e5, ("preset %s: %.1f km"):format(name, st.range / 1e3))
end

-- the library modules
local sweep = require "skipjet.sweep"
T.ok(sj.sweep == sweep and sj.report == require "skipjet.report", "sj.sweep and sj.report load lazily")
local sw = sweep(sj.preset("fig5"), { { "vehicle.K", { 1.5, 3.5 } }, { "start.V", { 1000, 1500 } } },
  { csv = dir .. "/sweep.csv", progress = false })
T.ok(#sw == 4 and sw[1]["vehicle.K"] == 1.5 and sw[2]["start.V"] == 1500 and sw[4].range > sw[1].range,
  "sweep runs the grid, last axis fastest")
local fh = io.open(dir .. "/sweep.csv")
local head = fh and fh:read("*l") or ""
T.ok(head:find("^index,vehicle.K %[%-%],start.V %[m/s%],range %[m%],"), "sweep writes CSV with units: " .. head)
if fh then fh:close() end
local main, all_in = 0, true
for _, q in ipairs(sj.summary_fields()) do
  if q.main and q.type ~= "string" and q.type ~= "enum" then
    main = main + 1
    all_in = all_in and head:find("," .. q.name:gsub("%p", "%%%0") .. "[ ,]") ~= nil
  end
end
T.ok(main >= 15 and all_in and select(2, head:gsub(",", "")) == 3 + #sw.outputs,
  "the CSV has the index, the axes, every output (the main quantities among them) and the status")
local buf = {}
local sink = { write = function(self, ...) for _, x in ipairs { ... } do buf[#buf + 1] = x end return self end }
sj.report.table(sw, { "vehicle.K", "start.V", "range" }, { out = sink })
local text = table.concat(buf)
T.ok(text:find("range %[km%]") and text:find("start.V %[m/s%]") and select(2, text:gsub("\n", "")) == 6,
  "report.table prints aligned rows, headers with units")

os.execute("rm -rf " .. dir)
T.done()

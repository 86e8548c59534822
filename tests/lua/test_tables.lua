-- Tables from files: engine.isp_table = "file.csv" (and the aero tables)
-- found from the scenario file's folder, or the current directory in a
-- script; a scenario file reads only from its folder and below; each
-- malformed file refused with a message naming the field and the file;
-- Table 1 loaded from the shipped CSV flies bit for bit as the built-in.
-- usage: skipjet run tests/lua/test_tables.lua   (from the source root)
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local dir, write = T.tmpdir("sub/deeper", "outside")
local csv1 = assert(io.open("share/skipjet/isp_table1.csv")):read("a")
write("sub/deeper/t1.csv", csv1)
write("outside/t1.csv", csv1)

-- {==== Table 1 from the CSV: bit for bit ====}
local fig7 = sj.preset("fig7")
local from_csv = fig7:with { engine = { isp_table = "share/skipjet/isp_table1.csv" } }
local t1 = from_csv.engine.isp_table
T.ok(type(t1) == "table" and #t1.M == 7 and t1.H[1] == 2000 and t1.isp[6][1] == 9583.2,
  "the scenario holds the table read (H in metres), not the file name")
local function same_flight(a, b)
  local ta, tb = sj.simulate(a), sj.simulate(b)
  for k, v in pairs(ta.summary) do
    if type(v) == "number" and v ~= tb.summary[k] and not (v ~= v and tb.summary[k] ~= tb.summary[k]) then
      return false, "summary." .. k
    end
  end
  if #ta ~= #tb then return false, "row count" end
  for i = 1, #ta do
    local ra, rb = ta[i], tb[i]
    for k, v in pairs(ra) do if v ~= rb[k] then return false, ("row %d %s"):format(i, k) end end
  end
  return true, #ta .. " rows"
end
local ok, why = same_flight(fig7, from_csv)
T.ok(ok, "fig7 with Table 1 from the CSV: the same summary and rows bit for bit (" .. why .. ")")
ok, why = same_flight(fig7:with { engine = { interp = "linear", envelope = "cutoff" } },
  from_csv:with { engine = { interp = "linear", envelope = "cutoff" } })
T.ok(ok, "and with the bilinear source and the cutoff policy (" .. why .. ")")
local back = sj.scenario(load(tostring(from_csv))())
ok, why = same_flight(fig7, back)
T.ok(ok, "tostring of it loads back to the same flight (" .. why .. ")")

-- {==== where files are found ====}
local sc_file = write("sub/scenario.lua", 'return { engine = { isp_table = "deeper/t1.csv" } }')
local loaded = sj.load(sc_file)
T.ok(loaded.engine.isp_table.isp[1][1] == 11300, "a scenario file's table is found from its own folder")
T.ok(tostring(loaded):find("M = {3, 3.5, 4,", 1, true) ~= nil and not tostring(loaded):find("t1.csv", 1, true),
  "its source holds the values, not the name")
write("sub/abs.lua", ('return { engine = { isp_table = %q } }'):format(dir .. "/sub/deeper/t1.csv"))
T.ok(pcall(sj.load, dir .. "/sub/abs.lua"), "an absolute path inside the file's folder is allowed")
T.raises(function() sj.load(write("sub/up.lua", 'return { engine = { isp_table = "../outside/t1.csv" } }')) end,
  'up.lua: engine.isp_table: "../outside/t1.csv": a scenario or plan file reads tables only from its own folder and below (no ..)',
  "a scenario file's path with .. is refused")
T.raises(function() sj.load(write("sub/dots.lua", 'return { engine = { isp_table = "deeper/../deeper/t1.csv" } }')) end,
  "(no ..)", "even one that would come back inside")
T.raises(function()
  sj.load(write("sub/abs_out.lua", ('return { engine = { isp_table = %q } }'):format(dir .. "/outside/t1.csv")))
end, "a scenario or plan file reads tables only from its own folder and below", "an absolute path outside the folder is refused")
assert(os.execute("ln -s '" .. dir .. "/outside' '" .. dir .. "/sub/link'"))
T.raises(function() sj.load(write("sub/link.lua", 'return { engine = { isp_table = "link/t1.csv" } }')) end,
  '"link/t1.csv": a scenario or plan file reads tables only from its own folder and below',
  "a symbolic link out of the folder is refused")
T.raises(function() sj.load(write("sub/missing.lua", 'return { engine = { isp_table = "nope.csv" } }')) end,
  'missing.lua: engine.isp_table: cannot open "nope.csv": No such file or directory', "a missing file")
T.raises(function() sj.scenario { engine = { isp_table = dir .. "/none.csv" } } end,
  'engine.isp_table: cannot open "', "a missing file in a script")
T.ok(pcall(sj.scenario, { engine = { isp_table = dir .. "/outside/t1.csv" } }),
  "a script may read a table from anywhere")
T.raises(function() sj.scenario { engine = { isp_table = dir } } end, "not a regular file", "a folder is refused")
T.raises(function() sj.scenario { engine = { isp_table = "" } } end, 'engine.isp_table: "": not a file name',
  "an empty name is refused")

-- {==== malformed files ====}
local function bad(name, text, want, what)
  local p = write(name, text)
  T.raises(function() sj.scenario { engine = { isp_table = p } } end, want, what)
end
bad("ragged.csv", "M \\ H_km,2,5\n3,1,2\n4,1\n", "ragged.csv:3: expected 2 values after M", "a ragged row")
bad("down.csv", "M \\ H_km,2,5\n4,1,2\n3,1,2\n", "engine.isp_table.M[2]: must be in [0, 100] and increasing (got 3)",
  "a Mach axis not increasing")
bad("hdown.csv", "M \\ H_km,5,2\n3,1,2\n4,1,2\n", "engine.isp_table.H[2]: must be in [0, 1e+06] m and increasing",
  "an altitude axis not increasing")
bad("nan.csv", "M \\ H_km,2,5\n3,9000,nan\n4,9000,9000\n",
  'engine.isp_table.isp[1][2]: must be in [1, 100000] m/s (got nan) (in "', "a NaN Isp")
bad("neg.csv", "M \\ H_km,2,5\n3,9000,-1\n4,9000,9000\n", "engine.isp_table.isp[1][2]: must be in [1, 100000] m/s (got -1)",
  "a negative Isp")
bad("one.csv", "M \\ H_km,2,5\n3,9000,9000\n", "needs 2 to 32 Mach numbers (got 1)", "one Mach number")
bad("oneh.csv", "M \\ H_km,2\n3,9000\n4,9000\n", "needs 2 to 32 altitudes (got 1)", "one altitude")
bad("line.csv", "M,isp\n3,9000\n4,9000\n", "expected a grid of M and H", "a table of M alone for the Isp")
local wide = { "M \\ H_km" }
for j = 1, 17 do wide[#wide + 1] = tostring(j) end
local rows = { table.concat(wide, ",") }
for i = 1, 2 do rows[#rows + 1] = i .. string.rep(",9000", 17) end
bad("wide.csv", table.concat(rows, "\n"), "needs 2 to 16 Mach numbers and altitudes (got 2 x 17)",
  "more altitudes than the Isp table holds")
local big = { "M,isp" }
for i = 1, 60000 do big[#big + 1] = "# padding padding padding" end
bad("big.csv", table.concat(big, "\n"), "a table file may have at most 1024 KiB (it has", "a file over 1 MiB")

os.execute("rm -rf '" .. dir .. "'")
T.done()

-- Files that skipjet writes from Lua: tr:csv, sj.write_file, sj.csv and
-- sweep.csv
-- write whole files with the umask's or the old file's mode, through
-- symlinks, and into FIFOs in place; sj.mkdir, sj.isatty; and `skipjet run`
-- finds the modules beside the script (this file has no package.path line).
-- usage: skipjet run tests/lua/test_files.lua
local T = require "tap"
T.ok(package.loaded.tap == T, "require finds tap.lua beside the script with no package.path preamble")
local sj = require "skipjet"

local dir = os.tmpname()
os.remove(dir)
T.ok(sj.mkdir(dir .. "/a/b/c") == dir .. "/a/b/c", "sj.mkdir creates a folder and its parents")
T.ok(sj.mkdir(dir .. "/a/b") and sj.mkdir(dir .. "/a/b/"), "and accepts one that exists")

local function sh(cmd)
  local p = assert(io.popen(cmd))
  local out = p:read("a")
  p:close()
  return (out:gsub("\n$", ""))
end
local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end
local function mode(path) return sh("stat -c %a " .. q(path)) end
local function kind(path) return sh("stat -c %F " .. q(path)) end
local function read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end
local function leftovers() return sh("ls -A " .. q(dir) .. " | grep -c sjtmp || true") end

sj.write_file(dir .. "/file", "x")
T.raises(function() sj.mkdir(dir .. "/file/sub") end, "Not a directory", "a file in the way is an error")

local tr = sj.simulate(sj.preset("fig5"):with { stop = { t_max = 20 } })
local ncsv = #tr

-- modes: the umask's for new files, the old file's for rewritten ones
local csv = dir .. "/traj.csv"
T.ok(tr:csv(csv) == ncsv and mode(csv) == sh("printf '%o' $(( 0666 & ~$(umask) ))"),
  "tr:csv makes a file with 0666 less the umask (" .. mode(csv) .. ")")
os.execute("chmod 600 " .. q(csv))
tr:csv(csv)
T.ok(mode(csv) == "600", "a 0600 CSV stays 0600 when written again")

-- symlinks are written through
os.execute("ln -s traj.csv " .. q(dir .. "/link.csv"))
os.execute("rm -f " .. q(csv))
tr:csv(dir .. "/link.csv")
T.ok(kind(dir .. "/link.csv") == "symbolic link" and read(csv) and #read(csv) > 100,
  "tr:csv to a symlink keeps the link and writes the file it names")
sj.write_file(dir .. "/link.csv", { "a,", "b\n", 3 })
T.ok(kind(dir .. "/link.csv") == "symbolic link" and read(csv) == "a,b\n3", "so does sj.write_file (a list of parts)")

-- a FIFO is written in place
if os.execute("mkfifo " .. q(dir .. "/fifo")) then
  local got = dir .. "/from_fifo"
  os.execute("(cat " .. q(dir .. "/fifo") .. " > " .. q(got) .. ") &")
  tr:csv(dir .. "/fifo")
  os.execute("sleep 0.2; wait")
  local deadline = os.time() + 30
  while (#(read(got) or "") < 100) and os.time() < deadline do os.execute("sleep 0.1") end
  T.ok(kind(dir .. "/fifo") == "fifo" and (read(got) or ""):sub(1, 5) == "t [s]",
    "tr:csv into a FIFO writes through it and leaves the FIFO")
else
  T.skip("tr:csv into a FIFO", "mkfifo failed")
end
T.raises(function() tr:csv("/dev/full") end, "csv: cannot write '/dev/full': No space left on device",
  "a device is written in place and its error reported")
T.ok(kind("/dev/full") == "character special file", "and the device stays")
T.raises(function() sj.write_file(dir .. "/nope/x", "x") end, "write_file: cannot write '" .. dir .. "/nope/x'",
  "write_file into a missing folder")
T.raises(function() sj.write_file(dir .. "/x", { "a", {} }) end, "data[2] must be a string", "parts are checked")
T.ok(read(dir .. "/x") == nil and leftovers() == "0", "a failed write leaves nothing behind")

-- sj.isatty
T.ok(sj.isatty(io.stdout) == false and sj.isatty("stderr") == sj.isatty(2), "sj.isatty on a pipe is false")
sj.write_file(dir .. "/tty.lua", 'io.write(tostring(require("skipjet").isatty(io.stdout)))')
local tty = sh("script -qec " .. q(q(arg[-2]) .. " run " .. q(dir .. "/tty.lua")) .. " /dev/null 2>/dev/null")
if sh("command -v script") ~= "" then T.ok(tty:find("true", 1, true), "sj.isatty on a terminal is true: " .. tty)
else T.skip("sj.isatty on a terminal", "no script(1)") end

-- CSV: one quoting rule
local C = sj.csv
T.ok(C == require "skipjet.csv", "sj.csv is the CSV module")
T.ok(C.field(1.5) == "1.5" and C.field(3) == "3" and C.field(1 / 3) == "0.3333333333" and C.field(nil) == ""
  and C.field(true) == "true", "numbers with 10 digits, integers whole, nil empty")
T.ok(C.field("ground") == "ground" and C.field('a,b') == '"a,b"' and C.field('say "hi"') == '"say ""hi"""'
  and C.field("two\nlines") == '"two\nlines"', "a cell is quoted only when it holds , \" CR or LF")
local rows = C.write(dir .. "/t.csv", { "name", "K", "range [km]" },
  { { "fig7, K 3.5", 3.5, 5757.4 }, { name = "burya", K = 4 }, { nil, 2, 1e-20 } })
T.ok(rows == 3 and read(dir .. "/t.csv") ==
  'name,K,range [km]\n"fig7, K 3.5",3.5,5757.4\nburya,4,\n,2,1e-20\n', "csv.write: lists and keyed rows")
T.raises(function() C.write(dir .. "/nope/t.csv", { "a" }, {}) end, "csv.write: cannot write", "csv.write errors")

-- sweep's CSV: the same quoting and the same writer
local sweep = require "skipjet.sweep"
local srows = { { ["vehicle.K"] = 2.5, end_reason = "ground", ok = true, error = nil },
                { ["vehicle.K"] = 3, end_reason = "fuel out, then ground", ok = false, error = 'bad "K"' } }
local scols = { "vehicle.K", "end_reason", "ok", "error" }
local want = C.line({ "vehicle.K [-]", "end_reason", "ok", "error" }) .. "\n"
  .. C.line({ 2.5, "ground", true, nil }, 4) .. "\n" .. C.line({ 3, "fuel out, then ground", false, 'bad "K"' }) .. "\n"
T.ok(sweep.csv(srows, dir .. "/sweep.csv", scols) == 2 and read(dir .. "/sweep.csv") == want,
  "sweep.csv quotes as sj.csv does: " .. (read(dir .. "/sweep.csv") or ""):gsub("\n", "|"))
os.execute("chmod 600 " .. q(dir .. "/sweep.csv"))
os.execute("ln -s sweep.csv " .. q(dir .. "/sweep_link.csv"))
sweep.csv(srows, dir .. "/sweep_link.csv", scols)
T.ok(kind(dir .. "/sweep_link.csv") == "symbolic link" and mode(dir .. "/sweep.csv") == "600"
  and read(dir .. "/sweep.csv") == want, "sweep.csv writes through a symlink and keeps the file's mode")
T.raises(function() sweep.csv(srows, dir .. "/nope/s.csv", scols) end, "sweep.csv: cannot write '" .. dir .. "/nope/s.csv'",
  "sweep.csv errors name the path")
T.ok(leftovers() == "0" and sh("ls -A " .. q(dir) .. " | grep -c '%.tmp$' || true") == "0",
  "and leave no temporary file")

os.execute("rm -rf " .. q(dir))
T.done()

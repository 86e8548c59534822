-- Where a plot export lands: as every file skipjet writes (atomic_file.h),
-- through a symlink (the link stays), keeping an existing file's mode,
-- with the umask's mode for a new one, and into a FIFO in place.
-- usage: skipjet run tests/plot/test_plot_targets.lua
package.path = (arg[0]:match("^(.*)/") or ".") .. "/../lua/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"
if not sj.plot then
  T.skip("plot exports", "built without plots")
  T.done()
end
local function sh(cmd)
  local p = assert(io.popen(cmd))
  local s = p:read("a")
  p:close()
  return (s:gsub("\n$", ""))
end
local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end
local function head(path)
  local f = io.open(path, "rb")
  if not f then return "" end
  local s = f:read(8) or ""
  f:close()
  return s
end
local PNG = "\137PNG\r\n\26\n"
local dir = os.tmpname()
os.remove(dir)
sj.mkdir(dir)
local tr = sj.simulate(sj.preset("fig5"):with { stop = { t_max = 200 } })
local ok, err = pcall(sj.plot, tr, { png = dir .. "/new.png" })
if not ok and tostring(err):find("gnuplot", 1, true) then
  T.skip("plot exports", "no gnuplot: " .. tostring(err))
  T.done()
end
T.ok(ok and head(dir .. "/new.png") == PNG and sh("stat -c %a " .. q(dir .. "/new.png")) == sh("printf '%o' $(( 0666 & ~$(umask) ))"),
  "a new PNG gets 0666 less the umask")
os.execute("chmod 600 " .. q(dir .. "/new.png"))
sj.plot(tr, { png = dir .. "/new.png" })
T.ok(sh("stat -c %a " .. q(dir .. "/new.png")) == "600", "a 0600 PNG stays 0600 when exported again")
os.execute("ln -s new.png " .. q(dir .. "/link.png") .. " && rm " .. q(dir .. "/new.png"))
sj.plot(tr, { png = dir .. "/link.png" })
T.ok(sh("stat -c %F " .. q(dir .. "/link.png")) == "symbolic link" and head(dir .. "/new.png") == PNG,
  "an export to a symlink keeps the link and writes the file it names")
if os.execute("mkfifo " .. q(dir .. "/fifo.png")) then
  os.execute("(cat " .. q(dir .. "/fifo.png") .. " > " .. q(dir .. "/from_fifo") .. ") &")
  sj.plot(tr, { png = dir .. "/fifo.png" })
  local deadline = os.time() + 30
  while head(dir .. "/from_fifo") ~= PNG and os.time() < deadline do os.execute("sleep 0.1") end
  T.ok(sh("stat -c %F " .. q(dir .. "/fifo.png")) == "fifo" and head(dir .. "/from_fifo") == PNG,
    "an export to a FIFO writes through it and leaves the FIFO")
else
  T.skip("an export to a FIFO", "mkfifo failed")
end
T.ok(sh("ls -A " .. q(dir) .. " | grep -c sjtmp || true") == "0", "no temporary file is left")
os.execute("rm -rf " .. q(dir))
T.done()

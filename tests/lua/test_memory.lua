-- A trajectory's rows live outside Lua's heap: the collector must still
-- collect dropped trajectories as fast as a loop makes them, or a script
-- that simulates in a loop (a sweep by hand, the TUI's edits) holds every
-- run it ever made. Counted with a weak table (how many dropped
-- trajectories are still alive) and, outside sanitizer builds, with the
-- process's resident size.
-- usage: skipjet run tests/lua/test_memory.lua
local T = require "tap"
local sj = require "skipjet"

local function rss_kb()
  local f = io.open("/proc/self/status")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return tonumber(s:match("VmRSS:%s+(%d+)"))
end

local sc = sj.preset("fig7")
local alive = setmetatable({}, { __mode = "k" })
local N, WARM = 300, 50
local rss0, most = nil, 0
for i = 1, N do
  local tr = sj.simulate(sc)
  alive[tr] = true
  if i == WARM then rss0 = rss_kb() end
  local n = 0
  for _ in pairs(alive) do n = n + 1 end
  if n > most then most = n end
end
T.diag("rows per run:", #sj.simulate(sc), "Lua heap:", math.floor(collectgarbage("count")), "kB")
-- a full flight's rows are about a megabyte: a few alive at a time at most
T.ok(most <= 10, "at most 10 dropped trajectories alive at any time in " .. N .. " runs (most: " .. most .. ")")

local rss1 = rss_kb()
if os.getenv("SKIPJET_SANITIZED") == "1" then
  T.skip("resident size flat over the loop", "sanitizer build (its quarantine keeps freed memory)")
elseif not rss0 or not rss1 then
  T.skip("resident size flat over the loop", "no /proc/self/status")
else
  T.ok(rss1 - rss0 < 16 * 1024, string.format("resident size grows by less than 16 MB from run %d to run %d (%d kB to %d kB)",
    WARM, N, rss0, rss1))
end

-- the collector stopped by the user stays stopped
collectgarbage("stop")
for _ = 1, 5 do sj.simulate(sc) end
T.ok(not collectgarbage("isrunning"), "a stopped collector is not restarted by new trajectories")
collectgarbage("restart")
T.done()

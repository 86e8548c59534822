-- The paper's Fig. 7 flight (15 burns) launched due east and due west from
-- one latitude over the rotating Earth, against the same flight over a
-- sphere at rest: range along the track, downrange, where each lands, and
-- both ground tracks with the burns marked.
-- usage: skipjet run scripts/examples/east_west_launch.lua [OUTDIR [LAT]]
--        (writes OUTDIR/east_west_launch.png; default ./out, 45 deg N)
local sj = require "skipjet"
local report = require "skipjet.report"
local out = arg and arg[1] or "out"
local lat0 = tonumber(arg and arg[2]) or 45
sj.mkdir(out)

local base = sj.preset("fig7"):with { earth = { lat0 = lat0, lon0 = 0 } }
local cases = {
  { "east", { rotation = true, azimuth = 90 } },
  { "west", { rotation = true, azimuth = 270 } },
  { "east, Earth at rest", { track = true, azimuth = 90 } },
}
local rows, trs = {}, {}
for _, c in ipairs(cases) do
  local tr = sj.simulate(base:with { name = c[1], earth = c[2] })
  local s = tr.summary
  trs[#trs + 1] = tr
  rows[#rows + 1] = { flight = c[1], range = s.range, downrange = s.downrange, lat_end = s.lat_end,
                      lon_end = s.lon_end, duration = s.duration }
end
report.table(rows, { "flight", "range", "downrange", { "lat_end", "lat at the end [deg]", 1, "%.2f" },
                     { "lon_end", "lon at the end [deg]", 1, "%.2f" }, { "duration", "duration [s]", 1, "%.0f" } },
             { title = ("fig7 launched from %g deg N"):format(lat0) })
local gain = rows[1].range - rows[2].range
-- the ground under the launch moves east at omega R cos(lat): an eastward
-- flight starts that much faster in the inertial frame, a westward one slower
print(("east flies %.0f km further than west; the Earth's surface moves east at %.0f m/s here"):format(
  gain / 1e3, 7.292115e-5 * 6371000 * math.cos(math.rad(lat0))))
assert(gain > 0, "east should fly further than west")
print("wrote " .. sj.plot(trs, { panels = { "lon:lat", "L:H" }, png = out .. "/east_west_launch.png",
                                title = ("fig7 launched due east and due west from %g deg N"):format(lat0) }))

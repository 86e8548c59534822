-- The 3-DOF model over the sphere through the Lua API: its fields refused
-- with a message naming field and value, the paper's flights unchanged on
-- every preset when it flies without rotation and bank, its columns and
-- quantities only with it. (The analytic checks are tests/core/test_earth.c.)
package.path = (arg[0]:match("^(.*)/") or ".") .. "/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local bad = {
  { { earth = { lat0 = 91 } }, "earth.lat0: must be in [-90, 90] deg (got 91)" },
  { { earth = { lat0 = -90.5 } }, "earth.lat0: must be in [-90, 90] deg (got -90.5)" },
  { { earth = { lat0 = 0 / 0 } }, "earth.lat0: must be a finite number" },
  { { earth = { lon0 = 181 } }, "earth.lon0: must be in [-180, 180] deg (got 181)" },
  { { earth = { lon0 = "east" } }, 'earth.lon0: expected a number (got string "east")' },
  { { earth = { azimuth = -1 } }, "earth.azimuth: must be in [0, 360] deg (got -1)" },
  { { earth = { azimuth = 400 } }, "earth.azimuth: must be in [0, 360] deg (got 400)" },
  { { earth = { azimuth = math.huge } }, "earth.azimuth: must be a finite number" },
  { { earth = { rotation = 1 } }, "earth.rotation: expected a boolean (got 1)" },
  { { earth = { track = "yes" } }, 'earth.track: expected a boolean (got string "yes")' },
  { { earth = { rotaton = true } }, "earth.rotaton: unknown field (did you mean rotation?)" },
  { { vehicle = { bank = 95 } }, "vehicle.bank: must be in (-90, 90) deg (got 95)" },
  { { vehicle = { bank = -91 } }, "vehicle.bank: must be in (-90, 90) deg (got -91)" },
  { { vehicle = { bank = "left" } }, 'vehicle.bank: expected a number or a schedule { {t = s, deg}, ... } (got string "left")' },
  { { mode = "cruise", earth = { rotation = true } }, "earth.rotation: a cruise holds lift = weight" },
  { { mode = "cruise", vehicle = { bank = 10 } }, "vehicle.bank: a cruise flies wings level (got 10 deg)" },
}
for _, c in ipairs(bad) do T.raises(function() sj.simulate(sj.scenario(c[1])) end, c[2]) end

-- every preset flown by the 3-DOF right-hand side with rotation and bank
-- off: the paper's range to 1e-9, and a great circle (downrange = range)
for _, p in ipairs { "fig7", "fig5", "fig6", "burya" } do
  local sc = sj.preset(p)
  local a = sj.simulate(sc).summary
  local b = sj.simulate(sc:with { earth = { track = true, lat0 = 35, lon0 = -20, azimuth = 60 } }).summary
  T.close(b.range, a.range, 1e-9, p .. ": 3-DOF without rotation flies the paper's range")
  T.close(b.downrange, b.range, 1e-9, p .. ": on a great circle, downrange = range")
  T.ok(a.downrange == nil and a.lat_end == nil and b.lat_end ~= nil, p .. ": the track's quantities with the model only")
end

-- bank with rotation off is allowed: the lift turns the flight
local glide = sj.preset("fig5")
local banked = sj.simulate(glide:with { vehicle = { bank = 30 } })
local s = banked.summary
local hd10, lat10 = banked:column("heading")[11], banked:column("lat")[11]
T.ok(hd10 > 90 and lat10 < 0 and s.downrange < s.range,
  ("bank 30 deg turns the glide right: heading %.1f deg at 10 s, downrange %.0f km of %.0f km"):format(
    hd10, s.downrange / 1e3, s.range / 1e3))

-- rotation: east flies further than west (the same launch from 30 deg N)
local sc = sj.preset("fig7"):with { earth = { rotation = true, lat0 = 30 } }
local east = sj.simulate(sc:with { earth = { azimuth = 90 } }).summary
local west = sj.simulate(sc:with { earth = { azimuth = 270 } }).summary
T.ok(east.range > west.range, ("fig7 from 30 deg N: east %.0f km, west %.0f km"):format(east.range / 1e3,
  west.range / 1e3))

local plain = sj.simulate(glide)
T.raises(function() plain:column("lat") end,
  'column: this trajectory has no column "lat" (it needs earth.track, earth.rotation or vehicle.bank)')
local lat, lon, hd = banked:column("lat"), banked:column("lon"), banked:column("heading")
T.ok(#lat == #banked and lat[1] == 0 and lon[1] == 0 and math.abs(hd[1] - 90) < 1e-9,
  "lat, lon, heading columns in degrees, from the start (0, 0) heading east")
local needs = {}
for _, c in ipairs(sj.columns()) do needs[c.name] = c end
T.ok(needs.heading.unit == "deg" and needs.lon.needs == "earth.track, earth.rotation or vehicle.bank",
  "sj.columns() lists the track's columns and what they need")
local qf = {}
for _, q in ipairs(sj.summary_fields()) do qf[q.name] = q end
T.ok(qf.downrange.unit == "m" and qf.downrange.needs and qf.lat_end.unit == "deg", "sj.summary_fields() has them")
local text = tostring(sj.preset("fig7"):with { earth = { rotation = true, lat0 = 45.5 }, vehicle = { bank = -5 } })
local back = sj.scenario(load(text)())
T.ok(back.earth.rotation == true and back.earth.lat0 == 45.5 and back.vehicle.bank == -5,
  "tostring(sc) round-trips the earth table and the bank")
T.done()

-- The Burya intercontinental cruise missile's marching stage, as the
-- paper compares it with its cruise model (curve 3 of Fig. 6b, K = 3.5):
-- 33 520 kg with 27 200 kg of kerosene, boosted to M = 3.1 at 18 km and
-- cruising at M 3.1-3.2 between 17.5 and 25.5 km. skipjet cruises at the
-- mid altitude, 21.5 km, at M 3.15 (932 m/s). The stage's diameter is
-- not in the paper; 2.2 m is assumed (it changes only the descent and
-- the throttle check, not the cruise range). Flown: 6500 km; planned: 8000 km.
return {
  name = "burya",
  mode = "cruise",
  vehicle = { mass = 33520, fuel = 27200, diameter = 2.2, cx = 0.3, K = 3.5 },
  start = { H = 21500, V = 932, theta = 0 },
  output = { dt = 10 },
}

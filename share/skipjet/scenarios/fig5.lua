-- The paper's Fig. 5: a glide with the engine off, m = 600 kg,
-- V0 = 1500 m/s, theta0 = 0. The paper gives no initial altitude;
-- skipjet starts at 20 km (the altitude of its other cases). The figure
-- shows K = 1.5, 2.5 and 3.5; this preset has K = 3.5.
return {
  name = "fig5",
  mode = "glide",
  vehicle = { mass = 600, fuel = 0, diameter = 0.5, cx = 0.3, K = 3.5 },
  start = { H = 20000, V = 1500, theta = 0 },
  output = { dt = 1 },
}

-- The paper's Fig. 6: constant-parameter cruise at H = 20 km, here at
-- V = 1500 m/s, from 600 kg with 360 kg of marching fuel (Fig. 6a: 36 %
-- of the 1000 kg launch mass; Fig. 6b has 480 kg), K = 3.5, then a
-- descent to the ground with the engine off.
return {
  name = "fig6",
  mode = "cruise",
  vehicle = { mass = 600, fuel = 360, diameter = 0.5, cx = 0.3, K = 3.5 },
  start = { H = 20000, V = 1500, theta = 0 },
  output = { dt = 5 },
}

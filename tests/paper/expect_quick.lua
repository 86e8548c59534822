-- The key numbers of the paper scripts in quick mode (tests/paper/test_paper.lua
-- checks each one). Quick mode is deterministic (fixed grids, budgets and
-- seeds), so every number has a golden value, checked to a relative 1e-9:
-- a change of the model, the numerics or the optimiser fails here. Where
-- share/doc/paper.md finds that skipjet agrees with the paper, `paper` is
-- the band {lo, hi, what the paper says} the number must also fall in; the
-- quick budgets are smaller than the full runs', so the bands are wider
-- than the full runs' ratios. Timings are reported, never bounded.
-- After an intended change (say so, with figures), the failing checks print
-- the new values at full precision.
return {
  ["Figs. 2-3"] = {
    ["(1) solid booster: speed at engine shutdown"] = { golden = 947.865814769233 },
    ["(1) solid booster: altitude at engine shutdown"] = { golden = 2.9299971355240708 },
    ["(1) solid booster: apogee"] = { golden = 15.073766959933954 },
    ["(2) booster + ramjet: speed at engine shutdown"] = { golden = 1570.4417132582082 },
    ["(2) booster + ramjet: altitude at engine shutdown"] = { golden = 7.2443892845094693 },
    ["(2) booster + ramjet: apogee"] = { golden = 42.485576796207901 },
  },
  ["Fig. 4"] = {
    ["solid: boost fuel fraction for 2000 m/s"] = { golden = 70.503982173813668, paper = { 70, 100, "> 70 %" } },
    ["hybrid: boost fuel fraction for 2000 m/s"] = { golden = 34.254994372217503, paper = { 0, 40, "< 40 %" } },
  },
  ["Fig. 5"] = {
    ["K = 1.5: glide range"] = { golden = 216.17610268338558 },
    ["K = 2.5: glide range"] = { golden = 337.5540196037548 },
    ["K = 3.5: glide range"] = { golden = 457.58441812712766 },
  },
  ["Fig. 6"] = {
    ["6a K = 1.5: longest cruise range"] = { golden = 3059.6493671088542 },
    ["6a K = 1.5: best speed"] = { golden = 2000 },
    ["6a K = 2.5: longest cruise range"] = { golden = 5052.2534766940707 },
    ["6a K = 2.5: best speed"] = { golden = 2000 },
    ["6a K = 3.5: longest cruise range"] = { golden = 7017.0772451116927 },
    ["6a K = 3.5: best speed"] = { golden = 2000 },
    ["6b K = 1.5: longest cruise range"] = { golden = 5081.5214156182465 },
    ["6b K = 1.5: best speed"] = { golden = 2000 },
    ["6b K = 2.5: longest cruise range"] = { golden = 8398.1191547464732 },
    ["6b K = 2.5: best speed"] = { golden = 2000 },
    ["6b K = 3.5: longest cruise range"] = { golden = 11663.42223195895, paper = { 10800, 13200, "12 000 km +-10 %" } },
    ["6b K = 3.5: best speed"] = { golden = 2000 },
    ["6b K = 3.5: descent share of the basic segment"] = { golden = 3.8544577527893402, paper = { 3, 6, "3-6 %" } },
  },
  ["Fig. 7"] = {
    ["7: range of the preset's fixed schedule"] = { golden = 5757.350561810299 },
    ["7a: range"] = { golden = 6153.7996894230782, paper = { 5400, 6600, "6000 km +-10 %" } },
    ["7a: flight duration"] = { golden = 4157.3646243982021, paper = { 3795, 4639, "4217 s +-10 %" } },
    ["7a: engine actuations"] = { golden = 14 },
    ["7a: total engine-on time"] = { golden = 1615.590241624983 },
    ["7a: mean horizontal speed"] = { golden = 1480.2164941964575, paper = { 1281, 1565, "1423 m/s +-10 %" } },
    ["7a: theta max, basic segment"] = { golden = 17.152386099975068 },
    ["7a: theta min, basic segment"] = { golden = -17.139507328348554 },
    ["7a: maximum speed (whole flight)"] = { golden = 2079.6941598205044 },
    ["7a: lowest dip"] = { golden = 21.024685380458344 },
    ["7a: ramjet time outside its Isp table"] = { golden = 868.90057053467842 },
    ["7a: evaluations to reach 6000 km"] = { golden = 52 },
    ["7a: optimiser wall time"] = { timing = true },
    ["7b (theta +-10): range"] = { golden = 6050.0438263598217, paper = { 5400, 6600, "6000 km +-10 %" } },
    ["7b (theta +-10): flight duration"] = { golden = 4204.2602629157209, paper = { 3795, 4639, "4217 s +-10 %" } },
    ["7b (theta +-10): engine actuations"] = { golden = 13 },
    ["7b (theta +-10): total engine-on time"] = { golden = 1247.1573445371455, paper = { 1148, 1404, "1276 s +-10 %" } },
    ["7b (theta +-10): mean horizontal speed"] = { golden = 1439.0269507635144, paper = { 1281, 1565, "1423 m/s +-10 %" } },
    ["7b (theta +-10): theta max, basic segment"] = { golden = 10.003437301128965, paper = { 0, 10.1, "at most +10 deg (eps 0.1)" } },
    ["7b (theta +-10): theta min, basic segment"] = { golden = -9.9917088804038858, paper = { -10.1, 0, "at least -10 deg (eps 0.1)" } },
    ["7b (theta +-10): maximum speed (whole flight)"] = { golden = 2080.3118923880343 },
    ["7b (theta +-10): lowest dip"] = { golden = 23.448851861097758 },
    ["7b (theta +-10): ramjet time outside its Isp table"] = { golden = 419.23864157387845 },
    ["7b (theta +-10): evaluations to reach 6000 km"] = { golden = 201 },
    ["7b (theta +-10): optimiser wall time"] = { timing = true },
    ["7b: theta bounds hold (eps 0.1 deg)"] = { golden = 1, paper = { 1, 1, "held" } },
  },
  ["Fig. 9"] = {
    ["9a K = 1.5: longest optimised skip range"] = { golden = 3150.8734259487087 },
    ["9a K = 3.5: longest optimised skip range"] = { golden = 6402.2938985818037 },
    ["9b K = 1.5: longest optimised skip range"] = { golden = 4737.9106725511247 },
    ["9b K = 3.5: longest optimised skip range"] = { golden = 9862.0775862796672, paper = { 9350, 12650, "11 000 km +-15 % (quick budget)" } },
    ["9a K = 3.5: mean speed over V0 (low)"] = { golden = 1538.9027283989187, paper = { 1350, 1650, "about 1500 m/s +-10 %" } },
    ["9a K = 3.5: mean speed over V0 (high)"] = { golden = 1568.3521303772061, paper = { 1350, 1650, "about 1500 m/s +-10 %" } },
    ["wall time of the sweep"] = { timing = true },
  },
  ["Fig. 10"] = {
    ["a K = 1.5: heat per km, cruise / skip, best flights"] = { golden = 4.4690776392017924 },
    ["b K = 1.5: heat per km, cruise / skip, best flights"] = { golden = 5.9041072897408862 },
    ["K = 1.5: heat per km, cruise / skip, same V0 (median)"] = { golden = 1.623288842678448 },
    ["a K = 3.5: heat per km, cruise / skip, best flights"] = { golden = 9.5839706091241013, paper = { 5, 20, "about 10, within a factor 2" } },
    ["b K = 3.5: heat per km, cruise / skip, best flights"] = { golden = 12.867801313381198, paper = { 5, 20, "about 10, within a factor 2" } },
    ["K = 3.5: heat per km, cruise / skip, same V0 (median)"] = { golden = 3.7049167098417741 },
  },
  ["Burya"] = {
    ["Burya: cruise range at 21.5 km, M 3.15 (preset)"] = { golden = 7031.5440865725132, paper = { 6500, 8000, "between flown 6500 and planned 8000 km" } },
    ["Burya: against the planned range"] = { golden = 7031.5440865725132, paper = { 6500, 8000, "between flown 6500 and planned 8000 km" } },
    ["Burya: range over H 17.5-25.5 km, M 3.1-3.2 (low)"] = { golden = 6874.9937230510241 },
    ["Burya: range over H 17.5-25.5 km, M 3.1-3.2 (high)"] = { golden = 7204.2261728779195 },
    ["Burya: throttle needed at the start"] = { golden = 0.45335948037715185 },
  },
  ["Sensitivity"] = {
    ["Fig. 7 schedule optimised once: extrapolate, cubic, dopri5 (defaults)"] = { golden = 6139.8444229591933 },
    ["Fig. 7 schedule optimised once: envelope clamp"] = { golden = 6792.0781078523723 },
    ["Fig. 7 schedule optimised once: envelope cutoff"] = { golden = 6042.3817553745521 },
    ["Fig. 7 schedule optimised once: interp linear"] = { golden = 6092.6381230432216 },
    ["Fig. 7 schedule optimised once: isp fit"] = { golden = 6133.9439684918098 },
    ["Fig. 7 schedule optimised once: rk2, dt = 0.1 s (the paper's)"] = { golden = 6139.6311084602694 },
    ["Fig. 7 schedule optimised once: dopri5 rtol 1e-6"] = { golden = 6138.9616622195244 },
    ["Fig. 7 schedule optimised once: dopri5 rtol 1e-10"] = { golden = 6139.8239810574623 },
    ["one 30 s burn from t = 0: theta max in the first skip"] = { golden = 14.432516839881199 },
  },
}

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
    ["(1) solid booster: altitude at engine shutdown"] = { golden = 2.9299971665083491 },
    ["(1) solid booster: apogee"] = { golden = 15.073765653692373 },
    ["(2) booster + ramjet: speed at engine shutdown"] = { golden = 1570.4418397139516 },
    ["(2) booster + ramjet: altitude at engine shutdown"] = { golden = 7.2443893704021365 },
    ["(2) booster + ramjet: apogee"] = { golden = 42.485579873253535 },
  },
  ["Fig. 4"] = {
    ["solid: boost fuel fraction for 2000 m/s"] = { golden = 70.503983094155558, paper = { 70, 100, "> 70 %" } },
    ["hybrid: boost fuel fraction for 2000 m/s"] = { golden = 34.254994509339355, paper = { 0, 40, "< 40 %" } },
  },
  ["Fig. 5"] = {
    ["K = 1.5: glide range"] = { golden = 216.17610209540038 },
    ["K = 2.5: glide range"] = { golden = 337.55402880483672 },
    ["K = 3.5: glide range"] = { golden = 457.58445270611196 },
  },
  ["Fig. 6"] = {
    ["6a K = 1.5: longest cruise range"] = { golden = 3059.6493782728166 },
    ["6a K = 1.5: best speed"] = { golden = 2000 },
    ["6a K = 2.5: longest cruise range"] = { golden = 5052.2536159170695 },
    ["6a K = 2.5: best speed"] = { golden = 2000 },
    ["6a K = 3.5: longest cruise range"] = { golden = 7017.0772827362016 },
    ["6a K = 3.5: best speed"] = { golden = 2000 },
    ["6b K = 1.5: longest cruise range"] = { golden = 5081.5214455289906 },
    ["6b K = 1.5: best speed"] = { golden = 2000 },
    ["6b K = 2.5: longest cruise range"] = { golden = 8398.119346133326 },
    ["6b K = 2.5: best speed"] = { golden = 2000 },
    ["6b K = 3.5: longest cruise range"] = { golden = 11663.422124563747, paper = { 10800, 13200, "12 000 km +-10 %" } },
    ["6b K = 3.5: best speed"] = { golden = 2000 },
    ["6b K = 3.5: descent share of the basic segment"] = { golden = 3.8544569040885741, paper = { 3, 6, "3-6 %" } },
  },
  ["Fig. 7"] = {
    ["7: range of the preset's fixed schedule"] = { golden = 5757.330710491985 },
    ["7a: range"] = { golden = 6153.7921342072559, paper = { 5400, 6600, "6000 km +-10 %" } },
    ["7a: flight duration"] = { golden = 4157.3919217820703, paper = { 3795, 4639, "4217 s +-10 %" } },
    ["7a: engine actuations"] = { golden = 14 },
    ["7a: total engine-on time"] = { golden = 1615.5776247553308 },
    ["7a: mean horizontal speed"] = { golden = 1480.2049578163001, paper = { 1281, 1565, "1423 m/s +-10 %" } },
    ["7a: theta max, basic segment"] = { golden = 17.154273511958596 },
    ["7a: theta min, basic segment"] = { golden = -17.14059716302258 },
    ["7a: maximum speed (whole flight)"] = { golden = 2079.6615887098646 },
    ["7a: lowest dip"] = { golden = 21.024685243503892 },
    ["7a: ramjet time outside its Isp table"] = { golden = 868.78088273538833 },
    ["7a: evaluations to reach 6000 km"] = { golden = 52 },
    ["7a: optimiser wall time"] = { timing = true },
    ["7b (theta +-10): range"] = { golden = 6041.1091824754249, paper = { 5400, 6600, "6000 km +-10 %" } },
    ["7b (theta +-10): flight duration"] = { golden = 4209.4511544611105, paper = { 3795, 4639, "4217 s +-10 %" } },
    ["7b (theta +-10): engine actuations"] = { golden = 12 },
    ["7b (theta +-10): total engine-on time"] = { golden = 1267.6815426199073, paper = { 1148, 1404, "1276 s +-10 %" } },
    ["7b (theta +-10): mean horizontal speed"] = { golden = 1435.1298924262733, paper = { 1281, 1565, "1423 m/s +-10 %" } },
    ["7b (theta +-10): theta max, basic segment"] = { golden = 9.3921604960502449, paper = { 0, 10.1, "at most +10 deg (eps 0.1)" } },
    ["7b (theta +-10): theta min, basic segment"] = { golden = -9.3057133587081609, paper = { -10.1, 0, "at least -10 deg (eps 0.1)" } },
    ["7b (theta +-10): maximum speed (whole flight)"] = { golden = 2072.5970149952959 },
    ["7b (theta +-10): lowest dip"] = { golden = 23.433878089339764 },
    ["7b (theta +-10): ramjet time outside its Isp table"] = { golden = 368.75032323642938 },
    ["7b (theta +-10): evaluations to reach 6000 km"] = { golden = 201 },
    ["7b (theta +-10): optimiser wall time"] = { timing = true },
    ["7b: theta bounds hold (eps 0.1 deg)"] = { golden = 1, paper = { 1, 1, "held" } },
  },
  ["Fig. 9"] = {
    ["9a K = 1.5: longest optimised skip range"] = { golden = 3150.8735067702714 },
    ["9a K = 3.5: longest optimised skip range"] = { golden = 6406.9629590241502 },
    ["9b K = 1.5: longest optimised skip range"] = { golden = 4798.85985739842 },
    ["9b K = 3.5: longest optimised skip range"] = { golden = 10037.964862736688, paper = { 9350, 12650, "11 000 km +-15 % (quick budget)" } },
    ["9a K = 3.5: mean speed over V0 (low)"] = { golden = 1538.9042142270789, paper = { 1350, 1650, "about 1500 m/s +-10 %" } },
    ["9a K = 3.5: mean speed over V0 (high)"] = { golden = 1589.7790019707506, paper = { 1350, 1650, "about 1500 m/s +-10 %" } },
    ["wall time of the sweep"] = { timing = true },
  },
  ["Fig. 10"] = {
    ["a K = 1.5: heat per km, cruise / skip, best flights"] = { golden = 4.4690787896494628 },
    ["b K = 1.5: heat per km, cruise / skip, best flights"] = { golden = 6.0261846272336381 },
    ["K = 1.5: heat per km, cruise / skip, same V0 (median)"] = { golden = 1.6232874657043703 },
    ["a K = 3.5: heat per km, cruise / skip, best flights"] = { golden = 9.6077771704110067, paper = { 5, 20, "about 10, within a factor 2" } },
    ["b K = 3.5: heat per km, cruise / skip, best flights"] = { golden = 12.967693452155324, paper = { 5, 20, "about 10, within a factor 2" } },
    ["K = 3.5: heat per km, cruise / skip, same V0 (median)"] = { golden = 3.7050159866608259 },
  },
  ["Burya"] = {
    ["Burya: cruise range at 21.5 km, M 3.15 (preset)"] = { golden = 7031.5440865725132, paper = { 6500, 8000, "between flown 6500 and planned 8000 km" } },
    ["Burya: against the planned range"] = { golden = 7031.5440865725132, paper = { 6500, 8000, "between flown 6500 and planned 8000 km" } },
    ["Burya: range over H 17.5-25.5 km, M 3.1-3.2 (low)"] = { golden = 6874.9936735335941 },
    ["Burya: range over H 17.5-25.5 km, M 3.1-3.2 (high)"] = { golden = 7204.2261728779195 },
    ["Burya: throttle needed at the start"] = { golden = 0.45335948037715185 },
  },
  ["Sensitivity"] = {
    ["Fig. 7 schedule optimised once: extrapolate, cubic, dopri5 (defaults)"] = { golden = 6139.8740088345712 },
    ["Fig. 7 schedule optimised once: envelope clamp"] = { golden = 6792.8786809240255 },
    ["Fig. 7 schedule optimised once: envelope cutoff"] = { golden = 6042.3815921581845 },
    ["Fig. 7 schedule optimised once: interp linear"] = { golden = 6092.641870794725 },
    ["Fig. 7 schedule optimised once: isp fit"] = { golden = 6133.9445959853529 },
    ["Fig. 7 schedule optimised once: rk2, dt = 0.1 s (the paper's)"] = { golden = 6139.6809462716246 },
    ["Fig. 7 schedule optimised once: dopri5 rtol 1e-6"] = { golden = 6139.8298999473427 },
    ["Fig. 7 schedule optimised once: dopri5 rtol 1e-10"] = { golden = 6139.8738097637188 },
    ["one 30 s burn from t = 0: theta max in the first skip"] = { golden = 14.432516036693727 },
  },
  ["Throttle"] = {
    ["Fig. 7, 15 burns, direct from the best known (nlopt:LN_SBPLX)"] = { golden = 6191.9684193056573 },
    ["Fig. 7, 15 burns, direct_throttle from the best known (nlopt:LN_SBPLX)"] = { golden = 6189.6048721636189 },
    ["Fig. 7, 15 burns, direct from the best known (nlopt:LN_BOBYQA)"] = { golden = 6189.5086591698928 },
    ["Fig. 7, 15 burns, direct_throttle from the best known (nlopt:LN_BOBYQA)"] = { golden = 6187.0989286200547 },
  },
}

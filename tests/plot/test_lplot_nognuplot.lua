-- Without gnuplot (SKIPJET_GNUPLOT=/nonexistent or a PATH without it, set
-- by the test's environment): every plot call fails with the one clear
-- message, and the rest of the API works as before.
local here = arg[0]:match("^(.*)/") or "."
package.path = here .. "/../lua/?.lua;" .. package.path
local T = require "tap"
local sj = require "skipjet"

local tr = sj.simulate(sj.preset("fig7"))
T.ok(tr.summary.range > 1e6, "sj.simulate works without gnuplot")
T.ok(sj.atmosphere(11000).T > 216, "sj.atmosphere works")
local out = (os.getenv("TMPDIR") or "/tmp") .. "/skipjet-nognuplot.png"
T.raises(function() sj.plot(tr, { png = out }) end, "gnuplot is not installed", "sj.plot to PNG")
T.raises(function() sj.plot(tr, { text = true }) end, "apt-get install gnuplot-nox", "sj.plot to text says how to install it")
T.raises(function() sj.gnuplot("print 1") end, "gnuplot is not installed", "sj.gnuplot")
T.ok(io.open(out) == nil, "no file written")
T.ok(sj.simulate(sj.preset("fig5")).summary.range > 0, "and simulating still works after")
T.done()

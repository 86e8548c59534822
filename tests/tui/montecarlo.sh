#!/usr/bin/env bash
# m: a Monte Carlo of the current scenario in the background. Its
# statistics are those sj.montecarlo gives for the same dispersions, seed
# and sample count (flown by `skipjet run` here); a long run shows its
# count growing while the editor stays live, Esc stops it and keeps the
# samples done and their percentiles; a bad setting is refused with a
# message naming it and the text typed comes back at the next m. TAP.
# Usage: montecarlo.sh SKIPJET_EXE
EXE=${1:?usage: montecarlo.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"

DISP='mass=0.01, cx=0.05, K=0.05, isp=0.03, V0=0.01'
# mc SETTINGS: m, the settings typed over the defaults, Enter
mc() { keys m; wait_for 'Monte Carlo \(of nominal' && keys C-u && lit "$1" && keys Enter; }
count() { screen | sed -n 's/.*samples \([0-9]*\)\/.*/\1/p' | head -1; }
pcts() { screen | grep -Eo 'p5 [0-9.]+  p50 [0-9.]+  p95 [0-9.]+ km' | head -1; }

cat >"$WORK/mc.lua" <<'LUA'
local sj = require "skipjet"
local rel = function(sd) return { "normal", sd, relative = true } end
local r = sj.montecarlo("fig7", { samples = 200, seed = 3, outputs = { "range" }, dispersions = {
  ["vehicle.mass"] = rel(0.01), ["vehicle.cx"] = rel(0.05), ["vehicle.K"] = rel(0.05),
  ["engine.isp_scale"] = rel(0.03), ["start.V"] = rel(0.01) } }).stats.range
print(("range mean %.1f km  sd %.1f km"):format(r.mean / 1e3, r.sd / 1e3))
print(("p5 %.1f  p50 %.1f  p95 %.1f km"):format(r.p05 / 1e3, r.p50 / 1e3, r.p95 / 1e3))
LUA
mapfile -t want < <("$EXE" run "$WORK/mc.lua")

start; ready
keys m
DESC="m asks for the settings, the defaults filled in (relative normal sd)"
check eval 'wait_for "Monte Carlo \(of nominal: normal sd, uniform half-width\): .*samples=500, seed=1" &&
    keys Home && wait_for ": mass=0.01, cx=0.05, K="'
keys End C-u; lit "$DISP, samples=200, seed=3"; keys Enter
DESC="a run of 200 samples ends with all 200 flown"
check wait_for 'Monte Carlo done: 200 of 200 samples, 0 failed' 60
DESC="its mean and sd are sj.montecarlo's for the same plan (${want[0]:-?})"
check eval 'screen | grep -qF -- "${want[0]:-none}"'
DESC="its p5, p50, p95 are sj.montecarlo's (${want[1]:-?})"
check eval 'screen | grep -qF -- "${want[1]:-none}"'
DESC="a histogram of the ranges is drawn between the least and the largest"
check eval 'screen | grep -q "█" && screen | grep -Eq "[0-9]+\.[0-9] km +[0-9]+\.[0-9] km"'
keys Escape
DESC="Esc closes the Monte Carlo's results: the run's results are back"
check eval 'wait_for "range +[0-9.]+ km" && ! screen | grep -q "Monte Carlo ("'

mc "$DISP, samples=100000, seed=1"
DESC="a long run shows its count growing"
check eval 'wait_for "samples [1-9][0-9]*/100000" 30 && c1=$(count) && wait_until "[ \"\$(count)\" -gt $c1 ]" 30'
DESC="the percentiles appear while it runs"
check wait_for 'p5 [0-9.]+  p50 [0-9.]+  p95 [0-9.]+ km' 20
edit_K 3.4
DESC="the editor stays live while it runs"
check eval 'wait_for "K +3.4" && screen | grep -q "Monte Carlo (running"'
keys Escape
DESC="Esc stops it, saying how many samples were done"
check wait_for 'Monte Carlo stopped: [0-9]+ of 100000 samples' 30
n1=$(count) p1=$(pcts)
sleep 1
DESC="the samples done and their percentiles stay ($n1: $p1)"
check eval '[ -n "$p1" ] && [ "$n1" -gt 0 ] && [ "$(count)" = "$n1" ] && [ "$(pcts)" = "$p1" ] && screen | grep -q "Monte Carlo (stopped"'
keys Escape

mc "$DISP, K=-0.05"
DESC="a bad dispersion is refused with a message naming it"
check wait_for 'montecarlo: K = -0.05: a fraction of the nominal in 0 .. 0.5 required'
mc 'samples=0, K=0.05'
DESC="a bad sample count is refused with a message naming it"
check wait_for 'montecarlo: samples = 0: an integer in 1 .. 100000 required'
keys m
DESC="the next m shows what was typed (the edits are not lost)"
check wait_for 'Monte Carlo \(of nominal.*samples=0, K=0.05'
# the TUI held a moment, as under load: the editor shows K all along, the
# prompt's going is what is waited for
lag 1; keys Escape
DESC="the session goes on: the edited K is still there"
check eval 'wait_gone "Monte Carlo \(" && screen | grep -Eq "^[* ] *K +3\.4 "'

# held again: the help is paged only once each page is drawn
lag 2; keys '?'
DESC="the help screen lists m"
check help_find 'm +Monte Carlo of the scenario in the background'
keys Escape; wait_gone 'Monte Carlo of the scenario'

mc "$DISP, samples=100000"
wait_for 'samples [1-9]' 30
keys q
DESC="q during a run quits cleanly (the run is stopped)"
check eval 'wait_for "Quit" && keys y && wait_for "\[exit=0\]" 30'
stop
done_testing

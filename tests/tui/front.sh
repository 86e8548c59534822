#!/usr/bin/env bash
# A multi-objective run in the TUI (pagmo:nsga2, range against heat load):
# its Pareto front is drawn live in the plot pane, the best-range and
# least-Q points marked; Esc stops the run and keeps the front found;
# < and > move along it, Enter picks a point, whose schedule is then the
# result for a or d (its trajectory flown: the results show the range the
# front gives for it), and f switches the pane to the trajectory and back.
# Needs pagmo (optim.sh checks the message without it). TAP.
# Usage: front.sh SKIPJET_EXE
EXE=${1:?usage: front.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"
has_pagmo() { "$EXE" run -e 'local sj = require("skipjet"); os.exit(sj.optimize and pcall(sj.optimize, sj.preset("fig7"), {method = "pagmo:cmaes", evals = 10}) and 0 or 1)' >/dev/null 2>&1; }
if ! has_pagmo; then
    echo "1..0 # SKIP built without pagmo"
    exit 77
fi
npoints() { screen | sed -n 's/.*Pareto front (so far): \([0-9]*\) points.*/\1/p' | head -1; }

start; ready
keys o; wait_for 'optimise \(Enter starts\)'; keys C-u
lit 'burns=3, method="pagmo:nsga2", objectives={"range", "Q"}, evals=200000, seed=1'; keys Enter
DESC="the status line names the method and both objectives"
check wait_for 'optimising: [0-9]+ evaluations.*pagmo:nsga2 \(range, Q\)' 30
DESC="the front is drawn in the plot pane while the run goes"
check wait_for 'Pareto front \(so far\): [0-9]+ points, Q against range' 60
first=$(npoints); seen=$first
for ((i = 0; i < 300 && seen == first; i++)); do sleep 0.2; seen=$(npoints); [ -n "$seen" ] || seen=$first; done
DESC="its points arrive as the run goes ($first, then $seen)"
check [ "$seen" != "$first" ]
DESC="the best-range and least-Q points are marked and given under the plot"
check eval 'screen | grep -Eq "R: best range [0-9.]+ km   Q: least Q [0-9.e+]+" && screen | grep -q "R" && screen | grep -q "Q"'
keys '>'
DESC="> puts the cursor on the first point and says its values"
check wait_for 'front point 1 of [0-9]+: range [0-9.]+ km, Q [0-9.e+]+ \(Enter picks it\)'
keys Enter
DESC="Enter while the run goes says to stop it first"
check wait_for 'the front is still growing: Esc stops the run'
keys Escape
DESC="Esc stops the run and keeps the front found (the result's, flown again)"
check eval 'wait_for "Pareto front \(final\): [1-9][0-9]* points" 60 && wait_for "optimised: " 30'
keys '>' '>'
wait_for 'front point [0-9]+ of [0-9]+: '
keys Enter
DESC="Enter picks the point: its schedule is the result waiting for a or d"
check wait_for 'front point [0-9]+ of [0-9]+ picked: range [0-9.]+ km, Q [0-9.e+]+\. a accepts its schedule, d discards' 20
want=$(screen | sed -n 's/.*picked: range \([0-9.]*\) km.*/\1/p' | head -1)
DESC="the picked point's trajectory is shown: the results give its range ($want km)"
check eval '[ -n "$want" ] && wait_for "range +$want km" 20'
keys f
DESC="f shows the trajectory in the pane"
check eval 'wait_gone "Pareto front \(final\)" && wait_for "(L|t) \[(km|s)\]" 20'
keys f
DESC="... and f again the front, the picked point marked"
check eval 'wait_for "Pareto front \(final\): [0-9]+ points, Q against range; the picked point is proposed"'
keys a
DESC="a accepts the picked schedule into the editor: 3 burns, the range the front gave"
check eval 'wait_for "optimised schedule accepted \(pagmo:nsga2 \(range, Q\)" && wait_for "range +$want km" 20 &&
    keys g "}" "}" "}" "}" "}" "}" "}" && wait_for "schedule +3 burns" 20'
DESC="after it, the pane shows the trajectory again"
check eval 'wait_gone "Pareto front" && wait_for "(L|t) \[(km|s)\]" 20'
stop
done_testing

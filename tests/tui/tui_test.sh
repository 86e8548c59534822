#!/usr/bin/env bash
# TUI tests: drive the real skipjet program in tmux (tests/tui/lib.sh),
# send keys, poll the screen as a user would look at it. TAP output.
# Skips (77) without tmux.
# Usage: tui_test.sh SKIPJET_EXE
EXE=${1:?usage: tui_test.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"


# 1
DESC="opens on the fig7 preset with its results and a plot"
start
check ready
DESC="the editor shows the scenario's fields with units"
check wait_for 'mass +600 kg'
stop

# 3-5
start; ready
R0=$(range_km); R1=
edit_K -1
DESC="a bad value (vehicle.K = -1) shows the binding's message and keeps the old value"
check eval 'wait_for "vehicle.K: must be >= 0" && screen | grep -Eq "^ *K +3.5"'
edit_mass -1
DESC="a bad mass (-1) shows the binding's message and keeps 600 kg"
check eval 'wait_for "vehicle.mass: must be > 0 \(got -1\)" && screen | grep -Eq "^ *mass +600 kg"'
edit_K 2.5
DESC="a good edit (vehicle.K = 2.5) changes the range shown"
check eval 'wait_for "K +2.5" && wait_for "modified" && for i in $(seq 50); do R1=$(range_km); [ -n "$R1" ] && [ "$R1" != "$R0" ] && break; sleep 0.1; done; [ -n "$R1" ] && [ "$R1" != "$R0" ]'
echo "# edit to results and plot on screen: $(screen | sed -n 's/.*on screen \([0-9]*\) ms.*/\1/p' | head -1) ms (header)"
keys u
DESC="undo restores the old value and range ($R0 km)"
check eval 'wait_for "K +3.5" && wait_for "range +$R0 km" && wait_gone "modified"'
stop

# 6-9 console
start; ready
keys :
wait_for 'Lua console  Enter runs'
lit 'print(2+3)'; keys Enter
DESC="the console evaluates print(2+3)"
check wait_for '^5$'
lit 'error("boom")'; keys Enter
DESC="a Lua error shows in the console with a traceback"
check eval 'wait_for "console:1: boom" && wait_for "stack traceback"'
# ThreadSanitizer runs a signal handler only at a call it intercepts, which
# a pure Lua loop never makes: under TSan the loop calls os.time()
loop='while true do end'
[ "${SKIPJET_TSAN:-}" = 1 ] && loop='while true do os.time() end'
# the TUI held a moment (as under load) while the line is typed: Ctrl-C
# once the loop runs, as one sent before the line was read finds nothing
# to stop, and the loop would then never end
lag 1; lit "$loop"; keys Enter
wait_for 'running\.\.\. \(Ctrl-C stops\)'
keys C-c
DESC="Ctrl-C stops '$loop' and the console keeps working"
check eval 'wait_for "interrupted!" && lit "print(\"still\" .. \"here\")" && keys Enter && wait_for "^stillhere$"'
lit 'scenario = scenario:with{["vehicle.mass"] = 650}'; keys Enter
DESC="assigning scenario in the console updates the editor"
check eval 'wait_for "accepted into the editor" && wait_for "mass +650 kg"'
lit 'scenario = 5'; keys Enter
DESC="a bad scenario from the console is refused and the editor keeps its own"
check eval 'wait_for "scenario not accepted" && screen | grep -Eq "mass +650 kg"'
printf '%s\n' 'io.write("from ", "script\n")' 'scenario = scenario:with{["vehicle.fuel"] = 300}' >"$WORK/script.lua"
lit ":run $WORK/script.lua"; keys Enter
DESC=":run FILE runs a script in the console (io.write shows, its scenario reaches the editor)"
check eval 'wait_for "^from script$" && wait_for "fuel +300 kg"'
keys Escape
DESC="the console history is kept in \$XDG_STATE_HOME/skipjet/history"
check grep -qx 'print(2+3)' "$STATE/skipjet/history"
stop

# 12-13 help, views
start; ready
keys '?'
DESC="? opens the help with every key"
check eval 'wait_for "skipjet help" && wait_for "next field" && keys Space && wait_for "Ctrl-S +save the scenario"'
keys Escape
DESC="Esc closes the help"
check eval 'wait_gone "skipjet help" && wait_for "range +[0-9.]+ km"'
keys v
DESC="v cycles the plot view (H-L -> V-t)"
check eval 'wait_for "view V-t" && wait_for "V \[m/s\]"'
keys v v v v z
DESC="the Fig. 8 view draws H, V and theta panels (zoomed at 80x24)"
check eval 'wait_for "view Fig. 8" && wait_for "(theta|θ) \[deg\]" && wait_for "H \[km\]"'
# the ground track: a message without the 3-DOF model, the track with it
keys v
DESC="the ground-track view of a planar run says what brings lat and lon"
check wait_for 'ground track: this run has no lat, lon \(set earth.track'
stop
"$EXE" run -e 'print(tostring(require("skipjet").preset("fig7"):with { earth = { rotation = true, lat0 = 30, azimuth = 45 } }))' >"$WORK/earth.lua"
start -- "$WORK/earth.lua"; ready
keys V
DESC="V from H-L shows the ground track of a rotating-Earth run (lon-lat axes)"
check eval 'wait_for "view ground track" && wait_for "lat(itude)? \[deg\]" && wait_for "lon(gitude)? \[deg\]"'
keys g '}' '}' '}' '}' '}' '}' j j j j j
DESC="the editor shows the earth fields"
check eval 'wait_for "rotation +true" && wait_for "lat0 +30 deg" && wait_for "azimuth +45 deg"'
stop

# 16 PNG export
start; ready
keys e
wait_for 'export plot \(png, svg, pdf\): '
keys C-u; lit "$WORK/plot.png"; keys Enter
DESC="e exports the plot to a PNG file"
check eval 'wait_for "wrote .*plot.png" 15 && [ "$(head -c 4 "$WORK/plot.png" | od -An -c | tr -d " ")" = "211PNG" ]'
keys c
wait_for 'export trajectory to CSV: '
keys C-u; lit "$WORK/traj.csv"; keys Enter
DESC="c exports the trajectory to CSV"
check eval 'wait_for "wrote .*traj.csv \([0-9]+ rows\)" && head -1 "$WORK/traj.csv" | grep -q "^t" && [ "$(wc -l <"$WORK/traj.csv")" -gt 1000 ]'
# 17 save round trip
edit_K 2.5; wait_for 'K +2.5'
keys C-s
wait_for 'save scenario as: '
keys C-u; lit "$WORK/saved.lua"; keys Enter
DESC="Ctrl-S saves a scenario file that sj.load reads back"
check eval 'wait_for "saved .*saved.lua" && [ "$("$EXE" run -e "print(require(\"skipjet\").load(arg[1]).vehicle.K)" "$WORK/saved.lua")" = 2.5 ]'
keys C-s; wait_for 'save scenario as: '
keys C-u; lit "$WORK/plot.png"; keys Enter
DESC="saving over another existing file asks first"
check eval 'wait_for "exists. Overwrite" && keys n && wait_for "not written: .*plot.png exists" && [ "$(head -c 4 "$WORK/plot.png" | od -An -c | tr -d " ")" = "211PNG" ]'
# 18b a save writes through a symlink and keeps the mode of the file it replaces
printf -- '-- old\n' >"$WORK/private.lua"; chmod 600 "$WORK/private.lua"
ln -s private.lua "$WORK/link.lua"
keys C-s; wait_for 'save scenario as: '
keys C-u; lit "$WORK/link.lua"; keys Enter
DESC="Ctrl-S over a symlink to a 0600 file: the link stays, the file it names gets the scenario and keeps 0600"
check eval 'wait_for "exists. Overwrite" && keys y && wait_for "saved .*link.lua" && [ -L "$WORK/link.lua" ] && [ "$(stat -c %a "$WORK/private.lua")" = 600 ] && grep -q "skipjet scenario" "$WORK/private.lua"'
stop

# 19 quit with unsaved changes
start; ready
edit_K 3; wait_for 'K +3 '
keys q
DESC="quitting with unsaved changes asks, n stays, y quits and restores the terminal"
check eval 'wait_for "Quit without saving" && keys n && wait_gone "Quit without saving" && screen | grep -q "range" && keys q && wait_for "Quit without saving" && keys y && wait_for "^\[exit=0\]"'
stop

# 20 TERM=vt100 and NO_COLOR
start TERM=vt100 NO_COLOR=1
DESC="works with TERM=vt100 and NO_COLOR (results, editing)"
check eval 'ready && edit_K 2.5 && wait_for "K +2.5" && wait_for "vehicle.K = 2.5"'
stop

# 21 resize
start; ready
tmux -L "$S" resize-window -t "$S" -x 60 -y 20
DESC="resizing to 60x20 and back redraws; a tiny window says it is too small"
check eval 'wait_for "range +[0-9.]+ km" && tmux -L "$S" resize-window -t "$S" -x 40 -y 10 && wait_for "too small" && tmux -L "$S" resize-window -t "$S" -x 80 -y 24 && wait_for "range +[0-9.]+ km" && wait_for "L \[km\]"'
stop

# 22 a scenario file on the command line; the schedule editor
start -- "$WORK/saved.lua"
DESC="skipjet FILE.lua opens the file"
check eval 'ready && wait_for "saved.lua" && screen | grep -Eq "^ *K +2.5"'
keys g '}' '}' '}' '}' '}' '}' '}' j
wait_for 'h/l on/off'
keys l +
DESC="schedule rows: l selects the off time, + moves it by 1 s"
check wait_for 'schedule\[1\] = 0 - 86 s'
keys a
DESC="a adds a burn after the selected one, d deletes it, u undoes"
check eval 'wait_for "burn added" && wait_for "schedule +16 burns" && keys d && wait_for "burn 2 deleted" && wait_for "schedule +15 burns" && keys u && wait_for "schedule +16 burns"'
keys C-o
DESC="Ctrl-O with unsaved changes asks, then opens the file"
check eval 'wait_for "Open another file anyway" && keys y && wait_for "open scenario: " && keys C-u && lit "$WORK/saved.lua" && keys Enter && wait_for "opened .*saved.lua" && wait_for "schedule +15 burns" && wait_gone "modified"'
stop

# 25 the optimiser
start; ready
if "$EXE" run -e 'os.exit(require("skipjet").optimize and 0 or 1)' >/dev/null 2>&1; then
    keys o
    wait_for 'optimise \(Enter starts\)'
    keys C-u; lit 'burns=15, evals=100000, seed=1'; keys Enter
    DESC="o runs the optimiser in the background with progress; Esc stops, a accepts the best"
    check eval 'wait_for "optimising: [0-9]+ evaluations, best [0-9.]+ km" 20 && sleep 1 && keys Escape && wait_for "optimised: " 20 && keys a && wait_for "optimised schedule accepted" && wait_for "modified"'
else
    keys o
    DESC="o says the optimiser is not available"
    check wait_for 'optimiser not available'
fi
stop

# 26 without a terminal
DESC="without a terminal it says so, points to 'skipjet run' and exits 2"
check eval '"$EXE" </dev/null >"$WORK/out" 2>&1; rc=$?; [ $rc = 2 ] && grep -q "skipjet run" "$WORK/out"'

done_testing

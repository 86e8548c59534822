#!/usr/bin/env bash
# The habits of vim and htop, and the frictions a daily user hit: the
# message log, redo, search, moving a burn, math.pi, adding a boost, file
# prompts (~, Tab), new files, mission scripts opened by mistake, the
# pinned curve's label, the console (multi-line chunks, tables, scrolling,
# io.read). TAP.
# Usage: friction.sh SKIPJET_EXE   (W=.. H=.. for another size)
EXE=${1:?usage: friction.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"
sel_line() { screen | grep -E "$1" | head -1; }

start; ready
# a message longer than the status line, whole in the log
keys G k Enter; wait_for 'output.dt \[s\] = '; keys C-u; lit '0.001'; keys Enter
wait_for 'output.dt: 0.001 s gives'
keys M
DESC="M opens the message log with every message in full"
check eval 'wait_for "skipjet messages" && wait_for "output.dt or output.max_rows, or lower stop.t_max"'
keys Escape; keys u
edit_K 'math.pi'
DESC="math.pi is accepted like pi"
check wait_for 'vehicle.K = 3.14159'
edit_K 2.5; wait_for 'K +2.5'
keys u; wait_for 'K +3.14159'
keys C-r
DESC="Ctrl-R redoes what u undid"
check eval 'wait_for "redone" && wait_for "K +2.5"'
keys /; wait_for '^/'; lit 'theta_max'; keys Enter
DESC="/ finds a field by its name; n goes on (wrapping)"
check eval 'wait_for "^/theta_max" && keys n && wait_for "search wrapped: /theta_max"'
keys /; lit 'boost.kind'; keys Enter; wait_for '/boost.kind'
keys Enter
DESC="cycling boost.kind on fig7 adds a boost whose fuel fits, and says so"
check wait_for 'boost.kind = solid \(boost.fuel 120 kg to fit'
keys u
keys /; lit 'schedule'; keys Enter; keys j; wait_for 'h/l on/off'
keys '>'
DESC="> moves a whole burn 1 s later"
check wait_for 'schedule\[1\] = 1 - 86 s'
keys '<'; wait_for 'schedule\[1\] = 0 - 85 s'
keys g p; edit_K 3.6; wait_for 'K +3.6'
DESC="the pinned curve is labelled with what differs; the results show the change against it"
check eval 'wait_for "pinned: K 2.5" && wait_for "Δrange +[-+]?[0-9.]+ km vs pin"'
stop

# files
mkdir -p "$HOME/cases"
"$EXE" run -e 'local f = io.open(arg[1], "w") f:write(tostring(require("skipjet").preset("fig5"))) f:close()' "$HOME/cases/fig5-copy.lua"
printf 'local sj = require "skipjet"\nprint(sj.simulate(sj.preset("fig7")).summary.range)\n' >"$WORK/mission.lua"
start; ready
keys C-o; wait_for 'open scenario: '; keys C-u; lit '~/cas'; keys Tab
DESC="Tab completes a path in a file prompt, ~ as the home folder"
check eval 'wait_for "open scenario: $HOME/cases/" && keys Tab && wait_for "open scenario: $HOME/cases/fig5-copy.lua" && keys Enter && wait_for "opened .*fig5-copy.lua"'
keys C-s; wait_for 'save scenario as: '; keys C-u; lit '~/saved-home.lua'; keys Enter
DESC="~ in a file prompt is the home folder"
check eval 'wait_for "saved .*saved-home.lua" && [ -s "$HOME/saved-home.lua" ]'
keys C-o; wait_for 'open scenario: '; keys C-u; lit "$WORK/mission.lua"; keys Enter
DESC="opening a mission script says where scripts run"
check eval 'wait_for "sandboxed; to run a script: skipjet run" || (keys M && wait_for "to run a script: skipjet run")'
stop

start -- "$WORK/brand-new.lua"
DESC="skipjet FILE on a missing file starts a new scenario named after it"
check eval 'wait_for "brand-new.lua \(new\)" && wait_for "name +brand-new" && ready'
keys C-s; wait_for 'save scenario as: '; keys Enter
DESC="... which Ctrl-S creates"
check eval 'wait_for "saved .*brand-new.lua" && "$EXE" run -e "assert(require(\"skipjet\").load(arg[1]).name == \"brand-new\")" "$WORK/brand-new.lua"'
stop

# the console
start; ready
keys :; wait_for 'Lua console  Enter runs'
console 'function twice(x)'; console 'return 2 * x'
DESC="an unfinished chunk goes on in the next line (>>)"
check eval 'wait_for "^>> return 2 \* x" && console "end" && console "twice(21)" && wait_for "^42$"'
console '{1, "two", k = {deep = {er = {est = {}}}}, [10] = true}'
DESC="tables are printed readably, nested to a depth"
check wait_for '^\{1, "two", \[10\] = true, k = \{deep = \{er = \{\.\.\.\}\}\}\}$'
console 'print(io.read())'
DESC="io.read() does not block the screen (no input: nil)"
check wait_for '^nil$'
for i in $(seq 30); do console "print($i)"; done
wait_for '^30$'
keys PPage
DESC="scrolled back, the console says so"
check eval 'wait_for "scrolled back [0-9]+ lines: PgDn" && keys NPage && wait_gone "scrolled back"'
stop

done_testing

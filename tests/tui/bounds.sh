#!/usr/bin/env bash
# Every history the TUI keeps has a bound (share/doc/tui.md): the undo list
# the last 100 changes, the message log the last 500 messages, the
# console's output the last 2000 lines, the console's history the last
# 1000 lines (in memory and in its file, which is trimmed when the TUI
# starts). Each is filled past its bound here and its oldest kept entry
# checked. TAP.
# Usage: bounds.sh SKIPJET_EXE (at 120x40)
EXE=${1:?usage: bounds.sh SKIPJET_EXE}
W=${W:-120} H=${H:-40}
. "$(dirname "$0")/lib.sh"

rep() { tmux -L "$S" send-keys -t "$S" -N "$1" "$2"; } # rep N KEY: KEY N times

# the console's history file, 1005 lines, before the TUI starts
mkdir -p "$XDG_STATE_HOME/skipjet"
hist=$XDG_STATE_HOME/skipjet/history
seq 1 1005 | sed 's/^/h = /' >"$hist"
SHARED_STATE=1 start; ready

DESC="the history file is trimmed to its last 1000 lines when the TUI starts"
check eval '[ "$(wc -l <"$hist")" = 1000 ] && [ "$(head -1 "$hist")" = "h = 6" ] && [ "$(tail -1 "$hist")" = "h = 1005" ]'

# undo: 105 nudges of K (3.5 to 14), then 110 undos: the last 100 come back
goto_K
rep 105 +
wait_for '^[* ] *K +14( |$)' 30
rep 110 u
DESC="the undo list keeps the last 100 changes: 110 undos after 105 nudges stop at K = 4"
check eval 'wait_for "nothing to undo" 30 && wait_for "^[* ] *K +4( |\$)" 10'

# the message log: 105 nudges, 100 undos, "nothing to undo", 100 redos,
# 100 undos, 100 redos are 506 messages; it keeps the last 500, the 7th
# (vehicle.K = 4.2) first
rep 100 C-r; wait_for 'redone \(0 more\)' 30
rep 100 u; wait_for 'undone \(0 more\)' 30
rep 100 C-r; wait_for 'redone \(0 more\)' 30
keys M; wait_for 'skipjet messages'
rep 100 PPage
DESC="the message log keeps the last 500 messages (the oldest six gone)"
check eval 'wait_for "^ vehicle.K = 4.2\$" 5 && ! screen | grep -q "vehicle.K = 4.1\$"'
keys Escape

# the console's output: 2500 lines printed, the last 2000 lines kept (the
# banner and the typed line are two of the 2502)
keys :; wait_for 'Lua console'
console 'for i = 1, 2500 do print("line " .. i) end'
wait_for '^line 2500' 20
# back further than there is: the scroll stops with the oldest line kept
# at the top (it used to go on into blank pages)
rep 1000 PPage
DESC="the console keeps the last 2000 lines of output (line 501 the oldest, at the top when scrolled back all the way)"
check eval 'wait_for "^line 501\$" 5 && ! screen | grep -q "^line 500\$" && screen | grep -A1 "Lua console" | tail -1 | grep -q "^line 501\$"
rep 1000 NPage

# the console's history: 1000 loaded, the loop above and three more typed;
# Up through all of them ends at the oldest kept: h = 10
for i in 1 2 3; do console "x = $i"; done
wait_for 'x = 3'
rep 1100 Up
DESC="the console's history keeps the last 1000 lines in a session (Up ends at h = 10)"
check eval 'wait_for "> h = 10 *\$" 10'
DESC="the history file holds the typed lines after the kept ones"
check eval '[ "$(tail -1 "$hist")" = "x = 3" ]'
stop
done_testing

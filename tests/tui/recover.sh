#!/usr/bin/env bash
# The recovery file (vim's swap file): unsaved changes survive SIGTERM,
# SIGHUP and SIGKILL and are offered at the next start for the same file;
# a clean exit or a save leaves none. TAP.
# Usage: recover.sh SKIPJET_EXE
EXE=${1:?usage: recover.sh SKIPJET_EXE}
SHARED_STATE=1
. "$(dirname "$0")/lib.sh"
REC=$XDG_STATE_HOME/skipjet/recovery
"$EXE" run -e 'local f = io.open(arg[1], "w") f:write(tostring(require("skipjet").preset("fig7"))) f:close()' "$WORK/case.lua"
recfile() { ls "$REC"/*case.lua.lua 2>/dev/null | head -1; }
wait_rec() { local i; for ((i = 0; i < 100 * SLOW; i++)); do [ -n "$(recfile)" ] && grep -q "$1" "$(recfile)" && return 0; sleep 0.1; done; return 1; }

start -- "$WORK/case.lua"; ready
edit_K 2.5; wait_for 'K +2.5'
DESC="a moment after a change the recovery file holds it (readable by the user only)"
check eval 'wait_rec "K = 2.5" && [ "$(stat -c %a "$(recfile)")" = 600 ]'
kill -TERM "$(tui_pid)"
DESC="SIGTERM with unsaved changes exits 143 and keeps the recovery file"
check eval 'wait_for "^\[exit=143\]" && [ -n "$(recfile)" ] && ! grep -q "K = 2.5" "$WORK/case.lua"'
stop

start -- "$WORK/case.lua"
DESC="the next start on the same file offers the recovery; y takes it (modified, K 2.5)"
check eval 'wait_for "Recover the unsaved changes of case.lua from .*\? \(y/n\)" && keys y && wait_for "recovered the unsaved changes" && wait_for "K +2.5" && wait_for "modified"'
keys u
DESC="u after the recovery returns to the file's own scenario"
check eval 'wait_for "K +3.5" && wait_gone "modified"'
DESC="... and with nothing unsaved the recovery file goes"
check eval 'for i in $(seq $((50 * SLOW))); do [ -z "$(recfile)" ] && break; sleep 0.1; done; [ -z "$(recfile)" ]'
edit_K 2.7; wait_for 'K +2.7'; wait_rec 'K = 2.7'
kill -KILL "$(tui_pid)"
DESC="after SIGKILL the change written a moment after it is offered; n discards it"
check eval 'wait_for "exit=137" && stop && start -- "$WORK/case.lua" && wait_for "Recover the unsaved changes" && keys n && wait_for "recovery file removed" && wait_for "K +3.5" && [ -z "$(recfile)" ]'
edit_K 2.9; wait_for 'K +2.9'; wait_rec 'K = 2.9'
kill -HUP "$(tui_pid)"
DESC="SIGHUP exits 129 and keeps the recovery file"
check eval 'wait_for "^\[exit=129\]" && wait_rec "K = 2.9"'
stop

start -- "$WORK/case.lua"
wait_for 'Recover the unsaved changes'; keys y; wait_for 'K +2.9'
keys C-s; wait_for 'save scenario as: '; keys Enter
DESC="saving removes the recovery file"
check eval 'wait_for "saved .*case.lua" && for i in $(seq $((50 * SLOW))); do [ -z "$(recfile)" ] && break; sleep 0.1; done; [ -z "$(recfile)" ]'
edit_K 3.1; wait_for 'K +3.1'; wait_rec 'K = 3.1'
keys q; wait_for 'Quit without saving'; keys y
DESC="quitting without saving (a clean exit) removes it"
check eval 'wait_for "^\[exit=0\]" && [ -z "$(recfile)" ]'
stop

start; ready
edit_K 2.2; wait_for 'K +2.2'
DESC="a preset's changes are kept too (%preset%fig7)"
check eval 'for i in $(seq $((100 * SLOW))); do ls "$REC"/%preset%fig7.lua >/dev/null 2>&1 && break; sleep 0.1; done; grep -q "K = 2.2" "$REC/%preset%fig7.lua"'
S1=$S
start
DESC="a second skipjet on the same scenario does not offer the live session's file"
check eval 'wait_for "open in another skipjet \(pid [0-9]+\)" && ! screen | grep -q "Recover the unsaved"'
stop; S=$S1; stop

done_testing

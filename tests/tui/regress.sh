#!/usr/bin/env bash
# Regression tests of the TUI: each reproduces a bug that was found and
# fixed, through the real program in tmux. TAP.
# Usage: regress.sh SKIPJET_EXE   (W=.. H=.. for another window size)
EXE=${1:?usage: regress.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"

# The console user owns the globals: overwriting `skipjet` (or `sj`,
# `require`, `tostring`) must not reach the TUI's own Lua work, which once
# looked `skipjet` up as a global outside a protected call (Lua panic).
start; ready
keys :; wait_for 'Lua console  Enter runs'
console 'skipjet = nil; sj = nil; require = nil; tostring = nil; load = nil; print("gone")'
wait_for '^gone$'
keys Tab; goto_K; keys +
DESC="after 'skipjet = nil' (and other globals) in the console, a nudge still works"
check eval 'wait_for "vehicle.K = 3.6" && wait_for "K +3.6" && ! screen | grep -q "exit="'
keys u; keys :
console 'scenario = scenario:with{["vehicle.mass"] = 650}'
DESC="... and a scenario assigned in the console is still accepted"
check eval 'wait_for "accepted into the editor" && wait_for "mass +650 kg"'
stop

# A console value whose __tostring raises: printing it once ran outside
# any protected call (Lua panic).
start; ready
keys :; wait_for 'Lua console  Enter runs'
console 'setmetatable({}, {__tostring = function() error("no string for you") end})'
DESC="a console value whose __tostring raises gives an error line, not an abort"
check eval 'wait_for "no string for you" && console "print(40 + 2)" && wait_for "^42$" && ! screen | grep -q "exit="'
stop

done_testing

#!/usr/bin/env bash
# The terminal going away (the tmux pane or server killed, an ssh link
# dropped): the TUI writes its recovery file and exits 129 within moments,
# whether SIGHUP reaches it or only its reads fail (EOF, EIO); it never
# spins on a dead terminal. TAP.
# Usage: hangup.sh SKIPJET_EXE
EXE=${1:?usage: hangup.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"
recfile() { ls "$STATE/skipjet/recovery/"*fig7.lua 2>/dev/null | head -1; }
# gone PID: the process ends within 5 s (more in sanitizer builds)
gone() {
    local i
    for ((i = 0; i < 50 * SLOW; i++)); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
    return 1
}
# the status the wrapper wrote, once it is there
status_is() { wait_file "$WORK/exit-$S" 5 && [ "$(cat "$WORK/exit-$S")" = "$1" ]; }

# 1. only the reads fail: the wrapper shell ignores SIGHUP and so stays the
# session's leader, and the kernel sends the TUI no signal
IGNORE_HUP=1 start; ready
pid=$(tui_pid)
edit_K 2.5; wait_for 'K +2.5'
tmux -L "$S" kill-server
DESC="the tmux server killed, no SIGHUP: the TUI is gone within moments"
check gone "$pid"
DESC="... with status 129 (128 + SIGHUP)"
check status_is 129
DESC="... and its recovery file holds the unsaved change"
check eval '[ -n "$(recfile)" ] && grep -q "K = 2.5" "$(recfile)"'
[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null

# 2. SIGHUP and the pane gone together, as when a terminal window closes
IGNORE_HUP=1 start; ready
pid=$(tui_pid)
edit_K 2.7; wait_for 'K +2.7'
kill -HUP "$pid"; tmux -L "$S" kill-pane -t "$S"
DESC="SIGHUP and the pane killed: the TUI is gone within moments, status 129"
check eval 'gone "$pid" && status_is 129'
DESC="... and its recovery file holds the unsaved change"
check eval '[ -n "$(recfile)" ] && grep -q "K = 2.7" "$(recfile)"'
[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null
stop

# 3. the pane killed while the Lua console has the focus and a prompt is open
IGNORE_HUP=1 start; ready
pid=$(tui_pid)
keys :; wait_for 'Lua console  Enter runs'; lit 'print(1'
tmux -L "$S" kill-pane -t "$S"
DESC="the pane killed with the console open: gone within moments, status 129"
check eval 'gone "$pid" && status_is 129'
[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null
stop

done_testing

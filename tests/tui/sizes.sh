#!/usr/bin/env bash
# The TUI at one window size (W x H: the suite runs 120x40, 80x24 and
# 60x15): the screen is whole (header, editor, results, status line), an
# edit, the console, the help, the plot or the one key that shows it,
# Fig. 8, a resize there and back, and a clean quit. TAP.
# Usage: W=80 H=24 sizes.sh SKIPJET_EXE
EXE=${1:?usage: sizes.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"
echo "# window ${W}x${H}"
# every line of the capture fits the window and the frame is in place
whole() {
    local s line n=0
    s=$(screen)
    while IFS= read -r line; do
        [ "${#line}" -le "$W" ] || return 1
        n=$((n + 1))
    done <<<"$s"
    [ "$n" -le "$H" ] && printf '%s\n' "$s" | head -1 | grep -q '^ skipjet | ' &&
        printf '%s\n' "$s" | grep -q '│'
}
# whole within 10 s: a resize's redraw is not atomic, and a capture
# between its lines sees the old width
wait_whole() {
    local i n=$(( 10 * 10 * SLOW ))
    for ((i = 0; i < n; i++)); do
        whole && return 0
        sleep 0.1
    done
    return 1
}
plot_on() { wait_for '(L|t) \[(km|s)\]' 20; }

start; ready
DESC="${W}x${H}: the screen is whole (header, editor, results)"
check eval 'whole && wait_for "range +[0-9.]+ km" && wait_for "mass +600 kg"'
if [ "$H" -ge 20 ]; then
    DESC="${W}x${H}: the plot shows"
    check plot_on
else
    DESC="${W}x${H}: the plot pane names the key that shows it; z shows it, z again returns"
    check eval 'wait_for "plot hidden: z shows it" && keys z && plot_on && keys z && wait_for "plot hidden: z shows it"'
fi
edit_K 2.5
DESC="${W}x${H}: an edit reaches the editor and the results"
check eval 'wait_for "K +2.5" && wait_for "modified" && whole'
keys :; wait_for 'Lua console'
console 'print(20 + 22)'
DESC="${W}x${H}: the console runs a line; Esc closes it"
check eval 'wait_for "^42$" && keys Escape && wait_for "Lua console  \(: or Tab\)" && whole'
keys '?'
DESC="${W}x${H}: the help opens and closes"
check eval 'wait_for "skipjet help" && keys Escape && wait_gone "skipjet help" && whole'
keys v v v v v
if [ "$H" -ge 24 ] && [ "$H" -lt 40 ]; then
    DESC="${W}x${H}: Fig. 8 asks for the zoom, z draws its three panels"
    check eval 'wait_for "Fig. 8 needs 21 rows: z zooms" && keys z && wait_for "(theta|θ) \[deg\]" && keys z'
elif [ "$H" -ge 40 ]; then
    DESC="${W}x${H}: Fig. 8 draws its three panels"
    check eval 'wait_for "(theta|θ) \[deg\]" && wait_for "V \[m/s\]"'
else
    DESC="${W}x${H}: Fig. 8 says it does not fit and which key shows another view"
    check wait_for 'Fig. 8 needs 21 rows: v shows'
fi
keys v v # the ground track, then back to H-L
tmux -L "$S" resize-window -t "$S" -x 100 -y 30
DESC="${W}x${H}: resized to 100x30 and back, the screen is redrawn whole"
check eval 'wait_for "L \[km\]" && tmux -L "$S" resize-window -t "$S" -x "$W" -y "$H" && wait_for "range +[0-9.]+ km" && wait_whole'
keys q
DESC="${W}x${H}: q asks (unsaved changes), y quits with status 0"
check eval 'wait_for "Quit without saving" && keys y && wait_for "^\[exit=0\]"'
stop

done_testing

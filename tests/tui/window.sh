#!/usr/bin/env bash
# `w`: the plot in a real gnuplot window that follows the edits. Without a
# display it says so; with one (Xvfb) but a gnuplot without a window
# terminal it says which package has one; with gnuplot-x11 or -qt the
# window opens, shows the plot, is redrawn after an edit (keeping a zoom
# made with the mouse, by xdotool, until u in the window) and stays open
# after the TUI quits. The parts that need Xvfb, xwd, xwininfo or a window
# terminal are skipped, saying why, where they are missing. TAP.
# Usage: window.sh SKIPJET_EXE
EXE=${1:?usage: window.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"

start DISPLAY=; ready
keys w
DESC="w without a display says so, and the TUI goes on"
check eval 'wait_for "window: no display" && edit_K 3.4 && wait_for "K +3.4"'
stop

missing=
for tool in Xvfb xwd xwininfo python3 gnuplot; do command -v "$tool" >/dev/null 2>&1 || missing+=" $tool"; done
if [ -n "$missing" ]; then
    skip "a gnuplot window under Xvfb" "no$missing (install xvfb, x11-apps, x11-utils)"
    done_testing; exit
fi
for disp in $(seq 140 180); do [ -e "/tmp/.X11-unix/X$disp" ] || [ -e "/tmp/.X$disp-lock" ] || break; done
Xvfb ":$disp" -screen 0 1280x1024x24 -nolisten tcp >"$WORK/xvfb.log" 2>&1 &
xpid=$!
trap 'kill $xpid 2>/dev/null; wait $xpid 2>/dev/null; tui_cleanup' EXIT
for ((i = 0; i < 100; i++)); do [ -e "/tmp/.X11-unix/X$disp" ] && break; sleep 0.05; done
# the largest window named like gnuplot's: id
gp_window() {
    DISPLAY=":$disp" xwininfo -root -tree 2>/dev/null | python3 -c '
import re, sys
best = None
for line in sys.stdin:
    m = re.match(r"\s*(0x[0-9a-f]+) \"(Gnuplot[^\"]*)\".*?(\d+)x(\d+)\+", line)
    if m and (best is None or int(m.group(3)) * int(m.group(4)) > best[1]):
        best = (m.group(1), int(m.group(3)) * int(m.group(4)))
if best: print(best[0])'
}
shot() { DISPLAY=":$disp" xwd -id "$1" -silent >"$2"; }
terms=$("${SKIPJET_GNUPLOT:-gnuplot}" -e "print GPVAL_TERMINALS" 2>&1)

start DISPLAY=":$disp"; ready
keys w
case " $terms " in
*" x11 "* | *" qt "* | *" wxt "*)
    DESC="w opens a gnuplot window"
    check eval 'wait_for "gnuplot window open" 20 && for ((i = 0; i < 50 * SLOW; i++)); do [ -n "$(gp_window)" ] && break; sleep 0.1; done; [ -n "$(gp_window)" ]'
    wid=$(gp_window)
    sleep 1; [ -n "$wid" ] && shot "$wid" "$WORK/shot1.xwd"
    edit_K 2.5; wait_for 'K +2.5'
    DESC="an edit redraws the window (the picture changes)"
    check eval 'for ((i = 0; i < 50 * SLOW; i++)); do sleep 0.2; shot "$wid" "$WORK/shot2.xwd"; cmp -s "$WORK/shot1.xwd" "$WORK/shot2.xwd" || break; done; [ -s "$WORK/shot2.xwd" ] && ! cmp -s "$WORK/shot1.xwd" "$WORK/shot2.xwd"'
    # a zoom with the mouse (gnuplot's right-click box, by xdotool): the
    # next replot keeps it, the one after too; u in the window goes back
    if command -v xdotool >/dev/null 2>&1 && [ -n "$wid" ]; then
        xdo() { DISPLAY=":$disp" xdotool "$@" >/dev/null 2>&1; }
        for xy in "300 200" "600 420"; do xdo mousemove --window "$wid" $xy click 3; sleep 0.5; done
        edit_K 2.7
        DESC="after a mouse zoom in the window, an edit replots it keeping the zoom"
        check eval 'wait_for "K +2.7" && wait_for "window: zoom kept at x" 20'
        # the ranges it kept, in full in the message log: inside the data's
        keys M; wait_for 'skipjet messages'
        zoomed=$(screen | grep -o 'zoom kept at x [-0-9.e+]* to [-0-9.e+]*, y [-0-9.e+]* to [-0-9.e+]*' | tail -1)
        keys Escape
        DESC="the kept ranges are a part of the plot's (${zoomed:-none})"
        check eval 'echo "$zoomed" | awk "{ exit !(\$5 > 0 && \$7 + 0 > \$5 && \$9 >= 0 && \$11 + 0 > \$9) }"'
        edit_K 2.8
        DESC="the next edit keeps it too (no new message, the zoom stays)"
        check eval 'wait_for "K +2.8" && ! wait_for "whole plot again" 3'
        xdo mousemove --window "$wid" 400 300; xdo key --window "$wid" u; sleep 1
        edit_K 2.9
        DESC="u in the window (gnuplot's unzoom), then an edit: the whole plot again"
        check eval 'wait_for "K +2.9" && wait_for "window: the whole plot again" 20'
    else
        skip "a mouse zoom kept across replots" "no xdotool (Debian xdotool) or no window"
    fi
    keys w
    DESC="w again: the window no longer follows"
    check wait_for 'no longer follows the edits'
    keys q; wait_for 'Quit' && keys y
    DESC="the window stays open after the TUI quits"
    check eval 'wait_for "\[exit=0\]" && [ -n "$(gp_window)" ]'
    ;;
*)
    DESC="w with a display but no window terminal in gnuplot names the packages that have one"
    check eval 'wait_for "no window terminal \(install gnuplot-qt or gnuplot-x11\)" 20 && edit_K 3.4 && wait_for "K +3.4"'
    skip "a real gnuplot window" "this gnuplot has no window terminal (gnuplot-x11 or gnuplot-qt has one)"
    ;;
esac
stop
done_testing

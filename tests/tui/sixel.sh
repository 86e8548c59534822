#!/usr/bin/env bash
# Sixel images in the plot pane, checked in the bytes skipjet writes (tmux
# shows no sixel): with SKIPJET_SIXEL=1 the pane gets gnuplot's sixelgd
# image, a whole DCS sequence placed at the pane's corner and sized to the
# pane in the pixels the terminal gives a cell; without it tmux's answer to
# the device attributes query has no sixel and the pane is braille, as with
# SKIPJET_SIXEL=0. In a pty of our own: a terminal whose answer lists 4 gets
# the image (at the default cell size: the pty gives no pixels), one that
# does not answer at all gets braille. TAP.
# Usage: sixel.sh SKIPJET_EXE   (W=.. H=.. for another size)
EXE=${1:?usage: sixel.sh SKIPJET_EXE}
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/lib.sh"
command -v python3 >/dev/null 2>&1 || { echo "1..0 # SKIP python3 is not installed"; exit 77; }
terms=$("${SKIPJET_GNUPLOT:-gnuplot}" -e "print GPVAL_TERMINALS" 2>&1)
case " $terms " in *" sixelgd "*) ;; *) echo "1..0 # SKIP this gnuplot has no sixelgd (gnuplot-x11 has it)"; exit 77 ;; esac
plot_braille() { screen | sed 's/^[^│]*│//' | grep -qP '[\x{2801}-\x{28FF}]'; }
# the results box's first row (0-based): the plot pane ends above it
results_row() { screen | grep -n '─ results' | head -1 | cut -d: -f1 | awk '{print $1 - 1}'; }
# the cell size in pixels tmux gives its panes: "CW CH"
cell_px() {
    tmux -L "$S" new-window -d -t "$S" "python3 '$HERE/sixel_check.py' CELL >'$WORK/cell.tmp' && mv '$WORK/cell.tmp' '$WORK/cell'"
    wait_file "$WORK/cell" 20 && cat "$WORK/cell"
}
# record: the pane's output into $WORK/out-$S from now on
record() { : >"$WORK/out-$S"; tmux -L "$S" pipe-pane -o -t "$S" "cat >>'$WORK/out-$S'"; }
# images: how many sixel images were written whole (the ESC \\ ending each)
images() { grep -ao $'\033\\\\' "$WORK/out-$S" | wc -l; }

start SKIPJET_SIXEL=1; record; ready
edit_K 3.4; wait_for 'K +3.4'
# until_img N: until more than N images were written
until_img() { local i; for ((i = 0; i < 100 * SLOW; i++)); do [ "$(images)" -gt "$1" ] && return 0; sleep 0.1; done; return 1; }
# sixel_ok ARGS: sixel_check.py on the stream, polled until it holds: the
# image drawn after the edit may be on its way through tmux when looked at
# (a DCS begun, not ended); every image must be whole and valid and the
# last sized, so a bad one fails at the limit. Its last report is shown.
sixel_ok() {
    SIXEL_ARGS=("$@")
    wait_until 'python3 "$HERE/sixel_check.py" "${SIXEL_ARGS[@]}" >"$WORK/check.txt"' 20
    local rc=$?
    cat "$WORK/check.txt"
    return $rc
}
until_img 0
read -r cw ch < <(cell_px)
row0=$(results_row)
DESC="${W}x$H, SKIPJET_SIXEL=1: a valid sixel image sized to the pane (${cw}x$ch px a cell)"
check sixel_ok "$WORK/out-$S" "$W" "$H" "$cw" "$ch" "$row0"
DESC="... and no braille under it"
check eval '! plot_braille'
keys t
DESC="t: gnuplot's text instead, and back to the image"
check eval 'wait_for "plot in gnuplot.s text" && wait_for "[*#]{3}" && n=$(images) && keys t && wait_for "plot as a sixel image" && until_img $n'
stop

start; record; ready
DESC="without SKIPJET_SIXEL, tmux's device attributes have no sixel: braille, no image"
check eval 'wait_for "L \[km\]" && plot_braille && edit_K 3.4 && wait_for "K +3.4" && sleep 1 && python3 "$HERE/sixel_check.py" "$WORK/out-$S" NONE'
stop

start SKIPJET_SIXEL=0; record; ready
DESC="SKIPJET_SIXEL=0: braille, no image"
check eval 'plot_braille && edit_K 3.4 && wait_for "K +3.4" && sleep 1 && python3 "$HERE/sixel_check.py" "$WORK/out-$S" NONE'
stop

# the pty's results box starts where tmux's does at the same size
start SKIPJET_SIXEL=0; ready; row0=$(results_row); stop
DESC="a terminal answering the device attributes with 4 (sixel) gets the image, at the default 10x20 cell"
check eval 'SLOW=$SLOW python3 "$HERE/sixel_pty.py" "$EXE" "$WORK/pty-da1" "$W" "$H" "62;4;22" && python3 "$HERE/sixel_check.py" "$WORK/pty-da1" "$W" "$H" 10 20 "$row0"'
DESC="a terminal that does not answer: braille, and skipjet does not wait for it"
check eval 'SLOW=$SLOW python3 "$HERE/sixel_pty.py" "$EXE" "$WORK/pty-none" "$W" "$H" "" && python3 "$HERE/sixel_check.py" "$WORK/pty-none" NONE && grep -q "$(printf "\xe2\xa0")\|$(printf "\xe2\xa1")\|$(printf "\xe2\xa2")\|$(printf "\xe2\xa3")" "$WORK/pty-none"'
done_testing

#!/usr/bin/env bash
# The live plot: braille dots (U+2800-U+28FF) by default in a UTF-8
# terminal, gnuplot's text with LANG=C, with NO_COLOR or after `t`; the
# PNG export follows the `b` (engine bars) toggle; the dots in 256 colours
# where the terminal has them, in the 8 ANSI colours otherwise. TAP.
# Usage: plots.sh SKIPJET_EXE   (W=.. H=.. for another size)
EXE=${1:?usage: plots.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"
# the plot pane is right of the editor's border (│): its braille cells
plot_braille() { screen | sed 's/^[^│]*│//' | grep -qP '[\x{2801}-\x{28FF}]'; }
# until_true CMD...: polls CMD like wait_for
until_true() {
    local i
    for ((i = 0; i < 100 * SLOW; i++)); do "$@" && return 0; sleep 0.1; done
    return 1
}
plot_text() { screen | sed 's/^[^│]*│//' | grep -Eq '[*#]{3}' && ! plot_braille; }
export_as() { keys e; wait_for 'export plot \(png, svg, pdf\): ' && keys C-u && lit "$1" && keys Enter; }

start; ready
DESC="${W}x$H: the plot pane shows braille dots in a UTF-8 terminal"
check eval 'until_true plot_braille && wait_for "L \[km\]"'
keys t
DESC="t switches to gnuplot's text plot, and back"
check eval 'wait_for "plot in gnuplot.s text" && until_true plot_text && keys t && wait_for "plot in braille dots" && until_true plot_braille'
export_as "$WORK/nobars.png"; wait_for 'wrote .*nobars.png' 20
keys b; wait_for '\+ bars'
export_as "$WORK/bars.png"; wait_for 'wrote .*bars.png' 20
keys b; wait_gone '\+ bars'
export_as "$WORK/nobars2.png"; wait_for 'wrote .*nobars2.png' 20
DESC="the PNG export follows b: engine bars only when they are on"
check eval '[ -s "$WORK/bars.png" ] && cmp -s "$WORK/nobars.png" "$WORK/nobars2.png" && ! cmp -s "$WORK/nobars.png" "$WORK/bars.png"'
stop

start LANG=C LC_ALL=C; ready
DESC="LANG=C: gnuplot's text plot, no braille"
check eval 'wait_for "L \[km\]" && plot_text'
keys t
DESC="... where t says why braille cannot show"
check wait_for 'braille plots need a UTF-8 locale'
stop

# the SGR codes in the plot pane (its rows above the results, right of the
# editor's border), as capture-pane -e gives them: the dots' colours (the
# labels and axes are in the default colour)
plot_sgr() { tmux -L "$S" capture-pane -e -p -t "$S" | sed -n '2,/─ results/p' | grep '│' | sed 's/^[^│]*│//' | grep -aoE $'\033\\[[0-9;]*m' | sed 's/^.\[//; s/m$//' | sort -u; }
start TERM=tmux-256color; ready
DESC="a 256-colour terminal: the curve's dots in the palette's colours (38;5;N, N >= 16)"
check eval 'until_true plot_braille && plot_sgr | grep -Eq "(^|;)38;5;(1[6-9]|[2-9][0-9]|1[0-9][0-9]|2[0-5][0-9])(;|$)"'
stop

start TERM=screen; ready
DESC="an 8-colour terminal: the dots in the 8 ANSI colours only"
check eval 'until_true plot_braille && plot_sgr | grep -Eq "(^|;)3[1-6](;|$)" && ! plot_sgr | grep -q "38;5"'
stop

start NO_COLOR=1; ready
DESC="NO_COLOR: gnuplot's text plot, no braille"
check eval 'wait_for "L \[km\]" && plot_text'
stop

done_testing

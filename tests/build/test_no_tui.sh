#!/usr/bin/env bash
# A build configured with -Dtui=disabled: the program links no curses
# library, `skipjet` and `skipjet FILE` print the scenario's summary instead
# of opening the TUI, and mission scripts run as usual.
# usage: test_no_tui.sh SKIPJET
. "$(dirname "$0")/../lib/tap.sh"
exe=$1

check "the program links no curses library" '! readelf -d "$exe" | grep -qi curses'
"$exe" </dev/null >"$dir/out" 2>"$dir/err"; rc=$?
check "skipjet without a terminal UI prints the Fig. 7 summary (rc $rc)" \
    '[ $rc = 0 ] && grep -q "^scenario fig7 (skip): range 5757.3 km" "$dir/out" && grep -q "^burns 13," "$dir/out"'
printf 'return { name = "g", mode = "glide", vehicle = { K = 2.5, fuel = 0 } }\n' > "$dir/g.lua"
"$exe" "$dir/g.lua" </dev/null >"$dir/out" 2>"$dir/err"; rc=$?
check "skipjet FILE prints that scenario's summary (rc $rc)" \
    '[ $rc = 0 ] && grep -q "^scenario g (glide): range" "$dir/out"'
"$exe" run -e 'print(require("skipjet").simulate(require("skipjet").preset("fig5")).summary.burns)' \
    >"$dir/out" 2>"$dir/err"; rc=$?
check "mission scripts run (rc $rc)" '[ $rc = 0 ] && [ "$(cat "$dir/out")" = 0 ]'
tap_done

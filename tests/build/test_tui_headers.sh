#!/usr/bin/env bash
# The TUI is a client of the public API: of the Lua binding it includes
# only lskipjet.h, of the core no internal header (*_internal.h, and
# flight_models.h, the flight driver's own).
# usage: test_tui_headers.sh SRCROOT
. "$(dirname "$0")/../lib/tap.sh"
root=$1
for f in "$root"/src/tui/*.c "$root"/src/tui/*.h; do
    bad=""
    for h in $(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f"); do
        if [ -f "$root/src/lua/$h" ] && [ "$h" != lskipjet.h ]; then bad="$bad $h"; fi
        case $h in *_internal.h | flight_models.h) bad="$bad $h" ;; esac
    done
    ok "$([ -z "$bad" ]; echo $?)" "$(basename "$f") includes only public headers${bad:+ (not:$bad)}"
done
tap_done

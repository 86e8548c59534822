#!/usr/bin/env bash
# No path of the build machine is compiled into the program or skipjet.so
# (debug information aside, which only debug builds carry): an installed
# binary finds its data through the install folders, and one run from its
# build tree through the skipjet-uninstalled file at the build root.
# usage: test_build_paths.sh SRCROOT BUILDROOT BINARY...
. "$(dirname "$0")/../lib/tap.sh"
src=$(cd "$1" && pwd -P) build=$(cd "$2" && pwd -P)
shift 2
for bin in "$@"; do
    objcopy --strip-debug "$bin" "$dir/stripped"
    hits=$(strings -a "$dir/stripped" | grep -F -e "$src" -e "$build" | head -3 | paste -sd ' ')
    ok "$([ -z "$hits" ]; echo $?)" "$(basename "$bin") holds no source or build folder${hits:+: $hits}"
done
check "the build root's skipjet-uninstalled names the source tree" \
    '[ "$(cat "$build/skipjet-uninstalled")" = "$src" ] || [ "$(cd "$(cat "$build/skipjet-uninstalled")" && pwd -P)" = "$src" ]'
tap_done

# TAP helpers for skipjet's shell tests (sourced):
#   ok RC DESC      one check passed when RC is 0
#   check DESC CMD  one check passed when CMD (evaluated) succeeds
#   tap_done        prints the plan and exits with the result
# A scratch folder $dir is made and removed at exit.
# shellcheck shell=bash
set -u
n=0
fail=0
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
ok() {
    n=$((n + 1))
    if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fail=1; fi
}
check() {
    local desc=$1
    shift
    if eval "$@"; then ok 0 "$desc"; else ok 1 "$desc"; fi
}
tap_done() {
    echo "1..$n"
    exit $fail
}

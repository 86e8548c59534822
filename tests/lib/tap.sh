# TAP helpers for skipjet's shell tests (sourced):
#   ok RC DESC      one check passed when RC is 0
#   check DESC CMD  one check passed when CMD (evaluated) succeeds
#   tap_skip DESC WHY    a check that does not apply here (counted as skipped)
#   tap_skip_all WHY     the whole test does not apply: plan "1..0 # SKIP", exit 0
#   diag TEXT...    TEXT as TAP comment lines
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
tap_skip() {
    n=$((n + 1))
    echo "ok $n - $1 # SKIP $2"
}
tap_skip_all() {
    echo "1..0 # SKIP $1"
    exit 0
}
diag() {
    printf '%s\n' "$*" | sed 's/^/# /'
}
tap_done() {
    echo "1..$n"
    exit $fail
}

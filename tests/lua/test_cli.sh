#!/usr/bin/env bash
# The command line: --help, --version, usage errors, and a Lua error in a
# mission script (message and traceback on stderr, exit status 1).
# usage: test_cli.sh SKIPJET
set -u
exe=$1
n=0
fail=0
check() { n=$((n + 1)); if eval "$1"; then echo "ok $n - $2"; else echo "not ok $n - $2"; fail=1; fi; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$exe" --help >"$dir/out" 2>&1; rc=$?
check '[ $rc = 0 ] && grep -q "skipjet run SCRIPT.lua" "$dir/out"' "--help exits 0 and shows the usage"
"$exe" --version >"$dir/out" 2>&1; rc=$?
check '[ $rc = 0 ] && grep -Eq "^skipjet [0-9]+\.[0-9]+\.[0-9]+$" "$dir/out"' "--version prints the version"
"$exe" --bogus >"$dir/out" 2>"$dir/err"; rc=$?
check '[ $rc = 2 ] && grep -q "usage:" "$dir/err"' "an unknown option exits 2 with the usage (rc $rc)"
"$exe" run >"$dir/out" 2>"$dir/err"; rc=$?
check '[ $rc = 2 ] && grep -q "run needs a script" "$dir/err"' "run without a script exits 2"
"$exe" run "$dir/none.lua" >"$dir/out" 2>"$dir/err"; rc=$?
check '[ $rc = 1 ] && grep -q "cannot open" "$dir/err"' "a missing script exits 1 with a message"

cat > "$dir/err.lua" <<'LUA'
local sj = require "skipjet"
local function build(K) return sj.scenario { vehicle = { K = K } } end
local function study() return build(-1) end
study()
LUA
"$exe" run "$dir/err.lua" >"$dir/out" 2>"$dir/err"; rc=$?
check '[ $rc = 1 ]' "a Lua error exits 1 (rc $rc)"
check 'grep -q "vehicle.K: must be >= 0 (got -1)" "$dir/err"' "the message names the field and the value"
check 'grep -q "stack traceback:" "$dir/err" && grep -q "err.lua:2: in" "$dir/err" && grep -q "in main chunk" "$dir/err"' "a traceback follows the message"

cat > "$dir/args.lua" <<'LUA'
local a, b = ...
print(arg[0]:match("args.lua$") and "script" or "?", arg[1], arg[2], a, b, #arg)
LUA
"$exe" run "$dir/args.lua" one two >"$dir/out" 2>"$dir/err"; rc=$?
check '[ $rc = 0 ] && grep -q "^script	one	two	one	two	2$" "$dir/out"' "arg and ... as the lua interpreter gives them"
"$exe" run -e 'print(require("skipjet").version, ...)' x >"$dir/out" 2>"$dir/err"; rc=$?
check '[ $rc = 0 ] && grep -Eq "^[0-9.]+$" "$dir/out"' "run -e runs a chunk"
echo "1..$n"
exit $fail

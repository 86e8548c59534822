#!/usr/bin/env bash
# The command line: --help, --version, usage errors, and a Lua error in a
# mission script (message and traceback on stderr, exit status 1).
# usage: test_cli.sh SKIPJET
. "$(dirname "$0")/../lib/tap.sh"
exe=$1

"$exe" --help >"$dir/out" 2>&1; rc=$?
check "--help exits 0 and shows the usage" '[ $rc = 0 ] && grep -q "skipjet run SCRIPT.lua" "$dir/out"'
"$exe" --version >"$dir/out" 2>&1; rc=$?
check "--version prints the version" '[ $rc = 0 ] && grep -Eq "^skipjet [0-9]+\.[0-9]+\.[0-9]+$" "$dir/out"'
"$exe" --bogus >"$dir/out" 2>"$dir/err"; rc=$?
check "an unknown option exits 2 with the usage (rc $rc)" '[ $rc = 2 ] && grep -q "usage:" "$dir/err"'
"$exe" run >"$dir/out" 2>"$dir/err"; rc=$?
check "run without a script exits 2" '[ $rc = 2 ] && grep -q "run needs a script" "$dir/err"'
"$exe" run "$dir/none.lua" >"$dir/out" 2>"$dir/err"; rc=$?
check "a missing script exits 1 with a message" '[ $rc = 1 ] && grep -q "cannot open" "$dir/err"'

cat > "$dir/err.lua" <<'LUA'
local sj = require "skipjet"
local function build(K) return sj.scenario { vehicle = { K = K } } end
local function study() return build(-1) end
study()
LUA
"$exe" run "$dir/err.lua" >"$dir/out" 2>"$dir/err"; rc=$?
check "a Lua error exits 1 (rc $rc)" '[ $rc = 1 ]'
check "the message names the field and the value" 'grep -q "vehicle.K: must be >= 0 (got -1)" "$dir/err"'
check "a traceback follows the message" 'grep -q "stack traceback:" "$dir/err" && grep -q "err.lua:2: in" "$dir/err" && grep -q "in main chunk" "$dir/err"'

cat > "$dir/args.lua" <<'LUA'
local a, b = ...
print(arg[0]:match("args.lua$") and "script" or "?", arg[1], arg[2], a, b, #arg)
LUA
"$exe" run "$dir/args.lua" one two >"$dir/out" 2>"$dir/err"; rc=$?
check "arg and ... as the lua interpreter gives them" '[ $rc = 0 ] && grep -q "^script	one	two	one	two	2$" "$dir/out"'
"$exe" run -e 'print(require("skipjet").version, arg[1], ...)' x y >"$dir/out" 2>"$dir/err"; rc=$?
check "run -e runs a chunk; its ARGS are arg[1..] and ... too" '[ $rc = 0 ] && grep -Eq "^[0-9.]+	x	x	y$" "$dir/out"'
tap_done

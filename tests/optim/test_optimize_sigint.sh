#!/usr/bin/env bash
# SIGINT during sj.optimize stops the run long before its 10^7-evaluation
# budget (otherwise the test times out) and keeps the best so far: the
# script goes on with the result (r.stop == "cancel"). A second SIGINT then
# interrupts the script as usual: status 130 and "interrupted" on stderr.
# usage: test_optimize_sigint.sh SKIPJET
. "$(dirname "$0")/../lib/tap.sh"
exe=$1
# ThreadSanitizer runs a signal handler only at a call it intercepts, which
# a pure Lua loop never makes: under TSan the loop calls os.time()
loop='while true do end'
[ "${SKIPJET_TSAN:-}" = 1 ] && loop='while true do os.time() end'
cat > "$dir/opt.lua" <<LUA
local sj = require "skipjet"
io.stderr:write("ready\n")
local r = sj.optimize(sj.preset("fig7"), { evals = 10000000, threads = 2 })
print("finished", r.stop, r.evals < 10000000, r.summary.range > 5e6, r.best_scenario ~= nil)
io.stdout:flush()
io.stderr:write("looping\n")
$loop
LUA
"$exe" run "$dir/opt.lua" 2>"$dir/err" >"$dir/out" &
pid=$!
for _ in $(seq 100); do grep -q ready "$dir/err" 2>/dev/null && break; sleep 0.05; done
sleep 0.5
kill -INT "$pid"
for _ in $(seq 200); do grep -q looping "$dir/err" 2>/dev/null && break; sleep 0.05; done
ok $(grep -q "^finished	cancel	true	true	true$" "$dir/out" && echo 0 || echo 1) \
    "SIGINT stops sj.optimize, which returns its best so far (stop = cancel): $(head -1 "$dir/out")"
sleep 0.2
kill -INT "$pid"
wait "$pid"
rc=$?
ok $([ "$rc" = 130 ] && echo 0 || echo 1) "a second SIGINT interrupts the script: status 130 (got $rc)"
ok $(grep -q "interrupted" "$dir/err" && echo 0 || echo 1) "stderr says interrupted"
tap_done

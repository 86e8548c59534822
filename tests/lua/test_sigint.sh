#!/usr/bin/env bash
# SIGINT stops a running script (in Lua code, and inside a long core run)
# with exit status 130 and a message, as the lua interpreter does.
# usage: test_sigint.sh SKIPJET
. "$(dirname "$0")/../lib/tap.sh"
exe=$1
cat > "$dir/loop.lua" <<'LUA'
local sj = require "skipjet"
io.stderr:write("ready\n")
while true do local x = sj.gravity(1) end
LUA
cat > "$dir/long.lua" <<'LUA'
local sj = require "skipjet"
local sc = sj.preset("fig7"):with{ integrator = { method = "rk2", dt = 1e-5 }, output = { dt = 0 } }
io.stderr:write("ready\n")
sj.simulate(sc)
print("not interrupted")
LUA
for what in loop long; do
    "$exe" run "$dir/$what.lua" 2>"$dir/$what.err" >"$dir/$what.out" &
    pid=$!
    for _ in $(seq 100); do grep -q ready "$dir/$what.err" 2>/dev/null && break; sleep 0.05; done
    sleep 0.2
    kill -INT "$pid"
    wait "$pid"
    rc=$?
    ok $([ "$rc" = 130 ] && echo 0 || echo 1) "$what: SIGINT exits with status 130 (got $rc)"
    ok $(grep -q "interrupted" "$dir/$what.err" && echo 0 || echo 1) "$what: stderr says interrupted"
    ok $([ ! -s "$dir/$what.out" ] && [ ! -e "$dir/core" ] && echo 0 || echo 1) "$what: no output after the stop, no core dump"
done
tap_done

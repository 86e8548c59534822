#!/usr/bin/env bash
# Tables in the TUI's editor: a scenario file's Cx table shows as a row of
# its own; Enter on it takes a CSV file's name (from the current
# directory), which replaces the table and flies again; a bad file is
# refused with the binding's message and the table kept; a K table set
# from the console shows too. TAP.
# Usage: tables.sh SKIPJET_EXE   (W=.. H=.. for another size)
EXE=${1:?usage: tables.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"

printf 'M,cx\n0,0.3\n10,0.3\n' > cx.csv
printf '# Cx falling with M\nM,cx\n0,0.6\n10,0.2\n' > cx2.csv
printf 'M,cx\n0,0.6\n10\n' > ragged.csv
printf 'return { mode = "glide", vehicle = { fuel = 0, cx_table = "cx.csv" }, start = { H = 30000, V = 1800 } }\n' > g.lua

start -- g.lua; ready
r0=$(range_km)
keys /; wait_for '^/'; lit 'cx_table'; keys Enter
DESC="the scenario file's Cx table is a row of the editor"
check wait_for 'cx_table'
keys Enter
DESC="Enter on it asks for a file"
check wait_for 'vehicle.cx_table = file'
lit 'cx2.csv'; keys Enter
DESC="a file typed there replaces the table and the flight is flown again"
check eval 'wait_for "vehicle.cx_table = " && for i in $(seq 50); do r=$(range_km); [ -n "$r" ] && [ "$r" != "$r0" ] && break; sleep 0.2; done; [ "$r" != "$r0" ]'
r1=$(range_km)
keys Enter; wait_for 'vehicle.cx_table = file'; lit 'ragged.csv'; keys Enter
DESC="a ragged file is refused with the field, the file and the line"
check wait_for 'ragged.csv:3: expected 1 values after M'
DESC="and the table stays (the same range)"
check eval '[ "$(range_km)" = "$r1" ]'
keys :; wait_for 'Lua console  Enter runs'
lit 'scenario = scenario:with { vehicle = { K_table = { M = { 0, 10 }, K = { 2, 3 } } } }'; keys Enter
keys Escape
DESC="a K table set from the console shows as a row"
check eval 'keys / && lit K_table && keys Enter && wait_for "K_table"'
stop
done_testing

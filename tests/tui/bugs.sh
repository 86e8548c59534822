#!/usr/bin/env bash
# The TUI as a daily tool: each check reproduces a bug a user hit (the
# "bugs" list of the TUI's daily-use review) and passes only once it is
# fixed. Runs at any window size (W=.. H=..). TAP.
# Usage: bugs.sh SKIPJET_EXE
EXE=${1:?usage: bugs.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"
has_optimize() { "$EXE" run -e 'os.exit(require("skipjet").optimize and 0 or 1)' >/dev/null 2>&1; }
optimise() { keys o; wait_for 'optimise \(Enter starts\)' && keys C-u && lit "$1" && keys Enter; }

# 1. An optimiser result for a scenario edited while it ran is not taken
# without saying so, and what it gives now is shown first.
if has_optimize; then
    start; ready
    optimise 'burns=15, evals=100000, seed=1'
    wait_for 'optimising: [0-9]+ evaluations' 30
    goto_K; keys +; wait_for 'K +3.6'
    keys Escape; wait_for 'optimised: ' 30
    keys a
    DESC="accepting an optimum after an edit says the scenario changed and what the schedule gives now"
    check eval 'wait_for "scenario changed since the run started: now [0-9.]+ km, found [0-9.]+" 20 && screen | grep -Eq "^[* ] *K +3.6" && ! screen | grep -q "schedule accepted"'
    keys a
    DESC="... and a second a takes it into the edited scenario"
    check eval 'wait_for "optimised schedule accepted" && screen | grep -Eq "^[* ] *K +3.6"'
    stop
else
    skip "accepting an optimum after an edit" "no sj.optimize"; skip "... second a" "no sj.optimize"
fi

# 2. A decimal comma is refused, not read as its first number; a burn
# takes "on, off".
start; ready
edit_K '3,5'
DESC="vehicle.K = 3,5 is refused with the decimal separator named, K stays 3.5"
check eval "wait_for 'vehicle.K: one number expected \(got \"3,5\"; the decimal separator is .\..\)' && screen | grep -Eq '^ *K +3.5'"
keys g '}' '}' '}' '}' '}' '}' '}' j; wait_for 'h/l on/off'
keys Enter; wait_for 'schedule\[1\] on \(s\) = '; keys C-u; lit '150, 200'; keys Enter
DESC="a burn takes \"150, 200\" as its on and off times"
check wait_for 'schedule\[1\] = 150 - 200 s'
stop

# 3. q asks before throwing an optimisation away.
if has_optimize; then
    start; ready
    optimise 'burns=15, evals=100000, seed=1'
    wait_for 'optimising: [0-9]+ evaluations' 30
    keys q
    DESC="q while the optimiser runs asks first; n stays"
    check eval 'wait_for "optimis.*Quit anyway\? \(y/n\)" && keys n && wait_for "optimising: " && ! screen | grep -q "exit="'
    keys Escape; wait_for 'optimised: ' 30; keys q
    DESC="q with an optimum not accepted asks first; y quits"
    check eval 'wait_for "not accepted.*Quit anyway\? \(y/n\)" && keys y && wait_for "^\[exit=0\]"'
    stop
else
    skip "q while the optimiser runs" "no sj.optimize"; skip "q with an optimum" "no sj.optimize"
fi

# 4. A flight that ends in its boost, or is stopped before the ground, says
# so in the results instead of showing a bare summary.
start; ready
keys :; wait_for 'Lua console  Enter runs'
console 'scenario = scenario:with{boost = {kind = "solid", theta0 = 10, fuel = 50}, start = {H = 0, V = 0}}'
DESC="a flight that ends in its boost shows '! impact during the boost at t = ...'"
check wait_for '! impact during the boost at t = [0-9.]+ s'
console 'scenario = sj.preset("fig7"):with{stop = {t_max = 500}}'
DESC="a flight stopped at stop.t_max shows a ! line naming it"
check wait_for '! stopped at stop.t_max = 500 s'
stop

# 9. A scenario whose rows would not fit is refused before it runs.
start; ready
keys G k Enter; wait_for 'output.dt \[s\] = '; keys C-u; lit '0.001'; keys Enter
DESC="output.dt = 0.001 is refused with a message naming the fields; the TUI stays responsive"
check eval 'wait_for "output.dt: 0.001 s gives up to 3e\+07 rows" 20 && keys u && wait_for "dt +1 s" && ! screen | grep -q "exit="'
stop

# 6. The export honours the file's extension.
start; ready
export_as() { keys e; wait_for 'export plot \(png, svg, pdf\): ' && keys C-u && lit "$1" && keys Enter; }
export_as "$WORK/x.svg"
DESC="e to x.svg writes SVG"
check eval 'wait_for "wrote .*x.svg" 30 && grep -q "<svg" "$WORK/x.svg"'
export_as "$WORK/x.pdf"
DESC="e to x.pdf writes PDF"
check eval 'wait_for "wrote .*x.pdf" 30 && [ "$(head -c 4 "$WORK/x.pdf")" = "%PDF" ]'
export_as "$WORK/x.jpg"
DESC="e to x.jpg is refused with the known types"
check eval 'wait_for "export: unknown file type .\.jpg. \(known: png, svg, pdf\)" && [ ! -e "$WORK/x.jpg" ]'
stop

# 7. The console's sj; ? in the console.
start; ready
keys :; wait_for 'Lua console  Enter runs'
console 'print(sj.version == skipjet.version, type(sj.simulate))'
DESC="the console defines sj (as the banner says)"
check wait_for '^true function$'
console '?'
DESC="? in the console shows the console's help, not a syntax error"
check eval 'wait_for "Lua API reference" && ! screen | grep -Eq "syntax error|unexpected symbol"'
stop

# 8. The optimiser's prompt takes every sj.optimize option as Lua.
if has_optimize; then
    start; ready
    optimise 'burns=3, evals=300, seed=1, constraints={theta_max_basic=10, theta_min_basic=-10}'
    DESC="table options (constraints = {...}) reach sj.optimize"
    check wait_for 'optimised: (best range|[0-9]+ evaluations)' 60
    keys d
    optimise 'burns=3, evals=='
    DESC="a syntax error in the options names no internal chunk"
    check eval 'wait_for "optimise: optimiser options:1: .*near" 20 && ! screen | grep -Eq "tui_optim|\[string|=optimise"'
    optimise 'burns=3, evals=100, method="nope"'
    DESC="an option sj.optimize refuses is reported with its message, no internal chunk"
    check eval 'wait_for "optimise: opts.method: unknown method .nope." 30 && ! screen | grep -Eq "tui_optim|\[string"'
    stop
else
    skip "table options" "no sj.optimize"; skip "syntax error in the options" "no sj.optimize"
fi

# 10. Default file names are safe whatever the scenario's name.
start; ready
keys g Enter; wait_for 'name = '; keys C-u; lit '../a b/c'; keys Enter
wait_for 'name = ../a b/c'
keys e
DESC="the default export name of a scenario named '../a b/c' stays in the folder"
check eval 'wait_for "export plot \(png, svg, pdf\): \./[A-Za-z0-9._-]+\.png" && ! screen | grep -Fq "pdf): ./../"'
keys Escape
keys g Enter; wait_for 'name = '; keys C-u; keys Enter
keys c
DESC="an empty name does not give ./.csv"
check eval 'wait_for "export trajectory to CSV: \./[A-Za-z0-9_]+[A-Za-z0-9._-]*\.csv"'
stop

# 11. SIGTERM and SIGHUP end the TUI with 128 + the signal, the terminal restored.
for sig in TERM HUP; do
    start; ready
    pid=$(tui_pid)
    kill -s $sig "$pid"
    want=$([ $sig = TERM ] && echo 143 || echo 129)
    DESC="SIG$sig exits $want with the terminal restored"
    check eval 'wait_for "^\[exit=$want\]" && ! screen | grep -q "skipjet |"'
    stop
done

done_testing

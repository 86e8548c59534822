#!/usr/bin/env bash
# The optimise prompt's methods and the method in the status line: Tab
# completes and cycles the method names sj.optimize knows (NLopt's, and
# pagmo's when built), an unknown name or a pagmo method without pagmo is
# refused before a run starts with the known names (and the text typed
# comes back at the next o), and the status line names the method and
# objectives of the running and of the last run. TAP.
# Usage: optim.sh SKIPJET_EXE
EXE=${1:?usage: optim.sh SKIPJET_EXE}
. "$(dirname "$0")/lib.sh"
has_optimize() { "$EXE" run -e 'os.exit(require("skipjet").optimize and 0 or 1)' >/dev/null 2>&1; }
has_pagmo() { "$EXE" run -e 'os.exit(pcall(require("skipjet").optimize, require("skipjet").preset("fig7"), {method = "pagmo:cmaes", evals = 10}) and 0 or 1)' >/dev/null 2>&1; }
# prompt TEXT: o, the text typed over the default (not entered)
prompt() { keys o; wait_for 'optimise \(Enter starts\)' && keys C-u && lit "$1"; }
line() { screen | grep 'optimise (Enter starts)'; }

if ! has_optimize; then
    echo "1..0 # SKIP no sj.optimize in this build"
    exit 77
fi
start; ready

prompt 'burns=3, evals=200, method="nlopt:ln_sb'
keys Tab
DESC="Tab completes a method name typed in part, in any case (nlopt:LN_SBPLX)"
check eval 'wait_for "method=\"nlopt:LN_SBPLX\"" && line | grep -q "evals=200, method=\"nlopt:LN_SBPLX\"$"'
# burns=4: a line the screen cannot still show from the check before (lag:
# the TUI held as a busy machine holds it, so a single look would fail)
lag 1; keys C-u; lit 'burns=4, evals=200, method="nlopt:LN_'; keys Tab
wait_for 'burns=4, evals=200, method="nlopt:LN_[A-Z0-9_]+"$'
first=$(line | sed -n 's/.*method="\(nlopt:LN_[A-Z0-9_]*\)"$/\1/p')
keys Tab
DESC="Tab where many names share what is typed takes the first ($first), Tab again the next"
# the line shows another LN_ name than the first
moved_on() {
    local l; l=$(line)
    echo "$l" | grep -Eq 'burns=4, evals=200, method="nlopt:LN_[A-Z0-9_]+"$' && ! echo "$l" | grep -q "\"$first\"\$"
}
check eval '[ -n "$first" ] && wait_until moved_on'
keys C-u; lit 'burns=3, evals=200'; keys Tab
DESC="Tab with no method adds method=\"adaptive\""
check wait_for 'evals=200, method="adaptive"$'
keys Tab
DESC="... and Tab again goes through every known method (the next is an NLopt one)"
check wait_for 'evals=200, method="nlopt:[GL]N_[A-Z0-9_]+"$'
keys Escape
DESC="the names Tab went through are in the message log"
check eval 'keys M && wait_for "method 2 of [0-9]+: nlopt:LN_"'
keys Escape

prompt 'burns=3, evals=200, method="nope"'; keys Enter
DESC="an unknown method is refused before a run starts, naming the option and the value"
check eval 'wait_for "optimise: opts.method: unknown method .nope." && ! screen | grep -q "optimising:"'
keys M
DESC="... and the message lists every known method (the message log has it whole)"
check eval 'wait_for "Known methods \(Tab completes them\): adaptive, nlopt:" && screen | grep -q "nlopt:LN_SBPLX"'
keys Escape
keys o
DESC="nothing typed is lost: the next o shows the refused options as typed"
check wait_for 'optimise \(Enter starts\): burns=3, evals=200, method="nope"'
keys Escape

if has_pagmo; then
    prompt 'burns=3, method="pagmo:'; keys Tab
    DESC="with pagmo built, Tab offers its algorithms (pagmo:cmaes first)"
    check wait_for 'method="pagmo:cmaes"'
    keys C-u; lit 'burns=3, method="pagmo:nope"'; keys Enter
    DESC="an unknown pagmo algorithm is refused with pagmo's known ones"
    check wait_for "optimise: opts.method: unknown pagmo algorithm 'nope' \(known: cmaes, xnes"
    skip "pagmo:cmaes without pagmo says how to build it" "this build has pagmo"
else
    skip "Tab offers pagmo's algorithms" "built without pagmo"
    skip "an unknown pagmo algorithm" "built without pagmo"
    prompt 'burns=3, method="pagmo:cmaes"'; keys Enter
    DESC="pagmo:cmaes without pagmo is refused, saying how to build with it"
    check wait_for 'optimise: opts.method: pagmo:cmaes needs pagmo: skipjet was built without pagmo \(install libpagmo-dev'
fi

prompt 'burns=15, evals=100000, seed=1, method="nlopt:LN_SBPLX"'; keys Enter
DESC="the status line names the method and the objective while it runs"
check wait_for 'optimising: [0-9]+ evaluations, best [0-9.]+ km, [0-9.]+ s, nlopt:LN_SBPLX \(range\)' 30
keys Escape
DESC="... and when it has stopped, with the result waiting"
check wait_for 'optimised: (best range [0-9.]+ km|[0-9]+ evaluations).*, nlopt:LN_SBPLX \(range\)' 30
keys d
DESC="discarding names the method"
check wait_for 'optimiser result discarded \(nlopt:LN_SBPLX \(range\)\)'
keys Escape
DESC="afterwards the key line names the last run's method"
check wait_for 'last: nlopt:LN_SBPLX \(range\)'
stop
done_testing

#!/usr/bin/env bash
# A scripted TUI session (soak test): one skipjet TUI in tmux, driven in a
# loop as a user would drive it: nudges and typed values (good and bad) in
# the editor, a short optimiser run accepted or discarded, PNG, CSV and
# scenario files saved to a folder of its own, the window resized to
# 120x40, 80x24, 60x15 and back, a redraw, q answered "n" at the
# unsaved-work question; at the end q answered "y".
# It checks after every action that the TUI lives, after every resize and
# redraw that the screen is whole (header on the first line, the key line
# or a message on the last, the editor's frame in one column, no line
# wider than the window, no escape sequence shown as text), that every file
# it saved is valid (a PNG's signature; a CSV's header and one column count
# on every row; a scenario loaded again by sj.load with the K it was saved
# with), that the exit status is 0, and that the RSS of the process
# (VmRSS) is flat: within 10 % from the first sample (after the first
# cycle, which warms every path up; in the long mode after the first
# minute) to the last (not judged in a sanitizer build, whose quarantine
# keeps freed memory).
# Usage: soak.sh SKIPJET_EXE            short mode: 3 cycles (~60 actions), TAP
#        soak.sh SKIPJET_EXE --long     10 minutes and 200+ actions, key=value
#                                       lines (actions=, duration_s=,
#                                       rss_first_kb=, rss_last_kb=,
#                                       rss_growth_pct=, files_checked=,
#                                       failures=); exit 1 on a failure
# SOAK_SECONDS and SOAK_CYCLES change the long mode's length.
EXE=${1:?usage: soak.sh SKIPJET_EXE [--long]}
LONG=0
[ "${2:-}" = --long ] && LONG=1
W=120 H=40
. "$(dirname "$0")/lib.sh"

if [ "$LONG" = 1 ]; then
    # the long mode prints figures, not TAP: a failure is a comment line
    ok() { N=$((N + 1)); }
    not_ok() {
        N=$((N + 1)); FAILED=$((FAILED + 1)); echo "# failed: $1"
        screen 2>/dev/null | tail -3 | sed 's/^/#   /'
    }
fi
OUT=$WORK/out
mkdir -p "$OUT"
ACTIONS=0 FILES=0 CYCLE=0
RSS_T=() RSS_KB=()
T0=$(date +%s)

# the pid of the TUI, set at the start; alive: the process is there and its
# wrapper has not printed an exit status
PID=
alive() { kill -0 "$PID" 2>/dev/null && [ ! -e "$WORK/exit-$S" ]; }
# lib.sh's waits, ended early when the TUI is gone (a crash is reported at
# once instead of after every wait's limit)
wait_for() {
    local i n=$(( ${2:-10} * 10 * SLOW ))
    for ((i = 0; i < n; i++)); do
        screen | grep -Eq -- "$1" && return 0
        [ -z "$PID" ] || alive || return 1
        sleep 0.1
    done
    return 1
}
# act DESC CMD...: one action and its check; a dead TUI ends the run
act() {
    local desc=$1; shift
    ACTIONS=$((ACTIONS + 1))
    DESC="cycle $CYCLE: $desc"
    if "$@" && alive; then ok "$DESC"; else not_ok "$DESC"; fi
    alive || { not_ok "the TUI died (cycle $CYCLE, after: $desc; exit status $(cat "$WORK/exit-$S" 2>/dev/null || echo unknown))"; finish; }
    # a TUI that stopped answering makes every later wait time out: stop
    [ "$FAILED" -le 5 ] || { echo "# more than 5 failures: stopping"; finish; }
}
sample_rss() {
    local kb
    kb=$(awk '$1 == "VmRSS:" { print $2 }' "/proc/$PID/status" 2>/dev/null)
    [ -n "$kb" ] || return 0
    RSS_T+=($(( $(date +%s) - T0 ))); RSS_KB+=("$kb")
}

# the screen is whole at CW x CH: as many lines as rows, none wider, the
# header and the key line (or a message) in place, the editor's frame
# character in the same column on every line between the header and the
# console's title, no escape sequence printed as text
whole_at() {
    local cw=$1 ch=$2 s line n=0 col= c con=0
    s=$(screen) || return 1
    while IFS= read -r line; do
        n=$((n + 1))
        [ "${#line}" -le "$cw" ] || return 1
        case $line in *$'\e'*) return 1 ;; esac
        if [[ $line =~ \[[0-9\;?]+[A-Za-z] ]]; then return 1; fi
        [[ $line == '─ Lua console'* ]] && con=1
        if [ "$n" -gt 1 ] && [ "$con" = 0 ]; then
            c=${line%%│*}
            [ "$c" != "$line" ] || return 1
            [ -z "$col" ] && col=${#c}
            [ "${#c}" = "$col" ] || return 1
        fi
    done <<<"$s"
    [ "$n" = "$ch" ] && [ "$con" = 1 ] && [ -n "$col" ] &&
        printf '%s\n' "$s" | head -1 | grep -q '^ skipjet | ' &&
        [ -n "$(printf '%s\n' "$s" | tail -1 | tr -d ' ')" ] &&
        printf '%s\n' "$s" | grep -q '─ results ─'
}
# poll until whole: a resize's redraw is not atomic
wait_whole() {
    local i n=$(( 20 * 10 * SLOW ))
    for ((i = 0; i < n; i++)); do
        whole_at "$1" "$2" && return 0
        sleep 0.1
    done
    return 1
}
resize_to() {
    tmux -L "$S" resize-window -t "$S" -x "$1" -y "$2" && wait_for 'range +[0-9.]+ km' 20 && wait_whole "$1" "$2"
}
k_is() { wait_for "^[* ] *K +$1( |$)" 20; }
goto_K_wait() { goto_K; wait_for '^[*> ]*vehicle.K|K +[0-9.]+' 5; }
edit_field() { # edit_field PROMPT_REGEX VALUE
    keys Enter; wait_for "$1" && keys C-u && lit "$2" && keys Enter
}
prompt_path() { # prompt_path KEY PROMPT_REGEX PATH
    keys "$1"; wait_for "$2" && keys C-u && lit "$3" && keys Enter
}

# file checks
png_ok() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }
csv_ok() {
    [ -s "$1" ] && head -1 "$1" | grep -q '^t' &&
        awk -F, 'NR == 1 { n = NF; next } NF != n { bad = 1 } END { exit (bad || NR < 2) }' "$1"
}
scenario_ok() { # scenario_ok FILE K: loads again, with that K
    [ "$("$EXE" run -e 'print(math.abs(require("skipjet").load(arg[1]).vehicle.K - tonumber(arg[2])) < 1e-9)' "$1" "$2" 2>&1)" = true ]
}
check_file() { # check_file KIND PATH [K]
    local kind=$1 f=$2 want=${3:-}
    FILES=$((FILES + 1))
    DESC="cycle $CYCLE: $(basename "$f") is readable and valid ($kind)"
    case $kind in
    png) check eval '[ -r "$f" ] && png_ok "$f"' ;;
    csv) check eval '[ -r "$f" ] && csv_ok "$f"' ;;
    lua) check eval '[ -r "$f" ] && scenario_ok "$f" "$want"' ;;
    esac
}

finish() {
    trap - EXIT
    local rc=0 first last growth=0 i t1 ok_rss=1 dur
    if alive; then
        keys Escape; keys q
        DESC="q asks about the unsaved work; y quits with status 0"
        ACTIONS=$((ACTIONS + 1))
        check eval 'wait_for "Quit (without saving|anyway)\? \(y/n\)" 20 && keys y && wait_file "$WORK/exit-$S" 20 && [ "$(cat "$WORK/exit-$S")" = 0 ]'
    fi
    dur=$(( $(date +%s) - T0 ))
    # first: the sample at the end of the first cycle (long mode: the last
    # one of the first minute); last: the last sample
    first=${RSS_KB[0]:-}
    if [ "$LONG" = 1 ]; then
        for ((i = 0; i < ${#RSS_T[@]}; i++)); do
            [ "${RSS_T[i]}" -le 60 ] && first=${RSS_KB[i]}
        done
    fi
    last=${RSS_KB[${#RSS_KB[@]} - 1]:-}
    if [ -n "$first" ] && [ -n "$last" ]; then
        growth=$(awk -v a="$first" -v b="$last" 'BEGIN { printf "%.1f", (b - a) * 100 / a }')
        awk -v g="$growth" 'BEGIN { exit !(g <= 10) }' || ok_rss=0
    else
        ok_rss=0
    fi
    DESC="RSS flat: ${first:-?} kB after the first cycle, ${last:-?} kB at the end ($growth %, limit 10 %)"
    if [ "${SKIPJET_SANITIZED:-}" = 1 ]; then
        # ASan holds freed memory in its quarantine (up to 256 MB): the RSS
        # says nothing there, its leak check at exit does
        skip "$DESC" "sanitizer build"
    else
        check test "$ok_rss" = 1
    fi
    if [ "$LONG" = 1 ]; then
        echo "actions=$ACTIONS"
        echo "cycles=$CYCLE"
        echo "duration_s=$dur"
        echo "rss_first_kb=${first:-0}"
        echo "rss_last_kb=${last:-0}"
        echo "rss_growth_pct=$growth"
        echo "files_checked=$FILES"
        echo "failures=$FAILED"
        [ "$FAILED" = 0 ] || rc=1
    else
        echo "# actions=$ACTIONS duration_s=$dur rss_first_kb=${first:-0} rss_last_kb=${last:-0} rss_growth_pct=$growth files_checked=$FILES"
        done_testing || rc=1
    fi
    tui_cleanup
    exit "$rc"
}
trap 'tui_cleanup' EXIT
trap 'finish' INT TERM

has_optimize() { "$EXE" run -e 'os.exit(require("skipjet").optimize and 0 or 1)' >/dev/null 2>&1; }
OPT=0
has_optimize && OPT=1

start
DESC="the TUI starts and shows its results"
check ready
PID=$(tui_pid)
[ -n "$PID" ] || { not_ok "no skipjet process in the tmux session"; finish; }

# one cycle: about 20 actions
cycle() {
    CYCLE=$((CYCLE + 1))
    local c=$CYCLE k
    # K for this cycle: 3.0 .. 3.4, then +0.1 and -0.1 nudges around it
    # (as the editor shows it: %g, so 3 and not 3.0)
    k=$(awk -v c="$c" 'BEGIN { printf "%g", 3.0 + (c % 5) / 10 }')
    act "K typed as $k" eval 'edit_K "$k" && k_is "$k"'
    act "K nudged up" eval 'keys + && k_is "$(awk -v k="$k" "BEGIN { printf \"%g\", k + 0.1 }")"'
    act "K nudged down" eval 'keys - && k_is "$k"'
    act "K = 3,5 refused, K stays" eval 'edit_K "3,5" && wait_for "vehicle.K: one number expected" && k_is "$k"'
    act "K = -1 refused, K stays" eval 'edit_K "-1" && wait_for "vehicle.K: must be >= 0" && k_is "$k"'
    act "mass = abc refused" eval 'edit_mass abc && wait_for "vehicle.mass" && wait_for "mass +600 kg"'
    act "mass nudged up, then undone" eval 'keys + && wait_for "mass +610 kg" && keys u && wait_for "mass +600 kg"'
    act "next plot view and back" eval 'keys v && wait_for "view V-t" && keys V && wait_for "view H-L"'
    if [ "$OPT" = 1 ]; then
        if [ $((c % 2)) = 1 ]; then
            act "short optimiser run, accepted and undone" eval 'keys o && wait_for "optimise \(Enter starts\)" && keys C-u && lit "burns=3, evals=200, seed=$c" && keys Enter &&
                wait_for "optimised: " 60 && keys a && wait_for "optimised schedule accepted" 20 && keys u && wait_for "undone" 20 && keys g "}" "}" "}" "}" "}" "}" "}" && wait_for "schedule +15 burns" 20'
        else
            act "optimiser run stopped with Esc, discarded" eval 'keys o && wait_for "optimise \(Enter starts\)" && keys C-u && lit "burns=15, evals=100000, seed=$c" && keys Enter &&
                wait_for "optimising: [0-9]+ evaluations" 30 && keys Escape && wait_for "optimised: " 30 && keys d && wait_for "optimiser result discarded" 20'
        fi
    fi
    act "PNG export" eval 'prompt_path e "export plot \(png, svg, pdf\): " "$OUT/c$c.png" && wait_for "wrote .*c$c.png" 30'
    check_file png "$OUT/c$c.png"
    act "PNG export again over it, y to overwrite" eval 'prompt_path e "export plot \(png, svg, pdf\): " "$OUT/c$c.png" && wait_for "exists. Overwrite" && keys y && wait_for "wrote .*c$c.png" 30'
    check_file png "$OUT/c$c.png"
    act "CSV export" eval 'prompt_path c "export trajectory to CSV: " "$OUT/c$c.csv" && wait_for "wrote .*c$c.csv \([0-9]+ rows\)" 30'
    check_file csv "$OUT/c$c.csv"
    act "scenario saved" eval 'prompt_path C-s "save scenario as: " "$OUT/c$c.lua" && wait_for "saved .*c$c.lua" 20'
    check_file lua "$OUT/c$c.lua" "$k"
    act "resized to 80x24, whole" resize_to 80 24
    act "K nudged at 80x24" eval 'goto_K && keys + && k_is "$(awk -v k="$k" "BEGIN { printf \"%g\", k + 0.1 }")"'
    act "resized to 60x15, whole" resize_to 60 15
    act "Ctrl-L at 60x15, whole" eval 'keys C-l && wait_whole 60 15'
    act "resized to 120x40, whole" resize_to 120 40
    act "Ctrl-L at 120x40, whole" eval 'keys C-l && wait_whole 120 40'
    act "q asks about the unsaved change, n stays" eval 'keys q && wait_for "Quit without saving\? \(y/n\)" 20 && keys n && wait_gone "Quit without saving" && wait_whole 120 40'
    sample_rss
}

if [ "$LONG" = 1 ]; then
    secs=${SOAK_SECONDS:-600}
    while :; do
        cycle
        [ $(( $(date +%s) - T0 )) -ge "$secs" ] && [ "$ACTIONS" -ge "${SOAK_MIN_ACTIONS:-200}" ] && break
    done
else
    for _ in $(seq "${SOAK_CYCLES:-3}"); do cycle; done
fi
finish

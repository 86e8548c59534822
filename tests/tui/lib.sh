# Helpers for the TUI tests (sourced): the real skipjet program driven in
# tmux (a private server per session, LANG=C.UTF-8), keys sent, the screen
# polled with capture-pane as a user would look at it. TAP output.
# Set EXE before sourcing; W and H give the window size (default 80x24).
# Every wait polls with a generous limit (scaled up in sanitizer builds):
# nothing relies on a fixed sleep.
# shellcheck shell=bash
set -u
case $EXE in /*) ;; *) EXE=$PWD/$EXE ;; esac
command -v tmux >/dev/null 2>&1 || { echo "1..0 # SKIP tmux is not installed"; exit 77; }

export LANG=C.UTF-8 LC_ALL=C.UTF-8
unset NO_COLOR
W=${W:-80} H=${H:-24}
SLOW=1
[ "${SKIPJET_SANITIZED:-}" = 1 ] && SLOW=3
WORK=$(mktemp -d "${TMPDIR:-/tmp}/skipjet-tui-test.XXXXXX")
export HOME=$WORK/home XDG_STATE_HOME=$WORK/state
mkdir -p "$HOME"
cd "$WORK" || exit 1
SOCKS=()
# the pid of skipjet in server $1 (the wrapper shell's child), "" if none
server_tui_pid() {
    local sh
    sh=$(tmux -L "$1" list-panes -a -F '#{pane_pid}' 2>/dev/null | head -1)
    [ -n "$sh" ] && pgrep -P "$sh" -x skipjet | head -1
}
# kill_server SOCK: ends server SOCK, and with it its TUI, which must be
# gone a moment later (it ends itself when its terminal goes); one that is
# not is killed and reported, so that no test leaves a TUI running
kill_server() {
    local p i
    p=$(server_tui_pid "$1")
    tmux -L "$1" kill-server >/dev/null 2>&1
    [ -n "$p" ] || return 0
    for ((i = 0; i < 50 * SLOW; i++)); do kill -0 "$p" 2>/dev/null || return 0; sleep 0.1; done
    echo "# skipjet $p outlived its terminal: killed"
    kill -KILL "$p" 2>/dev/null
}
tui_cleanup() {
    for s in "${SOCKS[@]}"; do kill_server "$s"; done
    rm -rf "$WORK"
}
trap tui_cleanup EXIT

N=0 FAILED=0 S=
ok() { N=$((N + 1)); echo "ok $N - $1"; }
not_ok() {
    N=$((N + 1)); FAILED=$((FAILED + 1)); echo "not ok $N - $1"
    if [ -n "${S:-}" ]; then tmux -L "$S" capture-pane -p -t "$S" 2>/dev/null | sed 's/^/# /'; fi
}
check() { if "$@"; then ok "$DESC"; else not_ok "$DESC"; fi; }
skip() { N=$((N + 1)); echo "ok $N - $1 # SKIP $2"; }
done_testing() { echo "1..$N"; [ "$FAILED" = 0 ]; }

# start [ENV=VALUE ...] [-- ARGS]: a new private server running skipjet,
# wrapped so that its exit status shows on the screen afterwards (and is
# written to $WORK/exit-$S; with IGNORE_HUP=1 the wrapper shell ignores
# SIGHUP, so it outlives the pane and writes it even then). Each
# session gets a state folder of its own ($STATE: history, recovery files)
# unless SHARED_STATE=1, so a session killed with unsaved changes leaves no
# recovery question for the next test.
start() {
    S=sjtui$$-${N}-$RANDOM
    SOCKS+=("$S")
    STATE=$XDG_STATE_HOME
    [ "${SHARED_STATE:-}" = 1 ] || STATE=$WORK/state-$S
    local envs=("XDG_STATE_HOME=$STATE") args=() a
    while [ $# -gt 0 ]; do
        if [ "$1" = -- ]; then shift; args=("$@"); break; fi
        envs+=("$1"); shift
    done
    local cmd="env ${envs[*]:-} '$EXE'"
    for a in "${args[@]}"; do cmd+=" '$a'"; done
    cmd+="; st=\$?; echo \$st >'$WORK/exit-$S'; echo \"[exit=\$st]\"; sleep 600"
    [ "${IGNORE_HUP:-}" = 1 ] && cmd="trap '' HUP; ${cmd%; sleep 600}"
    tmux -L "$S" -f /dev/null new-session -d -s "$S" -x "$W" -y "$H" "$cmd"
    tmux -L "$S" set-option -t "$S" -g status off >/dev/null 2>&1
}
stop() { kill_server "$S"; }
screen() { tmux -L "$S" capture-pane -p -t "$S"; }
keys() { tmux -L "$S" send-keys -t "$S" "$@"; }
lit() { tmux -L "$S" send-keys -t "$S" -l -- "$@"; }
# the pid of skipjet in the session (the wrapper shell's child)
tui_pid() { server_tui_pid "$S"; }
# lag SECONDS: the TUI frozen (SIGSTOP) for SECONDS from now, as a loaded
# machine may hold it: the keys sent meanwhile wait in its terminal, so a
# check that looks once instead of waiting on its condition fails here
# every time rather than now and then under load
lag() {
    local p
    p=$(tui_pid)
    [ -n "$p" ] || return 1
    kill -STOP "$p" && { sleep "$1"; kill -CONT "$p"; } >/dev/null 2>&1 &
}
# wait_for REGEX [SECONDS]: polls the screen
wait_for() {
    local i n=$(( ${2:-10} * 10 * SLOW ))
    for ((i = 0; i < n; i++)); do
        screen | grep -Eq -- "$1" && return 0
        sleep 0.1
    done
    return 1
}
wait_gone() {
    local i n=$(( ${2:-10} * 10 * SLOW ))
    for ((i = 0; i < n; i++)); do
        screen | grep -Eq -- "$1" || return 0
        sleep 0.1
    done
    return 1
}
# wait_until 'SHELL CONDITION' [SECONDS]: polls a condition of its own
# (a count grown, a footer changed) as wait_for polls the screen
wait_until() {
    local i n=$(( ${2:-10} * 10 * SLOW ))
    for ((i = 0; i < n; i++)); do
        eval "$1" 2>/dev/null && return 0
        sleep 0.1
    done
    return 1
}
# wait_file PATH [SECONDS]: until the file exists
wait_file() {
    local i n=$(( ${2:-10} * 10 * SLOW ))
    for ((i = 0; i < n; i++)); do
        [ -e "$1" ] && return 0
        sleep 0.1
    done
    return 1
}
range_km() { screen | sed -n 's/.*range  *\([0-9][0-9.]*\) km.*/\1/p' | head -1; }
# ready: results and a plot on the screen (the plot only where it fits)
ready() {
    wait_for 'range +[0-9.]+ km' 20 || return 1
    [ "$H" -lt 20 ] && return 0
    wait_for '(L|t) \[(km|s)\]' 20
}
# the K row of the editor is the 8th row: name, mode, vehicle, mass, fuel, diameter, cx, K
goto_K() { keys g j j j j j j j; }
edit_K() { goto_K; keys Enter; wait_for 'vehicle.K = ' && keys C-u && lit "$1" && keys Enter; }
# mass is the 4th row
edit_mass() { keys g j j j; keys Enter; wait_for 'vehicle.mass \[kg\] = ' && keys C-u && lit "$1" && keys Enter; }
# help_find REGEX: in the open help, pages on (Space) until REGEX is on
# the screen; each page is looked at once its footer (" 1-22 of 180 ")
# says it is drawn, so a slow redraw never makes a page skipped; fails
# after the last page
help_foot() { screen | grep -Eo '[0-9]+-[0-9]+ of [0-9]+' | tail -1; }
help_find() {
    local foot i
    wait_for 'skipjet help' && wait_for '[0-9]+-[0-9]+ of [0-9]+' || return 1
    for ((i = 0; i < 100; i++)); do
        foot=$(help_foot)
        screen | grep -Eq -- "$1" && return 0
        # the last page: "a-N of N"
        [ "${foot#*-}" = "${foot##* }" ] && return 1
        keys Space
        wait_until '[ "$(help_foot)" != "$foot" ]' || return 1
    done
    return 1
}
# console LINE: types a line into the (open) console and runs it
console() { lit "$1"; keys Enter; }

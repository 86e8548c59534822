#!/usr/bin/env bash
# Time from an accepted edit to its results and plot on the screen, for the
# Fig. 7 preset, as the TUI measures it (the "on screen N ms" of its
# header): five nudges of vehicle.K in tmux, prints the median.
# Usage: latency.sh SKIPJET_EXE     (exit 77 without tmux)
set -u
EXE=${1:?usage: latency.sh SKIPJET_EXE}
case $EXE in /*) ;; *) EXE=$PWD/$EXE ;; esac
command -v tmux >/dev/null 2>&1 || { echo "tui latency: tmux is not installed" >&2; exit 77; }
export LANG=C.UTF-8 LC_ALL=C.UTF-8
WORK=$(mktemp -d "${TMPDIR:-/tmp}/skipjet-tui-latency.XXXXXX")
S=sjlat$$
trap 'tmux -L "$S" kill-server >/dev/null 2>&1; rm -rf "$WORK"' EXIT
export HOME=$WORK XDG_STATE_HOME=$WORK/state
tmux -L "$S" -f /dev/null new-session -d -s "$S" -x 100 -y 32 "cd '$WORK' && '$EXE'"
hdr() { tmux -L "$S" capture-pane -p -t "$S" | head -1; }
wait_hdr() { for _ in $(seq 100); do hdr | grep -Eq "$1" && return 0; sleep 0.05; done; return 1; }
wait_hdr 'run [0-9]+ ms' || { echo "tui latency: the TUI did not start" >&2; exit 1; }
tmux -L "$S" send-keys -t "$S" g j j j j j j j
vals=()
for i in 1 2 3 4 5; do
    before=$(hdr)
    tmux -L "$S" send-keys -t "$S" $([ $((i % 2)) = 1 ] && echo + || echo -)
    for _ in $(seq 100); do h=$(hdr); [ "$h" != "$before" ] && echo "$h" | grep -q 'on screen' && break; sleep 0.05; done
    sleep 0.3
    v=$(hdr | sed -n 's/.*on screen \([0-9]*\) ms.*/\1/p')
    [ -n "$v" ] && vals+=("$v")
done
[ ${#vals[@]} -gt 0 ] || { echo "tui latency: no measurement" >&2; exit 1; }
med=$(printf '%s\n' "${vals[@]}" | sort -n | sed -n "$(( (${#vals[@]} + 1) / 2 ))p")
echo "case=tui_edit_to_screen scenario=fig7 runs=${#vals[@]} median_ms=$med target_ms=100"

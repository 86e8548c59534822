#!/usr/bin/env bash
# Signals around plots: a plot leaves SIGPIPE alone (a script piped into
# `head` still ends at the first failed write), and SIGTERM or SIGHUP while
# an export runs remove its temporary output file and data folder, as the
# exit after Ctrl-C does.
# usage: test_plot_signals.sh SKIPJET
. "$(dirname "$0")/../lib/tap.sh"
exe=$1
command -v gnuplot >/dev/null 2>&1 || tap_skip_all "no gnuplot"
export TMPDIR="$dir/tmp"
mkdir -p "$TMPDIR"

# 1. SIGPIPE keeps its default action after a plot: the script dies of it
# at the first print after `head` has gone (status 141), instead of
# printing into a closed pipe until the loop ends (status 0).
plot='local sj = require "skipjet"; local tr = sj.simulate(sj.preset("fig7")); sj.plot(tr, {text = true})'
"$exe" run -e "$plot; for i = 1, 3e6 do print(i) end" | head -1 > "$dir/head.out"
st=${PIPESTATUS[0]}
ok $([ "$st" = 141 ] && echo 0 || echo 1) "after a plot, a write to a closed pipe ends the script by SIGPIPE (status $st)"
ok $([ "$(cat "$dir/head.out")" = 1 ] && echo 0 || echo 1) "head got the first line"
ok $([ -z "$(ls -A "$TMPDIR")" ] && echo 0 || echo 1) "no temporary files left after the SIGPIPE"

# 2. A gnuplot that answers the start-up handshake and then hangs on the
# plot, so that the export is caught with its temporary files on disk.
cat > "$dir/hang-gnuplot" <<'SH'
#!/usr/bin/env bash
n=0
while IFS= read -r line; do
    case $line in
    *"print sprintf('"*)
        n=$((n + 1))
        mark=${line#*sprintf(\'}
        mark=${mark%% %d*}
        if [ "$n" -eq 1 ]; then
            echo "terminals: dumb pngcairo svg pdfcairo"
            echo "$mark 0 "
        else
            echo $$ > "$HANG_PIDFILE"
            exec sleep 60
        fi ;;
    esac
done
SH
chmod +x "$dir/hang-gnuplot"
cat > "$dir/export.lua" <<'LUA'
local sj = require "skipjet"
local tr = sj.simulate(sj.preset("fig7"))
sj.plot(tr, {png = arg[1]})
print("not stopped")
LUA
for sig in TERM HUP; do
    rm -f "$dir/hang.pid"
    rm -rf "${TMPDIR:?}"/*
    # (a run under nohup would pass SIGHUP on ignored, and the program
    # rightly keeps it so: start it from the default actions)
    HANG_PIDFILE="$dir/hang.pid" SKIPJET_GNUPLOT="$dir/hang-gnuplot" \
        env --default-signal=HUP,TERM "$exe" run "$dir/export.lua" "$dir/out-$sig.png" > "$dir/$sig.out" 2>&1 &
    pid=$!
    for _ in $(seq 200); do [ -s "$dir/hang.pid" ] && break; sleep 0.05; done
    tmpout=$(ls -A "$dir" | grep -c "^\.out-$sig\.png\.sjtmp")
    tmpdirs=$(ls -A "$TMPDIR" | grep -c "^skipjet-plot-")
    ok $([ "$tmpout" = 1 ] && [ "$tmpdirs" = 1 ] && echo 0 || echo 1) \
        "SIG$sig: the export is running with its temporary file and folder ($tmpout, $tmpdirs)"
    kill -"$sig" "$pid"
    wait "$pid" 2>/dev/null
    st=$?
    [ -s "$dir/hang.pid" ] && kill "$(cat "$dir/hang.pid")" 2>/dev/null
    want=$((128 + $(kill -l "$sig")))
    ok $([ "$st" = "$want" ] && echo 0 || echo 1) "SIG$sig still ends the program (status $st, want $want)"
    left=$(ls -A "$dir" | grep -c "^\.out-$sig\.png\.sjtmp")
    ok $([ "$left" = 0 ] && echo 0 || echo 1) "SIG$sig: no temporary output file is left ($left)"
    left=$(ls -A "$TMPDIR" | grep -c "^skipjet-plot-")
    ok $([ "$left" = 0 ] && echo 0 || echo 1) "SIG$sig: no temporary data folder is left ($left)"
    ok $([ ! -e "$dir/out-$sig.png" ] && echo 0 || echo 1) "SIG$sig: no half-written PNG"
done
tap_done

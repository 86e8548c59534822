#!/usr/bin/env bash
# A real gnuplot window: under Xvfb, sj.plot{window = true} opens one, a
# screenshot of it is the plot (the expected size, not blank, the curve's
# colour in it), a second plot is drawn into the same window (it follows
# edits), and the window stays open after skipjet has quit.
# Skips, saying why, without Xvfb, xwd or a gnuplot with a window terminal.
# usage: test_plot_window.sh SKIPJET
. "$(dirname "$0")/../lib/tap.sh"
exe=$1
for tool in Xvfb xwd xwininfo python3 gnuplot; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "1..0 # SKIP no $tool (install xvfb, x11-apps, x11-utils and gnuplot-x11)"
        exit 0
    fi
done
terms=$(gnuplot -e "print GPVAL_TERMINALS" 2>&1)
case " $terms " in
*" x11 "* | *" qt "* | *" wxt "*) ;;
*) echo "1..0 # SKIP this gnuplot has no window terminal (gnuplot-x11 has one)"; exit 0 ;;
esac

# a free display number
for disp in $(seq 90 130); do [ -e "/tmp/.X11-unix/X$disp" ] || [ -e "/tmp/.X$disp-lock" ] || break; done
Xvfb ":$disp" -screen 0 1280x1024x24 -nolisten tcp >"$dir/xvfb.log" 2>&1 &
xpid=$!
trap 'kill $xpid 2>/dev/null; wait $xpid 2>/dev/null; rm -rf "$dir"' EXIT
for _ in $(seq 100); do [ -e "/tmp/.X11-unix/X$disp" ] && break; sleep 0.05; done
export DISPLAY=":$disp"

# The gnuplot window's id and size: the largest window named like gnuplot's
window() {
    xwininfo -root -tree 2>/dev/null | python3 -c '
import re, sys
best = None
for line in sys.stdin:
    m = re.match(r"\s*(0x[0-9a-f]+) \"(Gnuplot[^\"]*)\".*?(\d+)x(\d+)\+", line)
    if m and (best is None or int(m.group(3)) * int(m.group(4)) > best[1] * best[2]):
        best = (m.group(1), int(m.group(3)), int(m.group(4)))
if best: print(*best)'
}
# Reads an XWD dump: width, height, distinct colours, and the share of
# pixels that are not the background (the most common colour)
xwd_stats() {
    python3 - "$1" <<'PY'
import struct, sys, collections
d = open(sys.argv[1], "rb").read()
h = struct.unpack(">25I", d[:100])
hsize, w, ht, bpp, bpl, ncolors = h[0], h[4], h[5], h[11], h[12], h[19]
px = d[hsize + ncolors * 12:]
cnt = collections.Counter()
for y in range(0, ht, 2):
    row = px[y * bpl:(y * bpl) + w * (bpp // 8)]
    for x in range(0, w * (bpp // 8), 4 * (bpp // 8)):
        cnt[row[x:x + 3]] += 1
total = sum(cnt.values())
bg = cnt.most_common(1)[0][1]
# the first series' colour, #0072B2, in the byte order of a 24-bit X visual
blue = sum(v for k, v in cnt.items() if abs(k[0] - 0xB2) < 40 and abs(k[1] - 0x72) < 40 and k[2] < 40)
print(w, ht, len(cnt), "%.4f" % (1 - bg / total), blue)
PY
}

keep_shot() { # the screenshot as a PNG for a person to look at (SKIPJET_WINDOW_SHOT=file)
    [ -n "${SKIPJET_WINDOW_SHOT:-}" ] || return 0
    python3 - "$1" "$SKIPJET_WINDOW_SHOT" <<'PY'
import struct, sys, zlib
d = open(sys.argv[1], "rb").read()
h = struct.unpack(">25I", d[:100])
hsize, w, ht, bpp, bpl, ncolors = h[0], h[4], h[5], h[11], h[12], h[19]
px = d[hsize + ncolors * 12:]
raw = b"".join(b"\0" + b"".join(bytes((px[y*bpl+4*x+2], px[y*bpl+4*x+1], px[y*bpl+4*x])) for x in range(w)) for y in range(ht))
def chunk(t, b): return struct.pack(">I", len(b)) + t + b + struct.pack(">I", zlib.crc32(t + b) & 0xffffffff)
open(sys.argv[2], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, ht, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
PY
}

cat > "$dir/window.lua" <<'LUA'
local sj = require "skipjet"
local tr = sj.simulate(sj.preset("fig7"))
local ok = sj.plot(tr, { window = true, size = { 800, 500 }, title = "window test" })
io.write("first ", tostring(ok), "\n") io.flush()
-- wait until the test has taken its screenshot, then draw into the same window
local f
for _ = 1, 200 do f = io.open(arg[1]) if f then break end os.execute("sleep 0.05") end
if f then f:close() end
local tr2 = sj.simulate(sj.preset("fig7"):with { vehicle = { K = 2.5 } })
sj.plot({ tr, tr2 }, { window = true, size = { 800, 500 }, title = "window test, two flights",
                       labels = { "K = 3.5", "K = 2.5" } })
io.write("second\n")
LUA
"$exe" run "$dir/window.lua" "$dir/go" > "$dir/out" 2>&1 &
pid=$!
for _ in $(seq 200); do grep -q first "$dir/out" 2>/dev/null && break; sleep 0.05; done
sleep 1
read -r wid ww wh <<<"$(window)"
ok $([ -n "${wid:-}" ] && echo 0 || echo 1) "sj.plot{window = true} opened a gnuplot window (${wid:-none}: ${ww:-?}x${wh:-?})"
if [ -n "${wid:-}" ]; then
    xwd -id "$wid" -silent > "$dir/shot1.xwd"
    keep_shot "$dir/shot1.xwd"
    read -r sw sh ncol ink blue <<<"$(xwd_stats "$dir/shot1.xwd")"
    # the plot is 800 x 500; a toolbar and a status line (wxt, qt) add height
    ok $([ "$sw" = 800 ] && [ "$sh" -ge 500 ] && [ "$sh" -le 600 ] && echo 0 || echo 1) \
        "the screenshot is the requested size ($sw x $sh for 800 x 500)"
    ok $(python3 -c "import sys; sys.exit(0 if $ink > 0.01 and $ncol > 4 else 1)" && echo 0 || echo 1) \
        "and not blank ($ncol colours, $ink of the pixels drawn)"
    ok $([ "$blue" -gt 50 ] && echo 0 || echo 1) "the curve is there in the series' blue ($blue samples)"
fi
touch "$dir/go"
wait "$pid"
st=$?
ok $([ "$st" = 0 ] && grep -q second "$dir/out" && echo 0 || echo 1) "the second plot went to a window too (status $st)"
sleep 1
read -r wid2 _ _ <<<"$(window)"
ok $([ -n "${wid2:-}" ] && [ "${wid2:-}" = "${wid:-x}" ] && echo 0 || echo 1) \
    "into the same window, which stays open after skipjet quit (${wid2:-none})"
if [ -n "${wid2:-}" ]; then
    xwd -id "$wid2" -silent > "$dir/shot2.xwd"
    ok $(cmp -s "$dir/shot1.xwd" "$dir/shot2.xwd" && echo 1 || echo 0) "and it shows the new plot (the picture changed)"
fi

# The user's zoom survives a replot. A zoom in the window is gnuplot
# setting the ranges and replotting (what its mouse does, here through
# sj.gnuplot, which talks to the window's gnuplot); the next sj.plot keeps
# those ranges, and goes back to autoscaling when the view covers the whole
# x range again (gnuplot's `u` and `a`) or the plot has other axes.
cat > "$dir/zoom.lua" <<'LUA'
local sj = require "skipjet"
local function ranges()
  local out = sj.gnuplot("print sprintf('%.17g %.17g %.17g %.17g', GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX)")
  local r = {}
  for v in out:gmatch("%S+") do r[#r + 1] = tonumber(v) end
  return r
end
local function same(a, b)
  for i = 1, 4 do if math.abs(a[i] - b[i]) > 1e-9 * math.max(1, math.abs(b[i])) then return false end end
  return true
end
local function show(r) return string.format("[%g:%g] [%g:%g]", r[1], r[2], r[3], r[4]) end
local tr = sj.simulate(sj.preset("fig7"))
local tr2 = sj.simulate(sj.preset("fig7"):with { vehicle = { K = 3.0 } })
local spec = { window = true, size = { 800, 500 } }
sj.plot(tr, spec)
local whole = ranges()
sj.plot(tr2, spec)
local whole2 = ranges()
print("autoscaled", same(whole, whole2) == false, show(whole), show(whole2))
sj.gnuplot("set xrange [1500:3000]; set yrange [20:60]; replot")
sj.plot(tr, spec)
local z = ranges()
print("zoom kept", same(z, { 1500, 3000, 20, 60 }), show(z))
sj.plot(tr2, spec)
z = ranges()
print("zoom kept again", same(z, { 1500, 3000, 20, 60 }), show(z))
-- gnuplot's unzoom: back to the whole view it showed before the zoom
sj.gnuplot(string.format("set xrange [%.17g:%.17g]; set yrange [%.17g:%.17g]; replot", whole[1], whole[2], whole[3], whole[4]))
sj.plot(tr2, spec)
z = ranges()
print("unzoomed", same(z, whole2), show(z))
-- zoomed, then another view: its own ranges
sj.gnuplot("set xrange [1500:3000]; set yrange [20:60]; replot")
sj.plot(tr, spec)
sj.plot(tr, { window = true, size = { 800, 500 }, panels = { "t:V" } })
z = ranges()
print("other axes", z[1] <= 0 and z[2] > 3000, show(z))
LUA
"$exe" run "$dir/zoom.lua" > "$dir/zoom.out" 2>&1
zline() { grep "^$1"$'\t' "$dir/zoom.out" | head -1; }
for what in "autoscaled:a new plot without a zoom is autoscaled to its own data" \
            "zoom kept:after a zoom in the window, the replot keeps its ranges" \
            "zoom kept again:and the next replot too" \
            "unzoomed:a view that covers the whole x range again (gnuplot's unzoom) autoscales the next replot" \
            "other axes:a plot of other axes is not zoomed"; do
    key=${what%%:*}
    line=$(zline "$key")
    ok $([ "$(echo "$line" | cut -f2)" = true ] && echo 0 || echo 1) "${what#*:} (${line:-$(tail -2 "$dir/zoom.out" | tr '\n' ' ')})"
done

# the gnuplot that keeps the window ends with the display
tap_done

#!/usr/bin/env python3
"""Checks a terminal byte stream for the plot pane's sixel images.

sixel_check.py STREAM W H CW CH ROW0: every image is a valid DCS sixel
sequence (ESC P params q "Pan;Pad;Ph;Pv data ESC \\) placed with a cursor
move just before it, and the last one is sized to the pane: from its
column to the right edge (W) and from its row down to ROW0 (the results
box's first row, 0-based), CW x CH pixels a cell. Prints what it found;
exit status 0 when all holds, 1 otherwise. With NONE for W: there must be
no DCS at all. sixel_check.py CELL prints the pixels of a cell of the
terminal on stdin, "CW CH", 10 20 when it gives none (as skipjet does)."""
import fcntl
import re
import struct
import sys
import termios

if sys.argv[1] == "CELL":
    r, c, x, y = struct.unpack("HHHH", fcntl.ioctl(0, termios.TIOCGWINSZ, bytes(8)))
    ok = c and r and x >= c and y >= r
    print(x // c if ok else 10, y // r if ok else 20)
    sys.exit(0)

data = open(sys.argv[1], "rb").read()
if sys.argv[2] == "NONE":
    n = data.count(b"\x1bP")
    print(f"# {n} DCS sequences")
    sys.exit(0 if n == 0 else 1)
W, H, CW, CH, ROW0 = (int(a) for a in sys.argv[2:7])
seq = re.compile(rb"\x1b\[(\d+);(\d+)H\x1bP([0-9;]*)q\"(\d+);(\d+);(\d+);(\d+)([^\x1b]*)\x1b\\")
found = list(seq.finditer(data))
starts = data.count(b"\x1bP")
print(f"# {len(found)} complete sixel images placed, {starts} DCS starts")
if not found or len(found) != starts:
    sys.exit(1)
for m in found:
    body = m.group(8)
    if re.search(rb"[^?-~#!;$\-0-9\"\r\n]", body) or len(body) < 1000:
        print("# stray bytes in the sixel data, or too little of it")
        sys.exit(1)
m = found[-1]
row, col, pw, ph = int(m.group(1)), int(m.group(2)), int(m.group(6)), int(m.group(7))
cols, rows = W - (col - 1), ROW0 - (row - 1)
print(f"# last image at row {row} col {col}: {pw}x{ph} px; pane {cols}x{rows} cells = "
      f"{cols * CW}x{rows * CH} px")
sys.exit(0 if (pw, ph) == (cols * CW, rows * CH) else 1)

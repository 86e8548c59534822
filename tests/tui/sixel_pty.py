#!/usr/bin/env python3
"""The DA1 path without tmux: skipjet in a pty of W x H cells (no pixel
size, so the default cell), answering its primary device attributes query
with ANSWER (e.g. "62;4;22" for a sixel terminal, or "" for none at all).
Writes everything skipjet printed to OUT once a plot is there (a sixel
image, or braille dots) or 40 s have passed, then ends it.

sixel_pty.py SKIPJET OUT W H ANSWER"""
import os
import pty
import select
import signal
import struct
import sys
import termios
import fcntl
import time

exe, out, W, H, answer = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
pid, fd = pty.fork()
if pid == 0:
    os.environ["TERM"] = "xterm-256color"
    os.environ.pop("SKIPJET_SIXEL", None)
    os.execv(exe, [exe])
fcntl.ioctl(fd, termios.TIOCSWINSZ, struct.pack("HHHH", H, W, 0, 0))
os.kill(pid, signal.SIGWINCH)
buf = b""
answered = False
end = time.time() + 40 * int(os.environ.get("SLOW", "1"))
while time.time() < end:
    r, _, _ = select.select([fd], [], [], 0.2)
    if fd in r:
        try:
            chunk = os.read(fd, 65536)
        except OSError:
            break
        if not chunk:
            break
        buf += chunk
    if not answered and b"\x1b[c" in buf:
        answered = True
        if answer:
            os.write(fd, b"\x1b[?" + answer.encode() + b"c")
    if b"\x1b\\" in buf[buf.find(b"\x1bP"):] and b"\x1bP" in buf:
        time.sleep(0.3)
        break
    if "\u2801".encode() in buf or any(bytes([0xe2, 0xa0 + k]) in buf for k in range(1, 4)):
        if b"range" in buf:
            time.sleep(0.5)
            break
try:
    while select.select([fd], [], [], 0.2)[0]:
        buf += os.read(fd, 65536)
except OSError:
    pass
open(out, "wb").write(buf)
os.kill(pid, signal.SIGTERM)
os.waitpid(pid, 0)
print(f"# {len(buf)} bytes, DA1 asked: {answered}")

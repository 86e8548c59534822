#!/usr/bin/env python3
"""Runs tests/fuzz/fuzz_scenarios.lua over N generated scenario files in
worker processes, with a timeout per file, and counts crashes (a worker
that dies in a file: a signal, or a sanitizer report), hangs (a file that
takes longer than the timeout) and violations (a rule the runner found
broken). A worker that dies is restarted after the file that killed it;
each such file is kept in OUT/findings/ with the worker's last output.

usage: run_fuzz.py SKIPJET [--files N] [--seed S] [--timeout T] [--jobs J]
                   [--out DIR] [--tap | --kv]
Prints "fuzz: files=N crashes=C hangs=H violations=V" and, with --tap, TAP
lines for meson; exits 1 when any count but files is not zero.
"""
import argparse
import os
import selectors
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
RUNNER = os.path.join(HERE, "fuzz_scenarios.lua")
KNOWN = os.path.join(HERE, "known.txt")


def known_violations():
    """(substring, why) pairs from known.txt."""
    out = []
    try:
        with open(KNOWN, encoding="utf-8") as f:
            for line in f:
                if line.strip() and not line.startswith("#") and "\t" in line:
                    sub, why = line.rstrip("\n").split("\t", 1)
                    out.append((sub, why))
    except OSError:
        pass
    return out


def parse():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("skipjet")
    p.add_argument("--files", type=int, default=2000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--timeout", type=float, default=60.0, help="seconds per file")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--batch", type=int, default=500, help="files per worker process")
    p.add_argument("--out", default=None, help="folder for findings (default: a temporary one)")
    p.add_argument("--tap", action="store_true")
    p.add_argument("--kv", action="store_true", help="key=value lines (scripts/bench)")
    return p.parse_args()


class Worker:
    """One skipjet process fuzzing files [first, last)."""

    def __init__(self, args, first, last, workdir):
        self.first, self.last = first, last
        self.current = None
        self.started = time.monotonic()
        self.tail = []
        self.buf = b""
        self.done = False
        self.proc = subprocess.Popen(
            [args.skipjet, "run", RUNNER, str(args.seed), str(first), str(last - first), workdir],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=True)

    def kill(self):
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait()


def main():
    args = parse()
    out = args.out or tempfile.mkdtemp(prefix="skipjet-fuzz-")
    findings = os.path.join(out, "findings")
    workdir = os.path.join(out, "cases")
    os.makedirs(findings, exist_ok=True)
    os.makedirs(workdir, exist_ok=True)
    counts = {"crashes": 0, "hangs": 0, "violations": 0}
    known = known_violations()
    known_hits = {}
    outcome = {}
    examples = []
    notes, counts_notes = [], [0]
    pending = []  # [first, last) ranges still to do
    end = args.files
    for a in range(0, end, args.batch):
        pending.append((a, min(end, a + args.batch)))
    sel = selectors.DefaultSelector()
    live = []
    t0 = time.monotonic()

    def keep(w, kind):
        """Counts the current file of w as a finding and keeps it."""
        i = w.current
        counts[kind] += 1
        src = os.path.join(workdir, "case_%d.lua" % i)
        dst = os.path.join(findings, "%s_%d.lua" % (kind, i))
        if os.path.exists(src):
            shutil.copy(src, dst)
        with open(dst + ".log", "w", errors="replace") as f:
            f.write("\n".join(w.tail[-200:]))
        examples.append("%s in case %d (%s)" % (kind, i, dst))
        # go on after the file that stopped the worker
        if i + 1 < w.last:
            pending.insert(0, (i + 1, w.last))

    def start():
        while pending and len(live) < args.jobs:
            a, b = pending.pop(0)
            w = Worker(args, a, b, workdir)
            live.append(w)
            sel.register(w.proc.stdout, selectors.EVENT_READ, w)

    def finish(w, hang=False):
        sel.unregister(w.proc.stdout)
        live.remove(w)
        if hang:
            w.kill()
            keep(w, "hangs")
            return
        rc = w.proc.wait()
        if w.current is not None:
            keep(w, "crashes")
        elif not w.done:
            # died outside any file: count it against the first file left
            w.current = w.first
            keep(w, "crashes")
        elif rc != 0:
            examples.append("worker %d-%d exited %d after DONE" % (w.first, w.last, rc))
            counts["crashes"] += 1

    start()
    while live:
        now = time.monotonic()
        for key, _ in sel.select(timeout=0.5):
            w = key.data
            chunk = os.read(w.proc.stdout.fileno(), 65536)
            if not chunk:
                finish(w)
                continue
            w.buf += chunk
            *lines, w.buf = w.buf.split(b"\n")
            for raw in lines:
                line = raw.decode("utf-8", "replace")
                w.tail.append(line)
                if len(w.tail) > 400:
                    del w.tail[:200]
                if line.startswith("BEGIN "):
                    w.current = int(line.split()[1])
                    w.started = time.monotonic()
                elif line.startswith("END "):
                    parts = line.split()
                    what = " ".join(parts[2:])
                    outcome[what] = outcome.get(what, 0) + 1
                    w.current = None
                elif line.startswith("VIOLATION "):
                    why = next((w for sub, w in known if sub in line), None)
                    if why:
                        known_hits.setdefault(why, []).append(line)
                        continue
                    counts["violations"] += 1
                    if len(examples) < 40:
                        examples.append(line)
                elif line.startswith("NOTE "):
                    counts_notes[0] += 1
                    if len(notes) < 10:
                        notes.append(line)
                elif line.startswith("DONE "):
                    w.done = True
        for w in list(live):
            if w.current is not None and now - w.started > args.timeout:
                finish(w, hang=True)
        start()
    wall = time.monotonic() - t0
    files = sum(outcome.values()) + counts["crashes"] + counts["hangs"]
    summary = "fuzz: files=%d crashes=%d hangs=%d violations=%d" % (
        files, counts["crashes"], counts["hangs"], counts["violations"])
    detail = " ".join("%s=%d" % (k.replace(" ", "_"), v) for k, v in sorted(outcome.items()))
    for e in examples:
        print("# " + e)
    if counts_notes[0]:
        print("# %d notes (not failures), such as: %s" % (counts_notes[0], "; ".join(notes[:3])))
    if args.tap:
        n = 0
        for kind in ("crashes", "hangs", "violations"):
            n += 1
            print("%sok %d - %d files (seed %d): %d %s" % (
                "" if counts[kind] == 0 else "not ", n, files, args.seed, counts[kind], kind))
        n += 1
        print("%sok %d - every file was run (%d of %d)" % ("" if files == args.files else "not ", n,
                                                            files, args.files))
        for why, lines in sorted(known_hits.items()):
            n += 1
            print("not ok %d - %d known violations, such as %s # TODO %s" % (n, len(lines), lines[0], why))
        print("# %s (%s) in %.0f s; findings in %s" % (summary, detail, wall, findings))
        print("1..%d" % n)
    elif args.kv:
        print("fuzz_files=%d\nfuzz_crashes=%d\nfuzz_hangs=%d\nfuzz_violations=%d\nfuzz_known=%d\nfuzz_wall_s=%.0f" % (
            files, counts["crashes"], counts["hangs"], counts["violations"],
            sum(len(v) for v in known_hits.values()), wall))
        for why, lines in sorted(known_hits.items()):
            print("# known: %d x %s (%s)" % (len(lines), why, lines[0]))
        print("# outcomes: %s; findings in %s" % (detail, findings))
    else:
        print(summary)
        for why, lines in sorted(known_hits.items()):
            print("known: %d x %s (%s)" % (len(lines), why, lines[0]))
        print("outcomes: %s; %.0f s; findings in %s" % (detail, wall, findings))
    bad = any(counts.values()) or files != args.files
    if not args.out and not bad:
        shutil.rmtree(out, ignore_errors=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Counts the checks in meson's testlog.json files and prints one line per
build, then the closing line "N passed, N failed" over all of them:
  test-summary.py LABEL=BUILDDIR/meson-logs/testlog.json ...
A TAP test counts each of its "ok"/"not ok" lines ("# SKIP" lines count as
skipped); any other test counts once by its result. A test whose process
failed without a failing TAP line counts one failure more, and a missing
log (a build that failed) counts as one failure."""
import json
import re
import sys

TAP = re.compile(r'^(not )?ok\b[^#]*(#\s*(SKIP|TODO)\b)?', re.I)


def count(path):
    """(passed, failed, skipped, names of failed tests) of one log"""
    passed = failed = skipped = 0
    names = []
    try:
        lines = open(path, encoding='utf-8', errors='replace').read().splitlines()
    except OSError as e:
        return 0, 1, 0, [f'no test log ({e.strerror}): the build failed']
    for line in lines:
        if not line.strip():
            continue
        t = json.loads(line)
        res = t.get('result', 'ERROR')
        p = f = s = 0
        for l in (t.get('stdout') or '').splitlines():
            m = TAP.match(l)
            if not m:
                continue
            if m.group(3):
                s += 1
            elif m.group(1):
                f += 1
            else:
                p += 1
        if p + f + s == 0:
            if res in ('OK', 'EXPECTEDFAIL'):
                p = 1
            elif res == 'SKIP':
                s = 1
            else:
                f = 1
        elif res not in ('OK', 'EXPECTEDFAIL', 'SKIP') and f == 0:
            f = 1
        if f:
            names.append(f'{t.get("name")} ({res})')
        passed += p
        failed += f
        skipped += s
    return passed, failed, skipped, names


def main(args):
    total_p = total_f = total_s = 0
    rows = []
    for arg in args:
        label, _, path = arg.rpartition('=')
        p, f, s, names = count(path)
        rows.append((label or path, p, f, s, names))
        total_p += p
        total_f += f
        total_s += s
    width = max([len(r[0]) for r in rows] + [1])
    for label, p, f, s, names in rows:
        tail = f', {s} skipped' if s else ''
        print(f'{label:<{width}}  {p} passed, {f} failed{tail}')
        for n in names:
            print(f'{"":<{width}}    FAILED: {n}')
    if total_s:
        print(f'{total_s} skipped')
    print(f'{total_p} passed, {total_f} failed')
    return 1 if total_f else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))

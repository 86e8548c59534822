#!/usr/bin/env python3
"""Counts the checks in meson's testlog.json files and prints the closing
line "N passed, N failed[, N skipped]". A TAP test counts each of its
"ok"/"not ok" lines; any other test counts once by its result. A test
whose process failed without a failing TAP line counts one failure more."""
import json
import re
import sys

TAP = re.compile(r'^(not )?ok\b[^#]*(#\s*(SKIP|TODO)\b)?', re.I)

def main(paths):
    passed = failed = skipped = 0
    for path in paths:
        try:
            lines = open(path, encoding='utf-8', errors='replace').read().splitlines()
        except OSError as e:
            print(f'test-summary: {path}: {e}', file=sys.stderr)
            failed += 1
            continue
        for line in lines:
            if not line.strip():
                continue
            t = json.loads(line)
            res = t.get('result', 'ERROR')
            out = t.get('stdout') or ''
            p = f = s = 0
            for l in out.splitlines():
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
                print(f'FAILED: {t.get("name")} ({res})', file=sys.stderr)
            passed += p
            failed += f
            skipped += s
    tail = f', {skipped} skipped' if skipped else ''
    print(f'{passed} passed, {failed} failed{tail}')
    return 1 if failed else 0

if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))

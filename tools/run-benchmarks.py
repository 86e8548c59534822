#!/usr/bin/env python3
"""Runs the benchmark() targets of a built tree (bench/meson.build) whose
name is one of the given parts (or starts with PART-), in the given order, with their output live:
  run-benchmarks.py BUILDDIR PART...
A part with no benchmark in this build (tui in a build without the TUI)
is said so on stderr and skipped. Exit status 1 when a benchmark failed."""
import json
import os
import subprocess
import sys

def main(build, parts):
    out = subprocess.run(['meson', 'introspect', build, '--benchmarks'],
                         check=True, capture_output=True, text=True).stdout
    benches = {b['name']: b for b in json.loads(out)}
    rc = 0
    for part in parts:
        # the part's benchmark and those named PART-something (tui-soak)
        mine = [b for name, b in benches.items()
                if name == part or name.startswith(part + '-')]
        if not mine:
            print(f'scripts/bench: no benchmark "{part}" in {build} '
                  f'(have: {", ".join(benches)})', file=sys.stderr)
            continue
        for b in mine:
            env = dict(os.environ, **b.get('env', {}))
            sys.stdout.flush()
            if subprocess.run(b['cmd'], env=env, cwd=b.get('workdir') or None).returncode != 0:
                print(f'scripts/bench: benchmark "{b["name"]}" failed', file=sys.stderr)
                rc = max(rc, 1)
    return rc

if __name__ == '__main__':
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2:]))
